"""Hugging Face `datasets` features for the published Arrow schemas, without importing `datasets`.

`datasets` reads a Parquet file's features from the `huggingface` key of its schema metadata, but
only for a column whose Arrow field equals the one the features imply, nullability included. So
published shards use `hf_schema(model)`: the record schema with every field nullable, which is what
`datasets` would write. Lists use the legacy spellings (`Sequence` for lists of values, a JSON list
for lists of structs) that every `datasets` release since 2.x parses.
"""

from __future__ import annotations

import json
from typing import Any

import pyarrow as pa

HF_METADATA_KEY = b"huggingface"
IMAGE_TYPE = pa.struct([pa.field("bytes", pa.binary()), pa.field("path", pa.string())])

_VALUE_NAMES = {
    pa.int64(): "int64",
    pa.int32(): "int32",
    pa.float64(): "float64",
    pa.float32(): "float32",
    pa.string(): "string",
    pa.large_string(): "large_string",
    pa.bool_(): "bool",
    pa.binary(): "binary",
}


def nullable_type(dtype: pa.DataType) -> pa.DataType:
    """The same type with every nested field nullable."""
    if pa.types.is_struct(dtype):
        return pa.struct([pa.field(f.name, nullable_type(f.type)) for f in dtype])
    if pa.types.is_fixed_size_list(dtype):
        return pa.list_(nullable_type(dtype.value_type), dtype.list_size)
    if pa.types.is_list(dtype):
        return pa.list_(nullable_type(dtype.value_type))
    return dtype


def is_image(dtype: pa.DataType) -> bool:
    return pa.types.is_struct(dtype) and nullable_type(dtype) == IMAGE_TYPE


def feature_json(dtype: pa.DataType) -> Any:
    """The `datasets` feature of one Arrow type, as `Features.to_dict()` would serialise it."""
    if is_image(dtype):
        return {"_type": "Image"}
    if pa.types.is_struct(dtype):
        return {f.name: feature_json(f.type) for f in dtype}
    if pa.types.is_list(dtype) or pa.types.is_fixed_size_list(dtype):
        inner = feature_json(dtype.value_type)
        if pa.types.is_fixed_size_list(dtype):
            return {"_type": "Sequence", "feature": inner, "length": dtype.list_size}
        if pa.types.is_struct(dtype.value_type) and not is_image(dtype.value_type):
            return [inner]
        return {"_type": "Sequence", "feature": inner}
    if dtype in _VALUE_NAMES:
        return {"_type": "Value", "dtype": _VALUE_NAMES[dtype]}
    raise TypeError(f"no Hugging Face feature for Arrow type {dtype}")


def features_json(schema: pa.Schema) -> dict[str, Any]:
    return {f.name: feature_json(f.type) for f in schema}


def hf_schema(schema: pa.Schema) -> pa.Schema:
    """The schema as published: fields nullable, features declared, divscene metadata kept."""
    fields = [pa.field(f.name, nullable_type(f.type)) for f in schema]
    info = {"info": {"features": features_json(schema)}}
    metadata = dict(schema.metadata or {})
    metadata[HF_METADATA_KEY] = json.dumps(info, sort_keys=True).encode()
    return pa.schema(fields, metadata=metadata)


def _yaml_feature(dtype: pa.DataType) -> dict[str, Any]:
    if is_image(dtype):
        return {"dtype": "image"}
    if pa.types.is_struct(dtype):
        return {"struct": yaml_features(pa.schema(list(dtype)))}
    if pa.types.is_list(dtype) or pa.types.is_fixed_size_list(dtype):
        value = dtype.value_type
        if pa.types.is_struct(value) and not is_image(value):
            if pa.types.is_fixed_size_list(dtype):
                raise TypeError(f"fixed-size lists of structs are not supported: {dtype}")
            return {"list": yaml_features(pa.schema(list(value)))}
        inner = _yaml_feature(value)
        out: dict[str, Any] = {"sequence": inner.get("dtype", inner)}
        if pa.types.is_fixed_size_list(dtype):
            out["length"] = dtype.list_size
        return out
    if dtype in _VALUE_NAMES:
        return {"dtype": _VALUE_NAMES[dtype]}
    raise TypeError(f"no Hugging Face feature for Arrow type {dtype}")


def yaml_features(schema: pa.Schema) -> list[dict[str, Any]]:
    """The card's `dataset_info.features` list, as `Features._to_yaml_list()` spells it."""
    return [{"name": f.name, **_yaml_feature(f.type)} for f in schema]
