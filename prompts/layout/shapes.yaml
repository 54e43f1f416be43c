# The rules of each mesh kind a catalogue entry's `shape` names (schemas/catalogue.py Shape;
# the mesh builders are pipeline/scene/meshes.py BUILDERS, one per kind listed here). Read once by
# pipeline/layout/shapes.py.
#   families: material families plausible for the kind, in preference order (naming.py: a render
#             material for entries that list none; a knob material of the same family is accepted)
#   front:    kept clear in front (layout/place/base.py FRONT_CLEAR_M: cabinets, shelves, counters ...)
#   faced:    has a front that the `facing` relation and the "faces into the room" score use
#             (every `front` kind is faced)
#   hang_m:   centre height of the kind when it hangs on a wall: one value, or [low, high] drawn
#             uniformly; kinds without one hang at default_hang_m
default_hang_m: 1.5
shapes:
  box: {families: [wood, other]}
  table: {families: [wood, stone, metal], faced: true}
  desk: {families: [wood, metal], front: true}
  counter: {families: [wood, stone], front: true}
  shelf: {families: [wood, metal], front: true, hang_m: [1.2, 1.6]}
  cabinet: {families: [wood, metal], front: true, hang_m: 1.75}
  chair: {families: [wood, metal, plastic], faced: true}
  stool: {families: [wood, metal], faced: true}
  sofa: {families: [fabric, leather], front: true}
  bed: {families: [wood, fabric], front: true}
  lamp: {families: [metal, ceramic], hang_m: 1.75}
  cylinder: {families: [metal, plastic, ceramic]}
  sphere: {families: [plastic, glass]}
  plant: {families: [ceramic], hang_m: 1.6}
  screen: {families: [plastic, metal], front: true, hang_m: 1.3}
  frame: {families: [wood, metal], hang_m: 1.5}
  rug: {families: [fabric]}
  bin: {families: [metal, plastic]}
  machine: {families: [metal, plastic], front: true, hang_m: 2.0}
  rack: {families: [metal, wood], front: true, hang_m: 1.5}
  bench: {families: [wood, metal], faced: true}
  bottle: {families: [glass, plastic]}
  bowl: {families: [ceramic, glass]}
  book: {families: [other]}
  basket: {families: [wood, fabric]}
  bag: {families: [fabric, leather]}
  mirror: {families: [glass], hang_m: 1.45}
  sign: {families: [wood, metal, plastic], hang_m: 1.75}
