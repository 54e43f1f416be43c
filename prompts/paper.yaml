# The DivScene paper's reference numbers (Wang et al.), printed beside ours in metrics, README and
# the dataset card. The one copy: pipeline/paper.py reads it.

# tab:dataset_comparison (Scene Collection): per-house averages over each dataset;
# distinct_object_types is its "Obj. types" row.
dataset_comparison:
  ProcTHOR:
    scene_types: 4
    rooms_per_house: 3.78
    room_size_m2: 25.21
    object_types_per_house: 16.25
    objects_per_house: 35.64
    distinct_object_types: 38
  iTHOR:
    scene_types: 4
    rooms_per_house: 1.00
    room_size_m2: 34.24
    object_types_per_house: 30.92
    objects_per_house: 47.26
    distinct_object_types: 116
  DivScene:
    houses: 4614
    scene_types: 81
    rooms_per_house: 2.35
    room_size_m2: 30.15
    object_types_per_house: 32.17
    objects_per_house: 111.42
    distinct_object_types: 22696

# Section 3: the split (Hugging Face split names) and the episodes.
houses_per_split: {train: 4506, validation: 27, test: 81}
episodes:
  episodes: 22962
  target_types: 5707

# The appendix's action table, in percent, before and after post-processing.
action_share_pct:
  before: {MoveAhead: 77.94, RotateLeft: 6.89, RotateRight: 6.87, Done: 8.30}
  after: {MoveAhead: 49.32, RotateLeft: 15.72, RotateRight: 15.72, Done: 19.24}

# Table 2, the Random row: SR, SPL, SEL in percent (the paper's "valid" is our validation).
random_agent:
  validation: {sr: 9.26, spl: 8.19, sel: 9.26}
  test: {sr: 6.79, spl: 5.77, sel: 6.79}
