# Object catalogue for one category of the paper's scene types (validated by schemas/catalogue.py,
# cross-checked by pipeline/scene/catalogue.py).
# Per scene type: `rooms` (the first is the main room, named after the scene type; the others are
# for multi-room houses) and `objects`. Per object: `type` (lower-case base name), `size_cm` in the
# object's own frame (width along its front, height, depth front-to-back; [min, max] cm),
# `placement` (floor_wall | floor_middle | floor_corner | on_surface | wall), `shape` (procedural
# mesh kind), `quantity` [min, max] per room (default [1, 1]), `holds` (on_surface types that may
# stand on it), optional `relation`, `rooms` (empty = any room of the scene type), `materials`
# and `colors` (names from modifiers.yaml).
category: store
scene_types:
  bakery:
    rooms: [bakery, kitchen, storage room]
    objects:
      - type: bakery display case
        size_cm: {width: [120, 240], height: [110, 135], depth: [70, 95]}
        placement: floor_wall
        shape: counter
        quantity: [1, 2]
        holds: [cake stand, bread loaf, croissant tray, cupcake tower, fruit pie]
        rooms: [bakery]
        materials: [glass, stainless steel]
      - type: bakery counter
        size_cm: {width: [150, 300], height: [90, 105], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [espresso machine, cake stand, cash register, baguette basket, croissant tray, cupcake tower, cookie jar, napkin dispenser, tip jar]
        rooms: [bakery]
        materials: [oak, marble]
      - type: bread rack
        size_cm: {width: [60, 120], height: [150, 200], depth: [35, 60]}
        placement: floor_wall
        shape: rack
        quantity: [1, 3]
        holds: [baguette basket, bread loaf]
        rooms: [bakery]
        materials: [oak, wrought iron]
      - type: pastry shelf
        size_cm: {width: [80, 150], height: [160, 210], depth: [30, 45]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [bread loaf, cookie jar, fruit pie]
        rooms: [bakery]
        materials: [pine, oak]
      - type: bistro table
        size_cm: {width: [60, 80], height: [72, 76], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [2, 5]
        holds: [napkin dispenser, sugar shaker]
        rooms: [bakery]
        materials: [marble, wrought iron]
      - type: bistro chair
        size_cm: {width: [40, 48], height: [80, 90], depth: [42, 50]}
        placement: floor_middle
        shape: chair
        quantity: [4, 10]
        relation: {kind: around, of: bistro table}
        rooms: [bakery]
        materials: [wrought iron, rattan]
      - type: coffee self-service station
        size_cm: {width: [90, 140], height: [85, 95], depth: [50, 65]}
        placement: floor_wall
        shape: counter
        holds: [espresso machine, napkin dispenser, sugar shaker, paper cup stack, coffee brewer, creamer]
        rooms: [bakery]
      - type: menu chalkboard
        size_cm: {width: [80, 150], height: [60, 100], depth: [2, 5]}
        placement: wall
        shape: sign
        rooms: [bakery]
      - type: bakery wall clock
        size_cm: {width: [30, 45], height: [30, 45], depth: [4, 8]}
        placement: wall
        shape: frame
        rooms: [bakery]
      - type: framed vintage flour advert
        size_cm: {width: [40, 60], height: [50, 80], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [bakery]
      - type: wall-mounted bread basket rack
        size_cm: {width: [60, 120], height: [40, 80], depth: [20, 30]}
        placement: wall
        shape: rack
        holds: [baguette basket]
        rooms: [bakery]
      - type: espresso machine
        size_cm: {width: [40, 70], height: [40, 55], depth: [40, 55]}
        placement: on_surface
        shape: machine
        rooms: [bakery]
      - type: cake stand
        size_cm: {width: [25, 35], height: [15, 30], depth: [25, 35]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [bakery]
      - type: cash register
        size_cm: {width: [35, 45], height: [25, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [bakery]
      - type: baguette basket
        size_cm: {width: [25, 45], height: [30, 60], depth: [20, 30]}
        placement: on_surface
        shape: basket
        quantity: [1, 6]
        rooms: [bakery]
      - type: bread loaf
        size_cm: {width: [20, 35], height: [8, 15], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [bakery]
      - type: croissant tray
        size_cm: {width: [40, 60], height: [3, 6], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [bakery]
      - type: cupcake tower
        size_cm: {width: [30, 40], height: [35, 60], depth: [30, 40]}
        placement: on_surface
        shape: bowl
        rooms: [bakery]
      - type: cookie jar
        size_cm: {width: [15, 22], height: [20, 30], depth: [15, 22]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [bakery]
      - type: fruit pie
        size_cm: {width: [22, 30], height: [4, 7], depth: [22, 30]}
        placement: on_surface
        shape: bowl
        quantity: [1, 12]
        rooms: [bakery]
      - type: napkin dispenser
        size_cm: {width: [12, 18], height: [12, 18], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [bakery]
      - type: sugar shaker
        size_cm: {width: [6, 8], height: [12, 16], depth: [6, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 10]
        rooms: [bakery]
      - type: paper cup stack
        size_cm: {width: [8, 10], height: [25, 40], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [bakery]
      - type: tip jar
        size_cm: {width: [10, 14], height: [14, 18], depth: [10, 14]}
        placement: on_surface
        shape: cylinder
        rooms: [bakery]
      - type: deck oven
        size_cm: {width: [120, 200], height: [150, 190], depth: [90, 120]}
        placement: floor_wall
        shape: machine
        quantity: [1, 2]
        rooms: [kitchen]
        materials: [stainless steel]
      - type: proofing cabinet
        size_cm: {width: [65, 80], height: [170, 200], depth: [75, 90]}
        placement: floor_wall
        shape: cabinet
        rooms: [kitchen]
        materials: [stainless steel]
      - type: dough sheeter
        size_cm: {width: [150, 250], height: [110, 130], depth: [60, 90]}
        placement: floor_middle
        shape: machine
        rooms: [kitchen]
        materials: [stainless steel]
      - type: spiral dough mixer
        size_cm: {width: [50, 80], height: [110, 140], depth: [80, 110]}
        placement: floor_wall
        shape: machine
        rooms: [kitchen]
        materials: [stainless steel]
      - type: "baker's workbench"
        size_cm: {width: [150, 240], height: [85, 95], depth: [70, 90]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [stand mixer, rolling pin, mixing bowl, kitchen scale, butter, utensil pot]
        rooms: [kitchen]
        materials: [maple, stainless steel]
      - type: cooling rack trolley
        size_cm: {width: [50, 65], height: [160, 185], depth: [60, 75]}
        placement: floor_wall
        shape: rack
        quantity: [1, 3]
        rooms: [kitchen]
        materials: [stainless steel, aluminum]
      - type: flour bin
        size_cm: {width: [40, 60], height: [65, 80], depth: [50, 70]}
        placement: floor_wall
        shape: bin
        quantity: [1, 3]
        rooms: [kitchen]
        materials: [plastic]
      - type: utensil wall rail
        size_cm: {width: [60, 120], height: [8, 15], depth: [8, 12]}
        placement: wall
        shape: rack
        rooms: [kitchen]
      - type: stand mixer
        size_cm: {width: [25, 38], height: [35, 45], depth: [30, 40]}
        placement: on_surface
        shape: machine
        rooms: [kitchen]
      - type: rolling pin
        size_cm: {width: [45, 50], height: [5, 7], depth: [5, 7]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [kitchen]
      - type: mixing bowl
        size_cm: {width: [25, 40], height: [12, 20], depth: [25, 40]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [kitchen]
      - type: kitchen scale
        size_cm: {width: [18, 25], height: [4, 8], depth: [18, 25]}
        placement: on_surface
        shape: box
        rooms: [kitchen]
      - type: storage shelving unit
        size_cm: {width: [90, 180], height: [180, 210], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 4]
        holds: [sugar sack]
        rooms: [storage room]
        materials: [chrome, galvanized steel]
      - type: flour sack pallet
        size_cm: {width: [100, 120], height: [40, 90], depth: [80, 120]}
        placement: floor_middle
        shape: box
        quantity: [1, 2]
        rooms: [storage room]
      - type: sugar sack
        size_cm: {width: [40, 50], height: [15, 20], depth: [60, 70]}
        placement: on_surface
        shape: bag
        quantity: [1, 12]
        rooms: [storage room]
      - type: bakery trash bin
        size_cm: {width: [30, 45], height: [60, 80], depth: [30, 45]}
        placement: floor_corner
        shape: bin
        quantity: [1, 2]
      - type: ingredient bin rack
        size_cm: {width: [90, 120], height: [100, 140], depth: [45, 60]}
        placement: floor_wall
        shape: rack
        rooms: [storage room]
      - type: stock inventory clipboard
        size_cm: {width: [23, 25], height: [30, 35], depth: [1, 2]}
        placement: wall
        shape: frame
        rooms: [storage room]
      - type: storage room wall light
        size_cm: {width: [20, 30], height: [15, 25], depth: [10, 15]}
        placement: wall
        shape: lamp
        rooms: [storage room]
      - type: coffee brewer
        size_cm: {width: [12, 15], height: [24, 30], depth: [33, 40]}
        placement: "on_surface"
        shape: machine
        rooms: [bakery]
      - type: creamer
        size_cm: {width: [11, 13], height: [8, 10], depth: [7, 9]}
        placement: "on_surface"
        shape: bowl
        rooms: [bakery]
      - type: cafe chair
        size_cm: {width: [46, 52], height: [80, 90], depth: [48, 56]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 6]
        rooms: [bakery]
      - type: butter
        size_cm: {width: [14, 18], height: [2, 4], depth: [7, 9]}
        placement: "on_surface"
        shape: box
        rooms: [kitchen]
      - type: utensil pot
        size_cm: {width: [10, 13], height: [36, 44], depth: [10, 12]}
        placement: "on_surface"
        shape: cylinder
        rooms: [kitchen]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [storage room]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [storage room]
  grocery store:
    rooms: [grocery store, storage room, office]
    objects:
      - type: checkout counter
        size_cm: {width: [150, 250], height: [85, 95], depth: [60, 90]}
        placement: floor_middle
        shape: counter
        quantity: [1, 3]
        holds: [produce weighing scale, barcode scanner, receipt printer, card payment terminal, candy display box]
        rooms: [grocery store]
        materials: [laminate, stainless steel]
      - type: gondola shelf
        size_cm: {width: [120, 250], height: [140, 190], depth: [60, 120]}
        placement: floor_middle
        shape: shelf
        quantity: [2, 6]
        holds: [cereal box, canned soup, food can, snack bag]
        rooms: [grocery store]
        materials: [powder-coated steel]
      - type: refrigerated display case
        size_cm: {width: [150, 250], height: [180, 210], depth: [70, 90]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 3]
        holds: [milk jug, juice bottle, beer bottle]
        rooms: [grocery store]
        materials: [glass, stainless steel]
      - type: open dairy cooler
        size_cm: {width: [180, 300], height: [190, 210], depth: [80, 100]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [milk jug, egg carton, juice bottle, yogurt bottle, milk carton]
        rooms: [grocery store]
      - type: produce display table
        size_cm: {width: [120, 200], height: [75, 90], depth: [90, 120]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [produce weighing scale, apple crate, banana bunch, apples]
        rooms: [grocery store]
        materials: [reclaimed wood]
      - type: chest freezer
        size_cm: {width: [120, 200], height: [85, 95], depth: [70, 85]}
        placement: floor_middle
        shape: cabinet
        quantity: [1, 2]
        holds: [frozen pizza box]
        rooms: [grocery store]
        materials: [stainless steel, glass]
      - type: shopping cart corral
        size_cm: {width: [100, 200], height: [95, 110], depth: [60, 80]}
        placement: floor_wall
        shape: rack
        rooms: [grocery store]
      - type: shopping basket stack
        size_cm: {width: [40, 50], height: [50, 90], depth: [30, 40]}
        placement: floor_corner
        shape: basket
        quantity: [1, 2]
        rooms: [grocery store]
        materials: [plastic]
      - type: bulk bin dispenser rack
        size_cm: {width: [90, 150], height: [150, 190], depth: [40, 60]}
        placement: floor_wall
        shape: rack
        rooms: [grocery store]
      - type: promo end cap
        size_cm: {width: [90, 130], height: [150, 190], depth: [50, 70]}
        placement: floor_middle
        shape: shelf
        quantity: [1, 3]
        holds: [cereal box, canned soup]
        rooms: [grocery store]
      - type: store aisle sign
        size_cm: {width: [60, 120], height: [30, 50], depth: [2, 5]}
        placement: wall
        shape: sign
        quantity: [2, 6]
        rooms: [grocery store]
      - type: price promotion banner
        size_cm: {width: [100, 200], height: [40, 80], depth: [1, 3]}
        placement: wall
        shape: sign
        quantity: [1, 3]
        rooms: [grocery store]
      - type: security camera dome
        size_cm: {width: [12, 18], height: [10, 14], depth: [12, 18]}
        placement: wall
        shape: sphere
        quantity: [1, 4]
        rooms: [grocery store]
      - type: produce weighing scale
        size_cm: {width: [30, 40], height: [15, 50], depth: [30, 40]}
        placement: on_surface
        shape: machine
        rooms: [grocery store]
      - type: barcode scanner
        size_cm: {width: [15, 25], height: [10, 20], depth: [15, 25]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [grocery store]
      - type: receipt printer
        size_cm: {width: [15, 20], height: [12, 18], depth: [18, 25]}
        placement: on_surface
        shape: machine
        rooms: [grocery store]
      - type: card payment terminal
        size_cm: {width: [8, 10], height: [15, 20], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: [grocery store]
      - type: apple crate
        size_cm: {width: [40, 60], height: [25, 35], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [grocery store]
      - type: banana bunch
        size_cm: {width: [20, 30], height: [10, 15], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [grocery store]
      - type: cereal box
        size_cm: {width: [20, 30], height: [28, 35], depth: [6, 8]}
        placement: on_surface
        shape: box
        quantity: [4, 30]
        rooms: [grocery store]
      - type: canned soup
        size_cm: {width: [7, 8], height: [10, 12], depth: [7, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [6, 30]
        rooms: [grocery store]
      - type: milk jug
        size_cm: {width: [14, 16], height: [24, 28], depth: [14, 16]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [grocery store]
      - type: egg carton
        size_cm: {width: [30, 32], height: [7, 8], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [4, 24]
        rooms: [grocery store]
      - type: juice bottle
        size_cm: {width: [8, 10], height: [25, 30], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [grocery store]
      - type: frozen pizza box
        size_cm: {width: [30, 35], height: [4, 6], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [grocery store]
      - type: candy display box
        size_cm: {width: [25, 35], height: [15, 20], depth: [15, 25]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [grocery store]
      - type: pallet jack
        size_cm: {width: [50, 70], height: [120, 130], depth: [150, 160]}
        placement: floor_middle
        shape: machine
        rooms: [storage room]
        materials: [powder-coated steel]
      - type: stacked produce crates
        size_cm: {width: [60, 120], height: [80, 150], depth: [40, 60]}
        placement: floor_wall
        shape: box
        quantity: [1, 4]
        rooms: [storage room]
        materials: [plastic]
      - type: back stock rack
        size_cm: {width: [120, 240], height: [180, 240], depth: [60, 90]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [cardboard case of water]
        rooms: [storage room]
        materials: [galvanized steel]
      - type: shrink-wrapped pallet
        size_cm: {width: [100, 120], height: [100, 160], depth: [80, 120]}
        placement: floor_middle
        shape: box
        quantity: [1, 3]
        rooms: [storage room]
      - type: cardboard case of water
        size_cm: {width: [30, 40], height: [20, 28], depth: [20, 28]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [storage room]
      - type: manager desk
        size_cm: {width: [120, 160], height: [73, 76], depth: [60, 80]}
        placement: floor_wall
        shape: desk
        holds: [desktop computer monitor, office cash drawer, smartphone]
        rooms: [office]
        materials: [laminate]
      - type: office swivel chair
        size_cm: {width: [55, 65], height: [90, 115], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: manager desk}
        rooms: [office]
      - type: safe box
        size_cm: {width: [40, 60], height: [50, 80], depth: [40, 55]}
        placement: floor_corner
        shape: cabinet
        rooms: [office]
      - type: desktop computer monitor
        size_cm: {width: [50, 65], height: [35, 50], depth: [18, 25]}
        placement: on_surface
        shape: screen
        rooms: [office]
      - type: recycling bin
        size_cm: {width: [35, 50], height: [70, 100], depth: [35, 50]}
        placement: floor_corner
        shape: bin
        quantity: [1, 3]
      - type: storage room fire extinguisher
        size_cm: {width: [15, 20], height: [50, 60], depth: [15, 20]}
        placement: wall
        shape: cylinder
        rooms: [storage room]
      - type: security monitor screen
        size_cm: {width: [50, 70], height: [30, 45], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [office]
      - type: office cash drawer
        size_cm: {width: [40, 45], height: [10, 12], depth: [40, 45]}
        placement: on_surface
        shape: box
        rooms: [office]
      - type: food can
        size_cm: {width: [10, 13], height: [8, 13], depth: [6, 13]}
        placement: "on_surface"
        shape: cylinder
        quantity: [2, 8]
        rooms: [grocery store]
      - type: snack bag
        size_cm: {width: [12, 25], height: [19, 32], depth: [4, 10]}
        placement: "on_surface"
        shape: bag
        quantity: [1, 6]
        rooms: [grocery store]
      - type: yogurt bottle
        size_cm: {width: [6, 8], height: [19, 23], depth: [6, 8]}
        placement: "on_surface"
        shape: bottle
        quantity: [2, 8]
        rooms: [grocery store]
      - type: milk carton
        size_cm: {width: [9, 11], height: [23, 28], depth: [9, 11]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [grocery store]
      - type: apples
        size_cm: {width: [22, 28], height: [14, 18], depth: [22, 28]}
        placement: "on_surface"
        shape: bowl
        rooms: [grocery store]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [grocery store]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [storage room]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [storage room]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [storage room]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [office]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [office]
      - type: wicker basket with handle
        size_cm: {width: [53, 65], height: [55, 67], depth: [45, 55]}
        placement: floor_wall
        shape: basket
        rooms: [grocery store]
  clothing store:
    rooms: [clothing store, fitting room, stockroom]
    objects:
      - type: clothing rack
        size_cm: {width: [120, 180], height: [140, 170], depth: [45, 60]}
        placement: floor_middle
        shape: rack
        quantity: [2, 6]
        rooms: [clothing store]
        materials: [chrome, brass]
      - type: wall-mounted garment rail
        size_cm: {width: [120, 240], height: [30, 40], depth: [30, 45]}
        placement: wall
        shape: rack
        quantity: [1, 4]
        rooms: [clothing store]
        materials: [chrome]
      - type: folding display table
        size_cm: {width: [120, 180], height: [75, 90], depth: [70, 100]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [folded sweater stack, folded jeans stack, hat, folded clothes, skirt, pair of trousers, jacket, dress]
        rooms: [clothing store]
        materials: [oak, white oak]
      - type: nesting display tables
        size_cm: {width: [90, 140], height: [60, 90], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [folded sweater stack, hat stand, handbag, sneaker pair, jewelry tray, sunglasses display stand, shorts]
        rooms: [clothing store]
        materials: [walnut, white oak]
      - type: shoe display shelf
        size_cm: {width: [60, 120], height: [150, 200], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [sneaker pair]
        rooms: [clothing store]
      - type: cash wrap counter
        size_cm: {width: [150, 250], height: [95, 105], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [hat stand, jewelry tray, shopping bag stack, point of sale terminal, sunglasses display stand, clothes hanger bundle, sunglasses]
        rooms: [clothing store]
        materials: [oak, marble]
      - type: full-body mannequin
        size_cm: {width: [45, 55], height: [175, 190], depth: [30, 40]}
        placement: floor_middle
        shape: box
        quantity: [2, 5]
        rooms: [clothing store]
        materials: [fiberglass]
      - type: dress form
        size_cm: {width: [40, 50], height: [130, 170], depth: [30, 40]}
        placement: floor_middle
        shape: box
        quantity: [1, 3]
        rooms: [clothing store]
        materials: [linen]
      - type: leaning floor mirror
        size_cm: {width: [50, 80], height: [170, 200], depth: [25, 40]}
        placement: floor_wall
        shape: mirror
        quantity: [1, 3]
        rooms: [clothing store]
      - type: tufted ottoman
        size_cm: {width: [60, 120], height: [40, 48], depth: [40, 60]}
        placement: floor_middle
        shape: stool
        quantity: [1, 2]
        rooms: [clothing store]
        materials: [velvet]
      - type: accessory spinner rack
        size_cm: {width: [40, 60], height: [150, 180], depth: [40, 60]}
        placement: floor_middle
        shape: rack
        quantity: [1, 2]
        rooms: [clothing store]
      - type: wall display cubby
        size_cm: {width: [90, 180], height: [150, 210], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [folded sweater stack, folded jeans stack, handbag, cap]
        rooms: [clothing store]
      - type: brand logo sign
        size_cm: {width: [80, 200], height: [30, 60], depth: [2, 6]}
        placement: wall
        shape: sign
        rooms: [clothing store]
      - type: framed fashion photograph
        size_cm: {width: [50, 90], height: [70, 120], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [clothing store]
      - type: pendant track light bar
        size_cm: {width: [100, 200], height: [10, 20], depth: [10, 15]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [clothing store]
      - type: folded sweater stack
        size_cm: {width: [30, 40], height: [15, 30], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [clothing store]
      - type: folded jeans stack
        size_cm: {width: [30, 40], height: [15, 30], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [clothing store]
      - type: hat stand
        size_cm: {width: [20, 30], height: [30, 40], depth: [20, 30]}
        placement: on_surface
        shape: lamp
        quantity: [1, 8]
        rooms: [clothing store]
      - type: handbag
        size_cm: {width: [25, 40], height: [20, 30], depth: [10, 15]}
        placement: on_surface
        shape: bag
        quantity: [1, 12]
        rooms: [clothing store]
      - type: sneaker pair
        size_cm: {width: [25, 30], height: [10, 14], depth: [18, 22]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [clothing store]
      - type: jewelry tray
        size_cm: {width: [25, 35], height: [3, 5], depth: [15, 25]}
        placement: on_surface
        shape: box
        rooms: [clothing store]
      - type: shopping bag stack
        size_cm: {width: [30, 45], height: [30, 40], depth: [10, 15]}
        placement: on_surface
        shape: bag
        rooms: [clothing store]
      - type: point of sale terminal
        size_cm: {width: [30, 40], height: [30, 40], depth: [25, 35]}
        placement: on_surface
        shape: machine
        rooms: [clothing store]
      - type: sunglasses display stand
        size_cm: {width: [20, 30], height: [30, 45], depth: [15, 20]}
        placement: on_surface
        shape: rack
        rooms: [clothing store]
      - type: fitting room bench
        size_cm: {width: [80, 120], height: [42, 48], depth: [35, 45]}
        placement: floor_wall
        shape: bench
        holds: [clothes hanger bundle, try-on garment pile]
        rooms: [fitting room]
        materials: [oak]
      - type: fitting room curtain rail
        size_cm: {width: [90, 120], height: [200, 220], depth: [5, 10]}
        placement: wall
        shape: rack
        rooms: [fitting room]
      - type: wall hook rack
        size_cm: {width: [40, 60], height: [10, 15], depth: [8, 12]}
        placement: wall
        shape: rack
        quantity: [1, 2]
        rooms: [fitting room]
      - type: stockroom garment rack
        size_cm: {width: [150, 180], height: [160, 190], depth: [50, 60]}
        placement: floor_middle
        shape: rack
        quantity: [2, 4]
        rooms: [stockroom]
      - type: shipping box stack
        size_cm: {width: [40, 60], height: [60, 120], depth: [40, 60]}
        placement: floor_corner
        shape: box
        quantity: [1, 4]
        rooms: [stockroom]
        materials: [cardboard]
      - type: clothes hanger bundle
        size_cm: {width: [40, 45], height: [10, 20], depth: [5, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
      - type: fitting room stool
        size_cm: {width: [35, 40], height: [45, 45], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        rooms: [fitting room]
      - type: fitting room mirror panel
        size_cm: {width: [50, 70], height: [150, 180], depth: [25, 35]}
        placement: floor_wall
        shape: mirror
        rooms: [fitting room]
      - type: fitting room number sign
        size_cm: {width: [15, 20], height: [15, 20], depth: [0.5, 1]}
        placement: wall
        shape: sign
        rooms: [fitting room]
      - type: steamer station
        size_cm: {width: [35, 45], height: [140, 170], depth: [30, 40]}
        placement: floor_corner
        shape: machine
        rooms: [stockroom]
      - type: stockroom shelf unit
        size_cm: {width: [90, 120], height: [180, 200], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        holds: [tagging gun]
        rooms: [stockroom]
      - type: stockroom inventory board
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [stockroom]
      - type: tagging gun
        size_cm: {width: [12, 15], height: [15, 18], depth: [4, 5]}
        placement: on_surface
        shape: box
        quantity: [1, 4]
        rooms: [stockroom]
      - type: try-on garment pile
        size_cm: {width: [30, 40], height: [10, 20], depth: [30, 35]}
        placement: on_surface
        shape: box
        rooms: [fitting room]
      - type: hat
        size_cm: {width: [32, 40], height: [13, 17], depth: [38, 46]}
        placement: "on_surface"
        shape: bowl
        rooms: [clothing store]
      - type: cap
        size_cm: {width: [22, 26], height: [13, 17], depth: [30, 36]}
        placement: "on_surface"
        shape: bowl
        rooms: [clothing store]
      - type: sunglasses
        size_cm: {width: [13, 17], height: [2.5, 4], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [clothing store]
      - type: folded clothes
        size_cm: {width: [22, 28], height: [10, 14], depth: [36, 44]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [clothing store]
      - type: track light
        size_cm: {width: [90, 110], height: [12, 16], depth: [15, 19]}
        placement: wall
        shape: lamp
        rooms: [clothing store]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [fitting room]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [stockroom]
      - type: skirt
        size_cm: {width: [36, 45], height: [2, 5], depth: [29, 45]}
        placement: on_surface
        shape: box
        rooms: [clothing store]
      - type: pair of trousers
        size_cm: {width: [37, 45], height: [2, 4], depth: [89, 109]}
        placement: on_surface
        shape: box
        rooms: [clothing store]
      - type: shorts
        size_cm: {width: [34, 42], height: [2, 4], depth: [47, 57]}
        placement: on_surface
        shape: box
        rooms: [clothing store]
      - type: jacket
        size_cm: {width: [46, 56], height: [2, 5], depth: [66, 80]}
        placement: on_surface
        shape: box
        rooms: [clothing store]
      - type: dress
        size_cm: {width: [68, 84], height: [2, 5], depth: [75, 91]}
        placement: on_surface
        shape: box
        rooms: [clothing store]
  deli:
    rooms: [deli, kitchen, cold storage]
    objects:
      - type: deli display case
        size_cm: {width: [180, 300], height: [120, 135], depth: [85, 100]}
        placement: floor_wall
        shape: counter
        quantity: [1, 2]
        holds: [cheese wheel, cured ham leg, olive bowl, wrapped sandwich, roasted chicken, steak, yogurt bottle]
        rooms: [deli]
        materials: [glass, stainless steel]
      - type: deli counter
        size_cm: {width: [150, 300], height: [90, 100], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [meat slicer, cheese wheel, cured ham leg, deli scale, pickle jar, deli cash register, wrapped sandwich]
        rooms: [deli]
        materials: [stainless steel]
      - type: drinks cooler
        size_cm: {width: [60, 130], height: [190, 205], depth: [65, 80]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        rooms: [deli]
        materials: [glass]
      - type: sandwich prep table
        size_cm: {width: [120, 180], height: [90, 110], depth: [70, 80]}
        placement: floor_wall
        shape: counter
        holds: [meat slicer]
        rooms: [deli]
        materials: [stainless steel]
      - type: dining booth
        size_cm: {width: [120, 180], height: [100, 120], depth: [60, 70]}
        placement: floor_wall
        shape: sofa
        quantity: [1, 3]
        rooms: [deli]
        materials: [vinyl]
      - type: deli table
        size_cm: {width: [60, 90], height: [74, 76], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [2, 5]
        holds: [mustard squeeze bottle, ketchup bottle, paper napkin holder, beer bottle]
        rooms: [deli]
        materials: [laminate, marble]
      - type: deli chair
        size_cm: {width: [40, 48], height: [80, 90], depth: [42, 50]}
        placement: floor_middle
        shape: chair
        quantity: [4, 12]
        relation: {kind: around, of: deli table}
        rooms: [deli]
      - type: condiment station
        size_cm: {width: [60, 100], height: [85, 100], depth: [45, 60]}
        placement: floor_wall
        shape: counter
        holds: [pickle jar, mustard squeeze bottle, ketchup bottle, paper napkin holder, paper towel holder]
        rooms: [deli]
      - type: hanging salami rack
        size_cm: {width: [80, 150], height: [40, 70], depth: [15, 25]}
        placement: wall
        shape: rack
        rooms: [deli]
      - type: deli menu board
        size_cm: {width: [120, 240], height: [60, 100], depth: [3, 6]}
        placement: wall
        shape: sign
        rooms: [deli]
      - type: neon open sign
        size_cm: {width: [50, 70], height: [25, 40], depth: [5, 8]}
        placement: wall
        shape: sign
        rooms: [deli]
      - type: meat slicer
        size_cm: {width: [40, 55], height: [40, 50], depth: [45, 60]}
        placement: on_surface
        shape: machine
        rooms: [deli]
      - type: cheese wheel
        size_cm: {width: [30, 40], height: [10, 15], depth: [30, 40]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [deli]
      - type: cured ham leg
        size_cm: {width: [20, 25], height: [15, 20], depth: [60, 80]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [deli]
      - type: olive bowl
        size_cm: {width: [20, 30], height: [8, 12], depth: [20, 30]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [deli]
      - type: deli scale
        size_cm: {width: [30, 35], height: [12, 50], depth: [30, 35]}
        placement: on_surface
        shape: machine
        rooms: [deli]
      - type: pickle jar
        size_cm: {width: [12, 16], height: [22, 30], depth: [12, 16]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [deli]
      - type: deli cash register
        size_cm: {width: [35, 45], height: [25, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [deli]
      - type: mustard squeeze bottle
        size_cm: {width: [6, 7], height: [18, 22], depth: [6, 7]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [deli]
      - type: ketchup bottle
        size_cm: {width: [6, 8], height: [18, 22], depth: [6, 8]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [deli]
      - type: paper napkin holder
        size_cm: {width: [12, 18], height: [10, 15], depth: [8, 12]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [deli]
      - type: wrapped sandwich
        size_cm: {width: [15, 20], height: [6, 8], depth: [8, 12]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [deli]
      - type: commercial range
        size_cm: {width: [90, 150], height: [90, 95], depth: [75, 85]}
        placement: floor_wall
        shape: machine
        rooms: [kitchen]
        materials: [stainless steel]
      - type: prep sink
        size_cm: {width: [60, 120], height: [90, 100], depth: [60, 70]}
        placement: floor_wall
        shape: counter
        holds: [cutting board]
        rooms: [kitchen]
        materials: [stainless steel]
      - type: stainless worktable
        size_cm: {width: [120, 180], height: [85, 95], depth: [60, 76]}
        placement: floor_middle
        shape: table
        holds: [cutting board, kitchen knife, large pan]
        rooms: [kitchen]
        materials: [stainless steel]
      - type: cutting board
        size_cm: {width: [40, 60], height: [2, 4], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [kitchen]
      - type: walk-in cooler shelving
        size_cm: {width: [90, 150], height: [180, 200], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 4]
        holds: [ingredient tub, milk carton]
        rooms: [cold storage]
        materials: [aluminum]
      - type: ingredient tub
        size_cm: {width: [30, 45], height: [20, 30], depth: [30, 45]}
        placement: on_surface
        shape: bin
        quantity: [2, 16]
        rooms: [cold storage]
      - type: deli trash bin
        size_cm: {width: [35, 50], height: [70, 90], depth: [35, 50]}
        placement: floor_corner
        shape: bin
        quantity: [1, 2]
      - type: kitchen knife rack
        size_cm: {width: [40, 60], height: [5, 6], depth: [3, 4]}
        placement: wall
        shape: rack
        rooms: [kitchen]
      - type: cheese aging rack
        size_cm: {width: [90, 120], height: [150, 180], depth: [40, 50]}
        placement: floor_wall
        shape: rack
        rooms: [cold storage]
      - type: meat hanging rail stand
        size_cm: {width: [100, 150], height: [180, 200], depth: [50, 60]}
        placement: floor_middle
        shape: rack
        rooms: [cold storage]
      - type: cold storage thermometer
        size_cm: {width: [10, 15], height: [15, 20], depth: [3, 5]}
        placement: wall
        shape: frame
        rooms: [cold storage]
      - type: roasted chicken
        size_cm: {width: [28, 32], height: [17, 21], depth: [18, 22]}
        placement: "on_surface"
        shape: bowl
        rooms: [deli]
      - type: steak
        size_cm: {width: [30, 34], height: [4, 6], depth: [17, 21]}
        placement: "on_surface"
        shape: bowl
        rooms: [deli]
      - type: yogurt bottle
        size_cm: {width: [6, 8], height: [19, 23], depth: [6, 8]}
        placement: "on_surface"
        shape: bottle
        quantity: [2, 8]
        rooms: [deli]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [deli]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [deli]
      - type: kitchen knife
        size_cm: {width: [3, 5], height: [1.5, 2.5], depth: [22, 30]}
        placement: "on_surface"
        shape: box
        rooms: [kitchen]
      - type: large pan
        size_cm: {width: [30, 36], height: [25, 31], depth: [24, 30]}
        placement: "on_surface"
        shape: bowl
        rooms: [kitchen]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [cold storage]
      - type: milk carton
        size_cm: {width: [9, 11], height: [23, 28], depth: [9, 11]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [cold storage]
  laundromat:
    rooms: [laundromat, office]
    objects:
      - type: front-load washer
        size_cm: {width: [60, 70], height: [85, 100], depth: [60, 75]}
        placement: floor_wall
        shape: machine
        quantity: [4, 12]
        rooms: [laundromat]
        materials: [stainless steel]
      - type: stacked dryer
        size_cm: {width: [70, 80], height: [180, 200], depth: [70, 85]}
        placement: floor_wall
        shape: machine
        quantity: [2, 8]
        rooms: [laundromat]
        materials: [stainless steel]
      - type: folding table
        size_cm: {width: [120, 200], height: [85, 95], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [detergent bottle, fabric softener jug, folded towel stack, laundry basket, dryer sheet box, lint roller, laundry soap box, hand sanitizer pump, magazine pile, steam iron, folded clothes, pair of trousers, sock, skirt]
        rooms: [laundromat]
        materials: [laminate]
      - type: laundry cart
        size_cm: {width: [60, 75], height: [90, 110], depth: [45, 55]}
        placement: floor_middle
        shape: basket
        quantity: [2, 6]
        rooms: [laundromat]
        materials: [chrome]
      - type: waiting bench
        size_cm: {width: [120, 180], height: [42, 48], depth: [40, 50]}
        placement: floor_middle
        shape: bench
        quantity: [1, 3]
        holds: [laundry basket, magazine pile, smartphone]
        rooms: [laundromat]
      - type: plastic waiting chair
        size_cm: {width: [45, 52], height: [78, 85], depth: [48, 55]}
        placement: floor_middle
        shape: chair
        quantity: [2, 8]
        rooms: [laundromat]
        materials: [plastic]
      - type: coin change machine
        size_cm: {width: [40, 60], height: [130, 170], depth: [30, 45]}
        placement: floor_wall
        shape: machine
        rooms: [laundromat]
      - type: detergent vending machine
        size_cm: {width: [70, 90], height: [180, 190], depth: [70, 85]}
        placement: floor_wall
        shape: machine
        rooms: [laundromat]
      - type: laundry sink
        size_cm: {width: [55, 70], height: [85, 95], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        holds: [detergent bottle, fabric softener jug, dryer sheet box, laundry soap box]
        rooms: [laundromat]
      - type: magazine rack
        size_cm: {width: [40, 60], height: [80, 120], depth: [25, 35]}
        placement: floor_wall
        shape: rack
        rooms: [laundromat]
      - type: wall-mounted tv
        size_cm: {width: [80, 130], height: [45, 75], depth: [5, 10]}
        placement: wall
        shape: screen
        rooms: [laundromat]
      - type: laundry instruction sign
        size_cm: {width: [30, 60], height: [40, 80], depth: [1, 3]}
        placement: wall
        shape: sign
        quantity: [1, 3]
        rooms: [laundromat]
      - type: bulletin board
        size_cm: {width: [60, 120], height: [45, 90], depth: [2, 4]}
        placement: wall
        shape: frame
        rooms: [laundromat]
      - type: clothes rail
        size_cm: {width: [90, 150], height: [150, 190], depth: [45, 55]}
        placement: floor_middle
        shape: rack
        quantity: [1, 2]
        rooms: [laundromat]
      - type: detergent bottle
        size_cm: {width: [12, 18], height: [25, 32], depth: [8, 12]}
        placement: on_surface
        shape: bottle
        quantity: [1, 12]
        rooms: [laundromat]
      - type: fabric softener jug
        size_cm: {width: [12, 16], height: [22, 28], depth: [8, 12]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [laundromat]
      - type: folded towel stack
        size_cm: {width: [30, 40], height: [15, 30], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [laundromat]
      - type: laundry basket
        size_cm: {width: [45, 60], height: [25, 35], depth: [35, 45]}
        placement: on_surface
        shape: basket
        quantity: [1, 8]
        rooms: [laundromat]
      - type: dryer sheet box
        size_cm: {width: [15, 20], height: [12, 15], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [laundromat]
      - type: lint roller
        size_cm: {width: [6, 8], height: [18, 22], depth: [6, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [laundromat]
      - type: laundry soap box
        size_cm: {width: [8, 12], height: [12, 15], depth: [4, 6]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [laundromat]
      - type: hand sanitizer pump
        size_cm: {width: [7, 9], height: [18, 22], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        rooms: [laundromat]
      - type: magazine pile
        size_cm: {width: [22, 30], height: [4, 10], depth: [28, 32]}
        placement: on_surface
        shape: book
        quantity: [1, 6]
        rooms: [laundromat]
      - type: ironing board
        size_cm: {width: [110, 140], height: [75, 95], depth: [30, 40]}
        placement: floor_middle
        shape: table
        holds: [steam iron]
        rooms: [laundromat]
      - type: steam iron
        size_cm: {width: [25, 30], height: [12, 16], depth: [10, 12]}
        placement: on_surface
        shape: machine
        rooms: [laundromat]
      - type: attendant desk
        size_cm: {width: [100, 140], height: [73, 76], depth: [55, 70]}
        placement: floor_wall
        shape: desk
        holds: [laptop computer, cordless phone]
        rooms: [office]
      - type: attendant chair
        size_cm: {width: [50, 60], height: [85, 100], depth: [50, 60]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: attendant desk}
        rooms: [office]
      - type: filing cabinet
        size_cm: {width: [40, 50], height: [70, 135], depth: [55, 65]}
        placement: floor_wall
        shape: cabinet
        rooms: [office]
      - type: laptop computer
        size_cm: {width: [30, 38], height: [2, 3], depth: [22, 26]}
        placement: on_surface
        shape: screen
        rooms: [office]
      - type: laundromat trash can
        size_cm: {width: [35, 50], height: [70, 90], depth: [35, 50]}
        placement: floor_corner
        shape: bin
        quantity: [1, 3]
      - type: office wall calendar
        size_cm: {width: [30, 40], height: [45, 60], depth: [0.5, 1]}
        placement: wall
        shape: frame
        rooms: [office]
      - type: clothes horse
        size_cm: {width: [58, 72], height: [80, 95], depth: [85, 105]}
        placement: "floor_middle"
        shape: rack
        rooms: [laundromat]
      - type: folded clothes
        size_cm: {width: [22, 28], height: [10, 14], depth: [36, 44]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [laundromat]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [laundromat]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [office]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [office]
      - type: pair of trousers
        size_cm: {width: [37, 45], height: [2, 4], depth: [89, 109]}
        placement: on_surface
        shape: box
        rooms: [laundromat]
      - type: sock
        size_cm: {width: [20, 24], height: [1, 2], depth: [28, 34]}
        placement: on_surface
        shape: box
        quantity: [1, 2]
        rooms: [laundromat]
      - type: plastic washtub
        size_cm: {width: [69, 85], height: [24, 30], depth: [59, 73]}
        placement: floor_wall
        shape: bowl
        rooms: [laundromat]
      - type: skirt
        size_cm: {width: [36, 45], height: [2, 5], depth: [29, 45]}
        placement: on_surface
        shape: box
        rooms: [laundromat]
  jewellery shop:
    rooms: [jewellery shop, workshop, vault room]
    objects:
      - type: jewelry showcase
        size_cm: {width: [100, 200], height: [95, 110], depth: [50, 60]}
        placement: floor_middle
        shape: counter
        quantity: [2, 6]
        holds: [ring display tray, necklace bust, watch display stand, earring display tree, ring box, bracelet stand, watch, wristwatch]
        rooms: [jewellery shop]
        materials: [glass, walnut]
      - type: tower display cabinet
        size_cm: {width: [40, 60], height: [180, 200], depth: [40, 60]}
        placement: floor_corner
        shape: cabinet
        quantity: [1, 4]
        holds: [necklace bust, watch display stand]
        rooms: [jewellery shop]
        materials: [glass, brass]
      - type: jewelry sales counter
        size_cm: {width: [150, 250], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [ring display tray, earring display tree, countertop vanity mirror, "jeweler's loupe stand", gift bag stack, orchid pot]
        rooms: [jewellery shop]
        materials: [walnut, black marble]
      - type: velvet armchair
        size_cm: {width: [65, 80], height: [80, 95], depth: [65, 80]}
        placement: floor_middle
        shape: chair
        quantity: [2, 4]
        relation: {kind: in_front_of, of: jewelry showcase}
        rooms: [jewellery shop]
        materials: [velvet]
      - type: consultation table
        size_cm: {width: [80, 120], height: [74, 76], depth: [60, 80]}
        placement: floor_middle
        shape: table
        holds: [ring display tray, ring box, countertop vanity mirror, "jeweler's loupe stand", orchid pot]
        rooms: [jewellery shop]
        materials: [walnut]
      - type: wall display cabinet
        size_cm: {width: [80, 150], height: [100, 180], depth: [25, 40]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 3]
        holds: [necklace bust, bracelet stand]
        rooms: [jewellery shop]
        materials: [glass]
      - type: crystal chandelier floor lamp
        size_cm: {width: [40, 60], height: [150, 180], depth: [40, 60]}
        placement: floor_corner
        shape: lamp
        quantity: [1, 2]
        rooms: [jewellery shop]
        materials: [brass]
      - type: gilded wall mirror
        size_cm: {width: [50, 80], height: [70, 110], depth: [3, 6]}
        placement: wall
        shape: mirror
        quantity: [1, 2]
        rooms: [jewellery shop]
        materials: [gold leaf]
      - type: framed jewelry portrait
        size_cm: {width: [50, 70], height: [70, 100], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [jewellery shop]
      - type: brand signage plaque
        size_cm: {width: [60, 120], height: [20, 40], depth: [2, 5]}
        placement: wall
        shape: sign
        rooms: [jewellery shop]
      - type: ring display tray
        size_cm: {width: [20, 30], height: [3, 5], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [jewellery shop]
      - type: necklace bust
        size_cm: {width: [15, 25], height: [25, 35], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [jewellery shop]
      - type: watch display stand
        size_cm: {width: [8, 12], height: [12, 18], depth: [8, 12]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [jewellery shop]
      - type: earring display tree
        size_cm: {width: [12, 20], height: [20, 30], depth: [12, 20]}
        placement: on_surface
        shape: rack
        quantity: [1, 8]
        rooms: [jewellery shop]
      - type: ring box
        size_cm: {width: [5, 7], height: [4, 6], depth: [5, 7]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [jewellery shop]
      - type: countertop vanity mirror
        size_cm: {width: [15, 25], height: [25, 40], depth: [10, 15]}
        placement: on_surface
        shape: mirror
        quantity: [1, 4]
        rooms: [jewellery shop]
      - type: "jeweler's loupe stand"
        size_cm: {width: [8, 12], height: [10, 15], depth: [8, 12]}
        placement: on_surface
        shape: box
        rooms: [jewellery shop]
      - type: gift bag stack
        size_cm: {width: [20, 30], height: [20, 30], depth: [10, 12]}
        placement: on_surface
        shape: bag
        rooms: [jewellery shop]
      - type: bracelet stand
        size_cm: {width: [15, 25], height: [10, 15], depth: [8, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [jewellery shop]
      - type: orchid pot
        size_cm: {width: [15, 20], height: [40, 60], depth: [15, 20]}
        placement: on_surface
        shape: plant
        quantity: [1, 4]
        rooms: [jewellery shop]
      - type: "jeweler's bench"
        size_cm: {width: [100, 120], height: [90, 95], depth: [55, 65]}
        placement: floor_wall
        shape: desk
        holds: [polishing machine, ultrasonic cleaner, work lamp, screwdriver]
        rooms: [workshop]
        materials: [beech]
      - type: "jeweler's stool"
        size_cm: {width: [35, 40], height: [55, 75], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: "jeweler's bench"}
        rooms: [workshop]
      - type: polishing machine
        size_cm: {width: [40, 60], height: [30, 40], depth: [30, 40]}
        placement: on_surface
        shape: machine
        rooms: [workshop]
      - type: ultrasonic cleaner
        size_cm: {width: [25, 35], height: [20, 30], depth: [18, 25]}
        placement: on_surface
        shape: machine
        rooms: [workshop]
      - type: floor safe
        size_cm: {width: [60, 90], height: [100, 180], depth: [60, 80]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        rooms: [vault room]
        materials: [powder-coated steel]
      - type: security keypad
        size_cm: {width: [10, 15], height: [15, 20], depth: [3, 5]}
        placement: wall
        shape: box
        rooms: [vault room]
      - type: security camera
        size_cm: {width: [10, 15], height: [10, 15], depth: [15, 20]}
        placement: wall
        shape: box
        quantity: [1, 4]
      - type: jewelry workshop lamp stand
        size_cm: {width: [30, 40], height: [120, 150], depth: [30, 40]}
        placement: floor_corner
        shape: lamp
        rooms: [workshop]
      - type: tool pegboard
        size_cm: {width: [60, 90], height: [45, 60], depth: [3, 5]}
        placement: wall
        shape: rack
        rooms: [workshop]
      - type: vault shelving
        size_cm: {width: [80, 100], height: [180, 200], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        holds: [vault strongbox]
        rooms: [vault room]
      - type: vault strongbox
        size_cm: {width: [30, 40], height: [20, 30], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [vault room]
      - type: vault chair
        size_cm: {width: [45, 52], height: [80, 90], depth: [45, 52]}
        placement: floor_middle
        shape: chair
        rooms: [vault room]
      - type: watch
        size_cm: {width: [3.5, 4.5], height: [4, 6], depth: [7, 9]}
        placement: "on_surface"
        shape: box
        rooms: [jewellery shop]
      - type: wall spotlight
        size_cm: {width: [6, 9], height: [11, 15], depth: [8, 12]}
        placement: wall
        shape: lamp
        quantity: [1, 4]
        rooms: [jewellery shop]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [workshop]
      - type: screwdriver
        size_cm: {width: [22, 28], height: [2.5, 3.5], depth: [2.5, 3.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [workshop]
      - type: wristwatch
        size_cm: {width: [3, 5], height: [1, 2], depth: [21, 26]}
        placement: on_surface
        shape: box
        rooms: [jewellery shop]
  bookstore:
    rooms: [bookstore, reading nook, stockroom]
    objects:
      - type: tall bookshelf
        size_cm: {width: [80, 120], height: [180, 220], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [4, 12]
        holds: [hardcover book, paperback book stack, book display easel]
        rooms: [bookstore]
        materials: [oak, walnut]
      - type: freestanding double-sided bookcase
        size_cm: {width: [90, 150], height: [140, 180], depth: [50, 70]}
        placement: floor_middle
        shape: shelf
        quantity: [2, 6]
        holds: [hardcover book, paperback book stack, bestseller sign holder]
        rooms: [bookstore]
      - type: new releases display table
        size_cm: {width: [100, 160], height: [75, 90], depth: [70, 100]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [hardcover book, paperback book stack, book display easel, globe, bestseller sign holder]
        rooms: [bookstore]
        materials: [oak]
      - type: bookstore checkout counter
        size_cm: {width: [150, 220], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [bookmark carousel, bookstore cash register, tote bag pile, globe]
        rooms: [bookstore]
      - type: rolling library ladder
        size_cm: {width: [45, 55], height: [200, 260], depth: [40, 60]}
        placement: floor_wall
        shape: rack
        relation: {kind: near, of: tall bookshelf}
        rooms: [bookstore]
        materials: [oak, brass]
      - type: magazine display rack
        size_cm: {width: [60, 120], height: [120, 170], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        rooms: [bookstore]
      - type: greeting card spinner
        size_cm: {width: [40, 50], height: [150, 180], depth: [40, 50]}
        placement: floor_middle
        shape: rack
        rooms: [bookstore]
      - type: genre hanging sign
        size_cm: {width: [40, 80], height: [20, 30], depth: [1, 3]}
        placement: wall
        shape: sign
        quantity: [3, 8]
        rooms: [bookstore]
      - type: framed literary poster
        size_cm: {width: [40, 70], height: [60, 100], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [bookstore]
      - type: author event noticeboard
        size_cm: {width: [60, 100], height: [80, 120], depth: [2, 4]}
        placement: wall
        shape: frame
        rooms: [bookstore]
      - type: hardcover book
        size_cm: {width: [16, 24], height: [22, 30], depth: [3, 5]}
        placement: on_surface
        shape: book
        quantity: [4, 30]
        rooms: [bookstore]
      - type: paperback book stack
        size_cm: {width: [12, 18], height: [10, 30], depth: [18, 20]}
        placement: on_surface
        shape: book
        quantity: [2, 20]
        rooms: [bookstore]
      - type: book display easel
        size_cm: {width: [20, 30], height: [25, 35], depth: [15, 20]}
        placement: on_surface
        shape: frame
        quantity: [1, 12]
        rooms: [bookstore]
      - type: bookmark carousel
        size_cm: {width: [15, 20], height: [25, 35], depth: [15, 20]}
        placement: on_surface
        shape: rack
        rooms: [bookstore]
      - type: bookstore cash register
        size_cm: {width: [35, 45], height: [25, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [bookstore]
      - type: tote bag pile
        size_cm: {width: [35, 40], height: [10, 15], depth: [35, 40]}
        placement: on_surface
        shape: bag
        rooms: [bookstore]
      - type: globe
        size_cm: {width: [25, 35], height: [35, 50], depth: [25, 35]}
        placement: on_surface
        shape: sphere
        rooms: [bookstore]
      - type: bestseller sign holder
        size_cm: {width: [15, 22], height: [20, 30], depth: [8, 12]}
        placement: on_surface
        shape: sign
        quantity: [1, 8]
        rooms: [bookstore]
      - type: wingback reading chair
        size_cm: {width: [75, 90], height: [100, 115], depth: [80, 90]}
        placement: floor_middle
        shape: chair
        quantity: [1, 3]
        rooms: [reading nook]
        materials: [leather, tweed]
      - type: reading side table
        size_cm: {width: [40, 55], height: [50, 60], depth: [40, 55]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [coffee mug, table reading lamp, pillar candle]
        relation: {kind: beside, of: wingback reading chair}
        rooms: [reading nook]
      - type: arc floor lamp
        size_cm: {width: [40, 60], height: [160, 200], depth: [40, 60]}
        placement: floor_corner
        shape: lamp
        quantity: [1, 2]
        rooms: [reading nook]
      - type: bean bag chair
        size_cm: {width: [70, 90], height: [60, 80], depth: [70, 90]}
        placement: floor_middle
        shape: chair
        quantity: [1, 4]
        rooms: [reading nook]
      - type: coffee mug
        size_cm: {width: [8, 12], height: [9, 11], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [reading nook]
      - type: table reading lamp
        size_cm: {width: [20, 30], height: [40, 55], depth: [20, 30]}
        placement: on_surface
        shape: lamp
        rooms: [reading nook]
      - type: book carton stack
        size_cm: {width: [40, 60], height: [40, 120], depth: [30, 45]}
        placement: floor_corner
        shape: box
        quantity: [1, 4]
        rooms: [stockroom]
        materials: [cardboard]
      - type: metal stock shelving
        size_cm: {width: [90, 120], height: [180, 200], depth: [40, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [packing tape roll]
        rooms: [stockroom]
      - type: book cart
        size_cm: {width: [75, 90], height: [95, 110], depth: [35, 45]}
        placement: floor_middle
        shape: rack
        quantity: [1, 2]
        holds: [packing tape roll]
        rooms: [stockroom]
      - type: bookstore waste bin
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
        quantity: [1, 2]
      - type: reading nook poster
        size_cm: {width: [40, 60], height: [60, 90], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [reading nook]
      - type: stockroom wall clock
        size_cm: {width: [25, 30], height: [25, 30], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [stockroom]
      - type: packing tape roll
        size_cm: {width: [10, 12], height: [5, 5], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        rooms: [stockroom]
      - type: standing reading lamp
        size_cm: {width: [36, 44], height: [130, 155], depth: [52, 64]}
        placement: "floor_corner"
        shape: lamp
        rooms: [reading nook]
      - type: armchair with ottoman
        size_cm: {width: [70, 85], height: [90, 110], depth: [140, 165]}
        placement: "floor_corner"
        shape: chair
        rooms: [reading nook]
      - type: pillar candle
        size_cm: {width: [11, 14], height: [13, 17], depth: [11, 14]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [reading nook]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [stockroom]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [stockroom]
  video store:
    rooms: [video store, back office]
    objects:
      - type: dvd wall rack
        size_cm: {width: [100, 200], height: [180, 210], depth: [25, 35]}
        placement: floor_wall
        shape: shelf
        quantity: [4, 10]
        holds: [dvd case, blu-ray box set, vhs tape]
        rooms: [video store]
        materials: [laminate]
      - type: center aisle dvd shelf
        size_cm: {width: [120, 180], height: [130, 160], depth: [50, 70]}
        placement: floor_middle
        shape: shelf
        quantity: [2, 6]
        holds: [dvd case, vhs tape, video game case]
        rooms: [video store]
      - type: new release endcap
        size_cm: {width: [60, 100], height: [150, 180], depth: [40, 60]}
        placement: floor_middle
        shape: shelf
        quantity: [1, 3]
        holds: [dvd case, blu-ray box set, video game case, movie figurine]
        rooms: [video store]
      - type: rental counter
        size_cm: {width: [150, 250], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [membership card reader, dvd rewinder, rental store computer, candy bar box, popcorn bag bundle, movie figurine, dvd player]
        rooms: [video store]
      - type: dvd return drop box
        size_cm: {width: [45, 60], height: [100, 120], depth: [45, 60]}
        placement: floor_wall
        shape: bin
        rooms: [video store]
        materials: [powder-coated steel]
      - type: candy rack
        size_cm: {width: [40, 60], height: [120, 150], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        holds: [candy bar box, popcorn bag bundle, snack bag]
        rooms: [video store]
      - type: popcorn machine
        size_cm: {width: [50, 70], height: [140, 170], depth: [40, 55]}
        placement: floor_wall
        shape: machine
        rooms: [video store]
        colors: [cherry red]
      - type: arcade cabinet
        size_cm: {width: [65, 80], height: [170, 190], depth: [70, 85]}
        placement: floor_wall
        shape: machine
        quantity: [1, 2]
        rooms: [video store]
      - type: cardboard movie standee
        size_cm: {width: [60, 100], height: [150, 190], depth: [30, 50]}
        placement: floor_middle
        shape: sign
        quantity: [1, 4]
        rooms: [video store]
        materials: [cardboard]
      - type: framed movie poster
        size_cm: {width: [60, 70], height: [90, 100], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [3, 8]
        rooms: [video store]
      - type: neon movie sign
        size_cm: {width: [60, 120], height: [30, 60], depth: [5, 10]}
        placement: wall
        shape: sign
        rooms: [video store]
      - type: wall-mounted trailer screen
        size_cm: {width: [100, 150], height: [60, 85], depth: [6, 10]}
        placement: wall
        shape: screen
        quantity: [1, 2]
        rooms: [video store]
      - type: dvd case
        size_cm: {width: [13, 14], height: [19, 19], depth: [1, 2]}
        placement: on_surface
        shape: book
        quantity: [6, 30]
        rooms: [video store]
      - type: blu-ray box set
        size_cm: {width: [15, 20], height: [19, 19], depth: [5, 10]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [video store]
      - type: vhs tape
        size_cm: {width: [10, 11], height: [19, 19], depth: [2, 3]}
        placement: on_surface
        shape: book
        quantity: [4, 30]
        rooms: [video store]
      - type: video game case
        size_cm: {width: [13, 14], height: [17, 19], depth: [1, 2]}
        placement: on_surface
        shape: book
        quantity: [4, 30]
        rooms: [video store]
      - type: membership card reader
        size_cm: {width: [8, 12], height: [4, 8], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: [video store]
      - type: dvd rewinder
        size_cm: {width: [15, 25], height: [8, 12], depth: [25, 30]}
        placement: on_surface
        shape: machine
        rooms: [video store]
      - type: rental store computer
        size_cm: {width: [40, 55], height: [35, 45], depth: [20, 25]}
        placement: on_surface
        shape: screen
        rooms: [video store]
      - type: candy bar box
        size_cm: {width: [20, 30], height: [8, 12], depth: [15, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [video store]
      - type: popcorn bag bundle
        size_cm: {width: [15, 20], height: [25, 30], depth: [10, 15]}
        placement: on_surface
        shape: bag
        quantity: [1, 8]
        rooms: [video store]
      - type: movie figurine
        size_cm: {width: [10, 20], height: [15, 30], depth: [10, 20]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [video store]
      - type: office desk
        size_cm: {width: [120, 150], height: [73, 76], depth: [60, 75]}
        placement: floor_wall
        shape: desk
        holds: [desk lamp, retro desktop computer]
        rooms: [back office]
      - type: desk chair
        size_cm: {width: [55, 65], height: [90, 110], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: office desk}
        rooms: [back office]
      - type: storage cabinet
        size_cm: {width: [80, 100], height: [180, 200], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        rooms: [back office]
      - type: desk lamp
        size_cm: {width: [15, 25], height: [35, 50], depth: [15, 25]}
        placement: on_surface
        shape: lamp
        rooms: [back office]
      - type: video store bin
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
        quantity: [1, 2]
      - type: back office corkboard
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [back office]
      - type: dvd player
        size_cm: {width: [40, 46], height: [5, 7], depth: [26, 30]}
        placement: "on_surface"
        shape: machine
        rooms: [video store]
      - type: snack bag
        size_cm: {width: [12, 25], height: [19, 32], depth: [4, 10]}
        placement: "on_surface"
        shape: bag
        quantity: [1, 6]
        rooms: [video store]
      - type: retro desktop computer
        size_cm: {width: [38, 46], height: [36, 44], depth: [45, 55]}
        placement: "on_surface"
        shape: screen
        rooms: [back office]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [back office]
  florist shop:
    rooms: [florist shop, workroom, cooler room]
    objects:
      - type: floral display cooler
        size_cm: {width: [100, 200], height: [190, 210], depth: [70, 85]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [flower bouquet, glass vase]
        rooms: [florist shop]
        materials: [glass, stainless steel]
      - type: tiered flower stand
        size_cm: {width: [80, 150], height: [90, 140], depth: [40, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 4]
        holds: [flower bouquet, succulent pot, orchid planter, glass vase, potted tulips]
        rooms: [florist shop]
        materials: [reclaimed wood, wrought iron]
      - type: flower bucket rack
        size_cm: {width: [100, 180], height: [70, 100], depth: [40, 50]}
        placement: floor_middle
        shape: rack
        quantity: [1, 3]
        holds: [rose bucket]
        rooms: [florist shop]
        materials: [galvanized steel]
      - type: florist counter
        size_cm: {width: [150, 220], height: [95, 105], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        holds: [flower bouquet, succulent pot, orchid planter, glass vase, gift card display, florist cash register, wrapping paper roll, lucky bamboo]
        rooms: [florist shop]
        materials: [reclaimed wood]
      - type: potted palm
        size_cm: {width: [60, 100], height: [120, 200], depth: [60, 100]}
        placement: floor_corner
        shape: plant
        quantity: [1, 3]
        rooms: [florist shop]
      - type: fiddle leaf fig tree
        size_cm: {width: [50, 80], height: [140, 200], depth: [50, 80]}
        placement: floor_corner
        shape: plant
        quantity: [1, 2]
        rooms: [florist shop]
      - type: wooden flower cart
        size_cm: {width: [100, 160], height: [90, 120], depth: [60, 80]}
        placement: floor_middle
        shape: table
        holds: [rose bucket, watering can]
        rooms: [florist shop]
        materials: [pine]
      - type: plant display ladder
        size_cm: {width: [50, 70], height: [150, 180], depth: [40, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [succulent pot, watering can, bonsai tree]
        rooms: [florist shop]
      - type: ribbon spool rack
        size_cm: {width: [60, 100], height: [40, 60], depth: [15, 20]}
        placement: wall
        shape: rack
        rooms: [florist shop]
        materials: [wrought iron]
      - type: hanging planter
        size_cm: {width: [25, 35], height: [30, 50], depth: [25, 35]}
        placement: wall
        shape: plant
        quantity: [2, 6]
        rooms: [florist shop]
        materials: [terracotta, rope]
      - type: botanical print frame
        size_cm: {width: [40, 60], height: [50, 80], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [florist shop]
      - type: shop name sign
        size_cm: {width: [80, 150], height: [25, 50], depth: [2, 5]}
        placement: wall
        shape: sign
        rooms: [florist shop]
      - type: flower bouquet
        size_cm: {width: [20, 40], height: [40, 70], depth: [20, 40]}
        placement: on_surface
        shape: plant
        quantity: [2, 24]
        rooms: [florist shop]
      - type: rose bucket
        size_cm: {width: [25, 30], height: [60, 80], depth: [25, 30]}
        placement: on_surface
        shape: bin
        quantity: [2, 16]
        rooms: [florist shop]
      - type: succulent pot
        size_cm: {width: [8, 15], height: [8, 15], depth: [8, 15]}
        placement: on_surface
        shape: plant
        quantity: [2, 20]
        rooms: [florist shop]
      - type: orchid planter
        size_cm: {width: [15, 20], height: [40, 60], depth: [15, 20]}
        placement: on_surface
        shape: plant
        quantity: [1, 8]
        rooms: [florist shop]
      - type: glass vase
        size_cm: {width: [12, 20], height: [25, 40], depth: [12, 20]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [florist shop]
      - type: gift card display
        size_cm: {width: [15, 25], height: [20, 30], depth: [10, 15]}
        placement: on_surface
        shape: rack
        rooms: [florist shop]
      - type: florist cash register
        size_cm: {width: [35, 45], height: [25, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [florist shop]
      - type: watering can
        size_cm: {width: [35, 50], height: [25, 35], depth: [15, 20]}
        placement: on_surface
        shape: bottle
        quantity: [1, 4]
        rooms: [florist shop]
      - type: wrapping paper roll
        size_cm: {width: [10, 12], height: [60, 90], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [florist shop]
      - type: floral design table
        size_cm: {width: [150, 200], height: [85, 95], depth: [80, 100]}
        placement: floor_middle
        shape: table
        holds: [floral foam brick, pruning shears]
        rooms: [workroom]
        materials: [stainless steel]
      - type: wrapping paper dispenser
        size_cm: {width: [60, 100], height: [30, 45], depth: [25, 35]}
        placement: floor_wall
        shape: rack
        rooms: [workroom]
      - type: floral foam brick
        size_cm: {width: [22, 23], height: [7, 8], depth: [10, 11]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [workroom]
      - type: pruning shears
        size_cm: {width: [18, 22], height: [3, 5], depth: [5, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [workroom]
      - type: cooler shelving
        size_cm: {width: [90, 150], height: [180, 200], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 3]
        holds: [cut greenery bundle]
        rooms: [cooler room]
        materials: [aluminum]
      - type: flower storage bucket
        size_cm: {width: [25, 35], height: [40, 60], depth: [25, 35]}
        placement: floor_middle
        shape: bin
        quantity: [4, 12]
        rooms: [cooler room]
        materials: [plastic]
      - type: florist compost bin
        size_cm: {width: [35, 45], height: [60, 80], depth: [35, 45]}
        placement: floor_corner
        shape: bin
      - type: workroom cooler cabinet
        size_cm: {width: [60, 90], height: [180, 200], depth: [60, 75]}
        placement: floor_wall
        shape: cabinet
        rooms: [workroom]
      - type: workroom sink
        size_cm: {width: [60, 80], height: [85, 95], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [workroom]
      - type: tool wall rack
        size_cm: {width: [60, 100], height: [40, 60], depth: [8, 12]}
        placement: wall
        shape: rack
        rooms: [workroom]
      - type: cooler room thermostat
        size_cm: {width: [10, 12], height: [10, 12], depth: [3, 4]}
        placement: wall
        shape: box
        rooms: [cooler room]
      - type: cut greenery bundle
        size_cm: {width: [30, 40], height: [40, 60], depth: [20, 30]}
        placement: on_surface
        shape: plant
        quantity: [1, 12]
        rooms: [cooler room]
      - type: cooler room flower cart
        size_cm: {width: [80, 120], height: [90, 110], depth: [50, 60]}
        placement: floor_middle
        shape: rack
        rooms: [cooler room]
      - type: potted tulips
        size_cm: {width: [30, 38], height: [33, 45], depth: [24, 46]}
        placement: "on_surface"
        shape: plant
        rooms: [florist shop]
      - type: bonsai tree
        size_cm: {width: [38, 48], height: [38, 48], depth: [32, 40]}
        placement: "on_surface"
        shape: plant
        rooms: [florist shop]
      - type: lucky bamboo
        size_cm: {width: [12, 16], height: [28, 36], depth: [11, 15]}
        placement: "on_surface"
        shape: plant
        rooms: [florist shop]
      - type: spider plant
        size_cm: {width: [55, 66], height: [34, 60], depth: [55, 66]}
        placement: "floor_corner"
        shape: plant
        rooms: [florist shop]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [florist shop]
      - type: flower box
        size_cm: {width: [50, 60], height: [17, 21], depth: [14, 18]}
        placement: "floor_wall"
        shape: plant
        rooms: [florist shop]
      - type: plant box
        size_cm: {width: [62, 76], height: [33, 41], depth: [25, 31]}
        placement: "floor_wall"
        shape: plant
        rooms: [workroom]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [workroom, cooler room]
      - type: wicker basket with handle
        size_cm: {width: [53, 65], height: [55, 67], depth: [45, 55]}
        placement: floor_wall
        shape: basket
        rooms: [florist shop]
      - type: lilies in a vase
        size_cm: {width: [31, 37], height: [46, 56], depth: [26, 32]}
        placement: floor_wall
        shape: plant
        rooms: [florist shop]
      - type: lilies and roses in a vase
        size_cm: {width: [40, 48], height: [47, 57], depth: [34, 42]}
        placement: floor_wall
        shape: plant
        rooms: [florist shop]
  shoe shop:
    rooms: [shoe shop, stockroom]
    objects:
      - type: floating shoe wall shelf
        size_cm: {width: [60, 120], height: [3, 5], depth: [25, 30]}
        placement: wall
        shape: shelf
        quantity: [4, 12]
        holds: ["men's oxford shoe", "women's high heel", running sneaker, "kids' sneaker", sandal pair, pair of loafers]
        rooms: [shoe shop]
        materials: [white oak, glass]
      - type: shoe display wall unit
        size_cm: {width: [100, 200], height: [180, 220], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 4]
        holds: ["men's oxford shoe", "women's high heel", running sneaker, leather ankle boot, shoe box]
        rooms: [shoe shop]
        materials: [oak]
      - type: shoe display table
        size_cm: {width: [100, 150], height: [60, 80], depth: [50, 70]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [men's oxford shoe, women's high heel, leather ankle boot, kids' sneaker, sandal pair, shoe cleaning kit, slippers, pair of ankle boots]
        rooms: [shoe shop]
        materials: [walnut]
      - type: try-on bench
        size_cm: {width: [120, 180], height: [42, 48], depth: [40, 50]}
        placement: floor_middle
        shape: bench
        quantity: [1, 3]
        holds: [shoe horn, brannock foot measuring device]
        rooms: [shoe shop]
        materials: [leather, oak]
      - type: try-on ottoman
        size_cm: {width: [40, 60], height: [40, 46], depth: [40, 60]}
        placement: floor_middle
        shape: stool
        quantity: [2, 4]
        rooms: [shoe shop]
        materials: [velvet]
      - type: floor-standing shoe mirror
        size_cm: {width: [30, 45], height: [40, 60], depth: [20, 30]}
        placement: floor_middle
        shape: mirror
        quantity: [1, 3]
        rooms: [shoe shop]
      - type: shoe checkout counter
        size_cm: {width: [150, 200], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [shoe cleaning kit, shoe box, shoe horn, brannock foot measuring device, shoe polish tin, shoe store pos tablet]
        rooms: [shoe shop]
      - type: sock spinner rack
        size_cm: {width: [40, 50], height: [140, 170], depth: [40, 50]}
        placement: floor_middle
        shape: rack
        rooms: [shoe shop]
      - type: shoe size measuring stand
        size_cm: {width: [30, 40], height: [90, 110], depth: [30, 40]}
        placement: floor_middle
        shape: box
        rooms: [shoe shop]
      - type: shoe brand sign
        size_cm: {width: [60, 120], height: [25, 50], depth: [2, 5]}
        placement: wall
        shape: sign
        rooms: [shoe shop]
      - type: framed sneaker art
        size_cm: {width: [40, 70], height: [50, 90], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [shoe shop]
      - type: "men's oxford shoe"
        size_cm: {width: [10, 12], height: [12, 14], depth: [28, 32]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [shoe shop]
      - type: "women's high heel"
        size_cm: {width: [8, 10], height: [12, 16], depth: [24, 27]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [shoe shop]
      - type: running sneaker
        size_cm: {width: [10, 12], height: [11, 13], depth: [28, 32]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [shoe shop]
      - type: leather ankle boot
        size_cm: {width: [10, 12], height: [18, 25], depth: [26, 30]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [shoe shop]
      - type: "kids' sneaker"
        size_cm: {width: [7, 9], height: [8, 10], depth: [16, 20]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [shoe shop]
      - type: sandal pair
        size_cm: {width: [25, 28], height: [5, 8], depth: [18, 22]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [shoe shop]
      - type: shoe cleaning kit
        size_cm: {width: [20, 25], height: [8, 12], depth: [12, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [shoe shop]
      - type: shoe box
        size_cm: {width: [30, 35], height: [11, 13], depth: [18, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [shoe shop]
      - type: shoe horn
        size_cm: {width: [4, 6], height: [40, 60], depth: [2, 3]}
        placement: on_surface
        shape: box
        rooms: [shoe shop]
      - type: brannock foot measuring device
        size_cm: {width: [12, 15], height: [5, 7], depth: [35, 40]}
        placement: on_surface
        shape: box
        rooms: [shoe shop]
      - type: shoe polish tin
        size_cm: {width: [7, 8], height: [3, 4], depth: [7, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 20]
        rooms: [shoe shop]
      - type: shoe store pos tablet
        size_cm: {width: [25, 30], height: [30, 35], depth: [20, 25]}
        placement: on_surface
        shape: screen
        rooms: [shoe shop]
      - type: shoe box shelving
        size_cm: {width: [120, 240], height: [200, 240], depth: [35, 45]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 6]
        holds: [shoe box stack]
        rooms: [stockroom]
        materials: [galvanized steel]
      - type: step ladder
        size_cm: {width: [40, 50], height: [120, 180], depth: [50, 70]}
        placement: floor_wall
        shape: rack
        rooms: [stockroom]
      - type: shoe shop waste bin
        size_cm: {width: [25, 35], height: [40, 60], depth: [25, 35]}
        placement: floor_corner
        shape: bin
      - type: stockroom stepstool
        size_cm: {width: [35, 45], height: [40, 50], depth: [30, 40]}
        placement: floor_middle
        shape: stool
        rooms: [stockroom]
      - type: stockroom pick list board
        size_cm: {width: [45, 60], height: [60, 80], depth: [1, 2]}
        placement: wall
        shape: frame
        rooms: [stockroom]
      - type: shoe box stack
        size_cm: {width: [30, 35], height: [30, 60], depth: [18, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [stockroom]
      - type: slippers
        size_cm: {width: [22, 26], height: [5, 7], depth: [26, 30]}
        placement: "on_surface"
        shape: box
        rooms: [shoe shop]
      - type: wall spotlight
        size_cm: {width: [6, 9], height: [11, 15], depth: [8, 12]}
        placement: wall
        shape: lamp
        quantity: [1, 4]
        rooms: [shoe shop]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [stockroom]
      - type: pair of ankle boots
        size_cm: {width: [19, 23], height: [16, 20], depth: [24, 30]}
        placement: on_surface
        shape: box
        rooms: [shoe shop]
      - type: pair of loafers
        size_cm: {width: [20, 24], height: [9, 11], depth: [25, 31]}
        placement: on_surface
        shape: box
        rooms: [shoe shop]
  toy store:
    rooms: [toy store, stockroom]
    objects:
      - type: toy display shelf
        size_cm: {width: [90, 180], height: [150, 200], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        quantity: [3, 8]
        holds: [stuffed animal, building block set box, toy robot, board game box, puzzle box, teddy bear]
        rooms: [toy store]
        materials: [birch]
        colors: [red, yellow, royal blue]
      - type: plush toy bin
        size_cm: {width: [60, 100], height: [70, 90], depth: [60, 80]}
        placement: floor_middle
        shape: bin
        quantity: [1, 3]
        rooms: [toy store]
        materials: [wicker, plastic]
      - type: toy display table
        size_cm: {width: [100, 160], height: [60, 75], depth: [60, 90]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [stuffed animal, building block set box, doll house, board game box, puzzle box, rubber duck bucket, toy train, chessboard]
        rooms: [toy store]
        materials: [birch]
      - type: train table
        size_cm: {width: [120, 160], height: [45, 60], depth: [80, 100]}
        placement: floor_middle
        shape: table
        holds: [toy train set]
        rooms: [toy store]
        materials: [maple]
      - type: "kids' play table"
        size_cm: {width: [80, 110], height: [50, 55], depth: [60, 80]}
        placement: floor_middle
        shape: table
        holds: [spinning top]
        rooms: [toy store]
        materials: [plastic]
      - type: "kids' chair"
        size_cm: {width: [30, 35], height: [55, 65], depth: [30, 35]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        relation: {kind: around, of: "kids' play table"}
        rooms: [toy store]
        materials: [plastic]
      - type: toy checkout counter
        size_cm: {width: [150, 200], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [spinning top, rubber duck bucket, toy store register, rubik's cube, wrapped gift]
        rooms: [toy store]
      - type: giant teddy bear
        size_cm: {width: [70, 100], height: [100, 150], depth: [60, 80]}
        placement: floor_corner
        shape: box
        rooms: [toy store]
      - type: rocking horse
        size_cm: {width: [90, 110], height: [70, 90], depth: [30, 40]}
        placement: floor_middle
        shape: box
        quantity: [1, 2]
        rooms: [toy store]
        materials: [maple]
      - type: ride-on toy car
        size_cm: {width: [80, 110], height: [45, 60], depth: [45, 60]}
        placement: floor_middle
        shape: box
        quantity: [1, 3]
        rooms: [toy store]
        colors: [cherry red, royal blue]
      - type: kite wall display
        size_cm: {width: [60, 100], height: [60, 100], depth: [5, 10]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [toy store]
      - type: toy shelf wall unit
        size_cm: {width: [60, 120], height: [3, 5], depth: [25, 30]}
        placement: wall
        shape: shelf
        quantity: [2, 6]
        holds: [stuffed animal, toy robot, spinning top, wooden toy car]
        rooms: [toy store]
      - type: balloon cluster sign
        size_cm: {width: [50, 90], height: [60, 100], depth: [10, 20]}
        placement: wall
        shape: sign
        rooms: [toy store]
      - type: stuffed animal
        size_cm: {width: [20, 35], height: [25, 40], depth: [15, 25]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [toy store]
      - type: building block set box
        size_cm: {width: [35, 50], height: [25, 35], depth: [8, 12]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [toy store]
      - type: toy robot
        size_cm: {width: [15, 25], height: [20, 35], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [toy store]
      - type: doll house
        size_cm: {width: [50, 70], height: [50, 70], depth: [30, 40]}
        placement: on_surface
        shape: box
        rooms: [toy store]
      - type: board game box
        size_cm: {width: [27, 40], height: [5, 8], depth: [27, 40]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [toy store]
      - type: puzzle box
        size_cm: {width: [30, 40], height: [5, 7], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [toy store]
      - type: toy train set
        size_cm: {width: [60, 100], height: [8, 15], depth: [50, 70]}
        placement: on_surface
        shape: box
        rooms: [toy store]
      - type: spinning top
        size_cm: {width: [6, 10], height: [8, 12], depth: [6, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 20]
        rooms: [toy store]
      - type: rubber duck bucket
        size_cm: {width: [20, 30], height: [15, 20], depth: [20, 30]}
        placement: on_surface
        shape: bin
        quantity: [1, 6]
        rooms: [toy store]
      - type: toy store register
        size_cm: {width: [35, 45], height: [25, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [toy store]
      - type: toy carton stack
        size_cm: {width: [40, 80], height: [60, 140], depth: [40, 60]}
        placement: floor_corner
        shape: box
        quantity: [2, 6]
        rooms: [stockroom]
        materials: [cardboard]
      - type: stockroom shelving
        size_cm: {width: [90, 180], height: [180, 200], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [unopened toy box]
        rooms: [stockroom]
      - type: toy store waste bin
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: toy restock cart
        size_cm: {width: [70, 90], height: [90, 100], depth: [45, 55]}
        placement: floor_middle
        shape: rack
        rooms: [stockroom]
      - type: stockroom task light
        size_cm: {width: [20, 30], height: [15, 25], depth: [10, 15]}
        placement: wall
        shape: lamp
        rooms: [stockroom]
      - type: unopened toy box
        size_cm: {width: [30, 50], height: [20, 40], depth: [20, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [stockroom]
      - type: teddy bear
        size_cm: {width: [28, 38], height: [28, 36], depth: [18, 26]}
        placement: "on_surface"
        shape: sphere
        rooms: [toy store]
      - type: toy train
        size_cm: {width: [26, 34], height: [8, 10], depth: [10, 14]}
        placement: "on_surface"
        shape: box
        rooms: [toy store]
      - type: wooden toy car
        size_cm: {width: [11, 15], height: [11, 15], depth: [22, 30]}
        placement: "on_surface"
        shape: box
        rooms: [toy store]
      - type: rubik's cube
        size_cm: {width: [5.5, 6.5], height: [5.5, 6.5], depth: [5.5, 6.5]}
        placement: "on_surface"
        shape: box
        rooms: [toy store]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [toy store]
      - type: wrapped gift
        size_cm: {width: [20, 26], height: [22, 28], depth: [16, 20]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [toy store]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [stockroom]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [stockroom]
  furniture store:
    rooms: [furniture store, warehouse]
    objects:
      - type: display sofa
        size_cm: {width: [180, 260], height: [80, 95], depth: [85, 100]}
        placement: floor_middle
        shape: sofa
        quantity: [2, 5]
        holds: [throw pillow, folded throw blanket]
        rooms: [furniture store]
        materials: [linen, velvet, leather]
      - type: display armchair
        size_cm: {width: [70, 95], height: [80, 105], depth: [75, 95]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        holds: [throw pillow]
        relation: {kind: near, of: display sofa}
        rooms: [furniture store]
      - type: display coffee table
        size_cm: {width: [90, 140], height: [35, 48], depth: [50, 80]}
        placement: floor_middle
        shape: table
        quantity: [2, 4]
        holds: [decorative vase, coffee table book, decorative bowl, potted monstera, decorative tray]
        relation: {kind: in_front_of, of: display sofa}
        rooms: [furniture store]
        materials: [walnut, marble]
      - type: display dining table
        size_cm: {width: [150, 240], height: [74, 76], depth: [85, 105]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [decorative vase, decorative bowl, candle holder, decorative tray]
        rooms: [furniture store]
        materials: [oak, walnut]
      - type: display dining chair
        size_cm: {width: [42, 50], height: [80, 95], depth: [45, 55]}
        placement: floor_middle
        shape: chair
        quantity: [4, 12]
        relation: {kind: around, of: display dining table}
        rooms: [furniture store]
      - type: display bed
        size_cm: {width: [150, 200], height: [90, 130], depth: [200, 220]}
        placement: floor_wall
        shape: bed
        quantity: [1, 3]
        holds: [throw pillow, folded throw blanket]
        rooms: [furniture store]
      - type: display nightstand
        size_cm: {width: [40, 60], height: [50, 65], depth: [35, 45]}
        placement: floor_wall
        shape: cabinet
        quantity: [2, 4]
        holds: [table lamp, candle holder]
        relation: {kind: beside, of: display bed}
        rooms: [furniture store]
      - type: display sideboard
        size_cm: {width: [150, 200], height: [75, 90], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [decorative vase, table lamp, decorative bowl, candle holder, potted monstera, decorative tray, dvd player]
        rooms: [furniture store]
        materials: [walnut, teak]
      - type: display bookcase
        size_cm: {width: [80, 120], height: [180, 210], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [decorative vase, coffee table book]
        rooms: [furniture store]
      - type: display floor lamp
        size_cm: {width: [30, 50], height: [150, 180], depth: [30, 50]}
        placement: floor_corner
        shape: lamp
        quantity: [2, 4]
        rooms: [furniture store]
      - type: area rug display
        size_cm: {width: [160, 300], height: [1, 2], depth: [120, 240]}
        placement: floor_middle
        shape: rug
        quantity: [1, 4]
        rooms: [furniture store]
        materials: [wool, jute]
      - type: sales desk
        size_cm: {width: [120, 160], height: [73, 76], depth: [60, 80]}
        placement: floor_wall
        shape: desk
        holds: [fabric swatch book, sales catalogue stack]
        rooms: [furniture store]
      - type: wall art canvas
        size_cm: {width: [60, 120], height: [60, 120], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [2, 6]
        rooms: [furniture store]
        materials: [canvas]
      - type: decorative wall mirror
        size_cm: {width: [60, 90], height: [80, 120], depth: [3, 6]}
        placement: wall
        shape: mirror
        quantity: [1, 3]
        rooms: [furniture store]
      - type: price tag sign board
        size_cm: {width: [30, 50], height: [40, 60], depth: [1, 3]}
        placement: wall
        shape: sign
        quantity: [1, 3]
        rooms: [furniture store]
      - type: throw pillow
        size_cm: {width: [40, 50], height: [40, 50], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [furniture store]
      - type: decorative vase
        size_cm: {width: [15, 25], height: [25, 45], depth: [15, 25]}
        placement: on_surface
        shape: bottle
        quantity: [2, 12]
        rooms: [furniture store]
      - type: table lamp
        size_cm: {width: [25, 40], height: [45, 65], depth: [25, 40]}
        placement: on_surface
        shape: lamp
        quantity: [1, 8]
        rooms: [furniture store]
      - type: coffee table book
        size_cm: {width: [25, 32], height: [3, 5], depth: [30, 35]}
        placement: on_surface
        shape: book
        quantity: [1, 12]
        rooms: [furniture store]
      - type: decorative bowl
        size_cm: {width: [25, 40], height: [8, 15], depth: [25, 40]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [furniture store]
      - type: fabric swatch book
        size_cm: {width: [25, 35], height: [5, 10], depth: [30, 40]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [furniture store]
      - type: candle holder
        size_cm: {width: [8, 15], height: [15, 30], depth: [8, 15]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 12]
        rooms: [furniture store]
      - type: folded throw blanket
        size_cm: {width: [40, 50], height: [10, 15], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [furniture store]
      - type: sales catalogue stack
        size_cm: {width: [22, 30], height: [5, 10], depth: [28, 32]}
        placement: on_surface
        shape: book
        rooms: [furniture store]
      - type: potted monstera
        size_cm: {width: [30, 45], height: [50, 90], depth: [30, 45]}
        placement: on_surface
        shape: plant
        quantity: [1, 6]
        rooms: [furniture store]
      - type: decorative tray
        size_cm: {width: [35, 50], height: [3, 5], depth: [25, 35]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [furniture store]
      - type: flat-pack box stack
        size_cm: {width: [60, 200], height: [40, 120], depth: [40, 100]}
        placement: floor_middle
        shape: box
        quantity: [2, 6]
        rooms: [warehouse]
        materials: [cardboard]
      - type: pallet racking
        size_cm: {width: [200, 270], height: [220, 300], depth: [90, 110]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [packaged lamp box]
        rooms: [warehouse]
        materials: [powder-coated steel]
      - type: furniture dolly
        size_cm: {width: [45, 60], height: [10, 15], depth: [30, 45]}
        placement: floor_middle
        shape: box
        quantity: [1, 3]
        rooms: [warehouse]
      - type: furniture store bin
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: moving blanket stack
        size_cm: {width: [60, 90], height: [20, 40], depth: [60, 90]}
        placement: floor_middle
        shape: box
        rooms: [warehouse]
      - type: warehouse loading sign
        size_cm: {width: [50, 80], height: [30, 50], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [warehouse]
      - type: packaged lamp box
        size_cm: {width: [30, 50], height: [40, 70], depth: [30, 50]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [warehouse]
      - type: standing reading lamp
        size_cm: {width: [36, 44], height: [130, 155], depth: [52, 64]}
        placement: "floor_corner"
        shape: lamp
        rooms: [furniture store]
      - type: sofa bed
        size_cm: {width: [130, 155], height: [80, 95], depth: [90, 110]}
        placement: "floor_wall"
        shape: sofa
        rooms: [furniture store]
      - type: tv unit
        size_cm: {width: [90, 110], height: [85, 100], depth: [48, 56]}
        placement: "floor_wall"
        shape: cabinet
        rooms: [furniture store]
      - type: dvd player
        size_cm: {width: [40, 46], height: [5, 7], depth: [26, 30]}
        placement: "on_surface"
        shape: machine
        rooms: [furniture store]
      - type: low dresser
        size_cm: {width: [155, 180], height: [60, 72], depth: [45, 55]}
        placement: "floor_wall"
        shape: cabinet
        rooms: [furniture store]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [furniture store]
      - type: tall narrow shelf
        size_cm: {width: [40, 48], height: [170, 195], depth: [35, 42]}
        placement: "floor_wall"
        shape: shelf
        rooms: [furniture store]
      - type: armchair with ottoman
        size_cm: {width: [70, 85], height: [90, 110], depth: [140, 165]}
        placement: "floor_corner"
        shape: chair
        rooms: [furniture store]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [furniture store]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [warehouse]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [warehouse]
  electronics store:
    rooms: [electronics store, repair room, stockroom]
    objects:
      - type: tv display wall
        size_cm: {width: [200, 300], height: [180, 220], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        rooms: [electronics store]
      - type: laptop display table
        size_cm: {width: [150, 240], height: [85, 95], depth: [80, 100]}
        placement: floor_middle
        shape: table
        quantity: [2, 4]
        holds: [display laptop, tablet on security stand]
        rooms: [electronics store]
        materials: [white oak, laminate]
      - type: phone display counter
        size_cm: {width: [120, 180], height: [95, 105], depth: [60, 80]}
        placement: floor_middle
        shape: counter
        quantity: [1, 3]
        holds: [display smartphone, tablet on security stand, bluetooth speaker, smartwatch display, headphones, smartphone, cordless phone]
        rooms: [electronics store]
        materials: [acrylic, laminate]
      - type: accessory pegboard wall
        size_cm: {width: [100, 200], height: [150, 200], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        quantity: [1, 3]
        holds: [wireless headphones box, usb cable hang pack]
        rooms: [electronics store]
      - type: appliance display shelf
        size_cm: {width: [100, 180], height: [150, 190], depth: [50, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [wireless headphones box, bluetooth speaker, game console, coffee maker box, reflex camera, dvd player, stereo amplifier, mini stereo, speaker dock, portable stereo]
        rooms: [electronics store]
      - type: electronics checkout counter
        size_cm: {width: [150, 220], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [electronics pos terminal]
        rooms: [electronics store]
      - type: gaming demo station
        size_cm: {width: [100, 140], height: [100, 120], depth: [60, 80]}
        placement: floor_middle
        shape: desk
        quantity: [1, 2]
        holds: [display laptop, game console]
        rooms: [electronics store]
      - type: gaming chair
        size_cm: {width: [60, 70], height: [120, 135], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        quantity: [1, 3]
        relation: {kind: in_front_of, of: gaming demo station}
        rooms: [electronics store]
      - type: soundbar demo stand
        size_cm: {width: [100, 150], height: [60, 80], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        rooms: [electronics store]
      - type: security gate pedestal
        size_cm: {width: [30, 40], height: [150, 170], depth: [15, 25]}
        placement: floor_middle
        shape: box
        quantity: [2, 4]
        rooms: [electronics store]
      - type: wall-mounted 4k tv
        size_cm: {width: [120, 190], height: [70, 110], depth: [5, 8]}
        placement: wall
        shape: screen
        quantity: [2, 6]
        rooms: [electronics store]
      - type: store promo banner
        size_cm: {width: [100, 200], height: [40, 80], depth: [1, 3]}
        placement: wall
        shape: sign
        quantity: [1, 2]
        rooms: [electronics store]
      - type: digital price display
        size_cm: {width: [50, 80], height: [30, 50], depth: [3, 6]}
        placement: wall
        shape: screen
        quantity: [1, 3]
        rooms: [electronics store]
      - type: display laptop
        size_cm: {width: [30, 40], height: [20, 25], depth: [22, 28]}
        placement: on_surface
        shape: screen
        quantity: [2, 16]
        rooms: [electronics store]
      - type: display smartphone
        size_cm: {width: [7, 8], height: [14, 16], depth: [5, 8]}
        placement: on_surface
        shape: screen
        quantity: [2, 20]
        rooms: [electronics store]
      - type: tablet on security stand
        size_cm: {width: [18, 25], height: [25, 35], depth: [12, 18]}
        placement: on_surface
        shape: screen
        quantity: [2, 12]
        rooms: [electronics store]
      - type: wireless headphones box
        size_cm: {width: [18, 22], height: [22, 26], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [electronics store]
      - type: bluetooth speaker
        size_cm: {width: [10, 20], height: [8, 20], depth: [8, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 12]
        rooms: [electronics store]
      - type: game console
        size_cm: {width: [30, 40], height: [8, 40], depth: [20, 30]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [electronics store]
      - type: smartwatch display
        size_cm: {width: [5, 8], height: [8, 12], depth: [5, 8]}
        placement: on_surface
        shape: box
        quantity: [2, 12]
        rooms: [electronics store]
      - type: coffee maker box
        size_cm: {width: [25, 35], height: [35, 45], depth: [25, 35]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [electronics store]
      - type: electronics pos terminal
        size_cm: {width: [30, 40], height: [30, 40], depth: [25, 35]}
        placement: on_surface
        shape: machine
        rooms: [electronics store]
      - type: usb cable hang pack
        size_cm: {width: [10, 15], height: [18, 25], depth: [2, 4]}
        placement: on_surface
        shape: box
        quantity: [4, 30]
        rooms: [electronics store]
      - type: repair workbench
        size_cm: {width: [150, 180], height: [90, 95], depth: [70, 80]}
        placement: floor_wall
        shape: desk
        holds: [soldering station, anti-static mat, screwdriver, work lamp]
        rooms: [repair room]
        materials: [laminate]
      - type: repair stool
        size_cm: {width: [35, 40], height: [60, 80], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: repair workbench}
        rooms: [repair room]
      - type: soldering station
        size_cm: {width: [20, 30], height: [12, 18], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: [repair room]
      - type: electronics stock shelving
        size_cm: {width: [120, 180], height: [200, 240], depth: [50, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 4]
        holds: [boxed accessory pile]
        rooms: [stockroom]
      - type: boxed tv carton
        size_cm: {width: [100, 160], height: [60, 100], depth: [12, 20]}
        placement: floor_wall
        shape: box
        quantity: [2, 6]
        rooms: [stockroom]
        materials: [cardboard]
      - type: e-waste recycling bin
        size_cm: {width: [40, 60], height: [80, 100], depth: [40, 60]}
        placement: floor_corner
        shape: bin
      - type: parts drawer cabinet
        size_cm: {width: [50, 60], height: [60, 90], depth: [20, 30]}
        placement: floor_wall
        shape: cabinet
        rooms: [repair room]
      - type: anti-static mat
        size_cm: {width: [60, 90], height: [0.2, 0.5], depth: [50, 60]}
        placement: on_surface
        shape: rug
        rooms: [repair room]
      - type: repair room magnifier lamp
        size_cm: {width: [20, 30], height: [40, 60], depth: [20, 30]}
        placement: wall
        shape: lamp
        rooms: [repair room]
      - type: stockroom rolling cart
        size_cm: {width: [70, 90], height: [90, 100], depth: [45, 55]}
        placement: floor_middle
        shape: rack
        rooms: [stockroom]
      - type: stock barcode poster
        size_cm: {width: [45, 60], height: [60, 80], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: [stockroom]
      - type: boxed accessory pile
        size_cm: {width: [20, 40], height: [10, 30], depth: [15, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [stockroom]
      - type: headphones
        size_cm: {width: [17, 21], height: [7, 9], depth: [18, 22]}
        placement: "on_surface"
        shape: box
        rooms: [electronics store]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [electronics store]
      - type: reflex camera
        size_cm: {width: [11, 13], height: [9, 11], depth: [13, 16]}
        placement: "on_surface"
        shape: box
        rooms: [electronics store]
      - type: dvd player
        size_cm: {width: [40, 46], height: [5, 7], depth: [26, 30]}
        placement: "on_surface"
        shape: machine
        rooms: [electronics store]
      - type: stereo amplifier
        size_cm: {width: [40, 50], height: [15, 19], depth: [35, 43]}
        placement: "on_surface"
        shape: machine
        rooms: [electronics store]
      - type: mini stereo
        size_cm: {width: [44, 54], height: [19, 23], depth: [19, 23]}
        placement: "on_surface"
        shape: machine
        rooms: [electronics store]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [electronics store]
      - type: screwdriver
        size_cm: {width: [22, 28], height: [2.5, 3.5], depth: [2.5, 3.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [repair room]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [repair room]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [stockroom]
      - type: speaker dock
        size_cm: {width: [23, 29], height: [12, 16], depth: [14, 18]}
        placement: on_surface
        shape: box
        rooms: [electronics store]
      - type: portable stereo
        size_cm: {width: [36, 44], height: [11, 13], depth: [9, 11]}
        placement: on_surface
        shape: box
        rooms: [electronics store]
  craft store:
    rooms: [craft store, workshop room]
    objects:
      - type: yarn cubby wall
        size_cm: {width: [120, 200], height: [160, 200], depth: [35, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [yarn skein]
        rooms: [craft store]
        materials: [birch]
      - type: fabric bolt table
        size_cm: {width: [150, 200], height: [80, 95], depth: [90, 110]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [fabric bolt]
        rooms: [craft store]
      - type: fabric cutting counter
        size_cm: {width: [180, 240], height: [90, 95], depth: [70, 90]}
        placement: floor_middle
        shape: counter
        holds: [scissors set, rotary cutter, cutting mat]
        rooms: [craft store]
        materials: [laminate]
      - type: craft supply gondola
        size_cm: {width: [120, 200], height: [140, 170], depth: [60, 90]}
        placement: floor_middle
        shape: shelf
        quantity: [2, 5]
        holds: [yarn skein, paint tube set, paintbrush jar, bead organizer box, glue gun, scissors set, blank canvas, pencil, text marker]
        rooms: [craft store]
      - type: bead display cabinet
        size_cm: {width: [60, 100], height: [100, 150], depth: [30, 40]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [bead organizer box]
        rooms: [craft store]
      - type: scrapbook paper rack
        size_cm: {width: [80, 120], height: [120, 150], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        rooms: [craft store]
      - type: easel display
        size_cm: {width: [60, 80], height: [150, 180], depth: [60, 70]}
        placement: floor_middle
        shape: frame
        quantity: [1, 3]
        holds: [blank canvas]
        rooms: [craft store]
        materials: [pine]
      - type: craft checkout counter
        size_cm: {width: [150, 200], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [paint tube set, paintbrush jar, craft store register, wrapped gift]
        rooms: [craft store]
      - type: ribbon spool wall rack
        size_cm: {width: [80, 150], height: [60, 100], depth: [15, 25]}
        placement: wall
        shape: rack
        quantity: [1, 2]
        rooms: [craft store]
      - type: pegboard tool wall
        size_cm: {width: [100, 200], height: [100, 150], depth: [5, 8]}
        placement: wall
        shape: rack
        quantity: [1, 2]
        rooms: [craft store]
      - type: framed craft sample
        size_cm: {width: [30, 50], height: [30, 50], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [2, 6]
        rooms: [craft store]
      - type: yarn skein
        size_cm: {width: [10, 15], height: [10, 15], depth: [8, 12]}
        placement: on_surface
        shape: sphere
        quantity: [6, 30]
        rooms: [craft store]
      - type: fabric bolt
        size_cm: {width: [15, 20], height: [8, 12], depth: [60, 65]}
        placement: on_surface
        shape: box
        quantity: [4, 24]
        rooms: [craft store]
      - type: paint tube set
        size_cm: {width: [20, 30], height: [3, 5], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [craft store]
      - type: paintbrush jar
        size_cm: {width: [8, 12], height: [20, 30], depth: [8, 12]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [craft store]
      - type: bead organizer box
        size_cm: {width: [25, 35], height: [4, 6], depth: [15, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [craft store]
      - type: glue gun
        size_cm: {width: [15, 20], height: [15, 20], depth: [4, 6]}
        placement: on_surface
        shape: machine
        quantity: [1, 8]
        rooms: [craft store]
      - type: scissors set
        size_cm: {width: [15, 20], height: [2, 3], depth: [8, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [craft store]
      - type: rotary cutter
        size_cm: {width: [15, 18], height: [3, 4], depth: [5, 6]}
        placement: on_surface
        shape: box
        rooms: [craft store]
      - type: cutting mat
        size_cm: {width: [45, 90], height: [0.3, 0.5], depth: [30, 60]}
        placement: on_surface
        shape: rug
        rooms: [craft store]
      - type: blank canvas
        size_cm: {width: [30, 60], height: [40, 80], depth: [2, 4]}
        placement: on_surface
        shape: frame
        quantity: [2, 16]
        rooms: [craft store]
      - type: craft store register
        size_cm: {width: [35, 45], height: [25, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [craft store]
      - type: crafting table
        size_cm: {width: [150, 240], height: [74, 76], depth: [80, 100]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [sewing machine, work lamp]
        rooms: [workshop room]
      - type: craft stool
        size_cm: {width: [35, 40], height: [60, 75], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        quantity: [4, 10]
        relation: {kind: around, of: crafting table}
        rooms: [workshop room]
      - type: sewing machine
        size_cm: {width: [40, 45], height: [30, 35], depth: [18, 20]}
        placement: on_surface
        shape: machine
        quantity: [1, 8]
        rooms: [workshop room]
      - type: storage cubbies
        size_cm: {width: [80, 120], height: [80, 120], depth: [35, 40]}
        placement: floor_wall
        shape: shelf
        rooms: [workshop room]
      - type: craft store bin
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: workshop class schedule board
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [workshop room]
      - type: pencil
        size_cm: {width: [0.7, 1.2], height: [0.7, 1.2], depth: [12, 15]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 4]
        rooms: [craft store]
      - type: text marker
        size_cm: {width: [2.5, 3.5], height: [1.5, 2.5], depth: [9, 11]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [craft store]
      - type: wrapped gift
        size_cm: {width: [20, 26], height: [22, 28], depth: [16, 20]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [craft store]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [workshop room]
  music store:
    rooms: [music store, lesson room, repair shop]
    objects:
      - type: guitar wall hanger
        size_cm: {width: [10, 12], height: [10, 15], depth: [10, 12]}
        placement: wall
        shape: rack
        quantity: [6, 20]
        rooms: [music store]
      - type: guitar display stand
        size_cm: {width: [30, 40], height: [60, 90], depth: [40, 50]}
        placement: floor_middle
        shape: rack
        quantity: [2, 8]
        rooms: [music store]
      - type: upright piano
        size_cm: {width: [140, 155], height: [110, 130], depth: [55, 65]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [metronome, sheet music book]
        rooms: [music store]
        materials: [ebony, walnut]
      - type: digital piano
        size_cm: {width: [130, 140], height: [80, 90], depth: [35, 45]}
        placement: floor_wall
        shape: table
        quantity: [1, 3]
        holds: [metronome]
        rooms: [music store]
      - type: piano bench
        size_cm: {width: [60, 80], height: [48, 52], depth: [30, 38]}
        placement: floor_middle
        shape: bench
        quantity: [1, 3]
        relation: {kind: in_front_of, of: upright piano}
        rooms: [music store]
      - type: drum kit
        size_cm: {width: [150, 200], height: [110, 150], depth: [120, 150]}
        placement: floor_middle
        shape: box
        quantity: [1, 2]
        rooms: [music store]
      - type: amplifier
        size_cm: {width: [50, 75], height: [40, 70], depth: [25, 35]}
        placement: floor_wall
        shape: box
        quantity: [2, 6]
        rooms: [music store]
      - type: sheet music rack
        size_cm: {width: [80, 120], height: [120, 160], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        holds: [sheet music book]
        rooms: [music store]
      - type: accessory display case
        size_cm: {width: [100, 150], height: [95, 105], depth: [45, 55]}
        placement: floor_middle
        shape: counter
        quantity: [1, 2]
        holds: [ukulele, guitar pedal, guitar string pack, harmonica box, drum stick bundle, headphones, stereo amplifier]
        rooms: [music store]
        materials: [glass]
      - type: music store counter
        size_cm: {width: [150, 220], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [ukulele, guitar string pack, metronome, drum stick bundle, music store register, mini stereo, portable stereo]
        rooms: [music store]
      - type: vinyl record bin
        size_cm: {width: [80, 120], height: [80, 95], depth: [45, 60]}
        placement: floor_middle
        shape: box
        quantity: [1, 3]
        holds: [vinyl record sleeve]
        rooms: [music store]
      - type: acoustic panel
        size_cm: {width: [60, 120], height: [60, 120], depth: [5, 10]}
        placement: wall
        shape: frame
        quantity: [2, 6]
        rooms: [music store]
        materials: [felt]
      - type: band poster frame
        size_cm: {width: [50, 70], height: [70, 100], depth: [2, 4]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [music store]
      - type: violin wall hanger
        size_cm: {width: [20, 30], height: [60, 70], depth: [10, 15]}
        placement: wall
        shape: rack
        quantity: [1, 4]
        rooms: [music store]
      - type: ukulele
        size_cm: {width: [20, 25], height: [50, 60], depth: [6, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [music store]
      - type: guitar pedal
        size_cm: {width: [7, 15], height: [5, 7], depth: [12, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [music store]
      - type: guitar string pack
        size_cm: {width: [10, 12], height: [15, 18], depth: [1, 2]}
        placement: on_surface
        shape: box
        quantity: [4, 30]
        rooms: [music store]
      - type: metronome
        size_cm: {width: [10, 12], height: [20, 25], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [music store]
      - type: harmonica box
        size_cm: {width: [10, 12], height: [3, 4], depth: [3, 4]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [music store]
      - type: vinyl record sleeve
        size_cm: {width: [31, 32], height: [31, 32], depth: [0.5, 1]}
        placement: on_surface
        shape: book
        quantity: [6, 30]
        rooms: [music store]
      - type: sheet music book
        size_cm: {width: [22, 30], height: [30, 31], depth: [1, 3]}
        placement: on_surface
        shape: book
        quantity: [4, 30]
        rooms: [music store]
      - type: drum stick bundle
        size_cm: {width: [5, 8], height: [40, 42], depth: [5, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [music store]
      - type: music store register
        size_cm: {width: [35, 45], height: [25, 40], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [music store]
      - type: music stand
        size_cm: {width: [45, 55], height: [90, 140], depth: [40, 50]}
        placement: floor_middle
        shape: rack
        quantity: [1, 3]
        holds: [lesson book]
        rooms: [lesson room]
      - type: lesson chair
        size_cm: {width: [42, 48], height: [80, 90], depth: [45, 52]}
        placement: floor_middle
        shape: chair
        quantity: [2, 4]
        relation: {kind: near, of: music stand}
        rooms: [lesson room]
      - type: luthier workbench
        size_cm: {width: [150, 180], height: [90, 95], depth: [60, 75]}
        placement: floor_wall
        shape: desk
        holds: [string winder, screwdriver, work lamp]
        rooms: [repair shop]
      - type: instrument clamp rack
        size_cm: {width: [60, 100], height: [40, 60], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [repair shop]
      - type: string winder
        size_cm: {width: [10, 15], height: [3, 5], depth: [5, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [repair shop]
      - type: music store bin
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: lesson room piano
        size_cm: {width: [140, 150], height: [110, 125], depth: [55, 62]}
        placement: floor_wall
        shape: cabinet
        holds: [lesson book]
        rooms: [lesson room]
      - type: lesson room acoustic panel
        size_cm: {width: [60, 60], height: [60, 60], depth: [5, 8]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [lesson room]
        materials: [felt]
      - type: lesson book
        size_cm: {width: [22, 30], height: [30, 31], depth: [1, 2]}
        placement: on_surface
        shape: book
        quantity: [1, 12]
        rooms: [lesson room]
      - type: instrument repair stand
        size_cm: {width: [40, 50], height: [80, 100], depth: [40, 50]}
        placement: floor_middle
        shape: rack
        rooms: [repair shop]
      - type: repair shop stool
        size_cm: {width: [35, 40], height: [60, 75], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: luthier workbench}
        rooms: [repair shop]
      - type: headphones
        size_cm: {width: [17, 21], height: [7, 9], depth: [18, 22]}
        placement: "on_surface"
        shape: box
        rooms: [music store]
      - type: stereo amplifier
        size_cm: {width: [40, 50], height: [15, 19], depth: [35, 43]}
        placement: "on_surface"
        shape: machine
        rooms: [music store]
      - type: mini stereo
        size_cm: {width: [44, 54], height: [19, 23], depth: [19, 23]}
        placement: "on_surface"
        shape: machine
        rooms: [music store]
      - type: screwdriver
        size_cm: {width: [22, 28], height: [2.5, 3.5], depth: [2.5, 3.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [repair shop]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [repair shop]
      - type: electric guitar on a stand
        size_cm: {width: [32, 38], height: [99, 121], depth: [29, 35]}
        placement: floor_wall
        shape: rack
        rooms: [music store]
      - type: portable stereo
        size_cm: {width: [36, 44], height: [11, 13], depth: [9, 11]}
        placement: on_surface
        shape: box
        rooms: [music store]
  sporting goods store:
    rooms: [sporting goods store, stockroom]
    objects:
      - type: sports equipment gondola
        size_cm: {width: [120, 200], height: [150, 180], depth: [60, 90]}
        placement: floor_middle
        shape: shelf
        quantity: [2, 5]
        holds: [basketball, football, tennis racket, baseball glove, water bottle, yoga mat roll, protein powder tub, cycling helmet, cap, table tennis bat]
        rooms: [sporting goods store]
      - type: ball cage bin
        size_cm: {width: [80, 100], height: [90, 120], depth: [60, 80]}
        placement: floor_middle
        shape: bin
        quantity: [1, 3]
        rooms: [sporting goods store]
        materials: [galvanized steel]
      - type: bicycle display rack
        size_cm: {width: [150, 250], height: [90, 120], depth: [50, 60]}
        placement: floor_wall
        shape: rack
        quantity: [1, 2]
        rooms: [sporting goods store]
      - type: treadmill display
        size_cm: {width: [80, 90], height: [140, 160], depth: [180, 200]}
        placement: floor_middle
        shape: machine
        quantity: [1, 3]
        rooms: [sporting goods store]
      - type: exercise bike display
        size_cm: {width: [55, 65], height: [120, 140], depth: [100, 120]}
        placement: floor_middle
        shape: machine
        quantity: [1, 3]
        rooms: [sporting goods store]
      - type: weight bench display
        size_cm: {width: [60, 70], height: [45, 120], depth: [120, 150]}
        placement: floor_middle
        shape: bench
        quantity: [1, 2]
        rooms: [sporting goods store]
      - type: dumbbell rack
        size_cm: {width: [120, 160], height: [70, 90], depth: [50, 60]}
        placement: floor_wall
        shape: rack
        holds: [hex dumbbell]
        rooms: [sporting goods store]
      - type: sportswear clothing rack
        size_cm: {width: [120, 170], height: [140, 170], depth: [45, 60]}
        placement: floor_middle
        shape: rack
        quantity: [2, 4]
        rooms: [sporting goods store]
      - type: footwear wall shelf
        size_cm: {width: [100, 200], height: [180, 210], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [basketball, running shoe pair, cycling helmet]
        rooms: [sporting goods store]
      - type: sports checkout counter
        size_cm: {width: [150, 220], height: [95, 105], depth: [55, 70]}
        placement: floor_wall
        shape: counter
        holds: [tennis racket, water bottle, protein powder tub, sports pos terminal, sunglasses]
        rooms: [sporting goods store]
      - type: kayak wall mount
        size_cm: {width: [250, 350], height: [40, 60], depth: [20, 30]}
        placement: wall
        shape: rack
        quantity: [1, 2]
        rooms: [sporting goods store]
      - type: ski wall mount
        size_cm: {width: [60, 120], height: [60, 90], depth: [15, 20]}
        placement: wall
        shape: rack
        quantity: [1, 2]
        rooms: [sporting goods store]
      - type: team jersey frame
        size_cm: {width: [60, 80], height: [80, 100], depth: [4, 6]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [sporting goods store]
      - type: sports brand banner
        size_cm: {width: [100, 200], height: [50, 100], depth: [1, 3]}
        placement: wall
        shape: sign
        rooms: [sporting goods store]
      - type: basketball
        size_cm: {width: [24, 24], height: [24, 24], depth: [24, 24]}
        placement: on_surface
        shape: sphere
        quantity: [2, 20]
        rooms: [sporting goods store]
      - type: football
        size_cm: {width: [18, 20], height: [18, 20], depth: [28, 30]}
        placement: on_surface
        shape: sphere
        quantity: [2, 20]
        rooms: [sporting goods store]
      - type: tennis racket
        size_cm: {width: [27, 29], height: [68, 70], depth: [2, 3]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [sporting goods store]
      - type: baseball glove
        size_cm: {width: [25, 30], height: [25, 30], depth: [12, 15]}
        placement: on_surface
        shape: bag
        quantity: [2, 16]
        rooms: [sporting goods store]
      - type: water bottle
        size_cm: {width: [7, 8], height: [22, 26], depth: [7, 8]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [sporting goods store]
      - type: yoga mat roll
        size_cm: {width: [60, 62], height: [12, 15], depth: [12, 15]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 16]
        rooms: [sporting goods store]
      - type: protein powder tub
        size_cm: {width: [15, 20], height: [25, 30], depth: [15, 20]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 16]
        rooms: [sporting goods store]
      - type: running shoe pair
        size_cm: {width: [28, 32], height: [11, 13], depth: [20, 22]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [sporting goods store]
      - type: hex dumbbell
        size_cm: {width: [25, 40], height: [10, 15], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [sporting goods store]
      - type: cycling helmet
        size_cm: {width: [20, 24], height: [15, 20], depth: [26, 30]}
        placement: on_surface
        shape: sphere
        quantity: [1, 12]
        rooms: [sporting goods store]
      - type: sports pos terminal
        size_cm: {width: [30, 40], height: [30, 40], depth: [25, 35]}
        placement: on_surface
        shape: machine
        rooms: [sporting goods store]
      - type: bulk storage rack
        size_cm: {width: [180, 240], height: [200, 240], depth: [60, 90]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [ball carton]
        rooms: [stockroom]
      - type: bike box
        size_cm: {width: [140, 160], height: [75, 90], depth: [20, 30]}
        placement: floor_middle
        shape: box
        quantity: [1, 4]
        rooms: [stockroom]
        materials: [cardboard]
      - type: sports store bin
        size_cm: {width: [30, 40], height: [50, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: sports stockroom cart
        size_cm: {width: [70, 90], height: [90, 100], depth: [45, 55]}
        placement: floor_middle
        shape: rack
        rooms: [stockroom]
      - type: stockroom safety sign
        size_cm: {width: [30, 40], height: [30, 40], depth: [0.5, 0.5]}
        placement: wall
        shape: sign
        rooms: [stockroom]
      - type: ball carton
        size_cm: {width: [40, 50], height: [40, 50], depth: [40, 50]}
        placement: on_surface
        shape: box
        quantity: [2, 12]
        rooms: [stockroom]
      - type: cap
        size_cm: {width: [22, 26], height: [13, 17], depth: [30, 36]}
        placement: "on_surface"
        shape: bowl
        rooms: [sporting goods store]
      - type: table tennis bat
        size_cm: {width: [14, 16], height: [1, 2], depth: [23, 27]}
        placement: "on_surface"
        shape: box
        quantity: [1, 2]
        rooms: [sporting goods store]
      - type: indoor bike
        size_cm: {width: [65, 80], height: [120, 145], depth: [90, 110]}
        placement: "floor_middle"
        shape: machine
        rooms: [sporting goods store]
      - type: punching ball
        size_cm: {width: [42, 50], height: [140, 165], depth: [42, 50]}
        placement: "floor_middle"
        shape: cylinder
        rooms: [sporting goods store]
      - type: sunglasses
        size_cm: {width: [13, 17], height: [2.5, 4], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [sporting goods store]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [stockroom]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [stockroom]
