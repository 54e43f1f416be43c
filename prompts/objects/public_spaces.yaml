# Object catalogue for one category of the paper's scene types (validated by schemas/catalogue.py,
# cross-checked by pipeline/scene/catalogue.py).
# Per scene type: `rooms` (the first is the main room, named after the scene type; the others are
# for multi-room houses) and `objects`. Per object: `type` (lower-case base name), `size_cm` in the
# object's own frame (width along its front, height, depth front-to-back; [min, max] cm),
# `placement` (floor_wall | floor_middle | floor_corner | on_surface | wall), `shape` (procedural
# mesh kind), `quantity` [min, max] per room (default [1, 1]), `holds` (on_surface types that may
# stand on it), optional `relation`, `rooms` (empty = any room of the scene type), `materials`
# and `colors` (names from modifiers.yaml).
category: public spaces
scene_types:
  prison cell:
    rooms: [prison cell, guard station, visiting room]
    objects:
      - type: steel bunk bed
        size_cm: {width: [80, 90], height: [150, 170], depth: [190, 200]}
        placement: floor_wall
        shape: bed
        holds: [folded prison blanket, prison uniform stack, paperback novel]
        rooms: [prison cell]
        materials: [powder-coated steel]
      - type: wall-mounted cot
        size_cm: {width: [70, 80], height: [40, 45], depth: [190, 200]}
        placement: floor_wall
        shape: bed
        holds: [folded prison blanket]
        rooms: [prison cell]
        materials: [galvanized steel]
      - type: stainless steel toilet
        size_cm: {width: [40, 45], height: [70, 80], depth: [55, 65]}
        placement: floor_corner
        shape: box
        rooms: [prison cell]
        materials: [stainless steel]
      - type: combination sink unit
        size_cm: {width: [45, 60], height: [90, 100], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [plastic cup, toiletry kit, bar of soap]
        rooms: [prison cell]
        materials: [stainless steel]
      - type: bolted steel desk
        size_cm: {width: [60, 80], height: [72, 76], depth: [40, 50]}
        placement: floor_wall
        shape: desk
        holds: [plastic cup, paperback novel, letter paper stack, plastic food tray, small radio, family photo print]
        rooms: [prison cell]
        materials: [powder-coated steel]
      - type: bolted stool
        size_cm: {width: [30, 35], height: [45, 50], depth: [30, 35]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: bolted steel desk}
        rooms: [prison cell]
      - type: footlocker
        size_cm: {width: [60, 80], height: [35, 45], depth: [35, 45]}
        placement: floor_middle
        shape: box
        holds: [folded prison blanket, prison uniform stack]
        rooms: [prison cell]
        materials: [plastic, powder-coated steel]
      - type: thin foam mattress
        size_cm: {width: [70, 80], height: [8, 12], depth: [185, 195]}
        placement: floor_middle
        shape: bed
        rooms: [prison cell]
        materials: [vinyl]
      - type: cell storage cubby
        size_cm: {width: [40, 60], height: [60, 90], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        rooms: [prison cell]
      - type: polished steel mirror
        size_cm: {width: [30, 40], height: [40, 50], depth: [1, 2]}
        placement: wall
        shape: mirror
        rooms: [prison cell]
      - type: cell wall shelf
        size_cm: {width: [40, 60], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        holds: [plastic cup, paperback novel, toiletry kit, small radio, family photo print]
        rooms: [prison cell]
      - type: cell intercom panel
        size_cm: {width: [15, 20], height: [20, 25], depth: [4, 6]}
        placement: wall
        shape: box
        rooms: [prison cell]
      - type: barred window
        size_cm: {width: [40, 60], height: [20, 40], depth: [10, 15]}
        placement: wall
        shape: frame
        rooms: [prison cell]
      - type: caged wall light
        size_cm: {width: [20, 30], height: [20, 30], depth: [10, 15]}
        placement: wall
        shape: lamp
        rooms: [prison cell]
      - type: folded prison blanket
        size_cm: {width: [40, 50], height: [10, 15], depth: [30, 40]}
        placement: on_surface
        shape: box
        rooms: [prison cell]
      - type: prison uniform stack
        size_cm: {width: [30, 40], height: [10, 15], depth: [25, 35]}
        placement: on_surface
        shape: box
        rooms: [prison cell]
      - type: plastic cup
        size_cm: {width: [7, 8], height: [10, 12], depth: [7, 8]}
        placement: on_surface
        shape: cylinder
        rooms: [prison cell]
      - type: paperback novel
        size_cm: {width: [11, 13], height: [18, 20], depth: [2, 3]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [prison cell]
      - type: letter paper stack
        size_cm: {width: [21, 22], height: [1, 2], depth: [28, 29]}
        placement: on_surface
        shape: book
        rooms: [prison cell]
      - type: toiletry kit
        size_cm: {width: [15, 20], height: [8, 10], depth: [10, 12]}
        placement: on_surface
        shape: bag
        rooms: [prison cell]
      - type: bar of soap
        size_cm: {width: [8, 9], height: [2, 3], depth: [5, 6]}
        placement: on_surface
        shape: box
        rooms: [prison cell]
      - type: plastic food tray
        size_cm: {width: [35, 40], height: [3, 4], depth: [25, 30]}
        placement: on_surface
        shape: box
        rooms: [prison cell]
      - type: small radio
        size_cm: {width: [15, 20], height: [10, 12], depth: [6, 8]}
        placement: on_surface
        shape: box
        rooms: [prison cell]
      - type: family photo print
        size_cm: {width: [10, 13], height: [15, 18], depth: [0.2, 0.5]}
        placement: on_surface
        shape: frame
        quantity: [1, 8]
        rooms: [prison cell]
      - type: guard control desk
        size_cm: {width: [150, 200], height: [100, 110], depth: [70, 80]}
        placement: floor_wall
        shape: counter
        holds: [two-way radio charger, cell door control panel, cordless phone]
        rooms: [guard station]
      - type: guard chair
        size_cm: {width: [60, 70], height: [100, 115], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: guard control desk}
        rooms: [guard station]
      - type: cctv monitor wall
        size_cm: {width: [150, 250], height: [100, 150], depth: [10, 20]}
        placement: wall
        shape: screen
        rooms: [guard station]
      - type: riot gear locker
        size_cm: {width: [60, 90], height: [180, 190], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        rooms: [guard station]
      - type: two-way radio charger
        size_cm: {width: [25, 30], height: [8, 12], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: [guard station]
      - type: cell door control panel
        size_cm: {width: [50, 70], height: [10, 15], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [guard station]
      - type: visitation booth
        size_cm: {width: [80, 100], height: [150, 180], depth: [60, 80]}
        placement: floor_wall
        shape: box
        quantity: [2, 6]
        holds: [booth telephone handset]
        rooms: [visiting room]
      - type: visitor stool
        size_cm: {width: [35, 40], height: [45, 50], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        quantity: [2, 6]
        relation: {kind: in_front_of, of: visitation booth}
        rooms: [visiting room]
      - type: booth telephone handset
        size_cm: {width: [8, 10], height: [20, 25], depth: [6, 8]}
        placement: on_surface
        shape: machine
        rooms: [visiting room]
      - type: cell trash bin
        size_cm: {width: [25, 30], height: [30, 35], depth: [25, 30]}
        placement: floor_corner
        shape: bin
      - type: visiting room guard chair
        size_cm: {width: [45, 52], height: [80, 90], depth: [45, 52]}
        placement: floor_corner
        shape: chair
        rooms: [visiting room]
      - type: visiting rules sign
        size_cm: {width: [40, 60], height: [50, 70], depth: [0.5, 1]}
        placement: wall
        shape: sign
        rooms: [visiting room]
      - type: toilet paper dispenser
        size_cm: {width: [14, 22], height: [14, 18], depth: [10, 17]}
        placement: wall
        shape: box
        rooms: [prison cell]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [guard station]
  library:
    rooms: [library, reading room, "children's section"]
    objects:
      - type: library bookshelf
        size_cm: {width: [90, 120], height: [200, 230], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [4, 12]
        holds: [library book, reference encyclopedia set, book display stand]
        rooms: [library]
        materials: [oak, walnut]
      - type: double-faced stack shelving
        size_cm: {width: [90, 300], height: [150, 210], depth: [50, 60]}
        placement: floor_middle
        shape: shelf
        quantity: [2, 8]
        holds: [library book, reference encyclopedia set]
        rooms: [library]
        materials: [powder-coated steel]
      - type: circulation desk
        size_cm: {width: [200, 350], height: [100, 110], depth: [70, 90]}
        placement: floor_wall
        shape: counter
        holds: [book display stand, barcode scanner gun, date due stamp, library card reader, pencil tray]
        rooms: [library]
        materials: [oak]
      - type: library reading table
        size_cm: {width: [150, 240], height: [74, 76], depth: [80, 100]}
        placement: floor_middle
        shape: table
        quantity: [2, 4]
        holds: [library book, library desk lamp, newspaper, pencil tray]
        rooms: [library]
        materials: [oak]
      - type: library chair
        size_cm: {width: [45, 52], height: [82, 90], depth: [48, 55]}
        placement: floor_middle
        shape: chair
        quantity: [4, 16]
        relation: {kind: around, of: library reading table}
        rooms: [library]
        materials: [oak]
      - type: public computer station
        size_cm: {width: [100, 150], height: [74, 76], depth: [60, 75]}
        placement: floor_wall
        shape: desk
        quantity: [1, 4]
        holds: [library desk lamp, public computer, retro desktop computer]
        rooms: [library]
      - type: online catalog kiosk
        size_cm: {width: [40, 50], height: [110, 130], depth: [40, 50]}
        placement: floor_middle
        shape: machine
        quantity: [1, 2]
        rooms: [library]
      - type: book return bin
        size_cm: {width: [60, 70], height: [90, 100], depth: [60, 70]}
        placement: floor_wall
        shape: bin
        rooms: [library]
      - type: book trolley
        size_cm: {width: [75, 90], height: [95, 110], depth: [35, 45]}
        placement: floor_middle
        shape: rack
        quantity: [1, 3]
        holds: [library book]
        rooms: [library]
        materials: [powder-coated steel]
      - type: self-checkout machine
        size_cm: {width: [50, 60], height: [120, 140], depth: [40, 50]}
        placement: floor_wall
        shape: machine
        holds: [library card reader]
        rooms: [library]
      - type: newspaper rack
        size_cm: {width: [60, 90], height: [120, 140], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        holds: [newspaper]
        rooms: [library]
      - type: library step stool
        size_cm: {width: [40, 45], height: [35, 40], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        rooms: [library]
      - type: quiet please sign
        size_cm: {width: [30, 50], height: [15, 25], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [library]
      - type: call number signage
        size_cm: {width: [30, 60], height: [15, 25], depth: [1, 2]}
        placement: wall
        shape: sign
        quantity: [2, 6]
        rooms: [library]
      - type: library event poster
        size_cm: {width: [40, 60], height: [60, 90], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [library]
      - type: library wall clock
        size_cm: {width: [35, 50], height: [35, 50], depth: [4, 6]}
        placement: wall
        shape: frame
        rooms: [library]
      - type: library book
        size_cm: {width: [15, 25], height: [22, 30], depth: [2, 5]}
        placement: on_surface
        shape: book
        quantity: [10, 30]
        rooms: [library]
      - type: reference encyclopedia set
        size_cm: {width: [40, 80], height: [28, 30], depth: [20, 25]}
        placement: on_surface
        shape: book
        rooms: [library]
      - type: book display stand
        size_cm: {width: [20, 25], height: [25, 30], depth: [15, 20]}
        placement: on_surface
        shape: frame
        quantity: [2, 12]
        rooms: [library]
      - type: library desk lamp
        size_cm: {width: [25, 30], height: [35, 45], depth: [18, 22]}
        placement: on_surface
        shape: lamp
        quantity: [2, 16]
        rooms: [library]
      - type: public computer
        size_cm: {width: [50, 60], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: screen
        quantity: [1, 8]
        rooms: [library]
      - type: barcode scanner gun
        size_cm: {width: [8, 10], height: [15, 18], depth: [12, 15]}
        placement: on_surface
        shape: machine
        rooms: [library]
      - type: date due stamp
        size_cm: {width: [6, 8], height: [10, 12], depth: [4, 6]}
        placement: on_surface
        shape: box
        rooms: [library]
      - type: library card reader
        size_cm: {width: [10, 12], height: [5, 8], depth: [12, 15]}
        placement: on_surface
        shape: machine
        rooms: [library]
      - type: newspaper
        size_cm: {width: [30, 35], height: [1, 2], depth: [40, 45]}
        placement: on_surface
        shape: book
        quantity: [2, 16]
        rooms: [library]
      - type: pencil tray
        size_cm: {width: [20, 25], height: [3, 4], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [library]
      - type: leather club chair
        size_cm: {width: [80, 90], height: [80, 90], depth: [85, 95]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        rooms: [reading room]
        materials: [leather]
      - type: reading room side table
        size_cm: {width: [45, 55], height: [55, 60], depth: [45, 55]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [magazine issue]
        relation: {kind: beside, of: leather club chair}
        rooms: [reading room]
      - type: periodical display shelf
        size_cm: {width: [90, 150], height: [150, 180], depth: [35, 45]}
        placement: floor_wall
        shape: shelf
        holds: [magazine issue]
        rooms: [reading room]
      - type: magazine issue
        size_cm: {width: [21, 22], height: [0.5, 1], depth: [28, 29]}
        placement: on_surface
        shape: book
        quantity: [4, 30]
        rooms: [reading room]
      - type: "children's picture book bin"
        size_cm: {width: [60, 90], height: [50, 65], depth: [50, 70]}
        placement: floor_middle
        shape: bin
        quantity: [1, 3]
        rooms: ["children's section"]
        colors: [red, yellow, royal blue]
      - type: story time rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [150, 250]}
        placement: floor_middle
        shape: rug
        rooms: ["children's section"]
        colors: [royal blue, lime green]
      - type: "kids' reading bench"
        size_cm: {width: [90, 120], height: [35, 40], depth: [30, 35]}
        placement: floor_wall
        shape: bench
        holds: ["children's board book"]
        rooms: ["children's section"]
      - type: library recycling bin
        size_cm: {width: [35, 45], height: [70, 90], depth: [35, 45]}
        placement: floor_corner
        shape: bin
      - type: reading room wall lamp
        size_cm: {width: [15, 20], height: [25, 35], depth: [15, 20]}
        placement: wall
        shape: lamp
        quantity: [1, 3]
        rooms: [reading room]
      - type: "children's low bookcase"
        size_cm: {width: [80, 120], height: [80, 100], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [children's board book, teddy bear]
        rooms: ["children's section"]
      - type: "kids' reading alphabet poster"
        size_cm: {width: [60, 90], height: [40, 60], depth: [0.2, 0.5]}
        placement: wall
        shape: frame
        rooms: ["children's section"]
      - type: "children's board book"
        size_cm: {width: [15, 20], height: [15, 20], depth: [2, 3]}
        placement: on_surface
        shape: book
        quantity: [2, 24]
        rooms: ["children's section"]
      - type: standing reading lamp
        size_cm: {width: [36, 44], height: [130, 155], depth: [52, 64]}
        placement: "floor_corner"
        shape: lamp
        rooms: [reading room]
      - type: armchair with ottoman
        size_cm: {width: [70, 85], height: [90, 110], depth: [140, 165]}
        placement: "floor_corner"
        shape: chair
        rooms: [reading room]
      - type: teddy bear
        size_cm: {width: [28, 38], height: [28, 36], depth: [18, 26]}
        placement: "on_surface"
        shape: sphere
        rooms: [children's section]
      - type: children's chair
        size_cm: {width: [26, 31], height: [47, 55], depth: [26, 31]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 6]
        rooms: [children's section]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [library]
      - type: retro desktop computer
        size_cm: {width: [38, 46], height: [36, 44], depth: [45, 55]}
        placement: "on_surface"
        shape: screen
        rooms: [library]
  waiting room:
    rooms: [waiting room, reception desk area]
    objects:
      - type: waiting room chair
        size_cm: {width: [50, 60], height: [80, 90], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        quantity: [6, 20]
        rooms: [waiting room]
        materials: [faux leather, vinyl]
      - type: beam seating row
        size_cm: {width: [150, 250], height: [80, 85], depth: [60, 70]}
        placement: floor_wall
        shape: bench
        quantity: [1, 4]
        rooms: [waiting room]
        materials: [powder-coated steel, vinyl]
      - type: waiting room sofa
        size_cm: {width: [150, 200], height: [80, 90], depth: [75, 85]}
        placement: floor_wall
        shape: sofa
        rooms: [waiting room]
      - type: waiting room coffee table
        size_cm: {width: [90, 120], height: [40, 45], depth: [50, 60]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [tissue box cover, health magazine, artificial flower vase, "children's book", informational leaflet stack]
        relation: {kind: in_front_of, of: waiting room sofa}
        rooms: [waiting room]
      - type: end table
        size_cm: {width: [45, 55], height: [50, 60], depth: [45, 55]}
        placement: floor_middle
        shape: table
        quantity: [1, 3]
        holds: [table lamp with linen shade, tissue box cover, health magazine, artificial flower vase, informational leaflet stack, small christmas tree]
        relation: {kind: beside, of: waiting room chair}
        rooms: [waiting room]
      - type: magazine stand
        size_cm: {width: [40, 60], height: [100, 130], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        holds: [health magazine]
        rooms: [waiting room]
      - type: water cooler
        size_cm: {width: [30, 35], height: [100, 110], depth: [30, 35]}
        placement: floor_corner
        shape: machine
        holds: [paper cone cup dispenser]
        rooms: [waiting room]
      - type: "kids' activity table"
        size_cm: {width: [60, 80], height: [50, 55], depth: [60, 80]}
        placement: floor_middle
        shape: table
        holds: ["kids' activity cube", "children's book"]
        rooms: [waiting room]
      - type: "kids' activity cube"
        size_cm: {width: [40, 50], height: [50, 60], depth: [40, 50]}
        placement: on_surface
        shape: box
        rooms: [waiting room]
      - type: tall potted ficus
        size_cm: {width: [50, 70], height: [150, 180], depth: [50, 70]}
        placement: floor_corner
        shape: plant
        quantity: [1, 2]
        rooms: [waiting room]
      - type: brochure rack
        size_cm: {width: [30, 45], height: [60, 90], depth: [5, 10]}
        placement: wall
        shape: rack
        rooms: [waiting room]
      - type: waiting room tv
        size_cm: {width: [80, 120], height: [45, 70], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [waiting room]
      - type: calming landscape print
        size_cm: {width: [60, 100], height: [50, 70], depth: [3, 4]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [waiting room]
      - type: queue number display
        size_cm: {width: [40, 60], height: [20, 30], depth: [5, 8]}
        placement: wall
        shape: screen
        rooms: [waiting room]
      - type: hand sanitizer dispenser
        size_cm: {width: [10, 12], height: [25, 30], depth: [10, 12]}
        placement: wall
        shape: box
        quantity: [1, 2]
        rooms: [waiting room]
      - type: table lamp with linen shade
        size_cm: {width: [25, 35], height: [50, 65], depth: [25, 35]}
        placement: on_surface
        shape: lamp
        rooms: [waiting room]
      - type: tissue box cover
        size_cm: {width: [25, 25], height: [12, 14], depth: [13, 14]}
        placement: on_surface
        shape: box
        rooms: [waiting room]
      - type: health magazine
        size_cm: {width: [20, 22], height: [0.5, 1], depth: [27, 28]}
        placement: on_surface
        shape: book
        quantity: [2, 20]
        rooms: [waiting room]
      - type: paper cone cup dispenser
        size_cm: {width: [8, 10], height: [30, 40], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        rooms: [waiting room]
      - type: artificial flower vase
        size_cm: {width: [15, 20], height: [30, 45], depth: [15, 20]}
        placement: on_surface
        shape: bottle
        rooms: [waiting room]
      - type: "children's book"
        size_cm: {width: [18, 22], height: [20, 25], depth: [1, 2]}
        placement: on_surface
        shape: book
        quantity: [2, 12]
        rooms: [waiting room]
      - type: informational leaflet stack
        size_cm: {width: [10, 21], height: [2, 4], depth: [20, 30]}
        placement: on_surface
        shape: book
        rooms: [waiting room]
      - type: reception counter
        size_cm: {width: [150, 250], height: [105, 115], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [sign-in clipboard, reception computer, appointment bell, pen cup, cordless phone, retro desktop computer]
        rooms: [reception desk area]
      - type: receptionist chair
        size_cm: {width: [55, 65], height: [95, 115], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: reception counter}
        rooms: [reception desk area]
      - type: sign-in clipboard
        size_cm: {width: [23, 25], height: [2, 3], depth: [32, 35]}
        placement: on_surface
        shape: book
        rooms: [reception desk area]
      - type: reception computer
        size_cm: {width: [50, 60], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: screen
        rooms: [reception desk area]
      - type: appointment bell
        size_cm: {width: [8, 10], height: [6, 8], depth: [8, 10]}
        placement: on_surface
        shape: sphere
        rooms: [reception desk area]
      - type: pen cup
        size_cm: {width: [7, 9], height: [10, 12], depth: [7, 9]}
        placement: on_surface
        shape: cylinder
        rooms: [reception desk area]
      - type: waiting room trash can
        size_cm: {width: [30, 40], height: [55, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: reception filing cabinet
        size_cm: {width: [40, 50], height: [70, 100], depth: [55, 65]}
        placement: floor_wall
        shape: cabinet
        rooms: [reception desk area]
      - type: reception wall clock
        size_cm: {width: [30, 35], height: [30, 35], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [reception desk area]
      - type: aquarium
        size_cm: {width: [58, 72], height: [35, 55], depth: [28, 32]}
        placement: "floor_wall"
        shape: box
        rooms: [waiting room]
      - type: yucca plant
        size_cm: {width: [95, 115], height: [165, 195], depth: [90, 110]}
        placement: "floor_corner"
        shape: plant
        rooms: [waiting room]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [waiting room]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [waiting room]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [reception desk area]
      - type: retro desktop computer
        size_cm: {width: [38, 46], height: [36, 44], depth: [45, 55]}
        placement: "on_surface"
        shape: screen
        rooms: [reception desk area]
      - type: small christmas tree
        size_cm: {width: [23, 29], height: [34, 42], depth: [23, 29]}
        placement: on_surface
        shape: plant
        rooms: [waiting room]
      - type: folded umbrella
        size_cm: {width: [32, 40], height: [72, 88], depth: [32, 40]}
        placement: floor_wall
        shape: lamp
        rooms: [waiting room]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [waiting room]
  museum:
    rooms: [museum, gallery hall, gift shop]
    objects:
      - type: glass display vitrine
        size_cm: {width: [60, 120], height: [150, 200], depth: [60, 120]}
        placement: floor_middle
        shape: cabinet
        quantity: [2, 6]
        holds: [ancient vase, gemstone specimen, antique coin tray, fossil ammonite, artifact label card, ceramic figurine]
        rooms: [museum]
        materials: [glass, oak]
      - type: exhibit pedestal
        size_cm: {width: [40, 60], height: [90, 110], depth: [40, 60]}
        placement: floor_middle
        shape: box
        quantity: [2, 8]
        holds: [ancient vase, bronze bust, fossil ammonite, artifact label card]
        rooms: [museum]
        materials: [plywood]
      - type: dinosaur skeleton replica
        size_cm: {width: [200, 300], height: [180, 260], depth: [80, 150]}
        placement: floor_middle
        shape: box
        rooms: [museum]
      - type: marble statue
        size_cm: {width: [50, 80], height: [150, 220], depth: [50, 80]}
        placement: floor_middle
        shape: box
        quantity: [1, 3]
        rooms: [museum]
        materials: [marble]
      - type: wall display case
        size_cm: {width: [100, 200], height: [100, 150], depth: [30, 45]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 3]
        holds: [ancient vase, gemstone specimen, antique coin tray, fossil ammonite, artifact label card, ceramic figurine]
        rooms: [museum]
        materials: [glass]
      - type: museum bench
        size_cm: {width: [150, 200], height: [45, 45], depth: [45, 55]}
        placement: floor_middle
        shape: bench
        quantity: [1, 3]
        rooms: [museum]
        materials: [oak, leather]
      - type: stanchion rope barrier
        size_cm: {width: [150, 200], height: [90, 100], depth: [30, 35]}
        placement: floor_middle
        shape: rack
        quantity: [1, 4]
        rooms: [museum]
        materials: [brass]
      - type: interactive touchscreen kiosk
        size_cm: {width: [50, 60], height: [140, 160], depth: [40, 50]}
        placement: floor_middle
        shape: screen
        quantity: [1, 2]
        rooms: [museum]
      - type: audio guide station
        size_cm: {width: [60, 80], height: [100, 120], depth: [30, 40]}
        placement: floor_wall
        shape: counter
        holds: [audio guide handset]
        rooms: [museum]
      - type: exhibit information panel
        size_cm: {width: [60, 100], height: [80, 120], depth: [2, 4]}
        placement: wall
        shape: sign
        quantity: [2, 6]
        rooms: [museum]
      - type: framed historical map
        size_cm: {width: [80, 120], height: [60, 90], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [museum]
      - type: exhibit track spotlight
        size_cm: {width: [100, 200], height: [15, 20], depth: [10, 15]}
        placement: wall
        shape: lamp
        quantity: [1, 3]
        rooms: [museum]
      - type: ancient vase
        size_cm: {width: [20, 35], height: [35, 60], depth: [20, 35]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [museum]
      - type: bronze bust
        size_cm: {width: [25, 35], height: [40, 60], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [museum]
      - type: gemstone specimen
        size_cm: {width: [5, 15], height: [5, 15], depth: [5, 15]}
        placement: on_surface
        shape: sphere
        quantity: [2, 16]
        rooms: [museum]
      - type: antique coin tray
        size_cm: {width: [30, 40], height: [3, 5], depth: [20, 25]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [museum]
      - type: fossil ammonite
        size_cm: {width: [15, 30], height: [5, 10], depth: [15, 30]}
        placement: on_surface
        shape: sphere
        quantity: [1, 8]
        rooms: [museum]
      - type: artifact label card
        size_cm: {width: [10, 15], height: [5, 8], depth: [5, 8]}
        placement: on_surface
        shape: sign
        quantity: [2, 20]
        rooms: [museum]
      - type: ceramic figurine
        size_cm: {width: [10, 20], height: [15, 30], depth: [8, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [museum]
      - type: audio guide handset
        size_cm: {width: [5, 6], height: [15, 18], depth: [3, 4]}
        placement: on_surface
        shape: box
        quantity: [4, 30]
        rooms: [museum]
      - type: gallery oil painting
        size_cm: {width: [80, 200], height: [60, 150], depth: [4, 8]}
        placement: wall
        shape: frame
        quantity: [3, 10]
        rooms: [gallery hall]
      - type: gallery ottoman bench
        size_cm: {width: [120, 180], height: [45, 45], depth: [45, 50]}
        placement: floor_middle
        shape: bench
        quantity: [1, 2]
        holds: [gallery label stand]
        relation: {kind: facing, of: gallery oil painting}
        rooms: [gallery hall]
      - type: museum guard chair
        size_cm: {width: [45, 52], height: [80, 90], depth: [48, 52]}
        placement: floor_corner
        shape: chair
        rooms: [gallery hall]
      - type: abstract sculpture
        size_cm: {width: [50, 100], height: [100, 200], depth: [50, 100]}
        placement: floor_middle
        shape: box
        quantity: [1, 2]
        rooms: [gallery hall]
      - type: gift shop shelf
        size_cm: {width: [90, 120], height: [150, 180], depth: [35, 45]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [souvenir mug, exhibition catalogue book, teddy bear]
        rooms: [gift shop]
      - type: gift shop counter
        size_cm: {width: [120, 180], height: [95, 105], depth: [55, 65]}
        placement: floor_wall
        shape: counter
        holds: [exhibition catalogue book, postcard spinner, wrapped gift]
        rooms: [gift shop]
      - type: souvenir mug
        size_cm: {width: [8, 12], height: [9, 11], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 20]
        rooms: [gift shop]
      - type: exhibition catalogue book
        size_cm: {width: [22, 28], height: [28, 32], depth: [2, 4]}
        placement: on_surface
        shape: book
        quantity: [2, 20]
        rooms: [gift shop]
      - type: postcard spinner
        size_cm: {width: [20, 30], height: [40, 50], depth: [20, 30]}
        placement: on_surface
        shape: rack
        rooms: [gift shop]
      - type: museum waste bin
        size_cm: {width: [30, 40], height: [60, 75], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: gallery label stand
        size_cm: {width: [10, 15], height: [8, 10], depth: [5, 8]}
        placement: on_surface
        shape: sign
        quantity: [1, 12]
        rooms: [gallery hall]
      - type: gift shop display table
        size_cm: {width: [100, 150], height: [75, 90], depth: [60, 80]}
        placement: floor_middle
        shape: table
        rooms: [gift shop]
      - type: gift shop sign
        size_cm: {width: [60, 100], height: [20, 40], depth: [2, 4]}
        placement: wall
        shape: sign
        rooms: [gift shop]
      - type: wall spotlight
        size_cm: {width: [6, 9], height: [11, 15], depth: [8, 12]}
        placement: wall
        shape: lamp
        quantity: [1, 4]
        rooms: [museum]
      - type: track light
        size_cm: {width: [90, 110], height: [12, 16], depth: [15, 19]}
        placement: wall
        shape: lamp
        rooms: [museum]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [gallery hall]
      - type: wrapped gift
        size_cm: {width: [20, 26], height: [22, 28], depth: [16, 20]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [gift shop]
      - type: teddy bear
        size_cm: {width: [28, 38], height: [28, 36], depth: [18, 26]}
        placement: "on_surface"
        shape: sphere
        rooms: [gift shop]
  locker room:
    rooms: [locker room, shower room]
    objects:
      - type: locker bank
        size_cm: {width: [90, 180], height: [180, 200], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        quantity: [2, 6]
        holds: [gym duffel bag, sports water bottle, deodorant can, combination padlock]
        rooms: [locker room]
        materials: [powder-coated steel]
      - type: changing bench
        size_cm: {width: [120, 240], height: [45, 48], depth: [30, 40]}
        placement: floor_middle
        shape: bench
        quantity: [1, 4]
        holds: [folded gym towel, gym duffel bag, sports water bottle, combination padlock, sneakers pair]
        rooms: [locker room]
        materials: [oak, powder-coated steel]
      - type: towel bin
        size_cm: {width: [50, 60], height: [80, 90], depth: [40, 50]}
        placement: floor_wall
        shape: bin
        holds: [folded gym towel]
        rooms: [locker room]
        materials: [galvanized steel]
      - type: vanity counter with sinks
        size_cm: {width: [150, 250], height: [85, 92], depth: [55, 60]}
        placement: floor_wall
        shape: counter
        holds: [folded gym towel, deodorant can, hairbrush, body lotion pump, cotton swab jar]
        rooms: [locker room]
        materials: [quartz]
      - type: full-body locker mirror
        size_cm: {width: [50, 70], height: [150, 180], depth: [25, 35]}
        placement: floor_wall
        shape: mirror
        rooms: [locker room]
      - type: wet floor sign
        size_cm: {width: [30, 30], height: [60, 65], depth: [30, 40]}
        placement: floor_middle
        shape: sign
        rooms: [locker room]
      - type: locker room scale
        size_cm: {width: [35, 45], height: [100, 140], depth: [50, 60]}
        placement: floor_corner
        shape: machine
        rooms: [locker room]
      - type: shoe drying rack
        size_cm: {width: [60, 90], height: [60, 90], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        holds: [sneakers pair]
        rooms: [locker room]
      - type: rubber locker room mat
        size_cm: {width: [80, 150], height: [1, 2], depth: [150, 300]}
        placement: floor_middle
        shape: rug
        rooms: [locker room]
        materials: [rubber]
      - type: hair dryer wall unit
        size_cm: {width: [15, 25], height: [25, 35], depth: [10, 15]}
        placement: wall
        shape: machine
        quantity: [1, 3]
        rooms: [locker room]
      - type: locker room vanity mirror
        size_cm: {width: [100, 200], height: [80, 100], depth: [2, 3]}
        placement: wall
        shape: mirror
        relation: {kind: aligned, of: vanity counter with sinks}
        rooms: [locker room]
      - type: motivational team banner
        size_cm: {width: [100, 200], height: [50, 80], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [locker room]
      - type: towel hook row
        size_cm: {width: [60, 120], height: [10, 15], depth: [8, 10]}
        placement: wall
        shape: rack
        quantity: [1, 3]
        rooms: [locker room]
      - type: folded gym towel
        size_cm: {width: [30, 35], height: [5, 8], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [locker room]
      - type: gym duffel bag
        size_cm: {width: [50, 60], height: [28, 32], depth: [28, 32]}
        placement: on_surface
        shape: bag
        quantity: [1, 8]
        rooms: [locker room]
      - type: sports water bottle
        size_cm: {width: [7, 8], height: [22, 26], depth: [7, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [locker room]
      - type: deodorant can
        size_cm: {width: [5, 6], height: [15, 18], depth: [5, 6]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [locker room]
      - type: hairbrush
        size_cm: {width: [6, 8], height: [4, 5], depth: [22, 25]}
        placement: on_surface
        shape: box
        rooms: [locker room]
      - type: body lotion pump
        size_cm: {width: [7, 9], height: [18, 22], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        rooms: [locker room]
      - type: combination padlock
        size_cm: {width: [4, 5], height: [7, 8], depth: [2, 3]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [locker room]
      - type: cotton swab jar
        size_cm: {width: [8, 10], height: [12, 14], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [locker room]
      - type: sneakers pair
        size_cm: {width: [28, 32], height: [11, 13], depth: [20, 22]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [locker room]
      - type: shower partition stall
        size_cm: {width: [90, 100], height: [190, 210], depth: [90, 110]}
        placement: floor_wall
        shape: box
        quantity: [2, 6]
        rooms: [shower room]
        materials: [laminate]
      - type: shower caddy
        size_cm: {width: [25, 30], height: [30, 40], depth: [12, 15]}
        placement: wall
        shape: rack
        quantity: [1, 3]
        holds: [body wash bottle]
        rooms: [shower room]
      - type: body wash bottle
        size_cm: {width: [7, 8], height: [20, 24], depth: [5, 6]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [shower room]
      - type: locker room trash can
        size_cm: {width: [40, 50], height: [70, 85], depth: [40, 50]}
        placement: floor_corner
        shape: bin
      - type: shower room bench
        size_cm: {width: [90, 120], height: [45, 45], depth: [35, 40]}
        placement: floor_wall
        shape: bench
        rooms: [shower room]
      - type: shower room drain mat
        size_cm: {width: [60, 90], height: [1, 2], depth: [60, 90]}
        placement: floor_middle
        shape: rug
        rooms: [shower room]
        materials: [rubber]
      - type: urinal
        size_cm: {width: [32, 38], height: [60, 90], depth: [26, 32]}
        placement: wall
        shape: bin
        quantity: [1, 3]
        rooms: [locker room]
      - type: towel rack
        size_cm: {width: [50, 65], height: [38, 50], depth: [7, 18]}
        placement: wall
        shape: rack
        rooms: [locker room]
      - type: shower head
        size_cm: {width: [20, 28], height: [85, 110], depth: [20, 30]}
        placement: wall
        shape: lamp
        rooms: [shower room]
  town hall:
    rooms: [town hall, council chamber, "clerk's office"]
    objects:
      - type: public service counter
        size_cm: {width: [200, 400], height: [105, 115], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [public information pamphlet, counter service bell, permit application tray, counter computer terminal]
        rooms: [town hall]
        materials: [oak, granite]
      - type: citizen queue bench
        size_cm: {width: [150, 200], height: [45, 48], depth: [45, 55]}
        placement: floor_middle
        shape: bench
        quantity: [1, 4]
        rooms: [town hall]
        materials: [oak]
      - type: ticket dispenser kiosk
        size_cm: {width: [35, 45], height: [120, 140], depth: [30, 40]}
        placement: floor_middle
        shape: machine
        rooms: [town hall]
      - type: flag stand
        size_cm: {width: [40, 50], height: [220, 250], depth: [40, 50]}
        placement: floor_corner
        shape: lamp
        quantity: [1, 2]
        rooms: [town hall]
        materials: [brass]
      - type: display case of civic history
        size_cm: {width: [100, 150], height: [150, 190], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [civic award trophy, historic document folio]
        rooms: [town hall]
      - type: community notice board
        size_cm: {width: [100, 180], height: [80, 120], depth: [3, 5]}
        placement: wall
        shape: frame
        rooms: [town hall]
      - type: framed mayor portrait
        size_cm: {width: [50, 70], height: [70, 90], depth: [4, 6]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [town hall]
      - type: town seal plaque
        size_cm: {width: [60, 90], height: [60, 90], depth: [3, 6]}
        placement: wall
        shape: sign
        rooms: [town hall]
      - type: wall-mounted directory sign
        size_cm: {width: [60, 100], height: [80, 120], depth: [2, 4]}
        placement: wall
        shape: sign
        rooms: [town hall]
      - type: brochure display stand
        size_cm: {width: [30, 45], height: [120, 150], depth: [30, 40]}
        placement: floor_middle
        shape: rack
        quantity: [1, 2]
        holds: [public information pamphlet]
        rooms: [town hall]
      - type: historic town model
        size_cm: {width: [80, 120], height: [25, 40], depth: [60, 90]}
        placement: on_surface
        shape: box
        rooms: [town hall]
      - type: model display table
        size_cm: {width: [120, 180], height: [80, 90], depth: [90, 120]}
        placement: floor_middle
        shape: table
        holds: [historic town model]
        rooms: [town hall]
      - type: potted palm tree
        size_cm: {width: [50, 70], height: [150, 200], depth: [50, 70]}
        placement: floor_corner
        shape: plant
        quantity: [1, 2]
        rooms: [town hall]
      - type: public information pamphlet
        size_cm: {width: [10, 21], height: [1, 2], depth: [21, 30]}
        placement: on_surface
        shape: book
        quantity: [2, 20]
        rooms: [town hall]
      - type: counter service bell
        size_cm: {width: [8, 10], height: [6, 8], depth: [8, 10]}
        placement: on_surface
        shape: sphere
        rooms: [town hall]
      - type: permit application tray
        size_cm: {width: [25, 35], height: [8, 12], depth: [32, 36]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [town hall]
      - type: counter computer terminal
        size_cm: {width: [50, 60], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: screen
        quantity: [1, 8]
        rooms: [town hall]
      - type: civic award trophy
        size_cm: {width: [15, 25], height: [30, 45], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [town hall]
      - type: historic document folio
        size_cm: {width: [30, 45], height: [3, 5], depth: [40, 50]}
        placement: on_surface
        shape: book
        quantity: [1, 6]
        rooms: [town hall]
      - type: council dais
        size_cm: {width: [300, 500], height: [100, 120], depth: [100, 150]}
        placement: floor_wall
        shape: counter
        holds: [gooseneck microphone, name placard, gavel and block, agenda binder]
        rooms: [council chamber]
        materials: [walnut, oak]
      - type: council member chair
        size_cm: {width: [60, 70], height: [110, 125], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        quantity: [5, 9]
        relation: {kind: in_front_of, of: council dais}
        rooms: [council chamber]
        materials: [leather]
      - type: "speaker's podium"
        size_cm: {width: [60, 70], height: [110, 120], depth: [45, 55]}
        placement: floor_middle
        shape: desk
        holds: [gooseneck microphone, agenda binder]
        relation: {kind: facing, of: council dais}
        rooms: [council chamber]
      - type: public gallery seating row
        size_cm: {width: [300, 500], height: [80, 90], depth: [50, 60]}
        placement: floor_middle
        shape: bench
        quantity: [2, 6]
        relation: {kind: facing, of: council dais}
        rooms: [council chamber]
      - type: gooseneck microphone
        size_cm: {width: [10, 15], height: [35, 50], depth: [10, 15]}
        placement: on_surface
        shape: lamp
        quantity: [1, 18]
        rooms: [council chamber]
      - type: name placard
        size_cm: {width: [20, 25], height: [8, 10], depth: [5, 8]}
        placement: on_surface
        shape: sign
        quantity: [5, 18]
        rooms: [council chamber]
      - type: gavel and block
        size_cm: {width: [20, 25], height: [6, 10], depth: [10, 15]}
        placement: on_surface
        shape: box
        rooms: [council chamber]
      - type: agenda binder
        size_cm: {width: [25, 30], height: [30, 32], depth: [5, 7]}
        placement: on_surface
        shape: book
        quantity: [1, 18]
        rooms: [council chamber]
      - type: clerk desk
        size_cm: {width: [120, 160], height: [74, 76], depth: [60, 80]}
        placement: floor_wall
        shape: desk
        quantity: [1, 3]
        holds: [rubber stamp rack, cordless phone, retro desktop computer]
        rooms: ["clerk's office"]
      - type: clerk office chair
        size_cm: {width: [55, 65], height: [95, 110], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        quantity: [1, 3]
        relation: {kind: in_front_of, of: clerk desk}
        rooms: ["clerk's office"]
      - type: records cabinet
        size_cm: {width: [40, 50], height: [130, 150], depth: [60, 70]}
        placement: floor_wall
        shape: cabinet
        quantity: [2, 6]
        rooms: ["clerk's office"]
      - type: rubber stamp rack
        size_cm: {width: [15, 20], height: [10, 15], depth: [8, 10]}
        placement: on_surface
        shape: rack
        rooms: ["clerk's office"]
      - type: town hall trash bin
        size_cm: {width: [35, 45], height: [65, 80], depth: [35, 45]}
        placement: floor_corner
        shape: bin
      - type: council chamber flag
        size_cm: {width: [80, 120], height: [60, 90], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [council chamber]
      - type: "clerk's office wall clock"
        size_cm: {width: [30, 35], height: [30, 35], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: ["clerk's office"]
      - type: wall radiator
        size_cm: {width: [45, 65], height: [50, 70], depth: [10, 22]}
        placement: wall
        shape: box
        rooms: [town hall]
      - type: yucca plant
        size_cm: {width: [95, 115], height: [165, 195], depth: [90, 110]}
        placement: "floor_corner"
        shape: plant
        rooms: [town hall]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [clerk's office]
      - type: retro desktop computer
        size_cm: {width: [38, 46], height: [36, 44], depth: [45, 55]}
        placement: "on_surface"
        shape: screen
        rooms: [clerk's office]
      - type: long panel radiator
        size_cm: {width: [190, 240], height: [75, 90], depth: [10, 18]}
        placement: wall
        shape: box
        rooms: [council chamber]
  community center:
    rooms: [community center, multipurpose room, community kitchen]
    objects:
      - type: community front desk
        size_cm: {width: [150, 220], height: [100, 110], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        holds: [event sign-up sheet clipboard, donation jar, coffee urn, community newsletter pile, folded tablecloth stack]
        rooms: [community center]
      - type: folding banquet table
        size_cm: {width: [180, 245], height: [74, 74], depth: [75, 76]}
        placement: floor_middle
        shape: table
        quantity: [2, 8]
        holds: [event sign-up sheet clipboard, card game deck, checkers board, coffee urn, disposable cup sleeve, craft supply caddy, folded tablecloth stack]
        rooms: [community center]
        materials: [plastic]
      - type: stacking chair
        size_cm: {width: [45, 52], height: [80, 85], depth: [50, 55]}
        placement: floor_middle
        shape: chair
        quantity: [8, 30]
        relation: {kind: around, of: folding banquet table}
        rooms: [community center]
        materials: [plastic, powder-coated steel]
      - type: chair storage dolly
        size_cm: {width: [80, 100], height: [100, 130], depth: [50, 60]}
        placement: floor_wall
        shape: rack
        rooms: [community center]
      - type: bulletin board stand
        size_cm: {width: [90, 120], height: [150, 180], depth: [50, 60]}
        placement: floor_middle
        shape: frame
        rooms: [community center]
      - type: donation drop box
        size_cm: {width: [50, 70], height: [90, 110], depth: [50, 70]}
        placement: floor_wall
        shape: bin
        rooms: [community center]
      - type: lost and found bin
        size_cm: {width: [50, 60], height: [60, 70], depth: [40, 50]}
        placement: floor_wall
        shape: bin
        rooms: [community center]
      - type: community lounge couch
        size_cm: {width: [180, 220], height: [80, 90], depth: [80, 90]}
        placement: floor_wall
        shape: sofa
        rooms: [community center]
      - type: lounge coffee table
        size_cm: {width: [90, 120], height: [40, 45], depth: [55, 65]}
        placement: floor_middle
        shape: table
        holds: [card game deck, checkers board, community newsletter pile, chessboard]
        relation: {kind: in_front_of, of: community lounge couch}
        rooms: [community center]
      - type: upright community piano
        size_cm: {width: [140, 150], height: [110, 125], depth: [55, 62]}
        placement: floor_wall
        shape: cabinet
        rooms: [community center]
      - type: activity schedule board
        size_cm: {width: [90, 150], height: [60, 90], depth: [2, 4]}
        placement: wall
        shape: frame
        rooms: [community center]
      - type: community mural panel
        size_cm: {width: [200, 400], height: [150, 200], depth: [2, 4]}
        placement: wall
        shape: frame
        rooms: [community center]
      - type: flyer wall pocket
        size_cm: {width: [25, 30], height: [30, 40], depth: [5, 8]}
        placement: wall
        shape: rack
        quantity: [2, 6]
        rooms: [community center]
      - type: event sign-up sheet clipboard
        size_cm: {width: [23, 25], height: [2, 3], depth: [32, 35]}
        placement: on_surface
        shape: book
        quantity: [1, 6]
        rooms: [community center]
      - type: donation jar
        size_cm: {width: [12, 15], height: [20, 25], depth: [12, 15]}
        placement: on_surface
        shape: bottle
        rooms: [community center]
      - type: card game deck
        size_cm: {width: [6, 7], height: [2, 3], depth: [9, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [community center]
      - type: checkers board
        size_cm: {width: [35, 40], height: [2, 3], depth: [35, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [community center]
      - type: coffee urn
        size_cm: {width: [25, 35], height: [45, 55], depth: [25, 35]}
        placement: on_surface
        shape: cylinder
        rooms: [community center]
      - type: disposable cup sleeve
        size_cm: {width: [8, 9], height: [30, 45], depth: [8, 9]}
        placement: on_surface
        shape: cylinder
        rooms: [community center]
      - type: craft supply caddy
        size_cm: {width: [25, 35], height: [15, 20], depth: [20, 25]}
        placement: on_surface
        shape: basket
        quantity: [1, 8]
        rooms: [community center]
      - type: community newsletter pile
        size_cm: {width: [21, 22], height: [2, 4], depth: [28, 29]}
        placement: on_surface
        shape: book
        rooms: [community center]
      - type: folded tablecloth stack
        size_cm: {width: [30, 40], height: [8, 15], depth: [25, 30]}
        placement: on_surface
        shape: box
        rooms: [community center]
      - type: portable stage riser
        size_cm: {width: [120, 240], height: [20, 60], depth: [120, 240]}
        placement: floor_middle
        shape: box
        quantity: [1, 4]
        holds: [yoga block]
        rooms: [multipurpose room]
      - type: portable pa speaker
        size_cm: {width: [35, 45], height: [60, 70], depth: [30, 40]}
        placement: floor_middle
        shape: box
        quantity: [1, 2]
        relation: {kind: near, of: portable stage riser}
        rooms: [multipurpose room]
      - type: projector screen on tripod
        size_cm: {width: [150, 200], height: [150, 200], depth: [60, 80]}
        placement: floor_middle
        shape: screen
        rooms: [multipurpose room]
      - type: yoga mat stack
        size_cm: {width: [60, 65], height: [30, 60], depth: [60, 65]}
        placement: floor_corner
        shape: box
        rooms: [multipurpose room]
      - type: community kitchen counter
        size_cm: {width: [180, 300], height: [90, 92], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [slow cooker, coffee brewer, paper towel holder, stovetop kettle]
        rooms: [community kitchen]
      - type: commercial refrigerator
        size_cm: {width: [70, 140], height: [200, 210], depth: [75, 85]}
        placement: floor_wall
        shape: cabinet
        rooms: [community kitchen]
      - type: slow cooker
        size_cm: {width: [35, 45], height: [25, 30], depth: [25, 30]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [community kitchen]
      - type: community center recycling station
        size_cm: {width: [90, 120], height: [90, 110], depth: [45, 55]}
        placement: floor_wall
        shape: bin
      - type: multipurpose room wall mirror
        size_cm: {width: [100, 200], height: [150, 200], depth: [2, 3]}
        placement: wall
        shape: mirror
        rooms: [multipurpose room]
      - type: yoga block
        size_cm: {width: [23, 23], height: [8, 10], depth: [15, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [multipurpose room]
      - type: community kitchen sink
        size_cm: {width: [80, 120], height: [90, 95], depth: [55, 65]}
        placement: floor_wall
        shape: cabinet
        rooms: [community kitchen]
      - type: kitchen chore chart
        size_cm: {width: [40, 60], height: [50, 70], depth: [0.5, 1]}
        placement: wall
        shape: frame
        rooms: [community kitchen]
      - type: indoor table tennis table
        size_cm: {width: [265, 280], height: [90, 100], depth: [165, 180]}
        placement: "floor_middle"
        shape: table
        rooms: [community center]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [community center]
      - type: cafe chair
        size_cm: {width: [46, 52], height: [80, 90], depth: [48, 56]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 6]
        rooms: [community center]
      - type: rolling whiteboard
        size_cm: {width: [115, 135], height: [120, 140], depth: [50, 60]}
        placement: "floor_wall"
        shape: screen
        rooms: [multipurpose room]
      - type: coffee brewer
        size_cm: {width: [12, 15], height: [24, 30], depth: [33, 40]}
        placement: "on_surface"
        shape: machine
        rooms: [community kitchen]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [community kitchen]
      - type: stovetop kettle
        size_cm: {width: [16, 20], height: [18, 22], depth: [14, 18]}
        placement: on_surface
        shape: bottle
        rooms: [community kitchen]
  convention center:
    rooms: [convention center, exhibit hall, registration area]
    objects:
      - type: keynote stage
        size_cm: {width: [300, 500], height: [60, 100], depth: [200, 350]}
        placement: floor_middle
        shape: box
        rooms: [convention center]
      - type: lectern
        size_cm: {width: [55, 65], height: [110, 120], depth: [45, 55]}
        placement: floor_middle
        shape: desk
        holds: [wireless microphone, water glass pitcher set, confidence monitor]
        relation: {kind: near, of: keynote stage}
        rooms: [convention center]
      - type: audience chair row
        size_cm: {width: [300, 500], height: [80, 85], depth: [50, 55]}
        placement: floor_middle
        shape: bench
        quantity: [4, 12]
        relation: {kind: facing, of: keynote stage}
        rooms: [convention center]
      - type: led video wall
        size_cm: {width: [250, 450], height: [150, 250], depth: [10, 20]}
        placement: wall
        shape: screen
        rooms: [convention center]
      - type: line array speaker
        size_cm: {width: [40, 60], height: [80, 150], depth: [40, 50]}
        placement: wall
        shape: box
        quantity: [2, 4]
        rooms: [convention center]
      - type: stage light bar
        size_cm: {width: [150, 300], height: [20, 30], depth: [15, 25]}
        placement: wall
        shape: lamp
        rooms: [convention center]
      - type: directional wayfinding sign
        size_cm: {width: [60, 90], height: [150, 200], depth: [40, 50]}
        placement: floor_middle
        shape: sign
        quantity: [2, 6]
        rooms: [convention center]
      - type: cocktail high table
        size_cm: {width: [60, 80], height: [105, 110], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [2, 8]
        holds: [water glass pitcher set, table number stand]
        rooms: [convention center]
        materials: [stainless steel]
      - type: camera riser platform
        size_cm: {width: [200, 300], height: [40, 60], depth: [200, 300]}
        placement: floor_middle
        shape: box
        rooms: [convention center]
      - type: sound mixing desk table
        size_cm: {width: [150, 200], height: [75, 80], depth: [80, 100]}
        placement: floor_middle
        shape: table
        holds: [audio mixing console]
        rooms: [convention center]
      - type: audio mixing console
        size_cm: {width: [80, 120], height: [15, 25], depth: [50, 70]}
        placement: on_surface
        shape: machine
        rooms: [convention center]
      - type: wireless microphone
        size_cm: {width: [5, 6], height: [25, 25], depth: [5, 6]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [convention center]
      - type: water glass pitcher set
        size_cm: {width: [25, 30], height: [25, 30], depth: [15, 20]}
        placement: on_surface
        shape: bottle
        rooms: [convention center]
      - type: confidence monitor
        size_cm: {width: [50, 65], height: [35, 45], depth: [20, 25]}
        placement: on_surface
        shape: screen
        rooms: [convention center]
      - type: table number stand
        size_cm: {width: [8, 12], height: [15, 20], depth: [8, 10]}
        placement: on_surface
        shape: sign
        quantity: [2, 16]
        rooms: [convention center]
      - type: trade show booth backdrop
        size_cm: {width: [300, 300], height: [240, 250], depth: [30, 50]}
        placement: floor_wall
        shape: frame
        quantity: [2, 8]
        rooms: [exhibit hall]
      - type: exhibitor table
        size_cm: {width: [180, 240], height: [74, 76], depth: [60, 75]}
        placement: floor_middle
        shape: table
        quantity: [2, 10]
        holds: [product demo monitor, branded tablecloth box, giveaway tote bag, product brochure stand, business card holder]
        rooms: [exhibit hall]
        materials: [laminate]
      - type: exhibitor folding chair
        size_cm: {width: [44, 48], height: [78, 82], depth: [46, 50]}
        placement: floor_middle
        shape: chair
        quantity: [2, 10]
        relation: {kind: near, of: exhibitor table}
        rooms: [exhibit hall]
      - type: pop-up banner stand
        size_cm: {width: [80, 100], height: [200, 220], depth: [30, 40]}
        placement: floor_middle
        shape: sign
        quantity: [2, 8]
        rooms: [exhibit hall]
      - type: literature rack stand
        size_cm: {width: [30, 40], height: [140, 160], depth: [30, 40]}
        placement: floor_middle
        shape: rack
        quantity: [1, 4]
        rooms: [exhibit hall]
      - type: product demo monitor
        size_cm: {width: [60, 80], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: screen
        quantity: [1, 4]
        rooms: [exhibit hall]
      - type: branded tablecloth box
        size_cm: {width: [35, 45], height: [10, 20], depth: [30, 40]}
        placement: on_surface
        shape: box
        rooms: [exhibit hall]
      - type: giveaway tote bag
        size_cm: {width: [35, 40], height: [5, 10], depth: [35, 40]}
        placement: on_surface
        shape: bag
        quantity: [1, 8]
        rooms: [exhibit hall]
      - type: product brochure stand
        size_cm: {width: [22, 25], height: [30, 35], depth: [15, 20]}
        placement: on_surface
        shape: rack
        quantity: [1, 6]
        rooms: [exhibit hall]
      - type: business card holder
        size_cm: {width: [10, 12], height: [4, 6], depth: [6, 8]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [exhibit hall]
      - type: registration counter
        size_cm: {width: [200, 400], height: [100, 110], depth: [60, 80]}
        placement: floor_wall
        shape: counter
        holds: [badge printing station, lanyard box, smartphone]
        rooms: [registration area]
      - type: badge printing station
        size_cm: {width: [40, 50], height: [20, 30], depth: [40, 50]}
        placement: on_surface
        shape: machine
        quantity: [1, 6]
        rooms: [registration area]
      - type: lanyard box
        size_cm: {width: [30, 40], height: [10, 15], depth: [20, 25]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [registration area]
      - type: check-in kiosk
        size_cm: {width: [40, 50], height: [140, 160], depth: [40, 50]}
        placement: floor_middle
        shape: machine
        quantity: [2, 6]
        rooms: [registration area]
      - type: queue barrier post
        size_cm: {width: [30, 35], height: [95, 100], depth: [30, 35]}
        placement: floor_middle
        shape: cylinder
        quantity: [4, 12]
        rooms: [registration area]
      - type: convention trash and recycling bin
        size_cm: {width: [60, 90], height: [90, 110], depth: [40, 50]}
        placement: floor_corner
        shape: bin
      - type: exhibit hall banner
        size_cm: {width: [150, 300], height: [60, 100], depth: [1, 2]}
        placement: wall
        shape: sign
        quantity: [1, 4]
        rooms: [exhibit hall]
      - type: registration welcome sign
        size_cm: {width: [80, 150], height: [40, 60], depth: [2, 4]}
        placement: wall
        shape: sign
        rooms: [registration area]
      - type: rolling whiteboard
        size_cm: {width: [115, 135], height: [120, 140], depth: [50, 60]}
        placement: "floor_wall"
        shape: screen
        rooms: [convention center]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [convention center]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [exhibit hall]
      - type: track light
        size_cm: {width: [90, 110], height: [12, 16], depth: [15, 19]}
        placement: wall
        shape: lamp
        rooms: [exhibit hall]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [registration area]
  recreation center:
    rooms: [recreation center, fitness area, sports court]
    objects:
      - type: front reception desk
        size_cm: {width: [180, 250], height: [100, 110], depth: [60, 75]}
        placement: floor_wall
        shape: counter
        holds: [member sign-in tablet, membership card rack, ball inflation pump, fresh towel pile]
        rooms: [recreation center]
      - type: foosball table
        size_cm: {width: [120, 145], height: [85, 95], depth: [70, 80]}
        placement: floor_middle
        shape: table
        holds: [foosball ball cup, chessboard]
        rooms: [recreation center]
        materials: [maple]
      - type: air hockey table
        size_cm: {width: [180, 240], height: [78, 82], depth: [90, 120]}
        placement: floor_middle
        shape: table
        holds: [air hockey puck and mallet set]
        rooms: [recreation center]
      - type: table tennis table
        size_cm: {width: [150, 155], height: [76, 76], depth: [270, 275]}
        placement: floor_middle
        shape: table
        holds: [table tennis paddle pair, table tennis bat]
        rooms: [recreation center]
      - type: recreation lounge sofa
        size_cm: {width: [180, 220], height: [80, 90], depth: [80, 90]}
        placement: floor_wall
        shape: sofa
        holds: [fresh towel pile]
        rooms: [recreation center]
      - type: bean bag lounger
        size_cm: {width: [80, 100], height: [70, 80], depth: [80, 100]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        rooms: [recreation center]
      - type: vending machine
        size_cm: {width: [80, 100], height: [180, 190], depth: [70, 85]}
        placement: floor_wall
        shape: machine
        quantity: [1, 2]
        rooms: [recreation center]
      - type: rec room tv
        size_cm: {width: [120, 165], height: [70, 95], depth: [5, 8]}
        placement: wall
        shape: screen
        relation: {kind: facing, of: recreation lounge sofa}
        rooms: [recreation center]
      - type: trophy display cabinet
        size_cm: {width: [100, 150], height: [180, 200], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [sports trophy cup]
        rooms: [recreation center]
      - type: program schedule board
        size_cm: {width: [90, 150], height: [60, 90], depth: [2, 4]}
        placement: wall
        shape: frame
        rooms: [recreation center]
      - type: defibrillator cabinet
        size_cm: {width: [35, 45], height: [40, 50], depth: [15, 20]}
        placement: wall
        shape: cabinet
        rooms: [recreation center]
      - type: water bottle refill station
        size_cm: {width: [40, 50], height: [100, 110], depth: [25, 35]}
        placement: wall
        shape: machine
        rooms: [recreation center]
      - type: foosball ball cup
        size_cm: {width: [8, 10], height: [5, 6], depth: [8, 10]}
        placement: on_surface
        shape: bowl
        rooms: [recreation center]
      - type: air hockey puck and mallet set
        size_cm: {width: [30, 40], height: [6, 8], depth: [10, 15]}
        placement: on_surface
        shape: box
        rooms: [recreation center]
      - type: table tennis paddle pair
        size_cm: {width: [25, 30], height: [3, 5], depth: [16, 18]}
        placement: on_surface
        shape: box
        rooms: [recreation center]
      - type: sports trophy cup
        size_cm: {width: [15, 25], height: [25, 50], depth: [12, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [recreation center]
      - type: member sign-in tablet
        size_cm: {width: [20, 25], height: [25, 30], depth: [15, 20]}
        placement: on_surface
        shape: screen
        rooms: [recreation center]
      - type: membership card rack
        size_cm: {width: [15, 20], height: [10, 15], depth: [10, 12]}
        placement: on_surface
        shape: rack
        rooms: [recreation center]
      - type: ball inflation pump
        size_cm: {width: [15, 20], height: [25, 35], depth: [10, 15]}
        placement: on_surface
        shape: machine
        rooms: [recreation center]
      - type: fresh towel pile
        size_cm: {width: [30, 35], height: [15, 25], depth: [25, 30]}
        placement: on_surface
        shape: box
        rooms: [recreation center]
      - type: elliptical trainer
        size_cm: {width: [60, 75], height: [160, 180], depth: [150, 200]}
        placement: floor_middle
        shape: machine
        quantity: [1, 4]
        rooms: [fitness area]
      - type: rowing machine
        size_cm: {width: [50, 60], height: [50, 90], depth: [230, 250]}
        placement: floor_middle
        shape: machine
        quantity: [1, 2]
        rooms: [fitness area]
      - type: free weight rack
        size_cm: {width: [120, 160], height: [80, 100], depth: [50, 60]}
        placement: floor_wall
        shape: rack
        holds: [rubber hex dumbbell]
        rooms: [fitness area]
      - type: medicine ball rack
        size_cm: {width: [80, 120], height: [100, 120], depth: [40, 50]}
        placement: floor_wall
        shape: rack
        holds: [medicine ball]
        rooms: [fitness area]
      - type: gym floor mat
        size_cm: {width: [100, 200], height: [1, 3], depth: [100, 200]}
        placement: floor_middle
        shape: rug
        rooms: [fitness area]
        materials: [rubber]
      - type: rubber hex dumbbell
        size_cm: {width: [25, 40], height: [10, 15], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [fitness area]
      - type: medicine ball
        size_cm: {width: [25, 35], height: [25, 35], depth: [25, 35]}
        placement: on_surface
        shape: sphere
        quantity: [2, 16]
        rooms: [fitness area]
      - type: basketball hoop stand
        size_cm: {width: [100, 120], height: [240, 300], depth: [150, 200]}
        placement: floor_wall
        shape: box
        rooms: [sports court]
      - type: court bleacher
        size_cm: {width: [300, 500], height: [80, 120], depth: [150, 250]}
        placement: floor_wall
        shape: bench
        rooms: [sports court]
      - type: ball storage cart
        size_cm: {width: [80, 100], height: [90, 100], depth: [50, 60]}
        placement: floor_middle
        shape: basket
        holds: [volleyball]
        rooms: [sports court]
      - type: volleyball
        size_cm: {width: [20, 21], height: [20, 21], depth: [20, 21]}
        placement: on_surface
        shape: sphere
        quantity: [2, 20]
        rooms: [sports court]
      - type: recreation center trash bin
        size_cm: {width: [40, 55], height: [70, 90], depth: [40, 55]}
        placement: floor_corner
        shape: bin
      - type: fitness area mirror wall
        size_cm: {width: [150, 300], height: [180, 200], depth: [1, 2]}
        placement: wall
        shape: mirror
        rooms: [fitness area]
      - type: court scoreboard
        size_cm: {width: [150, 250], height: [80, 120], depth: [10, 15]}
        placement: wall
        shape: screen
        rooms: [sports court]
      - type: full-size pool table
        size_cm: {width: [245, 265], height: [78, 86], depth: [135, 150]}
        placement: "floor_middle"
        shape: table
        rooms: [recreation center]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [recreation center]
      - type: indoor bike
        size_cm: {width: [65, 80], height: [120, 145], depth: [90, 110]}
        placement: "floor_middle"
        shape: machine
        rooms: [fitness area]
      - type: abdominal bench
        size_cm: {width: [60, 74], height: [78, 96], depth: [174, 212]}
        placement: "floor_middle"
        shape: bench
        rooms: [fitness area]
      - type: punching ball
        size_cm: {width: [42, 50], height: [140, 165], depth: [42, 50]}
        placement: "floor_middle"
        shape: cylinder
        rooms: [fitness area]
      - type: wall basketball net
        size_cm: {width: [100, 118], height: [98, 112], depth: [55, 66]}
        placement: wall
        shape: frame
        rooms: [sports court]
      - type: small football goal
        size_cm: {width: [145, 160], height: [112, 128], depth: [82, 95]}
        placement: "floor_wall"
        shape: rack
        rooms: [sports court]
      - type: table tennis bat
        size_cm: {width: [14, 16], height: [1, 2], depth: [23, 27]}
        placement: "on_surface"
        shape: box
        quantity: [1, 2]
        rooms: [recreation center]
