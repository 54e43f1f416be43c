# Object catalogue for one category of the paper's scene types (validated by schemas/catalogue.py,
# cross-checked by pipeline/scene/catalogue.py).
# Per scene type: `rooms` (the first is the main room, named after the scene type; the others are
# for multi-room houses) and `objects`. Per object: `type` (lower-case base name), `size_cm` in the
# object's own frame (width along its front, height, depth front-to-back; [min, max] cm),
# `placement` (floor_wall | floor_middle | floor_corner | on_surface | wall), `shape` (procedural
# mesh kind), `quantity` [min, max] per room (default [1, 1]), `holds` (on_surface types that may
# stand on it), optional `relation`, `rooms` (empty = any room of the scene type), `materials`
# and `colors` (names from modifiers.yaml).
category: leisure
scene_types:
  buffet:
    rooms: [buffet, kitchen, dining area]
    objects:
      - type: hot food buffet counter
        size_cm: {width: [200, 400], height: [90, 95], depth: [80, 100]}
        placement: floor_middle
        shape: counter
        quantity: [1, 2]
        holds: [chafing dish, soup tureen, carving station lamp, roasted chicken, steak]
        rooms: [buffet]
        materials: [stainless steel, glass]
      - type: salad bar
        size_cm: {width: [150, 250], height: [90, 95], depth: [80, 100]}
        placement: floor_middle
        shape: counter
        holds: [salad crock, dressing bottle, fruit platter, apples]
        rooms: [buffet]
        materials: [stainless steel]
      - type: dessert station
        size_cm: {width: [120, 200], height: [90, 95], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [cake display dome, chocolate fountain, fruit platter]
        rooms: [buffet]
      - type: beverage station
        size_cm: {width: [120, 180], height: [90, 95], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        holds: [juice dispenser, coffee urn dispenser, clean plate stack, cutlery holder, coffee brewer, creamer]
        rooms: [buffet]
      - type: plate dispenser cart
        size_cm: {width: [45, 55], height: [80, 90], depth: [45, 55]}
        placement: floor_middle
        shape: cabinet
        quantity: [1, 2]
        holds: [clean plate stack, cutlery holder]
        rooms: [buffet]
        materials: [stainless steel]
      - type: buffet host stand
        size_cm: {width: [50, 70], height: [110, 120], depth: [40, 50]}
        placement: floor_middle
        shape: desk
        holds: [buffet seating chart]
        rooms: [buffet]
      - type: tray return rack
        size_cm: {width: [60, 80], height: [150, 180], depth: [50, 60]}
        placement: floor_wall
        shape: rack
        rooms: [buffet]
      - type: sneeze guard lamp
        size_cm: {width: [150, 250], height: [40, 50], depth: [10, 20]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [buffet]
      - type: buffet menu board
        size_cm: {width: [90, 150], height: [60, 90], depth: [2, 4]}
        placement: wall
        shape: sign
        rooms: [buffet]
      - type: wall-mounted menu screen
        size_cm: {width: [80, 120], height: [45, 70], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [buffet]
      - type: chafing dish
        size_cm: {width: [55, 65], height: [25, 35], depth: [35, 40]}
        placement: on_surface
        shape: bowl
        quantity: [4, 24]
        rooms: [buffet]
      - type: soup tureen
        size_cm: {width: [30, 40], height: [30, 40], depth: [30, 40]}
        placement: on_surface
        shape: bowl
        quantity: [1, 6]
        rooms: [buffet]
      - type: carving station lamp
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: on_surface
        shape: lamp
        rooms: [buffet]
      - type: salad crock
        size_cm: {width: [25, 35], height: [12, 18], depth: [25, 35]}
        placement: on_surface
        shape: bowl
        quantity: [4, 24]
        rooms: [buffet]
      - type: dressing bottle
        size_cm: {width: [6, 8], height: [18, 22], depth: [6, 8]}
        placement: on_surface
        shape: bottle
        quantity: [2, 12]
        rooms: [buffet]
      - type: cake display dome
        size_cm: {width: [30, 35], height: [25, 35], depth: [30, 35]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [buffet]
      - type: chocolate fountain
        size_cm: {width: [30, 40], height: [45, 70], depth: [30, 40]}
        placement: on_surface
        shape: machine
        rooms: [buffet]
      - type: fruit platter
        size_cm: {width: [40, 50], height: [5, 10], depth: [30, 40]}
        placement: on_surface
        shape: bowl
        quantity: [1, 6]
        rooms: [buffet]
      - type: juice dispenser
        size_cm: {width: [25, 35], height: [45, 55], depth: [25, 35]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [buffet]
      - type: coffee urn dispenser
        size_cm: {width: [25, 35], height: [45, 60], depth: [30, 40]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 4]
        rooms: [buffet]
      - type: clean plate stack
        size_cm: {width: [27, 30], height: [15, 30], depth: [27, 30]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [buffet]
      - type: cutlery holder
        size_cm: {width: [20, 30], height: [12, 15], depth: [12, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [buffet]
      - type: buffet seating chart
        size_cm: {width: [25, 30], height: [35, 40], depth: [15, 20]}
        placement: on_surface
        shape: sign
        rooms: [buffet]
      - type: buffet dining table
        size_cm: {width: [120, 180], height: [74, 76], depth: [75, 90]}
        placement: floor_middle
        shape: table
        quantity: [4, 12]
        holds: [table salt shaker, table napkin holder, fork, spoon]
        rooms: [dining area]
        materials: [laminate, oak]
      - type: buffet dining chair
        size_cm: {width: [45, 52], height: [82, 90], depth: [50, 55]}
        placement: floor_middle
        shape: chair
        quantity: [8, 30]
        relation: {kind: around, of: buffet dining table}
        rooms: [dining area]
      - type: high chair
        size_cm: {width: [45, 55], height: [95, 105], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        quantity: [0, 2]
        rooms: [dining area]
      - type: table salt shaker
        size_cm: {width: [5, 6], height: [8, 10], depth: [5, 6]}
        placement: on_surface
        shape: bottle
        quantity: [1, 4]
        rooms: [dining area]
      - type: table napkin holder
        size_cm: {width: [12, 18], height: [10, 15], depth: [8, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 4]
        rooms: [dining area]
      - type: heated holding cabinet
        size_cm: {width: [60, 75], height: [150, 180], depth: [75, 85]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        rooms: [kitchen]
        materials: [stainless steel]
      - type: pass-through shelf
        size_cm: {width: [120, 180], height: [50, 60], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        holds: [hotel pan stack, large pan]
        rooms: [kitchen]
      - type: hotel pan stack
        size_cm: {width: [32, 33], height: [10, 20], depth: [53, 53]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [kitchen]
      - type: buffet waste station
        size_cm: {width: [60, 90], height: [100, 120], depth: [45, 55]}
        placement: floor_corner
        shape: bin
      - type: buffet kitchen prep table
        size_cm: {width: [150, 200], height: [90, 95], depth: [70, 80]}
        placement: floor_middle
        shape: table
        rooms: [kitchen]
      - type: kitchen heat lamp strip
        size_cm: {width: [60, 120], height: [10, 15], depth: [20, 30]}
        placement: wall
        shape: lamp
        rooms: [kitchen]
      - type: dining area wall art
        size_cm: {width: [60, 100], height: [50, 80], depth: [3, 4]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [dining area]
      - type: roasted chicken
        size_cm: {width: [28, 32], height: [17, 21], depth: [18, 22]}
        placement: "on_surface"
        shape: bowl
        rooms: [buffet]
      - type: steak
        size_cm: {width: [30, 34], height: [4, 6], depth: [17, 21]}
        placement: "on_surface"
        shape: bowl
        rooms: [buffet]
      - type: apples
        size_cm: {width: [22, 28], height: [14, 18], depth: [22, 28]}
        placement: "on_surface"
        shape: bowl
        rooms: [buffet]
      - type: coffee brewer
        size_cm: {width: [12, 15], height: [24, 30], depth: [33, 40]}
        placement: "on_surface"
        shape: machine
        rooms: [buffet]
      - type: creamer
        size_cm: {width: [11, 13], height: [8, 10], depth: [7, 9]}
        placement: "on_surface"
        shape: bowl
        rooms: [buffet]
      - type: fork
        size_cm: {width: [1.5, 3], height: [0.5, 1.5], depth: [13, 19]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [dining area]
      - type: spoon
        size_cm: {width: [2, 4], height: [0.5, 1.5], depth: [15, 20]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [dining area]
      - type: large pan
        size_cm: {width: [30, 36], height: [25, 31], depth: [24, 30]}
        placement: "on_surface"
        shape: bowl
        rooms: [kitchen]
  fast-food restaurant:
    rooms: [fast-food restaurant, kitchen, restroom]
    objects:
      - type: order counter
        size_cm: {width: [200, 400], height: [100, 110], depth: [70, 90]}
        placement: floor_wall
        shape: counter
        holds: [drink cup dispenser, burger tray, soda cup, pos cash register, kids' meal box, hot dog]
        rooms: [fast-food restaurant]
        materials: [laminate, stainless steel]
      - type: self-order kiosk
        size_cm: {width: [50, 60], height: [170, 190], depth: [30, 40]}
        placement: floor_middle
        shape: screen
        quantity: [2, 6]
        rooms: [fast-food restaurant]
      - type: fast-food booth
        size_cm: {width: [120, 160], height: [100, 115], depth: [60, 75]}
        placement: floor_wall
        shape: sofa
        quantity: [2, 8]
        rooms: [fast-food restaurant]
        materials: [vinyl]
      - type: fast-food table
        size_cm: {width: [60, 80], height: [74, 76], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [4, 12]
        holds: [napkin box dispenser, burger tray, soda cup, fries carton, kids' meal box, hamburger, french fries]
        rooms: [fast-food restaurant]
        materials: [laminate]
      - type: molded plastic chair
        size_cm: {width: [42, 48], height: [78, 82], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [6, 20]
        relation: {kind: around, of: fast-food table}
        rooms: [fast-food restaurant]
        materials: [plastic]
      - type: soda fountain machine
        size_cm: {width: [60, 90], height: [80, 100], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        holds: [drink cup dispenser, straw dispenser]
        rooms: [fast-food restaurant]
        colors: [red, black]
      - type: condiment bar
        size_cm: {width: [80, 120], height: [90, 95], depth: [45, 55]}
        placement: floor_wall
        shape: counter
        holds: [straw dispenser, ketchup pump, napkin box dispenser, snack bag]
        rooms: [fast-food restaurant]
      - type: trash receptacle cabinet
        size_cm: {width: [60, 75], height: [110, 130], depth: [55, 65]}
        placement: floor_wall
        shape: bin
        quantity: [1, 3]
        rooms: [fast-food restaurant]
      - type: "kids' play structure"
        size_cm: {width: [200, 300], height: [180, 250], depth: [150, 200]}
        placement: floor_corner
        shape: box
        rooms: [fast-food restaurant]
      - type: backlit menu board
        size_cm: {width: [150, 300], height: [60, 90], depth: [8, 12]}
        placement: wall
        shape: screen
        quantity: [1, 3]
        rooms: [fast-food restaurant]
      - type: order number display
        size_cm: {width: [60, 80], height: [30, 40], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [fast-food restaurant]
      - type: promo poster
        size_cm: {width: [60, 70], height: [90, 100], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [fast-food restaurant]
      - type: drink cup dispenser
        size_cm: {width: [20, 30], height: [50, 70], depth: [20, 30]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [fast-food restaurant]
      - type: straw dispenser
        size_cm: {width: [10, 12], height: [25, 30], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 4]
        rooms: [fast-food restaurant]
      - type: ketchup pump
        size_cm: {width: [20, 25], height: [35, 45], depth: [25, 30]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [fast-food restaurant]
      - type: napkin box dispenser
        size_cm: {width: [15, 20], height: [15, 20], depth: [12, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [fast-food restaurant]
      - type: burger tray
        size_cm: {width: [35, 40], height: [8, 12], depth: [27, 30]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [fast-food restaurant]
      - type: soda cup
        size_cm: {width: [9, 10], height: [15, 18], depth: [9, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 12]
        rooms: [fast-food restaurant]
      - type: fries carton
        size_cm: {width: [10, 12], height: [12, 14], depth: [6, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [fast-food restaurant]
      - type: burger tray holder
        size_cm: {width: [40, 45], height: [100, 150], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        holds: [fries carton]
        rooms: [fast-food restaurant]
      - type: pos cash register
        size_cm: {width: [35, 45], height: [30, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        quantity: [1, 8]
        rooms: [fast-food restaurant]
      - type: "kids' meal box"
        size_cm: {width: [15, 20], height: [12, 15], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [fast-food restaurant]
      - type: deep fryer
        size_cm: {width: [40, 55], height: [110, 115], depth: [75, 85]}
        placement: floor_wall
        shape: machine
        quantity: [1, 3]
        rooms: [kitchen]
        materials: [stainless steel]
      - type: flat top griddle
        size_cm: {width: [90, 120], height: [90, 95], depth: [75, 85]}
        placement: floor_wall
        shape: machine
        rooms: [kitchen]
        materials: [stainless steel]
      - type: fry station dump
        size_cm: {width: [40, 50], height: [90, 95], depth: [70, 80]}
        placement: floor_wall
        shape: counter
        rooms: [kitchen]
      - type: burger assembly line table
        size_cm: {width: [150, 200], height: [90, 95], depth: [70, 80]}
        placement: floor_middle
        shape: counter
        holds: [heat lamp warmer, bun toaster, large pan]
        rooms: [kitchen]
      - type: heat lamp warmer
        size_cm: {width: [60, 90], height: [40, 50], depth: [30, 40]}
        placement: on_surface
        shape: lamp
        rooms: [kitchen]
      - type: bun toaster
        size_cm: {width: [40, 50], height: [50, 60], depth: [40, 50]}
        placement: on_surface
        shape: machine
        rooms: [kitchen]
      - type: restroom hand dryer
        size_cm: {width: [25, 30], height: [25, 35], depth: [15, 20]}
        placement: wall
        shape: machine
        rooms: [restroom]
      - type: restroom sink counter
        size_cm: {width: [80, 150], height: [85, 90], depth: [50, 60]}
        placement: floor_wall
        shape: counter
        holds: [liquid hand soap pump]
        rooms: [restroom]
      - type: wet floor caution sign
        size_cm: {width: [30, 30], height: [60, 65], depth: [30, 40]}
        placement: floor_middle
        shape: sign
      - type: kitchen order screen
        size_cm: {width: [40, 60], height: [30, 40], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [kitchen]
      - type: restroom toilet stall
        size_cm: {width: [90, 100], height: [180, 200], depth: [150, 160]}
        placement: floor_wall
        shape: box
        quantity: [1, 3]
        rooms: [restroom]
      - type: restroom baby changing station
        size_cm: {width: [85, 90], height: [50, 55], depth: [10, 12]}
        placement: wall
        shape: box
        rooms: [restroom]
      - type: restroom trash bin
        size_cm: {width: [30, 40], height: [60, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
        rooms: [restroom]
      - type: paper towel dispenser
        size_cm: {width: [28, 32], height: [35, 40], depth: [10, 12]}
        placement: wall
        shape: box
        rooms: [restroom]
      - type: liquid hand soap pump
        size_cm: {width: [7, 9], height: [16, 20], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        rooms: [restroom]
      - type: hamburger
        size_cm: {width: [10, 12], height: [8, 10], depth: [10, 12]}
        placement: "on_surface"
        shape: bowl
        quantity: [1, 4]
        rooms: [fast-food restaurant]
      - type: french fries
        size_cm: {width: [18, 22], height: [2, 4], depth: [17, 21]}
        placement: "on_surface"
        shape: bowl
        quantity: [1, 3]
        rooms: [fast-food restaurant]
      - type: hot dog
        size_cm: {width: [19, 23], height: [5, 7], depth: [6, 8]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [fast-food restaurant]
      - type: snack bag
        size_cm: {width: [12, 25], height: [19, 32], depth: [4, 10]}
        placement: "on_surface"
        shape: bag
        quantity: [1, 6]
        rooms: [fast-food restaurant]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [fast-food restaurant]
      - type: urinal
        size_cm: {width: [32, 38], height: [60, 90], depth: [26, 32]}
        placement: wall
        shape: bin
        quantity: [1, 3]
        rooms: [restroom]
      - type: toilet paper dispenser
        size_cm: {width: [14, 22], height: [14, 18], depth: [10, 17]}
        placement: wall
        shape: box
        rooms: [restroom]
      - type: large pan
        size_cm: {width: [30, 36], height: [25, 31], depth: [24, 30]}
        placement: "on_surface"
        shape: bowl
        rooms: [kitchen]
  restaurant:
    rooms: [restaurant, kitchen, bar area]
    objects:
      - type: restaurant dining table
        size_cm: {width: [70, 120], height: [74, 76], depth: [70, 120]}
        placement: floor_middle
        shape: table
        quantity: [4, 15]
        holds: [table candle lantern, bud vase with rose, wine bottle in cooler, bread basket, table setting with cutlery, leather-bound menu, water carafe bottle, pepper mill, fork, spoon, steak, tall candle]
        rooms: [restaurant]
        materials: [walnut, marble, oak]
      - type: upholstered dining chair
        size_cm: {width: [45, 55], height: [85, 100], depth: [50, 60]}
        placement: floor_middle
        shape: chair
        quantity: [8, 30]
        relation: {kind: around, of: restaurant dining table}
        rooms: [restaurant]
        materials: [velvet, leather]
      - type: banquette seating
        size_cm: {width: [150, 300], height: [90, 110], depth: [55, 65]}
        placement: floor_wall
        shape: sofa
        quantity: [1, 3]
        rooms: [restaurant]
        materials: [leather, velvet]
      - type: host podium
        size_cm: {width: [50, 70], height: [110, 120], depth: [40, 50]}
        placement: floor_middle
        shape: desk
        holds: [leather-bound menu, reservation book]
        rooms: [restaurant]
      - type: wait station
        size_cm: {width: [100, 150], height: [90, 100], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [bread basket, water carafe bottle, pepper mill, japanese lantern]
        rooms: [restaurant]
      - type: wine display wall
        size_cm: {width: [150, 300], height: [200, 250], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        rooms: [restaurant]
      - type: serving trolley
        size_cm: {width: [70, 90], height: [80, 90], depth: [40, 50]}
        placement: floor_middle
        shape: table
        holds: [wine bottle in cooler]
        rooms: [restaurant]
      - type: restaurant potted olive tree
        size_cm: {width: [50, 70], height: [150, 200], depth: [50, 70]}
        placement: floor_corner
        shape: plant
        quantity: [1, 2]
        rooms: [restaurant]
      - type: coat check rack
        size_cm: {width: [120, 150], height: [160, 180], depth: [50, 60]}
        placement: floor_corner
        shape: rack
        rooms: [restaurant]
      - type: restaurant wall sconce
        size_cm: {width: [15, 25], height: [30, 45], depth: [12, 20]}
        placement: wall
        shape: lamp
        quantity: [2, 6]
        rooms: [restaurant]
      - type: restaurant wall art
        size_cm: {width: [80, 150], height: [60, 120], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [restaurant]
      - type: mirror panel wall
        size_cm: {width: [100, 200], height: [100, 150], depth: [2, 4]}
        placement: wall
        shape: mirror
        rooms: [restaurant]
      - type: daily specials chalkboard
        size_cm: {width: [50, 70], height: [70, 90], depth: [2, 3]}
        placement: wall
        shape: sign
        rooms: [restaurant]
      - type: table candle lantern
        size_cm: {width: [10, 12], height: [15, 20], depth: [10, 12]}
        placement: on_surface
        shape: lamp
        quantity: [1, 30]
        rooms: [restaurant]
      - type: bud vase with rose
        size_cm: {width: [6, 8], height: [20, 28], depth: [6, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 30]
        rooms: [restaurant]
      - type: wine bottle in cooler
        size_cm: {width: [20, 25], height: [40, 45], depth: [20, 25]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [restaurant]
      - type: bread basket
        size_cm: {width: [20, 25], height: [8, 12], depth: [15, 20]}
        placement: on_surface
        shape: basket
        quantity: [1, 12]
        rooms: [restaurant]
      - type: table setting with cutlery
        size_cm: {width: [40, 50], height: [2, 3], depth: [35, 40]}
        placement: on_surface
        shape: bowl
        quantity: [2, 16]
        rooms: [restaurant]
      - type: leather-bound menu
        size_cm: {width: [25, 30], height: [35, 40], depth: [1, 2]}
        placement: on_surface
        shape: book
        quantity: [4, 30]
        rooms: [restaurant]
      - type: reservation book
        size_cm: {width: [25, 30], height: [3, 5], depth: [35, 40]}
        placement: on_surface
        shape: book
        rooms: [restaurant]
      - type: water carafe bottle
        size_cm: {width: [8, 10], height: [25, 30], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [1, 30]
        rooms: [restaurant]
      - type: pepper mill
        size_cm: {width: [6, 7], height: [20, 30], depth: [6, 7]}
        placement: on_surface
        shape: bottle
        quantity: [1, 30]
        rooms: [restaurant]
      - type: restaurant bar counter
        size_cm: {width: [250, 450], height: [105, 115], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        holds: [liquor bottle, cocktail glass, beer bottle]
        rooms: [bar area]
      - type: bar back shelf
        size_cm: {width: [200, 400], height: [180, 220], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        holds: [liquor bottle]
        rooms: [bar area]
      - type: restaurant bar stool
        size_cm: {width: [40, 45], height: [75, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [3, 10]
        relation: {kind: in_front_of, of: restaurant bar counter}
        rooms: [bar area]
      - type: liquor bottle
        size_cm: {width: [8, 10], height: [28, 35], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [8, 30]
        rooms: [bar area]
      - type: cocktail glass
        size_cm: {width: [8, 10], height: [15, 18], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [2, 20]
        rooms: [bar area]
      - type: restaurant range
        size_cm: {width: [90, 150], height: [90, 95], depth: [75, 85]}
        placement: floor_wall
        shape: machine
        rooms: [kitchen]
      - type: reach-in refrigerator
        size_cm: {width: [70, 140], height: [200, 210], depth: [75, 85]}
        placement: floor_wall
        shape: cabinet
        rooms: [kitchen]
      - type: expo pass counter
        size_cm: {width: [150, 200], height: [120, 150], depth: [50, 60]}
        placement: floor_wall
        shape: counter
        holds: [plated entree, kitchen knife, roasted chicken]
        rooms: [kitchen]
      - type: plated entree
        size_cm: {width: [28, 30], height: [6, 10], depth: [28, 30]}
        placement: on_surface
        shape: bowl
        quantity: [1, 16]
        rooms: [kitchen]
      - type: restaurant service bin
        size_cm: {width: [40, 50], height: [60, 80], depth: [40, 50]}
        placement: floor_corner
        shape: bin
      - type: kitchen plate shelf
        size_cm: {width: [90, 150], height: [3, 5], depth: [30, 40]}
        placement: wall
        shape: shelf
        rooms: [kitchen]
      - type: bar area mirror
        size_cm: {width: [100, 150], height: [60, 90], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [bar area]
      - type: cafe chair
        size_cm: {width: [46, 52], height: [80, 90], depth: [48, 56]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 6]
        rooms: [restaurant]
      - type: fork
        size_cm: {width: [1.5, 3], height: [0.5, 1.5], depth: [13, 19]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [restaurant]
      - type: spoon
        size_cm: {width: [2, 4], height: [0.5, 1.5], depth: [15, 20]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [restaurant]
      - type: steak
        size_cm: {width: [30, 34], height: [4, 6], depth: [17, 21]}
        placement: "on_surface"
        shape: bowl
        rooms: [restaurant]
      - type: tall candle
        size_cm: {width: [10, 12], height: [40, 48], depth: [10, 12]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [restaurant]
      - type: japanese lantern
        size_cm: {width: [14, 18], height: [31, 39], depth: [14, 18]}
        placement: "on_surface"
        shape: lamp
        rooms: [restaurant]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [bar area]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [bar area]
      - type: kitchen knife
        size_cm: {width: [3, 5], height: [1.5, 2.5], depth: [22, 30]}
        placement: "on_surface"
        shape: box
        rooms: [kitchen]
      - type: roasted chicken
        size_cm: {width: [28, 32], height: [17, 21], depth: [18, 22]}
        placement: "on_surface"
        shape: bowl
        rooms: [kitchen]
  bar:
    rooms: [bar, back storage, restroom]
    objects:
      - type: long bar counter
        size_cm: {width: [250, 500], height: [105, 115], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        holds: [beer tap handle tower, whiskey bottle, cocktail shaker set, beer pint glass, bar mat, lime and garnish tray, bar tip jar, peanut bowl, cocktail coaster stack, bar pos terminal, beer bottle]
        rooms: [bar]
        materials: [mahogany, reclaimed wood, copper]
      - type: back bar liquor shelf
        size_cm: {width: [200, 400], height: [180, 240], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        holds: [whiskey bottle, small television]
        rooms: [bar]
        materials: [walnut, glass]
      - type: swivel bar stool
        size_cm: {width: [40, 45], height: [75, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [4, 12]
        relation: {kind: in_front_of, of: long bar counter}
        rooms: [bar]
        materials: [leather, chrome]
      - type: high-top pub table
        size_cm: {width: [60, 80], height: [100, 110], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [2, 8]
        holds: [beer pint glass, peanut bowl]
        rooms: [bar]
        materials: [oak]
      - type: high-top pub stool
        size_cm: {width: [35, 40], height: [75, 80], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        quantity: [4, 16]
        relation: {kind: around, of: high-top pub table}
        rooms: [bar]
      - type: leather booth seat
        size_cm: {width: [120, 180], height: [100, 120], depth: [60, 75]}
        placement: floor_wall
        shape: sofa
        quantity: [1, 4]
        rooms: [bar]
        materials: [leather]
      - type: booth table
        size_cm: {width: [100, 150], height: [74, 76], depth: [60, 75]}
        placement: floor_middle
        shape: table
        quantity: [1, 4]
        holds: [beer pint glass, peanut bowl, cocktail coaster stack, pillar candle]
        relation: {kind: in_front_of, of: leather booth seat}
        rooms: [bar]
      - type: under-bar glass washer
        size_cm: {width: [60, 60], height: [80, 85], depth: [60, 60]}
        placement: floor_wall
        shape: machine
        rooms: [bar]
      - type: keg cooler
        size_cm: {width: [100, 150], height: [90, 95], depth: [60, 70]}
        placement: floor_wall
        shape: cabinet
        rooms: [bar]
      - type: jukebox
        size_cm: {width: [80, 100], height: [150, 170], depth: [60, 70]}
        placement: floor_wall
        shape: machine
        rooms: [bar]
      - type: neon beer sign
        size_cm: {width: [50, 80], height: [30, 50], depth: [5, 8]}
        placement: wall
        shape: sign
        quantity: [1, 4]
        rooms: [bar]
      - type: sports bar tv
        size_cm: {width: [110, 165], height: [65, 95], depth: [5, 8]}
        placement: wall
        shape: screen
        quantity: [1, 4]
        rooms: [bar]
      - type: vintage bar mirror
        size_cm: {width: [80, 150], height: [60, 100], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [bar]
      - type: dartboard
        size_cm: {width: [45, 50], height: [45, 50], depth: [4, 5]}
        placement: wall
        shape: sphere
        rooms: [bar]
      - type: beer tap handle tower
        size_cm: {width: [40, 80], height: [40, 55], depth: [20, 30]}
        placement: on_surface
        shape: machine
        rooms: [bar]
      - type: whiskey bottle
        size_cm: {width: [8, 10], height: [28, 32], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [10, 30]
        rooms: [bar]
      - type: cocktail shaker set
        size_cm: {width: [20, 25], height: [25, 30], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [bar]
      - type: beer pint glass
        size_cm: {width: [8, 9], height: [15, 16], depth: [8, 9]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 24]
        rooms: [bar]
      - type: bar mat
        size_cm: {width: [40, 60], height: [1, 1], depth: [20, 30]}
        placement: on_surface
        shape: rug
        quantity: [1, 6]
        rooms: [bar]
      - type: lime and garnish tray
        size_cm: {width: [30, 35], height: [8, 10], depth: [12, 15]}
        placement: on_surface
        shape: box
        rooms: [bar]
      - type: bar tip jar
        size_cm: {width: [10, 14], height: [14, 18], depth: [10, 14]}
        placement: on_surface
        shape: cylinder
        rooms: [bar]
      - type: peanut bowl
        size_cm: {width: [12, 15], height: [5, 6], depth: [12, 15]}
        placement: on_surface
        shape: bowl
        quantity: [1, 12]
        rooms: [bar]
      - type: cocktail coaster stack
        size_cm: {width: [10, 10], height: [3, 5], depth: [10, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [bar]
      - type: bar pos terminal
        size_cm: {width: [35, 45], height: [30, 40], depth: [25, 35]}
        placement: on_surface
        shape: machine
        quantity: [1, 4]
        rooms: [bar]
      - type: beer keg
        size_cm: {width: [40, 42], height: [55, 60], depth: [40, 42]}
        placement: floor_middle
        shape: cylinder
        quantity: [2, 8]
        rooms: [back storage]
        materials: [stainless steel]
      - type: liquor case stack
        size_cm: {width: [30, 40], height: [30, 90], depth: [25, 35]}
        placement: floor_corner
        shape: box
        quantity: [1, 4]
        rooms: [back storage]
        materials: [cardboard]
      - type: back storage shelf
        size_cm: {width: [90, 120], height: [180, 200], depth: [45, 55]}
        placement: floor_wall
        shape: shelf
        holds: [glassware rack crate]
        rooms: [back storage]
      - type: glassware rack crate
        size_cm: {width: [50, 50], height: [10, 20], depth: [50, 50]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [back storage]
      - type: bar restroom sink
        size_cm: {width: [45, 60], height: [85, 90], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [restroom soap bottle]
        rooms: [restroom]
      - type: bar trash can
        size_cm: {width: [40, 50], height: [60, 80], depth: [40, 50]}
        placement: floor_corner
        shape: bin
      - type: storage room clipboard
        size_cm: {width: [23, 25], height: [30, 35], depth: [1, 2]}
        placement: wall
        shape: frame
        rooms: [back storage]
      - type: bar restroom toilet
        size_cm: {width: [36, 40], height: [72, 80], depth: [60, 70]}
        placement: floor_wall
        shape: box
        rooms: [restroom]
      - type: bar restroom hand dryer
        size_cm: {width: [25, 30], height: [25, 35], depth: [15, 20]}
        placement: wall
        shape: machine
        rooms: [restroom]
      - type: bar restroom mirror
        size_cm: {width: [45, 60], height: [60, 80], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [restroom]
      - type: bar restroom waste bin
        size_cm: {width: [25, 30], height: [40, 50], depth: [25, 30]}
        placement: floor_corner
        shape: bin
        rooms: [restroom]
      - type: restroom soap bottle
        size_cm: {width: [7, 9], height: [16, 20], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        rooms: [restroom]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [bar]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [bar]
      - type: dart game
        size_cm: {width: [42, 48], height: [42, 48], depth: [14, 18]}
        placement: wall
        shape: frame
        rooms: [bar]
      - type: full-size pool table
        size_cm: {width: [245, 265], height: [78, 86], depth: [135, 150]}
        placement: "floor_middle"
        shape: table
        rooms: [bar]
      - type: pillar candle
        size_cm: {width: [11, 14], height: [13, 17], depth: [11, 14]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [bar]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [back storage]
      - type: urinal
        size_cm: {width: [32, 38], height: [60, 90], depth: [26, 32]}
        placement: wall
        shape: bin
        quantity: [1, 3]
        rooms: [restroom]
      - type: toilet paper dispenser
        size_cm: {width: [14, 22], height: [14, 18], depth: [10, 17]}
        placement: wall
        shape: box
        rooms: [restroom]
      - type: small television
        size_cm: {width: [70, 95], height: [48, 70], depth: [10, 16]}
        placement: "on_surface"
        shape: screen
        rooms: [bar]
  game room:
    rooms: [game room, snack corner]
    objects:
      - type: billiards table
        size_cm: {width: [130, 160], height: [78, 82], depth: [240, 290]}
        placement: floor_middle
        shape: table
        holds: [cue chalk cube]
        rooms: [game room]
        materials: [mahogany, felt]
      - type: poker table
        size_cm: {width: [120, 150], height: [74, 76], depth: [120, 200]}
        placement: floor_middle
        shape: table
        holds: [poker chip case, playing card deck, dice set, chessboard, beer bottle]
        rooms: [game room]
        materials: [felt, walnut]
      - type: poker chair
        size_cm: {width: [50, 60], height: [85, 95], depth: [50, 60]}
        placement: floor_middle
        shape: chair
        quantity: [4, 8]
        relation: {kind: around, of: poker table}
        rooms: [game room]
        materials: [leather]
      - type: pinball machine
        size_cm: {width: [70, 75], height: [190, 200], depth: [130, 140]}
        placement: floor_wall
        shape: machine
        rooms: [game room]
      - type: retro arcade cabinet
        size_cm: {width: [65, 75], height: [170, 185], depth: [75, 85]}
        placement: floor_wall
        shape: machine
        quantity: [1, 3]
        rooms: [game room]
      - type: shuffleboard table
        size_cm: {width: [50, 60], height: [80, 82], depth: [270, 400]}
        placement: floor_middle
        shape: table
        holds: [shuffleboard puck set]
        rooms: [game room]
      - type: gaming sofa
        size_cm: {width: [180, 220], height: [80, 90], depth: [85, 95]}
        placement: floor_middle
        shape: sofa
        holds: [game controller]
        rooms: [game room]
        materials: [leather, faux leather]
      - type: gaming console cabinet
        size_cm: {width: [120, 180], height: [45, 60], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [chess set, game controller, video game console]
        rooms: [game room]
      - type: game shelf
        size_cm: {width: [80, 120], height: [150, 200], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        holds: [poker chip case, playing card deck, dice set, chess set, board game tower, table tennis bat]
        rooms: [game room]
      - type: billiard scoring abacus
        size_cm: {width: [80, 100], height: [15, 20], depth: [5, 8]}
        placement: wall
        shape: frame
        rooms: [game room]
      - type: wall-mounted cue holder
        size_cm: {width: [40, 60], height: [100, 120], depth: [8, 12]}
        placement: wall
        shape: rack
        rooms: [game room]
      - type: game room projector screen
        size_cm: {width: [180, 250], height: [110, 150], depth: [3, 5]}
        placement: wall
        shape: screen
        relation: {kind: facing, of: gaming sofa}
        rooms: [game room]
      - type: dart scoreboard
        size_cm: {width: [40, 50], height: [60, 70], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [game room]
      - type: electronic dart board
        size_cm: {width: [50, 55], height: [65, 70], depth: [8, 10]}
        placement: wall
        shape: machine
        rooms: [game room]
      - type: poker chip case
        size_cm: {width: [40, 45], height: [8, 10], depth: [20, 25]}
        placement: on_surface
        shape: box
        rooms: [game room]
      - type: playing card deck
        size_cm: {width: [6, 7], height: [2, 3], depth: [9, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [game room]
      - type: cue chalk cube
        size_cm: {width: [2, 3], height: [2, 3], depth: [2, 3]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [game room]
      - type: dice set
        size_cm: {width: [5, 10], height: [2, 3], depth: [5, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [game room]
      - type: chess set
        size_cm: {width: [35, 40], height: [8, 12], depth: [35, 40]}
        placement: on_surface
        shape: box
        rooms: [game room]
      - type: game controller
        size_cm: {width: [15, 16], height: [5, 6], depth: [10, 11]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [game room]
      - type: video game console
        size_cm: {width: [30, 40], height: [8, 40], depth: [20, 30]}
        placement: on_surface
        shape: machine
        rooms: [game room]
      - type: board game tower
        size_cm: {width: [30, 40], height: [20, 40], depth: [30, 40]}
        placement: on_surface
        shape: box
        rooms: [game room]
      - type: shuffleboard puck set
        size_cm: {width: [5, 6], height: [3, 3], depth: [5, 6]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 16]
        rooms: [game room]
      - type: mini fridge
        size_cm: {width: [45, 50], height: [50, 85], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [soda can pyramid, beer bottle]
        rooms: [snack corner]
      - type: snack counter
        size_cm: {width: [100, 150], height: [90, 95], depth: [50, 60]}
        placement: floor_wall
        shape: counter
        holds: [popcorn maker, soda can pyramid, snack bag]
        rooms: [snack corner]
      - type: popcorn maker
        size_cm: {width: [30, 40], height: [40, 50], depth: [25, 30]}
        placement: on_surface
        shape: machine
        rooms: [snack corner]
      - type: soda can pyramid
        size_cm: {width: [20, 30], height: [20, 30], depth: [10, 15]}
        placement: on_surface
        shape: cylinder
        rooms: [snack corner]
      - type: game room rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [150, 250]}
        placement: floor_middle
        shape: rug
      - type: snack bar stool
        size_cm: {width: [40, 45], height: [65, 75], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [1, 3]
        relation: {kind: in_front_of, of: snack counter}
        rooms: [snack corner]
      - type: snack corner menu sign
        size_cm: {width: [30, 45], height: [40, 60], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [snack corner]
      - type: dart game
        size_cm: {width: [42, 48], height: [42, 48], depth: [14, 18]}
        placement: wall
        shape: frame
        rooms: [game room]
      - type: indoor table tennis table
        size_cm: {width: [265, 280], height: [90, 100], depth: [165, 180]}
        placement: "floor_middle"
        shape: table
        rooms: [game room]
      - type: table tennis bat
        size_cm: {width: [14, 16], height: [1, 2], depth: [23, 27]}
        placement: "on_surface"
        shape: box
        quantity: [1, 2]
        rooms: [game room]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [game room]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [game room, snack corner]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [game room]
      - type: snack bag
        size_cm: {width: [12, 25], height: [19, 32], depth: [4, 10]}
        placement: "on_surface"
        shape: bag
        quantity: [1, 6]
        rooms: [snack corner]
  casino:
    rooms: [casino, cashier cage, high limit room]
    objects:
      - type: slot machine
        size_cm: {width: [55, 70], height: [170, 200], depth: [60, 70]}
        placement: floor_wall
        shape: machine
        quantity: [4, 20]
        holds: [cocktail drink]
        rooms: [casino]
        colors: [golden, crimson]
      - type: slot machine stool
        size_cm: {width: [40, 45], height: [70, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [4, 20]
        relation: {kind: in_front_of, of: slot machine}
        rooms: [casino]
        materials: [leather]
      - type: blackjack table
        size_cm: {width: [180, 220], height: [78, 80], depth: [100, 120]}
        placement: floor_middle
        shape: table
        quantity: [1, 6]
        holds: [dealer card shoe, casino chip rack, chip stack, table limit sign, cocktail drink, dealer tip box, card discard holder, beer bottle]
        rooms: [casino]
        materials: [felt, mahogany]
      - type: blackjack player chair
        size_cm: {width: [50, 55], height: [85, 95], depth: [50, 55]}
        placement: floor_middle
        shape: chair
        quantity: [5, 30]
        relation: {kind: around, of: blackjack table}
        rooms: [casino]
        materials: [leather]
      - type: roulette table
        size_cm: {width: [250, 300], height: [78, 80], depth: [120, 140]}
        placement: floor_middle
        shape: table
        quantity: [1, 4]
        holds: [roulette wheel, casino chip rack, chip stack, table limit sign, dealer tip box]
        rooms: [casino]
        materials: [felt, mahogany]
      - type: craps table
        size_cm: {width: [300, 400], height: [80, 85], depth: [130, 150]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [casino chip rack, chip stack, dice pair, table limit sign, dealer tip box]
        rooms: [casino]
        materials: [felt]
      - type: baccarat table
        size_cm: {width: [240, 280], height: [78, 80], depth: [120, 140]}
        placement: floor_middle
        shape: table
        holds: [dealer card shoe, casino chip rack, chip stack, table limit sign, dealer tip box, card discard holder]
        rooms: [casino]
      - type: casino carpet runner
        size_cm: {width: [200, 400], height: [1, 2], depth: [250, 450]}
        placement: floor_middle
        shape: rug
        rooms: [casino]
        materials: [wool]
        colors: [crimson, golden]
      - type: velvet rope stanchion
        size_cm: {width: [30, 35], height: [95, 100], depth: [30, 35]}
        placement: floor_middle
        shape: cylinder
        quantity: [2, 8]
        rooms: [casino]
        materials: [brass, velvet]
      - type: crystal wall sconce
        size_cm: {width: [25, 40], height: [40, 60], depth: [15, 20]}
        placement: wall
        shape: lamp
        quantity: [2, 8]
        rooms: [casino]
        materials: [glass, brass]
      - type: jackpot display sign
        size_cm: {width: [100, 200], height: [50, 80], depth: [10, 15]}
        placement: wall
        shape: screen
        quantity: [1, 3]
        rooms: [casino]
      - type: casino security dome camera
        size_cm: {width: [15, 20], height: [10, 15], depth: [15, 20]}
        placement: wall
        shape: sphere
        quantity: [2, 6]
        rooms: [casino]
      - type: gilded wall panel mirror
        size_cm: {width: [80, 120], height: [150, 200], depth: [3, 5]}
        placement: wall
        shape: mirror
        quantity: [1, 3]
        rooms: [casino]
      - type: roulette wheel
        size_cm: {width: [75, 82], height: [15, 20], depth: [75, 82]}
        placement: on_surface
        shape: cylinder
        rooms: [casino]
      - type: dealer card shoe
        size_cm: {width: [15, 20], height: [10, 15], depth: [30, 35]}
        placement: on_surface
        shape: box
        rooms: [casino]
      - type: casino chip rack
        size_cm: {width: [40, 50], height: [6, 8], depth: [20, 25]}
        placement: on_surface
        shape: box
        rooms: [casino]
      - type: chip stack
        size_cm: {width: [4, 4], height: [5, 15], depth: [4, 4]}
        placement: on_surface
        shape: cylinder
        quantity: [4, 30]
        rooms: [casino]
      - type: dice pair
        size_cm: {width: [2, 2], height: [2, 2], depth: [4, 4]}
        placement: on_surface
        shape: box
        rooms: [casino]
      - type: table limit sign
        size_cm: {width: [10, 15], height: [10, 15], depth: [5, 8]}
        placement: on_surface
        shape: sign
        quantity: [1, 12]
        rooms: [casino]
      - type: cocktail drink
        size_cm: {width: [8, 10], height: [12, 18], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [1, 24]
        rooms: [casino]
      - type: dealer tip box
        size_cm: {width: [10, 15], height: [10, 15], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [casino]
      - type: card discard holder
        size_cm: {width: [10, 15], height: [12, 15], depth: [5, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [casino]
      - type: cashier cage counter
        size_cm: {width: [200, 400], height: [110, 120], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [cash counting machine, chip exchange tray]
        rooms: [cashier cage]
        materials: [brass, glass]
      - type: cash counting machine
        size_cm: {width: [25, 30], height: [25, 30], depth: [25, 30]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [cashier cage]
      - type: chip exchange tray
        size_cm: {width: [40, 50], height: [5, 8], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [cashier cage]
      - type: high limit lounge armchair
        size_cm: {width: [80, 95], height: [80, 95], depth: [80, 95]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        rooms: [high limit room]
        materials: [velvet]
      - type: champagne ice bucket stand
        size_cm: {width: [25, 30], height: [70, 80], depth: [25, 30]}
        placement: floor_middle
        shape: bin
        relation: {kind: near, of: high limit lounge armchair}
        rooms: [high limit room]
      - type: ashtray stand
        size_cm: {width: [25, 30], height: [60, 70], depth: [25, 30]}
        placement: floor_corner
        shape: cylinder
        quantity: [1, 4]
        materials: [brass]
      - type: cashier stool
        size_cm: {width: [40, 45], height: [70, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [2, 4]
        relation: {kind: in_front_of, of: cashier cage counter}
        rooms: [cashier cage]
      - type: cashier safe cabinet
        size_cm: {width: [60, 90], height: [100, 150], depth: [60, 70]}
        placement: floor_wall
        shape: cabinet
        rooms: [cashier cage]
      - type: cashier cage window sign
        size_cm: {width: [40, 60], height: [15, 25], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [cashier cage]
      - type: high limit baccarat table
        size_cm: {width: [200, 240], height: [78, 80], depth: [100, 120]}
        placement: floor_middle
        shape: table
        holds: [high limit champagne flute, tall candle]
        rooms: [high limit room]
      - type: high limit wall sconce
        size_cm: {width: [20, 30], height: [35, 50], depth: [12, 18]}
        placement: wall
        shape: lamp
        quantity: [2, 4]
        rooms: [high limit room]
      - type: high limit champagne flute
        size_cm: {width: [7, 8], height: [22, 25], depth: [7, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 12]
        rooms: [high limit room]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [casino]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [casino]
      - type: tall candle
        size_cm: {width: [10, 12], height: [40, 48], depth: [10, 12]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [high limit room]
  gym:
    rooms: [gym, locker area, studio room]
    objects:
      - type: treadmill
        size_cm: {width: [75, 90], height: [140, 160], depth: [180, 210]}
        placement: floor_middle
        shape: machine
        quantity: [2, 10]
        rooms: [gym]
      - type: stationary bike
        size_cm: {width: [55, 65], height: [120, 140], depth: [100, 120]}
        placement: floor_middle
        shape: machine
        quantity: [2, 8]
        rooms: [gym]
      - type: squat rack
        size_cm: {width: [120, 150], height: [220, 240], depth: [120, 150]}
        placement: floor_wall
        shape: rack
        quantity: [1, 3]
        holds: [weight plate stack]
        rooms: [gym]
        materials: [powder-coated steel]
      - type: adjustable weight bench
        size_cm: {width: [55, 65], height: [45, 120], depth: [130, 150]}
        placement: floor_middle
        shape: bench
        quantity: [1, 4]
        holds: [gym towel]
        relation: {kind: in_front_of, of: squat rack}
        rooms: [gym]
      - type: dumbbell rack stand
        size_cm: {width: [150, 250], height: [80, 100], depth: [50, 60]}
        placement: floor_wall
        shape: rack
        quantity: [1, 2]
        holds: [gym dumbbell, spray bottle of disinfectant]
        rooms: [gym]
      - type: cable crossover machine
        size_cm: {width: [300, 400], height: [220, 240], depth: [80, 100]}
        placement: floor_wall
        shape: machine
        rooms: [gym]
      - type: leg press machine
        size_cm: {width: [150, 180], height: [130, 150], depth: [200, 220]}
        placement: floor_middle
        shape: machine
        rooms: [gym]
      - type: kettlebell rack
        size_cm: {width: [100, 120], height: [70, 90], depth: [40, 50]}
        placement: floor_wall
        shape: rack
        holds: [cast iron kettlebell, spray bottle of disinfectant, resistance band bag, jump rope, foam yoga block]
        rooms: [gym]
      - type: rubber gym flooring tile
        size_cm: {width: [100, 200], height: [1, 3], depth: [100, 200]}
        placement: floor_middle
        shape: rug
        quantity: [2, 8]
        rooms: [gym]
        materials: [rubber]
      - type: plyo box
        size_cm: {width: [50, 75], height: [50, 75], depth: [60, 75]}
        placement: floor_middle
        shape: box
        quantity: [1, 4]
        holds: [gym towel, resistance band bag, jump rope, foam yoga block]
        rooms: [gym]
      - type: gym wall mirror
        size_cm: {width: [150, 300], height: [180, 200], depth: [1, 2]}
        placement: wall
        shape: mirror
        quantity: [1, 4]
        rooms: [gym]
      - type: gym tv screen
        size_cm: {width: [110, 140], height: [65, 85], depth: [5, 8]}
        placement: wall
        shape: screen
        quantity: [1, 3]
        rooms: [gym]
      - type: motivational quote decal
        size_cm: {width: [100, 200], height: [30, 60], depth: [0.2, 0.5]}
        placement: wall
        shape: sign
        rooms: [gym]
      - type: battle rope anchor
        size_cm: {width: [10, 20], height: [10, 20], depth: [8, 12]}
        placement: wall
        shape: box
        rooms: [gym]
      - type: gym dumbbell
        size_cm: {width: [25, 45], height: [12, 20], depth: [12, 20]}
        placement: on_surface
        shape: box
        quantity: [6, 30]
        rooms: [gym]
      - type: cast iron kettlebell
        size_cm: {width: [18, 25], height: [22, 32], depth: [14, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [gym]
      - type: weight plate stack
        size_cm: {width: [45, 45], height: [10, 30], depth: [45, 45]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [gym]
      - type: spray bottle of disinfectant
        size_cm: {width: [8, 10], height: [25, 28], depth: [6, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [gym]
      - type: gym towel
        size_cm: {width: [30, 35], height: [3, 5], depth: [20, 25]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [gym]
      - type: resistance band bag
        size_cm: {width: [20, 25], height: [8, 10], depth: [15, 20]}
        placement: on_surface
        shape: bag
        rooms: [gym]
      - type: jump rope
        size_cm: {width: [15, 20], height: [5, 6], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [gym]
      - type: foam yoga block
        size_cm: {width: [23, 23], height: [8, 10], depth: [15, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [gym]
      - type: gym locker
        size_cm: {width: [90, 120], height: [180, 200], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        quantity: [2, 6]
        rooms: [locker area]
      - type: gym locker bench
        size_cm: {width: [120, 180], height: [45, 45], depth: [30, 40]}
        placement: floor_middle
        shape: bench
        quantity: [1, 3]
        holds: [protein shaker bottle]
        rooms: [locker area]
      - type: protein shaker bottle
        size_cm: {width: [9, 10], height: [20, 24], depth: [9, 10]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [locker area]
      - type: yoga mat
        size_cm: {width: [61, 61], height: [0.5, 1], depth: [173, 183]}
        placement: floor_middle
        shape: rug
        quantity: [4, 20]
        rooms: [studio room]
      - type: foam roller
        size_cm: {width: [15, 15], height: [15, 15], depth: [45, 90]}
        placement: floor_middle
        shape: cylinder
        quantity: [2, 8]
        rooms: [studio room]
      - type: stability ball
        size_cm: {width: [55, 75], height: [55, 75], depth: [55, 75]}
        placement: floor_middle
        shape: sphere
        quantity: [2, 8]
        rooms: [studio room]
      - type: gym reception counter
        size_cm: {width: [150, 220], height: [105, 110], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        holds: [gym check-in scanner, gym clipboard]
      - type: gym check-in scanner
        size_cm: {width: [12, 15], height: [15, 20], depth: [10, 15]}
        placement: on_surface
        shape: machine
      - type: gym clipboard
        size_cm: {width: [23, 23], height: [2, 2], depth: [32, 32]}
        placement: on_surface
        shape: book
      - type: locker area standing mirror
        size_cm: {width: [50, 70], height: [150, 180], depth: [25, 35]}
        placement: floor_wall
        shape: mirror
        rooms: [locker area]
      - type: locker area towel shelf
        size_cm: {width: [60, 90], height: [3, 5], depth: [30, 35]}
        placement: wall
        shape: shelf
        rooms: [locker area]
      - type: studio wall mirror
        size_cm: {width: [150, 300], height: [180, 200], depth: [1, 2]}
        placement: wall
        shape: mirror
        rooms: [studio room]
      - type: instructor sound system
        size_cm: {width: [40, 60], height: [30, 50], depth: [30, 40]}
        placement: on_surface
        shape: machine
        rooms: [studio room]
      - type: studio equipment bench
        size_cm: {width: [120, 180], height: [45, 50], depth: [40, 50]}
        placement: floor_wall
        shape: bench
        holds: [instructor sound system]
        rooms: [studio room]
      - type: abdominal bench
        size_cm: {width: [60, 74], height: [78, 96], depth: [174, 212]}
        placement: "floor_middle"
        shape: bench
        rooms: [gym]
      - type: fitness tower
        size_cm: {width: [195, 225], height: [195, 220], depth: [160, 185]}
        placement: "floor_wall"
        shape: machine
        rooms: [gym]
      - type: punching ball
        size_cm: {width: [42, 50], height: [140, 165], depth: [42, 50]}
        placement: "floor_middle"
        shape: cylinder
        rooms: [gym]
      - type: towel rack
        size_cm: {width: [50, 65], height: [38, 50], depth: [7, 18]}
        placement: wall
        shape: rack
        rooms: [locker area]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [locker area]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [studio room]
  hair salon:
    rooms: [hair salon, wash area, back room]
    objects:
      - type: styling chair
        size_cm: {width: [60, 70], height: [90, 110], depth: [65, 75]}
        placement: floor_middle
        shape: chair
        quantity: [2, 8]
        rooms: [hair salon]
        materials: [leather, faux leather, chrome]
      - type: styling station
        size_cm: {width: [90, 120], height: [80, 90], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        quantity: [2, 8]
        holds: [blow dryer, hair straightener, round brush set, barbicide jar, hairspray can, hair clip tray, hair brush, comb]
        rooms: [hair salon]
        materials: [white oak, marble]
      - type: salon mirror
        size_cm: {width: [70, 100], height: [100, 150], depth: [3, 5]}
        placement: wall
        shape: mirror
        quantity: [2, 8]
        relation: {kind: aligned, of: styling station}
        rooms: [hair salon]
      - type: rolling trolley
        size_cm: {width: [35, 45], height: [80, 90], depth: [35, 45]}
        placement: floor_middle
        shape: cabinet
        quantity: [2, 6]
        holds: [blow dryer, hair straightener, round brush set, hair clip tray]
        relation: {kind: beside, of: styling chair}
        rooms: [hair salon]
      - type: hood dryer chair
        size_cm: {width: [65, 75], height: [140, 160], depth: [80, 100]}
        placement: floor_wall
        shape: chair
        quantity: [1, 3]
        rooms: [hair salon]
      - type: salon reception desk
        size_cm: {width: [150, 200], height: [105, 110], depth: [50, 70]}
        placement: floor_wall
        shape: counter
        holds: [nail polish rack, appointment tablet, fashion magazine]
        rooms: [hair salon]
        materials: [white oak, marble]
      - type: salon waiting sofa
        size_cm: {width: [150, 200], height: [80, 90], depth: [75, 85]}
        placement: floor_wall
        shape: sofa
        holds: [fashion magazine]
        rooms: [hair salon]
      - type: retail product shelf
        size_cm: {width: [80, 120], height: [180, 200], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [hairspray can, shampoo retail bottle]
        rooms: [hair salon]
        materials: [glass]
      - type: manicure table
        size_cm: {width: [90, 110], height: [75, 78], depth: [40, 50]}
        placement: floor_middle
        shape: table
        holds: [nail polish rack, lipstick]
        rooms: [hair salon]
      - type: manicure stool
        size_cm: {width: [35, 40], height: [50, 60], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        quantity: [1, 2]
        relation: {kind: in_front_of, of: manicure table}
        rooms: [hair salon]
      - type: salon price list sign
        size_cm: {width: [40, 60], height: [60, 80], depth: [1, 3]}
        placement: wall
        shape: sign
        rooms: [hair salon]
      - type: vanity bulb strip
        size_cm: {width: [60, 100], height: [8, 10], depth: [8, 10]}
        placement: wall
        shape: lamp
        quantity: [2, 8]
        rooms: [hair salon]
      - type: hair dryer holder
        size_cm: {width: [15, 20], height: [20, 25], depth: [12, 15]}
        placement: wall
        shape: rack
        quantity: [2, 8]
        rooms: [hair salon]
      - type: blow dryer
        size_cm: {width: [20, 28], height: [22, 28], depth: [8, 10]}
        placement: on_surface
        shape: machine
        quantity: [2, 16]
        rooms: [hair salon]
      - type: hair straightener
        size_cm: {width: [4, 5], height: [3, 4], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [hair salon]
      - type: round brush set
        size_cm: {width: [8, 10], height: [25, 30], depth: [5, 8]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [hair salon]
      - type: barbicide jar
        size_cm: {width: [10, 12], height: [22, 26], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [hair salon]
      - type: hairspray can
        size_cm: {width: [6, 7], height: [22, 26], depth: [6, 7]}
        placement: on_surface
        shape: bottle
        quantity: [2, 20]
        rooms: [hair salon]
      - type: shampoo retail bottle
        size_cm: {width: [6, 8], height: [20, 24], depth: [5, 6]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [hair salon]
      - type: hair clip tray
        size_cm: {width: [15, 20], height: [3, 5], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [hair salon]
      - type: nail polish rack
        size_cm: {width: [30, 45], height: [30, 45], depth: [8, 10]}
        placement: on_surface
        shape: rack
        rooms: [hair salon]
      - type: appointment tablet
        size_cm: {width: [20, 25], height: [2, 3], depth: [25, 30]}
        placement: on_surface
        shape: screen
        rooms: [hair salon]
      - type: fashion magazine
        size_cm: {width: [21, 23], height: [1, 1], depth: [28, 30]}
        placement: on_surface
        shape: book
        quantity: [2, 16]
        rooms: [hair salon]
      - type: shampoo bowl chair unit
        size_cm: {width: [60, 70], height: [90, 100], depth: [120, 140]}
        placement: floor_wall
        shape: chair
        quantity: [1, 4]
        rooms: [wash area]
      - type: towel warmer cabinet
        size_cm: {width: [40, 50], height: [45, 55], depth: [30, 40]}
        placement: floor_wall
        shape: cabinet
        holds: [salon towel stack, conditioner bottle]
        rooms: [wash area]
      - type: salon towel stack
        size_cm: {width: [30, 35], height: [15, 30], depth: [25, 30]}
        placement: on_surface
        shape: box
        rooms: [wash area]
      - type: color mixing bar
        size_cm: {width: [90, 150], height: [90, 95], depth: [50, 60]}
        placement: floor_wall
        shape: counter
        holds: [hair color tube]
        rooms: [back room]
      - type: hair color tube
        size_cm: {width: [3, 4], height: [15, 18], depth: [3, 4]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [back room]
      - type: hair sweep bin
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: wash area wall shelf
        size_cm: {width: [60, 90], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        holds: [conditioner bottle]
        rooms: [wash area]
      - type: conditioner bottle
        size_cm: {width: [6, 8], height: [20, 24], depth: [5, 6]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [wash area]
      - type: back room supply shelf
        size_cm: {width: [80, 120], height: [180, 200], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        rooms: [back room]
      - type: back room washer
        size_cm: {width: [60, 60], height: [85, 85], depth: [55, 65]}
        placement: floor_wall
        shape: machine
        rooms: [back room]
      - type: back room wall clock
        size_cm: {width: [25, 30], height: [25, 30], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [back room]
      - type: wash area trolley
        size_cm: {width: [35, 45], height: [80, 90], depth: [35, 45]}
        placement: floor_middle
        shape: cabinet
        rooms: [wash area]
      - type: hair brush
        size_cm: {width: [16, 22], height: [2, 4], depth: [4, 6]}
        placement: "on_surface"
        shape: box
        rooms: [hair salon]
      - type: comb
        size_cm: {width: [10, 14], height: [0.3, 1], depth: [3, 5]}
        placement: "on_surface"
        shape: box
        rooms: [hair salon]
      - type: lipstick
        size_cm: {width: [1.5, 2.5], height: [8, 11], depth: [1.5, 2.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [hair salon]
      - type: standing reading lamp
        size_cm: {width: [36, 44], height: [130, 155], depth: [52, 64]}
        placement: "floor_corner"
        shape: lamp
        rooms: [hair salon]
      - type: towel rack
        size_cm: {width: [50, 65], height: [38, 50], depth: [7, 18]}
        placement: wall
        shape: rack
        rooms: [wash area]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [back room]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [hair salon]
  arcade:
    rooms: [arcade, prize counter area, party room]
    objects:
      - type: upright arcade cabinet
        size_cm: {width: [65, 80], height: [170, 195], depth: [70, 90]}
        placement: floor_wall
        shape: machine
        quantity: [4, 20]
        holds: [game ticket pile]
        rooms: [arcade]
        colors: [black, electric blue, magenta]
      - type: racing simulator cabinet
        size_cm: {width: [90, 120], height: [150, 180], depth: [150, 200]}
        placement: floor_middle
        shape: machine
        quantity: [1, 4]
        holds: [soda cup with lid]
        rooms: [arcade]
      - type: claw crane machine
        size_cm: {width: [75, 90], height: [180, 200], depth: [75, 90]}
        placement: floor_wall
        shape: machine
        quantity: [1, 4]
        holds: [plush prize]
        rooms: [arcade]
      - type: skee-ball lane
        size_cm: {width: [70, 80], height: [100, 230], depth: [300, 400]}
        placement: floor_middle
        shape: machine
        quantity: [2, 6]
        holds: [game ticket pile]
        rooms: [arcade]
      - type: air hockey arcade table
        size_cm: {width: [120, 150], height: [80, 85], depth: [220, 240]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [soda cup with lid]
        rooms: [arcade]
      - type: dance rhythm machine
        size_cm: {width: [150, 200], height: [200, 230], depth: [150, 200]}
        placement: floor_middle
        shape: machine
        rooms: [arcade]
      - type: basketball arcade game
        size_cm: {width: [120, 150], height: [230, 280], depth: [250, 290]}
        placement: floor_middle
        shape: machine
        quantity: [1, 2]
        rooms: [arcade]
      - type: pinball table
        size_cm: {width: [70, 75], height: [190, 200], depth: [130, 140]}
        placement: floor_wall
        shape: machine
        quantity: [2, 6]
        rooms: [arcade]
      - type: token exchange machine
        size_cm: {width: [45, 60], height: [160, 180], depth: [40, 50]}
        placement: floor_wall
        shape: machine
        holds: [token cup stack]
        rooms: [arcade]
      - type: arcade cabinet stool
        size_cm: {width: [35, 40], height: [60, 75], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        quantity: [2, 10]
        relation: {kind: in_front_of, of: upright arcade cabinet}
        rooms: [arcade]
      - type: neon arcade sign
        size_cm: {width: [80, 150], height: [40, 70], depth: [5, 8]}
        placement: wall
        shape: sign
        quantity: [1, 3]
        rooms: [arcade]
      - type: led strip panel
        size_cm: {width: [150, 300], height: [5, 10], depth: [2, 3]}
        placement: wall
        shape: lamp
        quantity: [2, 6]
        rooms: [arcade]
      - type: high score screen
        size_cm: {width: [80, 120], height: [45, 70], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [arcade]
      - type: token cup stack
        size_cm: {width: [10, 12], height: [10, 20], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        rooms: [arcade]
      - type: game ticket pile
        size_cm: {width: [15, 25], height: [5, 10], depth: [10, 20]}
        placement: on_surface
        shape: box
        rooms: [arcade]
      - type: plush prize
        size_cm: {width: [20, 30], height: [20, 30], depth: [15, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [arcade]
      - type: soda cup with lid
        size_cm: {width: [9, 10], height: [15, 18], depth: [9, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [arcade]
      - type: prize display case
        size_cm: {width: [150, 250], height: [100, 110], depth: [50, 60]}
        placement: floor_wall
        shape: counter
        holds: [stuffed prize animal, candy prize jar, toy prize bin, prize counter register, snack bag, rubik's cube]
        rooms: [prize counter area]
        materials: [glass]
      - type: prize wall shelf
        size_cm: {width: [150, 300], height: [180, 220], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        holds: [stuffed prize animal, candy prize jar, teddy bear]
        rooms: [prize counter area]
      - type: ticket counter machine
        size_cm: {width: [40, 50], height: [100, 120], depth: [40, 50]}
        placement: floor_wall
        shape: machine
        rooms: [prize counter area]
      - type: stuffed prize animal
        size_cm: {width: [25, 40], height: [25, 40], depth: [15, 25]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [prize counter area]
      - type: candy prize jar
        size_cm: {width: [12, 18], height: [20, 30], depth: [12, 18]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [prize counter area]
      - type: toy prize bin
        size_cm: {width: [25, 30], height: [15, 20], depth: [25, 30]}
        placement: on_surface
        shape: bin
        quantity: [2, 12]
        rooms: [prize counter area]
      - type: prize counter register
        size_cm: {width: [35, 45], height: [25, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [prize counter area]
      - type: party table
        size_cm: {width: [150, 240], height: [74, 76], depth: [75, 90]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [birthday cake, party balloon bunch, pizza box, wrapped gift, hamburger]
        rooms: [party room]
      - type: party chair
        size_cm: {width: [42, 48], height: [78, 85], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [6, 20]
        relation: {kind: around, of: party table}
        rooms: [party room]
      - type: birthday cake
        size_cm: {width: [25, 35], height: [12, 20], depth: [25, 35]}
        placement: on_surface
        shape: bowl
        rooms: [party room]
      - type: party balloon bunch
        size_cm: {width: [40, 60], height: [60, 100], depth: [40, 60]}
        placement: on_surface
        shape: sphere
        quantity: [1, 6]
        rooms: [party room]
      - type: pizza box
        size_cm: {width: [35, 40], height: [4, 5], depth: [35, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [party room]
      - type: arcade trash can
        size_cm: {width: [40, 50], height: [70, 90], depth: [40, 50]}
        placement: floor_corner
        shape: bin
      - type: prize price sign
        size_cm: {width: [60, 100], height: [30, 50], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [prize counter area]
      - type: party room banner
        size_cm: {width: [100, 200], height: [30, 50], depth: [0.5, 1]}
        placement: wall
        shape: sign
        rooms: [party room]
      - type: party gift table
        size_cm: {width: [90, 120], height: [74, 76], depth: [50, 60]}
        placement: floor_wall
        shape: table
        rooms: [party room]
      - type: dart game
        size_cm: {width: [42, 48], height: [42, 48], depth: [14, 18]}
        placement: wall
        shape: frame
        rooms: [arcade]
      - type: snack bag
        size_cm: {width: [12, 25], height: [19, 32], depth: [4, 10]}
        placement: "on_surface"
        shape: bag
        quantity: [1, 6]
        rooms: [prize counter area]
      - type: teddy bear
        size_cm: {width: [28, 38], height: [28, 36], depth: [18, 26]}
        placement: "on_surface"
        shape: sphere
        rooms: [prize counter area]
      - type: rubik's cube
        size_cm: {width: [5.5, 6.5], height: [5.5, 6.5], depth: [5.5, 6.5]}
        placement: "on_surface"
        shape: box
        rooms: [prize counter area]
      - type: wrapped gift
        size_cm: {width: [20, 26], height: [22, 28], depth: [16, 20]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [party room]
      - type: hamburger
        size_cm: {width: [10, 12], height: [8, 10], depth: [10, 12]}
        placement: "on_surface"
        shape: bowl
        quantity: [1, 4]
        rooms: [party room]
  spa:
    rooms: [spa, treatment room, relaxation lounge]
    objects:
      - type: spa reception counter
        size_cm: {width: [150, 220], height: [100, 110], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [essential oil diffuser, orchid in ceramic pot, stacked river stones, japanese lantern, lucky bamboo]
        rooms: [spa]
        materials: [teak, travertine]
      - type: spa retail display shelf
        size_cm: {width: [80, 120], height: [150, 180], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        holds: [essential oil diffuser, spa product jar, stacked river stones, bonsai tree]
        rooms: [spa]
        materials: [bamboo, teak]
      - type: indoor zen water fountain
        size_cm: {width: [50, 80], height: [80, 120], depth: [30, 50]}
        placement: floor_corner
        shape: box
        rooms: [spa]
        materials: [slate]
      - type: bamboo plant pot
        size_cm: {width: [40, 60], height: [120, 180], depth: [40, 60]}
        placement: floor_corner
        shape: plant
        quantity: [1, 3]
        rooms: [spa]
      - type: spa waiting bench
        size_cm: {width: [120, 160], height: [45, 45], depth: [40, 50]}
        placement: floor_wall
        shape: bench
        rooms: [spa]
        materials: [teak]
      - type: spa slipper rack
        size_cm: {width: [50, 70], height: [60, 80], depth: [25, 30]}
        placement: floor_wall
        shape: rack
        rooms: [spa]
      - type: robe wall hook
        size_cm: {width: [8, 12], height: [10, 15], depth: [6, 8]}
        placement: wall
        shape: rack
        quantity: [2, 6]
        rooms: [spa]
      - type: spa menu board
        size_cm: {width: [40, 60], height: [60, 80], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [spa]
      - type: salt stone wall lamp
        size_cm: {width: [20, 30], height: [30, 40], depth: [15, 20]}
        placement: wall
        shape: lamp
        quantity: [2, 4]
        rooms: [spa]
      - type: zen landscape canvas
        size_cm: {width: [60, 100], height: [40, 60], depth: [3, 4]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [spa]
      - type: essential oil diffuser
        size_cm: {width: [12, 16], height: [15, 20], depth: [12, 16]}
        placement: on_surface
        shape: machine
        rooms: [spa]
      - type: spa product jar
        size_cm: {width: [6, 10], height: [6, 10], depth: [6, 10]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [spa]
      - type: orchid in ceramic pot
        size_cm: {width: [15, 20], height: [40, 55], depth: [15, 20]}
        placement: on_surface
        shape: plant
        rooms: [spa]
      - type: stacked river stones
        size_cm: {width: [10, 15], height: [15, 25], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [spa]
      - type: massage table
        size_cm: {width: [70, 80], height: [65, 85], depth: [185, 200]}
        placement: floor_middle
        shape: bed
        holds: [rolled spa towel]
        rooms: [treatment room]
        materials: [vinyl]
      - type: massage stool
        size_cm: {width: [40, 45], height: [50, 65], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        relation: {kind: beside, of: massage table}
        rooms: [treatment room]
      - type: hot stone warmer cart
        size_cm: {width: [50, 60], height: [80, 90], depth: [40, 50]}
        placement: floor_middle
        shape: cabinet
        holds: [hot stone warmer, massage oil bottle, tea light candle tray]
        relation: {kind: near, of: massage table}
        rooms: [treatment room]
      - type: towel cabinet
        size_cm: {width: [50, 60], height: [90, 110], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [massage oil bottle, rolled spa towel, tea light candle tray, pillar candle]
        rooms: [treatment room]
      - type: facial steamer
        size_cm: {width: [40, 50], height: [120, 150], depth: [40, 50]}
        placement: floor_middle
        shape: machine
        rooms: [treatment room]
      - type: hot stone warmer
        size_cm: {width: [40, 45], height: [20, 25], depth: [30, 35]}
        placement: on_surface
        shape: machine
        rooms: [treatment room]
      - type: massage oil bottle
        size_cm: {width: [6, 7], height: [15, 18], depth: [6, 7]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [treatment room]
      - type: rolled spa towel
        size_cm: {width: [30, 35], height: [10, 12], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 20]
        rooms: [treatment room]
      - type: tea light candle tray
        size_cm: {width: [25, 30], height: [4, 6], depth: [15, 20]}
        placement: on_surface
        shape: box
        quantity: [1, 4]
        rooms: [treatment room]
      - type: relaxation lounger
        size_cm: {width: [65, 75], height: [80, 100], depth: [160, 190]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        rooms: [relaxation lounge]
        materials: [teak, linen]
      - type: lounge side table
        size_cm: {width: [40, 50], height: [45, 55], depth: [40, 50]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [cucumber water dispenser, herbal tea cup, pillar candle]
        relation: {kind: beside, of: relaxation lounger}
        rooms: [relaxation lounge]
      - type: cucumber water dispenser
        size_cm: {width: [20, 25], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: bottle
        rooms: [relaxation lounge]
      - type: herbal tea cup
        size_cm: {width: [8, 10], height: [7, 9], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [relaxation lounge]
      - type: spa linen hamper
        size_cm: {width: [40, 50], height: [60, 75], depth: [40, 50]}
        placement: floor_corner
        shape: basket
        materials: [wicker]
      - type: treatment room wall art
        size_cm: {width: [50, 70], height: [40, 60], depth: [3, 4]}
        placement: wall
        shape: frame
        rooms: [treatment room]
      - type: relaxation lounge fountain
        size_cm: {width: [40, 60], height: [60, 90], depth: [30, 40]}
        placement: floor_corner
        shape: box
        rooms: [relaxation lounge]
      - type: relaxation wall sconce
        size_cm: {width: [15, 20], height: [25, 35], depth: [12, 15]}
        placement: wall
        shape: lamp
        quantity: [2, 4]
        rooms: [relaxation lounge]
      - type: japanese lantern
        size_cm: {width: [14, 18], height: [31, 39], depth: [14, 18]}
        placement: "on_surface"
        shape: lamp
        rooms: [spa]
      - type: bonsai tree
        size_cm: {width: [38, 48], height: [38, 48], depth: [32, 40]}
        placement: "on_surface"
        shape: plant
        rooms: [spa]
      - type: lucky bamboo
        size_cm: {width: [12, 16], height: [28, 36], depth: [11, 15]}
        placement: "on_surface"
        shape: plant
        rooms: [spa]
      - type: stone lantern
        size_cm: {width: [34, 42], height: [72, 88], depth: [30, 36]}
        placement: "floor_corner"
        shape: lamp
        rooms: [spa]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [treatment room]
      - type: pillar candle
        size_cm: {width: [11, 14], height: [13, 17], depth: [11, 14]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [treatment room, relaxation lounge]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [relaxation lounge]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [relaxation lounge]
  concert hall:
    rooms: [concert hall, backstage, lobby bar]
    objects:
      - type: concert stage
        size_cm: {width: [400, 500], height: [80, 110], depth: [250, 400]}
        placement: floor_wall
        shape: box
        rooms: [concert hall]
      - type: grand piano
        size_cm: {width: [150, 155], height: [100, 105], depth: [190, 275]}
        placement: floor_middle
        shape: table
        holds: [piano metronome]
        rooms: [concert hall]
        materials: [ebony]
      - type: concert seating row
        size_cm: {width: [300, 500], height: [85, 95], depth: [55, 65]}
        placement: floor_middle
        shape: bench
        quantity: [4, 12]
        relation: {kind: facing, of: concert stage}
        rooms: [concert hall]
        materials: [velvet]
      - type: orchestra chair
        size_cm: {width: [45, 50], height: [80, 90], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [10, 30]
        relation: {kind: near, of: concert stage}
        rooms: [concert hall]
      - type: conductor podium
        size_cm: {width: [90, 110], height: [20, 30], depth: [90, 110]}
        placement: floor_middle
        shape: box
        holds: [conductor score book, conductor baton case]
        relation: {kind: in_front_of, of: concert stage}
        rooms: [concert hall]
      - type: orchestra music stand
        size_cm: {width: [50, 55], height: [100, 130], depth: [35, 45]}
        placement: floor_middle
        shape: rack
        quantity: [10, 30]
        holds: [sheet music folder]
        rooms: [concert hall]
      - type: timpani drum
        size_cm: {width: [65, 80], height: [75, 90], depth: [65, 80]}
        placement: floor_middle
        shape: cylinder
        quantity: [2, 4]
        rooms: [concert hall]
      - type: double bass stand
        size_cm: {width: [50, 60], height: [80, 100], depth: [50, 60]}
        placement: floor_middle
        shape: rack
        quantity: [1, 4]
        rooms: [concert hall]
      - type: harp
        size_cm: {width: [90, 100], height: [170, 185], depth: [50, 60]}
        placement: floor_middle
        shape: box
        rooms: [concert hall]
      - type: acoustic reflector panel
        size_cm: {width: [150, 300], height: [150, 300], depth: [10, 20]}
        placement: wall
        shape: frame
        quantity: [2, 6]
        rooms: [concert hall]
        materials: [oak]
      - type: balcony wall sconce
        size_cm: {width: [20, 30], height: [35, 50], depth: [15, 20]}
        placement: wall
        shape: lamp
        quantity: [2, 8]
        rooms: [concert hall]
      - type: stage curtain
        size_cm: {width: [300, 500], height: [200, 350], depth: [10, 20]}
        placement: wall
        shape: frame
        rooms: [concert hall]
      - type: exit sign
        size_cm: {width: [30, 40], height: [15, 20], depth: [5, 8]}
        placement: wall
        shape: sign
        quantity: [2, 4]
        rooms: [concert hall]
      - type: sheet music folder
        size_cm: {width: [25, 30], height: [32, 35], depth: [1, 2]}
        placement: on_surface
        shape: book
        quantity: [10, 30]
        rooms: [concert hall]
      - type: violin
        size_cm: {width: [20, 22], height: [6, 12], depth: [58, 60]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [concert hall]
      - type: conductor score book
        size_cm: {width: [28, 35], height: [2, 4], depth: [38, 42]}
        placement: on_surface
        shape: book
        rooms: [concert hall]
      - type: piano metronome
        size_cm: {width: [10, 12], height: [20, 25], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [concert hall]
      - type: conductor baton case
        size_cm: {width: [40, 45], height: [3, 4], depth: [4, 5]}
        placement: on_surface
        shape: box
        rooms: [concert hall]
      - type: stage side table
        size_cm: {width: [80, 120], height: [74, 76], depth: [45, 60]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [violin, performer water bottle, rosin cake]
        relation: {kind: near, of: concert stage}
        rooms: [concert hall]
      - type: performer water bottle
        size_cm: {width: [7, 8], height: [20, 24], depth: [7, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 12]
        rooms: [concert hall]
      - type: rosin cake
        size_cm: {width: [5, 6], height: [2, 3], depth: [5, 6]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [concert hall]
      - type: instrument case rack
        size_cm: {width: [150, 250], height: [150, 200], depth: [60, 80]}
        placement: floor_wall
        shape: rack
        rooms: [backstage]
      - type: backstage dressing table
        size_cm: {width: [100, 150], height: [75, 78], depth: [45, 55]}
        placement: floor_wall
        shape: desk
        holds: [makeup mirror with bulbs, hair brush, lipstick]
        rooms: [backstage]
      - type: makeup mirror with bulbs
        size_cm: {width: [50, 70], height: [60, 80], depth: [10, 15]}
        placement: on_surface
        shape: mirror
        rooms: [backstage]
      - type: cello case
        size_cm: {width: [50, 55], height: [130, 140], depth: [35, 40]}
        placement: floor_wall
        shape: box
        quantity: [1, 4]
        rooms: [backstage]
      - type: lobby bar counter
        size_cm: {width: [300, 500], height: [105, 110], depth: [60, 70]}
        placement: floor_wall
        shape: counter
        holds: [champagne flute, intermission program booklet, beer bottle]
        rooms: [lobby bar]
      - type: lobby cocktail table
        size_cm: {width: [60, 80], height: [105, 110], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [2, 8]
        holds: [champagne flute, intermission program booklet]
        rooms: [lobby bar]
      - type: champagne flute
        size_cm: {width: [7, 8], height: [22, 25], depth: [7, 8]}
        placement: on_surface
        shape: bottle
        quantity: [2, 30]
        rooms: [lobby bar]
      - type: intermission program booklet
        size_cm: {width: [15, 21], height: [0.5, 1], depth: [21, 30]}
        placement: on_surface
        shape: book
        quantity: [2, 30]
        rooms: [lobby bar]
      - type: concert hall waste bin
        size_cm: {width: [35, 45], height: [65, 80], depth: [35, 45]}
        placement: floor_corner
        shape: bin
      - type: backstage standing mirror
        size_cm: {width: [50, 70], height: [150, 180], depth: [25, 35]}
        placement: floor_wall
        shape: mirror
        rooms: [backstage]
      - type: backstage call board
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [backstage]
      - type: lobby bar stool
        size_cm: {width: [40, 45], height: [75, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [2, 6]
        relation: {kind: in_front_of, of: lobby bar counter}
        rooms: [lobby bar]
      - type: concert poster frame
        size_cm: {width: [60, 70], height: [90, 100], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [lobby bar]
      - type: wall spotlight
        size_cm: {width: [6, 9], height: [11, 15], depth: [8, 12]}
        placement: wall
        shape: lamp
        quantity: [1, 4]
        rooms: [concert hall]
      - type: hair brush
        size_cm: {width: [16, 22], height: [2, 4], depth: [4, 6]}
        placement: "on_surface"
        shape: box
        rooms: [backstage]
      - type: lipstick
        size_cm: {width: [1.5, 2.5], height: [8, 11], depth: [1.5, 2.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [backstage]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [backstage]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [lobby bar]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [lobby bar]
      - type: electric guitar on a stand
        size_cm: {width: [32, 38], height: [99, 121], depth: [29, 35]}
        placement: floor_wall
        shape: rack
        rooms: [backstage]
  ski lodge:
    rooms: [ski lodge, ski rental room, bunk room]
    objects:
      - type: stone fireplace
        size_cm: {width: [150, 250], height: [150, 250], depth: [60, 90]}
        placement: floor_wall
        shape: box
        holds: [hurricane lantern, cast iron kettle]
        rooms: [ski lodge]
        materials: [sandstone, slate]
      - type: log frame sofa
        size_cm: {width: [200, 240], height: [85, 95], depth: [90, 100]}
        placement: floor_middle
        shape: sofa
        holds: [wool throw blanket]
        rooms: [ski lodge]
        materials: [pine, leather]
      - type: plaid armchair
        size_cm: {width: [75, 90], height: [90, 105], depth: [80, 90]}
        placement: floor_middle
        shape: chair
        quantity: [2, 4]
        holds: [wool throw blanket]
        relation: {kind: near, of: log frame sofa}
        rooms: [ski lodge]
        materials: [wool, tweed]
      - type: log coffee table
        size_cm: {width: [100, 140], height: [40, 48], depth: [60, 80]}
        placement: floor_middle
        shape: table
        holds: [hot cocoa mug, pine cone bowl, hurricane lantern, wooden checkers set, chessboard]
        relation: {kind: in_front_of, of: log frame sofa}
        rooms: [ski lodge]
        materials: [pine, cedar]
      - type: rustic harvest table
        size_cm: {width: [200, 300], height: [76, 78], depth: [90, 100]}
        placement: floor_middle
        shape: table
        holds: [hot cocoa mug, pine cone bowl, hurricane lantern, wooden checkers set]
        rooms: [ski lodge]
        materials: [pine, reclaimed wood]
      - type: rustic bench seat
        size_cm: {width: [150, 250], height: [45, 48], depth: [35, 40]}
        placement: floor_middle
        shape: bench
        quantity: [2, 4]
        relation: {kind: around, of: rustic harvest table}
        rooms: [ski lodge]
      - type: firewood log holder
        size_cm: {width: [50, 80], height: [60, 90], depth: [35, 45]}
        placement: floor_wall
        shape: rack
        holds: [firewood bundle]
        relation: {kind: beside, of: stone fireplace}
        rooms: [ski lodge]
        materials: [wrought iron]
      - type: bear skin rug
        size_cm: {width: [150, 200], height: [2, 5], depth: [200, 250]}
        placement: floor_middle
        shape: rug
        rooms: [ski lodge]
      - type: antler wall sconce
        size_cm: {width: [25, 35], height: [35, 50], depth: [20, 25]}
        placement: wall
        shape: lamp
        quantity: [2, 4]
        rooms: [ski lodge]
      - type: mounted elk head
        size_cm: {width: [80, 120], height: [80, 110], depth: [50, 70]}
        placement: wall
        shape: frame
        rooms: [ski lodge]
      - type: vintage ski wall display
        size_cm: {width: [30, 40], height: [180, 200], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [ski lodge]
      - type: snowshoes wall decor
        size_cm: {width: [25, 30], height: [60, 70], depth: [5, 10]}
        placement: wall
        shape: frame
        quantity: [1, 2]
        rooms: [ski lodge]
      - type: trail map poster
        size_cm: {width: [60, 90], height: [80, 100], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [ski lodge]
      - type: hot cocoa mug
        size_cm: {width: [9, 11], height: [10, 12], depth: [9, 11]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 12]
        rooms: [ski lodge]
      - type: wool throw blanket
        size_cm: {width: [40, 50], height: [10, 15], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [ski lodge]
      - type: pine cone bowl
        size_cm: {width: [25, 35], height: [10, 15], depth: [25, 35]}
        placement: on_surface
        shape: bowl
        rooms: [ski lodge]
      - type: hurricane lantern
        size_cm: {width: [15, 20], height: [30, 40], depth: [15, 20]}
        placement: on_surface
        shape: lamp
        quantity: [1, 8]
        rooms: [ski lodge]
      - type: firewood bundle
        size_cm: {width: [40, 50], height: [20, 30], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [ski lodge]
      - type: cast iron kettle
        size_cm: {width: [20, 25], height: [20, 25], depth: [18, 22]}
        placement: on_surface
        shape: bottle
        rooms: [ski lodge]
      - type: wooden checkers set
        size_cm: {width: [35, 40], height: [3, 5], depth: [35, 40]}
        placement: on_surface
        shape: box
        rooms: [ski lodge]
      - type: ski rack
        size_cm: {width: [150, 300], height: [150, 180], depth: [40, 60]}
        placement: floor_wall
        shape: rack
        quantity: [1, 4]
        rooms: [ski rental room]
      - type: ski boot shelf
        size_cm: {width: [150, 300], height: [150, 200], depth: [35, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [ski helmet, ski boot pair, ski goggles]
        rooms: [ski rental room]
      - type: ski tuning bench
        size_cm: {width: [150, 200], height: [90, 95], depth: [50, 60]}
        placement: floor_wall
        shape: desk
        holds: [ski goggles, hat]
        rooms: [ski rental room]
      - type: boot dryer stand
        size_cm: {width: [50, 70], height: [80, 100], depth: [30, 40]}
        placement: floor_middle
        shape: rack
        rooms: [ski rental room]
      - type: ski helmet
        size_cm: {width: [20, 24], height: [18, 22], depth: [26, 30]}
        placement: on_surface
        shape: sphere
        quantity: [2, 24]
        rooms: [ski rental room]
      - type: ski boot pair
        size_cm: {width: [30, 35], height: [30, 35], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [ski rental room]
      - type: ski goggles
        size_cm: {width: [18, 20], height: [9, 11], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [ski rental room]
      - type: lodge bunk bed
        size_cm: {width: [95, 105], height: [170, 185], depth: [200, 210]}
        placement: floor_wall
        shape: bed
        quantity: [2, 6]
        rooms: [bunk room]
        materials: [pine]
      - type: bunk room footlocker
        size_cm: {width: [70, 90], height: [40, 50], depth: [40, 50]}
        placement: floor_middle
        shape: box
        quantity: [2, 6]
        rooms: [bunk room]
      - type: lodge boot mat
        size_cm: {width: [60, 90], height: [1, 2], depth: [40, 60]}
        placement: floor_middle
        shape: rug
        quantity: [1, 3]
      - type: rental price board
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: sign
        rooms: [ski rental room]
      - type: bunk room nightstand
        size_cm: {width: [40, 50], height: [50, 60], depth: [35, 40]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 3]
        holds: [bunk room lantern, flashlight]
        relation: {kind: beside, of: lodge bunk bed}
        rooms: [bunk room]
      - type: bunk room wall hook rail
        size_cm: {width: [60, 100], height: [15, 20], depth: [10, 12]}
        placement: wall
        shape: rack
        rooms: [bunk room]
      - type: bunk room lantern
        size_cm: {width: [12, 15], height: [25, 30], depth: [12, 15]}
        placement: on_surface
        shape: lamp
        quantity: [1, 6]
        rooms: [bunk room]
      - type: wood logs
        size_cm: {width: [36, 44], height: [29, 35], depth: [63, 77]}
        placement: "floor_corner"
        shape: box
        rooms: [ski lodge]
      - type: cuckoo clock
        size_cm: {width: [19, 24], height: [62, 78], depth: [16, 20]}
        placement: wall
        shape: frame
        rooms: [ski lodge]
      - type: christmas tree
        size_cm: {width: [110, 135], height: [180, 210], depth: [110, 135]}
        placement: "floor_corner"
        shape: plant
        rooms: [ski lodge]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [ski lodge]
      - type: hat
        size_cm: {width: [32, 40], height: [13, 17], depth: [38, 46]}
        placement: "on_surface"
        shape: bowl
        rooms: [ski rental room]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [ski rental room]
      - type: sleeping bag
        size_cm: {width: [80, 95], height: [8, 12], depth: [190, 210]}
        placement: "floor_middle"
        shape: rug
        rooms: [bunk room]
      - type: flashlight
        size_cm: {width: [3.5, 4.5], height: [3.5, 4.5], depth: [13, 17]}
        placement: "on_surface"
        shape: cylinder
        rooms: [bunk room]
      - type: air mattress
        size_cm: {width: [62, 76], height: [14, 18], depth: [164, 200]}
        placement: floor_wall
        shape: box
        rooms: [bunk room]
  lounge:
    rooms: [lounge, bar nook]
    objects:
      - type: velvet chesterfield sofa
        size_cm: {width: [200, 240], height: [75, 85], depth: [90, 100]}
        placement: floor_middle
        shape: sofa
        quantity: [1, 3]
        holds: [velvet cushion]
        rooms: [lounge]
        materials: [velvet, leather]
      - type: club lounge armchair
        size_cm: {width: [75, 90], height: [75, 85], depth: [80, 90]}
        placement: floor_middle
        shape: chair
        quantity: [2, 8]
        holds: [velvet cushion]
        relation: {kind: near, of: velvet chesterfield sofa}
        rooms: [lounge]
        materials: [leather, velvet]
      - type: lounge coffee table
        size_cm: {width: [100, 140], height: [38, 45], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [cocktail tray, martini glass, brass candle holder, cigar box, crystal ashtray, lounge drinks menu, pillar candle]
        relation: {kind: in_front_of, of: velvet chesterfield sofa}
        rooms: [lounge]
        materials: [black marble, brass]
      - type: round side table
        size_cm: {width: [45, 55], height: [50, 60], depth: [45, 55]}
        placement: floor_middle
        shape: table
        quantity: [2, 4]
        holds: [cocktail tray, martini glass, brass candle holder, cigar box, brass table lamp, crystal ashtray, lounge drinks menu, chessboard]
        relation: {kind: beside, of: club lounge armchair}
        rooms: [lounge]
      - type: lounge floor lamp
        size_cm: {width: [35, 50], height: [150, 175], depth: [35, 50]}
        placement: floor_corner
        shape: lamp
        quantity: [2, 4]
        rooms: [lounge]
        materials: [brass]
      - type: wingback lounge chair
        size_cm: {width: [75, 85], height: [105, 115], depth: [80, 90]}
        placement: floor_corner
        shape: chair
        quantity: [1, 2]
        rooms: [lounge]
      - type: lounge area rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [160, 250]}
        placement: floor_middle
        shape: rug
        rooms: [lounge]
        materials: [wool]
      - type: fiddle-leaf plant
        size_cm: {width: [50, 70], height: [150, 190], depth: [50, 70]}
        placement: floor_corner
        shape: plant
        quantity: [1, 2]
        rooms: [lounge]
      - type: gramophone cabinet
        size_cm: {width: [60, 80], height: [80, 90], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [record player, small brass sculpture, jazz record sleeve, brass table lamp]
        rooms: [lounge]
      - type: art deco wall sconce
        size_cm: {width: [15, 25], height: [30, 45], depth: [10, 15]}
        placement: wall
        shape: lamp
        quantity: [2, 6]
        rooms: [lounge]
        materials: [brass, frosted glass]
      - type: large lounge artwork
        size_cm: {width: [100, 180], height: [80, 120], depth: [4, 6]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [lounge]
      - type: round gold mirror
        size_cm: {width: [60, 90], height: [60, 90], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [lounge]
      - type: lounge wall shelf
        size_cm: {width: [80, 150], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        holds: [brass candle holder, cigar box, small brass sculpture, jazz record sleeve]
        rooms: [lounge]
      - type: cocktail tray
        size_cm: {width: [35, 45], height: [3, 5], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [lounge]
      - type: martini glass
        size_cm: {width: [10, 12], height: [15, 18], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [lounge]
      - type: brass candle holder
        size_cm: {width: [8, 12], height: [20, 30], depth: [8, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 12]
        rooms: [lounge]
      - type: velvet cushion
        size_cm: {width: [40, 50], height: [40, 50], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [lounge]
      - type: record player
        size_cm: {width: [40, 45], height: [12, 15], depth: [35, 38]}
        placement: on_surface
        shape: machine
        rooms: [lounge]
      - type: cigar box
        size_cm: {width: [20, 25], height: [6, 8], depth: [15, 18]}
        placement: on_surface
        shape: box
        rooms: [lounge]
      - type: small brass sculpture
        size_cm: {width: [15, 20], height: [20, 35], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [lounge]
      - type: jazz record sleeve
        size_cm: {width: [31, 32], height: [31, 32], depth: [1, 1]}
        placement: on_surface
        shape: book
        quantity: [2, 20]
        rooms: [lounge]
      - type: brass table lamp
        size_cm: {width: [25, 35], height: [45, 60], depth: [25, 35]}
        placement: on_surface
        shape: lamp
        quantity: [1, 8]
        rooms: [lounge]
      - type: crystal ashtray
        size_cm: {width: [12, 15], height: [4, 5], depth: [12, 15]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [lounge]
      - type: lounge drinks menu
        size_cm: {width: [20, 25], height: [30, 32], depth: [1, 1]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [lounge]
      - type: lounge bar cabinet
        size_cm: {width: [100, 150], height: [100, 180], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [crystal whiskey decanter, ice bucket with tongs, beer bottle]
        rooms: [bar nook]
      - type: lounge bar stool
        size_cm: {width: [40, 45], height: [65, 75], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [2, 4]
        relation: {kind: in_front_of, of: lounge bar cabinet}
        rooms: [bar nook]
      - type: crystal whiskey decanter
        size_cm: {width: [10, 12], height: [25, 28], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [bar nook]
      - type: ice bucket with tongs
        size_cm: {width: [18, 22], height: [18, 22], depth: [18, 22]}
        placement: on_surface
        shape: bowl
        rooms: [bar nook]
      - type: lounge wastebasket
        size_cm: {width: [22, 28], height: [28, 35], depth: [22, 28]}
        placement: floor_corner
        shape: bin
      - type: bar nook wall shelf
        size_cm: {width: [60, 100], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        rooms: [bar nook]
      - type: bar nook armchair
        size_cm: {width: [65, 80], height: [75, 85], depth: [70, 80]}
        placement: floor_middle
        shape: chair
        rooms: [bar nook]
      - type: standing reading lamp
        size_cm: {width: [36, 44], height: [130, 155], depth: [52, 64]}
        placement: "floor_corner"
        shape: lamp
        rooms: [lounge]
      - type: armchair with ottoman
        size_cm: {width: [70, 85], height: [90, 110], depth: [140, 165]}
        placement: "floor_corner"
        shape: chair
        rooms: [lounge]
      - type: pillar candle
        size_cm: {width: [11, 14], height: [13, 17], depth: [11, 14]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [lounge]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [lounge]
      - type: yucca plant
        size_cm: {width: [95, 115], height: [165, 195], depth: [90, 110]}
        placement: "floor_corner"
        shape: plant
        rooms: [lounge]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [bar nook]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [bar nook]
  club:
    rooms: [club, vip room, coat check]
    objects:
      - type: dance floor
        size_cm: {width: [300, 500], height: [5, 15], depth: [300, 450]}
        placement: floor_middle
        shape: rug
        rooms: [club]
        materials: [acrylic]
      - type: dj booth
        size_cm: {width: [200, 300], height: [110, 120], depth: [80, 100]}
        placement: floor_wall
        shape: counter
        holds: [moving head light, dj turntable, dj mixer, dj laptop, dj headphones]
        rooms: [club]
        materials: [powder-coated steel, acrylic]
      - type: club bar counter
        size_cm: {width: [300, 500], height: [105, 115], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [club cocktail glass, vodka bottle, led bottle glorifier, neon glow stick bundle, beer bottle]
        rooms: [club]
        materials: [acrylic, black marble]
      - type: club back bar shelf
        size_cm: {width: [250, 450], height: [180, 240], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        holds: [vodka bottle, led bottle glorifier]
        rooms: [club]
      - type: club bar stool
        size_cm: {width: [40, 45], height: [75, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [4, 12]
        relation: {kind: in_front_of, of: club bar counter}
        rooms: [club]
        materials: [chrome, vinyl]
      - type: club cocktail table
        size_cm: {width: [60, 70], height: [105, 110], depth: [60, 70]}
        placement: floor_middle
        shape: table
        quantity: [2, 10]
        holds: [club cocktail glass, neon glow stick bundle]
        rooms: [club]
      - type: subwoofer cabinet
        size_cm: {width: [60, 100], height: [60, 100], depth: [60, 80]}
        placement: floor_corner
        shape: box
        quantity: [2, 4]
        rooms: [club]
      - type: stage go-go platform
        size_cm: {width: [100, 150], height: [60, 100], depth: [100, 150]}
        placement: floor_middle
        shape: box
        quantity: [1, 2]
        holds: [moving head light]
        rooms: [club]
      - type: fog machine
        size_cm: {width: [30, 50], height: [20, 30], depth: [40, 60]}
        placement: floor_corner
        shape: machine
        rooms: [club]
      - type: disco mirror ball
        size_cm: {width: [25, 35], height: [25, 35], depth: [25, 35]}
        placement: wall
        shape: sphere
        quantity: [1, 2]
        rooms: [club]
      - type: moving head light
        size_cm: {width: [30, 40], height: [45, 60], depth: [25, 35]}
        placement: on_surface
        shape: lamp
        quantity: [2, 8]
        rooms: [club]
      - type: laser projector
        size_cm: {width: [20, 35], height: [10, 20], depth: [25, 35]}
        placement: wall
        shape: machine
        quantity: [1, 4]
        rooms: [club]
      - type: club speaker
        size_cm: {width: [50, 60], height: [80, 120], depth: [40, 50]}
        placement: wall
        shape: box
        quantity: [2, 6]
        rooms: [club]
      - type: led dj screen
        size_cm: {width: [200, 400], height: [100, 200], depth: [10, 15]}
        placement: wall
        shape: screen
        rooms: [club]
      - type: dj turntable
        size_cm: {width: [45, 50], height: [10, 15], depth: [35, 40]}
        placement: on_surface
        shape: machine
        quantity: [2, 8]
        rooms: [club]
      - type: dj mixer
        size_cm: {width: [30, 40], height: [8, 12], depth: [35, 40]}
        placement: on_surface
        shape: machine
        rooms: [club]
      - type: dj laptop
        size_cm: {width: [33, 36], height: [2, 3], depth: [23, 25]}
        placement: on_surface
        shape: screen
        rooms: [club]
      - type: dj headphones
        size_cm: {width: [18, 20], height: [20, 22], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [club]
      - type: club cocktail glass
        size_cm: {width: [8, 10], height: [15, 18], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [2, 24]
        rooms: [club]
      - type: vodka bottle
        size_cm: {width: [8, 10], height: [30, 33], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [6, 30]
        rooms: [club]
      - type: led bottle glorifier
        size_cm: {width: [12, 20], height: [3, 5], depth: [12, 20]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 16]
        rooms: [club]
      - type: neon glow stick bundle
        size_cm: {width: [5, 8], height: [20, 25], depth: [5, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [club]
      - type: vip curved sofa
        size_cm: {width: [250, 400], height: [80, 90], depth: [90, 110]}
        placement: floor_wall
        shape: sofa
        rooms: [vip room]
        materials: [velvet, faux leather]
      - type: vip table
        size_cm: {width: [80, 120], height: [40, 50], depth: [60, 80]}
        placement: floor_middle
        shape: table
        holds: [bottle service ice bucket, sparkler bottle topper, tall candle]
        relation: {kind: in_front_of, of: vip curved sofa}
        rooms: [vip room]
      - type: bottle service ice bucket
        size_cm: {width: [25, 30], height: [25, 30], depth: [25, 30]}
        placement: on_surface
        shape: bowl
        rooms: [vip room]
      - type: sparkler bottle topper
        size_cm: {width: [5, 6], height: [25, 35], depth: [5, 6]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [vip room]
      - type: coat check counter
        size_cm: {width: [120, 200], height: [105, 110], depth: [50, 60]}
        placement: floor_wall
        shape: counter
        holds: [coat check ticket roll, coat check tip jar, smartphone]
        rooms: [coat check]
      - type: coat hanger rail
        size_cm: {width: [150, 250], height: [160, 190], depth: [50, 60]}
        placement: floor_middle
        shape: rack
        quantity: [1, 3]
        rooms: [coat check]
      - type: coat check ticket roll
        size_cm: {width: [8, 10], height: [10, 12], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        rooms: [coat check]
      - type: club trash can
        size_cm: {width: [40, 50], height: [70, 90], depth: [40, 50]}
        placement: floor_corner
        shape: bin
      - type: vip room side lounge chair
        size_cm: {width: [70, 85], height: [75, 85], depth: [70, 80]}
        placement: floor_middle
        shape: chair
        quantity: [1, 4]
        rooms: [vip room]
      - type: vip room neon sign
        size_cm: {width: [50, 90], height: [30, 50], depth: [5, 8]}
        placement: wall
        shape: sign
        rooms: [vip room]
      - type: coat check tip jar
        size_cm: {width: [10, 14], height: [14, 18], depth: [10, 14]}
        placement: on_surface
        shape: cylinder
        rooms: [coat check]
      - type: coat check stool
        size_cm: {width: [40, 45], height: [70, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: coat check counter}
        rooms: [coat check]
      - type: coat check sign
        size_cm: {width: [40, 60], height: [20, 30], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [coat check]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [club]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [club]
      - type: wall spotlight
        size_cm: {width: [6, 9], height: [11, 15], depth: [8, 12]}
        placement: wall
        shape: lamp
        quantity: [1, 4]
        rooms: [club]
      - type: tall candle
        size_cm: {width: [10, 12], height: [40, 48], depth: [10, 12]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [vip room]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [coat check]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [coat check]
