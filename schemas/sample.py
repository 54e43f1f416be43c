"""Instruction-tuning samples: the output of `instruct` and `postprocess`, and the rows of the
published `sft` and `sft_full` configs.

`images` holds the sample's frames in the order of its image parts. In the stages' own files
(`artifacts/instruct/samples.parquet`, `artifacts/postprocess/samples.parquet`) every image is a
reference to the frame of a step: `path` is that step's `image.path`
(`"<episode_id>/<step:03d>.png"`) and `bytes` is None, so the frames are stored once, in
`artifacts/episodes/steps`. `publish` resolves the references, streaming the steps alongside
the samples (both in episode order), and embeds the bytes in the rows it publishes. The Arrow
schema is the same either way (`bytes` is nullable), so the published rows keep this schema's
name and version. `input_hash` hashes the frames' bytes, not their paths.
"""

from __future__ import annotations

from typing import Literal

from schemas.base import Image, Part, Record
from schemas.vocab import Action, Split


class ContentPart(Part):
    """A Hugging Face chat content part: {"type": "text", "text": ...} or {"type": "image"}."""

    type: Literal["text", "image"]
    text: str | None = None


class Message(Part):
    role: Literal["user", "assistant", "system"]
    content: list[ContentPart]


class Sample(Record):
    SCHEMA_NAME = "sample"
    SCHEMA_VERSION = 1

    sample_id: str  # "<episode_id>-s<step:03d>"
    episode_id: str
    house_id: str
    scene_type: str
    split: Split
    step: int
    action: Action
    scenario: str  # move | done | rotate_zero_diff | rotate_obstacle | rotate_view
    variant: str
    messages: list[Message]
    images: list[Image]  # in the order of the user turn's image parts; references
    # (path, no bytes) in the stages' files, with bytes in the published rows
    input_hash: str  # sha256 of the user text and the frames' bytes
