"""Instruction-tuning samples: the output of `instruct` and `postprocess`."""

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
    images: list[Image]  # in the order the image parts appear in the user turn
    input_hash: str  # sha256 of the user text and the frames' bytes
