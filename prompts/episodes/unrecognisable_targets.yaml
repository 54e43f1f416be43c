# Library models that do not read as some of the names the houses give them: an object drawn
# with one of these models under a name holding one of its words (whole words, any case) is not
# a target (episodes rejects it: reason `unrecognisable_model`, the note its detail); it stays
# in the house as furniture, and in its class (episodes.target_rule "alike"). `names: all`:
# the model reads as none of its names. Found on a contact sheet of the 344 models of the
# default build's target pool (the height band's objects drawn with a model), each drawn from
# its front corner with the names the houses give it, and on the Done frames of main's 452
# episodes (docs/targets.md, "Every target named"). By asset_id.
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
