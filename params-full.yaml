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
