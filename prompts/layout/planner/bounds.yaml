# What the planner (pipeline/layout/planner/) accepts from a model's object list, and the
# procedural mesh a model-named object gets when no library model matches it.

# Any object, any side (cm): a side outside these is rejected ("a 1 cm bed, a 40 m sofa").
min_side_cm: 3
max_side_cm: 600
# A name that contains a catalogue type of the scene must keep that type's size within this
# factor of its catalogue range (a "bed" 1 cm high is no bed).
catalogue_factor: 3.0
max_count: 10
max_objects_per_room: 40
max_name_chars: 60

# Words of the name (the last match wins, so "table lamp" is a lamp) -> shape kind.
shapes:
  table: table
  desk: desk
  counter: counter
  bar: counter
  shelf: shelf
  shelves: shelf
  bookcase: shelf
  bookshelf: shelf
  cabinet: cabinet
  cupboard: cabinet
  dresser: cabinet
  wardrobe: cabinet
  drawer: cabinet
  fridge: machine
  refrigerator: machine
  oven: machine
  machine: machine
  washer: machine
  printer: machine
  chair: chair
  armchair: chair
  stool: stool
  sofa: sofa
  couch: sofa
  bed: bed
  lamp: lamp
  light: lamp
  vase: cylinder
  jar: cylinder
  ball: sphere
  globe: sphere
  plant: plant
  tree: plant
  flower: plant
  tv: screen
  television: screen
  monitor: screen
  screen: screen
  painting: frame
  picture: frame
  poster: frame
  frame: frame
  framed: frame
  print: frame
  clock: frame
  rug: rug
  carpet: rug
  mat: rug
  bin: bin
  basket: basket
  bag: bag
  rack: rack
  bench: bench
  bottle: bottle
  bowl: bowl
  plate: bowl
  book: book
  mirror: mirror
  sign: sign
default_shape: box

# Wall materials the model may choose (the floor's come from prompts/layout/finishes.yaml); the
# room's wall colour is kept in front: "cream exposed brick".
wall_materials: [painted plaster, wallpaper, exposed brick, wood panelling, ceramic tile,
  concrete, stone, limewash]

# The constraint words of prompts/layout/planner/constraints.txt -> the solver's
# (pipeline/layout/place/): where an object stands, and how it relates to another.
where:
  edge: floor_wall
  middle: floor_middle
  corner: floor_corner
relations:
  around: around
  near: near
  far: far_from
  in front of: in_front_of
  facing: facing
  beside: beside
  aligned: aligned

max_windows_per_room: 6
