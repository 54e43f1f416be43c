# Modifier pools that turn the catalogue's base object types into open-vocabulary names
# ("rustic oak bread rack", "navy blue velvet armchair"); validated by pipeline/scene/catalogue.py.
# materials: name -> {rgb: [r, g, b] in 0-1 (the render colour), family: what kind of stuff it is}
# colors: name -> [r, g, b] in 0-1
# styles: name -> {materials: [...], colors: [...]}: what that style prefers (names from the pools)
# keyword_map: a word or phrase that may appear in a free-text attribute value (room style, theme,
#   era, wall treatment, flooring, lighting) -> {style, materials, colors} it suggests.

materials:
  oak: {rgb: [0.62, 0.45, 0.28], family: wood}
  white oak: {rgb: [0.74, 0.62, 0.47], family: wood}
  walnut: {rgb: [0.36, 0.24, 0.15], family: wood}
  pine: {rgb: [0.80, 0.65, 0.43], family: wood}
  maple: {rgb: [0.85, 0.72, 0.53], family: wood}
  cherry wood: {rgb: [0.56, 0.27, 0.17], family: wood}
  teak: {rgb: [0.60, 0.42, 0.22], family: wood}
  mahogany: {rgb: [0.45, 0.20, 0.13], family: wood}
  birch: {rgb: [0.88, 0.79, 0.63], family: wood}
  ash wood: {rgb: [0.80, 0.71, 0.56], family: wood}
  ebony: {rgb: [0.16, 0.12, 0.10], family: wood}
  cedar: {rgb: [0.67, 0.40, 0.25], family: wood}
  beech: {rgb: [0.83, 0.66, 0.47], family: wood}
  reclaimed wood: {rgb: [0.52, 0.42, 0.33], family: wood}
  plywood: {rgb: [0.84, 0.72, 0.54], family: wood}
  bamboo: {rgb: [0.86, 0.76, 0.50], family: wood}
  rattan: {rgb: [0.78, 0.63, 0.40], family: wood}
  wicker: {rgb: [0.72, 0.57, 0.36], family: wood}
  stainless steel: {rgb: [0.75, 0.76, 0.78], family: metal}
  brushed steel: {rgb: [0.64, 0.65, 0.66], family: metal}
  chrome: {rgb: [0.85, 0.86, 0.88], family: metal}
  brass: {rgb: [0.71, 0.58, 0.26], family: metal}
  copper: {rgb: [0.72, 0.45, 0.20], family: metal}
  bronze: {rgb: [0.55, 0.40, 0.20], family: metal}
  wrought iron: {rgb: [0.20, 0.20, 0.21], family: metal}
  cast iron: {rgb: [0.26, 0.26, 0.27], family: metal}
  aluminum: {rgb: [0.78, 0.79, 0.80], family: metal}
  galvanized steel: {rgb: [0.62, 0.65, 0.67], family: metal}
  powder-coated steel: {rgb: [0.30, 0.31, 0.33], family: metal}
  gold leaf: {rgb: [0.83, 0.69, 0.22], family: metal}
  silver: {rgb: [0.75, 0.75, 0.75], family: metal}
  marble: {rgb: [0.92, 0.91, 0.89], family: stone}
  black marble: {rgb: [0.12, 0.12, 0.13], family: stone}
  granite: {rgb: [0.45, 0.43, 0.42], family: stone}
  slate: {rgb: [0.30, 0.33, 0.36], family: stone}
  travertine: {rgb: [0.85, 0.78, 0.66], family: stone}
  terrazzo: {rgb: [0.86, 0.84, 0.80], family: stone}
  concrete: {rgb: [0.62, 0.62, 0.60], family: stone}
  sandstone: {rgb: [0.80, 0.68, 0.50], family: stone}
  quartz: {rgb: [0.93, 0.93, 0.92], family: stone}
  glass: {rgb: [0.80, 0.88, 0.90], family: glass}
  frosted glass: {rgb: [0.88, 0.91, 0.92], family: glass}
  smoked glass: {rgb: [0.35, 0.36, 0.37], family: glass}
  stained glass: {rgb: [0.50, 0.30, 0.55], family: glass}
  ceramic: {rgb: [0.93, 0.92, 0.88], family: ceramic}
  porcelain: {rgb: [0.96, 0.96, 0.94], family: ceramic}
  terracotta: {rgb: [0.80, 0.45, 0.30], family: ceramic}
  stoneware: {rgb: [0.62, 0.57, 0.50], family: ceramic}
  velvet: {rgb: [0.45, 0.15, 0.25], family: fabric}
  linen: {rgb: [0.87, 0.83, 0.75], family: fabric}
  cotton: {rgb: [0.94, 0.93, 0.90], family: fabric}
  wool: {rgb: [0.80, 0.76, 0.70], family: fabric}
  tweed: {rgb: [0.48, 0.42, 0.35], family: fabric}
  canvas: {rgb: [0.82, 0.77, 0.66], family: fabric}
  denim: {rgb: [0.25, 0.35, 0.52], family: fabric}
  silk: {rgb: [0.92, 0.88, 0.82], family: fabric}
  felt: {rgb: [0.40, 0.45, 0.40], family: fabric}
  boucle: {rgb: [0.93, 0.91, 0.86], family: fabric}
  jute: {rgb: [0.72, 0.60, 0.42], family: fabric}
  rope: {rgb: [0.76, 0.67, 0.50], family: fabric}
  mesh: {rgb: [0.18, 0.18, 0.20], family: fabric}
  leather: {rgb: [0.45, 0.28, 0.17], family: leather}
  faux leather: {rgb: [0.30, 0.22, 0.18], family: leather}
  suede: {rgb: [0.62, 0.48, 0.35], family: leather}
  plastic: {rgb: [0.90, 0.90, 0.90], family: plastic}
  acrylic: {rgb: [0.90, 0.93, 0.95], family: plastic}
  vinyl: {rgb: [0.35, 0.35, 0.38], family: plastic}
  rubber: {rgb: [0.15, 0.15, 0.15], family: plastic}
  fiberglass: {rgb: [0.88, 0.87, 0.82], family: plastic}
  melamine: {rgb: [0.95, 0.95, 0.93], family: plastic}
  laminate: {rgb: [0.78, 0.70, 0.58], family: plastic}
  resin: {rgb: [0.70, 0.60, 0.40], family: plastic}
  lacquer: {rgb: [0.55, 0.07, 0.07], family: other}
  cork: {rgb: [0.74, 0.58, 0.40], family: other}
  cardboard: {rgb: [0.70, 0.56, 0.38], family: other}
  paper: {rgb: [0.95, 0.94, 0.90], family: other}

colors:
  white: [0.97, 0.97, 0.97]
  off-white: [0.94, 0.93, 0.88]
  ivory: [1.00, 1.00, 0.94]
  cream: [0.99, 0.96, 0.82]
  beige: [0.90, 0.85, 0.74]
  sand: [0.87, 0.78, 0.62]
  tan: [0.82, 0.71, 0.55]
  taupe: [0.55, 0.49, 0.43]
  light gray: [0.80, 0.80, 0.80]
  gray: [0.55, 0.55, 0.55]
  slate gray: [0.44, 0.50, 0.56]
  charcoal: [0.21, 0.27, 0.31]
  black: [0.06, 0.06, 0.06]
  navy blue: [0.00, 0.00, 0.50]
  royal blue: [0.25, 0.41, 0.88]
  cobalt blue: [0.00, 0.28, 0.67]
  sky blue: [0.53, 0.81, 0.92]
  baby blue: [0.54, 0.81, 0.94]
  powder blue: [0.69, 0.88, 0.90]
  teal: [0.00, 0.50, 0.50]
  turquoise: [0.25, 0.88, 0.82]
  aqua: [0.00, 0.85, 0.85]
  mint green: [0.60, 1.00, 0.60]
  sage green: [0.70, 0.75, 0.60]
  olive green: [0.50, 0.50, 0.00]
  forest green: [0.13, 0.55, 0.13]
  emerald green: [0.31, 0.78, 0.47]
  hunter green: [0.21, 0.37, 0.23]
  lime green: [0.20, 0.80, 0.20]
  yellow: [1.00, 0.90, 0.10]
  pastel yellow: [0.99, 0.99, 0.59]
  mustard yellow: [0.88, 0.68, 0.13]
  golden: [0.85, 0.65, 0.13]
  amber: [1.00, 0.75, 0.00]
  orange: [1.00, 0.55, 0.00]
  burnt orange: [0.80, 0.33, 0.00]
  peach: [1.00, 0.80, 0.64]
  coral: [1.00, 0.50, 0.31]
  salmon: [0.98, 0.50, 0.45]
  red: [0.85, 0.10, 0.10]
  cherry red: [0.82, 0.04, 0.19]
  crimson: [0.86, 0.08, 0.24]
  burgundy: [0.50, 0.00, 0.13]
  maroon: [0.50, 0.00, 0.00]
  terracotta red: [0.80, 0.36, 0.27]
  rust: [0.72, 0.25, 0.05]
  pink: [1.00, 0.75, 0.80]
  pastel pink: [1.00, 0.82, 0.86]
  blush pink: [0.87, 0.66, 0.66]
  dusty rose: [0.73, 0.53, 0.56]
  hot pink: [1.00, 0.41, 0.71]
  magenta: [0.85, 0.00, 0.55]
  lavender: [0.71, 0.49, 0.86]
  lilac: [0.78, 0.64, 0.78]
  purple: [0.50, 0.00, 0.50]
  plum: [0.56, 0.27, 0.52]
  eggplant: [0.38, 0.25, 0.32]
  brown: [0.55, 0.35, 0.17]
  chocolate brown: [0.36, 0.20, 0.09]
  chestnut: [0.58, 0.27, 0.21]
  caramel: [0.76, 0.50, 0.24]
  walnut brown: [0.36, 0.25, 0.20]
  electric blue: [0.49, 0.98, 1.00]
  neon green: [0.22, 1.00, 0.08]
  silver gray: [0.75, 0.75, 0.78]

styles:
  rustic:
    materials: [reclaimed wood, pine, oak, wrought iron, jute, stoneware]
    colors: [brown, cream, sage green, rust, walnut brown]
  farmhouse:
    materials: [white oak, pine, galvanized steel, linen, ceramic]
    colors: [white, off-white, sage green, sand, charcoal]
  victorian:
    materials: [mahogany, velvet, brass, marble, porcelain]
    colors: [burgundy, hunter green, golden, plum, ivory]
  industrial:
    materials: [cast iron, concrete, reclaimed wood, galvanized steel, leather]
    colors: [charcoal, black, gray, rust, walnut brown]
  mid-century:
    materials: [walnut, teak, brass, wool, fiberglass]
    colors: [mustard yellow, teal, burnt orange, olive green, walnut brown]
  scandinavian:
    materials: [birch, ash wood, wool, linen, white oak]
    colors: [white, light gray, beige, sage green, powder blue]
  art deco:
    materials: [brass, black marble, velvet, gold leaf, smoked glass]
    colors: [black, golden, emerald green, navy blue, ivory]
  art nouveau:
    materials: [stained glass, bronze, walnut, wrought iron, silk]
    colors: [olive green, mustard yellow, dusty rose, amber, plum]
  modern:
    materials: [glass, chrome, quartz, leather, laminate]
    colors: [white, black, gray, slate gray]
  contemporary:
    materials: [white oak, brushed steel, boucle, quartz, glass]
    colors: [off-white, taupe, charcoal, sage green, sand]
  minimalist:
    materials: [white oak, concrete, linen, glass, melamine]
    colors: [white, off-white, light gray, black]
  traditional:
    materials: [cherry wood, mahogany, wool, brass, porcelain]
    colors: [burgundy, navy blue, cream, hunter green, golden]
  transitional:
    materials: [oak, linen, brushed steel, marble, wool]
    colors: [taupe, beige, gray, navy blue, ivory]
  bohemian:
    materials: [rattan, jute, cotton, terracotta, wicker]
    colors: [terracotta red, mustard yellow, teal, burnt orange, plum]
  coastal:
    materials: [white oak, rattan, linen, rope, glass]
    colors: [white, sky blue, sand, navy blue, aqua]
  nautical:
    materials: [teak, brass, canvas, rope, cotton]
    colors: [navy blue, white, red, golden]
  mediterranean:
    materials: [terracotta, wrought iron, travertine, ceramic, linen]
    colors: [terracotta red, cobalt blue, white, olive green, sand]
  tuscan:
    materials: [terracotta, walnut, wrought iron, travertine, stoneware]
    colors: [terracotta red, golden, olive green, burgundy, sand]
  french country:
    materials: [oak, linen, wrought iron, porcelain, wicker]
    colors: [cream, powder blue, lavender, golden, off-white]
  shabby chic:
    materials: [pine, cotton, wrought iron, porcelain, linen]
    colors: [pastel pink, white, mint green, cream, lilac]
  cottage:
    materials: [pine, wicker, cotton, ceramic, linen]
    colors: [cream, sage green, pastel yellow, baby blue, white]
  japanese:
    materials: [bamboo, cedar, paper, stoneware, linen]
    colors: [off-white, sand, charcoal, sage green, black]
  wabi-sabi:
    materials: [stoneware, reclaimed wood, linen, concrete, jute]
    colors: [sand, taupe, off-white, charcoal, olive green]
  chinoiserie:
    materials: [porcelain, ebony, silk, brass, lacquer]
    colors: [cobalt blue, white, cherry red, golden, emerald green]
  moroccan:
    materials: [ceramic, brass, wool, terracotta, cedar]
    colors: [cobalt blue, terracotta red, golden, teal, burnt orange]
  tropical:
    materials: [bamboo, rattan, teak, linen, wicker]
    colors: [emerald green, turquoise, coral, sand, lime green]
  colonial:
    materials: [mahogany, cherry wood, brass, cotton, wrought iron]
    colors: [hunter green, burgundy, cream, navy blue, brown]
  georgian:
    materials: [mahogany, marble, brass, silk, porcelain]
    colors: [powder blue, cream, sage green, golden, ivory]
  baroque:
    materials: [gold leaf, velvet, marble, walnut, silk]
    colors: [golden, crimson, burgundy, ivory, black]
  rococo:
    materials: [gold leaf, silk, porcelain, maple, marble]
    colors: [pastel pink, powder blue, golden, ivory, mint green]
  neoclassical:
    materials: [marble, gold leaf, mahogany, silk, bronze]
    colors: [ivory, golden, slate gray, powder blue, white]
  gothic:
    materials: [ebony, wrought iron, velvet, stained glass, slate]
    colors: [black, burgundy, plum, charcoal, crimson]
  craftsman:
    materials: [oak, cherry wood, copper, leather, stained glass]
    colors: [brown, olive green, amber, rust, cream]
  bauhaus:
    materials: [chrome, leather, glass, plywood, powder-coated steel]
    colors: [red, yellow, cobalt blue, black, white]
  memphis:
    materials: [laminate, plastic, terrazzo, acrylic]
    colors: [hot pink, yellow, turquoise, black, lime green]
  hollywood regency:
    materials: [velvet, gold leaf, black marble, glass, silk]
    colors: [emerald green, hot pink, golden, black, white]
  glam:
    materials: [velvet, chrome, glass, silk, quartz]
    colors: [blush pink, silver gray, golden, ivory, black]
  retro:
    materials: [vinyl, chrome, laminate, fiberglass, plastic]
    colors: [cherry red, turquoise, mustard yellow, cream, mint green]
  vintage:
    materials: [walnut, leather, brass, tweed, porcelain]
    colors: [dusty rose, mustard yellow, chocolate brown, cream, sage green]
  futuristic:
    materials: [acrylic, chrome, fiberglass, glass, aluminum]
    colors: [white, electric blue, silver gray, black]
  hi-tech:
    materials: [aluminum, brushed steel, glass, plastic, rubber]
    colors: [black, silver gray, slate gray, electric blue]
  cyberpunk:
    materials: [powder-coated steel, acrylic, rubber, smoked glass, vinyl]
    colors: [magenta, electric blue, black, neon green, purple]
  steampunk:
    materials: [brass, copper, leather, walnut, cast iron]
    colors: [chocolate brown, golden, rust, black, amber]
  brutalist:
    materials: [concrete, cast iron, slate, oak]
    colors: [gray, charcoal, light gray, black]
  loft:
    materials: [reclaimed wood, concrete, brushed steel, leather, glass]
    colors: [charcoal, caramel, gray, black, off-white]
  alpine:
    materials: [pine, cedar, wool, leather, wrought iron]
    colors: [cherry red, chocolate brown, cream, forest green, charcoal]
  log cabin:
    materials: [cedar, pine, wool, leather, cast iron]
    colors: [brown, rust, hunter green, cream, caramel]
  southwestern:
    materials: [terracotta, sandstone, wool, leather, pine]
    colors: [terracotta red, turquoise, sand, burnt orange, chocolate brown]
  eclectic:
    materials: [velvet, rattan, brass, walnut, ceramic]
    colors: [teal, mustard yellow, coral, plum, emerald green]
  playful:
    materials: [plastic, felt, birch, cotton, rubber]
    colors: [red, yellow, royal blue, lime green, orange]
  whimsical:
    materials: [felt, maple, cotton, acrylic, wicker]
    colors: [pastel pink, lavender, mint green, pastel yellow, baby blue]
  clinical:
    materials: [stainless steel, melamine, vinyl, glass, aluminum]
    colors: [white, light gray, powder blue, mint green]
  corporate:
    materials: [laminate, brushed steel, glass, faux leather, wool]
    colors: [charcoal, navy blue, gray, white, slate gray]
  zen:
    materials: [bamboo, teak, slate, linen, stoneware]
    colors: [sage green, sand, off-white, taupe, charcoal]
  medieval:
    materials: [oak, wrought iron, sandstone, wool, leather]
    colors: [brown, burgundy, charcoal, forest green, golden]
  space age:
    materials: [fiberglass, chrome, acrylic, vinyl]
    colors: [white, orange, silver gray, lime green]

keyword_map:
  # room style / theme / era
  farmhouse: {style: farmhouse}
  rustic: {style: rustic}
  country: {style: french country}
  barn: {style: rustic, materials: [reclaimed wood]}
  cabin: {style: log cabin}
  lodge: {style: alpine}
  chalet: {style: alpine}
  alpine: {style: alpine}
  victorian: {style: victorian}
  edwardian: {style: victorian}
  industrial: {style: industrial}
  warehouse: {style: loft}
  loft: {style: loft}
  urban: {style: loft}
  mid-century: {style: mid-century}
  midcentury: {style: mid-century}
  1950s: {style: retro}
  1960s: {style: mid-century}
  1970s: {style: retro, colors: [burnt orange, mustard yellow, chocolate brown]}
  1980s: {style: memphis}
  1920s: {style: art deco}
  roaring twenties: {style: art deco}
  art deco: {style: art deco}
  gatsby: {style: art deco}
  art nouveau: {style: art nouveau}
  scandinavian: {style: scandinavian}
  nordic: {style: scandinavian}
  hygge: {style: scandinavian, materials: [wool]}
  modern: {style: modern}
  contemporary: {style: contemporary}
  minimalist: {style: minimalist}
  minimal: {style: minimalist}
  sleek: {style: modern}
  traditional: {style: traditional}
  classic: {style: traditional}
  transitional: {style: transitional}
  bohemian: {style: bohemian}
  boho: {style: bohemian}
  coastal: {style: coastal}
  beach: {style: coastal}
  seaside: {style: coastal}
  nautical: {style: nautical}
  marine: {style: nautical}
  pirate: {style: nautical, materials: [reclaimed wood]}
  mediterranean: {style: mediterranean}
  greek: {style: mediterranean, colors: [white, cobalt blue]}
  tuscan: {style: tuscan}
  italian: {style: tuscan}
  french: {style: french country}
  provincial: {style: french country}
  parisian: {style: french country}
  shabby chic: {style: shabby chic}
  cottage: {style: cottage}
  cottagecore: {style: cottage}
  english: {style: cottage}
  japanese: {style: japanese}
  zen: {style: zen}
  asian: {style: japanese}
  oriental: {style: chinoiserie}
  chinese: {style: chinoiserie}
  wabi-sabi: {style: wabi-sabi}
  moroccan: {style: moroccan}
  middle eastern: {style: moroccan}
  tropical: {style: tropical}
  jungle: {style: tropical, colors: [forest green, emerald green]}
  hawaiian: {style: tropical}
  safari: {style: tropical, colors: [tan, olive green]}
  colonial: {style: colonial}
  georgian: {style: georgian}
  regency: {style: georgian}
  baroque: {style: baroque}
  rococo: {style: rococo}
  royal: {style: baroque}
  palace: {style: baroque}
  neoclassical: {style: neoclassical}
  classical: {style: neoclassical}
  gothic: {style: gothic}
  spooky: {style: gothic}
  haunted: {style: gothic}
  medieval: {style: medieval}
  castle: {style: medieval}
  magical kingdom: {style: whimsical, colors: [lavender, golden]}
  fairy tale: {style: whimsical}
  fantasy: {style: whimsical}
  whimsical: {style: whimsical}
  playful: {style: playful}
  colorful: {style: playful}
  kids: {style: playful}
  children: {style: playful}
  craftsman: {style: craftsman}
  arts and crafts: {style: craftsman}
  mission: {style: craftsman}
  bauhaus: {style: bauhaus}
  memphis: {style: memphis}
  postmodern: {style: memphis}
  hollywood: {style: hollywood regency}
  glamorous: {style: glam}
  glam: {style: glam}
  luxurious: {style: glam}
  luxury: {style: glam}
  opulent: {style: baroque}
  elegant: {style: transitional}
  retro: {style: retro}
  diner: {style: retro}
  vintage: {style: vintage}
  antique: {style: vintage}
  old-fashioned: {style: vintage}
  futuristic: {style: futuristic}
  sci-fi: {style: futuristic}
  space: {style: space age}
  space age: {style: space age}
  high-tech: {style: hi-tech}
  hi-tech: {style: hi-tech}
  tech: {style: hi-tech}
  cyberpunk: {style: cyberpunk}
  steampunk: {style: steampunk}
  brutalist: {style: brutalist}
  southwestern: {style: southwestern}
  desert: {style: southwestern}
  western: {style: southwestern}
  eclectic: {style: eclectic}
  clinical: {style: clinical}
  sterile: {style: clinical}
  medical: {style: clinical}
  corporate: {style: corporate}
  professional: {style: corporate}
  business: {style: corporate}
  # wall treatment
  exposed brick: {style: industrial, colors: [terracotta red, rust]}
  brick: {colors: [terracotta red, rust]}
  wood paneling: {materials: [oak, walnut]}
  wood-paneled: {materials: [oak, walnut]}
  wainscoting: {style: traditional, colors: [white, cream]}
  wallpaper: {style: vintage}
  floral: {style: cottage, colors: [pastel pink, sage green]}
  tile-patterned: {materials: [ceramic]}
  tiled: {materials: [ceramic, porcelain]}
  mosaic: {materials: [ceramic, glass]}
  stone: {materials: [sandstone, slate]}
  plaster: {colors: [off-white, sand]}
  stucco: {style: mediterranean}
  mural: {style: eclectic}
  artistic paintings: {style: eclectic}
  gallery: {style: contemporary, colors: [white]}
  calming color: {colors: [sage green, powder blue, lavender]}
  calming: {colors: [sage green, powder blue, sand]}
  soothing: {colors: [sage green, powder blue, lavender]}
  neutral: {colors: [beige, taupe, off-white]}
  earthy: {colors: [terracotta red, olive green, sand, brown]}
  earth tones: {colors: [terracotta red, olive green, sand, brown]}
  monochrome: {colors: [black, white, gray]}
  pastel: {colors: [pastel pink, mint green, baby blue]}
  bold: {colors: [cobalt blue, crimson, mustard yellow]}
  vibrant: {colors: [hot pink, turquoise, orange]}
  dark: {colors: [charcoal, black, navy blue]}
  moody: {colors: [charcoal, eggplant, hunter green]}
  # flooring
  hardwood: {materials: [oak, walnut, maple]}
  parquet: {materials: [oak, walnut]}
  wooden: {materials: [oak, pine]}
  bamboo: {materials: [bamboo]}
  cork: {materials: [cork]}
  carpet: {materials: [wool]}
  carpeted: {materials: [wool]}
  soft and cushioned: {materials: [wool, felt, rubber]}
  cushioned: {materials: [felt, rubber]}
  plush: {materials: [velvet, wool]}
  rubber: {materials: [rubber]}
  hard: {materials: [concrete, ceramic, oak]}
  tile: {materials: [ceramic, porcelain]}
  ceramic: {materials: [ceramic]}
  porcelain: {materials: [porcelain]}
  marble: {materials: [marble]}
  granite: {materials: [granite]}
  slate: {materials: [slate]}
  terrazzo: {materials: [terrazzo]}
  concrete: {materials: [concrete]}
  polished concrete: {materials: [concrete]}
  linoleum: {materials: [vinyl]}
  vinyl: {materials: [vinyl]}
  laminate: {materials: [laminate]}
  epoxy: {materials: [resin]}
  # materials named directly in a description
  chrome: {materials: [chrome]}
  brass: {materials: [brass]}
  copper: {materials: [copper]}
  steel: {materials: [stainless steel, brushed steel]}
  metal: {materials: [brushed steel, wrought iron]}
  iron: {materials: [wrought iron, cast iron]}
  gold: {materials: [gold leaf], colors: [golden]}
  golden: {colors: [golden]}
  silver: {materials: [silver], colors: [silver gray]}
  glass: {materials: [glass]}
  velvet: {materials: [velvet]}
  leather: {materials: [leather]}
  linen: {materials: [linen]}
  rattan: {materials: [rattan]}
  wicker: {materials: [wicker]}
  oak: {materials: [oak]}
  walnut: {materials: [walnut]}
  pine: {materials: [pine]}
  teak: {materials: [teak]}
  mahogany: {materials: [mahogany]}
  reclaimed: {materials: [reclaimed wood]}
  plastic: {materials: [plastic]}
  acrylic: {materials: [acrylic]}
  # lighting
  bright: {colors: [white, pastel yellow]}
  natural light: {colors: [white, sand]}
  sunlit: {colors: [pastel yellow, white]}
  warm ambient: {colors: [amber, caramel, cream]}
  warm: {colors: [amber, caramel, terracotta red]}
  cozy: {colors: [amber, caramel, burgundy]}
  dim: {colors: [charcoal, amber]}
  dimmed: {colors: [charcoal, amber]}
  candlelit: {colors: [amber, golden]}
  soft lighting: {colors: [cream, peach]}
  cool: {colors: [powder blue, light gray]}
  fluorescent: {style: clinical}
  neon: {style: cyberpunk, colors: [hot pink, electric blue, neon green]}
  led: {colors: [electric blue, white]}
  dramatic: {colors: [black, crimson]}
  spotlight: {colors: [black, white]}
