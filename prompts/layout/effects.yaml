# What each description attribute value does to the house (read by pipeline/layout/effects.py).
# Every value the offline sampler can produce (prompts/describe/attributes.yaml) must meet at
# least one rule here or one knob of knobs.yaml / the catalogue's keyword map; the tests check it.
#
# A rule: match (words or phrases, whole words, case-insensitive; hyphens also read as spaces)
# and one or more effects:
#   objects     objects the house is to hold, in its main room (realised_attributes says when
#               one found no place). An entry is either an exact
#               catalogue type ("grand piano") or {head: default}: the scene's first type whose
#               last word is `head` (so students in a classroom get the classroom's desk), else
#               the catalogue type `default`.
#   plan        layout features: open_plan (one room unless the description counts rooms, wide
#               interior doors), l_shape (the main room is an L), storage_room (an attached
#               storage room), wide_doors (double doors where the walls take them), window_seat (a bench under
#               a window)
#   windows     count (none | one | few | normal | many), width [lo, hi], sill [lo, hi],
#               top [lo, hi] in metres (top is capped below the wall top), proportion
#               ("tall": height >= 1.4 x width, "square": height ~ width)
#   lighting    kelvin (colour temperature), sun (sun intensity factor), ambient (factor),
#               elevation (sun elevation, degrees)
#   fixtures    light fixtures, named and placed like objects (in the main room)
#   style, materials, colors   as the catalogue's keyword_map: the style names the objects
#               (their display names start with its words) and their materials and colours
#   floor       the floor material of every room (a floor material of finishes.yaml)
#   wall        the wall finish ("exposed brick"): the wall material is "<colour> <wall>"
# Rules are tried in order; every rule that matches applies (a later one does not undo an
# earlier one: the first count, size, kelvin, floor, wall wins).

# The attached storage room ("plan: storage_room"): the scene's own storage-like room type if it
# has one (its objects come with it), else a room of type `room_type` holding these objects.
storage_room:
  scene_rooms: [storage room, stockroom, storage closet, storage area, back storage, dry storage,
    cold storage, pantry, closet]
  room_type: storage room
  area_share: 0.35  # of the floor plan's drawn area for that room: storage rooms are small
  objects: [storage shelving unit, back stock rack, metal stock shelving, moving box stack,
    shipping box stack, step ladder, storage room wall light]

# The window seat ("plan: window_seat"): a bench of this size (cm) made from the `like` entry,
# placed against the wall under a window whose sill is above it.
window_seat:
  type: window seat
  like: breakfast nook bench
  size_cm: {width: [80, 130], height: [40, 46], depth: [40, 48]}

attributes:
  window:
    - {match: [no windows, windowless, without windows], windows: {count: none}}
    - match: [skylight, skylights]
      windows: {count: none}
      lighting: {sun: 1.2, elevation: 82}
    - {match: [single window, one window], windows: {count: one}}
    - {match: [few, small, narrow, porthole, barred, slit], windows: {count: few}}
    - {match: [many, several, lots, rows, panoramic, wall of windows], windows: {count: many}}
    - {match: [small], windows: {width: [0.5, 0.8], sill: [1.0, 1.3], top: [1.6, 1.9]}}
    - {match: [round porthole, porthole], windows: {width: [0.5, 0.6], sill: [1.2, 1.3], proportion: square}}
    - {match: [narrow clerestory, clerestory, high],
       windows: {width: [1.0, 1.8], sill: [1.7, 1.9], top: [2.2, 2.4]}}
    - {match: [narrow], windows: {width: [0.45, 0.7], proportion: tall}}
    - {match: [floor-to-ceiling, floor to ceiling], windows: {width: [1.2, 2.0], sill: [0.05, 0.1], top: [2.4, 2.6], count: many}}
    - {match: [tall, arched, double-hung, sash, leaded-glass, leaded, casement, stained glass, shuttered],
       windows: {width: [0.6, 1.0], sill: [0.6, 0.8], top: [2.1, 2.4], proportion: tall}}
    - {match: [large bay, bay, wide picture, picture, panoramic, large, wide],
       windows: {width: [1.6, 2.4], sill: [0.45, 0.7], top: [2.1, 2.3]}}
    - {match: [slightly slanted, slanted], windows: {width: [0.8, 1.4], sill: [1.1, 1.3], top: [2.2, 2.4]}}
    - {match: [frosted, tinted, stained glass, leaded-glass, shuttered, barred],
       lighting: {sun: 0.55, ambient: 1.15}}
    - {match: [barred], objects: [barred window]}

  lighting:
    - {match: [bright, overhead, fluorescent, cool white, recessed led, led],
       lighting: {kelvin: 5000, sun: 1.0, ambient: 1.3}, fixtures: [led strip panel]}
    - {match: [fluorescent, cool white], lighting: {kelvin: 6200}}
    - {match: [golden-hour, golden hour], lighting: {kelvin: 2600, elevation: 12, sun: 1.1}}
    - {match: [warm ambient, warm, golden-hour, golden hour, soft diffused, diffused, dimmable],
       lighting: {kelvin: 3000, ambient: 1.05}, fixtures: [{lamp: living room floor lamp}]}
    - {match: [dim, candlelit, moody], lighting: {kelvin: 2400, sun: 0.5, ambient: 0.7}}
    - {match: [candlelit, candles], fixtures: [candle holder, {holder: brass candle holder}]}
    - {match: [soft natural, natural light, skylights, daylight, sunlit],
       lighting: {kelvin: 5600, sun: 1.3, ambient: 1.1, elevation: 65}}
    - {match: [skylights], lighting: {elevation: 82}}
    - {match: [pendant, low-hanging pendant], lighting: {kelvin: 3200}, fixtures: [{pendant: breakfast nook pendant}]}
    - {match: [track], lighting: {kelvin: 4000}, fixtures: [pendant track light bar]}
    - {match: [dramatic spot, spot, spotlight, spotlights],
       lighting: {kelvin: 3500, ambient: 0.6, sun: 0.8}, fixtures: [exhibit track spotlight]}
    - {match: [string lights, fairy lights], lighting: {kelvin: 2700, ambient: 0.9}, fixtures: [closet led strip]}
    - {match: [colorful neon, neon], lighting: {kelvin: 4500, ambient: 0.8}, fixtures: [{sign: neon open sign}]}
    - {match: [crystal chandeliers, chandelier, chandeliers],
       lighting: {kelvin: 2900}, fixtures: [crystal chandelier floor lamp, crystal wall sconce]}
    - {match: [wall sconces, sconces, sconce], lighting: {kelvin: 3000}, fixtures: [{sconce: hallway sconce}]}
    - {match: [industrial cage, cage], lighting: {kelvin: 3300}, fixtures: [caged wall light]}

  configurations:
    - {match: [open-plan, open plan, open floor, open aisles, open space], plan: [open_plan]}
    - {match: [l-shaped], plan: [l_shape]}
    - {match: [u-shaped, horseshoe-shaped, horseshoe], objects: [{table: rectangular meeting table}, {chair: meeting chair}]}
    - {match: [window seat], plan: [window_seat]}
    - {match: [storage room, back storage, attached storage, storage along, built-in storage], plan: [storage_room]}
    - {match: [built-in storage, built-in shelving, shelving along, wall-to-wall shelving, shelving],
       objects: [{shelving: metal stock shelving}, floating wall shelf]}
    - {match: [cubicles, partitioned, partition, partitions, carrels, glass-walled private offices, private offices],
       objects: [cubicle workstation, privacy screen]}
    - {match: [island, islands], objects: [{island: kitchen island}]}
    - {match: [island display tables], objects: [{table: folding display table}]}
    - {match: [seating along the walls, booth seating, booth, seating along], objects: [{booth: dining booth}, {bench: cloakroom bench}]}
    - {match: [corner nook, reading corner, nook], objects: [reading lounge chair, {lamp: reading lamp}]}
    - {match: [clusters, clustered, grouped, pods, scattered seating], objects: [{table: bistro table}, {chair: bistro chair}]}
    - {match: [raised platform, raised stage, platform, stage, split-level, mezzanine, tiered, balcony, orchestra pit, sunken],
       objects: [portable stage riser]}
    - {match: [stage, orchestra pit, tiered seating, rows of benches, facing the front, facing the stage],
       objects: [{row: audience chair row}]}
    - {match: [central aisle, aisle, aisles, grid of aisles, winding path],
       objects: [{shelf: gondola shelf}, store aisle sign]}
    - {match: [circular, ring, round], objects: [round side table, {chair: meeting chair}]}
    - {match: [symmetrical], objects: [{sofa: apartment sofa}, {table: coffee table}]}
    - {match: [galley], objects: [galley kitchen counter]}
    - {match: [central table, communal table, reading tables, long central, central workbench],
       objects: [{table: dining table}, {chair: dining chair}]}
    - {match: [central workbench, workbench], objects: [{workbench: workbench}]}
    - {match: [checkout counter, central checkout, counter running, central bar, bar],
       objects: [{counter: checkout counter}]}
    - {match: [information desk, circulation desk, front display, display area, storefront window display, themed sections, display],
       objects: [{desk: circulation desk}, {display: easel display}]}
    - {match: [separate zones, zones, sections, different activities, separate break area, break area],
       objects: [privacy screen, {table: break room table}]}
    - {match: [waiting area, entrance], objects: [{bench: visitor lounge bench}, {chair: waiting room chair}]}
    - {match: [gallery layout, gallery], objects: [exhibit pedestal, {frame: gallery wall frame set}]}
    - {match: [dance floor], objects: [dance floor]}
    - {match: [private rooms, private rooms in the back], plan: [storage_room], objects: [privacy screen]}
    - {match: [stations arranged, stations, workstations, hot desks, shared desks, desks in rows, workstations in rows, rows facing],
       objects: [{desk: office desk}, {chair: desk chair}]}
    - {match: [supervisor platform, supervisor], objects: [portable stage riser, {desk: office desk}]}
    - {match: [fireplace], objects: [stone fireplace]}
    - {match: [around a rug, rug], objects: [{rug: apartment rug}, {sofa: apartment sofa}]}
    - {match: [beneath the stairs, stairs], objects: [reading lounge chair, {shelf: floating wall shelf}]}
    - {match: [bunk, bunks], objects: [{bed: steel bunk bed}]}
    - {match: [two bunks], objects: [{bed: steel bunk bed}]}
    - {match: [barred front, barred], objects: [barred window]}
    - {match: [toilet], objects: [{toilet: stainless steel toilet}]}
    - {match: [operating table, surgical lights, sterile zone, around the patient, equipment arranged],
       objects: [{table: operating table}, {light: mobile surgical light}]}
    - {match: [bookshelves, rows of bookshelves, study carrels], objects: [{bookshelf: library bookshelf}, {chair: library chair}]}
    - {match: [board, facing the board], objects: [{whiteboard: classroom whiteboard}]}
    - {match: [seating arranged, seating], objects: [{chair: lobby lounge chair}]}

  users of the room:
    - {match: [child, children, kids, boy, girl, siblings, preschoolers, five-year-olds, kindergarten, young children, toy collectors],
       objects: [{chest: toy chest}, {chair: "kids' chair"}]}
    - {match: [baby, babies, newborn, infants, nanny], objects: [{crib: baby crib}, changing table]}
    - {match: [students, student, pupils, learners, schoolers, teacher, trainees, interns],
       objects: [{desk: student desk}, {chair: lesson chair}]}
    - {match: [teacher, substitute teacher, kindergarten teachers], objects: [{lectern: "teacher's lectern"}]}
    - {match: [family, families, couple, couples, newlyweds, roommates, grandparents, guests, party guests],
       objects: [{table: dining table}, {sofa: apartment sofa}]}
    - {match: [elderly, seniors, senior, retired, retirees, grandparents], objects: [{chair: wingback reading chair}, bathroom grab bar]}
    - {match: [disabilities], plan: [wide_doors], objects: [bathroom grab bar]}
    - {match: [professional, professionals, workers, worker, employees, staff, agents, supervisors, managers, engineers,
        designers, technicians, clerks, crew, operators, shift, telemarketers, support staff, officials, team],
       objects: [{desk: office desk}, {chair: desk chair}]}
    - {match: [musicians, band, producer, singers, songwriters, sound engineers, djs, dancers],
       objects: [{guitar: electric guitar}, {amp: guitar amp}]}
    - {match: [djs, partygoers, night owls, dancers], objects: [{booth: dj booth}]}
    - {match: [athletes, fitness, bodybuilders, trainers, swimmers, gym members, sports teams, high school team, hikers, campers],
       objects: [{rack: dumbbell rack}, {bench: adjustable weight bench}]}
    - {match: [patients, patient, nurses, doctors, surgeons, surgical, anesthesiologists, residents, dentists, hygienists, dental team, night shift],
       objects: [{chair: visitor chair}, {cart: medical supply cart}]}
    - {match: [inmates, prisoners, cellmates, inmate], objects: [{bed: steel bunk bed}, {toilet: stainless steel toilet}]}
    - {match: [shoppers, customers, bargain hunters, collectors, commuters, shopkeeper, sales clerks, walk-in, brides-to-be, grandparents shopping],
       objects: [{counter: checkout counter}, {stack: shopping basket stack}]}
    - {match: [tourists, visitors, travelers, public, residents, community, volunteers, groups, members, locals, history buffs, art lovers, school groups],
       objects: [{rack: brochure rack}, {bench: visitor lounge bench}]}
    - {match: [friends, regulars, patrons, fans, night out, locals after work, young adults, teenagers, teenager, sports fans, bartenders],
       objects: [{stool: counter bar stool}, {table: cocktail high table}]}
    - {match: [artists, painters, sculptors, illustrator, art students, ceramic artist, freelance designers],
       objects: [{easel: studio easel}, {table: drafting table}]}
    - {match: [gardeners, botanists, plant lovers, horticulture], objects: [{bench: greenhouse potting bench}, {pot: ceramic planter pot}]}
    - {match: [gamblers, high rollers, croupiers, dealers], objects: [{table: blackjack table}, {chair: blackjack player chair}]}
    - {match: [stylists, hairdressers, brides-to-be, clients], objects: [{chair: styling chair}, {mirror: salon mirror}]}
    - {match: [researchers, scientists, chemists, lab technicians, graduate students, research],
       objects: [{microscope: compound microscope}, {bench: lab bench}]}
    - {match: [book lovers, librarians, readers], objects: [{bookshelf: library bookshelf}, reading lounge chair]}
    - {match: [remote worker, remote workers, single professional, busy professionals],
       objects: [{desk: office desk}, {lamp: desk lamp}]}
    - {match: [pet owners, pets], objects: [dog leash hook, {rug: apartment rug}]}
    - {match: [news anchors, camera operators, talk show hosts, production crew, studio technicians],
       objects: [{camera: studio pedestal camera}, {desk: news anchor desk}]}
    - {match: [business travelers, vacation], objects: [{cart: luggage cart}, {armchair: accent armchair}]}
    - {match: [factory, machine operators, assembly line, forklift operators, warehouse workers, logistics, inventory clerks],
       objects: [{workbench: assembly workbench}, {rack: pallet rack}]}
    - {match: [locals, local residents, local families], objects: [{notice board: community notice board}]}

  era:
    - {match: [contemporary, modern, post-war, futuristic], style: contemporary, materials: [glass, brushed steel]}
    - {match: [modern], style: modern}
    - {match: [futuristic], style: futuristic, materials: [chrome, acrylic]}
    - {match: [1920s, roaring twenties, art nouveau], style: art deco, materials: [brass, black marble]}
    - {match: [art nouveau], style: art nouveau, materials: [wrought iron, stained glass]}
    - {match: [1950s, mid-century, 1960s, post-war], style: mid-century, materials: [teak, walnut]}
    - {match: [1970s, 1980s], style: retro, materials: [plastic, laminate], colors: [burnt orange, mustard yellow]}
    - {match: [1980s], style: memphis, colors: [hot pink, teal]}
    - {match: [victorian-era, victorian, 19th-century, edwardian, early 20th-century], style: victorian,
       materials: [mahogany, velvet], colors: [burgundy, forest green]}
    - {match: [early 20th-century, edwardian], style: traditional, materials: [oak, linen]}
    - {match: [medieval, renaissance], style: medieval, materials: [oak, wrought iron, sandstone]}
    - {match: [renaissance], style: baroque, materials: [walnut, gold leaf]}
    - {match: [colonial-era, colonial], style: colonial, materials: [pine, cherry wood]}
    - {match: [georgian, regency-era, regency], style: georgian, materials: [mahogany, marble]}
    - {match: [regency-era, regency], style: hollywood regency}
    - {match: [industrial revolution-era, industrial revolution, industrial], style: industrial,
       materials: [cast iron, reclaimed wood], wall: exposed brick}

  room style:
    - {match: [japanese-inspired, japanese], style: japanese, materials: [bamboo, white oak]}
    - {match: [zen-inspired, zen], style: zen, materials: [bamboo, stoneware]}
    - {match: [moroccan-inspired, moroccan], style: moroccan, materials: [terracotta, brass]}
    - {match: [victorian-style, victorian], style: victorian}
    - {match: [cottage-style, cottage], style: cottage, materials: [pine, linen]}
    - {match: [loft-style, loft], style: loft, materials: [reclaimed wood, concrete], wall: exposed brick}
    - {match: [nordic], style: scandinavian, materials: [birch, wool]}

  theme:
    - {match: [las vegas], style: glam, materials: [gold leaf, velvet], colors: [golden, crimson]}
    - {match: [wild west], style: southwestern, materials: [reclaimed wood, leather], colors: [rust, tan]}
    - {match: [biophilic, eco-friendly, community garden, farmers market, enchanted forest],
       style: wabi-sabi, materials: [bamboo, reclaimed wood, cork], colors: [sage green, forest green],
       objects: [{plant: fiddle leaf fig tree}]}
    - {match: [civic heritage, historical], style: neoclassical, materials: [marble, oak], colors: [ivory]}
    - {match: [collaborative, startup], style: contemporary, materials: [plywood, felt],
       objects: [{whiteboard: office whiteboard}]}
    - {match: [holiday, winter wonderland, storybook], style: whimsical, colors: [white, cherry red, ivory]}
    - {match: [winter wonderland], colors: [powder blue, silver gray]}
    - {match: [maritime, underwater], style: nautical, materials: [teak, rope], colors: [navy blue, aqua]}
    - {match: [retro-futuristic], style: space age, materials: [chrome, acrylic], colors: [orange, white]}
    - {match: [speakeasy], style: art deco, materials: [mahogany, brass], colors: [burgundy],
       objects: [{counter: home bar counter}]}
    - {match: [underwater], colors: [turquoise, teal]}

  flooring:
    - {match: [soft and cushioned, cushioned, plush carpet, carpet], floor: wool}
    - {match: [hard], floor: ceramic}
    - {match: [polished hardwood, hardwood, wide-plank oak], floor: oak}
    - {match: [checkered tile, patterned ceramic tile, ceramic tile, tile], floor: ceramic}
    - {match: [polished concrete, concrete, epoxy-coated, epoxy], floor: concrete}
    - {match: [terrazzo], floor: terrazzo}
    - {match: [rubber, anti-slip], floor: rubber}
    - {match: [vinyl plank, vinyl, linoleum], floor: vinyl}
    - {match: [marble], floor: marble}
    - {match: [herringbone parquet, parquet], floor: walnut}
    - {match: [slate, heated stone], floor: slate}
    - {match: [bamboo], floor: bamboo}
    - {match: [cork], floor: cork}
    - {match: [terracotta tile, terracotta], floor: terracotta}
    - {match: [reclaimed wood], floor: reclaimed wood}

  wall treatment:
    - {match: [artistic paintings, paintings, framed paintings], objects: [{painting: gallery oil painting}]}
    - {match: [framed photographs, photographs, framed vintage posters, posters], objects: [{photo: framed photo}, {poster: framed movie poster}]}
    - {match: [light-colored tiles, glossy subway tiles, tiles], wall: ceramic tile, colors: [off-white]}
    - {match: [exposed brick, brick], wall: exposed brick, colors: [terracotta red]}
    - {match: [wood paneling, reclaimed barn wood, wainscoting], wall: wood paneling, materials: [oak]}
    - {match: [floral wallpaper, striped wallpaper, wallpaper], wall: wallpaper}
    - {match: [hand-painted mural, mural, graffiti art, graffiti], wall: painted mural, colors: [coral, teal]}
    - {match: [soft pastel paint, pastel], wall: painted plaster, colors: [pastel pink, pastel yellow]}
    - {match: [calming sage-green paint, sage-green, sage green], wall: painted plaster, colors: [sage green]}
    - {match: [calming color, calming], wall: painted plaster, colors: [powder blue, sage green]}
    - {match: [chalkboard paint, chalkboard], wall: chalkboard paint, colors: [charcoal]}
    - {match: [acoustic panels, acoustic], wall: acoustic felt, objects: [{panel: acoustic wall panel}]}
    - {match: [whitewashed plaster, plaster], wall: whitewashed plaster, colors: [white]}
    - {match: [textured stucco, stucco], wall: textured stucco, colors: [sand]}
    - {match: [gold leaf accents, gold leaf], wall: painted plaster, materials: [gold leaf], colors: [golden]}
    - {match: [fabric wall hangings, wall hangings, tapestry], wall: fabric wall hangings, materials: [linen]}

  room size: []
  number of rooms:
    - {match: [open-plan, open plan, open space], plan: [open_plan]}
    - {match: [attached storage room, storage room], plan: [storage_room]}
  # Object items (one item of an "Objects in the Room" list) that no catalogue type names, and items
  # that are layout features; tried before the catalogue's names.
  objects in the room:
    - {match: [window seat], plan: [window_seat]}
    - {match: [beanbags, beanbag], objects: [{chair: bean bag chair}]}
    - {match: [bidet], objects: [{toilet: toilet}]}
    - {match: [canned goods], objects: [{row: canned goods row}]}
    - {match: [canvases], objects: [blank canvas, {rack: canvas storage rack}]}
    - {match: [commercial stoves, gas stove, stove, stoves], objects: [{range: commercial range}]}
    - {match: [flat-screen television, television, televisions, tv], objects: [{tv: flat screen tv}]}
    - {match: [hanging salamis, salami, salamis], objects: [cured ham leg]}
    - {match: [lighting rigs, lighting rig], objects: [stage light bar]}
    - {match: [misting sprinklers, sprinklers], objects: [{can: watering can}]}
    - {match: [oxygen tank], objects: [headwall oxygen outlet panel]}
    - {match: [pipe organ, organ], objects: [{piano: upright piano}]}
    - {match: [ring sizer], objects: [{tray: ring display tray}]}
    - {match: [sandbox], objects: [{mat: foam play mat}]}
    - {match: [sauna], objects: [{bench: rustic bench seat}]}
    - {match: [shelves stocked], objects: [{shelf: gondola shelf}]}
    - {match: [study carrels, carrels], objects: [{desk: student desk}]}
    - {match: [orchestra pit], objects: [{row: audience chair row}]}
    - {match: [break area], objects: [{table: break room table}]}
    - {match: [alphabet chart], objects: [alphabet poster]}
    - {match: [heated towel rail, towel rail], objects: [towel radiator]}
    - {match: [potted seedlings, seedlings], objects: [{tray: seedling tray}]}
    - {match: [bed frames, bed frame], objects: [{bed: double bed}]}
    - {match: [camping tents, tents, tent], objects: [teepee play tent]}
    - {match: [cashier desk, folding counter], objects: [{counter: checkout counter}]}
    - {match: [children's corner, children's play corner, play corner], objects: [{rug: "kids' rug"}, {bookcase: "children's low bookcase"}]}
    - {match: [climbing wall], objects: [{mat: foam play mat}, accessory pegboard wall]}
    - {match: [coffee bar, coffee station, hot cocoa bar], objects: [coffee self-service station]}
    - {match: [antique curiosities, curiosities], objects: [curio cabinet]}
    - {match: [control room window, drive-through window, kitchen window, large window, window overlooking], plan: [window_seat]}
    - {match: [conveyor belt, conveyor belts], objects: [belt conveyor section]}
    - {match: [dessert cart], objects: [dessert station]}
    - {match: [detergent dispenser], objects: [detergent vending machine]}
    - {match: [dish pit], objects: [{rack: dish rack cart}]}
    - {match: [fishing rods, golf clubs], objects: [{rack: back stock rack}]}
    - {match: [framed photographs, photographs], objects: [{photo: framed photo}]}
    - {match: [gaming console setup], objects: [gaming console cabinet, game console]}
    - {match: [home gym], objects: [{rack: dumbbell rack}, adjustable weight bench]}
    - {match: [hot tub], objects: [freestanding bathtub]}
    - {match: [information plaques, plaques], objects: [exhibit information panel]}
    - {match: [large chandelier, chandelier], objects: [crystal chandelier floor lamp]}
    - {match: [leather armchair, leather armchairs], objects: [{chair: leather club chair}]}
    - {match: [leather stools, stools], objects: [{stool: counter bar stool}]}
    - {match: [listening booth], objects: [{booth: vocal booth stand}]}
    - {match: [manicure station], objects: [{table: manicure table}]}
    - {match: [partition panels, partitions], objects: [privacy screen]}
    - {match: [phone charging bar], objects: [phone charging dock]}
    - {match: [potted plants], objects: [{plant: indoor monstera plant}]}
    - {match: [public records shelf, records], objects: [records cabinet]}
    - {match: [reading rug], objects: [{rug: "kids' rug"}]}
    - {match: [return slot], objects: [dvd return drop box]}
    - {match: [hanging shirts], objects: [closet hanging rod unit]}
    - {match: [metal lockers, lockers], objects: [{bank: locker bank}]}
    - {match: [produce bins], objects: [stacked produce crates]}
    - {match: [velvet seats], objects: [{row: concert seating row}]}
    - {match: [safety cages, safety cage], objects: [safety barrier fence]}
    - {match: [shipping containers], objects: [shipping box stack]}
    - {match: [shrink-wrap machines], objects: [packing station table]}
    - {match: [small fountain, fountain], objects: [indoor zen water fountain]}
    - {match: [fruit crates], objects: [stacked produce crates]}
    - {match: [raw materials], objects: [{rack: bulk storage rack}]}
    - {match: [used paperbacks, paperbacks], objects: [paperback book stack]}
    - {match: [sterilization station], objects: [autoclave]}
    - {match: [supervisor's station, supervisor station], objects: [{desk: office desk}]}
    - {match: [surgical robot], objects: [industrial robot arm]}
    - {match: [towel rack], objects: [towel radiator]}
    - {match: [toy kitchen], objects: [{toy: "kids' toy bead maze"}]}
    - {match: [trophy case], objects: [civic award trophy, glass display vitrine]}
    - {match: [vintage mirror], objects: [gilded wall mirror]}
    - {match: [walk-in fridge, wine fridge], objects: [{fridge: beverage fridge}]}
    - {match: [wooden beams], wall: wood paneling, materials: [oak]}
    - {match: [wrapping station], objects: [wrapping paper dispenser]}
    - {match: [x-ray machine], objects: [dental x-ray unit]}
