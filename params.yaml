# The embedded default: a small but complete dataset (about 100 houses, all 81 scene types,
# every split) that `make repro` builds in minutes on 2 cores. The full DivScene-scale profile
# is params-full.yaml (see README).
seed: 0

execution:          # how work runs; never changes outputs, so no stage declares it
  workers: 0        # 0: all cores
  backend: local    # local | ray
  ray_address: null

describe:
  n_houses: 100
  spare_fraction: 0.01  # spare descriptions for houses layout cannot make valid
  rouge_threshold: 0.8
  attributes_weights: [0.4, 0.5, 0.1]
  n_exemplars: 5
  max_candidates: 0   # 0: 20 x n_houses
  batch_size: 64
  llm:
    backend: offline  # offline (a seeded sampler, not a language model) | openai
    base_url: http://127.0.0.1:8000/v1
    model: offline-sampler
    temperature: 1.4
    max_tokens: 256
    api_key_env: OPENAI_API_KEY
    concurrency: 4
    timeout_s: 60
    max_retries: 5
    backoff_s: 1.0
    max_consecutive_failures: 20  # unusable answers in a row (errors, garbage): the run stops
    cache_dir: .cache/llm

assets:             # free 3D model libraries (pipeline/assets/, README "3D model libraries")
  library: sources  # sources: convert the models of `sources` | procedural: no library models
  sources:          # Debian's Sweet Home 3D packages, fetched once into cache_dir by apt-get
    - kind: debian
      package: sweethome3d-furniture
      version: 1.8-1
      sha256: 3ccb90c63f9525e887a767b9cd5c8b6933b8b6b2973a615a5359ee68a2118668
    - kind: debian
      package: sweethome3d
      version: 7.0.2+dfsg-3
      sha256: 54bce4394ae763da1ffccff8f025565ce7161dc6934371e07480034ef155c411
    - kind: infinigen  # Infinigen's procedural factories (prompts/assets/infinigen.yaml), in
      # their own venv (`make infinigen`); models cached in cache_dir/infinigen/
      factories: [BottleFactory, BowlFactory, CanFactory, CupFactory, FoodBagFactory,
                  FoodBoxFactory, JarFactory, PanFactory, PlateFactory, PotFactory,
                  WineglassFactory, ChairFactory, BarChairFactory, SofaFactory,
                  ArmChairFactory, PillowFactory, TableDiningFactory,
                  CoffeeTableFactory, SideTableFactory, SimpleBookcaseFactory,
                  LargeShelfFactory, CellShelfFactory, TVStandFactory, SingleCabinetFactory,
                  SimpleDeskFactory, SidetableDeskFactory, DeskLampFactory, FloorLampFactory,
                  CeilingLightFactory, BeverageFridgeFactory, DishwasherFactory, OvenFactory,
                  TVFactory, MonitorFactory, ToiletFactory, BathroomSinkFactory,
                  StandingSinkFactory, BathtubFactory, TowelFactory, VaseFactory,
                  BookFactory, BookStackFactory, BookColumnFactory, WallArtFactory,
                  MirrorFactory, WallShelfFactory, SnakePlantFactory, SpiderPlantFactory]
      seeds: 4          # seeds 1..4 of each factory (0: none)
      seeds_of: {BookFactory: 8, BottleFactory: 12}  # more of these: the names they draw are many
      timeout_s: 180    # a model taking longer is left out (rejected: timeout)
      bake_px: 256      # the baked colour texture's side
    # - {kind: sh3f, path: /folder/of/sh3f/files}
    # - {kind: objathor, path: ~/.objathor-assets/2023_09_23, max_assets: 0}
  cache_dir: .cache/assets
  max_triangles: 2000       # per model, after decimation (thin parts may keep more)
  full_budget_side_m: 1.5   # models smaller than this (largest side) get proportionally fewer
  min_triangles: 200        # but at least this many (a cup needs no sofa's triangles)
  texture_px: 256           # longest side of a model's texture atlas
  catalogue_texture_px: 512 # floor and wall textures

layout:
  wall_height_m: 2.7
  wall_thickness_m: 0.1
  min_side_m: 3.0
  max_side_m: 8.0
  mean_rooms: 2.35
  max_rooms: 5
  mean_room_m2: 30.0
  l_shape_fraction: 0.25
  objects_per_m2: 2.8
  max_floor_coverage: 0.4
  door_clearance_m: 1.0
  max_house_attempts: 3
  n_pictures: 6
  match:            # library models (artifacts/assets) in place of procedural shapes
    enabled: true
    threshold: 0.5  # text x size x placement score a model needs (0-1)
    max_stretch: 1.5  # a model's proportions change at most this much between two sides
    openings: true   # doors get the libraries' door frames (their clear passage fitted to the
                     # hole), windows their window models (glass left out: the outside shows)
    prefer_library: 0.28 # share of the types without a model a room leaves out (holders stay);
                          # the draw prefers types with one, as Holodeck draws from its assets (0: off)
    library_copies: 8.0   # a small type a model draws takes up to this many times its catalogue
                          # maximum (the preference on; the room's budgets still hold)
    library_max_copies: 30  # but at most this many of one type in a room (the catalogue's largest
                            # quantity), unless the catalogue itself allows more
    holder_copies: 8.0    # a holder a model draws (a shelf, a table) takes up to this many times its
                          # catalogue maximum (the preference on; the room's budgets still hold)
    wall_copies: 3.0      # a wall object a model draws (a picture, a clock) takes up to this many
                          # times its catalogue maximum (the preference on; the wall budget holds)
    library_share: 0.85   # a room raises counts of types without a model only while this share
                          # of its objects stays drawn with one (the preference on)
    unmatched_single: true  # a type without a model (not a holder, not named, not around another)
                          # starts at one copy, not its catalogue minimum (the preference on)
    variety: 0.75         # good matches: a model scoring the threshold and this share of the best
                          # one's score draws the type too (1: the best alone, one look per type)
    models_per_name: 3    # how many of its type's good matches one display name wears, each name
                          # its own subset; an object wears one of its name's by its seed
    small_models_per_name: 4  # the same for a small type (on surfaces): a shelf of one name's
                              # cans or books shows more looks
  split:
    test_scene_types: 16
    valid_houses: 8
  planner: catalogue  # catalogue | llm: a model plans rooms, materials, objects, constraints
                      # (README "Planning houses with a local model"); the catalogue fills in
  llm:                # the planner's server (layout.planner: llm), any OpenAI-compatible one
    backend: openai
    base_url: http://127.0.0.1:8000/v1
    model: qwen2.5-7b-instruct
    temperature: 0.0
    max_tokens: 1024
    api_key_env: OPENAI_API_KEY
    concurrency: 4
    timeout_s: 60
    max_retries: 5
    backoff_s: 1.0
    max_consecutive_failures: 20
    cache_dir: .cache/llm

sim:
  width: 300
  height: 300
  fov_deg: 90
  eye_height_m: 1.5
  horizon_deg: 30
  agent_radius_m: 0.2
  agent_height_m: 1.8
  step_m: 0.25
  visibility_distance_m: 1.5
  min_visible_pixels: 10
  renderer: raster    # raster (numpy, TinyRenderer's frames ~7x faster), tiny (pybullet), egl (GPU)
  shading: textured   # raster: textured (textures, sun, sky and ground) or flat (TinyRenderer's)
  textures_dir: artifacts/assets/textures  # the texture catalogue (assets stage)
  sun_direction: [0.36, 0.8, 0.48]  # towards the sun, house frame (y up), when a house has none
  light_ambient: 0.55
  light_sun: 0.5

grid:
  cell_size_m: 0.25
  min_room_cells: 5
  step_over_m: 0.05   # objects whose top is this low (rugs, mats) are walked over
  n_pictures: 6

episodes:
  per_train_house: 5
  per_eval_house: 4
  target_min_height_m: 0.3
  target_max_height_m: 2.0
  min_steps: 5
  max_steps: 12
  max_retries: 5
  start_beyond_class_range: true  # a start farther than sim.visibility_distance_m from every
                                  # object of the target's class (none in reach by turning)
  goal_candidates: 30  # the reachable cells nearest the target a Done view is sought from
  strata_waves: 5  # the houses draw their targets in this many waves, in order, each wave's
                   # weights per kind and size asking for what the build's earlier houses
                   # left short of the pool's shares (pipeline/episodes/strata_plan.py)
  min_target_pixels: 450  # the least target area (pixels) a Done frame shows: 0.5% of 300x300
  min_target_share: 0.8   # the least share of the target's whole silhouette a Done frame shows
  whole_target_in_frame: false  # a Done frame must show the target wholly inside it
  whole_in_frame_under_m: 0.3   # ... and so must a target whose box's largest side is under this
  whole_in_frame_on_walls: true  # ... and so must a wall object (a sign, a mirror, a sconce)
  min_target_side_px: 32  # the least height and width (pixels) of the target's silhouette in it
  min_face_share: 0.8      # goal cells see at least this share of the target's widest side
  top_in_frame_above_m: 1.5  # a target whose box's top is above this shows its top (its
                             # silhouette clear of the frame's top edge: sim.eye_height_m)
  min_target_contrast: 0.3  # the least share of the target's outline that stands out (a
                            # CIELab step of 10 or more) from what lies round it in the frame
  dark_target_lightness: 30   # a target this dark in its Done frame (its pixels' mean CIELab
  dark_target_min_pixels: 700 # L*) shows at least this many pixels (a dark radio: a blot)
  edge_clearance_px: 8  # of the Done views with the target wholly inside the frame, those
                        # with its silhouette this many pixels clear of every edge come first
  edge_clearance_required: true  # ... and a target that must be wholly inside is used only
                                 # from such a view (a mug in the frame's corner reads as cut)
  targets_with_model_only: true  # with a library: targets only among objects drawn with a model
  exclude_unrecognisable_models: true  # ... and none whose model does not read as its name
                                       # (prompts/episodes/unrecognisable_targets.yaml)
  max_actions: 20         # per episode, Done included (the DivScene release: 20)
  image_format: png
  jpeg_quality: 90
  n_pictures: 6
  # the steps files, which publish's steps config is (the same bytes, stored once): row groups
  # of whole houses of up to this many rows, shards of at most this size (MB)
  steps_rows_per_group: 100
  steps_shard_size_mb: 256

instruct:
  history_steps: 8
  history_images: 4
  variant: cot        # cot | no_cot | gold_diff | diff_equation

postprocess:
  moveahead_keep: 0.25

publish:
  shard_size_mb: 256         # every config but steps (episodes.steps_shard_size_mb)
  image_rows_per_group: 100  # sft and sft_full (steps: episodes.steps_rows_per_group)
  rows_per_group: 10000
  license: mit      # of what the pipeline generates and of its code (LICENSE); the card adds
                    # the licences of the library models and textures the frames show
  project_url: null # this project's home page, linked from the card (null: named, no link)

eval:
  max_steps: 200            # decisions per episode, Done included (the paper: 200)
  agents: [oracle, random]  # what the `eval` stage runs; `divscene eval --agent` runs any of
                            # oracle | random | forward | openai
  require_done: false       # true: success also needs the agent to have said Done
  unparsable_limit: 3       # unparsable answers in a row that end an episode
  llm:                      # the openai agent: any OpenAI-compatible vision chat server
    backend: openai
    base_url: http://127.0.0.1:8000/v1
    model: gpt-4o
    temperature: 0.0
    max_tokens: 512
    api_key_env: OPENAI_API_KEY
    concurrency: 4
    timeout_s: 60
    max_retries: 5
    backoff_s: 1.0
    max_consecutive_failures: 20
    cache_dir: .cache/llm
