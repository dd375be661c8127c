"""Where avatars stand and where the camera looks: the single-avatar view, the two-person
scene, and head close-ups for stills.

Motion data may come in any world placement (the official corpus is not centred), so scenes
frame each clip from its own root translation and facing rather than assume the origin.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gesticulate.render.avatar import Avatar, meshes_of
from gesticulate.render.camera import Camera
from gesticulate.render.mesh import Mesh
from gesticulate.rig import pose as rig_pose

UPPER_BODY_HEIGHT = 1.08  # metres of avatar the default view shows: hips to above the head
CAMERA_DISTANCE = 2.6
SEAT_DISTANCE = 1.3  # between the two people of a dyad


def facing_yaw(body: np.ndarray) -> float:
    """Mean heading (radians about +y, 0 = facing +z) of the root over a clip (T, 315) or frame."""
    _, orientation, _ = rig_pose.decompose(np.asarray(body).reshape(-1, rig_pose.POSE_DIM))
    forward = orientation[:, :, 2].mean(0)  # where the root's +z axis points
    return float(np.arctan2(forward[0], forward[2]))


def yaw_matrix(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def front_camera(target: np.ndarray, yaw: float, height: float = UPPER_BODY_HEIGHT,
                 distance: float = CAMERA_DISTANCE, aspect: float = 1.0) -> Camera:
    """A camera in front of someone facing `yaw`, `height` metres of them in view around `target`."""
    forward = np.array([np.sin(yaw), 0.0, np.cos(yaw)])
    eye = np.asarray(target, float) + forward * distance + (0.0, 0.10 * distance / CAMERA_DISTANCE, 0.0)
    fov = 2 * np.degrees(np.arctan(0.5 * height / (distance * min(aspect, 1.0))))  # portrait: keep the width
    return Camera(eye=tuple(eye), target=tuple(target), fov_y=float(fov))


def head_camera(head_position: np.ndarray, yaw: float, height: float = 0.30) -> Camera:
    """A close-up of the head (for stills of expressions)."""
    return front_camera(np.asarray(head_position, float) + (0.0, -0.015, 0.0), yaw, height, distance=1.2)


@dataclass
class SingleScene:
    """One avatar, camera in front, following its root translation."""

    avatar: Avatar
    yaw: float
    aspect: float = 1.0
    close_up: bool = False

    def frame(self, body: np.ndarray, face: np.ndarray) -> tuple[list[Mesh], Camera]:
        return self._framed(self.avatar.meshes(body, face), body)

    def frames(self, bodies: np.ndarray, faces: np.ndarray) -> list[tuple[list[Mesh], Camera]]:
        """`frame` of several frames (N, 315), (N, 52), their meshes made at once."""
        return [self._framed(m, b) for m, b in zip(meshes_of(self.avatar, bodies, faces), bodies)]

    def _framed(self, meshes: list[Mesh], body: np.ndarray) -> tuple[list[Mesh], Camera]:
        if self.close_up:
            return meshes, head_camera(self.avatar.anchor(body, "head"), self.yaw)
        return meshes, front_camera(self.avatar.anchor(body), self.yaw, aspect=self.aspect)


def _placement(translation: np.ndarray, yaw: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = yaw_matrix(yaw)
    m[:3, 3] = translation
    return m


@dataclass
class DyadicScene:
    """Two people facing each other, each turned towards the camera so both faces show in
    three-quarter view. Square frames show them from the knees up; wide ones (e.g. 16:9) from
    the hips up, with the faces larger."""

    self_avatar: Avatar
    partner_avatar: Avatar
    self_body: np.ndarray  # (T, 315), used once to centre and orient each person
    partner_body: np.ndarray
    aspect: float = 1.0
    turn: float = np.radians(50.0)  # each turns this far from the camera towards the other

    def __post_init__(self) -> None:
        half = SEAT_DISTANCE / 2
        self._placements = []
        for body, x, yaw in ((self.self_body, -half, self.turn), (self.partner_body, half, -self.turn)):
            body = np.asarray(body).reshape(-1, rig_pose.POSE_DIM)
            center = body[:, rig_pose.POSE_LAYOUT.translation].astype(float).mean(0)
            recentre = _placement(-np.array([center[0], 0.0, center[2]]), 0.0)
            seat = _placement(np.array([x, 0.0, 0.0]), yaw)
            self._placements.append(seat @ _placement(np.zeros(3), -facing_yaw(body)) @ recentre)
        distance = 3.4
        width = SEAT_DISTANCE + 0.85
        height = max(width / self.aspect, UPPER_BODY_HEIGHT)
        top = 0.52  # just above the heads
        target = np.array([0.0, top - 0.5 * height, 0.0])
        fov = 2 * np.degrees(np.arctan(0.5 * height / distance))
        self.camera = Camera(eye=tuple(target + (0.0, 0.15, distance)), target=tuple(target), fov_y=float(fov))

    def frame(self, body: np.ndarray, face: np.ndarray, partner_body: np.ndarray,
              partner_face: np.ndarray) -> tuple[list[Mesh], Camera]:
        meshes = self.self_avatar.meshes(body, face, self._placements[0])
        meshes += self.partner_avatar.meshes(partner_body, partner_face, self._placements[1])
        return meshes, self.camera

    def frames(self, bodies: np.ndarray, faces: np.ndarray, partner_bodies: np.ndarray,
               partner_faces: np.ndarray) -> list[tuple[list[Mesh], Camera]]:
        """`frame` of several frames, each person's meshes made at once."""
        selves = meshes_of(self.self_avatar, bodies, faces, self._placements[0])
        partners = meshes_of(self.partner_avatar, partner_bodies, partner_faces, self._placements[1])
        return [(a + b, self.camera) for a, b in zip(selves, partners)]
