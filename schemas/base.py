"""Records and their Arrow schemas.

Every record that crosses a stage boundary is a `Record`. Its Arrow schema is derived here, from
the pydantic model, and nowhere else: writers and readers both call `arrow_schema`.
"""

from __future__ import annotations

import builtins
import functools
import types
import typing
from typing import Any, ClassVar, Literal, Union, get_args, get_origin

import pyarrow as pa
from pydantic import BaseModel, ConfigDict

SCHEMA_NAME_KEY = b"divscene.schema"
SCHEMA_VERSION_KEY = b"divscene.schema_version"


class InputError(ValueError):
    """A file or record between stages is not what it should be (damaged, another schema, a
    value no writer writes); the message names the file, the row or the id. A stage stops on
    it with that one line and exit 2 (stages/common.py)."""


class Record(BaseModel):
    """A row of a Parquet table. Subclasses set SCHEMA_NAME and SCHEMA_VERSION."""

    model_config = ConfigDict(extra="forbid")
    SCHEMA_NAME: ClassVar[str] = ""
    SCHEMA_VERSION: ClassVar[int] = 1
    # rows a streaming reader decodes at a time; records that carry a whole house read fewer
    ROWS_PER_READ: ClassVar[int] = 1000


class Part(BaseModel):
    """A nested value inside a record (a struct column)."""

    model_config = ConfigDict(extra="forbid")


_SCALARS: dict[Any, pa.DataType] = {
    int: pa.int64(),
    float: pa.float64(),
    str: pa.string(),
    bool: pa.bool_(),
    bytes: pa.binary(),
}


def _strip_optional(annotation: Any) -> tuple[Any, bool]:
    origin = get_origin(annotation)
    if origin in (Union, types.UnionType):
        args = [a for a in get_args(annotation) if a is not type(None)]
        nullable = len(args) < len(get_args(annotation))
        if len(args) != 1:
            raise TypeError(f"unions other than Optional are not supported: {annotation}")
        return args[0], nullable
    return annotation, False


def arrow_type(annotation: Any) -> tuple[pa.DataType, bool]:
    """The Arrow type of a field annotation, and whether it is nullable."""
    annotation, nullable = _strip_optional(annotation)
    if get_origin(annotation) is typing.Annotated:
        annotation = get_args(annotation)[0]
    if annotation in _SCALARS:
        return _SCALARS[annotation], nullable
    origin = get_origin(annotation)
    if origin is Literal:
        values = get_args(annotation)
        if all(isinstance(v, str) for v in values):
            return pa.string(), nullable
        if all(isinstance(v, int) for v in values):
            return pa.int64(), nullable
        raise TypeError(f"mixed Literal values are not supported: {annotation}")
    if origin in (list, tuple):
        args = get_args(annotation)
        if origin is tuple and not (len(args) == 2 and args[1] is Ellipsis):
            if len(set(args)) != 1:
                raise TypeError(f"tuples must be homogeneous: {annotation}")
            item, item_nullable = arrow_type(args[0])
            return pa.list_(pa.field("item", item, item_nullable), len(args)), nullable
        item, item_nullable = arrow_type(args[0])
        return pa.list_(pa.field("item", item, item_nullable)), nullable
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return pa.struct(_fields(annotation)), nullable
    raise TypeError(f"no Arrow type for annotation {annotation!r}")


def _fields(model: type[BaseModel]) -> list[pa.Field]:
    fields = []
    for name, info in model.model_fields.items():
        dtype, nullable = arrow_type(info.annotation)
        fields.append(pa.field(name, dtype, nullable=nullable))
    return fields


@functools.cache
def arrow_schema(model: type[Record]) -> pa.Schema:
    """The Arrow schema of a record, with its name and version in the key-value metadata."""
    if not model.SCHEMA_NAME:
        raise TypeError(f"{model.__name__} has no SCHEMA_NAME")
    metadata = {
        SCHEMA_NAME_KEY: model.SCHEMA_NAME.encode(),
        SCHEMA_VERSION_KEY: str(model.SCHEMA_VERSION).encode(),
    }
    return pa.schema(_fields(model), metadata=metadata)


class Image(Part):
    """An encoded image in the Hugging Face `Image` layout: a struct of bytes and path.

    With `bytes` None it is a reference: `path` names a frame stored elsewhere (a sample's
    reference to its step's frame, see `schemas/sample.py`).
    """

    bytes: builtins.bytes | None = None
    path: str | None = None

    def reference(self) -> Image:
        """The same image without its bytes: a reference by `path`."""
        return Image(path=self.path)
