# Infinigen's indoor asset factories (pipeline/assets/factories.py): what each factory's models
# are, for the matcher (pipeline/layout/matching.py: the name counts fully, tags less, the
# category least; names use the head nouns of prompts/objects/), where they go, the size each
# side is clamped into (metres: width along the front, height, depth front to back; a factory's
# own size is kept inside the range: appliances built about 1 m deep and 3.4 m cabinet runs are
# brought to the catalogue's sizes), and yaw_deg: the turn about +y that brings the factory's
# front to +z after Blender's glTF export (Blender's -y becomes +z), established by looking at
# artifacts/assets/infinigen_sheet.png, which draws every model from its front. Infinigen builds
# its furniture and appliances facing +x (a chair's seat, an oven's door, a toilet's bowl):
# yaw_deg 270 turns +x to +z; the long cabinets and cubby shelves face +z already.
# `slow`: factories left out, with why (the stage counts them as rejections).
# `nondeterministic`: factories left out because their models differ from one process (and one
# spawn) to the next, which the generator's canonical mesh cannot undo (rejected the same way).
# Measured: Blender 4.2's Mesh Boolean node (both solvers) gives another topology on each
# evaluation of the same inputs, even within one process on one CPU; muting it makes the same
# tree give the same mesh. Factories whose geometry nodes use it (microwave, toaster, basket,
# hook, window) are listed here once measured.
factories:
  BottleFactory:
    name: bottle
    category: Kitchen
    tags: [bottle, water bottle, wine bottle, plastic bottle, drink bottle]
    placement: surface
    width_m: [0.05, 0.12]
    depth_m: [0.05, 0.12]
    height_m: [0.18, 0.35]
  BowlFactory:
    name: bowl
    category: Kitchen
    tags: [bowl, cereal bowl, salad bowl, fruit bowl, serving bowl, ceramic bowl]
    placement: surface
    width_m: [0.12, 0.3]
    depth_m: [0.12, 0.3]
    height_m: [0.05, 0.14]
  CanFactory:
    name: food can
    category: Kitchen
    tags: [can, tin can, soda can, food tin, canned food]
    placement: surface
    width_m: [0.06, 0.12]
    depth_m: [0.06, 0.12]
    height_m: [0.08, 0.16]
  CupFactory:
    name: cup
    category: Kitchen
    tags: [cup, mug, coffee mug, tea cup, coffee cup]
    placement: surface
    width_m: [0.07, 0.13]
    depth_m: [0.07, 0.13]
    height_m: [0.07, 0.12]
  FoodBagFactory:
    name: snack bag
    category: Kitchen
    tags: [bag, chip bag, snack bag, food bag, coffee bag]
    placement: surface
    width_m: [0.12, 0.25]
    depth_m: [0.04, 0.1]
    height_m: [0.18, 0.32]
  FoodBoxFactory:
    name: food box
    category: Kitchen
    tags: [box, cereal box, food box, cracker box, pasta box]
    placement: surface
    width_m: [0.15, 0.3]
    depth_m: [0.05, 0.1]
    height_m: [0.2, 0.32]
  JarFactory:
    name: jar
    category: Kitchen
    tags: [jar, glass jar, mason jar, spice jar, storage jar, cookie jar]
    placement: surface
    width_m: [0.07, 0.16]
    depth_m: [0.07, 0.16]
    height_m: [0.1, 0.25]
  PanFactory:
    name: frying pan
    category: Kitchen
    tags: [pan, frying pan, skillet, saute pan]
    placement: surface
    width_m: [0.3, 0.5]
    depth_m: [0.2, 0.3]
    height_m: [0.04, 0.1]
  PlateFactory:
    name: plate
    category: Kitchen
    tags: [plate, dinner plate, dish, serving plate]
    placement: surface
    width_m: [0.18, 0.3]
    depth_m: [0.18, 0.3]
    height_m: [0.015, 0.05]
  PotFactory:
    name: cooking pot
    category: Kitchen
    tags: [pot, cooking pot, stock pot, saucepan, casserole]
    placement: surface
    width_m: [0.2, 0.4]
    depth_m: [0.18, 0.35]
    height_m: [0.1, 0.3]
  WineglassFactory:
    name: wine glass
    category: Kitchen
    tags: [wine glass, glass, goblet, champagne glass]
    placement: surface
    width_m: [0.06, 0.1]
    depth_m: [0.06, 0.1]
    height_m: [0.15, 0.25]
  ChairFactory:
    name: chair
    category: Living room
    tags: [chair, dining chair, side chair, kitchen chair, wooden chair]
    placement: floor
    width_m: [0.4, 0.6]
    depth_m: [0.45, 0.65]
    height_m: [0.78, 1.05]
    yaw_deg: 270
  BarChairFactory:
    name: bar stool
    category: Kitchen
    tags: [bar stool, stool, counter stool, bar chair]
    placement: floor
    width_m: [0.35, 0.55]
    depth_m: [0.35, 0.55]
    height_m: [0.65, 1.1]
    yaw_deg: 270
  OfficeChairFactory:
    name: office chair
    category: Office
    tags: [office chair, desk chair, swivel chair, task chair, chair]
    placement: floor
    width_m: [0.5, 0.7]
    depth_m: [0.5, 0.7]
    height_m: [0.85, 1.2]
    yaw_deg: 270
  SofaFactory:
    name: sofa
    category: Living room
    tags: [sofa, couch, settee, loveseat]
    placement: floor
    width_m: [1.4, 2.6]
    depth_m: [0.8, 1.05]
    height_m: [0.7, 0.95]
    yaw_deg: 270
  ArmChairFactory:
    name: armchair
    category: Living room
    tags: [armchair, lounge chair, club chair, easy chair]
    placement: floor
    width_m: [0.7, 1.0]
    depth_m: [0.7, 1.0]
    height_m: [0.7, 1.05]
    yaw_deg: 270
  PillowFactory:
    name: pillow
    category: Bedroom
    tags: [pillow, throw pillow, cushion, decorative pillow]
    placement: surface
    width_m: [0.35, 0.6]
    depth_m: [0.35, 0.6]
    height_m: [0.08, 0.2]  # lying flat, as the factory makes it
  TableDiningFactory:
    name: dining table
    category: Living room
    tags: [dining table, table, kitchen table]
    placement: floor
    width_m: [1.0, 2.2]
    depth_m: [0.75, 1.1]
    height_m: [0.72, 0.78]
  CoffeeTableFactory:
    name: coffee table
    category: Living room
    tags: [coffee table, low table, table]
    placement: floor
    width_m: [0.8, 1.3]
    depth_m: [0.5, 0.8]
    height_m: [0.38, 0.5]
  SideTableFactory:
    name: side table
    category: Living room
    tags: [side table, end table, small table, table]
    placement: floor
    width_m: [0.4, 0.65]
    depth_m: [0.4, 0.65]
    height_m: [0.45, 0.65]
  TableCocktailFactory:
    name: cocktail table
    category: Living room
    tags: [cocktail table, bistro table, round table, pub table, table]
    placement: floor
    width_m: [0.55, 0.9]
    depth_m: [0.55, 0.9]
    height_m: [0.7, 1.1]
  SimpleBookcaseFactory:
    name: bookcase
    category: Living room
    tags: [bookcase, bookshelf, shelf, shelving unit]
    placement: floor
    width_m: [0.6, 1.2]
    depth_m: [0.25, 0.4]
    height_m: [0.9, 2.1]
    yaw_deg: 270
  LargeShelfFactory:
    name: shelving unit
    category: Living room
    tags: [shelving unit, shelf, bookshelf, open shelving, storage shelf]
    placement: floor
    width_m: [0.8, 1.6]
    depth_m: [0.3, 0.5]
    height_m: [1.2, 2.1]
    yaw_deg: 270
  CellShelfFactory:
    name: cube shelf
    category: Living room
    tags: [cube shelf, storage cubes, shelf, cubby shelf]
    placement: floor
    width_m: [0.7, 1.5]
    depth_m: [0.3, 0.45]
    height_m: [0.7, 1.5]
  TVStandFactory:
    name: tv stand
    category: Living room
    tags: [tv stand, media console, tv cabinet, low cabinet]
    placement: floor
    width_m: [1.0, 1.8]
    depth_m: [0.35, 0.5]
    height_m: [0.4, 0.65]
  KitchenCabinetFactory:  # runs of cabinets up to 3.4 m; squeezed into 2.4 m at most
    name: kitchen cabinet run
    category: Kitchen
    tags: [kitchen cabinet, base cabinet, cupboard, cabinet, kitchen counter]
    placement: floor
    width_m: [1.2, 2.4]
    depth_m: [0.55, 0.65]
    height_m: [0.8, 0.95]
  SingleCabinetFactory:
    name: cabinet
    category: Living room
    tags: [cabinet, storage cabinet, cupboard, sideboard]
    placement: floor
    width_m: [0.5, 1.2]
    depth_m: [0.35, 0.6]
    height_m: [0.6, 1.9]
    yaw_deg: 270
  SimpleDeskFactory:
    name: desk
    category: Office
    tags: [desk, writing desk, computer desk, study desk, work table]
    placement: floor
    width_m: [1.0, 1.6]
    depth_m: [0.55, 0.8]
    height_m: [0.72, 0.78]
    yaw_deg: 270
  SidetableDeskFactory:
    name: small desk
    category: Office
    tags: [desk, console table, side desk, writing desk]
    placement: floor
    width_m: [0.7, 1.2]
    depth_m: [0.4, 0.6]
    height_m: [0.7, 0.8]
    yaw_deg: 270
  DeskLampFactory:
    name: table lamp
    category: Lights
    tags: [table lamp, desk lamp, lamp, bedside lamp, reading lamp]
    placement: surface
    width_m: [0.2, 0.45]
    depth_m: [0.2, 0.45]
    height_m: [0.35, 0.7]
  FloorLampFactory:
    name: floor lamp
    category: Lights
    tags: [floor lamp, standing lamp, lamp, reading lamp]
    placement: floor
    width_m: [0.3, 0.55]
    depth_m: [0.3, 0.55]
    height_m: [1.3, 1.8]
  CeilingLightFactory:
    name: ceiling light
    category: Lights
    tags: [ceiling light, ceiling lamp, flush mount light, light fixture]
    placement: ceiling
    width_m: [0.25, 0.6]
    depth_m: [0.25, 0.6]
    height_m: [0.08, 0.3]
  BeverageFridgeFactory:
    name: refrigerator
    category: Kitchen
    tags: [refrigerator, fridge, beverage fridge, mini fridge, wine refrigerator]
    placement: floor
    width_m: [0.5, 0.8]
    depth_m: [0.55, 0.75]
    height_m: [0.8, 1.85]
    yaw_deg: 270
  DishwasherFactory:
    name: dishwasher
    category: Kitchen
    tags: [dishwasher, appliance]
    placement: floor
    width_m: [0.45, 0.6]
    depth_m: [0.55, 0.65]
    height_m: [0.8, 0.9]
    yaw_deg: 270
  MicrowaveFactory:
    name: microwave
    category: Kitchen
    tags: [microwave, microwave oven, appliance]
    placement: surface
    width_m: [0.45, 0.6]
    depth_m: [0.32, 0.45]
    height_m: [0.26, 0.35]
    yaw_deg: 270
  OvenFactory:
    name: oven
    category: Kitchen
    tags: [oven, stove, range, cooker, kitchen range oven]
    placement: floor
    width_m: [0.55, 0.9]
    depth_m: [0.55, 0.7]
    height_m: [0.85, 0.95]
    yaw_deg: 270
  TVFactory:
    name: tv
    category: Living room
    tags: [tv, television, flat screen tv, smart tv]
    placement: surface
    width_m: [0.8, 1.6]
    depth_m: [0.05, 0.3]
    height_m: [0.5, 1.0]
    yaw_deg: 270
  MonitorFactory:
    name: computer monitor
    category: Office
    tags: [monitor, computer monitor, screen, display]
    placement: surface
    width_m: [0.45, 0.75]
    depth_m: [0.12, 0.25]
    height_m: [0.35, 0.55]
    yaw_deg: 270
  BathroomSinkFactory:
    name: bathroom sink
    category: Bathroom
    tags: [sink, bathroom sink, washbasin, vanity sink]
    placement: floor
    width_m: [0.5, 1.0]
    depth_m: [0.4, 0.6]
    height_m: [0.8, 0.95]
    yaw_deg: 270
  StandingSinkFactory:
    name: standing sink
    category: Bathroom
    tags: [standing sink, sink, washbasin, bathroom sink]  # not "pedestal": an exhibit's
    placement: floor
    width_m: [0.45, 0.7]
    depth_m: [0.4, 0.55]
    height_m: [0.8, 0.95]
    yaw_deg: 270
  ToiletFactory:
    name: toilet
    category: Bathroom
    tags: [toilet, wc, water closet]
    placement: floor
    width_m: [0.36, 0.5]
    depth_m: [0.6, 0.78]
    height_m: [0.7, 0.85]
    yaw_deg: 270
  BathtubFactory:
    name: bathtub
    category: Bathroom
    tags: [bathtub, bath, tub, freestanding bathtub]
    placement: floor
    width_m: [1.4, 1.8]
    depth_m: [0.7, 0.85]
    height_m: [0.5, 0.65]
    yaw_deg: 270
  VaseFactory:
    name: vase
    category: Miscellaneous
    tags: [vase, flower vase, decorative vase, ceramic vase]
    placement: surface
    width_m: [0.1, 0.3]
    depth_m: [0.1, 0.3]
    height_m: [0.2, 0.5]
  BookStackFactory:
    name: book stack
    category: Miscellaneous
    tags: [book stack, books, stack of books, book pile, book]
    placement: surface
    width_m: [0.15, 0.35]
    depth_m: [0.12, 0.28]
    height_m: [0.05, 0.3]
  BookFactory:
    name: book
    category: Miscellaneous
    tags: [book, hardcover book, paperback book, closed book]
    placement: surface
    width_m: [0.08, 0.25]
    depth_m: [0.1, 0.42]
    height_m: [0.008, 0.05]  # lying closed, as the factory makes it (it may stand: asset_match)
  BookColumnFactory:
    name: row of books
    category: Miscellaneous
    tags: [books, book row, book set, book]
    placement: surface
    width_m: [0.15, 0.6]
    depth_m: [0.12, 0.28]
    height_m: [0.15, 0.32]
  WallArtFactory:
    name: wall art
    category: Miscellaneous
    tags: [wall art, painting, framed picture, picture, poster, canvas art]
    placement: wall
    width_m: [0.4, 1.2]
    depth_m: [0.02, 0.06]
    height_m: [0.3, 1.0]
    yaw_deg: 270
  MirrorFactory:
    name: wall mirror
    category: Bathroom
    tags: [mirror, wall mirror, framed mirror]
    placement: wall
    width_m: [0.4, 1.0]
    depth_m: [0.02, 0.06]
    height_m: [0.5, 1.1]
    yaw_deg: 270
  WallShelfFactory:
    name: wall shelf
    category: Living room
    tags: [wall shelf, floating shelf, shelf, wall-mounted shelf]
    placement: wall
    width_m: [0.4, 1.2]
    depth_m: [0.15, 0.3]
    height_m: [0.03, 0.4]
  AquariumTankFactory:
    name: aquarium
    category: Living room
    tags: [aquarium, fish tank, aquarium tank]
    placement: surface
    width_m: [0.5, 1.2]
    depth_m: [0.3, 0.5]
    height_m: [0.35, 0.6]
    yaw_deg: 270
  SnakePlantFactory:
    name: snake plant
    category: Miscellaneous
    tags: [plant, potted plant, snake plant, houseplant, sansevieria]
    placement: floor
    width_m: [0.2, 0.6]
    depth_m: [0.2, 0.6]
    height_m: [0.4, 1.0]
  SpiderPlantFactory:
    name: spider plant
    category: Miscellaneous
    tags: [plant, potted plant, spider plant, houseplant]
    placement: surface
    width_m: [0.25, 0.6]
    depth_m: [0.25, 0.6]
    height_m: [0.25, 0.6]
  TowelFactory:
    name: towel
    category: Bathroom
    tags: [towel, folded towel, bath towel, hand towel]
    placement: surface
    width_m: [0.25, 0.5]
    depth_m: [0.2, 0.4]
    height_m: [0.03, 0.15]
  BasketBaseFactory:
    name: basket
    category: Miscellaneous
    tags: [basket, storage basket, storage bin, wicker basket]
    placement: surface
    width_m: [0.25, 0.5]
    depth_m: [0.2, 0.4]
    height_m: [0.12, 0.35]
slow:
  BedFactory: "cloth simulation: about 200 s a model on 2 cores"
  PlantContainerFactory: "a seed that picks a cactus takes 200-300 s and 5.5-8.6 GB"
  FruitContainerFactory: "its fruits run to millions of triangles: over 4 minutes a model"
nondeterministic:
  MicrowaveFactory: "its geometry nodes' Mesh Boolean gives another topology on each evaluation (measured: 8,235 and 8,307 vertices for seed 1 in two processes), and its bevel picks edges by index"
