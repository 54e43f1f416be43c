"""The shapes of the planner's answers (pydantic), and JSON taken out of a chat answer."""

from __future__ import annotations

import json
from typing import Any

from pydantic import BaseModel, ConfigDict, Field


class AnswerError(ValueError):
    """The answer as a whole is unusable (not JSON, wrong shape); the reason is one line."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="ignore", str_strip_whitespace=True)


class DoorPair(_Strict):
    between: tuple[str, str]


class DoorsAnswer(_Strict):
    doors: list[Any]


class RoomWindows(_Strict):
    room: str
    count: int = Field(ge=0)


class WindowsAnswer(_Strict):
    windows: list[Any]


class RoomMaterials(_Strict):
    room: str
    floor: str
    wall: str


class MaterialsAnswer(_Strict):
    rooms: list[Any]


class PlannedObject(_Strict):
    name: str = Field(min_length=2)
    size_cm: tuple[float, float, float]
    count: int = Field(1, ge=1)
    on: str = "floor"


class RoomObjects(_Strict):
    room: str
    objects: list[Any]


class ObjectsAnswer(_Strict):
    rooms: list[Any]


class Constraint(_Strict):
    room: str
    object: str
    where: str = "edge"
    relation: str | None = None
    of: str | None = None


class ConstraintsAnswer(_Strict):
    constraints: list[Any]


def parse_answer(text: str | None, model: type[BaseModel]) -> BaseModel:
    """The answer's JSON object (code fences and prose around it are ignored) as `model`."""
    if text is None:
        raise AnswerError("no answer")
    start, end = text.find("{"), text.rfind("}")
    if start < 0 or end <= start:
        raise AnswerError("no JSON object in the answer")
    try:
        data = json.loads(text[start:end + 1])
    except ValueError as exc:
        raise AnswerError(f"not valid JSON: {exc}") from None
    try:
        return model.model_validate(data)
    except ValueError as exc:
        raise AnswerError(f"not a {model.__name__}: {one_line(exc)}") from None


def one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text if len(text) <= 200 else text[:200] + "..."
