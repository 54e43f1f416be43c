# Floor and wall textures (read by pipeline/scene/textures.py), from the texture catalogue the
# `assets` stage extracts (Sweet Home 3D's DefaultTexturesCatalog: artifacts/assets/textures/,
# textures.parquet beside <texture_id>.png; ids are Sweet Home 3D's, e.g. woodenFloor).
#
# Each finish names a texture id of the catalogue and how it is laid:
# - tile_m: the side of one tile in metres [width, height]; omitted: the catalogue's own size;
# - contrast: how much of the texture's detail is kept around its mean (1 = all, 0 = flat);
# The texture is recoloured so that its mean is the room's floor or wall colour (the colour the
# house JSON states), so a "walnut" floor is walnut-brown whatever the photo's own colour.

floors:
  # the catalogue holds two wood floors: the parquet and old planks
  oak: {texture: woodenFloor}
  white oak: {texture: woodenFloor}
  walnut: {texture: woodenFloor}
  maple: {texture: woodenFloor}
  cherry wood: {texture: woodenFloor}
  teak: {texture: woodenFloor}
  mahogany: {texture: woodenFloor}
  beech: {texture: woodenFloor}
  ash wood: {texture: woodenFloor}
  bamboo: {texture: oldWoodenFloor, tile_m: [0.2, 0.2]}
  laminate: {texture: oldWoodenFloor}
  pine: {texture: oldWoodenFloor}
  birch: {texture: oldWoodenFloor}
  reclaimed wood: {texture: oldWoodenFloor}
  marble: {texture: greyTile, tile_m: [0.6, 0.6]}
  black marble: {texture: greyTile, tile_m: [0.6, 0.6]}
  granite: {texture: marbleWall, tile_m: [0.6, 0.6]}
  terrazzo: {texture: marbleWall, tile_m: [0.4, 0.4], contrast: 0.8}
  slate: {texture: darkBlueTile, tile_m: [0.5, 0.5]}
  travertine: {texture: stoneTiles}
  sandstone: {texture: pavingStone}
  stoneware: {texture: pavingStone}
  concrete: {texture: lightBlueTile, tile_m: [1.2, 1.2], contrast: 0.7}
  ceramic: {texture: beigeTile, tile_m: [0.3, 0.3]}
  porcelain: {texture: lightBlueTile, tile_m: [0.6, 0.6]}
  terracotta: {texture: redTiles}
  vinyl: {texture: blackAndWhiteTiles, contrast: 0.6}
  rubber: {texture: pebbles, tile_m: [0.3, 0.3], contrast: 0.3}
  cork: {texture: pebbles, tile_m: [0.3, 0.3], contrast: 0.5}
  wool: {texture: roughcast, tile_m: [0.3, 0.3], contrast: 0.5}
  jute: {texture: roughcast, tile_m: [0.2, 0.2], contrast: 0.7}

# a floor material not listed above
default_floor: {texture: stone3Wall, tile_m: [0.6, 0.6], contrast: 0.5}

# Walls: by the last words of the wall material ("cream painted plaster" -> "painted plaster").
walls:
  painted plaster: {texture: roughcast, tile_m: [0.4, 0.4], contrast: 0.35}
default_wall: {texture: roughcast, tile_m: [0.4, 0.4], contrast: 0.35}

# The outside, seen through windows and doors and over wall tops: a ground plane at floor level
# out to the horizon and a sky. Colours are RGB in [0, 1].
outside:
  ground: {texture: grass, rgb: [0.36, 0.5, 0.24], contrast: 0.8}
  ground_haze_m: 40.0  # at this distance the ground is half way to the horizon colour
  sky_horizon_rgb: [0.78, 0.86, 0.95]
  sky_zenith_rgb: [0.33, 0.53, 0.84]
