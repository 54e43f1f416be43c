"""Pairs each episode with its steps while streaming both files in dataset order."""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator, Mapping
from itertools import groupby
from pathlib import Path

from pipeline.instruct.build import InstructError
from pipeline.io import temp_path
from schemas.episode import Episode, Step
from schemas.sample import Sample
from schemas.vocab import SPLITS


def episodes_with_steps(episodes: Iterable[Episode],
                        steps: Mapping[str | None, Iterable[Step]]
                        ) -> Iterator[tuple[Episode, list[Step]]]:
    """Each episode with its steps. `steps`: one stream per split (the steps' file sets,
    pipeline/hf_shards.py `iter_split_records`), each in the episodes' order; key None: one
    stream of every split."""
    groups = {split: groupby(stream, key=lambda s: s.episode_id)
              for split, stream in steps.items()}
    for episode in episodes:
        split = episode.split if episode.split in groups else None
        group = next(groups[split], None) if split in groups else None
        if group is None:
            raise InstructError(f"episode {episode.episode_id}: no steps (steps end early)")
        episode_id, episode_steps = group
        if episode_id != episode.episode_id:
            raise InstructError(f"steps are out of order: expected {episode.episode_id}, "
                                f"found {episode_id}")
        yield episode, list(episode_steps)
    for stream in groups.values():
        extra = next(stream, None)
        if extra is not None:
            raise InstructError(f"steps of unknown episode {extra[0]}")


def llava_record(sample: Sample, image_token: str = "<image>") -> dict:
    """The DivScene release's LLaVA conversation layout for one sample, and its `split` (the
    release's loaders read `id`, `image` and `conversations` and ignore other keys), so a file
    that holds several splits still says which is which."""
    user, assistant = sample.messages[0], sample.messages[1]
    value = "".join(p.text if p.type == "text" else image_token for p in user.content)
    return {
        "id": sample.sample_id,
        "split": sample.split,
        "image": [image.path for image in sample.images],
        "conversations": [
            {"from": "human", "value": value},
            {"from": "gpt", "value": "".join(p.text or "" for p in assistant.content)},
        ],
    }


class JsonListWriter:
    """Streams a JSON list to disk; the file appears under its name only when complete."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.tmp = temp_path(path)
        self._file = self.tmp.open("w")
        self._file.write("[")
        self._first = True

    def write(self, item: dict) -> None:
        self._file.write("\n" if self._first else ",\n")
        self._file.write(json.dumps(item, ensure_ascii=False, sort_keys=True))
        self._first = False

    def __enter__(self) -> JsonListWriter:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is not None:
            self._file.close()
            self.tmp.unlink(missing_ok=True)
            return
        self._file.write("\n]\n")
        self._file.close()
        os.replace(self.tmp, self.path)


def llava_split_path(directory: Path, split: str) -> Path:
    """The LLaVA file of one split, as the DivScene release names them: train.json, ..."""
    return directory / f"{split}.json"


class SplitJsonWriter:
    """One streamed JSON list per split (`llava_split_path`), every split's file written even
    when empty, each appearing under its name only when all are complete."""

    def __init__(self, directory: Path, splits: Iterable[str] = SPLITS) -> None:
        directory.mkdir(parents=True, exist_ok=True)
        self.paths = {split: llava_split_path(directory, split) for split in splits}
        self.counts = dict.fromkeys(self.paths, 0)
        self._writers: dict[str, JsonListWriter] = {}

    def __enter__(self) -> SplitJsonWriter:
        for split, path in self.paths.items():
            self._writers[split] = JsonListWriter(path)
        return self

    def write(self, split: str, item: dict) -> None:
        writer = self._writers.get(split)
        if writer is None:
            raise ValueError(f"split {split!r} is not one of {', '.join(self._writers)}")
        writer.write(item)
        self.counts[split] += 1

    def __exit__(self, exc_type, exc, tb) -> None:
        for writer in self._writers.values():
            writer.__exit__(exc_type, exc, tb)
