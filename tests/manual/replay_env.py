"""Replay every episode of a built dataset through the step API (pipeline/env.py NavEnv) and
count the frames equal, byte for byte, to the stored ones (run by hand from the repository
root, on the build in artifacts/: `.venv/bin/python tests/manual/replay_env.py`)."""
from pathlib import Path

import pyarrow.parquet as pq

from pipeline.env import NavEnv
from pipeline.hf_shards import shard_paths

steps = {}
for shard in shard_paths(Path("artifacts/episodes/steps")):
    t = pq.read_table(shard, columns=["episode_id", "step", "image", "action"])
    for r in t.to_pylist():
        steps.setdefault(r["episode_id"], []).append((r["step"], r["action"], r["image"]["bytes"]))
same = differ = episodes = successes = 0
with NavEnv("artifacts", "params.yaml") as env:
    for eid in env.episode_ids:
        obs, _ = env.reset(eid)
        for n, action, image in sorted(steps[eid]):
            if obs["image"] == image:
                same += 1
            else:
                differ += 1
                print("differs", eid, n)
            obs, reward, term, trunc, info = env.step(action)
        episodes += 1
        successes += info.get("success", False)
print(f"{episodes} episodes, {same} frames byte-identical, {differ} differ, {successes} successes")
