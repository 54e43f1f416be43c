# Object catalogue for one category of the paper's scene types (validated by schemas/catalogue.py,
# cross-checked by pipeline/scene/catalogue.py).
# Per scene type: `rooms` (the first is the main room, named after the scene type; the others are
# for multi-room houses) and `objects`. Per object: `type` (lower-case base name), `size_cm` in the
# object's own frame (width along its front, height, depth front-to-back; [min, max] cm),
# `placement` (floor_wall | floor_middle | floor_corner | on_surface | wall), `shape` (procedural
# mesh kind), `quantity` [min, max] per room (default [1, 1]), `holds` (on_surface types that may
# stand on it), optional `relation`, `rooms` (empty = any room of the scene type), `materials`
# and `colors` (names from modifiers.yaml).
category: working place
scene_types:
  hospital room:
    rooms: [hospital room, patient bathroom]
    objects:
      - type: hospital bed
        size_cm: {width: [100, 105], height: [60, 90], depth: [210, 225]}
        placement: floor_wall
        shape: bed
        holds: [nurse call remote]
        rooms: [hospital room]
        materials: [powder-coated steel]
      - type: overbed table
        size_cm: {width: [80, 100], height: [75, 110], depth: [40, 45]}
        placement: floor_middle
        shape: table
        holds: [water jug with cup, meal tray, get well card, tissue pack, nurse call remote, pill organizer cup, medicine box, small television]
        relation: {kind: beside, of: hospital bed}
        rooms: [hospital room]
      - type: bedside cabinet
        size_cm: {width: [45, 55], height: [75, 85], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [water jug with cup, get well card, flower arrangement, tissue pack, blood pressure cuff kit, pill organizer cup, medicine bottle, cordless phone]
        relation: {kind: beside, of: hospital bed}
        rooms: [hospital room]
      - type: patient recliner chair
        size_cm: {width: [70, 85], height: [100, 115], depth: [80, 90]}
        placement: floor_middle
        shape: chair
        rooms: [hospital room]
        materials: [vinyl]
      - type: visitor chair
        size_cm: {width: [50, 60], height: [80, 90], depth: [55, 60]}
        placement: floor_middle
        shape: chair
        quantity: [1, 3]
        rooms: [hospital room]
        materials: [vinyl]
      - type: iv pole
        size_cm: {width: [50, 60], height: [180, 210], depth: [50, 60]}
        placement: floor_middle
        shape: lamp
        relation: {kind: near, of: hospital bed}
        rooms: [hospital room]
        materials: [stainless steel]
      - type: vital signs monitor stand
        size_cm: {width: [50, 60], height: [130, 150], depth: [50, 60]}
        placement: floor_middle
        shape: screen
        relation: {kind: near, of: hospital bed}
        rooms: [hospital room]
      - type: medical supply cart
        size_cm: {width: [60, 70], height: [90, 100], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [blood pressure cuff kit, disposable glove box, bedpan]
        rooms: [hospital room]
      - type: privacy curtain screen
        size_cm: {width: [150, 200], height: [170, 190], depth: [40, 50]}
        placement: floor_middle
        shape: frame
        rooms: [hospital room]
      - type: sharps container
        size_cm: {width: [25, 30], height: [30, 40], depth: [15, 20]}
        placement: wall
        shape: bin
        rooms: [hospital room]
      - type: patient wall-mounted tv
        size_cm: {width: [80, 110], height: [45, 65], depth: [5, 8]}
        placement: wall
        shape: screen
        relation: {kind: facing, of: hospital bed}
        rooms: [hospital room]
      - type: headwall oxygen outlet panel
        size_cm: {width: [80, 150], height: [20, 40], depth: [8, 12]}
        placement: wall
        shape: box
        relation: {kind: aligned, of: hospital bed}
        rooms: [hospital room]
      - type: patient whiteboard
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [hospital room]
      - type: alcohol gel dispenser
        size_cm: {width: [10, 12], height: [25, 30], depth: [10, 12]}
        placement: wall
        shape: box
        rooms: [hospital room]
      - type: glove box dispenser
        size_cm: {width: [25, 30], height: [15, 20], depth: [10, 12]}
        placement: wall
        shape: box
        quantity: [1, 3]
        rooms: [hospital room]
      - type: water jug with cup
        size_cm: {width: [12, 15], height: [22, 26], depth: [12, 15]}
        placement: on_surface
        shape: bottle
        rooms: [hospital room]
      - type: meal tray
        size_cm: {width: [40, 45], height: [5, 10], depth: [30, 35]}
        placement: on_surface
        shape: box
        rooms: [hospital room]
      - type: get well card
        size_cm: {width: [12, 15], height: [15, 20], depth: [5, 8]}
        placement: on_surface
        shape: frame
        quantity: [1, 12]
        rooms: [hospital room]
      - type: flower arrangement
        size_cm: {width: [20, 30], height: [30, 45], depth: [20, 30]}
        placement: on_surface
        shape: plant
        quantity: [1, 4]
        rooms: [hospital room]
      - type: tissue pack
        size_cm: {width: [12, 24], height: [8, 10], depth: [12, 12]}
        placement: on_surface
        shape: box
        rooms: [hospital room]
      - type: nurse call remote
        size_cm: {width: [6, 7], height: [3, 4], depth: [15, 18]}
        placement: on_surface
        shape: box
        rooms: [hospital room]
      - type: blood pressure cuff kit
        size_cm: {width: [15, 25], height: [8, 12], depth: [12, 18]}
        placement: on_surface
        shape: bag
        rooms: [hospital room]
      - type: disposable glove box
        size_cm: {width: [24, 25], height: [12, 13], depth: [12, 13]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [hospital room]
      - type: pill organizer cup
        size_cm: {width: [5, 6], height: [5, 6], depth: [5, 6]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [hospital room]
      - type: bedpan
        size_cm: {width: [30, 35], height: [8, 10], depth: [25, 30]}
        placement: on_surface
        shape: bowl
        rooms: [hospital room]
      - type: grab bar toilet
        size_cm: {width: [40, 45], height: [75, 80], depth: [65, 70]}
        placement: floor_wall
        shape: box
        rooms: [patient bathroom]
      - type: shower chair
        size_cm: {width: [45, 50], height: [45, 80], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        rooms: [patient bathroom]
      - type: bathroom grab bar
        size_cm: {width: [60, 90], height: [5, 8], depth: [8, 10]}
        placement: wall
        shape: rack
        rooms: [patient bathroom]
      - type: medical waste bin
        size_cm: {width: [35, 45], height: [60, 75], depth: [35, 45]}
        placement: floor_corner
        shape: bin
        colors: [red]
      - type: patient bathroom sink
        size_cm: {width: [50, 60], height: [80, 90], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [patient soap dispenser]
        rooms: [patient bathroom]
      - type: patient bathroom mirror
        size_cm: {width: [45, 60], height: [60, 80], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [patient bathroom]
      - type: patient soap dispenser
        size_cm: {width: [7, 9], height: [16, 20], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        rooms: [patient bathroom]
      - type: medicine bottle
        size_cm: {width: [4, 7], height: [9, 15], depth: [4, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 3]
        rooms: [hospital room]
      - type: medicine box
        size_cm: {width: [9, 13], height: [6, 8], depth: [3, 5]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [hospital room]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [hospital room]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [hospital room]
      - type: towel rack
        size_cm: {width: [50, 65], height: [38, 50], depth: [7, 18]}
        placement: wall
        shape: rack
        rooms: [patient bathroom]
      - type: toilet paper dispenser
        size_cm: {width: [14, 22], height: [14, 18], depth: [10, 17]}
        placement: wall
        shape: box
        rooms: [patient bathroom]
      - type: small television
        size_cm: {width: [70, 95], height: [48, 70], depth: [10, 16]}
        placement: "on_surface"
        shape: screen
        rooms: [hospital room]
  kindergarten:
    rooms: [kindergarten, nap room, cloakroom]
    objects:
      - type: low activity table
        size_cm: {width: [100, 150], height: [50, 58], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [2, 6]
        holds: [crayon bucket, finger paint pot, play dough tub set, toy xylophone, shape sorter toy, safety scissors cup, toy train]
        rooms: [kindergarten]
        materials: [birch, laminate]
      - type: preschool chair
        size_cm: {width: [30, 35], height: [55, 65], depth: [30, 35]}
        placement: floor_middle
        shape: chair
        quantity: [8, 24]
        relation: {kind: around, of: low activity table}
        rooms: [kindergarten]
        materials: [plastic]
        colors: [red, yellow, royal blue, lime green]
      - type: cubby storage shelf
        size_cm: {width: [90, 150], height: [70, 100], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 4]
        holds: [crayon bucket, play dough tub set, picture storybook, safety scissors cup, teddy bear]
        rooms: [kindergarten]
        materials: [birch]
      - type: toy bin organizer
        size_cm: {width: [80, 110], height: [70, 90], depth: [35, 45]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [wooden building blocks crate, toy xylophone, shape sorter toy, stacking cups set, wooden toy car]
        rooms: [kindergarten]
      - type: reading corner couch
        size_cm: {width: [100, 140], height: [45, 60], depth: [45, 55]}
        placement: floor_corner
        shape: sofa
        holds: [picture storybook]
        rooms: [kindergarten]
        materials: [vinyl]
      - type: alphabet carpet
        size_cm: {width: [200, 300], height: [1, 2], depth: [150, 250]}
        placement: floor_middle
        shape: rug
        rooms: [kindergarten]
        colors: [royal blue, red, yellow]
      - type: sand and water table
        size_cm: {width: [90, 120], height: [55, 65], depth: [60, 70]}
        placement: floor_middle
        shape: table
        holds: [stacking cups set]
        rooms: [kindergarten]
      - type: block play area shelf
        size_cm: {width: [90, 120], height: [60, 80], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        holds: [wooden building blocks crate]
        rooms: [kindergarten]
      - type: puppet theater
        size_cm: {width: [80, 110], height: [120, 150], depth: [40, 50]}
        placement: floor_middle
        shape: box
        rooms: [kindergarten]
      - type: "teacher's desk"
        size_cm: {width: [110, 130], height: [73, 76], depth: [60, 70]}
        placement: floor_wall
        shape: desk
        holds: ["teacher's attendance book"]
        rooms: [kindergarten]
      - type: "teacher's chair"
        size_cm: {width: [50, 60], height: [85, 100], depth: [50, 60]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: "teacher's desk"}
        rooms: [kindergarten]
      - type: alphabet poster
        size_cm: {width: [90, 120], height: [40, 60], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [kindergarten]
      - type: weather chart
        size_cm: {width: [50, 60], height: [60, 70], depth: [1, 2]}
        placement: wall
        shape: frame
        rooms: [kindergarten]
      - type: "children's artwork display line"
        size_cm: {width: [150, 300], height: [30, 50], depth: [2, 5]}
        placement: wall
        shape: frame
        rooms: [kindergarten]
      - type: classroom clock
        size_cm: {width: [30, 35], height: [30, 35], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [kindergarten]
      - type: low-mounted whiteboard
        size_cm: {width: [90, 150], height: [60, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [kindergarten]
      - type: wooden building blocks crate
        size_cm: {width: [30, 45], height: [20, 30], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [kindergarten]
      - type: crayon bucket
        size_cm: {width: [12, 15], height: [12, 15], depth: [12, 15]}
        placement: on_surface
        shape: bin
        quantity: [1, 12]
        rooms: [kindergarten]
      - type: finger paint pot
        size_cm: {width: [8, 10], height: [8, 10], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 16]
        rooms: [kindergarten]
      - type: play dough tub set
        size_cm: {width: [15, 25], height: [8, 10], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [kindergarten]
      - type: picture storybook
        size_cm: {width: [20, 28], height: [25, 30], depth: [1, 1]}
        placement: on_surface
        shape: book
        quantity: [2, 24]
        rooms: [kindergarten]
      - type: toy xylophone
        size_cm: {width: [30, 40], height: [5, 8], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [kindergarten]
      - type: shape sorter toy
        size_cm: {width: [15, 20], height: [15, 20], depth: [15, 20]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [kindergarten]
      - type: stacking cups set
        size_cm: {width: [10, 12], height: [20, 30], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [kindergarten]
      - type: "teacher's attendance book"
        size_cm: {width: [22, 30], height: [2, 3], depth: [30, 35]}
        placement: on_surface
        shape: book
        rooms: [kindergarten]
      - type: safety scissors cup
        size_cm: {width: [8, 10], height: [12, 15], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [kindergarten]
      - type: nap cot
        size_cm: {width: [55, 60], height: [12, 15], depth: [130, 135]}
        placement: floor_middle
        shape: bed
        quantity: [4, 20]
        holds: [small pillow and blanket set]
        rooms: [nap room]
        materials: [canvas]
      - type: nap mat stack
        size_cm: {width: [60, 60], height: [20, 50], depth: [120, 120]}
        placement: floor_corner
        shape: box
        rooms: [nap room]
      - type: small pillow and blanket set
        size_cm: {width: [35, 45], height: [8, 12], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [4, 30]
        rooms: [nap room]
      - type: child coat hook rail
        size_cm: {width: [100, 200], height: [15, 20], depth: [10, 15]}
        placement: wall
        shape: rack
        quantity: [1, 3]
        rooms: [cloakroom]
      - type: backpack cubby bench
        size_cm: {width: [100, 150], height: [110, 130], depth: [35, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [child backpack]
        rooms: [cloakroom]
      - type: child backpack
        size_cm: {width: [25, 30], height: [30, 35], depth: [12, 15]}
        placement: on_surface
        shape: bag
        quantity: [2, 30]
        rooms: [cloakroom]
      - type: kindergarten trash can
        size_cm: {width: [30, 40], height: [50, 60], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: nap room shelf
        size_cm: {width: [80, 120], height: [80, 110], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        rooms: [nap room]
      - type: nap room night light
        size_cm: {width: [12, 18], height: [12, 18], depth: [4, 6]}
        placement: wall
        shape: lamp
        rooms: [nap room]
      - type: cloakroom bench
        size_cm: {width: [100, 150], height: [30, 35], depth: [30, 35]}
        placement: floor_wall
        shape: bench
        rooms: [cloakroom]
      - type: cloakroom boot rack
        size_cm: {width: [60, 90], height: [30, 50], depth: [30, 35]}
        placement: floor_wall
        shape: rack
        rooms: [cloakroom]
      - type: children's chair
        size_cm: {width: [26, 31], height: [47, 55], depth: [26, 31]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 6]
        rooms: [kindergarten]
      - type: teddy bear
        size_cm: {width: [28, 38], height: [28, 36], depth: [18, 26]}
        placement: "on_surface"
        shape: sphere
        rooms: [kindergarten]
      - type: wooden toy car
        size_cm: {width: [11, 15], height: [11, 15], depth: [22, 30]}
        placement: "on_surface"
        shape: box
        rooms: [kindergarten]
      - type: toy train
        size_cm: {width: [26, 34], height: [8, 10], depth: [10, 14]}
        placement: "on_surface"
        shape: box
        rooms: [kindergarten]
      - type: potty
        size_cm: {width: [27, 33], height: [16, 20], depth: [27, 33]}
        placement: "floor_corner"
        shape: bowl
        rooms: [kindergarten]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [cloakroom]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [nap room]
  restaurant kitchen:
    rooms: [restaurant kitchen, dish room, dry storage]
    objects:
      - type: six-burner gas range
        size_cm: {width: [90, 150], height: [90, 95], depth: [75, 85]}
        placement: floor_wall
        shape: machine
        holds: [stock pot, saute pan, large pan]
        rooms: [restaurant kitchen]
        materials: [stainless steel]
      - type: combi oven
        size_cm: {width: [90, 100], height: [75, 110], depth: [80, 90]}
        placement: floor_wall
        shape: machine
        rooms: [restaurant kitchen]
        materials: [stainless steel]
      - type: commercial salamander stand
        size_cm: {width: [60, 90], height: [140, 160], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        rooms: [restaurant kitchen]
      - type: "chef's prep table"
        size_cm: {width: [150, 240], height: [90, 95], depth: [70, 80]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [stock pot, cutting board set, chef's knife roll, sheet pan stack, commercial blender, kitchen order printer, kitchen knife, kitchen knife stand, utensil pot]
        rooms: [restaurant kitchen]
        materials: [stainless steel]
      - type: refrigerated prep station
        size_cm: {width: [120, 180], height: [90, 95], depth: [75, 80]}
        placement: floor_wall
        shape: counter
        holds: [cutting board set, hotel pan with ingredients, squeeze bottle set, kitchen order printer]
        rooms: [restaurant kitchen]
        materials: [stainless steel]
      - type: walk-in cooler door
        size_cm: {width: [90, 120], height: [200, 210], depth: [10, 20]}
        placement: floor_wall
        shape: cabinet
        rooms: [restaurant kitchen]
      - type: reach-in freezer
        size_cm: {width: [70, 140], height: [200, 210], depth: [75, 85]}
        placement: floor_wall
        shape: cabinet
        rooms: [restaurant kitchen]
      - type: ice machine
        size_cm: {width: [55, 80], height: [120, 200], depth: [70, 80]}
        placement: floor_wall
        shape: machine
        rooms: [restaurant kitchen]
      - type: speed rack
        size_cm: {width: [50, 55], height: [170, 180], depth: [65, 70]}
        placement: floor_middle
        shape: rack
        quantity: [1, 3]
        holds: [sheet pan stack]
        rooms: [restaurant kitchen]
      - type: hand wash sink
        size_cm: {width: [40, 50], height: [90, 100], depth: [35, 45]}
        placement: floor_wall
        shape: cabinet
        rooms: [restaurant kitchen]
      - type: ticket rail
        size_cm: {width: [60, 120], height: [5, 8], depth: [5, 8]}
        placement: wall
        shape: rack
        rooms: [restaurant kitchen]
      - type: wall pot rail
        size_cm: {width: [90, 150], height: [30, 50], depth: [15, 25]}
        placement: wall
        shape: rack
        rooms: [restaurant kitchen]
      - type: wall-mounted shelf
        size_cm: {width: [90, 180], height: [3, 5], depth: [30, 40]}
        placement: wall
        shape: shelf
        quantity: [1, 3]
        holds: [squeeze bottle set, spice container row, paper towel holder]
        rooms: [restaurant kitchen]
        materials: [stainless steel]
      - type: kitchen exhaust hood
        size_cm: {width: [200, 400], height: [60, 80], depth: [90, 120]}
        placement: wall
        shape: machine
        rooms: [restaurant kitchen]
      - type: stock pot
        size_cm: {width: [30, 45], height: [30, 45], depth: [30, 45]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [restaurant kitchen]
      - type: saute pan
        size_cm: {width: [28, 32], height: [6, 8], depth: [50, 55]}
        placement: on_surface
        shape: bowl
        quantity: [2, 12]
        rooms: [restaurant kitchen]
      - type: cutting board set
        size_cm: {width: [45, 60], height: [2, 4], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [restaurant kitchen]
      - type: "chef's knife roll"
        size_cm: {width: [40, 50], height: [5, 8], depth: [15, 20]}
        placement: on_surface
        shape: bag
        rooms: [restaurant kitchen]
      - type: sheet pan stack
        size_cm: {width: [33, 46], height: [5, 15], depth: [46, 66]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [restaurant kitchen]
      - type: hotel pan with ingredients
        size_cm: {width: [26, 53], height: [10, 15], depth: [32, 33]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [restaurant kitchen]
      - type: squeeze bottle set
        size_cm: {width: [20, 25], height: [20, 25], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [restaurant kitchen]
      - type: spice container row
        size_cm: {width: [30, 45], height: [12, 18], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [restaurant kitchen]
      - type: commercial blender
        size_cm: {width: [20, 25], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: machine
        rooms: [restaurant kitchen]
      - type: kitchen order printer
        size_cm: {width: [15, 20], height: [12, 18], depth: [18, 25]}
        placement: on_surface
        shape: machine
        rooms: [restaurant kitchen]
      - type: conveyor dishwasher
        size_cm: {width: [120, 200], height: [150, 200], depth: [70, 80]}
        placement: floor_wall
        shape: machine
        rooms: [dish room]
      - type: dish rack cart
        size_cm: {width: [55, 60], height: [80, 150], depth: [55, 60]}
        placement: floor_middle
        shape: rack
        quantity: [1, 3]
        holds: [dish rack]
        rooms: [dish room]
      - type: pre-rinse sink station
        size_cm: {width: [100, 150], height: [90, 100], depth: [70, 75]}
        placement: floor_wall
        shape: counter
        holds: [dish rack]
        rooms: [dish room]
      - type: dish rack
        size_cm: {width: [50, 50], height: [10, 10], depth: [50, 50]}
        placement: on_surface
        shape: box
        quantity: [2, 12]
        rooms: [dish room]
      - type: dry storage shelving
        size_cm: {width: [120, 180], height: [180, 200], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 4]
        holds: [flour bag, canned goods case, food can]
        rooms: [dry storage]
      - type: flour bag
        size_cm: {width: [40, 50], height: [15, 20], depth: [60, 70]}
        placement: on_surface
        shape: bag
        quantity: [2, 16]
        rooms: [dry storage]
      - type: canned goods case
        size_cm: {width: [30, 40], height: [20, 25], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [dry storage]
      - type: kitchen waste bin
        size_cm: {width: [45, 55], height: [75, 90], depth: [45, 55]}
        placement: floor_corner
        shape: bin
      - type: dish room wall shelf
        size_cm: {width: [90, 150], height: [3, 5], depth: [30, 40]}
        placement: wall
        shape: shelf
        rooms: [dish room]
      - type: dry storage step ladder
        size_cm: {width: [40, 50], height: [100, 130], depth: [50, 60]}
        placement: floor_corner
        shape: rack
        rooms: [dry storage]
      - type: ingredient bin
        size_cm: {width: [40, 55], height: [65, 75], depth: [55, 70]}
        placement: floor_wall
        shape: bin
        quantity: [1, 4]
        rooms: [dry storage]
      - type: dry storage inventory sheet
        size_cm: {width: [21, 30], height: [30, 45], depth: [0.5, 1]}
        placement: wall
        shape: frame
        rooms: [dry storage]
      - type: large pan
        size_cm: {width: [30, 36], height: [25, 31], depth: [24, 30]}
        placement: "on_surface"
        shape: bowl
        rooms: [restaurant kitchen]
      - type: kitchen knife
        size_cm: {width: [3, 5], height: [1.5, 2.5], depth: [22, 30]}
        placement: "on_surface"
        shape: box
        rooms: [restaurant kitchen]
      - type: kitchen knife stand
        size_cm: {width: [8, 11], height: [20, 25], depth: [24, 30]}
        placement: "on_surface"
        shape: box
        rooms: [restaurant kitchen]
      - type: utensil pot
        size_cm: {width: [10, 13], height: [36, 44], depth: [10, 12]}
        placement: "on_surface"
        shape: cylinder
        rooms: [restaurant kitchen]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [restaurant kitchen]
      - type: food can
        size_cm: {width: [10, 13], height: [8, 13], depth: [6, 13]}
        placement: "on_surface"
        shape: cylinder
        quantity: [2, 8]
        rooms: [dry storage]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [dry storage]
  art studio:
    rooms: [art studio, storage room]
    objects:
      - type: studio easel
        size_cm: {width: [60, 80], height: [160, 220], depth: [60, 80]}
        placement: floor_middle
        shape: frame
        quantity: [1, 4]
        holds: [canvas painting in progress]
        rooms: [art studio]
        materials: [beech, pine]
      - type: large worktable
        size_cm: {width: [150, 240], height: [85, 95], depth: [80, 100]}
        placement: floor_middle
        shape: table
        holds: [oil paint tube set, paint palette, brush jar, turpentine jar, sketchbook, palette knife set, charcoal stick box, plaster cast head, glazed pottery bowl]
        rooms: [art studio]
        materials: [plywood]
      - type: drafting table
        size_cm: {width: [90, 120], height: [75, 110], depth: [60, 80]}
        placement: floor_wall
        shape: desk
        holds: [sketchbook, charcoal stick box, work lamp, pencil]
        rooms: [art studio]
        materials: [maple]
      - type: drafting stool
        size_cm: {width: [35, 40], height: [60, 80], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: drafting table}
        rooms: [art studio]
      - type: paint supply cart
        size_cm: {width: [40, 50], height: [70, 80], depth: [35, 45]}
        placement: floor_middle
        shape: cabinet
        holds: [oil paint tube set, paint palette, brush jar, turpentine jar, palette knife set]
        relation: {kind: beside, of: studio easel}
        rooms: [art studio]
      - type: flat file cabinet
        size_cm: {width: [100, 130], height: [60, 100], depth: [80, 95]}
        placement: floor_wall
        shape: cabinet
        holds: [plaster cast head, glazed pottery bowl]
        rooms: [art studio]
      - type: canvas storage rack
        size_cm: {width: [100, 150], height: [120, 180], depth: [40, 60]}
        placement: floor_wall
        shape: rack
        rooms: [art studio]
      - type: clay sculpting stand
        size_cm: {width: [40, 50], height: [90, 110], depth: [40, 50]}
        placement: floor_middle
        shape: table
        holds: [clay bust in progress]
        rooms: [art studio]
      - type: pottery wheel
        size_cm: {width: [55, 65], height: [50, 60], depth: [60, 70]}
        placement: floor_middle
        shape: machine
        rooms: [art studio]
      - type: utility art sink
        size_cm: {width: [60, 80], height: [90, 95], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        holds: [brush jar]
        rooms: [art studio]
      - type: model posing platform
        size_cm: {width: [100, 150], height: [40, 50], depth: [100, 150]}
        placement: floor_middle
        shape: box
        rooms: [art studio]
      - type: paint-splattered drop cloth
        size_cm: {width: [150, 300], height: [0.5, 1], depth: [150, 300]}
        placement: floor_middle
        shape: rug
        rooms: [art studio]
        materials: [canvas]
      - type: art print display
        size_cm: {width: [60, 100], height: [80, 120], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [2, 6]
        rooms: [art studio]
      - type: inspiration pinboard
        size_cm: {width: [90, 120], height: [60, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [art studio]
        materials: [cork]
      - type: studio daylight lamp
        size_cm: {width: [20, 30], height: [40, 60], depth: [20, 30]}
        placement: wall
        shape: lamp
        quantity: [1, 3]
        rooms: [art studio]
      - type: brush drying wall rack
        size_cm: {width: [40, 60], height: [30, 40], depth: [8, 12]}
        placement: wall
        shape: rack
        rooms: [art studio]
      - type: canvas painting in progress
        size_cm: {width: [40, 80], height: [50, 100], depth: [2, 4]}
        placement: on_surface
        shape: frame
        rooms: [art studio]
      - type: oil paint tube set
        size_cm: {width: [20, 30], height: [3, 5], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [art studio]
      - type: paint palette
        size_cm: {width: [30, 40], height: [1, 2], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [art studio]
      - type: brush jar
        size_cm: {width: [8, 12], height: [20, 30], depth: [8, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [art studio]
      - type: turpentine jar
        size_cm: {width: [8, 10], height: [15, 18], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [art studio]
      - type: sketchbook
        size_cm: {width: [21, 30], height: [2, 3], depth: [28, 42]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [art studio]
      - type: clay bust in progress
        size_cm: {width: [25, 35], height: [35, 50], depth: [25, 30]}
        placement: on_surface
        shape: box
        rooms: [art studio]
      - type: palette knife set
        size_cm: {width: [15, 25], height: [2, 3], depth: [8, 12]}
        placement: on_surface
        shape: box
        rooms: [art studio]
      - type: charcoal stick box
        size_cm: {width: [12, 18], height: [2, 4], depth: [8, 12]}
        placement: on_surface
        shape: box
        rooms: [art studio]
      - type: plaster cast head
        size_cm: {width: [20, 25], height: [30, 40], depth: [20, 25]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [art studio]
      - type: glazed pottery bowl
        size_cm: {width: [15, 25], height: [8, 12], depth: [15, 25]}
        placement: on_surface
        shape: bowl
        quantity: [1, 12]
        rooms: [art studio]
      - type: art supply shelving
        size_cm: {width: [90, 120], height: [180, 200], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [gesso bucket]
        rooms: [storage room]
      - type: gesso bucket
        size_cm: {width: [20, 25], height: [20, 25], depth: [20, 25]}
        placement: on_surface
        shape: bin
        quantity: [1, 6]
        rooms: [storage room]
      - type: paint rag bin
        size_cm: {width: [35, 45], height: [50, 60], depth: [35, 45]}
        placement: floor_corner
        shape: bin
        materials: [galvanized steel]
      - type: canvas roll stand
        size_cm: {width: [40, 60], height: [100, 150], depth: [40, 60]}
        placement: floor_middle
        shape: rack
        rooms: [storage room]
      - type: framed artwork stack
        size_cm: {width: [60, 120], height: [60, 120], depth: [20, 40]}
        placement: floor_wall
        shape: box
        quantity: [1, 3]
        rooms: [storage room]
      - type: storage room work light
        size_cm: {width: [20, 30], height: [15, 25], depth: [10, 15]}
        placement: wall
        shape: lamp
        rooms: [storage room]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [art studio]
      - type: pencil
        size_cm: {width: [0.7, 1.2], height: [0.7, 1.2], depth: [12, 15]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 4]
        rooms: [art studio]
      - type: standing reading lamp
        size_cm: {width: [36, 44], height: [130, 155], depth: [52, 64]}
        placement: "floor_corner"
        shape: lamp
        rooms: [art studio]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [art studio]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [storage room]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [storage room]
  classroom:
    rooms: [classroom, "teacher's workroom"]
    objects:
      - type: student desk
        size_cm: {width: [60, 70], height: [70, 76], depth: [45, 50]}
        placement: floor_middle
        shape: desk
        quantity: [12, 30]
        holds: [student notebook, pencil case, textbook, pencil]
        rooms: [classroom]
        materials: [laminate]
      - type: student chair
        size_cm: {width: [40, 45], height: [78, 84], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [12, 30]
        relation: {kind: in_front_of, of: student desk}
        rooms: [classroom]
        materials: [plastic]
      - type: teacher desk
        size_cm: {width: [120, 150], height: [74, 76], depth: [60, 75]}
        placement: floor_middle
        shape: desk
        holds: [apple on desk, stapler, paper tray stack, teacher laptop, classroom globe, whiteboard marker cup, text marker]
        rooms: [classroom]
        materials: [laminate, oak]
      - type: teacher desk chair
        size_cm: {width: [55, 65], height: [95, 110], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: teacher desk}
        rooms: [classroom]
      - type: classroom bookcase
        size_cm: {width: [90, 120], height: [120, 150], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [textbook, classroom globe, dictionary]
        rooms: [classroom]
      - type: classroom storage cabinet
        size_cm: {width: [90, 100], height: [180, 200], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [paper tray stack]
        rooms: [classroom]
      - type: document camera cart
        size_cm: {width: [50, 60], height: [90, 100], depth: [45, 55]}
        placement: floor_middle
        shape: table
        holds: [document camera]
        rooms: [classroom]
      - type: classroom rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [200, 300]}
        placement: floor_middle
        shape: rug
        rooms: [classroom]
      - type: classroom whiteboard
        size_cm: {width: [180, 240], height: [100, 120], depth: [3, 5]}
        placement: wall
        shape: frame
        rooms: [classroom]
      - type: projector screen
        size_cm: {width: [180, 240], height: [120, 180], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [classroom]
      - type: class job chart
        size_cm: {width: [50, 70], height: [60, 90], depth: [1, 2]}
        placement: wall
        shape: frame
        rooms: [classroom]
      - type: periodic table poster
        size_cm: {width: [80, 100], height: [60, 70], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [classroom]
      - type: classroom wall clock
        size_cm: {width: [30, 35], height: [30, 35], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [classroom]
      - type: bulletin board display
        size_cm: {width: [90, 150], height: [60, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        quantity: [1, 2]
        rooms: [classroom]
      - type: student notebook
        size_cm: {width: [21, 22], height: [1, 2], depth: [28, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 30]
        rooms: [classroom]
      - type: pencil case
        size_cm: {width: [20, 22], height: [5, 8], depth: [8, 10]}
        placement: on_surface
        shape: bag
        quantity: [1, 30]
        rooms: [classroom]
      - type: textbook
        size_cm: {width: [21, 28], height: [28, 30], depth: [2, 4]}
        placement: on_surface
        shape: book
        quantity: [1, 30]
        rooms: [classroom]
      - type: apple on desk
        size_cm: {width: [8, 8], height: [8, 8], depth: [8, 8]}
        placement: on_surface
        shape: sphere
        rooms: [classroom]
      - type: stapler
        size_cm: {width: [15, 20], height: [6, 8], depth: [4, 5]}
        placement: on_surface
        shape: box
        rooms: [classroom]
      - type: paper tray stack
        size_cm: {width: [25, 35], height: [10, 20], depth: [32, 36]}
        placement: on_surface
        shape: box
        rooms: [classroom]
      - type: document camera
        size_cm: {width: [30, 40], height: [35, 50], depth: [25, 35]}
        placement: on_surface
        shape: machine
        rooms: [classroom]
      - type: teacher laptop
        size_cm: {width: [30, 38], height: [2, 3], depth: [22, 26]}
        placement: on_surface
        shape: screen
        rooms: [classroom]
      - type: classroom globe
        size_cm: {width: [30, 35], height: [40, 45], depth: [30, 35]}
        placement: on_surface
        shape: sphere
        rooms: [classroom]
      - type: dictionary
        size_cm: {width: [16, 20], height: [24, 26], depth: [6, 8]}
        placement: on_surface
        shape: book
        quantity: [1, 12]
        rooms: [classroom]
      - type: whiteboard marker cup
        size_cm: {width: [8, 10], height: [12, 15], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        rooms: [classroom]
      - type: photocopier
        size_cm: {width: [60, 70], height: [110, 130], depth: [65, 75]}
        placement: floor_wall
        shape: machine
        rooms: ["teacher's workroom"]
      - type: workroom table
        size_cm: {width: [150, 180], height: [74, 76], depth: [75, 90]}
        placement: floor_middle
        shape: table
        holds: [paper cutter, laminator, retro desktop computer, coffee press]
        rooms: ["teacher's workroom"]
      - type: paper cutter
        size_cm: {width: [30, 45], height: [8, 12], depth: [40, 50]}
        placement: on_surface
        shape: machine
        rooms: ["teacher's workroom"]
      - type: laminator
        size_cm: {width: [40, 55], height: [8, 12], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: ["teacher's workroom"]
      - type: classroom recycling bin
        size_cm: {width: [35, 45], height: [60, 75], depth: [35, 45]}
        placement: floor_corner
        shape: bin
        colors: [royal blue]
      - type: workroom mailbox cubbies
        size_cm: {width: [80, 120], height: [80, 120], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        rooms: ["teacher's workroom"]
      - type: workroom notice board
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: ["teacher's workroom"]
      - type: rolling whiteboard
        size_cm: {width: [115, 135], height: [120, 140], depth: [50, 60]}
        placement: "floor_wall"
        shape: screen
        rooms: [classroom]
      - type: pencil
        size_cm: {width: [0.7, 1.2], height: [0.7, 1.2], depth: [12, 15]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 4]
        rooms: [classroom]
      - type: text marker
        size_cm: {width: [2.5, 3.5], height: [1.5, 2.5], depth: [9, 11]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [classroom]
      - type: children's chair
        size_cm: {width: [26, 31], height: [47, 55], depth: [26, 31]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 6]
        rooms: [classroom]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [classroom]
      - type: retro desktop computer
        size_cm: {width: [38, 46], height: [36, 44], depth: [45, 55]}
        placement: "on_surface"
        shape: screen
        rooms: [teacher's workroom]
      - type: coffee press
        size_cm: {width: [14, 18], height: [24, 30], depth: [10, 13]}
        placement: "on_surface"
        shape: bottle
        rooms: [teacher's workroom]
      - type: student chair with writing tablet
        size_cm: {width: [56, 68], height: [72, 88], depth: [61, 75]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        rooms: [classroom]
  laboratory:
    rooms: [laboratory, clean room, supply room]
    objects:
      - type: lab bench
        size_cm: {width: [150, 360], height: [90, 95], depth: [75, 90]}
        placement: floor_middle
        shape: counter
        quantity: [2, 6]
        holds: [compound microscope, beaker set, erlenmeyer flask, test tube rack, bunsen burner, benchtop centrifuge, analytical balance, hot plate stirrer, pipette stand, lab notebook, petri dish stack, medicine bottle]
        rooms: [laboratory]
        materials: [granite, resin]
      - type: wall lab bench
        size_cm: {width: [150, 300], height: [90, 95], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        quantity: [1, 3]
        holds: [compound microscope, beaker set, erlenmeyer flask, test tube rack, benchtop centrifuge, analytical balance, reagent bottle, lab notebook]
        rooms: [laboratory]
        materials: [resin]
      - type: lab stool
        size_cm: {width: [35, 40], height: [60, 80], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        quantity: [4, 16]
        relation: {kind: around, of: lab bench}
        rooms: [laboratory]
      - type: fume hood
        size_cm: {width: [120, 180], height: [230, 250], depth: [80, 95]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [beaker set, erlenmeyer flask, hot plate stirrer]
        rooms: [laboratory]
        materials: [stainless steel, glass]
      - type: lab refrigerator
        size_cm: {width: [60, 70], height: [170, 190], depth: [65, 75]}
        placement: floor_wall
        shape: cabinet
        rooms: [laboratory]
      - type: biosafety cabinet
        size_cm: {width: [130, 190], height: [200, 220], depth: [75, 85]}
        placement: floor_wall
        shape: cabinet
        holds: [test tube rack, pipette stand, petri dish stack]
        rooms: [laboratory]
      - type: chemical storage cabinet
        size_cm: {width: [90, 110], height: [160, 180], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [reagent bottle]
        rooms: [laboratory]
        colors: [yellow]
      - type: emergency eyewash station
        size_cm: {width: [40, 50], height: [100, 110], depth: [30, 40]}
        placement: floor_wall
        shape: machine
        rooms: [laboratory]
      - type: safety shower
        size_cm: {width: [60, 70], height: [220, 230], depth: [60, 70]}
        placement: floor_corner
        shape: lamp
        rooms: [laboratory]
      - type: lab coat hook rack
        size_cm: {width: [60, 100], height: [15, 20], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [laboratory]
      - type: periodic table wall chart
        size_cm: {width: [90, 120], height: [60, 80], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [laboratory]
      - type: lab safety sign
        size_cm: {width: [30, 40], height: [30, 40], depth: [0.5, 0.5]}
        placement: wall
        shape: sign
        quantity: [2, 4]
        rooms: [laboratory]
      - type: glassware drying rack
        size_cm: {width: [45, 60], height: [60, 80], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [laboratory]
      - type: compound microscope
        size_cm: {width: [20, 30], height: [35, 45], depth: [20, 30]}
        placement: on_surface
        shape: machine
        quantity: [1, 12]
        rooms: [laboratory]
      - type: beaker set
        size_cm: {width: [15, 30], height: [10, 20], depth: [10, 15]}
        placement: on_surface
        shape: bottle
        quantity: [1, 12]
        rooms: [laboratory]
      - type: erlenmeyer flask
        size_cm: {width: [8, 12], height: [15, 22], depth: [8, 12]}
        placement: on_surface
        shape: bottle
        quantity: [2, 20]
        rooms: [laboratory]
      - type: test tube rack
        size_cm: {width: [20, 30], height: [10, 15], depth: [8, 10]}
        placement: on_surface
        shape: rack
        quantity: [1, 12]
        rooms: [laboratory]
      - type: bunsen burner
        size_cm: {width: [10, 12], height: [15, 18], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [laboratory]
      - type: benchtop centrifuge
        size_cm: {width: [30, 40], height: [25, 35], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [laboratory]
      - type: analytical balance
        size_cm: {width: [20, 25], height: [30, 35], depth: [35, 40]}
        placement: on_surface
        shape: machine
        rooms: [laboratory]
      - type: hot plate stirrer
        size_cm: {width: [15, 20], height: [10, 12], depth: [25, 30]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [laboratory]
      - type: pipette stand
        size_cm: {width: [15, 25], height: [30, 40], depth: [10, 15]}
        placement: on_surface
        shape: rack
        quantity: [1, 6]
        rooms: [laboratory]
      - type: reagent bottle
        size_cm: {width: [8, 10], height: [18, 22], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [2, 24]
        rooms: [laboratory]
      - type: lab notebook
        size_cm: {width: [21, 22], height: [2, 2], depth: [28, 29]}
        placement: on_surface
        shape: book
        quantity: [1, 12]
        rooms: [laboratory]
      - type: petri dish stack
        size_cm: {width: [9, 10], height: [5, 15], depth: [9, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [laboratory]
      - type: cleanroom workstation
        size_cm: {width: [120, 180], height: [90, 95], depth: [70, 80]}
        placement: floor_wall
        shape: counter
        holds: [pcr machine]
        rooms: [clean room]
      - type: gowning bench
        size_cm: {width: [100, 150], height: [45, 50], depth: [40, 50]}
        placement: floor_middle
        shape: bench
        rooms: [clean room]
      - type: pcr machine
        size_cm: {width: [25, 35], height: [20, 30], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [clean room]
      - type: lab supply shelving
        size_cm: {width: [90, 120], height: [180, 200], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        holds: [glove box carton, medicine box]
        rooms: [supply room]
      - type: liquid nitrogen dewar
        size_cm: {width: [45, 55], height: [80, 100], depth: [45, 55]}
        placement: floor_middle
        shape: cylinder
        rooms: [supply room]
      - type: glove box carton
        size_cm: {width: [25, 25], height: [13, 13], depth: [13, 13]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [supply room]
      - type: biohazard waste bin
        size_cm: {width: [40, 50], height: [70, 80], depth: [40, 50]}
        placement: floor_corner
        shape: bin
        colors: [red]
      - type: clean room pass-through cabinet
        size_cm: {width: [60, 90], height: [60, 90], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [clean room]
      - type: clean room air shower sign
        size_cm: {width: [30, 40], height: [20, 30], depth: [0.5, 0.5]}
        placement: wall
        shape: sign
        rooms: [clean room]
      - type: supply room cart
        size_cm: {width: [70, 90], height: [90, 100], depth: [45, 55]}
        placement: floor_middle
        shape: rack
        rooms: [supply room]
      - type: supply room safety poster
        size_cm: {width: [45, 60], height: [60, 80], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [supply room]
      - type: medicine bottle
        size_cm: {width: [4, 7], height: [9, 15], depth: [4, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 3]
        rooms: [laboratory]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [supply room]
      - type: medicine box
        size_cm: {width: [9, 13], height: [6, 8], depth: [3, 5]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [supply room]
  music studio:
    rooms: [music studio, control room, vocal booth]
    objects:
      - type: studio drum kit
        size_cm: {width: [150, 200], height: [110, 150], depth: [120, 150]}
        placement: floor_middle
        shape: box
        rooms: [music studio]
      - type: guitar amp
        size_cm: {width: [50, 75], height: [40, 70], depth: [25, 35]}
        placement: floor_wall
        shape: box
        quantity: [1, 4]
        holds: [drumstick bag, guitar effects pedalboard]
        rooms: [music studio]
      - type: bass amp cabinet
        size_cm: {width: [55, 70], height: [60, 90], depth: [40, 50]}
        placement: floor_wall
        shape: box
        holds: [guitar effects pedalboard]
        rooms: [music studio]
      - type: studio keyboard stand
        size_cm: {width: [100, 140], height: [70, 100], depth: [40, 50]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [synthesizer keyboard, tuning fork box, headphones]
        rooms: [music studio]
      - type: studio upright piano
        size_cm: {width: [140, 150], height: [110, 125], depth: [55, 62]}
        placement: floor_wall
        shape: cabinet
        holds: [sheet music page stack, tuning fork box]
        rooms: [music studio]
      - type: guitar stand rack
        size_cm: {width: [60, 100], height: [80, 100], depth: [40, 50]}
        placement: floor_wall
        shape: rack
        quantity: [1, 2]
        holds: [electric guitar]
        rooms: [music studio]
      - type: microphone stand
        size_cm: {width: [50, 60], height: [100, 180], depth: [50, 60]}
        placement: floor_middle
        shape: lamp
        quantity: [2, 8]
        rooms: [music studio]
      - type: studio stool
        size_cm: {width: [35, 40], height: [60, 75], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        quantity: [2, 4]
        holds: [drumstick bag]
        rooms: [music studio]
      - type: studio music stand
        size_cm: {width: [45, 55], height: [90, 140], depth: [40, 50]}
        placement: floor_middle
        shape: rack
        quantity: [1, 4]
        holds: [sheet music page stack]
        rooms: [music studio]
      - type: studio rug
        size_cm: {width: [150, 250], height: [1, 2], depth: [150, 250]}
        placement: floor_middle
        shape: rug
        rooms: [music studio]
        materials: [wool]
      - type: acoustic foam panel
        size_cm: {width: [60, 60], height: [60, 60], depth: [5, 10]}
        placement: wall
        shape: frame
        quantity: [4, 20]
        rooms: [music studio]
        materials: [felt]
      - type: bass trap
        size_cm: {width: [30, 40], height: [60, 120], depth: [30, 40]}
        placement: wall
        shape: box
        quantity: [2, 4]
        rooms: [music studio]
      - type: guitar wall hook
        size_cm: {width: [10, 12], height: [10, 15], depth: [10, 12]}
        placement: wall
        shape: rack
        quantity: [2, 8]
        rooms: [music studio]
      - type: synthesizer keyboard
        size_cm: {width: [90, 130], height: [10, 15], depth: [30, 40]}
        placement: on_surface
        shape: machine
        rooms: [music studio]
      - type: electric guitar
        size_cm: {width: [35, 40], height: [100, 105], depth: [8, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [music studio]
      - type: sheet music page stack
        size_cm: {width: [21, 30], height: [1, 2], depth: [30, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 12]
        rooms: [music studio]
      - type: drumstick bag
        size_cm: {width: [10, 15], height: [40, 45], depth: [5, 10]}
        placement: on_surface
        shape: bag
        rooms: [music studio]
      - type: guitar effects pedalboard
        size_cm: {width: [50, 60], height: [8, 12], depth: [30, 35]}
        placement: on_surface
        shape: box
        rooms: [music studio]
      - type: tuning fork box
        size_cm: {width: [10, 15], height: [2, 3], depth: [4, 6]}
        placement: on_surface
        shape: box
        rooms: [music studio]
      - type: mixing console desk
        size_cm: {width: [180, 250], height: [90, 100], depth: [90, 110]}
        placement: floor_wall
        shape: desk
        holds: [studio monitor speaker, digital audio mixing surface, audio interface, studio computer monitor, studio headphones, smartphone]
        rooms: [control room]
      - type: producer chair
        size_cm: {width: [60, 70], height: [110, 125], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: mixing console desk}
        rooms: [control room]
      - type: studio monitor speaker
        size_cm: {width: [20, 30], height: [30, 45], depth: [25, 35]}
        placement: on_surface
        shape: box
        quantity: [2, 8]
        rooms: [control room]
      - type: digital audio mixing surface
        size_cm: {width: [80, 120], height: [10, 20], depth: [50, 70]}
        placement: on_surface
        shape: machine
        rooms: [control room]
      - type: audio interface
        size_cm: {width: [20, 30], height: [5, 8], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: [control room]
      - type: studio computer monitor
        size_cm: {width: [60, 70], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: screen
        quantity: [1, 4]
        rooms: [control room]
      - type: rack unit cabinet
        size_cm: {width: [50, 60], height: [60, 120], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        holds: [studio monitor speaker, audio interface, studio headphones, stereo amplifier]
        rooms: [control room]
      - type: studio headphones
        size_cm: {width: [18, 20], height: [20, 22], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [control room]
      - type: vocal microphone with pop filter
        size_cm: {width: [20, 25], height: [30, 40], depth: [20, 25]}
        placement: on_surface
        shape: machine
        rooms: [vocal booth]
      - type: vocal booth stand
        size_cm: {width: [40, 50], height: [90, 110], depth: [40, 50]}
        placement: floor_middle
        shape: table
        holds: [vocal microphone with pop filter]
        rooms: [vocal booth]
      - type: lyric sheet stand
        size_cm: {width: [45, 50], height: [100, 130], depth: [40, 45]}
        placement: floor_middle
        shape: rack
        rooms: [vocal booth]
      - type: studio trash can
        size_cm: {width: [25, 30], height: [40, 50], depth: [25, 30]}
        placement: floor_corner
        shape: bin
      - type: control room acoustic diffuser
        size_cm: {width: [60, 60], height: [60, 60], depth: [10, 15]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [control room]
        materials: [oak]
      - type: vocal booth stool
        size_cm: {width: [35, 40], height: [60, 75], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        rooms: [vocal booth]
      - type: vocal booth foam panel
        size_cm: {width: [60, 60], height: [60, 60], depth: [5, 10]}
        placement: wall
        shape: frame
        quantity: [2, 6]
        rooms: [vocal booth]
        materials: [felt]
      - type: headphones
        size_cm: {width: [17, 21], height: [7, 9], depth: [18, 22]}
        placement: "on_surface"
        shape: box
        rooms: [music studio]
      - type: stereo amplifier
        size_cm: {width: [40, 50], height: [15, 19], depth: [35, 43]}
        placement: "on_surface"
        shape: machine
        rooms: [control room]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [control room]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [vocal booth]
      - type: electric guitar on a stand
        size_cm: {width: [32, 38], height: [99, 121], depth: [29, 35]}
        placement: floor_wall
        shape: rack
        rooms: [music studio]
  operating room:
    rooms: [operating room, scrub room, recovery bay]
    objects:
      - type: operating table
        size_cm: {width: [50, 60], height: [70, 110], depth: [200, 210]}
        placement: floor_middle
        shape: bed
        rooms: [operating room]
        materials: [stainless steel, vinyl]
      - type: anesthesia machine
        size_cm: {width: [60, 80], height: [140, 160], depth: [60, 80]}
        placement: floor_middle
        shape: machine
        holds: [suction canister, iv fluid bag, anesthesia drug tray]
        relation: {kind: near, of: operating table}
        rooms: [operating room]
      - type: instrument back table
        size_cm: {width: [120, 150], height: [85, 95], depth: [60, 75]}
        placement: floor_middle
        shape: table
        holds: [surgical instrument tray, sterile drape pack, scalpel holder, suture kit box, surgical glove box, anesthesia drug tray, medicine bottle]
        rooms: [operating room]
        materials: [stainless steel]
      - type: mayo stand
        size_cm: {width: [50, 60], height: [90, 130], depth: [35, 45]}
        placement: floor_middle
        shape: table
        holds: [surgical instrument tray, scalpel holder]
        relation: {kind: beside, of: operating table}
        rooms: [operating room]
        materials: [stainless steel]
      - type: electrosurgical unit cart
        size_cm: {width: [50, 60], height: [100, 120], depth: [50, 60]}
        placement: floor_middle
        shape: cabinet
        holds: [suction canister]
        rooms: [operating room]
      - type: patient monitor tower
        size_cm: {width: [50, 60], height: [140, 170], depth: [50, 60]}
        placement: floor_middle
        shape: screen
        relation: {kind: near, of: operating table}
        rooms: [operating room]
      - type: surgical supply cabinet
        size_cm: {width: [90, 120], height: [190, 210], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [sterile drape pack, suture kit box, iv fluid bag, surgical glove box, medicine box]
        rooms: [operating room]
        materials: [stainless steel, glass]
      - type: surgeon stool
        size_cm: {width: [45, 55], height: [55, 75], depth: [45, 55]}
        placement: floor_middle
        shape: stool
        quantity: [1, 3]
        relation: {kind: near, of: operating table}
        rooms: [operating room]
      - type: kick bucket
        size_cm: {width: [35, 40], height: [40, 50], depth: [35, 40]}
        placement: floor_middle
        shape: bin
        quantity: [1, 2]
        rooms: [operating room]
        materials: [stainless steel]
      - type: linen hamper stand
        size_cm: {width: [50, 60], height: [80, 90], depth: [50, 60]}
        placement: floor_corner
        shape: basket
        rooms: [operating room]
      - type: mobile surgical light
        size_cm: {width: [60, 80], height: [170, 210], depth: [60, 80]}
        placement: floor_middle
        shape: lamp
        quantity: [1, 2]
        relation: {kind: near, of: operating table}
        rooms: [operating room]
      - type: x-ray viewing box
        size_cm: {width: [40, 90], height: [45, 50], depth: [8, 12]}
        placement: wall
        shape: screen
        rooms: [operating room]
      - type: or wall monitor
        size_cm: {width: [100, 140], height: [60, 85], depth: [5, 8]}
        placement: wall
        shape: screen
        quantity: [1, 2]
        rooms: [operating room]
      - type: or wall clock
        size_cm: {width: [30, 35], height: [30, 35], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [operating room]
      - type: surgical instrument tray
        size_cm: {width: [40, 50], height: [5, 10], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [operating room]
      - type: sterile drape pack
        size_cm: {width: [30, 40], height: [8, 15], depth: [25, 35]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [operating room]
      - type: suction canister
        size_cm: {width: [15, 20], height: [25, 30], depth: [15, 20]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [operating room]
      - type: scalpel holder
        size_cm: {width: [15, 20], height: [2, 3], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [operating room]
      - type: suture kit box
        size_cm: {width: [15, 20], height: [5, 8], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [operating room]
      - type: iv fluid bag
        size_cm: {width: [12, 15], height: [25, 30], depth: [4, 6]}
        placement: on_surface
        shape: bag
        quantity: [1, 12]
        rooms: [operating room]
      - type: surgical glove box
        size_cm: {width: [24, 25], height: [12, 13], depth: [12, 13]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [operating room]
      - type: anesthesia drug tray
        size_cm: {width: [30, 40], height: [5, 8], depth: [20, 25]}
        placement: on_surface
        shape: box
        rooms: [operating room]
      - type: scrub sink
        size_cm: {width: [120, 180], height: [100, 110], depth: [60, 70]}
        placement: floor_wall
        shape: counter
        holds: [surgical cap box, paper towel holder]
        rooms: [scrub room]
        materials: [stainless steel]
      - type: surgical scrub brush dispenser
        size_cm: {width: [20, 25], height: [30, 40], depth: [10, 15]}
        placement: wall
        shape: box
        rooms: [scrub room]
      - type: surgical cap box
        size_cm: {width: [25, 30], height: [15, 20], depth: [12, 15]}
        placement: on_surface
        shape: box
        rooms: [scrub room]
      - type: recovery stretcher
        size_cm: {width: [75, 85], height: [60, 90], depth: [200, 215]}
        placement: floor_middle
        shape: bed
        quantity: [1, 4]
        rooms: [recovery bay]
      - type: privacy screen
        size_cm: {width: [150, 200], height: [170, 180], depth: [40, 50]}
        placement: floor_middle
        shape: frame
        rooms: [recovery bay]
      - type: recovery blanket warmer
        size_cm: {width: [60, 70], height: [90, 160], depth: [60, 70]}
        placement: floor_wall
        shape: cabinet
        holds: [warm blanket stack]
        rooms: [recovery bay]
      - type: warm blanket stack
        size_cm: {width: [40, 50], height: [20, 30], depth: [35, 45]}
        placement: on_surface
        shape: box
        rooms: [recovery bay]
      - type: sharps disposal bin
        size_cm: {width: [35, 45], height: [60, 70], depth: [35, 45]}
        placement: floor_corner
        shape: bin
        colors: [red]
      - type: scrub room gown cabinet
        size_cm: {width: [60, 90], height: [180, 200], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        rooms: [scrub room]
      - type: scrub room step stool
        size_cm: {width: [40, 50], height: [20, 25], depth: [30, 40]}
        placement: floor_middle
        shape: stool
        rooms: [scrub room]
      - type: recovery bay vitals monitor
        size_cm: {width: [30, 40], height: [25, 35], depth: [5, 10]}
        placement: wall
        shape: screen
        quantity: [1, 4]
        rooms: [recovery bay]
      - type: medicine bottle
        size_cm: {width: [4, 7], height: [9, 15], depth: [4, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 3]
        rooms: [operating room]
      - type: medicine box
        size_cm: {width: [9, 13], height: [6, 8], depth: [3, 5]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [operating room]
      - type: towel rack
        size_cm: {width: [50, 65], height: [38, 50], depth: [7, 18]}
        placement: wall
        shape: rack
        rooms: [scrub room]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [scrub room]
  office:
    rooms: [office, break room, copy room]
    objects:
      - type: cubicle workstation
        size_cm: {width: [150, 180], height: [120, 160], depth: [150, 180]}
        placement: floor_middle
        shape: desk
        quantity: [2, 12]
        holds: [desktop pc monitor, office keyboard, ip desk phone, desk stapler, file folder stack, name plate, desk tray organizer, office coffee mug, desk calendar, cordless phone]
        rooms: [office]
        materials: [laminate, felt]
      - type: office desk chair
        size_cm: {width: [60, 70], height: [100, 120], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        quantity: [2, 12]
        relation: {kind: in_front_of, of: cubicle workstation}
        rooms: [office]
      - type: executive desk
        size_cm: {width: [160, 200], height: [75, 76], depth: [80, 100]}
        placement: floor_wall
        shape: desk
        holds: [desktop pc monitor, office keyboard, ip desk phone, desk stapler, file folder stack, name plate, desk tray organizer, office coffee mug, business award plaque, desk calendar, briefcase, standing photo frame]
        rooms: [office]
        materials: [walnut, mahogany]
      - type: executive leather chair
        size_cm: {width: [65, 75], height: [110, 130], depth: [65, 75]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: executive desk}
        rooms: [office]
        materials: [leather]
      - type: mobile pedestal drawer
        size_cm: {width: [40, 45], height: [55, 60], depth: [50, 55]}
        placement: floor_middle
        shape: cabinet
        quantity: [2, 12]
        relation: {kind: beside, of: cubicle workstation}
        rooms: [office]
      - type: office bookcase
        size_cm: {width: [80, 100], height: [180, 200], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [binder set, business award plaque]
        rooms: [office]
      - type: vertical filing cabinet
        size_cm: {width: [40, 50], height: [130, 150], depth: [60, 70]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 4]
        holds: [file folder stack]
        rooms: [office]
      - type: visitor guest chair
        size_cm: {width: [55, 65], height: [80, 90], depth: [55, 60]}
        placement: floor_middle
        shape: chair
        quantity: [1, 4]
        relation: {kind: in_front_of, of: executive desk}
        rooms: [office]
      - type: office potted rubber plant
        size_cm: {width: [40, 60], height: [100, 160], depth: [40, 60]}
        placement: floor_corner
        shape: plant
        quantity: [1, 4]
        rooms: [office]
      - type: coat stand
        size_cm: {width: [40, 50], height: [170, 190], depth: [40, 50]}
        placement: floor_corner
        shape: rack
        rooms: [office]
      - type: company logo wall sign
        size_cm: {width: [100, 200], height: [40, 80], depth: [2, 5]}
        placement: wall
        shape: sign
        rooms: [office]
      - type: framed motivational print
        size_cm: {width: [50, 70], height: [70, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [office]
      - type: office whiteboard
        size_cm: {width: [120, 180], height: [90, 120], depth: [2, 4]}
        placement: wall
        shape: frame
        rooms: [office]
      - type: office wall clock
        size_cm: {width: [30, 40], height: [30, 40], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [office]
      - type: desktop pc monitor
        size_cm: {width: [55, 70], height: [35, 50], depth: [18, 25]}
        placement: on_surface
        shape: screen
        quantity: [1, 4]
        rooms: [office]
      - type: office keyboard
        size_cm: {width: [40, 45], height: [2, 3], depth: [12, 15]}
        placement: on_surface
        shape: box
        rooms: [office]
      - type: ip desk phone
        size_cm: {width: [18, 22], height: [10, 12], depth: [18, 22]}
        placement: on_surface
        shape: machine
        rooms: [office]
      - type: desk stapler
        size_cm: {width: [15, 18], height: [6, 8], depth: [4, 5]}
        placement: on_surface
        shape: box
        rooms: [office]
      - type: file folder stack
        size_cm: {width: [24, 32], height: [5, 15], depth: [30, 35]}
        placement: on_surface
        shape: book
        quantity: [1, 6]
        rooms: [office]
      - type: name plate
        size_cm: {width: [20, 25], height: [6, 8], depth: [5, 7]}
        placement: on_surface
        shape: sign
        rooms: [office]
      - type: desk tray organizer
        size_cm: {width: [25, 35], height: [10, 15], depth: [32, 36]}
        placement: on_surface
        shape: box
        rooms: [office]
      - type: office coffee mug
        size_cm: {width: [8, 10], height: [9, 11], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 24]
        rooms: [office]
      - type: binder set
        size_cm: {width: [25, 40], height: [30, 32], depth: [28, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 12]
        rooms: [office]
      - type: business award plaque
        size_cm: {width: [20, 30], height: [25, 35], depth: [3, 5]}
        placement: on_surface
        shape: frame
        quantity: [1, 6]
        rooms: [office]
      - type: desk calendar
        size_cm: {width: [15, 20], height: [12, 15], depth: [8, 10]}
        placement: on_surface
        shape: frame
        rooms: [office]
      - type: break room table
        size_cm: {width: [80, 120], height: [74, 76], depth: [80, 120]}
        placement: floor_middle
        shape: table
        rooms: [break room]
      - type: break room chair
        size_cm: {width: [42, 48], height: [80, 85], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        relation: {kind: around, of: break room table}
        rooms: [break room]
      - type: break room counter
        size_cm: {width: [150, 250], height: [90, 92], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [office coffee machine, break room microwave, coffee brewer, paper towel holder, small television, cup of coffee on a saucer]
        rooms: [break room]
      - type: break room fridge
        size_cm: {width: [60, 75], height: [170, 185], depth: [65, 75]}
        placement: floor_wall
        shape: cabinet
        rooms: [break room]
      - type: office coffee machine
        size_cm: {width: [30, 45], height: [40, 55], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [break room]
      - type: break room microwave
        size_cm: {width: [45, 50], height: [27, 30], depth: [35, 38]}
        placement: on_surface
        shape: machine
        rooms: [break room]
      - type: multifunction copier
        size_cm: {width: [60, 70], height: [110, 130], depth: [65, 75]}
        placement: floor_wall
        shape: machine
        rooms: [copy room]
      - type: supply cabinet
        size_cm: {width: [90, 100], height: [180, 200], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [printer paper ream]
        rooms: [copy room]
      - type: printer paper ream
        size_cm: {width: [22, 22], height: [5, 5], depth: [30, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [copy room]
      - type: office recycling bin
        size_cm: {width: [30, 40], height: [60, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: break room notice board
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [break room]
      - type: copy room worktable
        size_cm: {width: [120, 160], height: [85, 95], depth: [60, 75]}
        placement: floor_middle
        shape: table
        rooms: [copy room]
      - type: copy room paper shredder
        size_cm: {width: [35, 45], height: [55, 70], depth: [25, 30]}
        placement: floor_corner
        shape: machine
        rooms: [copy room]
      - type: copy room wall shelf
        size_cm: {width: [60, 90], height: [3, 5], depth: [25, 30]}
        placement: wall
        shape: shelf
        rooms: [copy room]
      - type: rolling whiteboard
        size_cm: {width: [115, 135], height: [120, 140], depth: [50, 60]}
        placement: "floor_wall"
        shape: screen
        rooms: [office]
      - type: air conditioning unit
        size_cm: {width: [80, 95], height: [25, 31], depth: [18, 22]}
        placement: wall
        shape: machine
        rooms: [office]
      - type: yucca plant
        size_cm: {width: [95, 115], height: [165, 195], depth: [90, 110]}
        placement: "floor_corner"
        shape: plant
        rooms: [office]
      - type: briefcase
        size_cm: {width: [36, 44], height: [31, 37], depth: [9, 11]}
        placement: "on_surface"
        shape: bag
        rooms: [office]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [office]
      - type: coffee brewer
        size_cm: {width: [12, 15], height: [24, 30], depth: [33, 40]}
        placement: "on_surface"
        shape: machine
        rooms: [break room]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [break room]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [copy room]
      - type: small television
        size_cm: {width: [70, 95], height: [48, 70], depth: [10, 16]}
        placement: "on_surface"
        shape: screen
        rooms: [break room]
      - type: standing photo frame
        size_cm: {width: [12, 16], height: [18, 22], depth: [12, 16]}
        placement: on_surface
        shape: box
        rooms: [office]
      - type: cup of coffee on a saucer
        size_cm: {width: [9, 11], height: [4, 6], depth: [9, 11]}
        placement: on_surface
        shape: bowl
        rooms: [break room]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [office]
  computer room:
    rooms: [computer room, server room]
    objects:
      - type: computer lab desk row
        size_cm: {width: [180, 360], height: [74, 76], depth: [70, 80]}
        placement: floor_middle
        shape: desk
        quantity: [2, 6]
        holds: [lcd monitor, computer keyboard, optical mouse, usb headset, webcam on stand, mouse pad, document holder stand, headphones]
        rooms: [computer room]
        materials: [laminate]
      - type: computer lab chair
        size_cm: {width: [50, 60], height: [85, 100], depth: [50, 60]}
        placement: floor_middle
        shape: chair
        quantity: [6, 24]
        relation: {kind: in_front_of, of: computer lab desk row}
        rooms: [computer room]
      - type: instructor workstation
        size_cm: {width: [120, 160], height: [74, 76], depth: [70, 80]}
        placement: floor_wall
        shape: desk
        holds: [lcd monitor, computer keyboard, optical mouse, external hard drive, webcam on stand, mouse pad, computer room desk lamp, retro desktop computer]
        rooms: [computer room]
      - type: instructor chair
        size_cm: {width: [55, 65], height: [95, 110], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: instructor workstation}
        rooms: [computer room]
      - type: network printer station
        size_cm: {width: [60, 80], height: [90, 110], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        holds: [laser printer]
        rooms: [computer room]
      - type: laptop charging cart
        size_cm: {width: [70, 90], height: [100, 110], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [computer room]
      - type: short-throw wall projector
        size_cm: {width: [35, 45], height: [10, 15], depth: [30, 40]}
        placement: wall
        shape: machine
        rooms: [computer room]
      - type: interactive smartboard
        size_cm: {width: [160, 200], height: [100, 120], depth: [8, 12]}
        placement: wall
        shape: screen
        rooms: [computer room]
      - type: computer lab rules poster
        size_cm: {width: [45, 60], height: [60, 80], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [computer room]
      - type: wall network jack panel
        size_cm: {width: [10, 30], height: [10, 15], depth: [3, 5]}
        placement: wall
        shape: box
        quantity: [1, 4]
        rooms: [computer room]
      - type: desktop computer tower
        size_cm: {width: [18, 22], height: [38, 45], depth: [40, 45]}
        placement: floor_middle
        shape: machine
        quantity: [6, 24]
        relation: {kind: beside, of: computer lab desk row}
        rooms: [computer room]
      - type: lcd monitor
        size_cm: {width: [50, 60], height: [35, 45], depth: [18, 22]}
        placement: on_surface
        shape: screen
        quantity: [6, 30]
        rooms: [computer room]
      - type: computer keyboard
        size_cm: {width: [42, 45], height: [2, 3], depth: [13, 15]}
        placement: on_surface
        shape: box
        quantity: [6, 30]
        rooms: [computer room]
      - type: optical mouse
        size_cm: {width: [6, 7], height: [3, 4], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [6, 30]
        rooms: [computer room]
      - type: usb headset
        size_cm: {width: [16, 20], height: [18, 22], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 30]
        rooms: [computer room]
      - type: laser printer
        size_cm: {width: [35, 45], height: [25, 35], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [computer room]
      - type: external hard drive
        size_cm: {width: [8, 12], height: [2, 3], depth: [12, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [computer room]
      - type: webcam on stand
        size_cm: {width: [8, 10], height: [15, 20], depth: [8, 10]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [computer room]
      - type: mouse pad
        size_cm: {width: [22, 25], height: [0.3, 0.3], depth: [18, 20]}
        placement: on_surface
        shape: rug
        quantity: [6, 30]
        rooms: [computer room]
      - type: document holder stand
        size_cm: {width: [25, 30], height: [25, 35], depth: [10, 15]}
        placement: on_surface
        shape: rack
        quantity: [1, 24]
        rooms: [computer room]
      - type: computer room desk lamp
        size_cm: {width: [15, 20], height: [35, 45], depth: [15, 20]}
        placement: on_surface
        shape: lamp
        rooms: [computer room]
      - type: server rack cabinet
        size_cm: {width: [60, 80], height: [200, 220], depth: [100, 120]}
        placement: floor_wall
        shape: cabinet
        quantity: [2, 8]
        holds: [network switch, rack console monitor]
        rooms: [server room]
        materials: [powder-coated steel]
      - type: ups battery unit
        size_cm: {width: [40, 50], height: [60, 90], depth: [60, 70]}
        placement: floor_wall
        shape: machine
        rooms: [server room]
      - type: precision air conditioner
        size_cm: {width: [80, 100], height: [190, 200], depth: [80, 90]}
        placement: floor_wall
        shape: machine
        rooms: [server room]
      - type: network switch
        size_cm: {width: [44, 44], height: [4, 5], depth: [30, 40]}
        placement: on_surface
        shape: machine
        quantity: [1, 8]
        rooms: [server room]
      - type: rack console monitor
        size_cm: {width: [44, 44], height: [4, 5], depth: [50, 60]}
        placement: on_surface
        shape: screen
        rooms: [server room]
      - type: cable management tray
        size_cm: {width: [60, 120], height: [10, 15], depth: [15, 25]}
        placement: wall
        shape: rack
        rooms: [server room]
      - type: cable raceway box
        size_cm: {width: [30, 60], height: [10, 15], depth: [30, 60]}
        placement: floor_corner
        shape: box
      - type: air conditioning unit
        size_cm: {width: [80, 95], height: [25, 31], depth: [18, 22]}
        placement: wall
        shape: machine
        rooms: [computer room, server room]
      - type: headphones
        size_cm: {width: [17, 21], height: [7, 9], depth: [18, 22]}
        placement: "on_surface"
        shape: box
        rooms: [computer room]
      - type: retro desktop computer
        size_cm: {width: [38, 46], height: [36, 44], depth: [45, 55]}
        placement: "on_surface"
        shape: screen
        rooms: [computer room]
  warehouse:
    rooms: [warehouse, loading dock, shipping office]
    objects:
      - type: pallet rack
        size_cm: {width: [240, 300], height: [220, 300], depth: [90, 110]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 8]
        holds: [corrugated box]
        rooms: [warehouse]
        materials: [powder-coated steel]
      - type: pallet of boxes
        size_cm: {width: [100, 120], height: [100, 180], depth: [80, 120]}
        placement: floor_middle
        shape: box
        quantity: [2, 12]
        rooms: [warehouse]
        materials: [cardboard]
      - type: forklift
        size_cm: {width: [100, 120], height: [200, 220], depth: [200, 300]}
        placement: floor_middle
        shape: machine
        quantity: [1, 2]
        rooms: [warehouse]
        colors: [yellow, orange]
      - type: hand pallet truck
        size_cm: {width: [55, 70], height: [120, 130], depth: [150, 160]}
        placement: floor_middle
        shape: machine
        quantity: [1, 3]
        rooms: [warehouse]
      - type: rolling warehouse ladder
        size_cm: {width: [70, 90], height: [180, 300], depth: [120, 200]}
        placement: floor_middle
        shape: rack
        quantity: [1, 2]
        rooms: [warehouse]
      - type: packing station table
        size_cm: {width: [150, 200], height: [85, 95], depth: [75, 90]}
        placement: floor_wall
        shape: table
        quantity: [1, 3]
        holds: [tape gun dispenser, stretch wrap roll, packing peanuts bag, shipping label printer, handheld inventory scanner, bubble wrap roll, corrugated box, box cutter]
        rooms: [warehouse]
        materials: [plywood]
      - type: wire mesh storage cage
        size_cm: {width: [150, 300], height: [200, 250], depth: [100, 200]}
        placement: floor_wall
        shape: rack
        rooms: [warehouse]
      - type: cardboard box stack
        size_cm: {width: [40, 80], height: [40, 150], depth: [40, 60]}
        placement: floor_corner
        shape: box
        quantity: [2, 8]
        rooms: [warehouse]
        materials: [cardboard]
      - type: plastic storage bin shelving
        size_cm: {width: [90, 120], height: [180, 200], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 4]
        holds: [stretch wrap roll, small parts bin]
        rooms: [warehouse]
      - type: industrial fan
        size_cm: {width: [70, 100], height: [120, 160], depth: [40, 60]}
        placement: floor_corner
        shape: machine
        rooms: [warehouse]
      - type: warehouse aisle marker sign
        size_cm: {width: [50, 80], height: [30, 50], depth: [1, 3]}
        placement: wall
        shape: sign
        quantity: [2, 8]
        rooms: [warehouse]
      - type: fire extinguisher cabinet
        size_cm: {width: [30, 40], height: [60, 80], depth: [15, 25]}
        placement: wall
        shape: cabinet
        quantity: [1, 3]
        rooms: [warehouse]
      - type: warehouse safety poster
        size_cm: {width: [45, 60], height: [60, 90], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [warehouse]
      - type: wall pack light
        size_cm: {width: [30, 40], height: [20, 30], depth: [15, 20]}
        placement: wall
        shape: lamp
        quantity: [2, 8]
        rooms: [warehouse]
      - type: tape gun dispenser
        size_cm: {width: [20, 25], height: [15, 20], depth: [10, 12]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [warehouse]
      - type: stretch wrap roll
        size_cm: {width: [10, 12], height: [45, 50], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [warehouse]
      - type: packing peanuts bag
        size_cm: {width: [40, 50], height: [50, 60], depth: [20, 30]}
        placement: on_surface
        shape: bag
        quantity: [1, 6]
        rooms: [warehouse]
      - type: shipping label printer
        size_cm: {width: [15, 20], height: [15, 20], depth: [20, 25]}
        placement: on_surface
        shape: machine
        rooms: [warehouse]
      - type: handheld inventory scanner
        size_cm: {width: [7, 9], height: [15, 20], depth: [12, 15]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [warehouse]
      - type: small parts bin
        size_cm: {width: [10, 20], height: [10, 15], depth: [20, 40]}
        placement: on_surface
        shape: bin
        quantity: [4, 30]
        rooms: [warehouse]
      - type: bubble wrap roll
        size_cm: {width: [30, 60], height: [30, 60], depth: [30, 60]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [warehouse]
      - type: corrugated box
        size_cm: {width: [30, 50], height: [20, 40], depth: [25, 40]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [warehouse]
      - type: box cutter
        size_cm: {width: [15, 18], height: [2, 3], depth: [3, 4]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [warehouse]
      - type: dock leveler plate
        size_cm: {width: [180, 200], height: [5, 15], depth: [200, 250]}
        placement: floor_middle
        shape: box
        rooms: [loading dock]
      - type: loading dock bumper
        size_cm: {width: [25, 30], height: [25, 50], depth: [10, 15]}
        placement: wall
        shape: box
        quantity: [2, 4]
        rooms: [loading dock]
      - type: roll cage trolley
        size_cm: {width: [70, 80], height: [170, 180], depth: [80, 90]}
        placement: floor_middle
        shape: rack
        quantity: [1, 4]
        holds: [dock shipping box]
        rooms: [loading dock]
      - type: shipping desk
        size_cm: {width: [120, 150], height: [74, 76], depth: [60, 75]}
        placement: floor_wall
        shape: desk
        holds: [shipping manifest clipboard, cordless phone]
        rooms: [shipping office]
      - type: shipping office chair
        size_cm: {width: [55, 65], height: [95, 110], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: shipping desk}
        rooms: [shipping office]
      - type: shipping manifest clipboard
        size_cm: {width: [23, 23], height: [2, 2], depth: [32, 32]}
        placement: on_surface
        shape: book
        rooms: [shipping office]
      - type: warehouse dumpster bin
        size_cm: {width: [120, 180], height: [110, 130], depth: [80, 100]}
        placement: floor_corner
        shape: bin
      - type: loading dock pallet stack
        size_cm: {width: [100, 120], height: [15, 60], depth: [80, 120]}
        placement: floor_middle
        shape: box
        rooms: [loading dock]
      - type: loading dock ramp sign
        size_cm: {width: [50, 80], height: [30, 50], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [loading dock]
      - type: dock shipping box
        size_cm: {width: [30, 60], height: [20, 40], depth: [30, 50]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [loading dock]
      - type: shipping office filing cabinet
        size_cm: {width: [40, 50], height: [100, 130], depth: [60, 65]}
        placement: floor_wall
        shape: cabinet
        rooms: [shipping office]
      - type: shipping schedule board
        size_cm: {width: [90, 120], height: [60, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [shipping office]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [warehouse, loading dock]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [warehouse]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [warehouse]
      - type: fluorescent strip
        size_cm: {width: [50, 60], height: [7, 9], depth: [8, 10]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [warehouse]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [shipping office]
  greenhouse:
    rooms: [greenhouse, potting shed]
    objects:
      - type: greenhouse potting bench
        size_cm: {width: [120, 180], height: [85, 95], depth: [60, 75]}
        placement: floor_wall
        shape: table
        quantity: [1, 2]
        holds: [seedling tray, terracotta plant pot, plant mister, garden trowel, potting soil bag, plant label pack]
        rooms: [greenhouse]
        materials: [cedar, galvanized steel]
      - type: staging bench
        size_cm: {width: [150, 300], height: [75, 85], depth: [90, 120]}
        placement: floor_middle
        shape: table
        quantity: [2, 6]
        holds: [seedling tray, terracotta plant pot, potted herb, cactus pot, orchid growing pot, potted tulips]
        rooms: [greenhouse]
        materials: [galvanized steel]
      - type: tiered greenhouse shelving
        size_cm: {width: [100, 150], height: [150, 180], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 4]
        holds: [seedling tray, terracotta plant pot, potted herb, cactus pot, orchid growing pot, plant mister, bonsai tree]
        rooms: [greenhouse]
        materials: [aluminum]
      - type: raised garden bed
        size_cm: {width: [120, 240], height: [50, 80], depth: [60, 120]}
        placement: floor_middle
        shape: box
        quantity: [1, 4]
        holds: [potting soil bag]
        rooms: [greenhouse]
        materials: [cedar]
      - type: hanging basket rail
        size_cm: {width: [150, 300], height: [10, 20], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [greenhouse]
      - type: tomato vine in cage
        size_cm: {width: [40, 60], height: [120, 180], depth: [40, 60]}
        placement: floor_middle
        shape: plant
        quantity: [2, 10]
        rooms: [greenhouse]
      - type: potted lemon tree
        size_cm: {width: [50, 70], height: [120, 180], depth: [50, 70]}
        placement: floor_corner
        shape: plant
        quantity: [1, 3]
        rooms: [greenhouse]
      - type: rain water barrel
        size_cm: {width: [50, 60], height: [90, 110], depth: [50, 60]}
        placement: floor_corner
        shape: cylinder
        rooms: [greenhouse]
        materials: [plastic]
      - type: hose reel cart
        size_cm: {width: [50, 60], height: [80, 90], depth: [45, 55]}
        placement: floor_middle
        shape: machine
        rooms: [greenhouse]
      - type: compost bin
        size_cm: {width: [60, 80], height: [80, 100], depth: [60, 80]}
        placement: floor_corner
        shape: bin
        rooms: [greenhouse]
      - type: wheeled garden cart
        size_cm: {width: [60, 70], height: [60, 80], depth: [100, 120]}
        placement: floor_middle
        shape: basket
        rooms: [greenhouse]
      - type: shade cloth
        size_cm: {width: [200, 400], height: [100, 200], depth: [1, 2]}
        placement: wall
        shape: frame
        rooms: [greenhouse]
      - type: greenhouse thermometer
        size_cm: {width: [8, 10], height: [25, 30], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [greenhouse]
      - type: grow light fixture
        size_cm: {width: [100, 150], height: [5, 10], depth: [20, 30]}
        placement: wall
        shape: lamp
        quantity: [2, 6]
        rooms: [greenhouse]
      - type: hanging fern basket
        size_cm: {width: [30, 40], height: [30, 45], depth: [30, 40]}
        placement: wall
        shape: plant
        quantity: [2, 8]
        rooms: [greenhouse]
      - type: seedling tray
        size_cm: {width: [28, 28], height: [5, 8], depth: [53, 53]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [greenhouse]
      - type: terracotta plant pot
        size_cm: {width: [10, 25], height: [10, 25], depth: [10, 25]}
        placement: on_surface
        shape: plant
        quantity: [4, 30]
        rooms: [greenhouse]
      - type: potted herb
        size_cm: {width: [12, 15], height: [15, 30], depth: [12, 15]}
        placement: on_surface
        shape: plant
        quantity: [2, 24]
        rooms: [greenhouse]
      - type: cactus pot
        size_cm: {width: [10, 20], height: [15, 35], depth: [10, 20]}
        placement: on_surface
        shape: plant
        quantity: [2, 20]
        rooms: [greenhouse]
      - type: orchid growing pot
        size_cm: {width: [15, 20], height: [40, 60], depth: [15, 20]}
        placement: on_surface
        shape: plant
        quantity: [2, 20]
        rooms: [greenhouse]
      - type: plant mister
        size_cm: {width: [8, 10], height: [25, 30], depth: [6, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [greenhouse]
      - type: garden trowel
        size_cm: {width: [8, 10], height: [3, 5], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [greenhouse]
      - type: potting soil bag
        size_cm: {width: [35, 45], height: [10, 15], depth: [55, 65]}
        placement: on_surface
        shape: bag
        quantity: [1, 8]
        rooms: [greenhouse]
      - type: plant label pack
        size_cm: {width: [5, 6], height: [12, 15], depth: [2, 3]}
        placement: on_surface
        shape: box
        rooms: [greenhouse]
      - type: garden tool wall rack
        size_cm: {width: [60, 120], height: [60, 100], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [potting shed]
      - type: shed workbench
        size_cm: {width: [120, 150], height: [85, 95], depth: [50, 60]}
        placement: floor_wall
        shape: table
        holds: [fertilizer bag, pruning saw, hand saw]
        rooms: [potting shed]
      - type: fertilizer bag
        size_cm: {width: [30, 40], height: [40, 50], depth: [15, 20]}
        placement: on_surface
        shape: bag
        quantity: [1, 8]
        rooms: [potting shed]
      - type: pruning saw
        size_cm: {width: [35, 45], height: [3, 5], depth: [10, 12]}
        placement: on_surface
        shape: box
        rooms: [potting shed]
      - type: greenhouse watering can
        size_cm: {width: [35, 50], height: [25, 35], depth: [15, 20]}
        placement: floor_middle
        shape: bottle
        quantity: [1, 3]
        materials: [galvanized steel]
      - type: potting shed shelving
        size_cm: {width: [80, 120], height: [150, 180], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        rooms: [potting shed]
      - type: potting shed sack trolley
        size_cm: {width: [45, 55], height: [110, 120], depth: [45, 60]}
        placement: floor_middle
        shape: rack
        rooms: [potting shed]
      - type: garden wheelbarrow
        size_cm: {width: [160, 175], height: [54, 60], depth: [56, 64]}
        placement: "floor_middle"
        shape: basket
        rooms: [greenhouse]
      - type: garden hose reel
        size_cm: {width: [31, 37], height: [42, 50], depth: [25, 30]}
        placement: "floor_corner"
        shape: cylinder
        rooms: [greenhouse]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [greenhouse]
      - type: spider plant
        size_cm: {width: [55, 66], height: [34, 60], depth: [55, 66]}
        placement: "floor_corner"
        shape: plant
        rooms: [greenhouse]
      - type: bonsai tree
        size_cm: {width: [38, 48], height: [38, 48], depth: [32, 40]}
        placement: "on_surface"
        shape: plant
        rooms: [greenhouse]
      - type: potted tulips
        size_cm: {width: [30, 38], height: [33, 45], depth: [24, 46]}
        placement: "on_surface"
        shape: plant
        rooms: [greenhouse]
      - type: plant box
        size_cm: {width: [62, 76], height: [33, 41], depth: [25, 31]}
        placement: "floor_wall"
        shape: plant
        rooms: [potting shed]
      - type: flower box
        size_cm: {width: [50, 60], height: [17, 21], depth: [14, 18]}
        placement: "floor_wall"
        shape: plant
        rooms: [potting shed]
      - type: hand saw
        size_cm: {width: [55, 68], height: [1.5, 3], depth: [15, 19]}
        placement: "on_surface"
        shape: box
        rooms: [potting shed]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [greenhouse]
  dental office:
    rooms: [dental office, sterilization room, waiting area]
    objects:
      - type: dental patient chair
        size_cm: {width: [70, 80], height: [90, 130], depth: [170, 190]}
        placement: floor_middle
        shape: chair
        rooms: [dental office]
        materials: [vinyl]
      - type: dental operator stool
        size_cm: {width: [45, 55], height: [55, 70], depth: [45, 55]}
        placement: floor_middle
        shape: stool
        relation: {kind: beside, of: dental patient chair}
        rooms: [dental office]
      - type: dental assistant stool
        size_cm: {width: [45, 55], height: [60, 80], depth: [45, 55]}
        placement: floor_middle
        shape: stool
        relation: {kind: beside, of: dental patient chair}
        rooms: [dental office]
      - type: dental delivery cart
        size_cm: {width: [45, 60], height: [80, 100], depth: [35, 45]}
        placement: floor_middle
        shape: cabinet
        holds: [dental handpiece holder, dental instrument tray, curing light, intraoral camera dock]
        relation: {kind: near, of: dental patient chair}
        rooms: [dental office]
      - type: dental x-ray unit
        size_cm: {width: [40, 60], height: [40, 60], depth: [30, 60]}
        placement: wall
        shape: machine
        rooms: [dental office]
      - type: dental cabinetry counter
        size_cm: {width: [150, 300], height: [90, 92], depth: [55, 60]}
        placement: floor_wall
        shape: counter
        holds: [dental instrument tray, tooth model, mouthwash cup dispenser, dental bib box, curing light, amalgamator, intraoral camera dock, cotton roll dispenser, medicine box]
        rooms: [dental office]
        materials: [laminate, quartz]
      - type: dental light arm
        size_cm: {width: [60, 80], height: [30, 50], depth: [25, 35]}
        placement: wall
        shape: lamp
        relation: {kind: aligned, of: dental patient chair}
        rooms: [dental office]
      - type: patient education monitor
        size_cm: {width: [50, 60], height: [30, 40], depth: [5, 8]}
        placement: wall
        shape: screen
        relation: {kind: facing, of: dental patient chair}
        rooms: [dental office]
      - type: tooth anatomy poster
        size_cm: {width: [45, 60], height: [60, 80], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [dental office]
      - type: dental handpiece holder
        size_cm: {width: [30, 40], height: [8, 12], depth: [15, 20]}
        placement: on_surface
        shape: rack
        rooms: [dental office]
      - type: dental instrument tray
        size_cm: {width: [28, 34], height: [2, 3], depth: [18, 25]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [dental office]
      - type: tooth model
        size_cm: {width: [15, 20], height: [10, 15], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [dental office]
      - type: mouthwash cup dispenser
        size_cm: {width: [8, 10], height: [25, 30], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        rooms: [dental office]
      - type: dental bib box
        size_cm: {width: [25, 35], height: [8, 12], depth: [20, 25]}
        placement: on_surface
        shape: box
        rooms: [dental office]
      - type: curing light
        size_cm: {width: [5, 8], height: [20, 28], depth: [8, 10]}
        placement: on_surface
        shape: machine
        rooms: [dental office]
      - type: amalgamator
        size_cm: {width: [15, 20], height: [10, 15], depth: [20, 25]}
        placement: on_surface
        shape: machine
        rooms: [dental office]
      - type: intraoral camera dock
        size_cm: {width: [10, 15], height: [15, 20], depth: [10, 15]}
        placement: on_surface
        shape: machine
        rooms: [dental office]
      - type: cotton roll dispenser
        size_cm: {width: [10, 12], height: [15, 20], depth: [10, 12]}
        placement: on_surface
        shape: box
        rooms: [dental office]
      - type: autoclave
        size_cm: {width: [45, 60], height: [40, 50], depth: [50, 60]}
        placement: on_surface
        shape: machine
        rooms: [sterilization room]
      - type: sterilization counter
        size_cm: {width: [180, 300], height: [90, 92], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [autoclave, ultrasonic instrument cleaner, sterilization pouch box, paper towel holder]
        rooms: [sterilization room]
        materials: [stainless steel]
      - type: ultrasonic instrument cleaner
        size_cm: {width: [30, 40], height: [25, 30], depth: [20, 25]}
        placement: on_surface
        shape: machine
        rooms: [sterilization room]
      - type: sterilization pouch box
        size_cm: {width: [20, 30], height: [10, 15], depth: [15, 20]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [sterilization room]
      - type: dental waiting chair
        size_cm: {width: [55, 60], height: [80, 90], depth: [55, 60]}
        placement: floor_middle
        shape: chair
        quantity: [4, 10]
        rooms: [waiting area]
      - type: "kids' toy bead maze"
        size_cm: {width: [35, 45], height: [40, 50], depth: [30, 40]}
        placement: floor_middle
        shape: box
        rooms: [waiting area]
      - type: dental brochure holder
        size_cm: {width: [25, 35], height: [30, 40], depth: [5, 8]}
        placement: wall
        shape: rack
        rooms: [waiting area]
      - type: toothbrush sample basket
        size_cm: {width: [20, 25], height: [8, 10], depth: [15, 20]}
        placement: on_surface
        shape: basket
        rooms: [waiting area]
      - type: dental reception counter
        size_cm: {width: [150, 200], height: [105, 110], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [toothbrush sample basket]
        rooms: [waiting area]
      - type: dental waste bin
        size_cm: {width: [30, 35], height: [45, 55], depth: [30, 35]}
        placement: floor_corner
        shape: bin
      - type: sterilization cabinet
        size_cm: {width: [60, 90], height: [180, 200], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        rooms: [sterilization room]
      - type: sterilization room stool
        size_cm: {width: [35, 45], height: [50, 60], depth: [35, 45]}
        placement: floor_middle
        shape: stool
        rooms: [sterilization room]
      - type: sterilization checklist
        size_cm: {width: [21, 30], height: [30, 40], depth: [0.5, 1]}
        placement: wall
        shape: frame
        rooms: [sterilization room]
      - type: medicine box
        size_cm: {width: [9, 13], height: [6, 8], depth: [3, 5]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [dental office]
      - type: air conditioning unit
        size_cm: {width: [80, 95], height: [25, 31], depth: [18, 22]}
        placement: wall
        shape: machine
        rooms: [dental office]
      - type: aquarium
        size_cm: {width: [58, 72], height: [35, 55], depth: [28, 32]}
        placement: "floor_wall"
        shape: box
        rooms: [waiting area]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [waiting area]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [sterilization room]
  "TV studio":
    rooms: [tv studio, control room, green room]
    objects:
      - type: news anchor desk
        size_cm: {width: [200, 350], height: [75, 80], depth: [80, 100]}
        placement: floor_middle
        shape: desk
        holds: [lavalier microphone kit, anchor desk laptop, news script pages, studio coffee mug, guest water glass]
        rooms: [tv studio]
        materials: [acrylic, laminate]
      - type: anchor chair
        size_cm: {width: [60, 70], height: [100, 120], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        quantity: [1, 3]
        relation: {kind: in_front_of, of: news anchor desk}
        rooms: [tv studio]
        materials: [faux leather]
      - type: studio pedestal camera
        size_cm: {width: [70, 90], height: [150, 180], depth: [90, 110]}
        placement: floor_middle
        shape: machine
        quantity: [2, 4]
        relation: {kind: facing, of: news anchor desk}
        rooms: [tv studio]
      - type: camera jib crane
        size_cm: {width: [100, 150], height: [150, 250], depth: [200, 400]}
        placement: floor_middle
        shape: machine
        rooms: [tv studio]
      - type: teleprompter stand
        size_cm: {width: [50, 60], height: [140, 160], depth: [50, 60]}
        placement: floor_middle
        shape: screen
        quantity: [1, 3]
        relation: {kind: facing, of: news anchor desk}
        rooms: [tv studio]
      - type: softbox light stand
        size_cm: {width: [60, 80], height: [150, 220], depth: [60, 80]}
        placement: floor_middle
        shape: lamp
        quantity: [2, 6]
        rooms: [tv studio]
      - type: talk show sofa
        size_cm: {width: [180, 220], height: [80, 90], depth: [80, 90]}
        placement: floor_middle
        shape: sofa
        rooms: [tv studio]
        materials: [velvet]
      - type: talk show coffee table
        size_cm: {width: [90, 120], height: [40, 45], depth: [50, 60]}
        placement: floor_middle
        shape: table
        holds: [studio coffee mug, guest water glass, decorative studio plant]
        relation: {kind: in_front_of, of: talk show sofa}
        rooms: [tv studio]
      - type: green screen backdrop
        size_cm: {width: [300, 500], height: [220, 300], depth: [50, 100]}
        placement: floor_wall
        shape: frame
        rooms: [tv studio]
      - type: studio monitor on stand
        size_cm: {width: [60, 80], height: [140, 170], depth: [40, 50]}
        placement: floor_middle
        shape: screen
        quantity: [1, 3]
        rooms: [tv studio]
      - type: studio fresnel light bar
        size_cm: {width: [150, 300], height: [20, 30], depth: [15, 25]}
        placement: wall
        shape: lamp
        quantity: [1, 3]
        rooms: [tv studio]
      - type: studio video wall
        size_cm: {width: [300, 500], height: [150, 250], depth: [10, 15]}
        placement: wall
        shape: screen
        rooms: [tv studio]
      - type: on air light
        size_cm: {width: [40, 60], height: [15, 20], depth: [8, 12]}
        placement: wall
        shape: sign
        rooms: [tv studio]
      - type: studio wall clock
        size_cm: {width: [30, 40], height: [30, 40], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [tv studio]
      - type: lavalier microphone kit
        size_cm: {width: [10, 15], height: [5, 8], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [tv studio]
      - type: anchor desk laptop
        size_cm: {width: [33, 36], height: [2, 3], depth: [23, 25]}
        placement: on_surface
        shape: screen
        quantity: [1, 4]
        rooms: [tv studio]
      - type: news script pages
        size_cm: {width: [21, 22], height: [1, 2], depth: [28, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 6]
        rooms: [tv studio]
      - type: studio coffee mug
        size_cm: {width: [8, 10], height: [9, 11], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [tv studio]
      - type: guest water glass
        size_cm: {width: [7, 8], height: [12, 14], depth: [7, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [tv studio]
      - type: decorative studio plant
        size_cm: {width: [15, 20], height: [25, 40], depth: [15, 20]}
        placement: on_surface
        shape: plant
        quantity: [1, 4]
        rooms: [tv studio]
      - type: production switcher desk
        size_cm: {width: [200, 300], height: [90, 95], depth: [90, 110]}
        placement: floor_wall
        shape: desk
        holds: [vision mixer panel, broadcast audio mixer, talkback intercom panel]
        rooms: [control room]
      - type: production chair
        size_cm: {width: [60, 70], height: [100, 120], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        relation: {kind: in_front_of, of: production switcher desk}
        rooms: [control room]
      - type: multiview monitor wall
        size_cm: {width: [200, 400], height: [100, 200], depth: [10, 15]}
        placement: wall
        shape: screen
        rooms: [control room]
      - type: vision mixer panel
        size_cm: {width: [60, 100], height: [10, 15], depth: [30, 40]}
        placement: on_surface
        shape: machine
        rooms: [control room]
      - type: broadcast audio mixer
        size_cm: {width: [60, 100], height: [10, 15], depth: [40, 50]}
        placement: on_surface
        shape: machine
        rooms: [control room]
      - type: talkback intercom panel
        size_cm: {width: [20, 30], height: [10, 15], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: [control room]
      - type: green room couch
        size_cm: {width: [180, 220], height: [80, 90], depth: [80, 90]}
        placement: floor_wall
        shape: sofa
        rooms: [green room]
      - type: makeup station table
        size_cm: {width: [100, 150], height: [75, 78], depth: [45, 55]}
        placement: floor_wall
        shape: desk
        holds: [lighted vanity mirror, makeup brush set, hair brush, lipstick]
        rooms: [green room]
      - type: lighted vanity mirror
        size_cm: {width: [50, 70], height: [60, 80], depth: [10, 15]}
        placement: on_surface
        shape: mirror
        rooms: [green room]
      - type: makeup brush set
        size_cm: {width: [15, 20], height: [20, 25], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [green room]
      - type: studio cable trunk
        size_cm: {width: [80, 120], height: [60, 80], depth: [50, 60]}
        placement: floor_corner
        shape: box
      - type: control room server rack
        size_cm: {width: [60, 70], height: [120, 200], depth: [80, 100]}
        placement: floor_wall
        shape: cabinet
        rooms: [control room]
      - type: green room coffee table
        size_cm: {width: [80, 110], height: [40, 45], depth: [50, 60]}
        placement: floor_middle
        shape: table
        relation: {kind: in_front_of, of: green room couch}
        rooms: [green room]
      - type: green room wall mirror
        size_cm: {width: [60, 90], height: [80, 120], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [green room]
      - type: track light
        size_cm: {width: [90, 110], height: [12, 16], depth: [15, 19]}
        placement: wall
        shape: lamp
        rooms: [tv studio]
      - type: wall spotlight
        size_cm: {width: [6, 9], height: [11, 15], depth: [8, 12]}
        placement: wall
        shape: lamp
        quantity: [1, 4]
        rooms: [tv studio]
      - type: rolling whiteboard
        size_cm: {width: [115, 135], height: [120, 140], depth: [50, 60]}
        placement: "floor_wall"
        shape: screen
        rooms: [control room]
      - type: hair brush
        size_cm: {width: [16, 22], height: [2, 4], depth: [4, 6]}
        placement: "on_surface"
        shape: box
        rooms: [green room]
      - type: lipstick
        size_cm: {width: [1.5, 2.5], height: [8, 11], depth: [1.5, 2.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [green room]
  meeting room:
    rooms: [meeting room, coffee corner]
    objects:
      - type: rectangular meeting table
        size_cm: {width: [180, 300], height: [74, 76], depth: [90, 120]}
        placement: floor_middle
        shape: table
        holds: [conference speakerphone, meeting notepad, water bottle glass, hdmi cable hub, laptop on table, portable projector, cordless phone]
        rooms: [meeting room]
        materials: [oak, white oak, laminate]
      - type: meeting chair
        size_cm: {width: [55, 65], height: [85, 100], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        quantity: [4, 12]
        relation: {kind: around, of: rectangular meeting table}
        rooms: [meeting room]
        materials: [faux leather, wool]
      - type: presentation cart
        size_cm: {width: [60, 80], height: [90, 110], depth: [45, 55]}
        placement: floor_middle
        shape: table
        holds: [portable projector]
        rooms: [meeting room]
      - type: credenza storage
        size_cm: {width: [150, 200], height: [75, 80], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [video bar camera, water bottle glass, whiteboard eraser and markers]
        rooms: [meeting room]
      - type: mobile whiteboard
        size_cm: {width: [150, 180], height: [180, 200], depth: [50, 60]}
        placement: floor_middle
        shape: frame
        holds: [whiteboard eraser and markers]
        rooms: [meeting room]
      - type: flipchart easel
        size_cm: {width: [70, 80], height: [180, 200], depth: [60, 70]}
        placement: floor_middle
        shape: frame
        rooms: [meeting room]
      - type: meeting room plant
        size_cm: {width: [40, 60], height: [100, 150], depth: [40, 60]}
        placement: floor_corner
        shape: plant
        rooms: [meeting room]
      - type: meeting room coat stand
        size_cm: {width: [40, 50], height: [170, 185], depth: [40, 50]}
        placement: floor_corner
        shape: rack
        rooms: [meeting room]
      - type: meeting room floor lamp
        size_cm: {width: [30, 40], height: [150, 170], depth: [30, 40]}
        placement: floor_corner
        shape: lamp
        rooms: [meeting room]
      - type: wall-mounted display
        size_cm: {width: [140, 190], height: [80, 110], depth: [5, 8]}
        placement: wall
        shape: screen
        relation: {kind: facing, of: rectangular meeting table}
        rooms: [meeting room]
      - type: room booking panel
        size_cm: {width: [20, 25], height: [15, 20], depth: [2, 4]}
        placement: wall
        shape: screen
        rooms: [meeting room]
      - type: meeting room artwork
        size_cm: {width: [80, 120], height: [60, 90], depth: [3, 4]}
        placement: wall
        shape: frame
        quantity: [1, 2]
        rooms: [meeting room]
      - type: acoustic felt panel
        size_cm: {width: [60, 120], height: [60, 120], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [meeting room]
        materials: [felt]
      - type: conference speakerphone
        size_cm: {width: [20, 25], height: [5, 7], depth: [20, 25]}
        placement: on_surface
        shape: machine
        rooms: [meeting room]
      - type: video bar camera
        size_cm: {width: [60, 90], height: [8, 10], depth: [8, 10]}
        placement: on_surface
        shape: machine
        rooms: [meeting room]
      - type: meeting notepad
        size_cm: {width: [15, 21], height: [1, 1], depth: [21, 30]}
        placement: on_surface
        shape: book
        quantity: [2, 24]
        rooms: [meeting room]
      - type: water bottle glass
        size_cm: {width: [7, 8], height: [22, 25], depth: [7, 8]}
        placement: on_surface
        shape: bottle
        quantity: [2, 24]
        rooms: [meeting room]
      - type: hdmi cable hub
        size_cm: {width: [15, 20], height: [5, 8], depth: [10, 15]}
        placement: on_surface
        shape: box
        rooms: [meeting room]
      - type: laptop on table
        size_cm: {width: [30, 38], height: [2, 3], depth: [22, 26]}
        placement: on_surface
        shape: screen
        quantity: [1, 16]
        rooms: [meeting room]
      - type: whiteboard eraser and markers
        size_cm: {width: [15, 20], height: [4, 6], depth: [5, 8]}
        placement: on_surface
        shape: box
        rooms: [meeting room]
      - type: portable projector
        size_cm: {width: [25, 35], height: [8, 12], depth: [20, 30]}
        placement: on_surface
        shape: machine
        rooms: [meeting room]
      - type: coffee corner counter
        size_cm: {width: [90, 150], height: [90, 92], depth: [50, 60]}
        placement: floor_wall
        shape: counter
        holds: [single-serve coffee brewer, cup and saucer stack, cookie plate, sugar and creamer caddy, tea bag box, coffee brewer, creamer, coffee press, cup of coffee on a saucer]
        rooms: [coffee corner]
      - type: single-serve coffee brewer
        size_cm: {width: [20, 30], height: [30, 40], depth: [30, 35]}
        placement: on_surface
        shape: machine
        rooms: [coffee corner]
      - type: cup and saucer stack
        size_cm: {width: [15, 20], height: [10, 20], depth: [15, 20]}
        placement: on_surface
        shape: bowl
        rooms: [coffee corner]
      - type: cookie plate
        size_cm: {width: [20, 25], height: [3, 5], depth: [20, 25]}
        placement: on_surface
        shape: bowl
        rooms: [coffee corner]
      - type: sugar and creamer caddy
        size_cm: {width: [15, 20], height: [10, 15], depth: [10, 12]}
        placement: on_surface
        shape: box
        rooms: [coffee corner]
      - type: tea bag box
        size_cm: {width: [15, 20], height: [7, 8], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [coffee corner]
      - type: meeting room bin
        size_cm: {width: [25, 30], height: [40, 50], depth: [25, 30]}
        placement: floor_corner
        shape: bin
      - type: coffee corner fridge
        size_cm: {width: [50, 60], height: [80, 90], depth: [55, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [coffee corner]
      - type: coffee corner bin
        size_cm: {width: [25, 30], height: [40, 50], depth: [25, 30]}
        placement: floor_corner
        shape: bin
        rooms: [coffee corner]
      - type: coffee corner menu sign
        size_cm: {width: [30, 40], height: [40, 50], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [coffee corner]
      - type: air conditioning unit
        size_cm: {width: [80, 95], height: [25, 31], depth: [18, 22]}
        placement: wall
        shape: machine
        rooms: [meeting room]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [meeting room]
      - type: yucca plant
        size_cm: {width: [95, 115], height: [165, 195], depth: [90, 110]}
        placement: "floor_corner"
        shape: plant
        rooms: [meeting room]
      - type: coffee brewer
        size_cm: {width: [12, 15], height: [24, 30], depth: [33, 40]}
        placement: "on_surface"
        shape: machine
        rooms: [coffee corner]
      - type: creamer
        size_cm: {width: [11, 13], height: [8, 10], depth: [7, 9]}
        placement: "on_surface"
        shape: bowl
        rooms: [coffee corner]
      - type: coffee press
        size_cm: {width: [14, 18], height: [24, 30], depth: [10, 13]}
        placement: "on_surface"
        shape: bottle
        rooms: [coffee corner]
      - type: student chair with writing tablet
        size_cm: {width: [56, 68], height: [72, 88], depth: [61, 75]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        rooms: [meeting room]
      - type: cup of coffee on a saucer
        size_cm: {width: [9, 11], height: [4, 6], depth: [9, 11]}
        placement: on_surface
        shape: bowl
        rooms: [coffee corner]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [meeting room]
  school room:
    rooms: [school room, cloak corridor]
    objects:
      - type: wooden school desk
        size_cm: {width: [55, 65], height: [70, 76], depth: [40, 50]}
        placement: floor_middle
        shape: desk
        quantity: [10, 30]
        holds: [student lunch box, exercise book, wooden ruler, reading primer, abacus, paint box, pencil]
        rooms: [school room]
        materials: [oak, pine]
      - type: wooden school chair
        size_cm: {width: [38, 42], height: [78, 82], depth: [40, 45]}
        placement: floor_middle
        shape: chair
        quantity: [10, 30]
        relation: {kind: in_front_of, of: wooden school desk}
        rooms: [school room]
        materials: [oak]
      - type: "teacher's lectern"
        size_cm: {width: [50, 60], height: [110, 120], depth: [40, 50]}
        placement: floor_middle
        shape: desk
        holds: [chalk box, blackboard eraser]
        rooms: [school room]
      - type: schoolmaster desk
        size_cm: {width: [110, 140], height: [74, 78], depth: [60, 70]}
        placement: floor_wall
        shape: desk
        holds: [wooden ruler, chalk box, blackboard eraser, hand bell, pencil sharpener]
        rooms: [school room]
        materials: [oak]
      - type: schoolmaster chair
        size_cm: {width: [45, 52], height: [85, 95], depth: [48, 52]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: schoolmaster desk}
        rooms: [school room]
      - type: reading book shelf
        size_cm: {width: [90, 120], height: [150, 180], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        holds: [student lunch box, reading primer, abacus]
        rooms: [school room]
      - type: pull-down map rack
        size_cm: {width: [120, 150], height: [100, 120], depth: [8, 10]}
        placement: wall
        shape: frame
        rooms: [school room]
      - type: wall chalkboard
        size_cm: {width: [200, 300], height: [100, 120], depth: [3, 5]}
        placement: wall
        shape: frame
        rooms: [school room]
      - type: cursive alphabet banner
        size_cm: {width: [200, 300], height: [20, 30], depth: [0.2, 0.5]}
        placement: wall
        shape: sign
        rooms: [school room]
      - type: classroom flag
        size_cm: {width: [60, 90], height: [40, 60], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [school room]
      - type: school bell
        size_cm: {width: [15, 20], height: [15, 20], depth: [10, 15]}
        placement: wall
        shape: box
        rooms: [school room]
      - type: art supply cabinet
        size_cm: {width: [90, 100], height: [120, 180], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [paint box]
        rooms: [school room]
      - type: school room globe stand
        size_cm: {width: [40, 50], height: [90, 100], depth: [40, 50]}
        placement: floor_middle
        shape: sphere
        rooms: [school room]
      - type: student lunch box
        size_cm: {width: [20, 25], height: [15, 18], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 30]
        rooms: [school room]
      - type: exercise book
        size_cm: {width: [17, 21], height: [1, 1], depth: [21, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 30]
        rooms: [school room]
      - type: wooden ruler
        size_cm: {width: [30, 30], height: [0.5, 0.5], depth: [3, 3]}
        placement: on_surface
        shape: box
        quantity: [1, 30]
        rooms: [school room]
      - type: chalk box
        size_cm: {width: [10, 12], height: [5, 7], depth: [6, 8]}
        placement: on_surface
        shape: box
        rooms: [school room]
      - type: blackboard eraser
        size_cm: {width: [12, 15], height: [3, 4], depth: [5, 6]}
        placement: on_surface
        shape: box
        rooms: [school room]
      - type: hand bell
        size_cm: {width: [8, 10], height: [15, 18], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [school room]
      - type: reading primer
        size_cm: {width: [15, 20], height: [22, 25], depth: [1, 2]}
        placement: on_surface
        shape: book
        quantity: [2, 30]
        rooms: [school room]
      - type: abacus
        size_cm: {width: [25, 30], height: [18, 22], depth: [5, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [school room]
      - type: paint box
        size_cm: {width: [20, 25], height: [2, 3], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [school room]
      - type: pencil sharpener
        size_cm: {width: [8, 10], height: [8, 10], depth: [10, 12]}
        placement: on_surface
        shape: machine
        rooms: [school room]
      - type: coat peg rail
        size_cm: {width: [150, 300], height: [15, 20], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [cloak corridor]
      - type: shoe bench
        size_cm: {width: [100, 150], height: [40, 45], depth: [30, 35]}
        placement: floor_wall
        shape: bench
        holds: [school satchel]
        rooms: [cloak corridor]
      - type: school satchel
        size_cm: {width: [30, 35], height: [25, 30], depth: [10, 12]}
        placement: on_surface
        shape: bag
        quantity: [1, 30]
        rooms: [cloak corridor]
      - type: school waste paper bin
        size_cm: {width: [25, 30], height: [30, 40], depth: [25, 30]}
        placement: floor_corner
        shape: bin
      - type: cloak corridor umbrella stand
        size_cm: {width: [25, 30], height: [50, 60], depth: [25, 30]}
        placement: floor_corner
        shape: bin
        rooms: [cloak corridor]
      - type: cloak corridor bookshelf
        size_cm: {width: [80, 100], height: [90, 120], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        rooms: [cloak corridor]
      - type: pencil
        size_cm: {width: [0.7, 1.2], height: [0.7, 1.2], depth: [12, 15]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 4]
        rooms: [school room]
      - type: children's chair
        size_cm: {width: [26, 31], height: [47, 55], depth: [26, 31]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 6]
        rooms: [school room]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [school room]
      - type: cuckoo clock
        size_cm: {width: [19, 24], height: [62, 78], depth: [16, 20]}
        placement: wall
        shape: frame
        rooms: [school room]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [cloak corridor]
      - type: student chair with writing tablet
        size_cm: {width: [56, 68], height: [72, 88], depth: [61, 75]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        rooms: [school room]
  conference room:
    rooms: [conference room, foyer, av closet]
    objects:
      - type: boardroom table
        size_cm: {width: [300, 500], height: [74, 76], depth: [120, 160]}
        placement: floor_middle
        shape: table
        holds: [table microphone, table power outlet box, leather portfolio, pen and notepad set, carafe of water, glass tumbler, conference phone, presenter clicker, table centerpiece orchids, cordless phone]
        rooms: [conference room]
        materials: [walnut, black marble, glass]
      - type: boardroom executive chair
        size_cm: {width: [60, 70], height: [105, 125], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        quantity: [8, 20]
        relation: {kind: around, of: boardroom table}
        rooms: [conference room]
        materials: [leather]
      - type: side wall chair
        size_cm: {width: [50, 60], height: [85, 95], depth: [55, 60]}
        placement: floor_wall
        shape: chair
        quantity: [4, 12]
        rooms: [conference room]
      - type: presentation podium
        size_cm: {width: [55, 65], height: [110, 120], depth: [45, 55]}
        placement: floor_middle
        shape: desk
        holds: [presenter clicker]
        rooms: [conference room]
      - type: refreshment credenza
        size_cm: {width: [180, 240], height: [80, 90], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [carafe of water, glass tumbler, coffee thermos, pastry platter, table centerpiece orchids]
        rooms: [conference room]
      - type: conference video wall
        size_cm: {width: [200, 300], height: [110, 170], depth: [8, 12]}
        placement: wall
        shape: screen
        rooms: [conference room]
      - type: beamforming wall microphone
        size_cm: {width: [50, 60], height: [5, 8], depth: [5, 8]}
        placement: wall
        shape: box
        quantity: [1, 2]
        rooms: [conference room]
      - type: conference room clock
        size_cm: {width: [35, 45], height: [35, 45], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [conference room]
      - type: company award wall
        size_cm: {width: [100, 200], height: [60, 100], depth: [3, 5]}
        placement: wall
        shape: frame
        rooms: [conference room]
      - type: motorized projection screen
        size_cm: {width: [200, 300], height: [150, 200], depth: [10, 15]}
        placement: wall
        shape: screen
        rooms: [conference room]
      - type: table microphone
        size_cm: {width: [8, 12], height: [35, 45], depth: [12, 15]}
        placement: on_surface
        shape: machine
        quantity: [4, 30]
        rooms: [conference room]
      - type: table power outlet box
        size_cm: {width: [20, 30], height: [3, 5], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [conference room]
      - type: leather portfolio
        size_cm: {width: [25, 30], height: [2, 3], depth: [32, 35]}
        placement: on_surface
        shape: book
        quantity: [4, 30]
        rooms: [conference room]
      - type: pen and notepad set
        size_cm: {width: [20, 22], height: [1, 2], depth: [28, 30]}
        placement: on_surface
        shape: book
        quantity: [4, 30]
        rooms: [conference room]
      - type: carafe of water
        size_cm: {width: [10, 12], height: [25, 28], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        quantity: [1, 12]
        rooms: [conference room]
      - type: glass tumbler
        size_cm: {width: [7, 8], height: [10, 12], depth: [7, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [4, 30]
        rooms: [conference room]
      - type: coffee thermos
        size_cm: {width: [12, 15], height: [30, 35], depth: [12, 15]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [conference room]
      - type: pastry platter
        size_cm: {width: [35, 45], height: [5, 10], depth: [25, 30]}
        placement: on_surface
        shape: bowl
        quantity: [1, 4]
        rooms: [conference room]
      - type: conference phone
        size_cm: {width: [25, 30], height: [5, 8], depth: [25, 30]}
        placement: on_surface
        shape: machine
        rooms: [conference room]
      - type: presenter clicker
        size_cm: {width: [3, 4], height: [2, 3], depth: [10, 12]}
        placement: on_surface
        shape: box
        rooms: [conference room]
      - type: table centerpiece orchids
        size_cm: {width: [30, 50], height: [40, 60], depth: [20, 30]}
        placement: on_surface
        shape: plant
        rooms: [conference room]
      - type: foyer armchair
        size_cm: {width: [70, 80], height: [80, 90], depth: [70, 80]}
        placement: floor_middle
        shape: chair
        quantity: [2, 4]
        rooms: [foyer]
      - type: foyer side table
        size_cm: {width: [45, 55], height: [50, 55], depth: [45, 55]}
        placement: floor_middle
        shape: table
        holds: [company brochure]
        relation: {kind: beside, of: foyer armchair}
        rooms: [foyer]
      - type: agenda display stand
        size_cm: {width: [50, 60], height: [150, 170], depth: [40, 50]}
        placement: floor_middle
        shape: sign
        rooms: [foyer]
      - type: company brochure
        size_cm: {width: [21, 21], height: [0.5, 0.5], depth: [29.7, 29.7]}
        placement: on_surface
        shape: book
        quantity: [2, 20]
        rooms: [foyer]
      - type: av equipment rack
        size_cm: {width: [55, 60], height: [120, 200], depth: [60, 80]}
        placement: floor_wall
        shape: cabinet
        holds: [av control processor]
        rooms: [av closet]
      - type: av control processor
        size_cm: {width: [44, 44], height: [5, 10], depth: [30, 40]}
        placement: on_surface
        shape: machine
        rooms: [av closet]
      - type: conference room waste bin
        size_cm: {width: [25, 35], height: [40, 60], depth: [25, 35]}
        placement: floor_corner
        shape: bin
      - type: foyer wall artwork
        size_cm: {width: [60, 100], height: [50, 80], depth: [3, 4]}
        placement: wall
        shape: frame
        rooms: [foyer]
      - type: av closet shelf
        size_cm: {width: [80, 100], height: [150, 180], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        rooms: [av closet]
      - type: av cable bin
        size_cm: {width: [40, 50], height: [30, 40], depth: [30, 40]}
        placement: floor_middle
        shape: bin
        rooms: [av closet]
      - type: av closet wall cable hooks
        size_cm: {width: [40, 60], height: [15, 20], depth: [8, 12]}
        placement: wall
        shape: rack
        rooms: [av closet]
      - type: air conditioning unit
        size_cm: {width: [80, 95], height: [25, 31], depth: [18, 22]}
        placement: wall
        shape: machine
        rooms: [conference room]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [conference room]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [conference room]
      - type: yucca plant
        size_cm: {width: [95, 115], height: [165, 195], depth: [90, 110]}
        placement: "floor_corner"
        shape: plant
        rooms: [foyer]
  factory floor:
    rooms: [factory floor, quality control room, tool crib]
    objects:
      - type: cnc milling machine
        size_cm: {width: [200, 300], height: [200, 250], depth: [180, 250]}
        placement: floor_middle
        shape: machine
        quantity: [1, 4]
        rooms: [factory floor]
        materials: [powder-coated steel]
      - type: industrial lathe
        size_cm: {width: [180, 300], height: [140, 160], depth: [80, 110]}
        placement: floor_middle
        shape: machine
        quantity: [1, 3]
        rooms: [factory floor]
      - type: hydraulic press
        size_cm: {width: [120, 200], height: [200, 280], depth: [100, 150]}
        placement: floor_middle
        shape: machine
        rooms: [factory floor]
      - type: assembly workbench
        size_cm: {width: [150, 240], height: [85, 95], depth: [75, 90]}
        placement: floor_middle
        shape: table
        quantity: [2, 8]
        holds: [torque wrench, parts tray, machined metal part, pneumatic screwdriver, safety goggles, work order clipboard, digital caliper, screwdriver, angle grinder]
        rooms: [factory floor]
        materials: [powder-coated steel, plywood]
      - type: belt conveyor section
        size_cm: {width: [200, 400], height: [80, 90], depth: [60, 100]}
        placement: floor_middle
        shape: machine
        quantity: [1, 4]
        holds: [machined metal part]
        rooms: [factory floor]
      - type: industrial robot arm
        size_cm: {width: [80, 120], height: [150, 220], depth: [80, 120]}
        placement: floor_middle
        shape: machine
        quantity: [1, 4]
        rooms: [factory floor]
        colors: [orange, yellow]
      - type: parts storage rack
        size_cm: {width: [150, 200], height: [180, 220], depth: [50, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 4]
        holds: [parts tray, machined metal part]
        rooms: [factory floor]
      - type: drum of oil
        size_cm: {width: [58, 60], height: [85, 90], depth: [58, 60]}
        placement: floor_corner
        shape: cylinder
        quantity: [1, 4]
        rooms: [factory floor]
        colors: [royal blue, black]
      - type: safety barrier fence
        size_cm: {width: [150, 300], height: [150, 200], depth: [40, 60]}
        placement: floor_middle
        shape: rack
        quantity: [2, 8]
        rooms: [factory floor]
        colors: [yellow, black]
      - type: industrial welding station
        size_cm: {width: [100, 150], height: [130, 170], depth: [80, 100]}
        placement: floor_wall
        shape: machine
        rooms: [factory floor]
      - type: tool cabinet on casters
        size_cm: {width: [70, 100], height: [100, 140], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [torque wrench, safety goggles]
        rooms: [factory floor]
      - type: control panel cabinet
        size_cm: {width: [60, 80], height: [180, 200], depth: [40, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [factory floor]
      - type: ventilation duct
        size_cm: {width: [100, 300], height: [40, 60], depth: [30, 45]}
        placement: wall
        shape: box
        rooms: [factory floor]
      - type: emergency stop station
        size_cm: {width: [15, 20], height: [25, 30], depth: [10, 15]}
        placement: wall
        shape: box
        quantity: [2, 6]
        rooms: [factory floor]
      - type: safety instruction board
        size_cm: {width: [60, 100], height: [80, 120], depth: [2, 4]}
        placement: wall
        shape: sign
        quantity: [1, 3]
        rooms: [factory floor]
      - type: andon status light
        size_cm: {width: [10, 15], height: [30, 50], depth: [10, 15]}
        placement: wall
        shape: lamp
        quantity: [1, 6]
        rooms: [factory floor]
      - type: production tally board
        size_cm: {width: [100, 150], height: [60, 90], depth: [3, 5]}
        placement: wall
        shape: screen
        rooms: [factory floor]
      - type: torque wrench
        size_cm: {width: [40, 60], height: [4, 6], depth: [5, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [factory floor]
      - type: parts tray
        size_cm: {width: [30, 40], height: [8, 12], depth: [20, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [factory floor]
      - type: machined metal part
        size_cm: {width: [10, 30], height: [5, 20], depth: [10, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 30]
        rooms: [factory floor]
      - type: pneumatic screwdriver
        size_cm: {width: [5, 8], height: [20, 30], depth: [20, 25]}
        placement: on_surface
        shape: machine
        quantity: [1, 8]
        rooms: [factory floor]
      - type: safety goggles
        size_cm: {width: [15, 18], height: [6, 8], depth: [15, 18]}
        placement: on_surface
        shape: box
        quantity: [1, 16]
        rooms: [factory floor]
      - type: work order clipboard
        size_cm: {width: [23, 23], height: [2, 2], depth: [32, 32]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [factory floor]
      - type: digital caliper
        size_cm: {width: [22, 25], height: [2, 3], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [factory floor]
      - type: inspection table
        size_cm: {width: [150, 200], height: [85, 95], depth: [75, 90]}
        placement: floor_middle
        shape: table
        holds: [qc computer screen, granite surface plate, work lamp]
        rooms: [quality control room]
      - type: coordinate measuring machine
        size_cm: {width: [100, 150], height: [200, 280], depth: [120, 200]}
        placement: floor_middle
        shape: machine
        rooms: [quality control room]
      - type: qc computer screen
        size_cm: {width: [55, 65], height: [40, 45], depth: [18, 22]}
        placement: on_surface
        shape: screen
        rooms: [quality control room]
      - type: granite surface plate
        size_cm: {width: [60, 90], height: [10, 15], depth: [45, 60]}
        placement: on_surface
        shape: box
        rooms: [quality control room]
      - type: tool crib shelving
        size_cm: {width: [100, 150], height: [180, 210], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 4]
        holds: [drill bit case, hand saw, flashlight]
        rooms: [tool crib]
      - type: drill bit case
        size_cm: {width: [20, 30], height: [5, 8], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [tool crib]
      - type: industrial scrap bin
        size_cm: {width: [80, 120], height: [80, 100], depth: [60, 80]}
        placement: floor_corner
        shape: bin
        materials: [galvanized steel]
      - type: qc stool
        size_cm: {width: [35, 40], height: [60, 80], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: inspection table}
        rooms: [quality control room]
      - type: qc procedure board
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [quality control room]
      - type: tool crib counter
        size_cm: {width: [120, 180], height: [100, 110], depth: [55, 65]}
        placement: floor_wall
        shape: counter
        rooms: [tool crib]
      - type: tool crib stool
        size_cm: {width: [35, 40], height: [60, 75], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: tool crib counter}
        rooms: [tool crib]
      - type: tool checkout board
        size_cm: {width: [60, 100], height: [60, 90], depth: [3, 5]}
        placement: wall
        shape: rack
        rooms: [tool crib]
      - type: screwdriver
        size_cm: {width: [22, 28], height: [2.5, 3.5], depth: [2.5, 3.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [factory floor]
      - type: angle grinder
        size_cm: {width: [28, 34], height: [11, 15], depth: [46, 56]}
        placement: "on_surface"
        shape: machine
        rooms: [factory floor]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [factory floor]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [factory floor]
      - type: fluorescent strip
        size_cm: {width: [50, 60], height: [7, 9], depth: [8, 10]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [factory floor]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [quality control room]
      - type: hand saw
        size_cm: {width: [55, 68], height: [1.5, 3], depth: [15, 19]}
        placement: "on_surface"
        shape: box
        rooms: [tool crib]
      - type: flashlight
        size_cm: {width: [3.5, 4.5], height: [3.5, 4.5], depth: [13, 17]}
        placement: "on_surface"
        shape: cylinder
        rooms: [tool crib]
  call center:
    rooms: [call center, break room, supervisor office]
    objects:
      - type: call center pod desk
        size_cm: {width: [120, 160], height: [74, 76], depth: [70, 80]}
        placement: floor_middle
        shape: desk
        quantity: [4, 20]
        holds: [acoustic desk divider, call center headset, agent dual monitor, agent keyboard, softphone base, script binder, stress ball, sticky note pad, thermal mug, headphones]
        rooms: [call center]
        materials: [laminate]
      - type: call center chair
        size_cm: {width: [60, 70], height: [100, 120], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        quantity: [4, 20]
        relation: {kind: in_front_of, of: call center pod desk}
        rooms: [call center]
        materials: [mesh]
      - type: acoustic desk divider
        size_cm: {width: [120, 160], height: [40, 60], depth: [3, 5]}
        placement: on_surface
        shape: frame
        quantity: [4, 30]
        rooms: [call center]
      - type: team lead desk
        size_cm: {width: [140, 180], height: [74, 76], depth: [70, 80]}
        placement: floor_wall
        shape: desk
        holds: [call center headset, agent dual monitor, script binder, sticky note pad]
        rooms: [call center]
      - type: team lead chair
        size_cm: {width: [60, 70], height: [100, 120], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: team lead desk}
        rooms: [call center]
      - type: personal locker unit
        size_cm: {width: [90, 120], height: [180, 200], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 3]
        rooms: [call center]
      - type: call center printer stand
        size_cm: {width: [50, 60], height: [70, 80], depth: [45, 55]}
        placement: floor_middle
        shape: cabinet
        holds: [call center laser printer]
        rooms: [call center]
      - type: call queue wallboard
        size_cm: {width: [100, 200], height: [60, 100], depth: [5, 10]}
        placement: wall
        shape: screen
        quantity: [1, 3]
        rooms: [call center]
      - type: performance leaderboard
        size_cm: {width: [90, 120], height: [60, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [call center]
      - type: call center acoustic ceiling baffle
        size_cm: {width: [120, 200], height: [30, 60], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [2, 8]
        rooms: [call center]
        materials: [felt]
      - type: call center wall clock
        size_cm: {width: [35, 40], height: [35, 40], depth: [4, 5]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [call center]
      - type: call center headset
        size_cm: {width: [16, 18], height: [18, 20], depth: [6, 8]}
        placement: on_surface
        shape: box
        quantity: [4, 30]
        rooms: [call center]
      - type: agent dual monitor
        size_cm: {width: [110, 125], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: screen
        quantity: [4, 30]
        rooms: [call center]
      - type: agent keyboard
        size_cm: {width: [40, 45], height: [2, 3], depth: [12, 15]}
        placement: on_surface
        shape: box
        quantity: [4, 30]
        rooms: [call center]
      - type: softphone base
        size_cm: {width: [15, 20], height: [8, 10], depth: [15, 20]}
        placement: on_surface
        shape: machine
        quantity: [1, 30]
        rooms: [call center]
      - type: script binder
        size_cm: {width: [25, 30], height: [30, 32], depth: [5, 7]}
        placement: on_surface
        shape: book
        quantity: [1, 30]
        rooms: [call center]
      - type: stress ball
        size_cm: {width: [6, 7], height: [6, 7], depth: [6, 7]}
        placement: on_surface
        shape: sphere
        quantity: [1, 20]
        rooms: [call center]
      - type: sticky note pad
        size_cm: {width: [7, 8], height: [1, 2], depth: [7, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 30]
        rooms: [call center]
      - type: thermal mug
        size_cm: {width: [8, 9], height: [18, 20], depth: [8, 9]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 30]
        rooms: [call center]
      - type: call center laser printer
        size_cm: {width: [35, 45], height: [25, 35], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [call center]
      - type: staff break table
        size_cm: {width: [80, 120], height: [74, 76], depth: [80, 120]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        rooms: [break room]
      - type: staff break chair
        size_cm: {width: [42, 48], height: [80, 85], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [2, 12]
        relation: {kind: around, of: staff break table}
        rooms: [break room]
      - type: snack vending machine
        size_cm: {width: [80, 100], height: [180, 190], depth: [70, 85]}
        placement: floor_wall
        shape: machine
        rooms: [break room]
      - type: staff kitchenette counter
        size_cm: {width: [150, 250], height: [90, 92], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [staff microwave, water boiler, coffee brewer, paper towel holder, cup of coffee on a saucer]
        rooms: [break room]
      - type: staff microwave
        size_cm: {width: [45, 50], height: [27, 30], depth: [35, 38]}
        placement: on_surface
        shape: machine
        quantity: [1, 4]
        rooms: [break room]
      - type: water boiler
        size_cm: {width: [20, 25], height: [35, 40], depth: [25, 30]}
        placement: on_surface
        shape: machine
        rooms: [break room]
      - type: supervisor desk
        size_cm: {width: [140, 180], height: [74, 76], depth: [70, 80]}
        placement: floor_wall
        shape: desk
        holds: [supervisor monitor, cordless phone]
        rooms: [supervisor office]
      - type: supervisor chair
        size_cm: {width: [60, 70], height: [105, 120], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: supervisor desk}
        rooms: [supervisor office]
      - type: supervisor monitor
        size_cm: {width: [60, 70], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: screen
        quantity: [1, 4]
        rooms: [supervisor office]
      - type: call center recycling bin
        size_cm: {width: [30, 40], height: [60, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: staff break wall tv
        size_cm: {width: [80, 110], height: [45, 65], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [break room]
      - type: supervisor filing cabinet
        size_cm: {width: [40, 50], height: [100, 130], depth: [60, 65]}
        placement: floor_wall
        shape: cabinet
        rooms: [supervisor office]
      - type: supervisor kpi board
        size_cm: {width: [90, 120], height: [60, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [supervisor office]
      - type: headphones
        size_cm: {width: [17, 21], height: [7, 9], depth: [18, 22]}
        placement: "on_surface"
        shape: box
        rooms: [call center]
      - type: air conditioning unit
        size_cm: {width: [80, 95], height: [25, 31], depth: [18, 22]}
        placement: wall
        shape: machine
        rooms: [call center]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [call center]
      - type: coffee brewer
        size_cm: {width: [12, 15], height: [24, 30], depth: [33, 40]}
        placement: "on_surface"
        shape: machine
        rooms: [break room]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [break room]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [supervisor office]
      - type: cup of coffee on a saucer
        size_cm: {width: [9, 11], height: [4, 6], depth: [9, 11]}
        placement: on_surface
        shape: bowl
        rooms: [break room]
  reception area:
    rooms: [reception area, visitor lounge]
    objects:
      - type: reception desk
        size_cm: {width: [200, 350], height: [105, 115], depth: [70, 90]}
        placement: floor_wall
        shape: counter
        holds: [reception desk monitor, visitor sign-in tablet, reception telephone console, business card stand, fresh flower vase, mint candy bowl, visitor badge holder tray, package drop tray, cordless phone, small christmas tree]
        rooms: [reception area]
        materials: [white oak, quartz, walnut]
      - type: reception task chair
        size_cm: {width: [55, 65], height: [95, 115], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        quantity: [1, 2]
        relation: {kind: in_front_of, of: reception desk}
        rooms: [reception area]
      - type: visitor seating sofa
        size_cm: {width: [180, 220], height: [75, 85], depth: [80, 90]}
        placement: floor_middle
        shape: sofa
        rooms: [reception area]
        materials: [boucle, leather]
      - type: visitor lounge chair
        size_cm: {width: [70, 80], height: [75, 85], depth: [70, 80]}
        placement: floor_middle
        shape: chair
        quantity: [2, 4]
        relation: {kind: near, of: visitor seating sofa}
        rooms: [reception area]
      - type: reception coffee table
        size_cm: {width: [90, 120], height: [38, 45], depth: [55, 65]}
        placement: floor_middle
        shape: table
        holds: [business card stand, fresh flower vase, company annual report]
        relation: {kind: in_front_of, of: visitor seating sofa}
        rooms: [reception area]
      - type: visitor badge kiosk
        size_cm: {width: [40, 50], height: [120, 140], depth: [40, 50]}
        placement: floor_middle
        shape: screen
        rooms: [reception area]
      - type: reception planter box
        size_cm: {width: [80, 120], height: [60, 90], depth: [30, 40]}
        placement: floor_wall
        shape: plant
        quantity: [1, 3]
        rooms: [reception area]
      - type: reception area rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [150, 250]}
        placement: floor_middle
        shape: rug
        rooms: [reception area]
        materials: [wool]
      - type: reception umbrella stand
        size_cm: {width: [25, 30], height: [50, 60], depth: [25, 30]}
        placement: floor_corner
        shape: bin
        rooms: [reception area]
      - type: reception logo wall
        size_cm: {width: [200, 300], height: [60, 120], depth: [3, 8]}
        placement: wall
        shape: sign
        rooms: [reception area]
      - type: moss wall panel
        size_cm: {width: [100, 200], height: [100, 200], depth: [5, 10]}
        placement: wall
        shape: plant
        rooms: [reception area]
      - type: reception wall screen
        size_cm: {width: [100, 150], height: [60, 90], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [reception area]
      - type: reception wall sconce
        size_cm: {width: [15, 25], height: [30, 40], depth: [12, 18]}
        placement: wall
        shape: lamp
        quantity: [2, 4]
        rooms: [reception area]
      - type: reception desk monitor
        size_cm: {width: [55, 65], height: [40, 45], depth: [18, 22]}
        placement: on_surface
        shape: screen
        quantity: [1, 4]
        rooms: [reception area]
      - type: visitor sign-in tablet
        size_cm: {width: [20, 25], height: [25, 30], depth: [15, 20]}
        placement: on_surface
        shape: screen
        rooms: [reception area]
      - type: reception telephone console
        size_cm: {width: [22, 25], height: [10, 12], depth: [20, 22]}
        placement: on_surface
        shape: machine
        rooms: [reception area]
      - type: business card stand
        size_cm: {width: [10, 12], height: [5, 8], depth: [6, 8]}
        placement: on_surface
        shape: box
        rooms: [reception area]
      - type: fresh flower vase
        size_cm: {width: [15, 25], height: [35, 55], depth: [15, 25]}
        placement: on_surface
        shape: bottle
        rooms: [reception area]
      - type: company annual report
        size_cm: {width: [21, 22], height: [1, 2], depth: [28, 30]}
        placement: on_surface
        shape: book
        quantity: [2, 12]
        rooms: [reception area]
      - type: mint candy bowl
        size_cm: {width: [12, 15], height: [6, 8], depth: [12, 15]}
        placement: on_surface
        shape: bowl
        rooms: [reception area]
      - type: visitor badge holder tray
        size_cm: {width: [20, 25], height: [4, 6], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [reception area]
      - type: package drop tray
        size_cm: {width: [35, 45], height: [10, 15], depth: [30, 35]}
        placement: on_surface
        shape: box
        rooms: [reception area]
      - type: lounge water dispenser
        size_cm: {width: [30, 35], height: [100, 110], depth: [30, 35]}
        placement: floor_corner
        shape: machine
        rooms: [visitor lounge]
      - type: newspaper holder stand
        size_cm: {width: [40, 50], height: [90, 110], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        holds: [lounge magazine]
        rooms: [visitor lounge]
      - type: visitor lounge bench
        size_cm: {width: [150, 200], height: [45, 45], depth: [45, 50]}
        placement: floor_wall
        shape: bench
        holds: [lounge magazine]
        rooms: [visitor lounge]
      - type: lounge magazine
        size_cm: {width: [20, 22], height: [0.5, 1], depth: [27, 28]}
        placement: on_surface
        shape: book
        quantity: [2, 20]
        rooms: [visitor lounge]
      - type: reception waste bin
        size_cm: {width: [25, 30], height: [40, 50], depth: [25, 30]}
        placement: floor_corner
        shape: bin
        materials: [brushed steel]
      - type: visitor lounge artwork
        size_cm: {width: [60, 100], height: [50, 80], depth: [3, 4]}
        placement: wall
        shape: frame
        rooms: [visitor lounge]
      - type: aquarium
        size_cm: {width: [58, 72], height: [35, 55], depth: [28, 32]}
        placement: "floor_wall"
        shape: box
        rooms: [reception area]
      - type: yucca plant
        size_cm: {width: [95, 115], height: [165, 195], depth: [90, 110]}
        placement: "floor_corner"
        shape: plant
        rooms: [reception area]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [reception area]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [visitor lounge]
      - type: armchair with ottoman
        size_cm: {width: [70, 85], height: [90, 110], depth: [140, 165]}
        placement: "floor_corner"
        shape: chair
        rooms: [visitor lounge]
      - type: small christmas tree
        size_cm: {width: [23, 29], height: [34, 42], depth: [23, 29]}
        placement: on_surface
        shape: plant
        rooms: [reception area]
      - type: folded umbrella
        size_cm: {width: [32, 40], height: [72, 88], depth: [32, 40]}
        placement: floor_wall
        shape: lamp
        rooms: [visitor lounge]
      - type: lilies in a vase
        size_cm: {width: [31, 37], height: [46, 56], depth: [26, 32]}
        placement: floor_wall
        shape: plant
        rooms: [reception area]
  nursing station:
    rooms: [nursing station, medication room, staff lounge]
    objects:
      - type: "nurses' station counter"
        size_cm: {width: [300, 500], height: [105, 115], depth: [70, 90]}
        placement: floor_wall
        shape: counter
        holds: [station computer monitor, patient chart binder, label printer, wristband printer, multi-line phone, digital thermometer tray, pulse oximeter, glove box pack, barcode medication scanner, medicine bottle, cordless phone]
        rooms: [nursing station]
        materials: [laminate, quartz]
      - type: nurse task chair
        size_cm: {width: [55, 65], height: [90, 115], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        relation: {kind: in_front_of, of: "nurses' station counter"}
        rooms: [nursing station]
      - type: computer on wheels cart
        size_cm: {width: [60, 70], height: [95, 120], depth: [50, 60]}
        placement: floor_middle
        shape: desk
        quantity: [1, 4]
        holds: [station computer monitor, barcode medication scanner]
        rooms: [nursing station]
      - type: chart rack
        size_cm: {width: [60, 90], height: [80, 120], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        holds: [patient chart binder]
        rooms: [nursing station]
      - type: crash cart
        size_cm: {width: [70, 80], height: [100, 110], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [nursing station]
        colors: [red]
      - type: wheelchair
        size_cm: {width: [60, 70], height: [90, 100], depth: [100, 110]}
        placement: floor_middle
        shape: chair
        quantity: [1, 3]
        rooms: [nursing station]
      - type: vitals cart
        size_cm: {width: [50, 60], height: [100, 130], depth: [50, 60]}
        placement: floor_middle
        shape: machine
        quantity: [1, 2]
        holds: [digital thermometer tray, pulse oximeter, glove box pack]
        rooms: [nursing station]
      - type: linen cart
        size_cm: {width: [70, 90], height: [140, 160], depth: [50, 60]}
        placement: floor_middle
        shape: rack
        rooms: [nursing station]
      - type: patient status board
        size_cm: {width: [150, 250], height: [80, 120], depth: [3, 5]}
        placement: wall
        shape: screen
        rooms: [nursing station]
      - type: nurse call annunciator panel
        size_cm: {width: [40, 60], height: [30, 40], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [nursing station]
      - type: staff schedule board
        size_cm: {width: [90, 120], height: [60, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [nursing station]
      - type: hand hygiene dispenser
        size_cm: {width: [10, 12], height: [25, 30], depth: [10, 12]}
        placement: wall
        shape: box
        quantity: [1, 3]
        rooms: [nursing station]
      - type: station computer monitor
        size_cm: {width: [55, 65], height: [40, 45], depth: [18, 22]}
        placement: on_surface
        shape: screen
        quantity: [2, 12]
        rooms: [nursing station]
      - type: patient chart binder
        size_cm: {width: [25, 30], height: [30, 32], depth: [5, 7]}
        placement: on_surface
        shape: book
        quantity: [2, 30]
        rooms: [nursing station]
      - type: label printer
        size_cm: {width: [12, 18], height: [15, 18], depth: [18, 22]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [nursing station]
      - type: wristband printer
        size_cm: {width: [15, 20], height: [15, 18], depth: [20, 25]}
        placement: on_surface
        shape: machine
        rooms: [nursing station]
      - type: multi-line phone
        size_cm: {width: [20, 25], height: [10, 12], depth: [20, 22]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [nursing station]
      - type: digital thermometer tray
        size_cm: {width: [15, 20], height: [5, 8], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [nursing station]
      - type: pulse oximeter
        size_cm: {width: [5, 6], height: [3, 4], depth: [6, 7]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [nursing station]
      - type: glove box pack
        size_cm: {width: [24, 25], height: [12, 13], depth: [12, 13]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [nursing station]
      - type: barcode medication scanner
        size_cm: {width: [7, 9], height: [15, 18], depth: [12, 15]}
        placement: on_surface
        shape: machine
        quantity: [1, 8]
        rooms: [nursing station]
      - type: automated medication dispensing cabinet
        size_cm: {width: [80, 120], height: [170, 190], depth: [60, 75]}
        placement: floor_wall
        shape: cabinet
        rooms: [medication room]
      - type: medication fridge
        size_cm: {width: [60, 70], height: [85, 180], depth: [60, 70]}
        placement: floor_wall
        shape: cabinet
        rooms: [medication room]
      - type: medication prep counter
        size_cm: {width: [120, 180], height: [90, 95], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [pill bottle, syringe box, medicine box, medicine bottle]
        rooms: [medication room]
      - type: pill bottle
        size_cm: {width: [4, 6], height: [8, 12], depth: [4, 6]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [medication room]
      - type: syringe box
        size_cm: {width: [15, 25], height: [8, 12], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [medication room]
      - type: staff lounge sofa
        size_cm: {width: [180, 200], height: [80, 90], depth: [80, 90]}
        placement: floor_wall
        shape: sofa
        rooms: [staff lounge]
      - type: staff lounge table
        size_cm: {width: [80, 110], height: [74, 76], depth: [80, 110]}
        placement: floor_middle
        shape: table
        holds: [staff coffee pot, coffee brewer]
        rooms: [staff lounge]
      - type: staff coffee pot
        size_cm: {width: [15, 20], height: [30, 35], depth: [15, 20]}
        placement: on_surface
        shape: bottle
        rooms: [staff lounge]
      - type: clinical waste bin
        size_cm: {width: [35, 45], height: [60, 75], depth: [35, 45]}
        placement: floor_corner
        shape: bin
        colors: [yellow]
      - type: medication room sign
        size_cm: {width: [30, 40], height: [15, 20], depth: [0.5, 1]}
        placement: wall
        shape: sign
        rooms: [medication room]
      - type: staff lounge chair
        size_cm: {width: [42, 48], height: [80, 85], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [2, 4]
        relation: {kind: around, of: staff lounge table}
        rooms: [staff lounge]
      - type: staff lounge notice board
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [staff lounge]
      - type: medicine bottle
        size_cm: {width: [4, 7], height: [9, 15], depth: [4, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 3]
        rooms: [nursing station, medication room]
      - type: medicine box
        size_cm: {width: [9, 13], height: [6, 8], depth: [3, 5]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [medication room]
      - type: coffee brewer
        size_cm: {width: [12, 15], height: [24, 30], depth: [33, 40]}
        placement: "on_surface"
        shape: machine
        rooms: [staff lounge]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [nursing station]
