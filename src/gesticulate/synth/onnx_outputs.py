"""Expose a piper voice's phoneme durations as a model output, without the onnx package.

A VITS voice computes its per-phoneme durations in a `Ceil` node and throws them away. piper's own
patcher (patch_voice_with_alignment.py) needs `onnx`, which piper does not install; the patch itself
is tiny, so we do it on the serialized protobuf: find the Ceil node's output name and append a
graph output naming it. Protobuf merges a repeated embedded message field, so appending
`graph { output { name } }` to the bytes adds one output and changes nothing else.
"""

from __future__ import annotations

from collections.abc import Iterator

# onnx.proto field numbers
_MODEL_GRAPH = 7
_GRAPH_NODE, _GRAPH_OUTPUT = 1, 12
_NODE_OUTPUT, _NODE_OP_TYPE = 2, 4
_VALUE_INFO_NAME = 1
_VARINT, _FIXED64, _LENGTH_DELIMITED, _FIXED32 = 0, 1, 2, 5


def _read_varint(buf: bytes, i: int) -> tuple[int, int]:
    value = shift = 0
    while True:
        byte = buf[i]
        i += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if byte < 0x80:
            return value, i


def _fields(buf: bytes, start: int, end: int) -> Iterator[tuple[int, int, int]]:
    """(field number, payload start, payload end) of the length-delimited fields in buf[start:end]."""
    i = start
    while i < end:
        key, i = _read_varint(buf, i)
        number, wire = key >> 3, key & 7
        if wire == _VARINT:
            _, i = _read_varint(buf, i)
        elif wire == _LENGTH_DELIMITED:
            n, i = _read_varint(buf, i)
            yield number, i, i + n
            i += n
        elif wire == _FIXED64:
            i += 8
        elif wire == _FIXED32:
            i += 4
        else:
            raise ValueError(f"unsupported protobuf wire type {wire}: not an ONNX model?")


def _varint(n: int) -> bytes:
    out = bytearray()
    while True:
        low, n = n & 0x7F, n >> 7
        out.append(low | (0x80 if n else 0))
        if not n:
            return bytes(out)


def _message(number: int, payload: bytes) -> bytes:
    return _varint(number << 3 | _LENGTH_DELIMITED) + _varint(len(payload)) + payload


def outputs_of(model: bytes, op_type: str) -> list[str]:
    """Names of the outputs of every node of `op_type` in the model's main graph."""
    names: list[str] = []
    for number, gs, ge in _fields(model, 0, len(model)):
        if number != _MODEL_GRAPH:
            continue
        for n2, ns, ne in _fields(model, gs, ge):
            if n2 != _GRAPH_NODE:
                continue
            node = {f: model[s:e] for f, s, e in _fields(model, ns, ne) if f == _NODE_OP_TYPE}
            if node.get(_NODE_OP_TYPE, b"").decode() == op_type:
                names += [model[s:e].decode() for f, s, e in _fields(model, ns, ne) if f == _NODE_OUTPUT]
    return names


def graph_outputs(model: bytes) -> list[str]:
    names: list[str] = []
    for number, gs, ge in _fields(model, 0, len(model)):
        if number == _MODEL_GRAPH:
            for n2, os_, oe in _fields(model, gs, ge):
                if n2 == _GRAPH_OUTPUT:
                    names += [model[s:e].decode() for f, s, e in _fields(model, os_, oe) if f == _VALUE_INFO_NAME]
    return names


def with_output(model: bytes, tensor: str) -> bytes:
    """The model with `tensor` added to its graph outputs."""
    if tensor in graph_outputs(model):
        return model
    return model + _message(_MODEL_GRAPH, _message(_GRAPH_OUTPUT, _message(_VALUE_INFO_NAME, tensor.encode())))


def with_durations(model: bytes) -> tuple[bytes, str]:
    """A piper (VITS) voice with its phoneme durations (`w_ceil`) as an extra output, and that name."""
    ceil = outputs_of(model, "Ceil")
    if len(ceil) != 1:
        raise ValueError(f"expected one Ceil node (VITS durations) in the voice, found {len(ceil)}")
    return with_output(model, ceil[0]), ceil[0]
