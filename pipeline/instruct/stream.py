"""Pairs each episode with its steps while streaming both files in dataset order."""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator
from itertools import groupby
from pathlib import Path

from pipeline.instruct.build import InstructError
from pipeline.io import temp_path
from schemas.episode import Episode, Step
from schemas.sample import Sample


def episodes_with_steps(episodes: Iterable[Episode], steps: Iterable[Step]
                        ) -> Iterator[tuple[Episode, list[Step]]]:
    groups = groupby(steps, key=lambda s: s.episode_id)
    for episode in episodes:
        group = next(groups, None)
        if group is None:
            raise InstructError(f"episode {episode.episode_id}: no steps (steps end early)")
        episode_id, episode_steps = group
        if episode_id != episode.episode_id:
            raise InstructError(f"steps are out of order: expected {episode.episode_id}, "
                                f"found {episode_id}")
        yield episode, list(episode_steps)
    extra = next(groups, None)
    if extra is not None:
        raise InstructError(f"steps of unknown episode {extra[0]}")


def llava_record(sample: Sample, image_token: str = "<image>") -> dict:
    """The DivScene release's LLaVA conversation layout for one sample."""
    user, assistant = sample.messages[0], sample.messages[1]
    value = "".join(p.text if p.type == "text" else image_token for p in user.content)
    return {
        "id": sample.sample_id,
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
