"""Live Link Face UDP: packets sent to 127.0.0.1 decode back to the motion, in Apple's order."""

from __future__ import annotations

import socket

import numpy as np
import pytest

from gesticulate.export.livelink import APPLE_ORDER, livelink_rows, our_name
from gesticulate.render.demo_poses import gesture_pose
from gesticulate.rig.blendshapes import FACE_DIM, blendshape_index
from gesticulate.stream.livelink import LiveLinkSender, decode, encode, parse_address


def test_packets_sent_to_localhost_decode_back_to_the_motion() -> None:
    rng = np.random.default_rng(0)
    face = rng.uniform(0, 1, (12, FACE_DIM)).astype(np.float32)
    body = np.repeat(gesture_pose("open")[None], 12, axis=0)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as receiver:
        receiver.bind(("127.0.0.1", 0))
        receiver.settimeout(5)
        with LiveLinkSender("127.0.0.1", receiver.getsockname()[1], fps=30, subject="self") as sender:
            sender.send(100, face, body)
        packets = [decode(receiver.recv(4096)) for _ in range(12)]
    assert [p.frame for p in packets] == list(range(100, 112))
    assert {(p.subject, p.device, p.fps) for p in packets} == {("self", "gesticulate", 30)}
    values = np.stack([p.values for p in packets])
    np.testing.assert_allclose(values, livelink_rows(face, body), atol=1e-6)
    jaw = APPLE_ORDER.index("JawOpen")
    np.testing.assert_allclose(values[:, jaw], face[:, blendshape_index("jawOpen")], atol=1e-6)
    # mapped by name: our mouthRight is Apple's MouthRight wherever the two orders differ
    k = APPLE_ORDER.index("MouthRight")
    np.testing.assert_allclose(values[:, k], face[:, blendshape_index(our_name("MouthRight"))], atol=1e-6)


def test_bad_packets_and_addresses_are_refused_clearly() -> None:
    packet = encode(np.zeros(61, np.float32), 0, 30, "s", "d")
    for broken in (packet[:-1], b"\x05" + packet[1:], b"", packet[:9]):
        with pytest.raises(ValueError):
            decode(broken)
    with pytest.raises(ValueError, match="61 values"):
        encode(np.zeros(52), 0, 30, "s", "d")
    assert parse_address("10.0.0.2:7000") == ("10.0.0.2", 7000) and parse_address("unreal-box") == ("unreal-box", 11111)
    for bad in ("host:", ":11111", "host:0", "host:70000", "host:x"):
        with pytest.raises(ValueError, match="HOST:PORT"):
            parse_address(bad)
