"""The face as Live Link Face UDP packets, what Unreal's Live Link (MetaHuman) receives from the app.

One packet a frame, big-endian: the packet version (6), the device id and the subject name (each a
32-bit length, then UTF-8), the frame time (frame number, sub-frame, fps numerator, denominator),
the value count (61) and the 61 values as float32: the 52 ARKit shapes in Apple's order, then the
head's and each eye's yaw, pitch and roll in radians (export.livelink.livelink_rows, as in the CSV).
"""

from __future__ import annotations

import socket
import struct
from dataclasses import dataclass

import numpy as np

from gesticulate.export.livelink import APPLE_ORDER, ROTATIONS, livelink_rows

VERSION = 6
VALUES = len(APPLE_ORDER) + len(ROTATIONS)  # 61
DEFAULT_PORT = 11111  # the Live Link Face app's
_FRAME_TIME = struct.Struct(">ifii")


@dataclass(frozen=True)
class Packet:
    subject: str
    device: str
    frame: int
    fps: int
    values: np.ndarray  # (61,) float32


def _text(value: str) -> bytes:
    data = value.encode("utf-8")
    return struct.pack(">i", len(data)) + data


def encode(values: np.ndarray, frame: int, fps: int, subject: str, device: str) -> bytes:
    """One frame's 61 values -> a packet."""
    values = np.asarray(values, ">f4")
    if values.shape != (VALUES,):
        raise ValueError(f"a Live Link Face packet holds {VALUES} values, got shape {values.shape}")
    return (bytes([VERSION]) + _text(device) + _text(subject) + _FRAME_TIME.pack(frame, 0.0, fps, 1)
            + bytes([VALUES]) + values.tobytes())


def decode(data: bytes) -> Packet:
    """A packet -> its fields (ValueError for anything that is not a whole version-6 packet of 61 values)."""
    try:
        if data[0] != VERSION:
            raise ValueError(f"packet version {data[0]}, expected {VERSION}")
        at, texts = 1, []
        for _ in range(2):
            (n,) = struct.unpack_from(">i", data, at)
            texts.append(data[at + 4 : at + 4 + n].decode("utf-8"))
            at += 4 + n
        frame, _, fps, _ = _FRAME_TIME.unpack_from(data, at)
        at += _FRAME_TIME.size
        if data[at] != VALUES or len(data) != at + 1 + 4 * VALUES:
            raise ValueError(f"expected {VALUES} values in {len(data) - at - 1} bytes")
        values = np.frombuffer(data, ">f4", VALUES, at + 1).astype(np.float32)
    except (IndexError, struct.error, UnicodeDecodeError) as err:
        raise ValueError(f"not a Live Link Face packet: {err}") from None
    return Packet(texts[1], texts[0], frame, fps, values)


def parse_address(text: str) -> tuple[str, int]:
    """"HOST:PORT" (or "HOST", port 11111) -> (host, port); ValueError saying what is accepted."""
    host, _, port = text.rpartition(":") if ":" in text else (text, "", str(DEFAULT_PORT))
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"--livelink {text!r}: give HOST:PORT, e.g. 127.0.0.1:{DEFAULT_PORT}")
    return host, int(port)


class LiveLinkSender:
    """Sends motion frames to a Live Link Face receiver: `send(start, face, body)` for (F, 52), (F, 315)."""

    def __init__(self, host: str, port: int = DEFAULT_PORT, fps: int = 30, subject: str = "gesticulate",
                 device: str = "gesticulate") -> None:
        self.address, self.fps, self.subject, self.device = (host, port), fps, subject, device
        self._socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

    def send(self, start: int, face: np.ndarray, body: np.ndarray) -> None:
        for i, row in enumerate(livelink_rows(face, body)):
            self._socket.sendto(encode(row, start + i, self.fps, self.subject, self.device), self.address)

    def close(self) -> None:
        self._socket.close()

    def __enter__(self) -> LiveLinkSender:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
