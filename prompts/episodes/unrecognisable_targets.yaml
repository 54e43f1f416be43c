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
