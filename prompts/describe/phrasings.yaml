# Step 2 phrasings for the offline sampler (pipeline/describe/offline.py), in the style of the
# paper's examples ("a toy store with a magical kingdom theme", "an operating room used by
# surgeons and nurses featuring light-colored tiles on the walls").
#
# Slots:
#   {scene}     the scene type
#   {mods}      values that stand before the scene type ("spacious rustic")
#   {users}     the "Users of the Room" value
#   {features}  the other values, each in its attribute's `feature` form, joined
#               ("X", "X and Y", "X, Y, and Z")
# A template is used only when the answer has exactly the slots it names. The leading "a" is
# turned into "an" where English needs it. Every combination of {mods}, {users} and {features}
# needs at least one template (checked when the file is loaded).
templates:
  # features only
  - "a {scene} with {features}"
  - "a {scene} featuring {features}"
  - "a {scene} that has {features}"
  - "a {scene} boasting {features}"
  - "a {scene} complete with {features}"
  # modifiers only
  - "a {mods} {scene}"
  # users only
  - "a {scene} used by {users}"
  - "a {scene} for {users}"
  - "a {scene} frequented by {users}"
  - "a {scene} designed for {users}"
  # modifiers and features
  - "a {mods} {scene} with {features}"
  - "a {mods} {scene} featuring {features}"
  - "a {mods} {scene} that has {features}"
  # modifiers and users
  - "a {mods} {scene} used by {users}"
  - "a {mods} {scene} for {users}"
  # users and features
  - "a {scene} used by {users} featuring {features}"
  - "a {scene} used by {users} with {features}"
  - "a {scene} with {features}, used by {users}"
  - "a {scene} for {users} with {features}"
  - "a {scene} featuring {features} for {users}"
  # all three
  - "a {mods} {scene} used by {users} featuring {features}"
  - "a {mods} {scene} with {features} for {users}"
  - "a {mods} {scene} for {users}, featuring {features}"

# Words a malformed answer uses in place of the scene type ("a cozy space with ...").
stand_ins: [space, room, place, venue, setting, interior]

# Order of several modifiers before the scene type (English puts size before age before style:
# "a spacious 1920s rustic bakery"). Only attributes with `modifier: true` in attributes.yaml.
modifier_order: [Room Size, Era, Room Style]
