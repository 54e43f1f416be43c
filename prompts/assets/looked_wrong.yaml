# Models left out after looking at them (assets rejects each: reason `looked_wrong`, the note
# its detail). Found on the contact sheet of the 176 models the view check rejected before its
# twins (pipeline/assets/views.py two_sided_where_seen), drawn as the renderer draws them
# (front faces only, z-buffered) with their twins: these stay wrong with every face drawn, since
# what is wrong is their geometry, not which way their faces point. By asset_id (Infinigen's:
# factory and seed).
models:
  infinigen.coffee_table_0001: no top (Infinigen's glass top left no faces); a frame on legs
  infinigen.coffee_table_0002: no top (Infinigen's glass top left no faces); a frame on legs
  infinigen.coffee_table_0003: no top (Infinigen's glass top left no faces); a frame on legs
  infinigen.side_table_0001: no top; a frame on legs
  infinigen.side_table_0003: no top; a frame on legs
  infinigen.table_dining_0001: no top; a frame on legs
  infinigen.table_dining_0003: no top; a frame of panels
  infinigen.table_dining_0004: no top; a frame of panels
  infinigen.single_cabinet_0001: shattered by decimation (panels as loose shards)
  infinigen.single_cabinet_0002: shattered by decimation (panels as loose shards)
  infinigen.single_cabinet_0003: shattered by decimation (panels as loose shards)
  infinigen.single_cabinet_0004: shattered by decimation (panels as loose shards)
  infinigen.jar_0002: shattered by decimation (loose shards)
  scopia.vase2: mostly see-through strips (its glass has no faces)
  scopia.com_bath2_esponja: a cloud of loose flakes, not a sponge
  scopia.com_bath2_peineta: loose fragments, not a comb
  scopia.kids_wooden_desk: loose boards and sticks
  scopia.basic_camera: broken into loose pieces
  scopia.seat_leon: speckled, holes all over the body
  scopia.sandwichmaker: black shards round a grey plate
  katorlegaz.wall_spotlight: parts floating apart from the lamp
  blendswap_cc_by.breadbox: spikes sticking out of a loaf
  blendswap_cc_0.silla2: the seat floating above a loose base
  # seen on artifacts/assets/infinigen_sheet.png after the twins (the two tables passed the
  # check before it too; the bar chairs were among the 176)
  infinigen.coffee_table_0004: no top; a frame on panels
  infinigen.side_table_0004: no top; a frame on panels
  infinigen.bar_chair_0001: no seat; a ring on a post
  infinigen.bar_chair_0004: no seat; a ring on legs
