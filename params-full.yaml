# The paper's scale (DivScene, section 3): 4,614 accepted descriptions and houses, split
# 4,506 train / 27 valid / 81 test (one test house for each of the 81 scene types), 5 episodes
# per train house and 4 per valid/test house: about 23,000 episodes and, at about 12 steps an
# episode, about 284,000 frames before post-processing.
#
# An overlay: only the keys that differ from params.yaml, merged over it section by section
# (pipeline/profile.py); every other key is params.yaml's. Build it with `make repro-full` (see
# the Makefile); `make bench` projects its wall time on this machine.

describe:
  n_houses: 4614

layout:
  split:
    test_scene_types: 81  # one test house for each scene type
    valid_houses: 27

assets:  # more Infinigen variants: the default's factories, twice the seeds of each
  sources:
    - kind: debian
      package: sweethome3d-furniture
      version: 1.8-1
      sha256: 3ccb90c63f9525e887a767b9cd5c8b6933b8b6b2973a615a5359ee68a2118668
    - kind: debian
      package: sweethome3d
      version: 7.0.2+dfsg-3
      sha256: 54bce4394ae763da1ffccff8f025565ce7161dc6934371e07480034ef155c411
    - kind: infinigen  # not every factory of the table: the default leaves out the ones whose
      # models looked wrong on a contact sheet of every seed (docs/assets.md)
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
      seeds: 8
      seeds_of: {BookFactory: 16, BottleFactory: 24}
      timeout_s: 180
      bake_px: 256
