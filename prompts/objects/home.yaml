# Object catalogue for one category of the paper's scene types (validated by schemas/catalogue.py,
# cross-checked by pipeline/scene/catalogue.py).
# Per scene type: `rooms` (the first is the main room, named after the scene type; the others are
# for multi-room houses) and `objects`. Per object: `type` (lower-case base name), `size_cm` in the
# object's own frame (width along its front, height, depth front-to-back; [min, max] cm),
# `placement` (floor_wall | floor_middle | floor_corner | on_surface | wall), `shape` (procedural
# mesh kind), `quantity` [min, max] per room (default [1, 1]), `holds` (on_surface types that may
# stand on it), optional `relation`, `rooms` (empty = any room of the scene type), `materials`
# and `colors` (names from modifiers.yaml).
category: home
scene_types:
  bedroom:
    rooms: [bedroom, ensuite bathroom, walk-in closet]
    objects:
      - type: double bed
        size_cm: {width: [140, 200], height: [90, 130], depth: [200, 220]}
        placement: floor_wall
        shape: bed
        holds: [decorative pillow set, folded duvet, bed pillow, pair of trousers, jacket, dress, skirt]
        rooms: [bedroom]
        materials: [oak, walnut, linen]
      - type: bedside nightstand
        size_cm: {width: [40, 60], height: [50, 65], depth: [35, 45]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [bedside table lamp, alarm clock, bedside book stack, framed photo, water carafe, scented candle jar, watch, smartphone, wristwatch, standing photo frame, speaker dock]
        relation: {kind: beside, of: double bed}
        rooms: [bedroom]
      - type: chest of drawers
        size_cm: {width: [80, 120], height: [80, 110], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [jewelry box, perfume bottle, framed photo, scented candle jar, small succulent planter, small television, sock]
        rooms: [bedroom]
        materials: [oak, pine]
      - type: wardrobe
        size_cm: {width: [100, 200], height: [190, 230], depth: [55, 65]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        rooms: [bedroom]
        materials: [oak, white oak]
      - type: vanity dressing table
        size_cm: {width: [90, 120], height: [75, 78], depth: [40, 50]}
        placement: floor_wall
        shape: desk
        holds: [jewelry box, perfume bottle, makeup organizer]
        rooms: [bedroom]
        materials: [white oak, birch]
      - type: vanity stool
        size_cm: {width: [40, 50], height: [45, 50], depth: [35, 40]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: vanity dressing table}
        rooms: [bedroom]
        materials: [velvet]
      - type: upholstered bench
        size_cm: {width: [100, 150], height: [45, 50], depth: [40, 50]}
        placement: floor_middle
        shape: bench
        holds: [decorative pillow set, folded duvet]
        relation: {kind: in_front_of, of: double bed}
        rooms: [bedroom]
        materials: [velvet, linen]
      - type: reading armchair
        size_cm: {width: [70, 85], height: [85, 100], depth: [75, 85]}
        placement: floor_corner
        shape: chair
        holds: [decorative pillow set]
        rooms: [bedroom]
        materials: [boucle, linen]
      - type: bedroom floor lamp
        size_cm: {width: [30, 45], height: [150, 175], depth: [30, 45]}
        placement: floor_corner
        shape: lamp
        relation: {kind: near, of: reading armchair}
        rooms: [bedroom]
      - type: bedroom area rug
        size_cm: {width: [160, 240], height: [1, 2], depth: [200, 300]}
        placement: floor_middle
        shape: rug
        rooms: [bedroom]
        materials: [wool]
      - type: full-length mirror
        size_cm: {width: [40, 60], height: [150, 180], depth: [25, 35]}
        placement: floor_wall
        shape: mirror
        rooms: [bedroom]
      - type: headboard wall art
        size_cm: {width: [80, 150], height: [50, 90], depth: [3, 5]}
        placement: wall
        shape: frame
        relation: {kind: aligned, of: double bed}
        rooms: [bedroom]
      - type: floating wall shelf
        size_cm: {width: [60, 100], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        quantity: [1, 2]
        holds: [alarm clock, bedside book stack, framed photo, scented candle jar, small succulent planter]
        rooms: [bedroom]
        materials: [oak]
      - type: wall sconce
        size_cm: {width: [12, 20], height: [20, 30], depth: [12, 20]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [bedroom]
      - type: curtain panel pair
        size_cm: {width: [120, 200], height: [200, 250], depth: [5, 15]}
        placement: wall
        shape: frame
        rooms: [bedroom]
      - type: bedside table lamp
        size_cm: {width: [25, 35], height: [40, 55], depth: [25, 35]}
        placement: on_surface
        shape: lamp
        quantity: [1, 4]
        rooms: [bedroom]
      - type: alarm clock
        size_cm: {width: [10, 15], height: [8, 12], depth: [6, 8]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: decorative pillow set
        size_cm: {width: [40, 50], height: [40, 50], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [bedroom]
      - type: folded duvet
        size_cm: {width: [50, 60], height: [15, 25], depth: [40, 50]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: jewelry box
        size_cm: {width: [20, 30], height: [8, 12], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: perfume bottle
        size_cm: {width: [6, 9], height: [10, 15], depth: [4, 6]}
        placement: on_surface
        shape: bottle
        quantity: [1, 10]
        rooms: [bedroom]
      - type: makeup organizer
        size_cm: {width: [20, 30], height: [15, 25], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: bedside book stack
        size_cm: {width: [18, 25], height: [8, 15], depth: [13, 18]}
        placement: on_surface
        shape: book
        rooms: [bedroom]
      - type: framed photo
        size_cm: {width: [15, 25], height: [20, 30], depth: [2, 3]}
        placement: on_surface
        shape: frame
        quantity: [1, 8]
        rooms: [bedroom]
      - type: water carafe
        size_cm: {width: [8, 10], height: [20, 25], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [bedroom]
      - type: scented candle jar
        size_cm: {width: [8, 10], height: [9, 12], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [bedroom]
      - type: small succulent planter
        size_cm: {width: [8, 12], height: [8, 15], depth: [8, 12]}
        placement: on_surface
        shape: plant
        quantity: [1, 6]
        rooms: [bedroom]
      - type: ensuite vanity unit
        size_cm: {width: [60, 120], height: [80, 90], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [toothbrush holder, hand soap dispenser, hair brush]
        rooms: [ensuite bathroom]
        materials: [oak, quartz]
      - type: walk-in shower enclosure
        size_cm: {width: [90, 120], height: [200, 210], depth: [90, 120]}
        placement: floor_corner
        shape: box
        rooms: [ensuite bathroom]
        materials: [glass]
      - type: ensuite toilet
        size_cm: {width: [36, 40], height: [75, 80], depth: [65, 70]}
        placement: floor_wall
        shape: box
        rooms: [ensuite bathroom]
        materials: [porcelain]
      - type: toothbrush holder
        size_cm: {width: [7, 9], height: [10, 12], depth: [7, 9]}
        placement: on_surface
        shape: cylinder
        rooms: [ensuite bathroom]
      - type: hand soap dispenser
        size_cm: {width: [7, 9], height: [16, 20], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        rooms: [ensuite bathroom]
      - type: closet shoe rack
        size_cm: {width: [60, 90], height: [80, 120], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        rooms: [walk-in closet]
      - type: bedroom wastebasket
        size_cm: {width: [22, 28], height: [25, 32], depth: [22, 28]}
        placement: floor_corner
        shape: bin
      - type: ensuite towel ring
        size_cm: {width: [15, 20], height: [15, 20], depth: [8, 10]}
        placement: wall
        shape: rack
        rooms: [ensuite bathroom]
      - type: walk-in closet hanging rail
        size_cm: {width: [120, 200], height: [180, 210], depth: [55, 60]}
        placement: floor_wall
        shape: rack
        rooms: [walk-in closet]
      - type: closet island dresser
        size_cm: {width: [90, 120], height: [85, 95], depth: [50, 60]}
        placement: floor_middle
        shape: cabinet
        holds: [watch box, hat, folded clothes, sunglasses, skirt, shorts, pair of loafers]
        rooms: [walk-in closet]
      - type: closet pendant mirror
        size_cm: {width: [40, 60], height: [150, 180], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [walk-in closet]
      - type: watch box
        size_cm: {width: [25, 30], height: [8, 10], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [walk-in closet]
      - type: watch
        size_cm: {width: [3.5, 4.5], height: [4, 6], depth: [7, 9]}
        placement: "on_surface"
        shape: box
        rooms: [bedroom]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [bedroom]
      - type: bed pillow
        size_cm: {width: [40, 62], height: [10, 22], depth: [33, 50]}
        placement: "on_surface"
        shape: box
        quantity: [1, 2]
        rooms: [bedroom]
      - type: suitcase
        size_cm: {width: [90, 110], height: [65, 80], depth: [28, 34]}
        placement: "floor_wall"
        shape: box
        rooms: [bedroom]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [bedroom]
      - type: low dresser
        size_cm: {width: [155, 180], height: [60, 72], depth: [45, 55]}
        placement: "floor_wall"
        shape: cabinet
        rooms: [bedroom]
      - type: towel rack
        size_cm: {width: [50, 65], height: [38, 50], depth: [7, 18]}
        placement: wall
        shape: rack
        rooms: [ensuite bathroom]
      - type: toilet paper dispenser
        size_cm: {width: [14, 22], height: [14, 18], depth: [10, 17]}
        placement: wall
        shape: box
        rooms: [ensuite bathroom]
      - type: hair brush
        size_cm: {width: [16, 22], height: [2, 4], depth: [4, 6]}
        placement: "on_surface"
        shape: box
        rooms: [ensuite bathroom]
      - type: bidet
        size_cm: {width: [38, 42], height: [48, 54], depth: [50, 58]}
        placement: "floor_wall"
        shape: bin
        rooms: [ensuite bathroom]
      - type: hat
        size_cm: {width: [32, 40], height: [13, 17], depth: [38, 46]}
        placement: "on_surface"
        shape: bowl
        rooms: [walk-in closet]
      - type: folded clothes
        size_cm: {width: [22, 28], height: [10, 14], depth: [36, 44]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [walk-in closet]
      - type: sunglasses
        size_cm: {width: [13, 17], height: [2.5, 4], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [walk-in closet]
      - type: small television
        size_cm: {width: [70, 95], height: [48, 70], depth: [10, 16]}
        placement: "on_surface"
        shape: screen
        rooms: [bedroom]
      - type: radiator
        size_cm: {width: [50, 220], height: [45, 85], depth: [12, 42]}
        placement: floor_wall
        shape: box
        rooms: [bedroom]
      - type: hanging clothes
        size_cm: {width: [28, 70], height: [100, 160], depth: [48, 66]}
        placement: wall
        shape: rack
        rooms: [walk-in closet]
      - type: skirt
        size_cm: {width: [36, 45], height: [2, 5], depth: [29, 45]}
        placement: on_surface
        shape: box
        rooms: [walk-in closet, bedroom]
      - type: pair of trousers
        size_cm: {width: [37, 45], height: [2, 4], depth: [89, 109]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: shorts
        size_cm: {width: [34, 42], height: [2, 4], depth: [47, 57]}
        placement: on_surface
        shape: box
        rooms: [walk-in closet]
      - type: jacket
        size_cm: {width: [46, 56], height: [2, 5], depth: [66, 80]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: dress
        size_cm: {width: [68, 84], height: [2, 5], depth: [75, 91]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: sock
        size_cm: {width: [20, 24], height: [1, 2], depth: [28, 34]}
        placement: on_surface
        shape: box
        quantity: [1, 2]
        rooms: [bedroom]
      - type: pair of loafers
        size_cm: {width: [20, 24], height: [9, 11], depth: [25, 31]}
        placement: on_surface
        shape: box
        rooms: [walk-in closet]
      - type: wristwatch
        size_cm: {width: [3, 5], height: [1, 2], depth: [21, 26]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: standing photo frame
        size_cm: {width: [12, 16], height: [18, 22], depth: [12, 16]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: speaker dock
        size_cm: {width: [23, 29], height: [12, 16], depth: [14, 18]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
  nursery:
    rooms: [nursery, storage room]
    objects:
      - type: baby crib
        size_cm: {width: [70, 75], height: [90, 100], depth: [130, 140]}
        placement: floor_wall
        shape: bed
        holds: [crib mobile, stuffed bunny]
        rooms: [nursery]
        materials: [birch, white oak]
      - type: changing table
        size_cm: {width: [80, 100], height: [90, 100], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        holds: [baby monitor, diaper caddy, changing pad, baby wipes box]
        rooms: [nursery]
        materials: [white oak]
      - type: nursing glider chair
        size_cm: {width: [65, 75], height: [100, 110], depth: [80, 90]}
        placement: floor_corner
        shape: chair
        rooms: [nursery]
        materials: [linen, boucle]
      - type: nursery ottoman
        size_cm: {width: [45, 55], height: [38, 45], depth: [40, 50]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: nursing glider chair}
        rooms: [nursery]
      - type: nursery dresser
        size_cm: {width: [90, 120], height: [80, 95], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [baby monitor, diaper caddy, stuffed bunny, baby bottle, humidifier, musical snow globe, lullaby music box, teddy bear]
        rooms: [nursery]
        materials: [birch]
      - type: toy storage bench
        size_cm: {width: [80, 120], height: [45, 55], depth: [35, 45]}
        placement: floor_wall
        shape: bench
        rooms: [nursery]
      - type: bassinet
        size_cm: {width: [45, 55], height: [80, 95], depth: [80, 90]}
        placement: floor_middle
        shape: bed
        rooms: [nursery]
        materials: [wicker]
      - type: diaper pail
        size_cm: {width: [25, 30], height: [55, 65], depth: [25, 30]}
        placement: floor_corner
        shape: bin
        rooms: [nursery]
      - type: play mat
        size_cm: {width: [100, 150], height: [1, 5], depth: [100, 150]}
        placement: floor_middle
        shape: rug
        rooms: [nursery]
        materials: [felt]
      - type: nursery bookcase
        size_cm: {width: [60, 80], height: [90, 120], depth: [25, 30]}
        placement: floor_wall
        shape: shelf
        holds: [stuffed bunny, picture board book, wooden toy car]
        rooms: [nursery]
      - type: baby swing
        size_cm: {width: [60, 75], height: [65, 80], depth: [75, 90]}
        placement: floor_middle
        shape: chair
        rooms: [nursery]
      - type: nursery rug
        size_cm: {width: [120, 200], height: [1, 2], depth: [160, 250]}
        placement: floor_middle
        shape: rug
        rooms: [nursery]
        materials: [wool]
        colors: [pastel pink, baby blue, mint green]
      - type: crib mobile
        size_cm: {width: [40, 50], height: [50, 60], depth: [40, 50]}
        placement: on_surface
        shape: lamp
        rooms: [nursery]
      - type: nursery wall decal
        size_cm: {width: [60, 120], height: [60, 120], depth: [0.2, 0.5]}
        placement: wall
        shape: sign
        rooms: [nursery]
      - type: cloud night light
        size_cm: {width: [15, 25], height: [12, 18], depth: [5, 8]}
        placement: wall
        shape: lamp
        rooms: [nursery]
      - type: nursery wall shelf
        size_cm: {width: [60, 90], height: [15, 20], depth: [15, 20]}
        placement: wall
        shape: shelf
        quantity: [1, 2]
        holds: [baby monitor, stuffed bunny, picture board book, musical snow globe, lullaby music box]
        rooms: [nursery]
      - type: name garland
        size_cm: {width: [60, 120], height: [10, 20], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [nursery]
      - type: baby monitor
        size_cm: {width: [8, 12], height: [12, 18], depth: [6, 9]}
        placement: on_surface
        shape: screen
        rooms: [nursery]
      - type: diaper caddy
        size_cm: {width: [30, 40], height: [15, 20], depth: [20, 25]}
        placement: on_surface
        shape: basket
        rooms: [nursery]
      - type: changing pad
        size_cm: {width: [40, 45], height: [10, 12], depth: [75, 80]}
        placement: on_surface
        shape: bed
        rooms: [nursery]
      - type: baby wipes box
        size_cm: {width: [18, 20], height: [7, 9], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 4]
        rooms: [nursery]
      - type: stuffed bunny
        size_cm: {width: [15, 25], height: [25, 35], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [nursery]
      - type: baby bottle
        size_cm: {width: [7, 8], height: [15, 18], depth: [7, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [nursery]
      - type: picture board book
        size_cm: {width: [15, 20], height: [15, 20], depth: [2, 3]}
        placement: on_surface
        shape: book
        quantity: [2, 20]
        rooms: [nursery]
      - type: humidifier
        size_cm: {width: [20, 25], height: [25, 35], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: [nursery]
      - type: musical snow globe
        size_cm: {width: [10, 12], height: [12, 15], depth: [10, 12]}
        placement: on_surface
        shape: sphere
        rooms: [nursery]
      - type: lullaby music box
        size_cm: {width: [10, 15], height: [8, 10], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [nursery]
      - type: stroller
        size_cm: {width: [55, 65], height: [100, 110], depth: [80, 95]}
        placement: floor_middle
        shape: basket
        rooms: [storage room]
      - type: baby gear storage shelf
        size_cm: {width: [80, 120], height: [150, 180], depth: [35, 45]}
        placement: floor_wall
        shape: shelf
        holds: [baby blanket bin]
        rooms: [storage room]
      - type: car seat
        size_cm: {width: [45, 50], height: [55, 65], depth: [65, 75]}
        placement: floor_middle
        shape: chair
        rooms: [storage room]
      - type: baby blanket bin
        size_cm: {width: [30, 35], height: [20, 25], depth: [30, 35]}
        placement: on_surface
        shape: basket
        rooms: [storage room]
      - type: nursery laundry hamper
        size_cm: {width: [40, 50], height: [55, 65], depth: [35, 45]}
        placement: floor_corner
        shape: basket
        materials: [wicker]
      - type: storage room diaper shelf sign
        size_cm: {width: [20, 30], height: [10, 15], depth: [0.5, 0.5]}
        placement: wall
        shape: sign
        rooms: [storage room]
      - type: teddy bear
        size_cm: {width: [28, 38], height: [28, 36], depth: [18, 26]}
        placement: "on_surface"
        shape: sphere
        rooms: [nursery]
      - type: baby bed
        size_cm: {width: [55, 65], height: [70, 82], depth: [75, 90]}
        placement: "floor_wall"
        shape: bed
        rooms: [nursery]
      - type: potty
        size_cm: {width: [27, 33], height: [16, 20], depth: [27, 33]}
        placement: "floor_corner"
        shape: bowl
        rooms: [nursery]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [nursery]
      - type: wooden toy car
        size_cm: {width: [11, 15], height: [11, 15], depth: [22, 30]}
        placement: "on_surface"
        shape: box
        rooms: [nursery]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [storage room]
      - type: suitcase
        size_cm: {width: [90, 110], height: [65, 80], depth: [28, 34]}
        placement: "floor_wall"
        shape: box
        rooms: [storage room]
  closet:
    rooms: [closet, dressing area]
    objects:
      - type: closet hanging rod unit
        size_cm: {width: [90, 200], height: [180, 220], depth: [55, 65]}
        placement: floor_wall
        shape: rack
        quantity: [1, 3]
        holds: [fabric storage box]
        rooms: [closet]
        materials: [white oak, chrome]
      - type: closet drawer island
        size_cm: {width: [90, 150], height: [85, 95], depth: [55, 70]}
        placement: floor_middle
        shape: cabinet
        holds: [folded sweater pile, leather handbag, watch winder box, sunglasses tray, jewelry drawer insert, lint brush, wooden hanger set, cedar moth block bag, hat, sunglasses, folded clothes, watch, jacket, pair of trousers]
        rooms: [closet]
        materials: [white oak, marble]
      - type: shoe wall cubbies
        size_cm: {width: [60, 120], height: [150, 210], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [folded sweater pile, shoe pair, fabric storage box, cedar moth block bag, pair of ankle boots, pair of loafers]
        rooms: [closet]
      - type: tie and belt rack
        size_cm: {width: [30, 40], height: [40, 60], depth: [8, 12]}
        placement: wall
        shape: rack
        rooms: [closet]
      - type: handbag display shelf
        size_cm: {width: [60, 100], height: [3, 5], depth: [30, 35]}
        placement: wall
        shape: shelf
        quantity: [1, 2]
        holds: [leather handbag, cap]
        rooms: [closet]
      - type: closet pull-out hamper
        size_cm: {width: [40, 50], height: [60, 70], depth: [35, 45]}
        placement: floor_wall
        shape: bin
        rooms: [closet]
      - type: closet step stool
        size_cm: {width: [35, 45], height: [45, 60], depth: [30, 40]}
        placement: floor_middle
        shape: stool
        rooms: [closet]
      - type: tall mirror cabinet
        size_cm: {width: [40, 60], height: [160, 190], depth: [30, 40]}
        placement: floor_wall
        shape: cabinet
        rooms: [closet]
      - type: hat box tower
        size_cm: {width: [35, 45], height: [60, 90], depth: [35, 45]}
        placement: floor_corner
        shape: box
        rooms: [closet]
      - type: garment steamer
        size_cm: {width: [35, 45], height: [140, 170], depth: [30, 40]}
        placement: floor_corner
        shape: machine
        rooms: [closet]
      - type: closet runner rug
        size_cm: {width: [60, 90], height: [1, 2], depth: [150, 240]}
        placement: floor_middle
        shape: rug
        rooms: [closet]
      - type: closet led strip
        size_cm: {width: [90, 150], height: [2, 3], depth: [2, 3]}
        placement: wall
        shape: lamp
        quantity: [1, 3]
        rooms: [closet]
      - type: suit bag
        size_cm: {width: [60, 65], height: [100, 120], depth: [10, 15]}
        placement: wall
        shape: bag
        quantity: [1, 3]
        rooms: [closet]
      - type: folded sweater pile
        size_cm: {width: [30, 35], height: [15, 30], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [closet]
      - type: shoe pair
        size_cm: {width: [25, 30], height: [10, 15], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [2, 24]
        rooms: [closet]
      - type: leather handbag
        size_cm: {width: [25, 40], height: [20, 30], depth: [12, 18]}
        placement: on_surface
        shape: bag
        quantity: [1, 12]
        rooms: [closet]
      - type: watch winder box
        size_cm: {width: [20, 30], height: [15, 20], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [closet]
      - type: sunglasses tray
        size_cm: {width: [30, 40], height: [4, 6], depth: [20, 25]}
        placement: on_surface
        shape: box
        rooms: [closet]
      - type: jewelry drawer insert
        size_cm: {width: [35, 45], height: [4, 6], depth: [25, 35]}
        placement: on_surface
        shape: box
        rooms: [closet]
      - type: lint brush
        size_cm: {width: [5, 6], height: [20, 25], depth: [4, 5]}
        placement: on_surface
        shape: box
        rooms: [closet]
      - type: fabric storage box
        size_cm: {width: [30, 40], height: [25, 30], depth: [28, 33]}
        placement: on_surface
        shape: box
        quantity: [2, 12]
        rooms: [closet]
      - type: wooden hanger set
        size_cm: {width: [40, 45], height: [20, 25], depth: [5, 10]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [closet]
      - type: cedar moth block bag
        size_cm: {width: [10, 15], height: [5, 8], depth: [5, 8]}
        placement: on_surface
        shape: bag
        quantity: [1, 8]
        rooms: [closet]
      - type: dressing area bench
        size_cm: {width: [80, 120], height: [42, 48], depth: [35, 45]}
        placement: floor_wall
        shape: bench
        holds: [makeup vanity mirror, skirt, wristwatch]
        rooms: [dressing area]
      - type: valet stand
        size_cm: {width: [45, 55], height: [100, 120], depth: [35, 45]}
        placement: floor_middle
        shape: rack
        rooms: [dressing area]
      - type: makeup vanity mirror
        size_cm: {width: [25, 35], height: [35, 45], depth: [15, 20]}
        placement: on_surface
        shape: mirror
        rooms: [dressing area]
      - type: closet wall light
        size_cm: {width: [25, 35], height: [10, 15], depth: [8, 12]}
        placement: wall
        shape: lamp
      - type: dressing area armchair
        size_cm: {width: [60, 75], height: [80, 90], depth: [60, 75]}
        placement: floor_middle
        shape: chair
        rooms: [dressing area]
      - type: dressing area wall mirror
        size_cm: {width: [60, 90], height: [80, 120], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [dressing area]
      - type: hat
        size_cm: {width: [32, 40], height: [13, 17], depth: [38, 46]}
        placement: "on_surface"
        shape: bowl
        rooms: [closet]
      - type: cap
        size_cm: {width: [22, 26], height: [13, 17], depth: [30, 36]}
        placement: "on_surface"
        shape: bowl
        rooms: [closet]
      - type: sunglasses
        size_cm: {width: [13, 17], height: [2.5, 4], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [closet]
      - type: folded clothes
        size_cm: {width: [22, 28], height: [10, 14], depth: [36, 44]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [closet]
      - type: watch
        size_cm: {width: [3.5, 4.5], height: [4, 6], depth: [7, 9]}
        placement: "on_surface"
        shape: box
        rooms: [closet]
      - type: dressing table
        size_cm: {width: [80, 92], height: [125, 145], depth: [42, 50]}
        placement: "floor_wall"
        shape: desk
        rooms: [dressing area]
      - type: suitcase
        size_cm: {width: [90, 110], height: [65, 80], depth: [28, 34]}
        placement: "floor_wall"
        shape: box
        rooms: [closet]
      - type: hanging clothes
        size_cm: {width: [28, 70], height: [100, 160], depth: [48, 66]}
        placement: wall
        shape: rack
        rooms: [closet]
      - type: skirt
        size_cm: {width: [36, 45], height: [2, 5], depth: [29, 45]}
        placement: on_surface
        shape: box
        rooms: [dressing area]
      - type: jacket
        size_cm: {width: [46, 56], height: [2, 5], depth: [66, 80]}
        placement: on_surface
        shape: box
        rooms: [closet]
      - type: pair of ankle boots
        size_cm: {width: [19, 23], height: [16, 20], depth: [24, 30]}
        placement: on_surface
        shape: box
        rooms: [closet]
      - type: pair of loafers
        size_cm: {width: [20, 24], height: [9, 11], depth: [25, 31]}
        placement: on_surface
        shape: box
        rooms: [closet]
      - type: wristwatch
        size_cm: {width: [3, 5], height: [1, 2], depth: [21, 26]}
        placement: on_surface
        shape: box
        rooms: [dressing area]
      - type: pair of trousers
        size_cm: {width: [37, 45], height: [2, 4], depth: [89, 109]}
        placement: on_surface
        shape: box
        rooms: [closet]
  pantry:
    rooms: [pantry, kitchen]
    objects:
      - type: pantry shelving unit
        size_cm: {width: [80, 150], height: [180, 220], depth: [35, 50]}
        placement: floor_wall
        shape: shelf
        quantity: [2, 4]
        holds: [cereal container, canned tomato, flour canister, pasta jar, spice jar, olive oil bottle, honey jar, rice bag, onion basket, preserves mason jar, paper towel multipack, food can, snack bag, milk carton, spice tower]
        rooms: [pantry]
        materials: [pine, white oak]
      - type: pull-out pantry cabinet
        size_cm: {width: [30, 60], height: [180, 210], depth: [55, 60]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [cereal container, canned tomato, pasta jar]
        rooms: [pantry]
      - type: chest deep freezer
        size_cm: {width: [90, 140], height: [85, 90], depth: [60, 75]}
        placement: floor_wall
        shape: cabinet
        holds: [paper towel multipack]
        rooms: [pantry]
      - type: root vegetable bin stand
        size_cm: {width: [40, 60], height: [70, 90], depth: [35, 45]}
        placement: floor_wall
        shape: bin
        holds: [onion basket]
        rooms: [pantry]
        materials: [wicker, pine]
      - type: pantry step ladder
        size_cm: {width: [40, 50], height: [100, 130], depth: [50, 60]}
        placement: floor_corner
        shape: rack
        rooms: [pantry]
      - type: bulk grain barrel
        size_cm: {width: [40, 55], height: [60, 80], depth: [40, 55]}
        placement: floor_corner
        shape: bin
        quantity: [1, 2]
        rooms: [pantry]
        materials: [oak]
      - type: wine rack tower
        size_cm: {width: [40, 60], height: [90, 120], depth: [30, 35]}
        placement: floor_wall
        shape: rack
        rooms: [pantry]
      - type: potato sack
        size_cm: {width: [40, 50], height: [50, 60], depth: [30, 35]}
        placement: floor_middle
        shape: bag
        quantity: [1, 3]
        rooms: [pantry]
        materials: [jute]
      - type: pantry spice rack
        size_cm: {width: [40, 60], height: [40, 60], depth: [8, 12]}
        placement: wall
        shape: rack
        holds: [spice jar]
        rooms: [pantry]
      - type: pantry label board
        size_cm: {width: [40, 60], height: [30, 50], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [pantry]
      - type: apron hook rail
        size_cm: {width: [40, 60], height: [10, 15], depth: [6, 8]}
        placement: wall
        shape: rack
        rooms: [pantry]
      - type: pantry pendant bulb
        size_cm: {width: [12, 20], height: [20, 30], depth: [12, 20]}
        placement: wall
        shape: lamp
        rooms: [pantry]
      - type: cereal container
        size_cm: {width: [10, 12], height: [28, 32], depth: [18, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [pantry]
      - type: canned tomato
        size_cm: {width: [7, 8], height: [11, 12], depth: [7, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [4, 30]
        rooms: [pantry]
      - type: flour canister
        size_cm: {width: [15, 18], height: [20, 25], depth: [15, 18]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 6]
        rooms: [pantry]
      - type: pasta jar
        size_cm: {width: [10, 12], height: [25, 30], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        quantity: [2, 12]
        rooms: [pantry]
      - type: spice jar
        size_cm: {width: [4, 5], height: [9, 11], depth: [4, 5]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [pantry]
      - type: olive oil bottle
        size_cm: {width: [6, 7], height: [28, 32], depth: [6, 7]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [pantry]
      - type: honey jar
        size_cm: {width: [8, 10], height: [12, 14], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [pantry]
      - type: rice bag
        size_cm: {width: [20, 25], height: [30, 35], depth: [10, 12]}
        placement: on_surface
        shape: bag
        quantity: [1, 8]
        rooms: [pantry]
      - type: onion basket
        size_cm: {width: [25, 35], height: [15, 20], depth: [20, 25]}
        placement: on_surface
        shape: basket
        quantity: [1, 4]
        rooms: [pantry]
      - type: preserves mason jar
        size_cm: {width: [8, 9], height: [15, 17], depth: [8, 9]}
        placement: on_surface
        shape: bottle
        quantity: [2, 24]
        rooms: [pantry]
      - type: paper towel multipack
        size_cm: {width: [25, 30], height: [25, 30], depth: [25, 30]}
        placement: on_surface
        shape: box
        rooms: [pantry]
      - type: kitchen counter run
        size_cm: {width: [150, 300], height: [90, 92], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [bread box, paper towel holder, coffee press]
        rooms: [kitchen]
        materials: [quartz, granite]
      - type: kitchen fridge
        size_cm: {width: [70, 90], height: [175, 190], depth: [65, 75]}
        placement: floor_wall
        shape: cabinet
        rooms: [kitchen]
        materials: [stainless steel]
      - type: bread box
        size_cm: {width: [35, 45], height: [18, 25], depth: [20, 28]}
        placement: on_surface
        shape: box
        rooms: [kitchen]
      - type: pantry trash can
        size_cm: {width: [30, 40], height: [60, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
      - type: kitchen wall cabinet
        size_cm: {width: [60, 120], height: [60, 80], depth: [30, 35]}
        placement: wall
        shape: cabinet
        quantity: [1, 3]
        rooms: [kitchen]
      - type: kitchen trash bin
        size_cm: {width: [30, 40], height: [60, 70], depth: [30, 40]}
        placement: floor_corner
        shape: bin
        rooms: [kitchen]
      - type: food can
        size_cm: {width: [10, 13], height: [8, 13], depth: [6, 13]}
        placement: "on_surface"
        shape: cylinder
        quantity: [2, 8]
        rooms: [pantry]
      - type: snack bag
        size_cm: {width: [12, 25], height: [19, 32], depth: [4, 10]}
        placement: "on_surface"
        shape: bag
        quantity: [1, 6]
        rooms: [pantry]
      - type: milk carton
        size_cm: {width: [9, 11], height: [23, 28], depth: [9, 11]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [pantry]
      - type: spice tower
        size_cm: {width: [14, 18], height: [28, 34], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [pantry]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [pantry]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [kitchen]
      - type: coffee press
        size_cm: {width: [14, 18], height: [24, 30], depth: [10, 13]}
        placement: "on_surface"
        shape: bottle
        rooms: [kitchen]
  children room:
    rooms: [children room, playroom]
    objects:
      - type: twin bed
        size_cm: {width: [95, 105], height: [70, 100], depth: [195, 205]}
        placement: floor_wall
        shape: bed
        holds: [plush unicorn, sock]
        rooms: [children room]
        materials: [birch, pine]
      - type: bunk bed
        size_cm: {width: [100, 110], height: [160, 180], depth: [200, 210]}
        placement: floor_wall
        shape: bed
        holds: [plush unicorn]
        rooms: [children room]
        materials: [pine]
      - type: "kids' desk"
        size_cm: {width: [90, 110], height: [60, 70], depth: [50, 60]}
        placement: floor_wall
        shape: desk
        holds: [kids' bedside lamp, piggy bank, crayon box, pencil cup, toy car, toy train, rubik's cube, toy airplane]
        rooms: [children room]
        materials: [birch]
      - type: "kids' desk chair"
        size_cm: {width: [38, 45], height: [60, 80], depth: [40, 45]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: "kids' desk"}
        rooms: [children room]
      - type: "kids' wardrobe"
        size_cm: {width: [80, 110], height: [150, 180], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        rooms: [children room]
      - type: toy chest
        size_cm: {width: [70, 90], height: [45, 55], depth: [40, 45]}
        placement: floor_wall
        shape: box
        holds: [toy dinosaur, soccer ball, teddy bear]
        rooms: [children room]
      - type: cube storage organizer
        size_cm: {width: [70, 110], height: [70, 110], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        holds: [toy dinosaur, toy car, kids' picture book, soccer ball, storage bin basket, wooden toy car]
        rooms: [children room]
        colors: [white, pastel yellow, sky blue]
      - type: "kids' bookshelf"
        size_cm: {width: [60, 90], height: [80, 110], depth: [25, 30]}
        placement: floor_wall
        shape: shelf
        holds: [kids' bedside lamp, piggy bank, toy dinosaur, toy car, kids' picture book, plush unicorn, mini stereo, toy airplane, portable stereo]
        rooms: [children room]
      - type: teepee play tent
        size_cm: {width: [110, 130], height: [150, 170], depth: [110, 130]}
        placement: floor_corner
        shape: box
        rooms: [children room]
        materials: [canvas]
      - type: bean bag seat
        size_cm: {width: [60, 80], height: [50, 70], depth: [60, 80]}
        placement: floor_middle
        shape: chair
        rooms: [children room]
      - type: "kids' rug"
        size_cm: {width: [120, 200], height: [1, 2], depth: [160, 240]}
        placement: floor_middle
        shape: rug
        rooms: [children room]
        colors: [sky blue, lime green]
      - type: world map poster
        size_cm: {width: [60, 90], height: [40, 60], depth: [0.5, 1]}
        placement: wall
        shape: frame
        rooms: [children room]
      - type: height growth chart
        size_cm: {width: [20, 30], height: [120, 150], depth: [0.2, 0.5]}
        placement: wall
        shape: sign
        rooms: [children room]
      - type: star night light
        size_cm: {width: [15, 20], height: [15, 20], depth: [4, 6]}
        placement: wall
        shape: lamp
        rooms: [children room]
      - type: wall-mounted coat hooks
        size_cm: {width: [40, 60], height: [10, 15], depth: [8, 10]}
        placement: wall
        shape: rack
        rooms: [children room]
      - type: "kids' bedside lamp"
        size_cm: {width: [18, 25], height: [25, 35], depth: [18, 25]}
        placement: on_surface
        shape: lamp
        rooms: [children room]
      - type: piggy bank
        size_cm: {width: [12, 18], height: [10, 14], depth: [8, 12]}
        placement: on_surface
        shape: box
        rooms: [children room]
      - type: crayon box
        size_cm: {width: [10, 14], height: [10, 12], depth: [6, 8]}
        placement: on_surface
        shape: box
        rooms: [children room]
      - type: pencil cup
        size_cm: {width: [7, 9], height: [10, 12], depth: [7, 9]}
        placement: on_surface
        shape: cylinder
        rooms: [children room]
      - type: toy dinosaur
        size_cm: {width: [15, 30], height: [12, 25], depth: [8, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 12]
        rooms: [children room]
      - type: toy car
        size_cm: {width: [8, 15], height: [5, 8], depth: [4, 6]}
        placement: on_surface
        shape: box
        quantity: [2, 20]
        rooms: [children room]
      - type: "kids' picture book"
        size_cm: {width: [20, 25], height: [25, 30], depth: [1, 2]}
        placement: on_surface
        shape: book
        quantity: [2, 24]
        rooms: [children room]
      - type: soccer ball
        size_cm: {width: [22, 22], height: [22, 22], depth: [22, 22]}
        placement: on_surface
        shape: sphere
        rooms: [children room]
      - type: plush unicorn
        size_cm: {width: [20, 30], height: [25, 35], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [children room]
      - type: storage bin basket
        size_cm: {width: [25, 30], height: [25, 30], depth: [25, 30]}
        placement: on_surface
        shape: basket
        quantity: [2, 16]
        rooms: [children room]
      - type: play kitchen
        size_cm: {width: [60, 90], height: [80, 100], depth: [30, 40]}
        placement: floor_wall
        shape: cabinet
        holds: [toy pot set, chessboard, wrapped gift]
        rooms: [playroom]
        materials: [birch]
      - type: "kids' art easel"
        size_cm: {width: [50, 65], height: [100, 120], depth: [50, 60]}
        placement: floor_middle
        shape: frame
        rooms: [playroom]
      - type: foam play mat
        size_cm: {width: [120, 200], height: [1, 2], depth: [120, 200]}
        placement: floor_middle
        shape: rug
        rooms: [playroom]
        materials: [rubber]
      - type: toy pot set
        size_cm: {width: [20, 30], height: [10, 15], depth: [15, 20]}
        placement: on_surface
        shape: bowl
        rooms: [playroom]
      - type: "kids' laundry hamper"
        size_cm: {width: [35, 45], height: [50, 60], depth: [35, 45]}
        placement: floor_corner
        shape: basket
      - type: playroom wall chalkboard
        size_cm: {width: [60, 120], height: [60, 90], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [playroom]
      - type: teddy bear
        size_cm: {width: [28, 38], height: [28, 36], depth: [18, 26]}
        placement: "on_surface"
        shape: sphere
        rooms: [children room]
      - type: toy train
        size_cm: {width: [26, 34], height: [8, 10], depth: [10, 14]}
        placement: "on_surface"
        shape: box
        rooms: [children room]
      - type: wooden toy car
        size_cm: {width: [11, 15], height: [11, 15], depth: [22, 30]}
        placement: "on_surface"
        shape: box
        rooms: [children room]
      - type: rubik's cube
        size_cm: {width: [5.5, 6.5], height: [5.5, 6.5], depth: [5.5, 6.5]}
        placement: "on_surface"
        shape: box
        rooms: [children room]
      - type: children's chair
        size_cm: {width: [26, 31], height: [47, 55], depth: [26, 31]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 6]
        rooms: [children room, playroom]
      - type: loft bed
        size_cm: {width: [150, 175], height: [170, 195], depth: [195, 220]}
        placement: "floor_wall"
        shape: bed
        rooms: [children room]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [children room]
      - type: mini stereo
        size_cm: {width: [44, 54], height: [19, 23], depth: [19, 23]}
        placement: "on_surface"
        shape: machine
        rooms: [children room]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [playroom]
      - type: wrapped gift
        size_cm: {width: [20, 26], height: [22, 28], depth: [16, 20]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [playroom]
      - type: toy airplane
        size_cm: {width: [12, 16], height: [5, 8], depth: [10, 14]}
        placement: on_surface
        shape: box
        rooms: [children room]
      - type: sock
        size_cm: {width: [20, 24], height: [1, 2], depth: [28, 34]}
        placement: on_surface
        shape: box
        quantity: [1, 2]
        rooms: [children room]
      - type: portable stereo
        size_cm: {width: [36, 44], height: [11, 13], depth: [9, 11]}
        placement: on_surface
        shape: box
        rooms: [children room]
  lobby:
    rooms: [lobby, mail room]
    objects:
      - type: concierge desk
        size_cm: {width: [180, 300], height: [100, 115], depth: [60, 90]}
        placement: floor_wall
        shape: counter
        holds: [orchid arrangement, concierge desk lamp, service bell, visitor log book, reception telephone, key card holder]
        rooms: [lobby]
        materials: [walnut, marble]
      - type: lobby sofa
        size_cm: {width: [180, 240], height: [75, 90], depth: [80, 95]}
        placement: floor_middle
        shape: sofa
        quantity: [1, 3]
        rooms: [lobby]
        materials: [leather, velvet]
      - type: lobby lounge chair
        size_cm: {width: [70, 85], height: [75, 90], depth: [75, 85]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        relation: {kind: near, of: lobby sofa}
        rooms: [lobby]
      - type: lobby coffee table
        size_cm: {width: [100, 140], height: [35, 45], depth: [60, 80]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [orchid arrangement, glass vase arrangement, design magazine stack]
        relation: {kind: in_front_of, of: lobby sofa}
        rooms: [lobby]
        materials: [marble, brass]
      - type: console table
        size_cm: {width: [120, 180], height: [75, 85], depth: [35, 45]}
        placement: floor_wall
        shape: table
        holds: [orchid arrangement, glass vase arrangement, decorative sculpture, house keys, small christmas tree]
        rooms: [lobby]
        materials: [walnut, brass]
      - type: large potted olive tree
        size_cm: {width: [60, 90], height: [150, 220], depth: [60, 90]}
        placement: floor_corner
        shape: plant
        quantity: [1, 3]
        rooms: [lobby]
      - type: luggage cart
        size_cm: {width: [100, 110], height: [180, 190], depth: [55, 60]}
        placement: floor_middle
        shape: rack
        rooms: [lobby]
        materials: [brass]
      - type: umbrella stand
        size_cm: {width: [25, 35], height: [50, 60], depth: [25, 35]}
        placement: floor_corner
        shape: bin
        rooms: [lobby]
        materials: [brass, ceramic]
      - type: lobby rug
        size_cm: {width: [250, 350], height: [1, 2], depth: [200, 300]}
        placement: floor_middle
        shape: rug
        rooms: [lobby]
        materials: [wool]
      - type: stanchion post
        size_cm: {width: [30, 35], height: [90, 100], depth: [30, 35]}
        placement: floor_middle
        shape: cylinder
        quantity: [2, 6]
        rooms: [lobby]
        materials: [chrome, brass]
      - type: elevator call panel
        size_cm: {width: [15, 25], height: [30, 40], depth: [2, 4]}
        placement: wall
        shape: box
        rooms: [lobby]
      - type: building directory board
        size_cm: {width: [60, 100], height: [80, 120], depth: [3, 5]}
        placement: wall
        shape: sign
        rooms: [lobby]
      - type: large abstract painting
        size_cm: {width: [120, 180], height: [90, 150], depth: [4, 6]}
        placement: wall
        shape: frame
        quantity: [1, 2]
        rooms: [lobby]
      - type: lobby wall sconce
        size_cm: {width: [15, 25], height: [30, 45], depth: [12, 20]}
        placement: wall
        shape: lamp
        quantity: [2, 4]
        rooms: [lobby]
      - type: lobby wall clock
        size_cm: {width: [50, 80], height: [50, 80], depth: [5, 8]}
        placement: wall
        shape: frame
        rooms: [lobby]
      - type: orchid arrangement
        size_cm: {width: [30, 45], height: [50, 70], depth: [20, 30]}
        placement: on_surface
        shape: plant
        rooms: [lobby]
      - type: concierge desk lamp
        size_cm: {width: [25, 35], height: [45, 60], depth: [25, 35]}
        placement: on_surface
        shape: lamp
        rooms: [lobby]
      - type: service bell
        size_cm: {width: [8, 10], height: [6, 8], depth: [8, 10]}
        placement: on_surface
        shape: sphere
        rooms: [lobby]
      - type: visitor log book
        size_cm: {width: [25, 30], height: [2, 4], depth: [35, 40]}
        placement: on_surface
        shape: book
        rooms: [lobby]
      - type: reception telephone
        size_cm: {width: [18, 22], height: [10, 12], depth: [18, 22]}
        placement: on_surface
        shape: machine
        rooms: [lobby]
      - type: glass vase arrangement
        size_cm: {width: [20, 30], height: [40, 60], depth: [20, 30]}
        placement: on_surface
        shape: bottle
        rooms: [lobby]
      - type: design magazine stack
        size_cm: {width: [22, 30], height: [5, 10], depth: [28, 32]}
        placement: on_surface
        shape: book
        rooms: [lobby]
      - type: decorative sculpture
        size_cm: {width: [20, 35], height: [30, 50], depth: [15, 25]}
        placement: on_surface
        shape: box
        rooms: [lobby]
      - type: key card holder
        size_cm: {width: [10, 12], height: [8, 10], depth: [6, 8]}
        placement: on_surface
        shape: box
        rooms: [lobby]
      - type: wall mailbox bank
        size_cm: {width: [100, 200], height: [120, 180], depth: [30, 40]}
        placement: floor_wall
        shape: cabinet
        rooms: [mail room]
      - type: parcel locker
        size_cm: {width: [90, 150], height: [180, 200], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        rooms: [mail room]
      - type: package sorting table
        size_cm: {width: [120, 180], height: [85, 95], depth: [60, 80]}
        placement: floor_middle
        shape: table
        holds: [parcel box]
        rooms: [mail room]
      - type: parcel box
        size_cm: {width: [20, 50], height: [10, 40], depth: [15, 40]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [mail room]
      - type: lobby waste bin
        size_cm: {width: [30, 40], height: [60, 75], depth: [30, 40]}
        placement: floor_corner
        shape: bin
        materials: [brushed steel]
      - type: mail room notice sign
        size_cm: {width: [30, 45], height: [20, 30], depth: [0.5, 1]}
        placement: wall
        shape: sign
        rooms: [mail room]
      - type: aquarium
        size_cm: {width: [58, 72], height: [35, 55], depth: [28, 32]}
        placement: "floor_wall"
        shape: box
        rooms: [lobby]
      - type: yucca plant
        size_cm: {width: [95, 115], height: [165, 195], depth: [90, 110]}
        placement: "floor_corner"
        shape: plant
        rooms: [lobby]
      - type: door intercom
        size_cm: {width: [9, 11], height: [32, 40], depth: [4, 6]}
        placement: wall
        shape: screen
        rooms: [lobby]
      - type: letter box
        size_cm: {width: [28, 34], height: [36, 44], depth: [10, 14]}
        placement: wall
        shape: box
        rooms: [mail room]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [mail room]
      - type: house keys
        size_cm: {width: [10, 14], height: [2, 4], depth: [9, 13]}
        placement: "on_surface"
        shape: box
        rooms: [lobby]
      - type: small christmas tree
        size_cm: {width: [23, 29], height: [34, 42], depth: [23, 29]}
        placement: on_surface
        shape: plant
        rooms: [lobby]
      - type: folded umbrella
        size_cm: {width: [32, 40], height: [72, 88], depth: [32, 40]}
        placement: floor_wall
        shape: lamp
        rooms: [lobby]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [lobby]
      - type: lilies and roses in a vase
        size_cm: {width: [40, 48], height: [47, 57], depth: [34, 42]}
        placement: floor_wall
        shape: plant
        rooms: [lobby]
  dining room:
    rooms: [dining room, kitchen]
    objects:
      - type: dining table
        size_cm: {width: [160, 240], height: [74, 77], depth: [85, 110]}
        placement: floor_middle
        shape: table
        holds: [place setting, wine glass, candelabra, table centerpiece bowl, water pitcher, serving platter, salt and pepper set, pillar candle, fork, spoon, roasted chicken]
        rooms: [dining room]
        materials: [oak, walnut]
      - type: dining chair
        size_cm: {width: [42, 52], height: [80, 100], depth: [45, 55]}
        placement: floor_middle
        shape: chair
        quantity: [4, 10]
        relation: {kind: around, of: dining table}
        rooms: [dining room]
        materials: [oak, linen]
      - type: sideboard buffet
        size_cm: {width: [150, 200], height: [80, 90], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [dinner plate stack, candelabra, table centerpiece bowl, water pitcher, decanter, serving platter, porcelain teapot, cloth napkin pile]
        rooms: [dining room]
        materials: [walnut, teak]
      - type: china cabinet
        size_cm: {width: [90, 120], height: [180, 210], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [dinner plate stack, wine glass, porcelain teapot]
        rooms: [dining room]
        materials: [cherry wood, glass]
      - type: bar cart
        size_cm: {width: [70, 90], height: [80, 90], depth: [40, 50]}
        placement: floor_middle
        shape: table
        holds: [wine glass, decanter, cocktail shaker]
        rooms: [dining room]
        materials: [brass, glass]
      - type: dining armchair
        size_cm: {width: [55, 65], height: [85, 100], depth: [55, 60]}
        placement: floor_middle
        shape: chair
        quantity: [0, 2]
        relation: {kind: around, of: dining table}
        rooms: [dining room]
      - type: dining rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [250, 350]}
        placement: floor_middle
        shape: rug
        rooms: [dining room]
        materials: [wool]
      - type: corner plant stand
        size_cm: {width: [30, 45], height: [80, 110], depth: [30, 45]}
        placement: floor_corner
        shape: shelf
        rooms: [dining room]
      - type: dining room wall sconce
        size_cm: {width: [12, 20], height: [25, 35], depth: [12, 18]}
        placement: wall
        shape: lamp
        quantity: [2, 4]
        rooms: [dining room]
      - type: dining room wall mirror
        size_cm: {width: [70, 120], height: [80, 120], depth: [3, 6]}
        placement: wall
        shape: mirror
        rooms: [dining room]
      - type: still life painting
        size_cm: {width: [60, 100], height: [50, 80], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [1, 2]
        rooms: [dining room]
      - type: plate display rack
        size_cm: {width: [60, 90], height: [50, 80], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [dining room]
      - type: place setting
        size_cm: {width: [27, 60], height: [5, 15], depth: [30, 40]}
        placement: on_surface
        shape: bowl
        quantity: [4, 20]
        rooms: [dining room]
      - type: dinner plate stack
        size_cm: {width: [27, 30], height: [8, 15], depth: [27, 30]}
        placement: on_surface
        shape: bowl
        rooms: [dining room]
      - type: wine glass
        size_cm: {width: [8, 9], height: [20, 23], depth: [8, 9]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [dining room]
      - type: candelabra
        size_cm: {width: [25, 40], height: [30, 50], depth: [10, 15]}
        placement: on_surface
        shape: lamp
        rooms: [dining room]
      - type: table centerpiece bowl
        size_cm: {width: [30, 45], height: [10, 18], depth: [30, 45]}
        placement: on_surface
        shape: bowl
        rooms: [dining room]
      - type: water pitcher
        size_cm: {width: [12, 15], height: [25, 30], depth: [12, 15]}
        placement: on_surface
        shape: bottle
        rooms: [dining room]
      - type: decanter
        size_cm: {width: [10, 12], height: [25, 30], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        rooms: [dining room]
      - type: serving platter
        size_cm: {width: [35, 45], height: [3, 5], depth: [25, 30]}
        placement: on_surface
        shape: bowl
        rooms: [dining room]
      - type: porcelain teapot
        size_cm: {width: [20, 25], height: [15, 20], depth: [12, 15]}
        placement: on_surface
        shape: bottle
        rooms: [dining room]
      - type: cocktail shaker
        size_cm: {width: [8, 10], height: [22, 25], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [dining room]
      - type: salt and pepper set
        size_cm: {width: [10, 12], height: [10, 12], depth: [5, 6]}
        placement: on_surface
        shape: bottle
        rooms: [dining room]
      - type: cloth napkin pile
        size_cm: {width: [20, 25], height: [4, 8], depth: [20, 25]}
        placement: on_surface
        shape: box
        rooms: [dining room]
      - type: kitchen island
        size_cm: {width: [150, 250], height: [90, 92], depth: [80, 100]}
        placement: floor_middle
        shape: counter
        holds: [serving tray, coffee brewer, kitchen knife stand, utensil pot, stovetop kettle]
        rooms: [kitchen]
        materials: [quartz, oak]
      - type: kitchen range oven
        size_cm: {width: [60, 90], height: [90, 95], depth: [60, 65]}
        placement: floor_wall
        shape: machine
        rooms: [kitchen]
        materials: [stainless steel]
      - type: serving tray
        size_cm: {width: [40, 50], height: [3, 5], depth: [30, 35]}
        placement: on_surface
        shape: box
        rooms: [kitchen]
      - type: dining room trash bin
        size_cm: {width: [25, 30], height: [50, 60], depth: [25, 30]}
        placement: floor_corner
        shape: bin
      - type: dining kitchen fridge
        size_cm: {width: [70, 90], height: [175, 190], depth: [65, 75]}
        placement: floor_wall
        shape: cabinet
        rooms: [kitchen]
      - type: kitchen upper cabinet
        size_cm: {width: [60, 120], height: [60, 80], depth: [30, 35]}
        placement: wall
        shape: cabinet
        quantity: [1, 3]
        rooms: [kitchen]
      - type: pillar candle
        size_cm: {width: [11, 14], height: [13, 17], depth: [11, 14]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [dining room]
      - type: fork
        size_cm: {width: [1.5, 3], height: [0.5, 1.5], depth: [13, 19]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [dining room]
      - type: spoon
        size_cm: {width: [2, 4], height: [0.5, 1.5], depth: [15, 20]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [dining room]
      - type: roasted chicken
        size_cm: {width: [28, 32], height: [17, 21], depth: [18, 22]}
        placement: "on_surface"
        shape: bowl
        rooms: [dining room]
      - type: glass door wall cabinet
        size_cm: {width: [30, 65], height: [68, 80], depth: [30, 42]}
        placement: wall
        shape: cabinet
        rooms: [dining room]
      - type: cuckoo clock
        size_cm: {width: [19, 24], height: [62, 78], depth: [16, 20]}
        placement: wall
        shape: frame
        rooms: [dining room]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [dining room]
      - type: coffee brewer
        size_cm: {width: [12, 15], height: [24, 30], depth: [33, 40]}
        placement: "on_surface"
        shape: machine
        rooms: [kitchen]
      - type: kitchen knife stand
        size_cm: {width: [8, 11], height: [20, 25], depth: [24, 30]}
        placement: "on_surface"
        shape: box
        rooms: [kitchen]
      - type: utensil pot
        size_cm: {width: [10, 13], height: [36, 44], depth: [10, 12]}
        placement: "on_surface"
        shape: cylinder
        rooms: [kitchen]
      - type: radiator
        size_cm: {width: [50, 220], height: [45, 85], depth: [12, 42]}
        placement: floor_wall
        shape: box
        rooms: [dining room]
      - type: long panel radiator
        size_cm: {width: [190, 240], height: [75, 90], depth: [10, 18]}
        placement: wall
        shape: box
        rooms: [dining room]
      - type: stovetop kettle
        size_cm: {width: [16, 20], height: [18, 22], depth: [14, 18]}
        placement: on_surface
        shape: bottle
        rooms: [kitchen]
      - type: lilies and roses in a vase
        size_cm: {width: [40, 48], height: [47, 57], depth: [34, 42]}
        placement: floor_wall
        shape: plant
        rooms: [dining room]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [dining room]
  corridor:
    rooms: [corridor, foyer]
    objects:
      - type: hallway console table
        size_cm: {width: [80, 140], height: [75, 85], depth: [25, 40]}
        placement: floor_wall
        shape: table
        holds: [key tray, decorative table lamp, ceramic vase, mail organizer, potted trailing ivy, brass candlestick, house keys]
        rooms: [corridor]
        materials: [oak, walnut]
      - type: hallway runner rug
        size_cm: {width: [70, 100], height: [1, 2], depth: [200, 400]}
        placement: floor_middle
        shape: rug
        rooms: [corridor]
        materials: [wool, jute]
      - type: hallway bench
        size_cm: {width: [90, 120], height: [45, 50], depth: [35, 40]}
        placement: floor_wall
        shape: bench
        holds: [folded scarf]
        rooms: [corridor]
      - type: narrow bookcase
        size_cm: {width: [50, 70], height: [150, 190], depth: [25, 30]}
        placement: floor_wall
        shape: shelf
        holds: [decorative table lamp, ceramic vase, book row, potted trailing ivy]
        rooms: [corridor]
      - type: hallway plant pot
        size_cm: {width: [30, 45], height: [80, 150], depth: [30, 45]}
        placement: floor_corner
        shape: plant
        quantity: [1, 2]
        rooms: [corridor]
      - type: shoe cabinet
        size_cm: {width: [70, 100], height: [80, 110], depth: [25, 35]}
        placement: floor_wall
        shape: cabinet
        holds: [folded scarf]
        rooms: [corridor]
      - type: radiator cover
        size_cm: {width: [80, 120], height: [80, 90], depth: [15, 20]}
        placement: floor_wall
        shape: cabinet
        rooms: [corridor]
      - type: pedestal column
        size_cm: {width: [30, 40], height: [90, 110], depth: [30, 40]}
        placement: floor_corner
        shape: box
        holds: [ceramic vase, marble bust, brass candlestick]
        rooms: [corridor]
      - type: framed family portrait
        size_cm: {width: [30, 50], height: [40, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        quantity: [2, 8]
        rooms: [corridor]
      - type: hallway wall mirror
        size_cm: {width: [50, 80], height: [60, 100], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [corridor]
      - type: hallway sconce
        size_cm: {width: [12, 20], height: [25, 35], depth: [12, 18]}
        placement: wall
        shape: lamp
        quantity: [2, 6]
        rooms: [corridor]
      - type: wall coat rack
        size_cm: {width: [60, 100], height: [15, 25], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [corridor]
      - type: smoke detector
        size_cm: {width: [12, 15], height: [4, 6], depth: [12, 15]}
        placement: wall
        shape: box
        rooms: [corridor]
      - type: thermostat
        size_cm: {width: [10, 12], height: [8, 12], depth: [2, 3]}
        placement: wall
        shape: box
        rooms: [corridor]
      - type: key tray
        size_cm: {width: [15, 25], height: [2, 4], depth: [10, 15]}
        placement: on_surface
        shape: box
        rooms: [corridor]
      - type: decorative table lamp
        size_cm: {width: [22, 28], height: [45, 60], depth: [22, 28]}
        placement: on_surface
        shape: lamp
        rooms: [corridor]
      - type: ceramic vase
        size_cm: {width: [12, 20], height: [20, 35], depth: [12, 20]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [corridor]
      - type: mail organizer
        size_cm: {width: [20, 30], height: [15, 25], depth: [8, 12]}
        placement: on_surface
        shape: rack
        rooms: [corridor]
      - type: marble bust
        size_cm: {width: [20, 30], height: [30, 45], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [corridor]
      - type: book row
        size_cm: {width: [30, 60], height: [20, 25], depth: [15, 20]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [corridor]
      - type: folded scarf
        size_cm: {width: [25, 30], height: [4, 6], depth: [20, 25]}
        placement: on_surface
        shape: box
        rooms: [corridor]
      - type: potted trailing ivy
        size_cm: {width: [12, 18], height: [15, 25], depth: [12, 18]}
        placement: on_surface
        shape: plant
        rooms: [corridor]
      - type: brass candlestick
        size_cm: {width: [6, 8], height: [20, 30], depth: [6, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 4]
        rooms: [corridor]
      - type: entry table
        size_cm: {width: [90, 140], height: [75, 85], depth: [35, 45]}
        placement: floor_wall
        shape: table
        holds: [glass dish, pair of ankle boots]
        rooms: [foyer]
      - type: freestanding coat rack
        size_cm: {width: [40, 55], height: [170, 190], depth: [40, 55]}
        placement: floor_corner
        shape: rack
        rooms: [foyer]
      - type: umbrella holder
        size_cm: {width: [20, 30], height: [50, 60], depth: [20, 30]}
        placement: floor_corner
        shape: bin
        rooms: [foyer]
      - type: entry doormat
        size_cm: {width: [60, 90], height: [1, 2], depth: [40, 60]}
        placement: floor_middle
        shape: rug
        rooms: [foyer]
      - type: glass dish
        size_cm: {width: [15, 25], height: [4, 6], depth: [15, 25]}
        placement: on_surface
        shape: bowl
        rooms: [foyer]
      - type: corridor waste basket
        size_cm: {width: [22, 28], height: [25, 32], depth: [22, 28]}
        placement: floor_corner
        shape: bin
      - type: foyer wall mirror
        size_cm: {width: [50, 80], height: [70, 100], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [foyer]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [corridor]
      - type: house keys
        size_cm: {width: [10, 14], height: [2, 4], depth: [9, 13]}
        placement: "on_surface"
        shape: box
        rooms: [corridor]
      - type: door intercom
        size_cm: {width: [9, 11], height: [32, 40], depth: [4, 6]}
        placement: wall
        shape: screen
        rooms: [corridor]
      - type: spider plant
        size_cm: {width: [55, 66], height: [34, 60], depth: [55, 66]}
        placement: "floor_corner"
        shape: plant
        rooms: [corridor]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [foyer]
      - type: letter box
        size_cm: {width: [28, 34], height: [36, 44], depth: [10, 14]}
        placement: wall
        shape: box
        rooms: [foyer]
      - type: pair of ankle boots
        size_cm: {width: [19, 23], height: [16, 20], depth: [24, 30]}
        placement: on_surface
        shape: box
        rooms: [foyer]
      - type: folded umbrella
        size_cm: {width: [32, 40], height: [72, 88], depth: [32, 40]}
        placement: floor_wall
        shape: lamp
        rooms: [foyer]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [foyer]
  living room:
    rooms: [living room, reading corner]
    objects:
      - type: sectional sofa
        size_cm: {width: [220, 320], height: [80, 95], depth: [150, 280]}
        placement: floor_middle
        shape: sofa
        holds: [throw cushion]
        rooms: [living room]
        materials: [linen, velvet, boucle]
      - type: accent armchair
        size_cm: {width: [70, 90], height: [75, 100], depth: [75, 90]}
        placement: floor_middle
        shape: chair
        quantity: [1, 2]
        holds: [throw cushion]
        relation: {kind: near, of: sectional sofa}
        rooms: [living room]
      - type: coffee table
        size_cm: {width: [90, 140], height: [38, 48], depth: [55, 80]}
        placement: floor_middle
        shape: table
        holds: [remote control, candle tray, art book, tea cup and saucer, chessboard]
        relation: {kind: in_front_of, of: sectional sofa}
        rooms: [living room]
        materials: [oak, marble, glass]
      - type: tv stand
        size_cm: {width: [140, 200], height: [45, 60], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [soundbar, game console box, decorative ceramic vase, speaker pair, dvd player, stereo amplifier]
        rooms: [living room]
        materials: [walnut, oak]
      - type: living room side table
        size_cm: {width: [40, 55], height: [50, 60], depth: [40, 55]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [remote control, side table lamp, tea cup and saucer, potted snake plant, cordless phone]
        relation: {kind: beside, of: sectional sofa}
        rooms: [living room]
      - type: entertainment bookshelf
        size_cm: {width: [80, 120], height: [180, 200], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [art book, decorative ceramic vase, picture frame, potted snake plant, speaker pair, bonsai tree]
        rooms: [living room]
      - type: footstool ottoman
        size_cm: {width: [50, 70], height: [40, 45], depth: [50, 70]}
        placement: floor_middle
        shape: stool
        rooms: [living room]
      - type: living room floor lamp
        size_cm: {width: [35, 50], height: [150, 180], depth: [35, 50]}
        placement: floor_corner
        shape: lamp
        quantity: [1, 2]
        rooms: [living room]
      - type: living room area rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [160, 250]}
        placement: floor_middle
        shape: rug
        rooms: [living room]
        materials: [wool, jute]
      - type: indoor monstera plant
        size_cm: {width: [50, 80], height: [80, 150], depth: [50, 80]}
        placement: floor_corner
        shape: plant
        quantity: [1, 2]
        rooms: [living room]
      - type: fireplace mantel
        size_cm: {width: [120, 180], height: [100, 120], depth: [30, 45]}
        placement: floor_wall
        shape: counter
        holds: [candle tray, decorative ceramic vase, picture frame, small christmas tree]
        rooms: [living room]
      - type: flat screen tv
        size_cm: {width: [110, 165], height: [65, 95], depth: [5, 8]}
        placement: wall
        shape: screen
        relation: {kind: facing, of: sectional sofa}
        rooms: [living room]
      - type: gallery wall frame set
        size_cm: {width: [100, 180], height: [60, 100], depth: [3, 4]}
        placement: wall
        shape: frame
        rooms: [living room]
      - type: living room wall clock
        size_cm: {width: [35, 50], height: [35, 50], depth: [4, 6]}
        placement: wall
        shape: frame
        rooms: [living room]
      - type: floating media shelf
        size_cm: {width: [80, 120], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        holds: [picture frame]
        rooms: [living room]
      - type: soundbar
        size_cm: {width: [80, 100], height: [6, 8], depth: [9, 12]}
        placement: on_surface
        shape: box
        rooms: [living room]
      - type: game console box
        size_cm: {width: [25, 40], height: [6, 10], depth: [25, 30]}
        placement: on_surface
        shape: machine
        rooms: [living room]
      - type: remote control
        size_cm: {width: [4, 5], height: [2, 3], depth: [15, 20]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [living room]
      - type: candle tray
        size_cm: {width: [30, 40], height: [10, 15], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [living room]
      - type: art book
        size_cm: {width: [25, 32], height: [3, 5], depth: [30, 35]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [living room]
      - type: side table lamp
        size_cm: {width: [25, 35], height: [45, 60], depth: [25, 35]}
        placement: on_surface
        shape: lamp
        rooms: [living room]
      - type: decorative ceramic vase
        size_cm: {width: [15, 25], height: [25, 40], depth: [15, 25]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [living room]
      - type: picture frame
        size_cm: {width: [15, 25], height: [20, 30], depth: [2, 3]}
        placement: on_surface
        shape: frame
        quantity: [1, 8]
        rooms: [living room]
      - type: throw cushion
        size_cm: {width: [40, 50], height: [40, 50], depth: [12, 18]}
        placement: on_surface
        shape: box
        quantity: [2, 12]
        rooms: [living room]
      - type: tea cup and saucer
        size_cm: {width: [12, 15], height: [6, 8], depth: [12, 15]}
        placement: on_surface
        shape: bowl
        rooms: [living room]
      - type: potted snake plant
        size_cm: {width: [15, 20], height: [40, 60], depth: [15, 20]}
        placement: on_surface
        shape: plant
        rooms: [living room]
      - type: speaker pair
        size_cm: {width: [15, 20], height: [25, 35], depth: [18, 25]}
        placement: on_surface
        shape: box
        rooms: [living room]
      - type: chaise lounge
        size_cm: {width: [60, 80], height: [80, 90], depth: [150, 170]}
        placement: floor_corner
        shape: sofa
        rooms: [reading corner]
      - type: reading nook shelf
        size_cm: {width: [60, 90], height: [150, 190], depth: [25, 30]}
        placement: floor_wall
        shape: shelf
        holds: [reading lamp, pillar candle, lucky bamboo, standing photo frame]
        rooms: [reading corner]
      - type: reading lamp
        size_cm: {width: [20, 30], height: [40, 55], depth: [20, 30]}
        placement: on_surface
        shape: lamp
        rooms: [reading corner]
      - type: living room wastebasket
        size_cm: {width: [22, 28], height: [25, 32], depth: [22, 28]}
        placement: floor_corner
        shape: bin
      - type: reading corner side table
        size_cm: {width: [40, 50], height: [50, 60], depth: [40, 50]}
        placement: floor_middle
        shape: table
        relation: {kind: beside, of: chaise lounge}
        rooms: [reading corner]
      - type: reading corner wall sconce
        size_cm: {width: [12, 20], height: [25, 35], depth: [12, 18]}
        placement: wall
        shape: lamp
        rooms: [reading corner]
      - type: dvd player
        size_cm: {width: [40, 46], height: [5, 7], depth: [26, 30]}
        placement: "on_surface"
        shape: machine
        rooms: [living room]
      - type: stereo amplifier
        size_cm: {width: [40, 50], height: [15, 19], depth: [35, 43]}
        placement: "on_surface"
        shape: machine
        rooms: [living room]
      - type: cordless phone
        size_cm: {width: [10, 12], height: [15, 19], depth: [14, 18]}
        placement: "on_surface"
        shape: box
        rooms: [living room]
      - type: bonsai tree
        size_cm: {width: [38, 48], height: [38, 48], depth: [32, 40]}
        placement: "on_surface"
        shape: plant
        rooms: [living room]
      - type: christmas tree
        size_cm: {width: [110, 135], height: [180, 210], depth: [110, 135]}
        placement: "floor_corner"
        shape: plant
        rooms: [living room]
      - type: aquarium
        size_cm: {width: [58, 72], height: [35, 55], depth: [28, 32]}
        placement: "floor_wall"
        shape: box
        rooms: [living room]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [living room]
      - type: sofa bed
        size_cm: {width: [130, 155], height: [80, 95], depth: [90, 110]}
        placement: "floor_wall"
        shape: sofa
        rooms: [living room]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [living room]
      - type: armchair with ottoman
        size_cm: {width: [70, 85], height: [90, 110], depth: [140, 165]}
        placement: "floor_corner"
        shape: chair
        rooms: [reading corner]
      - type: tall narrow shelf
        size_cm: {width: [40, 48], height: [170, 195], depth: [35, 42]}
        placement: "floor_wall"
        shape: shelf
        rooms: [reading corner]
      - type: pillar candle
        size_cm: {width: [11, 14], height: [13, 17], depth: [11, 14]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [reading corner]
      - type: lucky bamboo
        size_cm: {width: [12, 16], height: [28, 36], depth: [11, 15]}
        placement: "on_surface"
        shape: plant
        rooms: [reading corner]
      - type: radiator
        size_cm: {width: [50, 220], height: [45, 85], depth: [12, 42]}
        placement: floor_wall
        shape: box
        rooms: [living room]
      - type: long panel radiator
        size_cm: {width: [190, 240], height: [75, 90], depth: [10, 18]}
        placement: wall
        shape: box
        rooms: [living room]
      - type: small christmas tree
        size_cm: {width: [23, 29], height: [34, 42], depth: [23, 29]}
        placement: on_surface
        shape: plant
        rooms: [living room]
      - type: standing photo frame
        size_cm: {width: [12, 16], height: [18, 22], depth: [12, 16]}
        placement: on_surface
        shape: box
        rooms: [reading corner]
      - type: electric guitar on a stand
        size_cm: {width: [32, 38], height: [99, 121], depth: [29, 35]}
        placement: floor_wall
        shape: rack
        rooms: [living room]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [living room]
      - type: lilies in a vase
        size_cm: {width: [31, 37], height: [46, 56], depth: [26, 32]}
        placement: floor_wall
        shape: plant
        rooms: [living room]
  bathroom:
    rooms: [bathroom, powder room]
    objects:
      - type: freestanding bathtub
        size_cm: {width: [150, 180], height: [55, 65], depth: [70, 85]}
        placement: floor_middle
        shape: bed
        rooms: [bathroom]
        materials: [porcelain]
      - type: bathroom vanity
        size_cm: {width: [60, 150], height: [80, 90], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [soap dispenser pump, electric toothbrush, rolled towel stack, bath salt jar, reed diffuser, cotton ball jar, tissue box, potted fern, hair dryer, hair brush, comb]
        rooms: [bathroom]
        materials: [oak, quartz]
      - type: toilet
        size_cm: {width: [36, 40], height: [75, 80], depth: [65, 70]}
        placement: floor_wall
        shape: box
        rooms: [bathroom]
        materials: [porcelain]
      - type: shower stall
        size_cm: {width: [80, 100], height: [200, 210], depth: [80, 100]}
        placement: floor_corner
        shape: box
        rooms: [bathroom]
        materials: [glass, ceramic]
      - type: towel radiator
        size_cm: {width: [43, 60], height: [80, 122], depth: [8, 21]}
        placement: wall
        shape: rack
        rooms: [bathroom]
        materials: [chrome]
      - type: bathroom linen tower
        size_cm: {width: [35, 45], height: [160, 180], depth: [30, 35]}
        placement: floor_wall
        shape: cabinet
        holds: [rolled towel stack, bath salt jar, tissue box, potted fern]
        rooms: [bathroom]
      - type: laundry hamper basket
        size_cm: {width: [35, 45], height: [55, 65], depth: [30, 40]}
        placement: floor_corner
        shape: basket
        rooms: [bathroom]
        materials: [wicker]
      - type: bath mat
        size_cm: {width: [50, 80], height: [1, 2], depth: [42, 90]}
        placement: floor_middle
        shape: rug
        rooms: [bathroom]
        materials: [cotton]
      - type: bathtub caddy stool
        size_cm: {width: [30, 40], height: [45, 50], depth: [30, 40]}
        placement: floor_middle
        shape: stool
        holds: [rolled towel stack, shampoo bottle]
        relation: {kind: beside, of: freestanding bathtub}
        rooms: [bathroom]
        materials: [teak]
      - type: medicine cabinet mirror
        size_cm: {width: [50, 80], height: [60, 80], depth: [12, 15]}
        placement: wall
        shape: mirror
        relation: {kind: aligned, of: bathroom vanity}
        rooms: [bathroom]
      - type: bathroom wall shelf
        size_cm: {width: [40, 60], height: [3, 5], depth: [12, 15]}
        placement: wall
        shape: shelf
        holds: [electric toothbrush, shampoo bottle, bath salt jar, reed diffuser, cotton ball jar, medicine bottle]
        rooms: [bathroom]
      - type: toilet paper holder
        size_cm: {width: [15, 18], height: [8, 10], depth: [10, 12]}
        placement: wall
        shape: box
        relation: {kind: beside, of: toilet}
        rooms: [bathroom]
      - type: robe hook
        size_cm: {width: [5, 8], height: [8, 12], depth: [5, 8]}
        placement: wall
        shape: rack
        quantity: [1, 3]
        rooms: [bathroom]
      - type: bathroom vanity light bar
        size_cm: {width: [50, 80], height: [10, 15], depth: [10, 15]}
        placement: wall
        shape: lamp
        rooms: [bathroom]
      - type: soap dispenser pump
        size_cm: {width: [7, 9], height: [16, 20], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        rooms: [bathroom]
      - type: electric toothbrush
        size_cm: {width: [6, 7], height: [22, 25], depth: [6, 7]}
        placement: on_surface
        shape: bottle
        rooms: [bathroom]
      - type: rolled towel stack
        size_cm: {width: [25, 30], height: [15, 25], depth: [25, 30]}
        placement: on_surface
        shape: box
        rooms: [bathroom]
      - type: shampoo bottle
        size_cm: {width: [6, 8], height: [20, 24], depth: [4, 6]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [bathroom]
      - type: bath salt jar
        size_cm: {width: [10, 12], height: [12, 15], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        rooms: [bathroom]
      - type: reed diffuser
        size_cm: {width: [7, 9], height: [25, 30], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        rooms: [bathroom]
      - type: cotton ball jar
        size_cm: {width: [8, 10], height: [12, 15], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [bathroom]
      - type: tissue box
        size_cm: {width: [22, 24], height: [8, 10], depth: [12, 13]}
        placement: on_surface
        shape: box
        rooms: [bathroom]
      - type: potted fern
        size_cm: {width: [15, 20], height: [20, 30], depth: [15, 20]}
        placement: on_surface
        shape: plant
        rooms: [bathroom]
      - type: hair dryer
        size_cm: {width: [20, 25], height: [20, 25], depth: [8, 10]}
        placement: on_surface
        shape: machine
        rooms: [bathroom]
      - type: pedestal sink
        size_cm: {width: [50, 60], height: [80, 90], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [guest hand towel, lipstick]
        rooms: [powder room]
        materials: [porcelain]
      - type: powder room mirror
        size_cm: {width: [45, 60], height: [60, 80], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [powder room]
      - type: guest hand towel
        size_cm: {width: [25, 30], height: [3, 5], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [powder room]
      - type: bathroom trash can
        size_cm: {width: [20, 25], height: [25, 30], depth: [20, 25]}
        placement: floor_corner
        shape: bin
        materials: [brushed steel]
      - type: powder room toilet
        size_cm: {width: [36, 40], height: [72, 80], depth: [60, 70]}
        placement: floor_wall
        shape: box
        rooms: [powder room]
      - type: powder room towel stand
        size_cm: {width: [30, 40], height: [80, 90], depth: [20, 30]}
        placement: floor_middle
        shape: rack
        rooms: [powder room]
      - type: towel rack
        size_cm: {width: [50, 65], height: [38, 50], depth: [7, 18]}
        placement: wall
        shape: rack
        rooms: [bathroom]
      - type: bidet
        size_cm: {width: [38, 42], height: [48, 54], depth: [50, 58]}
        placement: "floor_wall"
        shape: bin
        rooms: [bathroom]
      - type: hair brush
        size_cm: {width: [16, 22], height: [2, 4], depth: [4, 6]}
        placement: "on_surface"
        shape: box
        rooms: [bathroom]
      - type: comb
        size_cm: {width: [10, 14], height: [0.3, 1], depth: [3, 5]}
        placement: "on_surface"
        shape: box
        rooms: [bathroom]
      - type: medicine bottle
        size_cm: {width: [4, 7], height: [9, 15], depth: [4, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 3]
        rooms: [bathroom]
      - type: toilet paper dispenser
        size_cm: {width: [14, 22], height: [14, 18], depth: [10, 17]}
        placement: wall
        shape: box
        rooms: [powder room]
      - type: lipstick
        size_cm: {width: [1.5, 2.5], height: [8, 11], depth: [1.5, 2.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [powder room]
      - type: built-in bath
        size_cm: {width: [160, 190], height: [60, 80], depth: [68, 82]}
        placement: floor_wall
        shape: bed
        rooms: [bathroom]
        materials: [porcelain]
      - type: corner bathtub
        size_cm: {width: [145, 175], height: [70, 90], depth: [145, 175]}
        placement: floor_corner
        shape: bed
        rooms: [bathroom]
        materials: [porcelain]
      - type: wall-hung washbasin
        size_cm: {width: [55, 80], height: [40, 55], depth: [35, 65]}
        placement: wall
        shape: bowl
        rooms: [bathroom]
      - type: vanity unit with mirror
        size_cm: {width: [100, 195], height: [195, 225], depth: [35, 70]}
        placement: floor_wall
        shape: cabinet
        rooms: [bathroom]
  kitchen:
    rooms: [kitchen, pantry, breakfast nook]
    objects:
      - type: base cabinet counter
        size_cm: {width: [150, 350], height: [90, 92], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [microwave oven, drip coffee maker, electric kettle, toaster, knife block, fruit bowl, dish drying rack, utensil crock, spice carousel, cookbook, herb pot, kitchen knife, coffee press, countertop oven, citrus juicer, cooking utensil, gas hob, rice cooker]
        rooms: [kitchen]
        materials: [quartz, granite, oak]
      - type: kitchen island with stools
        size_cm: {width: [150, 250], height: [90, 92], depth: [80, 100]}
        placement: floor_middle
        shape: counter
        holds: [electric kettle, knife block, fruit bowl]
        rooms: [kitchen]
        materials: [marble, oak]
      - type: counter bar stool
        size_cm: {width: [40, 45], height: [65, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [2, 4]
        relation: {kind: around, of: kitchen island with stools}
        rooms: [kitchen]
      - type: refrigerator
        size_cm: {width: [70, 90], height: [175, 190], depth: [65, 75]}
        placement: floor_wall
        shape: cabinet
        rooms: [kitchen]
        materials: [stainless steel]
      - type: kitchen sink cabinet
        size_cm: {width: [80, 120], height: [90, 92], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [dish drying rack, dish soap bottle, herb pot, paper towel holder]
        rooms: [kitchen]
      - type: range cooker
        size_cm: {width: [60, 100], height: [90, 95], depth: [60, 65]}
        placement: floor_wall
        shape: machine
        holds: [cooking pot, frying pan, utensil crock, moka pot, large pan, cooking utensil, stovetop kettle]
        rooms: [kitchen]
        materials: [stainless steel]
      - type: dishwasher
        size_cm: {width: [60, 60], height: [82, 87], depth: [57, 60]}
        placement: floor_wall
        shape: machine
        rooms: [kitchen]
        materials: [stainless steel]
      - type: tall pantry cabinet
        size_cm: {width: [60, 80], height: [200, 220], depth: [55, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [kitchen]
      - type: kitchen trash pull-out
        size_cm: {width: [35, 45], height: [60, 75], depth: [45, 55]}
        placement: floor_wall
        shape: bin
        rooms: [kitchen]
      - type: wall cabinet
        size_cm: {width: [60, 120], height: [60, 80], depth: [30, 35]}
        placement: wall
        shape: cabinet
        quantity: [1, 4]
        rooms: [kitchen]
      - type: range hood
        size_cm: {width: [60, 90], height: [12, 70], depth: [45, 55]}
        placement: wall
        shape: machine
        relation: {kind: aligned, of: range cooker}
        rooms: [kitchen]
      - type: magnetic knife strip
        size_cm: {width: [40, 60], height: [5, 6], depth: [3, 4]}
        placement: wall
        shape: rack
        rooms: [kitchen]
      - type: under-cabinet light bar
        size_cm: {width: [50, 90], height: [3, 5], depth: [5, 8]}
        placement: wall
        shape: lamp
        quantity: [1, 3]
        rooms: [kitchen]
      - type: kitchen wall shelf
        size_cm: {width: [60, 100], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        holds: [spice carousel, cookbook, herb pot]
        rooms: [kitchen]
      - type: microwave oven
        size_cm: {width: [45, 55], height: [26, 32], depth: [35, 50]}
        placement: on_surface
        shape: machine
        rooms: [kitchen]
      - type: drip coffee maker
        size_cm: {width: [20, 25], height: [30, 38], depth: [20, 25]}
        placement: on_surface
        shape: machine
        rooms: [kitchen]
      - type: electric kettle
        size_cm: {width: [18, 22], height: [22, 26], depth: [15, 18]}
        placement: on_surface
        shape: bottle
        rooms: [kitchen]
      - type: toaster
        size_cm: {width: [25, 30], height: [18, 22], depth: [15, 18]}
        placement: on_surface
        shape: machine
        rooms: [kitchen]
      - type: knife block
        size_cm: {width: [10, 15], height: [20, 25], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [kitchen]
      - type: fruit bowl
        size_cm: {width: [25, 35], height: [10, 15], depth: [25, 35]}
        placement: on_surface
        shape: bowl
        rooms: [kitchen]
      - type: dish drying rack
        size_cm: {width: [40, 50], height: [15, 25], depth: [30, 35]}
        placement: on_surface
        shape: rack
        rooms: [kitchen]
      - type: cooking pot
        size_cm: {width: [25, 30], height: [15, 20], depth: [25, 30]}
        placement: on_surface
        shape: bowl
        rooms: [kitchen]
      - type: frying pan
        size_cm: {width: [28, 30], height: [5, 6], depth: [45, 50]}
        placement: on_surface
        shape: bowl
        rooms: [kitchen]
      - type: utensil crock
        size_cm: {width: [12, 14], height: [18, 22], depth: [12, 14]}
        placement: on_surface
        shape: cylinder
        rooms: [kitchen]
      - type: spice carousel
        size_cm: {width: [18, 22], height: [25, 30], depth: [18, 22]}
        placement: on_surface
        shape: rack
        rooms: [kitchen]
      - type: cookbook
        size_cm: {width: [20, 25], height: [26, 30], depth: [3, 4]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [kitchen]
      - type: dish soap bottle
        size_cm: {width: [6, 8], height: [20, 24], depth: [4, 6]}
        placement: on_surface
        shape: bottle
        rooms: [kitchen]
      - type: herb pot
        size_cm: {width: [12, 15], height: [20, 30], depth: [12, 15]}
        placement: on_surface
        shape: plant
        quantity: [1, 6]
        rooms: [kitchen]
      - type: pantry storage shelf
        size_cm: {width: [80, 120], height: [180, 210], depth: [35, 45]}
        placement: floor_wall
        shape: shelf
        holds: [canned goods row, food can, snack bag]
        rooms: [pantry]
      - type: canned goods row
        size_cm: {width: [30, 40], height: [11, 12], depth: [8, 10]}
        placement: on_surface
        shape: box
        quantity: [2, 12]
        rooms: [pantry]
      - type: breakfast table
        size_cm: {width: [80, 110], height: [74, 76], depth: [80, 110]}
        placement: floor_middle
        shape: table
        holds: [cereal bowl, milk carton, apples, butter]
        rooms: [breakfast nook]
        materials: [oak, pine]
      - type: breakfast chair
        size_cm: {width: [40, 48], height: [80, 90], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [2, 4]
        relation: {kind: around, of: breakfast table}
        rooms: [breakfast nook]
      - type: cereal bowl
        size_cm: {width: [14, 16], height: [6, 8], depth: [14, 16]}
        placement: on_surface
        shape: bowl
        quantity: [1, 8]
        rooms: [breakfast nook]
      - type: kitchen mat
        size_cm: {width: [50, 60], height: [1, 2], depth: [80, 150]}
        placement: floor_middle
        shape: rug
      - type: pantry step stool
        size_cm: {width: [35, 45], height: [45, 60], depth: [30, 40]}
        placement: floor_middle
        shape: stool
        rooms: [pantry]
      - type: pantry storage bin
        size_cm: {width: [40, 50], height: [50, 60], depth: [35, 45]}
        placement: floor_wall
        shape: bin
        rooms: [pantry]
      - type: pantry wall hooks
        size_cm: {width: [40, 60], height: [10, 15], depth: [6, 8]}
        placement: wall
        shape: rack
        rooms: [pantry]
      - type: breakfast nook bench
        size_cm: {width: [100, 150], height: [45, 48], depth: [40, 45]}
        placement: floor_wall
        shape: bench
        relation: {kind: beside, of: breakfast table}
        rooms: [breakfast nook]
      - type: breakfast nook pendant
        size_cm: {width: [25, 35], height: [30, 45], depth: [25, 35]}
        placement: wall
        shape: lamp
        rooms: [breakfast nook]
      - type: kitchen knife
        size_cm: {width: [3, 5], height: [1.5, 2.5], depth: [22, 30]}
        placement: "on_surface"
        shape: box
        rooms: [kitchen]
      - type: coffee press
        size_cm: {width: [14, 18], height: [24, 30], depth: [10, 13]}
        placement: "on_surface"
        shape: bottle
        rooms: [kitchen]
      - type: moka pot
        size_cm: {width: [16, 20], height: [13, 17], depth: [8, 10]}
        placement: "on_surface"
        shape: bottle
        rooms: [kitchen]
      - type: large pan
        size_cm: {width: [30, 36], height: [25, 31], depth: [24, 30]}
        placement: "on_surface"
        shape: bowl
        rooms: [kitchen]
      - type: paper towel holder
        size_cm: {width: [14, 18], height: [26, 32], depth: [14, 18]}
        placement: "on_surface"
        shape: cylinder
        rooms: [kitchen]
      - type: countertop oven
        size_cm: {width: [50, 60], height: [32, 40], depth: [44, 50]}
        placement: "on_surface"
        shape: machine
        rooms: [kitchen]
      - type: glass door wall cabinet
        size_cm: {width: [30, 65], height: [68, 80], depth: [30, 42]}
        placement: wall
        shape: cabinet
        rooms: [kitchen]
      - type: food can
        size_cm: {width: [10, 13], height: [8, 13], depth: [6, 13]}
        placement: "on_surface"
        shape: cylinder
        quantity: [2, 8]
        rooms: [pantry]
      - type: snack bag
        size_cm: {width: [12, 25], height: [19, 32], depth: [4, 10]}
        placement: "on_surface"
        shape: bag
        quantity: [1, 6]
        rooms: [pantry]
      - type: milk carton
        size_cm: {width: [9, 11], height: [23, 28], depth: [9, 11]}
        placement: "on_surface"
        shape: box
        quantity: [1, 4]
        rooms: [breakfast nook]
      - type: apples
        size_cm: {width: [22, 28], height: [14, 18], depth: [22, 28]}
        placement: "on_surface"
        shape: bowl
        rooms: [breakfast nook]
      - type: butter
        size_cm: {width: [14, 18], height: [2, 4], depth: [7, 9]}
        placement: "on_surface"
        shape: box
        rooms: [breakfast nook]
      - type: corner base cabinet
        size_cm: {width: [75, 90], height: [80, 95], depth: [75, 90]}
        placement: floor_corner
        shape: cabinet
        rooms: [kitchen]
      - type: citrus juicer
        size_cm: {width: [13, 18], height: [7, 10], depth: [10, 14]}
        placement: on_surface
        shape: bowl
        rooms: [kitchen]
      - type: cooking utensil
        size_cm: {width: [5, 12], height: [2, 6], depth: [30, 52]}
        placement: on_surface
        shape: box
        rooms: [kitchen]
      - type: gas hob
        size_cm: {width: [30, 62], height: [4, 7], depth: [45, 62]}
        placement: on_surface
        shape: box
        rooms: [kitchen]
      - type: rice cooker
        size_cm: {width: [25, 31], height: [24, 30], depth: [32, 44]}
        placement: on_surface
        shape: cylinder
        rooms: [kitchen]
      - type: wicker basket with handle
        size_cm: {width: [53, 65], height: [55, 67], depth: [45, 55]}
        placement: floor_wall
        shape: basket
        rooms: [pantry]
      - type: stovetop kettle
        size_cm: {width: [16, 20], height: [18, 22], depth: [14, 18]}
        placement: on_surface
        shape: bottle
        rooms: [kitchen]
  wine cellar:
    rooms: [wine cellar, tasting room]
    objects:
      - type: wine rack wall
        size_cm: {width: [100, 250], height: [180, 220], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        quantity: [2, 6]
        holds: [wine bottle, magnum bottle, wooden wine box]
        rooms: [wine cellar]
        materials: [cedar, mahogany, wrought iron]
      - type: diamond bin wine rack
        size_cm: {width: [80, 120], height: [90, 120], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        quantity: [1, 2]
        holds: [wine bottle]
        rooms: [wine cellar]
        materials: [mahogany]
      - type: wine barrel
        size_cm: {width: [55, 70], height: [85, 95], depth: [55, 70]}
        placement: floor_corner
        shape: cylinder
        quantity: [1, 4]
        rooms: [wine cellar]
        materials: [oak]
      - type: barrel table
        size_cm: {width: [55, 70], height: [100, 110], depth: [55, 70]}
        placement: floor_middle
        shape: cylinder
        holds: [wine bottle, wooden wine box, champagne bucket, corkscrew, tall candle]
        rooms: [wine cellar]
        materials: [oak]
      - type: wine refrigerator
        size_cm: {width: [60, 70], height: [85, 180], depth: [55, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [wine cellar]
        materials: [stainless steel, glass]
      - type: cellar cooling unit
        size_cm: {width: [40, 50], height: [30, 40], depth: [25, 35]}
        placement: wall
        shape: machine
        rooms: [wine cellar]
      - type: wine display shelf
        size_cm: {width: [80, 120], height: [3, 5], depth: [30, 35]}
        placement: wall
        shape: shelf
        holds: [wine bottle, magnum bottle, cellar book]
        rooms: [wine cellar]
      - type: cellar hygrometer
        size_cm: {width: [10, 15], height: [15, 20], depth: [3, 5]}
        placement: wall
        shape: frame
        rooms: [wine cellar]
      - type: vintage wine map
        size_cm: {width: [60, 90], height: [45, 70], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [wine cellar]
      - type: wrought iron sconce
        size_cm: {width: [15, 20], height: [30, 40], depth: [15, 20]}
        placement: wall
        shape: lamp
        quantity: [2, 4]
        rooms: [wine cellar]
      - type: stone floor tile rug
        size_cm: {width: [120, 180], height: [1, 2], depth: [80, 120]}
        placement: floor_middle
        shape: rug
        rooms: [wine cellar]
        materials: [jute]
      - type: wine crate stack
        size_cm: {width: [35, 50], height: [30, 90], depth: [25, 35]}
        placement: floor_corner
        shape: box
        quantity: [1, 3]
        rooms: [wine cellar]
        materials: [pine]
      - type: wine bottle
        size_cm: {width: [7, 8], height: [30, 33], depth: [7, 8]}
        placement: on_surface
        shape: bottle
        quantity: [4, 30]
        rooms: [wine cellar]
      - type: magnum bottle
        size_cm: {width: [10, 11], height: [38, 40], depth: [10, 11]}
        placement: on_surface
        shape: bottle
        quantity: [1, 8]
        rooms: [wine cellar]
      - type: wooden wine box
        size_cm: {width: [35, 40], height: [10, 12], depth: [20, 25]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [wine cellar]
      - type: champagne bucket
        size_cm: {width: [20, 25], height: [22, 26], depth: [20, 25]}
        placement: on_surface
        shape: bowl
        rooms: [wine cellar]
      - type: corkscrew
        size_cm: {width: [10, 12], height: [12, 15], depth: [4, 5]}
        placement: on_surface
        shape: box
        rooms: [wine cellar]
      - type: cellar book
        size_cm: {width: [15, 20], height: [22, 25], depth: [2, 3]}
        placement: on_surface
        shape: book
        rooms: [wine cellar]
      - type: tasting table
        size_cm: {width: [150, 220], height: [75, 77], depth: [80, 100]}
        placement: floor_middle
        shape: table
        holds: [crystal wine glass, cheese board, wine decanter, spittoon bucket, wine tasting notebook, roasted chicken, pillar candle]
        rooms: [tasting room]
        materials: [walnut, reclaimed wood]
      - type: tasting chair
        size_cm: {width: [45, 52], height: [80, 95], depth: [45, 52]}
        placement: floor_middle
        shape: chair
        quantity: [4, 8]
        relation: {kind: around, of: tasting table}
        rooms: [tasting room]
        materials: [leather]
      - type: tasting bar counter
        size_cm: {width: [150, 250], height: [100, 110], depth: [55, 65]}
        placement: floor_wall
        shape: counter
        holds: [crystal wine glass, cheese board, wine decanter, spittoon bucket]
        rooms: [tasting room]
      - type: wine glass rack
        size_cm: {width: [50, 80], height: [10, 15], depth: [25, 30]}
        placement: wall
        shape: rack
        holds: [crystal wine glass]
        rooms: [tasting room]
      - type: crystal wine glass
        size_cm: {width: [8, 9], height: [22, 25], depth: [8, 9]}
        placement: on_surface
        shape: bottle
        quantity: [4, 24]
        rooms: [tasting room]
      - type: cheese board
        size_cm: {width: [35, 45], height: [2, 3], depth: [20, 25]}
        placement: on_surface
        shape: box
        quantity: [1, 4]
        rooms: [tasting room]
      - type: wine decanter
        size_cm: {width: [15, 22], height: [25, 30], depth: [15, 22]}
        placement: on_surface
        shape: bottle
        rooms: [tasting room]
      - type: spittoon bucket
        size_cm: {width: [18, 22], height: [20, 25], depth: [18, 22]}
        placement: on_surface
        shape: bin
        rooms: [tasting room]
      - type: wine tasting notebook
        size_cm: {width: [15, 21], height: [1, 2], depth: [21, 25]}
        placement: on_surface
        shape: book
        quantity: [2, 12]
        rooms: [tasting room]
      - type: cellar humidifier
        size_cm: {width: [30, 40], height: [40, 60], depth: [25, 35]}
        placement: floor_corner
        shape: machine
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [wine cellar]
      - type: tall candle
        size_cm: {width: [10, 12], height: [40, 48], depth: [10, 12]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [wine cellar]
      - type: cuckoo clock
        size_cm: {width: [19, 24], height: [62, 78], depth: [16, 20]}
        placement: wall
        shape: frame
        rooms: [wine cellar]
      - type: roasted chicken
        size_cm: {width: [28, 32], height: [17, 21], depth: [18, 22]}
        placement: "on_surface"
        shape: bowl
        rooms: [tasting room]
      - type: pillar candle
        size_cm: {width: [11, 14], height: [13, 17], depth: [11, 14]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [tasting room]
  garage:
    rooms: [garage, workshop]
    objects:
      - type: parked car
        size_cm: {width: [170, 190], height: [140, 160], depth: [400, 480]}
        placement: floor_middle
        shape: box
        rooms: [garage]
      - type: storage shelving rack
        size_cm: {width: [120, 200], height: [180, 200], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [power drill, toolbox, paint can, storage tote, car wax bottle, motor oil jug, work light, flashlight]
        rooms: [garage]
        materials: [galvanized steel]
      - type: tool chest
        size_cm: {width: [70, 100], height: [100, 140], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        rooms: [garage]
        colors: [red, black]
      - type: workbench
        size_cm: {width: [150, 200], height: [85, 95], depth: [60, 75]}
        placement: floor_wall
        shape: desk
        holds: [power drill, toolbox, car wax bottle, hammer, bench vise, work light, hand saw, screwdriver, angle grinder, tape measure, bolt cutter]
        rooms: [garage]
        materials: [plywood, galvanized steel]
      - type: bicycle
        size_cm: {width: [60, 70], height: [100, 110], depth: [170, 180]}
        placement: floor_wall
        shape: box
        quantity: [1, 3]
        rooms: [garage]
      - type: lawn mower
        size_cm: {width: [50, 60], height: [100, 110], depth: [140, 160]}
        placement: floor_middle
        shape: machine
        rooms: [garage]
      - type: garage fridge
        size_cm: {width: [60, 70], height: [140, 170], depth: [60, 70]}
        placement: floor_wall
        shape: cabinet
        rooms: [garage]
      - type: garden tool rack
        size_cm: {width: [60, 100], height: [120, 160], depth: [30, 40]}
        placement: floor_wall
        shape: rack
        rooms: [garage]
      - type: recycling bins set
        size_cm: {width: [90, 120], height: [90, 110], depth: [50, 60]}
        placement: floor_wall
        shape: bin
        rooms: [garage]
      - type: garage floor mat
        size_cm: {width: [150, 250], height: [1, 2], depth: [200, 400]}
        placement: floor_middle
        shape: rug
        rooms: [garage]
        materials: [rubber]
      - type: wheelbarrow
        size_cm: {width: [60, 70], height: [60, 70], depth: [130, 150]}
        placement: floor_middle
        shape: basket
        rooms: [garage]
      - type: pegboard panel
        size_cm: {width: [90, 180], height: [60, 120], depth: [3, 5]}
        placement: wall
        shape: rack
        rooms: [garage]
      - type: garage wall shelf
        size_cm: {width: [100, 150], height: [3, 5], depth: [30, 40]}
        placement: wall
        shape: shelf
        rooms: [garage]
      - type: garage door opener button
        size_cm: {width: [6, 8], height: [10, 12], depth: [3, 4]}
        placement: wall
        shape: box
        rooms: [garage]
      - type: hanging extension cord reel
        size_cm: {width: [30, 40], height: [30, 40], depth: [15, 20]}
        placement: wall
        shape: cylinder
        rooms: [garage]
      - type: power drill
        size_cm: {width: [20, 28], height: [20, 25], depth: [8, 10]}
        placement: on_surface
        shape: machine
        rooms: [garage]
      - type: toolbox
        size_cm: {width: [40, 55], height: [20, 25], depth: [20, 25]}
        placement: on_surface
        shape: box
        rooms: [garage]
      - type: paint can
        size_cm: {width: [17, 18], height: [19, 20], depth: [17, 18]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 16]
        rooms: [garage]
      - type: storage tote
        size_cm: {width: [50, 60], height: [30, 40], depth: [35, 45]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [garage]
      - type: car wax bottle
        size_cm: {width: [8, 10], height: [20, 25], depth: [6, 8]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [garage]
      - type: motor oil jug
        size_cm: {width: [15, 20], height: [25, 30], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [garage]
      - type: hammer
        size_cm: {width: [30, 35], height: [3, 4], depth: [12, 13]}
        placement: on_surface
        shape: box
        rooms: [garage]
      - type: bench vise
        size_cm: {width: [20, 25], height: [15, 20], depth: [25, 30]}
        placement: on_surface
        shape: machine
        rooms: [garage]
      - type: work light
        size_cm: {width: [15, 20], height: [25, 35], depth: [12, 15]}
        placement: on_surface
        shape: lamp
        rooms: [garage]
      - type: table saw
        size_cm: {width: [80, 100], height: [85, 95], depth: [65, 80]}
        placement: floor_middle
        shape: machine
        rooms: [workshop]
      - type: shop vacuum
        size_cm: {width: [45, 55], height: [55, 70], depth: [45, 55]}
        placement: floor_corner
        shape: machine
        rooms: [workshop]
      - type: sawhorse pair
        size_cm: {width: [80, 100], height: [70, 80], depth: [40, 50]}
        placement: floor_middle
        shape: table
        holds: [lumber offcut pile, work lamp]
        rooms: [workshop]
      - type: lumber offcut pile
        size_cm: {width: [50, 100], height: [10, 25], depth: [20, 30]}
        placement: on_surface
        shape: box
        rooms: [workshop]
      - type: garage trash bin
        size_cm: {width: [55, 65], height: [95, 110], depth: [55, 70]}
        placement: floor_corner
        shape: bin
      - type: workshop wall tool rack
        size_cm: {width: [60, 120], height: [60, 90], depth: [8, 12]}
        placement: wall
        shape: rack
        rooms: [workshop]
      - type: workbench with pegboard
        size_cm: {width: [115, 130], height: [165, 185], depth: [58, 66]}
        placement: "floor_wall"
        shape: desk
        rooms: [garage]
      - type: hand saw
        size_cm: {width: [55, 68], height: [1.5, 3], depth: [15, 19]}
        placement: "on_surface"
        shape: box
        rooms: [garage]
      - type: screwdriver
        size_cm: {width: [22, 28], height: [2.5, 3.5], depth: [2.5, 3.5]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [garage]
      - type: angle grinder
        size_cm: {width: [28, 34], height: [11, 15], depth: [46, 56]}
        placement: "on_surface"
        shape: machine
        rooms: [garage]
      - type: flashlight
        size_cm: {width: [3.5, 4.5], height: [3.5, 4.5], depth: [13, 17]}
        placement: "on_surface"
        shape: cylinder
        rooms: [garage]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [garage]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [garage]
      - type: fluorescent strip
        size_cm: {width: [50, 60], height: [7, 9], depth: [8, 10]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [garage, workshop]
      - type: garden hose reel
        size_cm: {width: [31, 37], height: [42, 50], depth: [25, 30]}
        placement: "floor_corner"
        shape: cylinder
        rooms: [garage]
      - type: electric water heater
        size_cm: {width: [38, 48], height: [60, 72], depth: [32, 48]}
        placement: wall
        shape: cylinder
        rooms: [garage]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [workshop]
      - type: wooden pallet
        size_cm: {width: [110, 125], height: [11, 14], depth: [110, 125]}
        placement: "floor_middle"
        shape: box
        rooms: [workshop]
      - type: tape measure
        size_cm: {width: [12, 17], height: [4, 7], depth: [2, 4]}
        placement: on_surface
        shape: box
        rooms: [garage]
      - type: bolt cutter
        size_cm: {width: [50, 70], height: [3, 5], depth: [15, 21]}
        placement: on_surface
        shape: box
        rooms: [garage]
  sunroom:
    rooms: [sunroom, patio]
    objects:
      - type: wicker sofa
        size_cm: {width: [160, 200], height: [80, 90], depth: [75, 85]}
        placement: floor_middle
        shape: sofa
        holds: [outdoor cushion]
        rooms: [sunroom]
        materials: [wicker, rattan]
      - type: rattan armchair
        size_cm: {width: [65, 80], height: [80, 95], depth: [65, 80]}
        placement: floor_middle
        shape: chair
        quantity: [1, 3]
        relation: {kind: near, of: wicker sofa}
        rooms: [sunroom]
        materials: [rattan]
      - type: glass top coffee table
        size_cm: {width: [90, 120], height: [40, 45], depth: [55, 70]}
        placement: floor_middle
        shape: table
        holds: [potted orchid, lemonade pitcher, gardening magazine, lantern candle holder]
        relation: {kind: in_front_of, of: wicker sofa}
        rooms: [sunroom]
        materials: [glass, rattan]
      - type: hanging egg chair
        size_cm: {width: [90, 105], height: [190, 200], depth: [70, 80]}
        placement: floor_corner
        shape: chair
        rooms: [sunroom]
        materials: [rattan]
      - type: day bed
        size_cm: {width: [90, 100], height: [60, 80], depth: [190, 200]}
        placement: floor_wall
        shape: bed
        holds: [gardening magazine, outdoor cushion]
        rooms: [sunroom]
        materials: [teak, linen]
      - type: tiered plant stand
        size_cm: {width: [60, 100], height: [80, 120], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 2]
        holds: [potted orchid, succulent terrarium, ceramic planter pot, watering spray bottle, bird feeder, potted tulips]
        rooms: [sunroom]
        materials: [wrought iron]
      - type: large potted bird of paradise
        size_cm: {width: [60, 90], height: [120, 180], depth: [60, 90]}
        placement: floor_corner
        shape: plant
        quantity: [1, 2]
        rooms: [sunroom]
      - type: citrus tree planter
        size_cm: {width: [45, 60], height: [100, 160], depth: [45, 60]}
        placement: floor_corner
        shape: plant
        rooms: [sunroom]
      - type: sunroom side table
        size_cm: {width: [40, 50], height: [50, 60], depth: [40, 50]}
        placement: floor_middle
        shape: table
        quantity: [1, 2]
        holds: [potted orchid, succulent terrarium, lemonade pitcher, lantern candle holder, watering spray bottle, bonsai tree]
        relation: {kind: beside, of: rattan armchair}
        rooms: [sunroom]
      - type: outdoor jute rug
        size_cm: {width: [160, 240], height: [1, 2], depth: [120, 180]}
        placement: floor_middle
        shape: rug
        rooms: [sunroom]
        materials: [jute]
      - type: bamboo roller blind
        size_cm: {width: [80, 150], height: [150, 200], depth: [3, 5]}
        placement: wall
        shape: frame
        quantity: [1, 4]
        rooms: [sunroom]
        materials: [bamboo]
      - type: hanging macrame planter
        size_cm: {width: [25, 35], height: [60, 90], depth: [25, 35]}
        placement: wall
        shape: plant
        quantity: [2, 4]
        rooms: [sunroom]
        materials: [rope]
      - type: sunburst wall mirror
        size_cm: {width: [60, 90], height: [60, 90], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [sunroom]
      - type: wicker wall basket
        size_cm: {width: [30, 40], height: [30, 40], depth: [8, 12]}
        placement: wall
        shape: basket
        quantity: [1, 3]
        rooms: [sunroom]
      - type: potted orchid
        size_cm: {width: [12, 18], height: [30, 50], depth: [12, 18]}
        placement: on_surface
        shape: plant
        quantity: [1, 6]
        rooms: [sunroom]
      - type: succulent terrarium
        size_cm: {width: [15, 25], height: [15, 25], depth: [15, 25]}
        placement: on_surface
        shape: sphere
        rooms: [sunroom]
      - type: lemonade pitcher
        size_cm: {width: [12, 15], height: [25, 30], depth: [12, 15]}
        placement: on_surface
        shape: bottle
        rooms: [sunroom]
      - type: gardening magazine
        size_cm: {width: [21, 23], height: [1, 2], depth: [28, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 6]
        rooms: [sunroom]
      - type: lantern candle holder
        size_cm: {width: [15, 20], height: [30, 40], depth: [15, 20]}
        placement: on_surface
        shape: lamp
        rooms: [sunroom]
      - type: outdoor cushion
        size_cm: {width: [45, 50], height: [45, 50], depth: [12, 15]}
        placement: on_surface
        shape: box
        quantity: [2, 12]
        rooms: [sunroom]
      - type: ceramic planter pot
        size_cm: {width: [20, 30], height: [20, 30], depth: [20, 30]}
        placement: on_surface
        shape: plant
        quantity: [1, 8]
        rooms: [sunroom]
      - type: watering spray bottle
        size_cm: {width: [8, 10], height: [25, 30], depth: [6, 8]}
        placement: on_surface
        shape: bottle
        rooms: [sunroom]
      - type: bird feeder
        size_cm: {width: [15, 20], height: [20, 30], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [sunroom]
      - type: patio lounge chair
        size_cm: {width: [65, 75], height: [80, 100], depth: [150, 190]}
        placement: floor_middle
        shape: chair
        quantity: [1, 2]
        rooms: [patio]
        materials: [teak]
      - type: patio table
        size_cm: {width: [80, 120], height: [72, 76], depth: [80, 120]}
        placement: floor_middle
        shape: table
        holds: [sun hat]
        rooms: [patio]
      - type: patio umbrella stand
        size_cm: {width: [40, 50], height: [220, 260], depth: [40, 50]}
        placement: floor_middle
        shape: lamp
        rooms: [patio]
      - type: sun hat
        size_cm: {width: [35, 40], height: [10, 15], depth: [35, 40]}
        placement: on_surface
        shape: bowl
        rooms: [patio]
      - type: sunroom wall planter box
        size_cm: {width: [60, 90], height: [20, 30], depth: [20, 25]}
        placement: wall
        shape: plant
      - type: patio wall lantern
        size_cm: {width: [15, 20], height: [30, 40], depth: [15, 20]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [patio]
      - type: teak chair
        size_cm: {width: [54, 62], height: [92, 104], depth: [62, 72]}
        placement: "floor_middle"
        shape: chair
        quantity: [1, 4]
        rooms: [sunroom]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [sunroom]
      - type: spider plant
        size_cm: {width: [55, 66], height: [34, 60], depth: [55, 66]}
        placement: "floor_corner"
        shape: plant
        rooms: [sunroom]
      - type: potted tulips
        size_cm: {width: [30, 38], height: [33, 45], depth: [24, 46]}
        placement: "on_surface"
        shape: plant
        rooms: [sunroom]
      - type: bonsai tree
        size_cm: {width: [38, 48], height: [38, 48], depth: [32, 40]}
        placement: "on_surface"
        shape: plant
        rooms: [sunroom]
      - type: deck chair
        size_cm: {width: [60, 75], height: [50, 60], depth: [190, 220]}
        placement: "floor_middle"
        shape: chair
        rooms: [patio]
      - type: flower box
        size_cm: {width: [50, 60], height: [17, 21], depth: [14, 18]}
        placement: "floor_wall"
        shape: plant
        rooms: [patio]
      - type: plant box
        size_cm: {width: [62, 76], height: [33, 41], depth: [25, 31]}
        placement: "floor_wall"
        shape: plant
        rooms: [patio]
      - type: porch light
        size_cm: {width: [16, 20], height: [29, 35], depth: [15, 19]}
        placement: wall
        shape: lamp
        rooms: [patio]
      - type: garden hose reel
        size_cm: {width: [31, 37], height: [42, 50], depth: [25, 30]}
        placement: "floor_corner"
        shape: cylinder
        rooms: [patio]
      - type: wicker basket with handle
        size_cm: {width: [53, 65], height: [55, 67], depth: [45, 55]}
        placement: floor_wall
        shape: basket
        rooms: [patio]
  cabinet:
    rooms: [cabinet, anteroom]
    objects:
      - type: curio cabinet
        size_cm: {width: [80, 120], height: [180, 210], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 3]
        holds: [fossil specimen, apothecary jar, astrolabe, bell jar dome]
        rooms: [cabinet]
        materials: [mahogany, glass]
      - type: specimen display case
        size_cm: {width: [80, 150], height: [90, 110], depth: [50, 70]}
        placement: floor_middle
        shape: counter
        quantity: [1, 2]
        holds: [fossil specimen, seashell collection box, antique pocket watch, magnifying glass, bell jar dome, watch]
        rooms: [cabinet]
        materials: [walnut, glass]
      - type: antique writing desk
        size_cm: {width: [100, 140], height: [75, 78], depth: [55, 70]}
        placement: floor_wall
        shape: desk
        holds: [antique pocket watch, brass microscope, leather-bound book, quill and inkwell, magnifying glass, rolled parchment map, brass desk lamp, tall candle]
        rooms: [cabinet]
        materials: [mahogany, walnut]
      - type: leather desk chair
        size_cm: {width: [55, 65], height: [90, 110], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: antique writing desk}
        rooms: [cabinet]
        materials: [leather]
      - type: library globe stand
        size_cm: {width: [45, 60], height: [90, 110], depth: [45, 60]}
        placement: floor_middle
        shape: sphere
        rooms: [cabinet]
        materials: [walnut, brass]
      - type: barrister bookcase
        size_cm: {width: [80, 100], height: [140, 180], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [fossil specimen, apothecary jar, leather-bound book, astrolabe]
        rooms: [cabinet]
        materials: [oak, glass]
      - type: map chest
        size_cm: {width: [100, 130], height: [80, 95], depth: [70, 90]}
        placement: floor_wall
        shape: cabinet
        holds: [seashell collection box, brass microscope, astrolabe, rolled parchment map, bell jar dome, chessboard]
        rooms: [cabinet]
      - type: taxidermy pedestal
        size_cm: {width: [35, 45], height: [90, 110], depth: [35, 45]}
        placement: floor_corner
        shape: box
        quantity: [1, 2]
        rooms: [cabinet]
      - type: persian rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [150, 250]}
        placement: floor_middle
        shape: rug
        rooms: [cabinet]
        materials: [wool]
      - type: brass floor telescope
        size_cm: {width: [40, 60], height: [120, 160], depth: [40, 60]}
        placement: floor_corner
        shape: lamp
        rooms: [cabinet]
        materials: [brass]
      - type: butterfly specimen frame
        size_cm: {width: [30, 50], height: [25, 40], depth: [4, 6]}
        placement: wall
        shape: frame
        quantity: [2, 6]
        rooms: [cabinet]
      - type: antique oil portrait
        size_cm: {width: [50, 80], height: [70, 100], depth: [4, 8]}
        placement: wall
        shape: frame
        quantity: [1, 2]
        rooms: [cabinet]
      - type: mounted antler trophy
        size_cm: {width: [50, 90], height: [40, 70], depth: [25, 35]}
        placement: wall
        shape: frame
        rooms: [cabinet]
      - type: brass picture light
        size_cm: {width: [30, 45], height: [8, 12], depth: [10, 15]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [cabinet]
      - type: fossil specimen
        size_cm: {width: [10, 25], height: [5, 15], depth: [8, 20]}
        placement: on_surface
        shape: box
        quantity: [2, 16]
        rooms: [cabinet]
      - type: seashell collection box
        size_cm: {width: [30, 40], height: [6, 10], depth: [20, 30]}
        placement: on_surface
        shape: box
        rooms: [cabinet]
      - type: antique pocket watch
        size_cm: {width: [5, 6], height: [1, 2], depth: [5, 6]}
        placement: on_surface
        shape: box
        rooms: [cabinet]
      - type: apothecary jar
        size_cm: {width: [10, 15], height: [20, 30], depth: [10, 15]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [cabinet]
      - type: brass microscope
        size_cm: {width: [15, 20], height: [30, 35], depth: [15, 20]}
        placement: on_surface
        shape: machine
        rooms: [cabinet]
      - type: leather-bound book
        size_cm: {width: [15, 25], height: [22, 30], depth: [4, 6]}
        placement: on_surface
        shape: book
        quantity: [3, 24]
        rooms: [cabinet]
      - type: quill and inkwell
        size_cm: {width: [8, 10], height: [15, 20], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [cabinet]
      - type: magnifying glass
        size_cm: {width: [10, 12], height: [3, 4], depth: [25, 28]}
        placement: on_surface
        shape: box
        rooms: [cabinet]
      - type: astrolabe
        size_cm: {width: [15, 20], height: [20, 25], depth: [8, 12]}
        placement: on_surface
        shape: sphere
        rooms: [cabinet]
      - type: rolled parchment map
        size_cm: {width: [60, 80], height: [6, 8], depth: [6, 8]}
        placement: on_surface
        shape: cylinder
        quantity: [1, 8]
        rooms: [cabinet]
      - type: brass desk lamp
        size_cm: {width: [20, 30], height: [40, 50], depth: [20, 30]}
        placement: on_surface
        shape: lamp
        rooms: [cabinet]
      - type: bell jar dome
        size_cm: {width: [15, 25], height: [25, 40], depth: [15, 25]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [cabinet]
      - type: antique settee
        size_cm: {width: [120, 160], height: [85, 100], depth: [60, 75]}
        placement: floor_wall
        shape: sofa
        rooms: [anteroom]
        materials: [velvet]
      - type: marble-topped side table
        size_cm: {width: [45, 60], height: [65, 75], depth: [40, 50]}
        placement: floor_middle
        shape: table
        holds: [crystal decanter set]
        relation: {kind: beside, of: antique settee}
        rooms: [anteroom]
      - type: crystal decanter set
        size_cm: {width: [25, 35], height: [25, 30], depth: [15, 20]}
        placement: on_surface
        shape: bottle
        rooms: [anteroom]
      - type: cabinet wastepaper basket
        size_cm: {width: [22, 28], height: [28, 35], depth: [22, 28]}
        placement: floor_corner
        shape: bin
        materials: [brass]
      - type: anteroom console cabinet
        size_cm: {width: [90, 120], height: [80, 90], depth: [35, 45]}
        placement: floor_wall
        shape: cabinet
        rooms: [anteroom]
      - type: anteroom oil landscape
        size_cm: {width: [60, 90], height: [45, 70], depth: [3, 5]}
        placement: wall
        shape: frame
        rooms: [anteroom]
      - type: cuckoo clock
        size_cm: {width: [19, 24], height: [62, 78], depth: [16, 20]}
        placement: wall
        shape: frame
        rooms: [cabinet]
      - type: tall candle
        size_cm: {width: [10, 12], height: [40, 48], depth: [10, 12]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [cabinet]
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [cabinet]
      - type: watch
        size_cm: {width: [3.5, 4.5], height: [4, 6], depth: [7, 9]}
        placement: "on_surface"
        shape: box
        rooms: [cabinet]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [anteroom]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [anteroom]
  study room:
    rooms: [study room, reading room]
    objects:
      - type: study desk
        size_cm: {width: [120, 160], height: [74, 76], depth: [60, 80]}
        placement: floor_wall
        shape: desk
        holds: [desk lamp with arm, laptop, computer monitor, desk organizer, pen holder, textbook stack, coffee cup, hourglass, work lamp, bonsai tree, retro desktop computer, pencil, text marker, standing photo frame, cup of coffee on a saucer]
        rooms: [study room]
        materials: [oak, walnut]
      - type: ergonomic study chair
        size_cm: {width: [55, 65], height: [100, 120], depth: [55, 65]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: study desk}
        rooms: [study room]
        materials: [faux leather]
      - type: floor-to-ceiling bookshelf
        size_cm: {width: [90, 150], height: [200, 240], depth: [30, 40]}
        placement: floor_wall
        shape: shelf
        quantity: [1, 3]
        holds: [textbook stack, desk globe, magazine file box, bookend pair, hourglass]
        rooms: [study room]
        materials: [oak, walnut]
      - type: lateral filing cabinet
        size_cm: {width: [80, 100], height: [70, 100], depth: [45, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [textbook stack, desk globe]
        rooms: [study room]
      - type: reading lounge chair
        size_cm: {width: [70, 85], height: [90, 105], depth: [75, 85]}
        placement: floor_corner
        shape: chair
        rooms: [study room]
        materials: [leather]
      - type: study ottoman
        size_cm: {width: [45, 55], height: [40, 45], depth: [40, 50]}
        placement: floor_middle
        shape: stool
        relation: {kind: in_front_of, of: reading lounge chair}
        rooms: [study room]
      - type: printer stand
        size_cm: {width: [45, 60], height: [60, 75], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [office printer]
        rooms: [study room]
      - type: study floor lamp
        size_cm: {width: [30, 40], height: [150, 170], depth: [30, 40]}
        placement: floor_corner
        shape: lamp
        relation: {kind: near, of: reading lounge chair}
        rooms: [study room]
      - type: study rug
        size_cm: {width: [160, 240], height: [1, 2], depth: [120, 200]}
        placement: floor_middle
        shape: rug
        rooms: [study room]
        materials: [wool]
      - type: whiteboard
        size_cm: {width: [90, 180], height: [60, 120], depth: [2, 4]}
        placement: wall
        shape: frame
        rooms: [study room]
      - type: cork pinboard
        size_cm: {width: [60, 90], height: [45, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [study room]
        materials: [cork]
      - type: diploma frame
        size_cm: {width: [30, 40], height: [25, 35], depth: [2, 3]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [study room]
      - type: study wall shelf
        size_cm: {width: [80, 120], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        holds: [pen holder, magazine file box, bookend pair]
        rooms: [study room]
      - type: desk lamp with arm
        size_cm: {width: [15, 20], height: [40, 60], depth: [15, 25]}
        placement: on_surface
        shape: lamp
        rooms: [study room]
      - type: laptop
        size_cm: {width: [30, 38], height: [2, 3], depth: [22, 26]}
        placement: on_surface
        shape: screen
        rooms: [study room]
      - type: computer monitor
        size_cm: {width: [55, 70], height: [35, 50], depth: [18, 25]}
        placement: on_surface
        shape: screen
        quantity: [1, 4]
        rooms: [study room]
      - type: desk organizer
        size_cm: {width: [20, 30], height: [10, 15], depth: [12, 18]}
        placement: on_surface
        shape: box
        rooms: [study room]
      - type: pen holder
        size_cm: {width: [6, 10], height: [10, 20], depth: [7, 10]}
        placement: on_surface
        shape: cylinder
        rooms: [study room]
      - type: textbook stack
        size_cm: {width: [20, 28], height: [15, 30], depth: [25, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 6]
        rooms: [study room]
      - type: desk globe
        size_cm: {width: [25, 30], height: [35, 40], depth: [25, 30]}
        placement: on_surface
        shape: sphere
        rooms: [study room]
      - type: office printer
        size_cm: {width: [40, 50], height: [25, 35], depth: [35, 45]}
        placement: on_surface
        shape: machine
        rooms: [study room]
      - type: magazine file box
        size_cm: {width: [8, 10], height: [25, 30], depth: [25, 25]}
        placement: on_surface
        shape: box
        quantity: [2, 12]
        rooms: [study room]
      - type: coffee cup
        size_cm: {width: [8, 10], height: [10, 12], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        rooms: [study room]
      - type: bookend pair
        size_cm: {width: [12, 15], height: [15, 18], depth: [10, 12]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [study room]
      - type: hourglass
        size_cm: {width: [8, 10], height: [15, 20], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [study room]
      - type: reading table
        size_cm: {width: [120, 180], height: [74, 76], depth: [70, 90]}
        placement: floor_middle
        shape: table
        holds: [green banker's lamp, chessboard]
        rooms: [reading room]
      - type: reading room chair
        size_cm: {width: [45, 52], height: [80, 95], depth: [45, 52]}
        placement: floor_middle
        shape: chair
        quantity: [2, 6]
        relation: {kind: around, of: reading table}
        rooms: [reading room]
      - type: "green banker's lamp"
        size_cm: {width: [25, 30], height: [35, 40], depth: [18, 22]}
        placement: on_surface
        shape: lamp
        quantity: [1, 4]
        rooms: [reading room]
      - type: study waste basket
        size_cm: {width: [25, 30], height: [30, 35], depth: [25, 30]}
        placement: floor_corner
        shape: bin
      - type: reading room bookcase
        size_cm: {width: [90, 120], height: [180, 210], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        rooms: [reading room]
      - type: reading room wall clock
        size_cm: {width: [30, 40], height: [30, 40], depth: [4, 5]}
        placement: wall
        shape: frame
        rooms: [reading room]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [study room]
      - type: bonsai tree
        size_cm: {width: [38, 48], height: [38, 48], depth: [32, 40]}
        placement: "on_surface"
        shape: plant
        rooms: [study room]
      - type: retro desktop computer
        size_cm: {width: [38, 46], height: [36, 44], depth: [45, 55]}
        placement: "on_surface"
        shape: screen
        rooms: [study room]
      - type: pencil
        size_cm: {width: [0.7, 1.2], height: [0.7, 1.2], depth: [12, 15]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 4]
        rooms: [study room]
      - type: text marker
        size_cm: {width: [2.5, 3.5], height: [1.5, 2.5], depth: [9, 11]}
        placement: "on_surface"
        shape: cylinder
        quantity: [1, 3]
        rooms: [study room]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [study room]
      - type: sofa bed
        size_cm: {width: [130, 155], height: [80, 95], depth: [90, 110]}
        placement: "floor_wall"
        shape: sofa
        rooms: [study room]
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
      - type: chessboard
        size_cm: {width: [28, 33], height: [7, 9], depth: [28, 33]}
        placement: "on_surface"
        shape: box
        rooms: [reading room]
      - type: radiator
        size_cm: {width: [50, 220], height: [45, 85], depth: [12, 42]}
        placement: floor_wall
        shape: box
        rooms: [study room]
      - type: long panel radiator
        size_cm: {width: [190, 240], height: [75, 90], depth: [10, 18]}
        placement: wall
        shape: box
        rooms: [study room]
      - type: standing photo frame
        size_cm: {width: [12, 16], height: [18, 22], depth: [12, 16]}
        placement: on_surface
        shape: box
        rooms: [study room]
      - type: cup of coffee on a saucer
        size_cm: {width: [9, 11], height: [4, 6], depth: [9, 11]}
        placement: on_surface
        shape: bowl
        rooms: [study room]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [study room]
  apartment:
    rooms: [apartment, bedroom, kitchen, bathroom]
    objects:
      - type: apartment sofa
        size_cm: {width: [180, 220], height: [75, 90], depth: [85, 95]}
        placement: floor_middle
        shape: sofa
        rooms: [apartment]
        materials: [linen, velvet]
      - type: compact coffee table
        size_cm: {width: [80, 110], height: [38, 45], depth: [50, 60]}
        placement: floor_middle
        shape: table
        holds: [houseplant in pot, novel, house keys]
        relation: {kind: in_front_of, of: apartment sofa}
        rooms: [apartment]
      - type: media console
        size_cm: {width: [120, 180], height: [45, 60], depth: [35, 45]}
        placement: floor_wall
        shape: cabinet
        holds: [smart speaker, houseplant in pot, streaming box, dvd player]
        relation: {kind: facing, of: apartment sofa}
        rooms: [apartment]
      - type: bistro dining set table
        size_cm: {width: [70, 90], height: [74, 76], depth: [70, 90]}
        placement: floor_middle
        shape: table
        holds: [fruit basket]
        rooms: [apartment]
      - type: bistro dining chair
        size_cm: {width: [42, 48], height: [80, 88], depth: [45, 50]}
        placement: floor_middle
        shape: chair
        quantity: [2, 4]
        relation: {kind: around, of: bistro dining set table}
        rooms: [apartment]
      - type: apartment bookcase
        size_cm: {width: [60, 90], height: [150, 190], depth: [28, 35]}
        placement: floor_wall
        shape: shelf
        holds: [smart speaker, houseplant in pot, novel]
        rooms: [apartment]
      - type: apartment floor lamp
        size_cm: {width: [30, 45], height: [150, 170], depth: [30, 45]}
        placement: floor_corner
        shape: lamp
        rooms: [apartment]
      - type: shoe rack bench
        size_cm: {width: [70, 100], height: [45, 50], depth: [30, 35]}
        placement: floor_wall
        shape: bench
        rooms: [apartment]
      - type: apartment rug
        size_cm: {width: [150, 230], height: [1, 2], depth: [120, 170]}
        placement: floor_middle
        shape: rug
        rooms: [apartment]
      - type: mounted smart tv
        size_cm: {width: [100, 140], height: [60, 85], depth: [5, 7]}
        placement: wall
        shape: screen
        relation: {kind: aligned, of: media console}
        rooms: [apartment]
      - type: apartment wall art print
        size_cm: {width: [50, 90], height: [70, 100], depth: [2, 3]}
        placement: wall
        shape: frame
        quantity: [1, 3]
        rooms: [apartment]
      - type: wall-mounted coat rail
        size_cm: {width: [50, 80], height: [10, 15], depth: [8, 10]}
        placement: wall
        shape: rack
        rooms: [apartment]
      - type: smart speaker
        size_cm: {width: [10, 12], height: [14, 18], depth: [10, 12]}
        placement: on_surface
        shape: cylinder
        rooms: [apartment]
      - type: houseplant in pot
        size_cm: {width: [15, 25], height: [25, 50], depth: [15, 25]}
        placement: on_surface
        shape: plant
        quantity: [1, 6]
        rooms: [apartment]
      - type: streaming box
        size_cm: {width: [10, 12], height: [3, 4], depth: [10, 12]}
        placement: on_surface
        shape: box
        rooms: [apartment]
      - type: novel
        size_cm: {width: [13, 16], height: [20, 23], depth: [2, 4]}
        placement: on_surface
        shape: book
        quantity: [2, 16]
        rooms: [apartment]
      - type: fruit basket
        size_cm: {width: [25, 35], height: [12, 18], depth: [20, 30]}
        placement: on_surface
        shape: basket
        rooms: [apartment]
      - type: queen bed
        size_cm: {width: [150, 165], height: [90, 120], depth: [200, 215]}
        placement: floor_wall
        shape: bed
        rooms: [bedroom]
      - type: apartment nightstand
        size_cm: {width: [40, 50], height: [50, 60], depth: [35, 40]}
        placement: floor_wall
        shape: cabinet
        quantity: [1, 2]
        holds: [bedroom desk lamp, phone charging dock, smartphone]
        relation: {kind: beside, of: queen bed}
        rooms: [bedroom]
      - type: sliding wardrobe
        size_cm: {width: [150, 200], height: [200, 220], depth: [60, 65]}
        placement: floor_wall
        shape: cabinet
        rooms: [bedroom]
      - type: bedroom desk lamp
        size_cm: {width: [20, 30], height: [35, 50], depth: [20, 30]}
        placement: on_surface
        shape: lamp
        rooms: [bedroom]
      - type: phone charging dock
        size_cm: {width: [8, 12], height: [3, 10], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [bedroom]
      - type: galley kitchen counter
        size_cm: {width: [180, 300], height: [90, 92], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [apartment microwave, coffee pod machine, coffee press, kitchen knife stand, stovetop kettle]
        rooms: [kitchen]
      - type: apartment fridge
        size_cm: {width: [55, 70], height: [170, 185], depth: [60, 70]}
        placement: floor_wall
        shape: cabinet
        rooms: [kitchen]
      - type: apartment microwave
        size_cm: {width: [44, 50], height: [25, 30], depth: [34, 38]}
        placement: on_surface
        shape: machine
        rooms: [kitchen]
      - type: coffee pod machine
        size_cm: {width: [15, 20], height: [25, 30], depth: [25, 30]}
        placement: on_surface
        shape: machine
        rooms: [kitchen]
      - type: apartment vanity
        size_cm: {width: [50, 80], height: [80, 90], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [toiletry bag, hair brush]
        rooms: [bathroom]
      - type: bathtub shower combo
        size_cm: {width: [150, 170], height: [55, 60], depth: [70, 75]}
        placement: floor_wall
        shape: bed
        rooms: [bathroom]
      - type: apartment toilet
        size_cm: {width: [36, 40], height: [72, 80], depth: [60, 70]}
        placement: floor_wall
        shape: box
        rooms: [bathroom]
      - type: toiletry bag
        size_cm: {width: [20, 25], height: [12, 15], depth: [10, 12]}
        placement: on_surface
        shape: bag
        rooms: [bathroom]
      - type: apartment trash can
        size_cm: {width: [25, 35], height: [45, 65], depth: [25, 35]}
        placement: floor_corner
        shape: bin
      - type: bedroom wall art
        size_cm: {width: [60, 90], height: [40, 60], depth: [2, 3]}
        placement: wall
        shape: frame
        rooms: [bedroom]
      - type: kitchen bar stool
        size_cm: {width: [40, 45], height: [65, 75], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [1, 2]
        relation: {kind: in_front_of, of: galley kitchen counter}
        rooms: [kitchen]
      - type: kitchen wall shelf unit
        size_cm: {width: [60, 90], height: [3, 5], depth: [20, 25]}
        placement: wall
        shape: shelf
        rooms: [kitchen]
      - type: bathroom wall mirror
        size_cm: {width: [50, 70], height: [60, 80], depth: [3, 5]}
        placement: wall
        shape: mirror
        rooms: [bathroom]
      - type: sofa bed
        size_cm: {width: [130, 155], height: [80, 95], depth: [90, 110]}
        placement: "floor_wall"
        shape: sofa
        rooms: [apartment]
      - type: dvd player
        size_cm: {width: [40, 46], height: [5, 7], depth: [26, 30]}
        placement: "on_surface"
        shape: machine
        rooms: [apartment]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [apartment]
      - type: door intercom
        size_cm: {width: [9, 11], height: [32, 40], depth: [4, 6]}
        placement: wall
        shape: screen
        rooms: [apartment]
      - type: house keys
        size_cm: {width: [10, 14], height: [2, 4], depth: [9, 13]}
        placement: "on_surface"
        shape: box
        rooms: [apartment]
      - type: wall radiator
        size_cm: {width: [45, 72], height: [50, 70], depth: [10, 28]}
        placement: wall
        shape: box
        rooms: [apartment]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [bedroom]
      - type: suitcase
        size_cm: {width: [90, 110], height: [65, 80], depth: [28, 34]}
        placement: "floor_wall"
        shape: box
        rooms: [bedroom]
      - type: futon
        size_cm: {width: [130, 150], height: [15, 20], depth: [195, 220]}
        placement: "floor_wall"
        shape: bed
        rooms: [bedroom]
      - type: coffee press
        size_cm: {width: [14, 18], height: [24, 30], depth: [10, 13]}
        placement: "on_surface"
        shape: bottle
        rooms: [kitchen]
      - type: kitchen knife stand
        size_cm: {width: [8, 11], height: [20, 25], depth: [24, 30]}
        placement: "on_surface"
        shape: box
        rooms: [kitchen]
      - type: bar chair
        size_cm: {width: [42, 48], height: [100, 115], depth: [45, 52]}
        placement: "floor_middle"
        shape: chair
        quantity: [2, 4]
        rooms: [kitchen]
      - type: towel rack
        size_cm: {width: [50, 65], height: [38, 50], depth: [7, 18]}
        placement: wall
        shape: rack
        rooms: [bathroom]
      - type: toilet paper dispenser
        size_cm: {width: [14, 22], height: [14, 18], depth: [10, 17]}
        placement: wall
        shape: box
        rooms: [bathroom]
      - type: hair brush
        size_cm: {width: [16, 22], height: [2, 4], depth: [4, 6]}
        placement: "on_surface"
        shape: box
        rooms: [bathroom]
      - type: stovetop kettle
        size_cm: {width: [16, 20], height: [18, 22], depth: [14, 18]}
        placement: on_surface
        shape: bottle
        rooms: [kitchen]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [apartment]
  home office:
    rooms: [home office, storage closet]
    objects:
      - type: standing desk
        size_cm: {width: [120, 180], height: [70, 125], depth: [65, 80]}
        placement: floor_wall
        shape: desk
        holds: [dual monitor setup, wireless keyboard, computer mouse, webcam, laptop stand, desk phone, document tray, coffee mug with pens, desk plant, noise-cancelling headset, work lamp, headphones, smartphone, cup of coffee on a saucer]
        rooms: [home office]
        materials: [bamboo, oak, white oak]
      - type: mesh office chair
        size_cm: {width: [60, 70], height: [100, 125], depth: [60, 70]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: standing desk}
        rooms: [home office]
      - type: credenza
        size_cm: {width: [120, 180], height: [70, 80], depth: [40, 50]}
        placement: floor_wall
        shape: cabinet
        holds: [laptop stand, desk phone, document tray, inkjet printer, desk plant, binder row, retro desktop computer, briefcase, bonsai tree, standing photo frame]
        rooms: [home office]
        materials: [walnut]
      - type: open bookshelf
        size_cm: {width: [80, 100], height: [180, 200], depth: [30, 35]}
        placement: floor_wall
        shape: shelf
        holds: [desk plant, binder row]
        rooms: [home office]
      - type: two-drawer filing cabinet
        size_cm: {width: [40, 50], height: [65, 75], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        holds: [document tray, inkjet printer]
        rooms: [home office]
      - type: guest armchair
        size_cm: {width: [65, 80], height: [80, 95], depth: [70, 80]}
        placement: floor_middle
        shape: chair
        rooms: [home office]
      - type: home office floor lamp
        size_cm: {width: [30, 40], height: [150, 175], depth: [30, 40]}
        placement: floor_corner
        shape: lamp
        rooms: [home office]
      - type: anti-fatigue mat
        size_cm: {width: [50, 60], height: [2, 3], depth: [80, 100]}
        placement: floor_middle
        shape: rug
        relation: {kind: in_front_of, of: standing desk}
        rooms: [home office]
        materials: [rubber]
      - type: desk plant stand
        size_cm: {width: [30, 40], height: [60, 80], depth: [30, 40]}
        placement: floor_corner
        shape: shelf
        holds: [desk plant]
        rooms: [home office]
      - type: acoustic wall panel
        size_cm: {width: [50, 60], height: [50, 60], depth: [4, 6]}
        placement: wall
        shape: frame
        quantity: [2, 6]
        rooms: [home office]
        materials: [felt]
      - type: monthly wall calendar
        size_cm: {width: [30, 40], height: [45, 60], depth: [0.5, 1]}
        placement: wall
        shape: frame
        rooms: [home office]
      - type: video call ring light
        size_cm: {width: [25, 35], height: [25, 35], depth: [8, 12]}
        placement: wall
        shape: lamp
        rooms: [home office]
      - type: pegboard organizer
        size_cm: {width: [40, 60], height: [40, 60], depth: [3, 5]}
        placement: wall
        shape: rack
        rooms: [home office]
      - type: dual monitor setup
        size_cm: {width: [110, 130], height: [40, 50], depth: [20, 25]}
        placement: on_surface
        shape: screen
        rooms: [home office]
      - type: wireless keyboard
        size_cm: {width: [40, 45], height: [2, 3], depth: [12, 14]}
        placement: on_surface
        shape: box
        rooms: [home office]
      - type: computer mouse
        size_cm: {width: [6, 7], height: [3, 4], depth: [10, 12]}
        placement: on_surface
        shape: box
        rooms: [home office]
      - type: webcam
        size_cm: {width: [8, 10], height: [5, 8], depth: [5, 7]}
        placement: on_surface
        shape: machine
        rooms: [home office]
      - type: laptop stand
        size_cm: {width: [25, 30], height: [12, 18], depth: [22, 25]}
        placement: on_surface
        shape: rack
        rooms: [home office]
      - type: desk phone
        size_cm: {width: [18, 22], height: [10, 12], depth: [18, 22]}
        placement: on_surface
        shape: machine
        rooms: [home office]
      - type: document tray
        size_cm: {width: [25, 35], height: [10, 15], depth: [32, 36]}
        placement: on_surface
        shape: box
        rooms: [home office]
      - type: inkjet printer
        size_cm: {width: [40, 45], height: [15, 25], depth: [35, 40]}
        placement: on_surface
        shape: machine
        rooms: [home office]
      - type: coffee mug with pens
        size_cm: {width: [8, 10], height: [15, 20], depth: [8, 10]}
        placement: on_surface
        shape: cylinder
        rooms: [home office]
      - type: desk plant
        size_cm: {width: [12, 18], height: [20, 35], depth: [12, 18]}
        placement: on_surface
        shape: plant
        rooms: [home office]
      - type: binder row
        size_cm: {width: [25, 40], height: [30, 32], depth: [28, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 8]
        rooms: [home office]
      - type: noise-cancelling headset
        size_cm: {width: [18, 20], height: [20, 22], depth: [8, 10]}
        placement: on_surface
        shape: box
        rooms: [home office]
      - type: supply shelf
        size_cm: {width: [60, 90], height: [180, 200], depth: [35, 45]}
        placement: floor_wall
        shape: shelf
        holds: [paper ream box, flashlight]
        rooms: [storage closet]
      - type: paper ream box
        size_cm: {width: [22, 30], height: [22, 30], depth: [28, 45]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [storage closet]
      - type: home office shredder
        size_cm: {width: [30, 40], height: [50, 65], depth: [25, 30]}
        placement: floor_corner
        shape: machine
      - type: storage closet filing box
        size_cm: {width: [35, 45], height: [30, 35], depth: [30, 35]}
        placement: floor_middle
        shape: box
        quantity: [1, 3]
        rooms: [storage closet]
      - type: storage closet vacuum
        size_cm: {width: [30, 40], height: [100, 120], depth: [25, 30]}
        placement: floor_corner
        shape: machine
        rooms: [storage closet]
      - type: storage closet light
        size_cm: {width: [20, 30], height: [15, 20], depth: [10, 15]}
        placement: wall
        shape: lamp
        rooms: [storage closet]
      - type: work lamp
        size_cm: {width: [10, 14], height: [44, 54], depth: [27, 33]}
        placement: "on_surface"
        shape: lamp
        rooms: [home office]
      - type: retro desktop computer
        size_cm: {width: [38, 46], height: [36, 44], depth: [45, 55]}
        placement: "on_surface"
        shape: screen
        rooms: [home office]
      - type: headphones
        size_cm: {width: [17, 21], height: [7, 9], depth: [18, 22]}
        placement: "on_surface"
        shape: box
        rooms: [home office]
      - type: smartphone
        size_cm: {width: [5, 7], height: [0.7, 1.2], depth: [10, 13]}
        placement: "on_surface"
        shape: box
        rooms: [home office]
      - type: briefcase
        size_cm: {width: [36, 44], height: [31, 37], depth: [9, 11]}
        placement: "on_surface"
        shape: bag
        rooms: [home office]
      - type: bonsai tree
        size_cm: {width: [38, 48], height: [38, 48], depth: [32, 40]}
        placement: "on_surface"
        shape: plant
        rooms: [home office]
      - type: air conditioning unit
        size_cm: {width: [80, 95], height: [25, 31], depth: [18, 22]}
        placement: wall
        shape: machine
        rooms: [home office]
      - type: snake plant
        size_cm: {width: [50, 65], height: [85, 110], depth: [45, 65]}
        placement: "floor_corner"
        shape: plant
        rooms: [home office]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [storage closet]
      - type: flashlight
        size_cm: {width: [3.5, 4.5], height: [3.5, 4.5], depth: [13, 17]}
        placement: "on_surface"
        shape: cylinder
        rooms: [storage closet]
      - type: radiator
        size_cm: {width: [50, 220], height: [45, 85], depth: [12, 42]}
        placement: floor_wall
        shape: box
        rooms: [home office]
      - type: long panel radiator
        size_cm: {width: [190, 240], height: [75, 90], depth: [10, 18]}
        placement: wall
        shape: box
        rooms: [home office]
      - type: standing photo frame
        size_cm: {width: [12, 16], height: [18, 22], depth: [12, 16]}
        placement: on_surface
        shape: box
        rooms: [home office]
      - type: cup of coffee on a saucer
        size_cm: {width: [9, 11], height: [4, 6], depth: [9, 11]}
        placement: on_surface
        shape: bowl
        rooms: [home office]
      - type: potted plant
        size_cm: {width: [53, 66], height: [29, 66], depth: [32, 72]}
        placement: floor_wall
        shape: plant
        rooms: [home office]
  basement:
    rooms: [basement, utility room]
    objects:
      - type: basement sectional couch
        size_cm: {width: [200, 300], height: [80, 90], depth: [150, 200]}
        placement: floor_middle
        shape: sofa
        rooms: [basement]
        materials: [faux leather, denim]
      - type: pool table
        size_cm: {width: [120, 150], height: [78, 82], depth: [230, 270]}
        placement: floor_middle
        shape: table
        holds: [billiard ball rack]
        rooms: [basement]
        materials: [walnut, felt]
      - type: ping pong table
        size_cm: {width: [150, 155], height: [76, 76], depth: [270, 275]}
        placement: floor_middle
        shape: table
        holds: [ping pong paddle set, table tennis bat]
        rooms: [basement]
      - type: home bar counter
        size_cm: {width: [150, 250], height: [100, 110], depth: [55, 65]}
        placement: floor_wall
        shape: counter
        holds: [beer tap tower, pint glass, board game stack, snack bowl, bar mixer bottle, coaster set, beer bottle]
        rooms: [basement]
        materials: [reclaimed wood]
      - type: basement bar stool
        size_cm: {width: [40, 45], height: [75, 80], depth: [40, 45]}
        placement: floor_middle
        shape: stool
        quantity: [2, 4]
        relation: {kind: in_front_of, of: home bar counter}
        rooms: [basement]
      - type: dart board cabinet
        size_cm: {width: [50, 60], height: [60, 70], depth: [8, 12]}
        placement: wall
        shape: cabinet
        rooms: [basement]
      - type: cue rack
        size_cm: {width: [30, 50], height: [100, 130], depth: [8, 12]}
        placement: wall
        shape: rack
        relation: {kind: near, of: pool table}
        rooms: [basement]
      - type: basement big screen tv
        size_cm: {width: [140, 190], height: [80, 110], depth: [5, 8]}
        placement: wall
        shape: screen
        relation: {kind: facing, of: basement sectional couch}
        rooms: [basement]
      - type: neon bar sign
        size_cm: {width: [50, 80], height: [30, 50], depth: [5, 8]}
        placement: wall
        shape: sign
        rooms: [basement]
      - type: exercise treadmill
        size_cm: {width: [75, 90], height: [130, 150], depth: [170, 200]}
        placement: floor_middle
        shape: machine
        rooms: [basement]
      - type: weight rack
        size_cm: {width: [100, 150], height: [100, 150], depth: [50, 60]}
        placement: floor_wall
        shape: rack
        holds: [kettlebell]
        rooms: [basement]
      - type: storage cabinet row
        size_cm: {width: [150, 250], height: [180, 200], depth: [45, 55]}
        placement: floor_wall
        shape: cabinet
        holds: [board game stack]
        rooms: [basement]
      - type: basement rug
        size_cm: {width: [200, 300], height: [1, 2], depth: [150, 250]}
        placement: floor_middle
        shape: rug
        rooms: [basement]
      - type: beverage fridge
        size_cm: {width: [50, 60], height: [80, 90], depth: [55, 60]}
        placement: floor_wall
        shape: cabinet
        holds: [bar mixer bottle]
        rooms: [basement]
      - type: beer tap tower
        size_cm: {width: [20, 30], height: [40, 50], depth: [20, 30]}
        placement: on_surface
        shape: machine
        rooms: [basement]
      - type: pint glass
        size_cm: {width: [8, 9], height: [15, 16], depth: [8, 9]}
        placement: on_surface
        shape: cylinder
        quantity: [2, 16]
        rooms: [basement]
      - type: billiard ball rack
        size_cm: {width: [30, 35], height: [5, 6], depth: [30, 35]}
        placement: on_surface
        shape: box
        rooms: [basement]
      - type: ping pong paddle set
        size_cm: {width: [25, 30], height: [3, 5], depth: [16, 18]}
        placement: on_surface
        shape: box
        rooms: [basement]
      - type: board game stack
        size_cm: {width: [30, 40], height: [15, 30], depth: [30, 40]}
        placement: on_surface
        shape: box
        rooms: [basement]
      - type: snack bowl
        size_cm: {width: [20, 25], height: [8, 10], depth: [20, 25]}
        placement: on_surface
        shape: bowl
        quantity: [1, 6]
        rooms: [basement]
      - type: kettlebell
        size_cm: {width: [18, 22], height: [22, 28], depth: [14, 18]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [basement]
      - type: bar mixer bottle
        size_cm: {width: [7, 9], height: [25, 30], depth: [7, 9]}
        placement: on_surface
        shape: bottle
        quantity: [2, 16]
        rooms: [basement]
      - type: coaster set
        size_cm: {width: [10, 11], height: [2, 4], depth: [10, 11]}
        placement: on_surface
        shape: box
        rooms: [basement]
      - type: water heater
        size_cm: {width: [50, 60], height: [130, 160], depth: [50, 60]}
        placement: floor_corner
        shape: cylinder
        rooms: [utility room]
      - type: furnace
        size_cm: {width: [55, 70], height: [110, 130], depth: [70, 80]}
        placement: floor_wall
        shape: machine
        rooms: [utility room]
      - type: sump pump pit cover
        size_cm: {width: [45, 60], height: [5, 10], depth: [45, 60]}
        placement: floor_middle
        shape: cylinder
        rooms: [utility room]
      - type: dehumidifier
        size_cm: {width: [35, 40], height: [55, 65], depth: [25, 30]}
        placement: floor_middle
        shape: machine
        rooms: [utility room]
      - type: electrical panel
        size_cm: {width: [35, 40], height: [70, 80], depth: [10, 12]}
        placement: wall
        shape: cabinet
        rooms: [utility room]
      - type: utility shelving
        size_cm: {width: [90, 120], height: [180, 200], depth: [45, 60]}
        placement: floor_wall
        shape: shelf
        holds: [storage bin stack, flashlight]
        rooms: [utility room]
      - type: storage bin stack
        size_cm: {width: [50, 60], height: [30, 45], depth: [35, 45]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [utility room]
      - type: basement trash can
        size_cm: {width: [35, 45], height: [60, 70], depth: [35, 45]}
        placement: floor_corner
        shape: bin
      - type: table tennis bat
        size_cm: {width: [14, 16], height: [1, 2], depth: [23, 27]}
        placement: "on_surface"
        shape: box
        quantity: [1, 2]
        rooms: [basement]
      - type: beer bottle
        size_cm: {width: [5, 7], height: [19, 23], depth: [5, 7]}
        placement: "on_surface"
        shape: bottle
        quantity: [1, 6]
        rooms: [basement]
      - type: indoor bike
        size_cm: {width: [65, 80], height: [120, 145], depth: [90, 110]}
        placement: "floor_middle"
        shape: machine
        rooms: [basement]
      - type: punching ball
        size_cm: {width: [42, 50], height: [140, 165], depth: [42, 50]}
        placement: "floor_middle"
        shape: cylinder
        rooms: [basement]
      - type: dart game
        size_cm: {width: [42, 48], height: [42, 48], depth: [14, 18]}
        placement: wall
        shape: frame
        rooms: [basement]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [basement]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [basement]
      - type: wood logs
        size_cm: {width: [36, 44], height: [29, 35], depth: [63, 77]}
        placement: "floor_corner"
        shape: box
        rooms: [basement]
      - type: electric water heater
        size_cm: {width: [38, 48], height: [60, 72], depth: [32, 48]}
        placement: wall
        shape: cylinder
        rooms: [utility room]
      - type: clothes horse
        size_cm: {width: [58, 72], height: [80, 95], depth: [85, 105]}
        placement: "floor_middle"
        shape: rack
        rooms: [utility room]
      - type: flashlight
        size_cm: {width: [3.5, 4.5], height: [3.5, 4.5], depth: [13, 17]}
        placement: "on_surface"
        shape: cylinder
        rooms: [utility room]
      - type: fluorescent strip
        size_cm: {width: [50, 60], height: [7, 9], depth: [8, 10]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [utility room]
      - type: air mattress
        size_cm: {width: [62, 76], height: [14, 18], depth: [164, 200]}
        placement: floor_wall
        shape: box
        rooms: [basement]
      - type: plastic washtub
        size_cm: {width: [69, 85], height: [24, 30], depth: [59, 73]}
        placement: floor_wall
        shape: bowl
        rooms: [utility room]
  attic:
    rooms: [attic, storage area]
    objects:
      - type: steamer trunk
        size_cm: {width: [80, 100], height: [50, 60], depth: [45, 55]}
        placement: floor_wall
        shape: box
        quantity: [1, 2]
        holds: [vintage suitcase, photo album, vinyl record stack, porcelain doll, hat box, quilt stack, teddy bear]
        rooms: [attic]
        materials: [leather, oak]
      - type: old rocking chair
        size_cm: {width: [55, 65], height: [90, 110], depth: [80, 90]}
        placement: floor_middle
        shape: chair
        rooms: [attic]
        materials: [pine]
      - type: dress mannequin
        size_cm: {width: [40, 50], height: [150, 170], depth: [30, 40]}
        placement: floor_middle
        shape: box
        rooms: [attic]
      - type: antique wardrobe
        size_cm: {width: [100, 140], height: [180, 200], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        holds: [hat box]
        rooms: [attic]
        materials: [oak, mahogany]
      - type: dusty armchair
        size_cm: {width: [70, 85], height: [85, 100], depth: [75, 85]}
        placement: floor_middle
        shape: chair
        rooms: [attic]
      - type: attic daybed
        size_cm: {width: [90, 100], height: [70, 90], depth: [190, 200]}
        placement: floor_wall
        shape: bed
        holds: [quilt stack]
        rooms: [attic]
      - type: attic desk
        size_cm: {width: [90, 120], height: [74, 76], depth: [50, 60]}
        placement: floor_wall
        shape: desk
        holds: [vintage suitcase, photo album, oil lamp, typewriter, vinyl record stack, old radio]
        rooms: [attic]
      - type: attic desk chair
        size_cm: {width: [45, 52], height: [80, 90], depth: [45, 52]}
        placement: floor_middle
        shape: chair
        relation: {kind: in_front_of, of: attic desk}
        rooms: [attic]
      - type: vintage floor lamp
        size_cm: {width: [30, 40], height: [150, 170], depth: [30, 40]}
        placement: floor_corner
        shape: lamp
        rooms: [attic]
      - type: braided rug
        size_cm: {width: [120, 200], height: [1, 2], depth: [90, 150]}
        placement: floor_middle
        shape: rug
        rooms: [attic]
        materials: [cotton]
      - type: attic bookshelf
        size_cm: {width: [70, 90], height: [120, 160], depth: [25, 30]}
        placement: floor_wall
        shape: shelf
        holds: [photo album, oil lamp, old radio, porcelain doll]
        rooms: [attic]
      - type: skylight blind
        size_cm: {width: [60, 90], height: [60, 100], depth: [3, 5]}
        placement: wall
        shape: frame
        rooms: [attic]
      - type: old wall clock
        size_cm: {width: [30, 45], height: [45, 70], depth: [8, 12]}
        placement: wall
        shape: frame
        rooms: [attic]
      - type: string of fairy lights
        size_cm: {width: [200, 400], height: [5, 10], depth: [2, 4]}
        placement: wall
        shape: lamp
        rooms: [attic]
      - type: hanging garment bag
        size_cm: {width: [60, 65], height: [100, 130], depth: [10, 15]}
        placement: wall
        shape: bag
        quantity: [1, 3]
        rooms: [attic]
      - type: vintage suitcase
        size_cm: {width: [45, 65], height: [15, 20], depth: [35, 45]}
        placement: on_surface
        shape: bag
        quantity: [1, 8]
        rooms: [attic]
      - type: photo album
        size_cm: {width: [30, 35], height: [5, 8], depth: [25, 30]}
        placement: on_surface
        shape: book
        quantity: [1, 12]
        rooms: [attic]
      - type: oil lamp
        size_cm: {width: [12, 15], height: [30, 40], depth: [12, 15]}
        placement: on_surface
        shape: lamp
        rooms: [attic]
      - type: typewriter
        size_cm: {width: [30, 40], height: [12, 18], depth: [30, 35]}
        placement: on_surface
        shape: machine
        rooms: [attic]
      - type: vinyl record stack
        size_cm: {width: [31, 32], height: [10, 20], depth: [31, 32]}
        placement: on_surface
        shape: book
        rooms: [attic]
      - type: old radio
        size_cm: {width: [30, 45], height: [20, 30], depth: [15, 20]}
        placement: on_surface
        shape: box
        rooms: [attic]
      - type: porcelain doll
        size_cm: {width: [15, 20], height: [30, 45], depth: [10, 15]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [attic]
      - type: hat box
        size_cm: {width: [30, 40], height: [20, 25], depth: [30, 40]}
        placement: on_surface
        shape: box
        quantity: [1, 6]
        rooms: [attic]
      - type: quilt stack
        size_cm: {width: [40, 50], height: [20, 40], depth: [35, 45]}
        placement: on_surface
        shape: box
        rooms: [attic]
      - type: moving box stack
        size_cm: {width: [40, 60], height: [40, 120], depth: [30, 45]}
        placement: floor_middle
        shape: box
        quantity: [2, 6]
        rooms: [storage area]
        materials: [cardboard]
      - type: christmas decoration bin
        size_cm: {width: [50, 60], height: [30, 40], depth: [35, 45]}
        placement: floor_middle
        shape: box
        quantity: [1, 3]
        rooms: [storage area]
      - type: attic storage shelf
        size_cm: {width: [90, 120], height: [150, 180], depth: [40, 50]}
        placement: floor_wall
        shape: shelf
        holds: [holiday wreath box, flashlight]
        rooms: [storage area]
      - type: holiday wreath box
        size_cm: {width: [40, 45], height: [12, 20], depth: [40, 45]}
        placement: on_surface
        shape: box
        rooms: [storage area]
      - type: attic fan
        size_cm: {width: [40, 60], height: [40, 60], depth: [15, 25]}
        placement: floor_corner
        shape: machine
      - type: storage area bare bulb light
        size_cm: {width: [12, 15], height: [20, 25], depth: [12, 15]}
        placement: wall
        shape: lamp
        rooms: [storage area]
      - type: suitcase
        size_cm: {width: [90, 110], height: [65, 80], depth: [28, 34]}
        placement: "floor_wall"
        shape: box
        rooms: [attic]
      - type: wooden crate
        size_cm: {width: [55, 65], height: [55, 65], depth: [55, 65]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [attic, storage area]
      - type: open cardboard box
        size_cm: {width: [75, 90], height: [40, 48], depth: [56, 68]}
        placement: "floor_corner"
        shape: box
        quantity: [1, 3]
        rooms: [attic, storage area]
      - type: teddy bear
        size_cm: {width: [28, 38], height: [28, 36], depth: [18, 26]}
        placement: "on_surface"
        shape: sphere
        rooms: [attic]
      - type: cuckoo clock
        size_cm: {width: [19, 24], height: [62, 78], depth: [16, 20]}
        placement: wall
        shape: frame
        rooms: [attic]
      - type: futon
        size_cm: {width: [130, 150], height: [15, 20], depth: [195, 220]}
        placement: "floor_wall"
        shape: bed
        rooms: [attic]
      - type: folding room divider
        size_cm: {width: [165, 190], height: [180, 200], depth: [14, 18]}
        placement: "floor_wall"
        shape: screen
        rooms: [attic]
      - type: flashlight
        size_cm: {width: [3.5, 4.5], height: [3.5, 4.5], depth: [13, 17]}
        placement: "on_surface"
        shape: cylinder
        rooms: [storage area]
      - type: air mattress
        size_cm: {width: [62, 76], height: [14, 18], depth: [164, 200]}
        placement: floor_wall
        shape: box
        rooms: [attic]
  laundry room:
    rooms: [laundry room, mudroom]
    objects:
      - type: washing machine
        size_cm: {width: [60, 60], height: [85, 85], depth: [55, 65]}
        placement: floor_wall
        shape: machine
        holds: [laundry detergent bottle, wicker laundry basket]
        rooms: [laundry room]
        materials: [stainless steel]
      - type: tumble dryer
        size_cm: {width: [60, 60], height: [85, 85], depth: [60, 65]}
        placement: floor_wall
        shape: machine
        holds: [folded laundry pile, wicker laundry basket, lint bin]
        relation: {kind: beside, of: washing machine}
        rooms: [laundry room]
      - type: laundry countertop
        size_cm: {width: [120, 180], height: [90, 95], depth: [60, 65]}
        placement: floor_wall
        shape: counter
        holds: [laundry detergent bottle, stain remover spray, clothespin jar, folded laundry pile, wicker laundry basket, clothes iron, dryer ball bag, fabric softener bottle, lint bin, folded clothes, skirt, shorts, sock, pair of trousers]
        rooms: [laundry room]
        materials: [laminate, maple]
      - type: utility sink cabinet
        size_cm: {width: [60, 80], height: [85, 95], depth: [50, 60]}
        placement: floor_wall
        shape: cabinet
        rooms: [laundry room]
      - type: drying rack
        size_cm: {width: [60, 80], height: [100, 130], depth: [50, 60]}
        placement: floor_middle
        shape: rack
        rooms: [laundry room]
      - type: laundry sorter cart
        size_cm: {width: [60, 80], height: [80, 90], depth: [35, 45]}
        placement: floor_middle
        shape: basket
        rooms: [laundry room]
      - type: ironing station board
        size_cm: {width: [110, 130], height: [80, 95], depth: [30, 38]}
        placement: floor_middle
        shape: table
        holds: [clothes iron]
        rooms: [laundry room]
      - type: tall broom cabinet
        size_cm: {width: [45, 60], height: [180, 200], depth: [35, 45]}
        placement: floor_wall
        shape: cabinet
        rooms: [laundry room]
      - type: laundry rug
        size_cm: {width: [60, 90], height: [1, 2], depth: [120, 180]}
        placement: floor_middle
        shape: rug
        rooms: [laundry room]
      - type: wall drying rod
        size_cm: {width: [80, 120], height: [10, 15], depth: [15, 25]}
        placement: wall
        shape: rack
        rooms: [laundry room]
      - type: laundry wall shelf
        size_cm: {width: [60, 100], height: [3, 5], depth: [25, 30]}
        placement: wall
        shape: shelf
        quantity: [1, 2]
        holds: [laundry detergent bottle, stain remover spray, clothespin jar, dryer ball bag, fabric softener bottle]
        rooms: [laundry room]
      - type: laundry sign
        size_cm: {width: [40, 60], height: [15, 25], depth: [1, 2]}
        placement: wall
        shape: sign
        rooms: [laundry room]
      - type: laundry detergent bottle
        size_cm: {width: [12, 18], height: [25, 32], depth: [8, 12]}
        placement: on_surface
        shape: bottle
        quantity: [1, 6]
        rooms: [laundry room]
      - type: stain remover spray
        size_cm: {width: [7, 8], height: [20, 25], depth: [5, 6]}
        placement: on_surface
        shape: bottle
        rooms: [laundry room]
      - type: clothespin jar
        size_cm: {width: [10, 12], height: [12, 15], depth: [10, 12]}
        placement: on_surface
        shape: bottle
        rooms: [laundry room]
      - type: folded laundry pile
        size_cm: {width: [30, 40], height: [15, 30], depth: [30, 35]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [laundry room]
      - type: wicker laundry basket
        size_cm: {width: [45, 55], height: [25, 35], depth: [35, 40]}
        placement: on_surface
        shape: basket
        quantity: [1, 4]
        rooms: [laundry room]
      - type: clothes iron
        size_cm: {width: [25, 30], height: [12, 15], depth: [10, 12]}
        placement: on_surface
        shape: machine
        rooms: [laundry room]
      - type: dryer ball bag
        size_cm: {width: [12, 15], height: [10, 12], depth: [8, 10]}
        placement: on_surface
        shape: bag
        rooms: [laundry room]
      - type: fabric softener bottle
        size_cm: {width: [10, 12], height: [22, 26], depth: [8, 10]}
        placement: on_surface
        shape: bottle
        rooms: [laundry room]
      - type: lint bin
        size_cm: {width: [15, 20], height: [20, 25], depth: [15, 20]}
        placement: on_surface
        shape: bin
        rooms: [laundry room]
      - type: mudroom bench with cubbies
        size_cm: {width: [90, 150], height: [45, 50], depth: [40, 45]}
        placement: floor_wall
        shape: bench
        holds: [rain boots, cap]
        rooms: [mudroom]
      - type: boot tray
        size_cm: {width: [60, 80], height: [2, 4], depth: [35, 40]}
        placement: floor_middle
        shape: box
        holds: [rain boots, slippers]
        rooms: [mudroom]
      - type: mudroom coat hooks
        size_cm: {width: [60, 100], height: [15, 25], depth: [10, 15]}
        placement: wall
        shape: rack
        rooms: [mudroom]
      - type: rain boots
        size_cm: {width: [20, 25], height: [30, 40], depth: [25, 30]}
        placement: on_surface
        shape: box
        quantity: [1, 8]
        rooms: [mudroom]
      - type: dog leash hook
        size_cm: {width: [10, 15], height: [10, 15], depth: [5, 8]}
        placement: wall
        shape: rack
        rooms: [mudroom]
      - type: laundry trash can
        size_cm: {width: [25, 30], height: [40, 50], depth: [25, 30]}
        placement: floor_corner
        shape: bin
      - type: mudroom umbrella bucket
        size_cm: {width: [25, 30], height: [45, 55], depth: [25, 30]}
        placement: floor_corner
        shape: bin
        rooms: [mudroom]
      - type: clothes horse
        size_cm: {width: [58, 72], height: [80, 95], depth: [85, 105]}
        placement: "floor_middle"
        shape: rack
        rooms: [laundry room]
      - type: electric water heater
        size_cm: {width: [38, 48], height: [60, 72], depth: [32, 48]}
        placement: wall
        shape: cylinder
        rooms: [laundry room]
      - type: folded clothes
        size_cm: {width: [22, 28], height: [10, 14], depth: [36, 44]}
        placement: "on_surface"
        shape: box
        quantity: [1, 3]
        rooms: [laundry room]
      - type: fluorescent strip
        size_cm: {width: [50, 60], height: [7, 9], depth: [8, 10]}
        placement: wall
        shape: lamp
        quantity: [1, 2]
        rooms: [laundry room]
      - type: wall hanger
        size_cm: {width: [40, 50], height: [7, 9], depth: [5, 7]}
        placement: wall
        shape: rack
        rooms: [mudroom]
      - type: slippers
        size_cm: {width: [22, 26], height: [5, 7], depth: [26, 30]}
        placement: "on_surface"
        shape: box
        rooms: [mudroom]
      - type: cap
        size_cm: {width: [22, 26], height: [13, 17], depth: [30, 36]}
        placement: "on_surface"
        shape: bowl
        rooms: [mudroom]
      - type: skirt
        size_cm: {width: [36, 45], height: [2, 5], depth: [29, 45]}
        placement: on_surface
        shape: box
        rooms: [laundry room]
      - type: shorts
        size_cm: {width: [34, 42], height: [2, 4], depth: [47, 57]}
        placement: on_surface
        shape: box
        rooms: [laundry room]
      - type: sock
        size_cm: {width: [20, 24], height: [1, 2], depth: [28, 34]}
        placement: on_surface
        shape: box
        quantity: [1, 2]
        rooms: [laundry room]
      - type: plastic washtub
        size_cm: {width: [69, 85], height: [24, 30], depth: [59, 73]}
        placement: floor_wall
        shape: bowl
        rooms: [laundry room]
      - type: pair of trousers
        size_cm: {width: [37, 45], height: [2, 4], depth: [89, 109]}
        placement: on_surface
        shape: box
        rooms: [laundry room]
