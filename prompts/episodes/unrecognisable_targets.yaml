# Library models that do not read as some of the names the houses give them: an object drawn
# with one of these models under a name holding one of its words (whole words, any case) is not
# a target (episodes rejects it: reason `unrecognisable_model`, the note its detail); it stays
# in the house as furniture, and in its class (episodes.target_rule "alike"). `names: all`:
# the model reads as none of its names. `sides` (some of front, side, back: pipeline/episodes/
# sight.py view_side): the model reads as those names only from these sides, and is a target
# seen from them (episodes rejects a target no goal cell sees so: `target_side_unreadable`).
# Found on a contact sheet of the 344 models of the default build's target pool (the height
# band's objects drawn with a model), each drawn from its front corner with the names the
# houses give it, on the Done frames of main's 452 episodes (docs/targets.md, "Every target
# named"), and on `python -m bench.target_models_sheet --library` (every model that can draw
# a target, alone, from its front, front corner, side and back at a Done view's distance).
# By asset_id.
models:
  blendswap_cc_0.highcabinet:
    names: [rack, arcade, glass, cooler, mirror, control]
    seen: a plain narrow pale cabinet; no rack, screen, glass door, mirror or control panel
  sweethome3d_default.washbasinwithcabinet:
    names: [arcade]
    seen: a bathroom washbasin on a cabinet, not an arcade cabinet
  blendswap_cc_0.table_football:
    names: [breakfast, dining]
    seen: a foosball table, its rods and players on top
  blendswap_cc_0.table:
    names: [hockey, craps]
    seen: a plain wooden trestle table; no rink or felt
  blendswap_cc_by.kitchenuppercabinet:
    names: [glass, display]
    seen: a plain white wall cabinet with solid doors
  scopia.office_box:
    names: [cardboard, bike]
    seen: a two-tone office cabinet, not a cardboard box
  blendswap_cc_0.relaxchair:
    names: [dental]
    seen: a chrome lounger, not a dental patient chair
  scopia.beach_chair:
    names: [dental]
    seen: a wheeled beach lounger, not a dental patient chair
  scopia.cendrier:
    names: all
    seen: a flat black square plate; from 1.5 m not an ashtray
  scopia.phone:
    names: all
    sides: [front, side]
    seen: a desk phone from its front and sides (keypad, handset); from behind a black slab
  infinigen.simple_bookcase_0004:
    names: all
    sides: [front]
    seen: open white shelves from the front; its back and ends are plain white panels
  scopia.doll_house:
    names: all
    sides: [front]
    seen: a doll house's open rooms from the front; from its ends and back a patterned box
  blendswap_cc_by.radio:
    names: all
    sides: [front]
    seen: an old radio's grille and dial from the front; a black slab from its end, a box
      from behind
  blendswap_cc_0.largefridge:
    names: all
    sides: [front]
    seen: a refrigerator's doors and handle from the front; a plain white box from its sides
  infinigen.bathroom_sink_0002:
    names: [vanity]
    seen: a pedestal washbasin (a brown oval bowl on a post), not a vanity cabinet
  scopia.vase3:
    names: [glass]
    seen: an opaque speckled dark bulb vase, nothing of glass
  katorlegaz.spray_bottle:
    names: all
    seen: a green bottle in loose pieces with a grey head; from 1.5 m no spray bottle
  infinigen.large_shelf_0001:
    names: all
    sides: [front]
    seen: black shelves from the front; its ends and back plain black panels
  infinigen.large_shelf_0002:
    names: all
    sides: [front]
    seen: open wooden shelves from the front; its ends and back plain brown panels
  infinigen.large_shelf_0003:
    names: all
    sides: [front]
    seen: white cubby shelves from the front; its ends and back plain panels
  infinigen.large_shelf_0004:
    names: all
    sides: [front]
    seen: white shelves from the front; its ends and back plain panels
  katorlegaz.full_bookcase:
    names: all
    sides: [front]
    seen: a bookcase full of books from the front; its ends and back plain grey
  sweethome3d_default.filledbookcase:
    names: all
    sides: [front]
    seen: a bookcase with books from the front; its ends and back plain brown
  blendswap_cc_by.bookcase:
    names: all
    sides: [front]
    seen: open wooden shelves from the front; its ends and back plain brown
  blendswap_cc_0.bookcase:
    names: all
    sides: [front]
    seen: a tall cabinet's doors from the front; its ends and back plain brown
  scopia.kids_shelves:
    names: all
    sides: [front]
    seen: dark shelves from the front; its ends and back plain dark panels
  infinigen.simple_bookcase_0002:
    names: all
    sides: [front]
    seen: low white shelves from the front; its ends and back plain white
  infinigen.simple_bookcase_0003:
    names: all
    sides: [front]
    seen: dark shelves from the front; its ends and back a speckled dark panel
  sweethome3d_default.clotheswasher:
    names: all
    sides: [front]
    seen: a washing machine's round door from the front; a grey box from its sides
  scopia.dryer_machine:
    names: all
    sides: [front]
    seen: a dryer's round door from the front; a white box from its sides
  scopia.clothes_washing_machine:
    names: all
    sides: [front]
    seen: a washing machine's round door from the front; a white box from its sides
  blendswap_cc_0.kalender:
    names: all
    sides: [front]
    seen: a calendar's page from the front; a grey card from behind
  blendswap_cc_by.laptop:
    names: all
    sides: [front]
    seen: a laptop's keyboard and screen from the front; a grey slab from its end and back
  sweethome3d_default.laptop:
    names: all
    sides: [front]
    seen: a laptop's keyboard and screen from the front; a grey slab from its end and back
  blendswap_cc_by.dresserwithdrawers:
    names: all
    sides: [front]
    seen: a dresser's drawers from the front; a plain brown box from its sides
  sweethome3d_default.glassdoorcabinet:
    names: all
    sides: [front]
    seen: a cabinet's glass doors from the front; a plain box from its sides
  blendswap_cc_by.microwave:
    names: all
    sides: [front]
    seen: a microwave's door from the front; loose white panels from its sides
  katorlegaz.filing_cabinet:
    names: all
    sides: [front]
    seen: a filing cabinet's drawers from the front; a plain box from its sides
  sweethome3d_default.chest:
    names: all
    sides: [front]
    seen: a chest of drawers from the front; a plain dark box from its sides
  blendswap_cc_by.wardrobe:
    names: all
    sides: [front]
    seen: a wardrobe's doors from the front; a plain brown box from its sides
  infinigen.dishwasher_0004:
    names: all
    sides: [front]
    seen: a dishwasher's door and handle from the front; a black box from its sides
  scopia.fireplace1:
    names: all
    sides: [front]
    seen: a fireplace's hearth from the front; a plain block from its sides
  sweethome3d_default.fridge:
    names: all
    sides: [front]
    seen: a refrigerator's door and handle from the front; a white box from its sides
  katorlegaz.fridge:
    names: all
    sides: [front]
    seen: a refrigerator's doors from the front; a plain box from its sides
  sweethome3d_default.fridgefreezer:
    names: all
    sides: [front]
    seen: a refrigerator's doors from the front; a grey box from its sides
  sweethome3d_default.wardrobe:
    names: all
    sides: [front]
    seen: a wardrobe's doors from the front; a plain box from its sides
  blendswap_cc_0.wardrobewithslidingdoors:
    names: all
    sides: [front]
    seen: sliding wardrobe doors from the front; a black box from its sides
  blendswap_cc_0.tennisracket:
    names: all
    sides: [front, back]
    seen: a racket's head from its faces; a line from its edge
  blendswap_cc_0.shelves:
    names: all
    sides: [front, back]
    seen: open cubbies from the front and back; a plain panel from its ends
  infinigen.food_box_0002:
    names: all
    sides: [front, back]
    seen: a printed cereal box from its faces; a thin slab from its ends
  infinigen.food_box_0004:
    names: all
    sides: [front, back]
    seen: a printed cereal box from its faces; a thin slab from its ends
  sweethome3d_default.bookcase:
    names: all
    sides: [front, back]
    seen: open shelves from the front and back; a plain panel from its ends
  scopia.apple_pc:
    names: all
    sides: [front, back]
    seen: a computer's screen from the front and back; loose pieces from its side
  katorlegaz.coffee_maker:
    names: all
    sides: [front, side]
    seen: a coffee maker's jug from the front and sides; a grey lump from behind
  blendswap_cc_by.piano:
    names: all
    sides: [front, side]
    seen: an upright piano's keys from the front and sides; a brown box from behind
  scopia.bathroom1:
    names: all
    sides: [front, side]
    seen: a washbasin on a cabinet from the front and sides; a box from behind
  infinigen.oven_0004:
    names: all
    sides: [front, side]
    seen: an oven's door and hob from the front and sides; a dark box from behind
  katorlegaz.stapler:
    names: all
    seen: a black blot from every side at 1.5 m
  scopia.old_jar:
    names: all
    seen: a speckled brown lump, not a jar
  blendswap_cc_0.speaker2:
    names: all
    seen: black fragments, not a speaker
  blendswap_cc_0.cissors_swap:
    names: all
    seen: orange specks from 1.5 m
  blendswap_cc_0.speaker3:
    names: all
    seen: a black box in pieces, its back open
  scopia.little_lamp2:
    names: all
    seen: an orange shade full of holes, not a green banker's lamp
  infinigen.beverage_fridge_0003:
    names: all
    seen: a dark green box from every side, nothing of a fridge
  blendswap_cc_0.cupboard:
    names: all
    seen: a white panel with coloured dots, nothing from behind
  infinigen.beverage_fridge_0001:
    names: all
    seen: a black and green box from every side
  blendswap_cc_0.caballito:
    names: all
    seen: loose sticks on the floor, not a rocking horse
  scopia.ficus:
    names: all
    seen: a pot under a cloud of specks, not a ficus
  scopia.jar:
    names: [glass]
    seen: an opaque speckled blue and white vase, nothing of glass
  blendswap_cc_0.refrigerator:
    names: all
    sides: [front]
    seen: a refrigerator's doors from the front; a black box from its sides and back
  blendswap_cc_0.verticalshelves:
    names: all
    sides: [front, back]
    seen: open shelves from the front and back; a plain panel from its ends
  infinigen.simple_bookcase_0001:
    names: all
    sides: [front]
    seen: dark green shelves from the front; a plain green box from its ends and back
  scopia.aquarium:
    names: all
    seen: a black box on a grey stand from every side, no water or fish
  sweethome3d_default.aquarium:
    names: all
    seen: a black box on a grey stand from every side, no water or fish
  scopia.dvd:
    names: all
    seen: a dark triangle of loose edges, not a DVD player
  blendswap_cc_0.riggedfan:
    names: all
    seen: loose orange and white shards, not a fan
  blendswap_cc_by.wirelessofficephone3:
    names: all
    seen: a black handset upright in a black cradle, 17 cm; at a Done view's distance a dark
      blot of 300 to 750 pixels from every side (a Done frame on a dark desk, 2026-12-24 sheet)
  blendswap_cc_by.clock:
    names: all
    seen: a 13 cm pale box with a grey dial on its front, 210 to 300 pixels alone at a Done
      view's distance; on a nightstand a pale box (2026-12-24 sheet)
  blendswap_cc_0.flacon:
    names: all
    seen: a black glass perfume bottle, 14 cm; in its Done frames a black blot of about 780
      pixels (mean lightness 15) against the frame's side, on two sheets running (2026-12-24)
  infinigen.jar_0004:
    names: all
    seen: a pale hexagonal jar that reads as one drawn alone, but in its Done frames, seen from
      close by or against a white shelf, a leaning pale slab (two sheets running, 2026-12-24)
  blendswap_cc_0.box:
    names: all
    seen: a blue plastic storage crate, open at the top; its names (parcel box, dock shipping
      box, corrugated box) are cardboard boxes (a Done frame's blue crate named "parcel box",
      2026-12-24)
  blendswap_cc_0.plant:
    names: all
    seen: a sapling of bare thin stems with a few small leaves in a red pot; its names (rubber
      plant, fiddle-leaf plant) have broad leaves (in a Done frame against a dark wall, a
      tangle of sticks, 2026-12-24)
