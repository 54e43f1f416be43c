# Vocabulary for matching catalogue objects (prompts/objects/) to library models by their text
# (pipeline/layout/matching.py). Words are compared after lower-casing, splitting on anything
# that is not a letter or digit, and a plain-English singular (shelves -> shelf, boxes -> box).
#
# phrases: multi-word names rewritten to one token before matching, on both sides (a "chest of
#   drawers" is a dresser, a "tv stand" is a tv unit).
# synonyms: word -> the canonical word both sides use.
# stopwords: words that say nothing about what a thing is.
# generic_tags: library tags that say what family a model is in, not which kind it is.
# tag_noise: library tags that name the library, its tooling or an editing feature, not the model.
# (any_pose and any_yaw: see the end of the file.)
# model_names: asset id -> what the model is, where its library's name says less than the
#   model shows (matching reads this name instead).
# modifiers: words that say where or how a thing is, not what it is; they weigh little in the
#   catalogue's names (room and scene words are added from the catalogue itself).
phrases:
  white board: whiteboard
  wall sconce: wall lamp
  desk lamp: table lamp
  bedside lamp: table lamp
  wall light: wall lamp
  flat screen tv: television
  flat screen: television
  coat stand: coat rack
  coat hanger: coat rack
  hat stand: coat rack
  towel bar: towel rail
  towel rack: towel rail
  cocktail drink: cocktail glass
  coffee mug: mug
  martini glass: cocktail glass
  synthesizer keyboard: synthesizer
  keyboard synthesizer: synthesizer
  upper cabinet: wall cabinet
  sconce: wall lamp
  laundry hamper: clothes basket
  laundry basket: clothes basket
  perfume bottle: flacon
  hamper: clothes basket
  front load washer: washing machine
  clothes washer: washing machine
  clothes washing machine: washing machine
  full body mannequin: mannequin
  orchid growing pot: orchid
  potted orchid: orchid
  cosmetics pot: cosmetics jar
  spa product jar: cosmetics jar
  cream jar: cosmetics jar
  bread loaf: bread
  loaf of bread: bread
  cactus pot: cactus
  succulent pot: succulent
  potted cactus: cactus
  potted succulent: succulent
  potted herb: plant
  herb pot: plant
  potted plant: plant
  plant pot: flower pot
  planter box: flower pot
  bowl with fruits: fruit bowl
  football: soccer ball
  cutting board: chopping board
  shopping trolley: shopping cart
  exercise bike: fitness bike
  stationary bike: fitness bike
  spin bike: fitness bike
  chest of drawers: dresser
  tv stand: tvunit
  tv unit: tvunit
  tv cabinet: tvunit
  media console: tvunit
  entertainment center: tvunit
  bedside table: nightstand
  night stand: nightstand
  bedside cabinet: nightstand
  arm chair: armchair
  easy chair: armchair
  sun lounger: deckchair
  tumble dryer: dryer
  clothes dryer: dryer
  coffee machine: coffeemaker
  coffee maker: coffeemaker
  espresso machine: coffeemaker
  coffee brewer: coffeemaker
  microwave oven: microwave
  range hood: hood
  cooker hood: hood
  extractor hood: hood
  fire extinguisher: extinguisher
  trash can: bin
  garbage can: bin
  waste bin: bin
  waste basket: bin
  wastebasket: bin
  recycling bin: bin
  ceiling lamp: ceilinglight
  ceiling light: ceilinglight
  pendant lamp: ceilinglight
  pendant light: ceilinglight
  house plant: plant
  houseplant: plant
  drum kit: drums
  drum set: drums
  smart tv: television
  bath tub: bathtub
  shower stall: shower
  shower cabin: shower
  water heater: boiler
  cctv camera: securitycamera
  security camera: securitycamera
  surveillance camera: securitycamera
  cuckoo clock: clock
  wall clock: clock
  punching bag: punchingball
  punching ball: punchingball
  baby crib: crib
  ping pong table: tabletennis
  table tennis table: tabletennis
  table tennis: tabletennis
  pool table: billiard
  billiard table: billiard
  mobile phone: smartphone
  cell phone: smartphone
  smart phone: smartphone
  remote control: remote
  game console: console
  video game console: console
  fire hydrant: hydrant
  street lamp: lamppost
  street light: lamppost
  lamp post: lamppost
  garden bench: bench
  park bench: bench
  dish washer: dishwasher
  cooking range: cooker
  gas range: cooker
  kitchen range: cooker
  step ladder: ladder
  book shelf: shelf
  pedestal sink: standing sink
  picture frame: picture
  photo frame: picture
  wall art: picture
  framed print: picture
synonyms:
  couch: sofa
  settee: sofa
  loveseat: sofa
  tv: television
  monitor: screen
  fridge: refrigerator
  trashcan: bin
  dustbin: bin
  garbage: bin
  wardrobe: wardrobe
  armoire: wardrobe
  closet: wardrobe
  cupboard: cabinet
  sideboard: cabinet
  buffet: cabinet
  credenza: cabinet
  shelving: shelf
  shelves: shelf
  bookcase: shelf
  bookshelf: shelf
  nightstand: nightstand
  dresser: dresser
  chest: chest
  lavatory: toilet
  wc: toilet
  washbasin: sink
  basin: sink
  cooktop: hob
  stovetop: hob
  stove: cooker
  range: cooker
  oven: oven
  carpet: rug
  doormat: mat
  bathmat: mat
  lamppost: lamppost
  chandelier: ceilinglight
  uplight: lamp
  spotlight: spotlight
  photo: picture
  portrait: picture
  cookbook: book
  storybook: book
  novel: book
  textbook: book
  painting: picture
  artwork: picture
  poster: picture
  print: picture
  canvas: picture
  laptop: laptop
  notebook: notebook
  computer: computer
  pc: computer
  imac: computer
  iphone: smartphone
  telephone: phone
  loudspeaker: speaker
  stereo: hifi
  vase: vase
  bike: bicycle
  motorbike: motorcycle
  pram: stroller
  buggy: stroller
  pushchair: stroller
  cot: crib
  footstool: ottoman
  pouf: ottoman
  pouffe: ottoman
  puff: ottoman
  ottoman: ottoman
  bin: bin
  trolley: cart
  faucet: tap
  crate: crate
  purse: handbag
  suitcase: suitcase
  luggage: suitcase
  drape: curtain
  drapes: curtain
  blind: blind
  cushion: pillow
  plate: plate
  dish: plate
  cutlery: cutlery
  flatware: cutlery
  utensil: utensil
  teapot: teapot
  kettle: kettle
  squeezer: juicer
  juicer: juicer
  heater: heater
  radiator: radiator
  furnace: furnace
  workbench: workbench
  lectern: podium
  tablet: tablet
  ipad: tablet
  headphones: headphone
  headset: headphone
  trunck: trunk
  jar: jar
  succulent: succulent
  cacti: cactus
  hashtray: ashtray
  sushi: sushi
  garment: clothes
  clothing: clothes
stopwords: [a, an, and, pair, of, "on", with, the, for, in, to, by, at, set, piece, new, old, small, large,
  big, little, mini, full, type, model, unit, item, x, s, b, c, e, g, h, i, r6, cc]
tag_noise: [blend swap, default, adjustable, scpts, haussmann, velux, yzr]
modifiers: [modern, classic, contemporary, vintage, retro, rustic, antique, industrial, luxury,
  simple, fancy, decorative, portable, adjustable, freestanding, standing, wooden, wood, metal,
  plastic, glass, leather, fabric, steel, iron, oak, pine, walnut, teak, bamboo, rattan, wicker,
  white, black, red, blue, green, grey, gray, brown, beige, yellow, pink, orange, purple, silver,
  gold, golden, copper, brass, chrome, marble, stone, ceramic, porcelain, velvet, linen, wool,
  cotton, round, square, rectangular, oval, tall, short, low, high, long, wide, narrow, double,
  single, twin, triple, corner, display, storage, public, private, guest, staff, main, spare,
  upholstered, padded, cushioned, folding, foldable, stackable, reclining, rolling, mobile,
  electric, digital, wireless, compact, heavy, light, medium, reading, waiting, work, working,
  commercial, professional, adult, family, personal,
  customer, visitor, service, serving, communal, shared]
generic_tags: [seat, couch, sofa, chair, table, bed, outdoor, garden, patio, deck, decoration,
  appliance, electronics, electricity, furniture, storage, cupboard, cabinet, shelf, shelves,
  kitchen, bathroom, bedroom, office, living, room, dining, dinner, food, drink, light, lights,
  lamp, lighting, plant, tree, flower, toy, kid, children, child, baby, game, sport, music,
  computer, pc, human, people, woman, man, animal, car, road, heating, security,
  swimming, pool, japanese, entrance, front, exterior, photo,
  picture, outlet, socket, ceiling, pendant, double, single, stereo, hifi, tv, television, lcd,
  bookcase, bookshelf, slide, pillar, oven, cooker, refrigerator]
model_names:
  katorlegaz.midi_keyboard: synthesizer  # a musical keyboard, not a computer's
  blendswap_cc_by.espressokettle: moka pot  # a stovetop espresso maker, not an electric kettle
  blendswap_cc_0.lantern: japanese stone lantern  # a garden lantern of stone
  blendswap_cc_0.stonelantern: japanese stone lantern
  katorlegaz.pedestal_vase_lamp: vase table lamp  # a lamp, no exhibit pedestal
  scopia.woman_shoes: high heel shoes  # a pair of women's high heels
  infinigen.cup_0001: mug cup  # these two seeds have a handle (a mug); the others none
  infinigen.cup_0002: mug cup
  scopia.flipper: pinball machine  # French for a pinball machine
  scopia.playstation4: game console  # a games console, named after its brand
  scopia.ps4_joystick: game controller  # a console's hand controller, not a joystick
  scopia.japanese_style_screen: folding room divider  # a folding screen, not a display
  blendswap_cc_0.tetrapak: milk carton  # a carton, not a bottle
  scopia.perceuse_electrique: power drill  # a hand-held electric drill
  scopia.meuleuse_electrique: angle grinder  # French: an electric angle grinder
  scopia.scie_egoine: hand saw  # French: a hand saw
  blendswap_cc_by.lipstick: lipstick  # its name splits the word
  # issue 22's fifth pass: unused models whose names say less than they show (judged on a
  # contact sheet of them), for the catalogue types they are
  katorlegaz.plate_and_ustensils: place setting  # a plate, a glass, a knife and a fork
  scopia.ensemble_assiette_couteau_fourchette_cuillere_verre: place setting  # plate, cutlery, two glasses
  scopia.glasses: sunglasses  # dark lenses
  scopia.penbox: pen holder  # a cup of pens
  sweethome3d_default.flowers: flower vase  # cut flowers in a vase
  sweethome3d_default.bath: freestanding bathtub  # a clawfoot tub
  sweethome3d_default.fittedbath: built-in bath  # "bath", not "bathtub": the freestanding one is a bathtub
  blendswap_cc_by.bath_jay_hardy: built-in bath
  blendswap_cc_0.lowercornercabinet: corner base cabinet
  scopia.squeezer: citrus juicer
  scopia.kitchen_tool1: cooking utensil  # a spoon
  scopia.kitchen_tool2: cooking utensil  # a ladle
  scopia.kitchen_tool3: cooking utensil  # a spatula
  scopia.kitchen_tool4: cooking utensil  # a spaghetti server
  sweethome3d_default.oven: microwave oven  # a black microwave, not an oven
  scopia.cooker: rice cooker  # a round cooker with a window in its lid
  blendswap_cc_0.stove: gas hob  # two burners on a plate
  blendswap_cc_0.mano_cooktop: gas hob  # four burners on a plate
  scopia.pince_coupante: bolt cutter  # French name
  sweethome3d_default.hotwaterradiator: radiator  # a wall radiator ("hot water" read as qualifiers)
  blendswap_cc_0.cartoon_biplane: toy airplane
  scopia.bathroom_vanity: vanity unit with mirror
  scopia.double_vanity: vanity unit with mirror
  scopia.bathroom3: wall-hung washbasin
  scopia.bathroom4: wall-hung washbasin
  blendswap_cc_0.augalas: potted plant  # Lithuanian for plant
  blendswap_cc_by.spatifilum: potted plant  # a peace lily
  # issue 22's sixth pass: models no type drew, judged on a contact sheet, for the types added
  # for them (a garment laid flat, a pair of shoes, a towel rail, a boombox, ...)
  scopia.jupe: skirt  # French names
  scopia.jupe_doeskin: skirt
  scopia.pantalon_shadows: pair of trousers
  scopia.short_shadows: shorts
  scopia.blouson: jacket
  scopia.robe: dress
  scopia.chaussette: sock
  scopia.mocassin: pair of loafers
  scopia.montre: wristwatch
  blendswap_cc_0.bootie: pair of ankle boots  # two boots
  blendswap_cc_0.radiator1: long panel radiator  # 2.2 m wide
  blendswap_cc_by.arbolito: small christmas tree  # Spanish: a little tree, 38 cm
  scopia.frame1: standing photo frame
  scopia.frame2: standing photo frame
  scopia.shopping_basket: wicker basket with handle
  blendswap_cc_0.umbrellafolded: folded umbrella
  blendswap_cc_by.classseat: student chair with writing tablet
  blendswap_cc_0.caffe_final: cup of coffee on a saucer
  katorlegaz.bathmat: bath mat  # its name joins the words
  blendswap_cc_by.boiler: stovetop kettle  # a kettle, not a water heater
  scopia.basin: plastic washtub  # a red plastic tub
  blendswap_cc_0.electricguitar: electric guitar on a stand
  scopia.maceta: potted plant  # Spanish for a flowerpot
  blendswap_cc_by.white_lily: lilies in a vase
  scopia.calla_lily_with_roses: lilies and roses in a vase
  scopia.mp3_base_for_ipad: speaker dock
  blendswap_cc_by.mp3station: portable stereo  # a boombox
# any_pose: head nouns whose models may be turned any way to the catalogue's box, since the
#   thing lies or stands alike (a tennis racket; not the book, whose model lies open).
# any_yaw: head nouns whose models may be turned a quarter about the vertical: they have no
#   front (a stapler, a tray).
any_pose: [tablet, smartphone, racket, newspaper, ruler, pencil, remote]
# any_pose_factories: Infinigen factories whose models may be turned any way whatever the head
#   noun: a closed book lies or stands.
any_pose_factories: [BookFactory]
any_yaw: [book, stapler, tray, backpack, box, crate, basket, bin, cushion, pillow, towel, bowl, plate,
  suitcase, briefcase, bag, handbag, puzzle, chessboard, board,
  scissors, knife, fork, spoon, cutlery, bread, butter, soap, sponge, comb, candle,
  pan, drill]  # a pan's handle and a drill's nose point any way on a counter or a bench
# fallback_unless: a type without a good match of its own falls back to the type without the
#   scene or room type its name starts with, then to its head noun alone, drawn only by models
#   whose names say nothing the type does not (pipeline/layout/matching.py fallback_queries):
#   head noun -> the words that keep a type from falling back, "*" for a head whose plain
#   models never draw its qualified kinds (a book stack is no stack of cartons). Each was
#   looked at on a contact sheet of the fallback matches (docs/assets.md).
fallback_unless:
  stack: ["*"]
  sign: ["*"]       # the one plain sign is an emergency exit sign
  screen: ["*"]     # the plain screen is a folding room divider
  lantern: ["*"]    # the plain lantern is a Japanese stone lantern
  toy: ["*"]
  island: ["*"]
  pot: ["*"]        # cooking pots, not plant or paint pots
  rack: ["*"]       # the plain rack is a clothes rack
  holder: ["*"]
  board: ["*"]
  stand: ["*"]
  machine: ["*"]
  light: ["*"]
  box: ["*"]        # the plain boxes are large storage chests
  cabinet: [safe, display, curio, heated, holding, receptacle, server, rack, filing, dispensing,
    arcade, china, biosafety, warmer, trophy, gun, medicine, defibrillator, glass]
  bin: [book, record, vinyl, ingredient, storage, display, toy, sport, produce, bulk, candy,
    video, lost, bargain, sand, part, bead, yarn, fabric, sample, flower, bread]
  chair: [shampoo, bowl, egg, hanging, massage, dental, barber, salon, swivel, wheel, high,
    rocking, bean, bag, beach, lift, shower, pedicure, manicure, tattoo, gaming, director]
  table: [vanity, dressing, hockey, arcade, air, pool, billiard, foosball, craps, roulette,
    poker, blackjack, massage, operating, exam, examination, changing, light, drafting, sand,
    water, train, picnic, tennis, ping, pong, console]  # a console table is long and narrow
  lamp: [magnifier, heat, uv, lava, salt, surgical, exam, operating, curing, tanning, infrared,
    studio, daylight]  # the plain lamps are table lamps with a shade
  cup: [trophy, measuring, suction, egg]
  plate: [surface, granite, hot, weight, license, name, door, kick, switch, number]
  cooker: [slow, rice, pressure]
  rug: [bear, skin, runner, alphabet, hide, persian, story]  # the plain rug is round
  bag: [sleeping, punching, duffel, golf, tote, trash, garbage, sand, bean, ice, iv]
  picture: [board]
  television: [mounted]  # the plain tvs stand on feet
  jar: [candle]
