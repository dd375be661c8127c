"""glTF 2.0 binary (.glb): the avatar (`export.rigged`) as two skinned meshes with the animation.

Nodes: the joints (the rig's 54 and the head's), then the body and head mesh nodes at the scene
root (a skinned mesh's own transform is ignored by viewers), both skinned by one skin. The head's
morph targets are sparse (only the vertices each moves) and named in `mesh.extras.targetNames`.
One animation: every joint's rotation, the root's translation and the head's morph weights, in
seconds (the motion's 30 frames per second), linear.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pygltflib as gl

from gesticulate.export import rigged
from gesticulate.io import atomic_write


@dataclass
class _Writer:
    """Appends arrays to the one binary buffer and describes them as accessors."""

    doc: gl.GLTF2 = field(default_factory=gl.GLTF2)
    blob: bytearray = field(default_factory=bytearray)

    def _view(self, data: bytes, target: int | None = None) -> int:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        self.doc.bufferViews.append(gl.BufferView(buffer=0, byteOffset=len(self.blob), byteLength=len(data),
                                                  target=target))
        self.blob.extend(data)
        return len(self.doc.bufferViews) - 1

    def accessor(self, array: np.ndarray, kind: str, target: int | None = None, bounds: bool = False) -> int:
        array = np.ascontiguousarray(array)
        component = {np.dtype(np.uint16): gl.UNSIGNED_SHORT, np.dtype(np.uint32): gl.UNSIGNED_INT}.get(
            array.dtype, gl.FLOAT)
        flat = array.reshape(len(array), -1)
        extent = dict(min=flat.min(0).tolist(), max=flat.max(0).tolist()) if bounds else {}
        self.doc.accessors.append(gl.Accessor(bufferView=self._view(array.tobytes(), target), componentType=component,
                                              count=len(array), type=kind, **extent))
        return len(self.doc.accessors) - 1

    def sparse_accessor(self, offsets: np.ndarray) -> int:
        """(V, 3) morph target offsets stored as the vertices they move (min/max of the whole target)."""
        full = np.ascontiguousarray(offsets, np.float32)
        moved = np.flatnonzero(np.abs(full).max(-1) > 0).astype(np.uint32)
        sparse = None  # a target that moves nothing: an accessor of zeros, no data
        if len(moved):
            sparse = gl.Sparse(count=len(moved),
                               indices=gl.AccessorSparseIndices(bufferView=self._view(moved.tobytes()),
                                                                componentType=gl.UNSIGNED_INT),
                               values=gl.AccessorSparseValues(bufferView=self._view(full[moved].tobytes())))
        self.doc.accessors.append(gl.Accessor(componentType=gl.FLOAT, count=len(full), type=gl.VEC3, byteOffset=None,
                                              min=full.min(0).tolist(), max=full.max(0).tolist(), sparse=sparse))
        return len(self.doc.accessors) - 1

    def primitive(self, mesh: rigged.SkinnedMesh) -> gl.Primitive:
        vertex = gl.ARRAY_BUFFER
        attributes = gl.Attributes(
            POSITION=self.accessor(mesh.points, gl.VEC3, vertex, bounds=True),
            NORMAL=self.accessor(mesh.normals, gl.VEC3, vertex), COLOR_0=self.accessor(mesh.colors, gl.VEC3, vertex),
            JOINTS_0=self.accessor(mesh.joints.astype(np.uint16), gl.VEC4, vertex),
            WEIGHTS_0=self.accessor(mesh.weights, gl.VEC4, vertex))
        targets = [{"POSITION": self.sparse_accessor(t)} for t in mesh.targets] if mesh.targets is not None else None
        return gl.Primitive(attributes=attributes, material=0, targets=targets,
                            indices=self.accessor(mesh.faces.astype(np.uint32).ravel(), gl.SCALAR,
                                                  gl.ELEMENT_ARRAY_BUFFER))


def glb(face: np.ndarray, body: np.ndarray, fps: int) -> gl.GLTF2:
    """One take as a glTF document with its binary buffer set."""
    translations, rotations = rigged.local_transforms(face, body)
    w = _Writer()
    doc = w.doc
    doc.asset = gl.Asset(generator="gesticulate", version="2.0")
    doc.materials.append(gl.Material(name="avatar", pbrMetallicRoughness=gl.PbrMetallicRoughness(
        baseColorFactor=[1, 1, 1, 1], metallicFactor=0.0, roughnessFactor=rigged.ROUGHNESS)))
    parents = rigged.joint_parents()
    quaternions = rigged.quaternions(rotations)  # (T, J, 4)
    for j, name in enumerate(rigged.JOINTS):
        doc.nodes.append(gl.Node(name=name, translation=translations[0, j].tolist(),
                                 rotation=quaternions[0, j].tolist(),
                                 children=[c for c, p in enumerate(parents) if p == j]))
    inverse_binds = np.linalg.inv(rigged.bind_transforms()).transpose(0, 2, 1)  # glTF matrices are column-major
    doc.skins.append(gl.Skin(name="avatar", joints=list(range(len(rigged.JOINTS))), skeleton=0,
                             inverseBindMatrices=w.accessor(inverse_binds.astype(np.float32).reshape(-1, 16),
                                                            gl.MAT4)))
    head = rigged.head_mesh()
    for mesh in (rigged.body_mesh(), head):
        extra = {} if mesh.targets is None else dict(weights=[0.0] * len(mesh.target_names),
                                                     extras={"targetNames": list(mesh.target_names)})
        doc.meshes.append(gl.Mesh(name=mesh.name, primitives=[w.primitive(mesh)], **extra))
        doc.nodes.append(gl.Node(name=mesh.name, mesh=len(doc.meshes) - 1, skin=0))
    body_node, head_node = len(doc.nodes) - 2, len(doc.nodes) - 1
    doc.scenes.append(gl.Scene(name="avatar", nodes=[0, body_node, head_node]))
    doc.scene = 0

    times = w.accessor((np.arange(len(body)) / fps).astype(np.float32), gl.SCALAR, bounds=True)
    animation = gl.Animation(name="take")

    def animate(node: int, path: str, values: np.ndarray, kind: str) -> None:
        animation.samplers.append(gl.AnimationSampler(input=times, interpolation="LINEAR",
                                                      output=w.accessor(values.astype(np.float32), kind)))
        animation.channels.append(gl.AnimationChannel(sampler=len(animation.samplers) - 1,
                                                      target=gl.AnimationChannelTarget(node=node, path=path)))

    animate(0, "translation", translations[:, 0], gl.VEC3)
    static = set(rigged.JOINTS.index(n) for n in rigged.STATIC_JOINTS)
    for j in range(len(rigged.JOINTS)):
        if j not in static:
            animate(j, "rotation", quaternions[:, j], gl.VEC4)
    animate(head_node, "weights", rigged.morph_weights(face).reshape(-1), gl.SCALAR)
    doc.animations.append(animation)
    doc.buffers.append(gl.Buffer(byteLength=len(w.blob)))
    doc.set_binary_blob(bytes(w.blob))
    return doc


def write_glb(face: np.ndarray, body: np.ndarray, path: str | Path, fps: int) -> Path:
    doc = glb(face, body, fps)
    return atomic_write(path, lambda p: p.write_bytes(b"".join(doc.save_to_bytes())))
