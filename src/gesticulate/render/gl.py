"""Headless OpenGL drawing with moderngl over EGL (Mesa llvmpipe on machines without a GPU).

One `GLRenderer` owns a context, a multisampled framebuffer and the GPU buffers of every mesh key
it has seen, so a video reuses all of them from frame to frame and only uploads vertex positions.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from gesticulate.render.camera import Camera
from gesticulate.render.mesh import Mesh, NormalEstimator

_VERTEX_SHADER = """
#version 330
uniform mat4 view_projection;
in vec3 in_position;
in vec3 in_normal;
in vec3 in_color;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_color;
void main() {
    gl_Position = view_projection * vec4(in_position, 1.0);
    v_position = in_position;
    v_normal = in_normal;
    v_color = in_color;
}
"""

# Key + fill + a faint rim, Lambert with a little Blinn-Phong specular, shaded in linear light.
_FRAGMENT_SHADER = """
#version 330
uniform vec3 eye;
uniform vec3 key_direction;
uniform vec3 fill_direction;
in vec3 v_position;
in vec3 v_normal;
in vec3 v_color;
out vec4 frag_color;
void main() {
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(eye - v_position);
    if (dot(n, to_eye) < 0.0) n = -n;  // two-sided: thin shells (eyelids) are seen from both sides
    vec3 albedo = pow(v_color, vec3(2.2));
    float key = max(dot(n, key_direction), 0.0);
    float fill = max(dot(n, fill_direction), 0.0);
    float rim = pow(1.0 - max(dot(n, to_eye), 0.0), 3.0);
    vec3 half_vector = normalize(key_direction + to_eye);
    float specular = pow(max(dot(n, half_vector), 0.0), 48.0) * 0.18 * step(0.0, key);
    vec3 light = vec3(0.20) + vec3(1.00, 0.97, 0.92) * 0.95 * key + vec3(0.80, 0.87, 1.00) * 0.35 * fill;
    vec3 color = albedo * light + vec3(specular) + vec3(0.06) * rim;
    frag_color = vec4(pow(clamp(color, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
"""

_BACKGROUND_VERTEX = """
#version 330
in vec2 in_xy;
out float v_height;
void main() { gl_Position = vec4(in_xy, 0.999, 1.0); v_height = in_xy.y * 0.5 + 0.5; }
"""

_BACKGROUND_FRAGMENT = """
#version 330
uniform vec3 top;
uniform vec3 bottom;
in float v_height;
out vec4 frag_color;
void main() { frag_color = vec4(mix(bottom, top, v_height), 1.0); }
"""

BACKGROUND_TOP = (0.80, 0.82, 0.85)
BACKGROUND_BOTTOM = (0.62, 0.63, 0.66)


def _context():
    import moderngl

    try:
        return moderngl.create_standalone_context(backend="egl")
    except Exception as egl_error:  # no EGL (e.g. macOS): let moderngl pick the platform default
        try:
            return moderngl.create_standalone_context()
        except Exception:
            raise RuntimeError(f"no headless OpenGL 3.3 context: {egl_error}") from egl_error


class _Buffers:
    def __init__(self, ctx, program, mesh: Mesh) -> None:
        n = len(mesh.vertices)
        self.n_vertices = n
        self.geometry = ctx.buffer(reserve=n * 6 * 4, dynamic=True)
        self.colors = ctx.buffer(np.ascontiguousarray(mesh.colors, np.float32).tobytes())
        self.indices = ctx.buffer(np.ascontiguousarray(mesh.faces, np.int32).tobytes())
        self.vao = ctx.vertex_array(
            program,
            [(self.geometry, "3f 3f", "in_position", "in_normal"), (self.colors, "3f", "in_color")],
            index_buffer=self.indices,
        )
        self.n_faces = len(mesh.faces)
        self.normals = NormalEstimator(mesh.faces, n)

    def release(self) -> None:
        for item in (self.vao, self.geometry, self.colors, self.indices):
            item.release()


class GLRenderer:
    """Draws lists of meshes into (H, W, 3) uint8 images of a fixed size."""

    def __init__(self, size: tuple[int, int] = (512, 512), samples: int = 4) -> None:
        width, height = size
        if width < 1 or height < 1:
            raise ValueError(f"image size must be positive, got {size}")
        self.size = (int(width), int(height))
        self.ctx = _context()
        self.samples = max(0, min(samples, self.ctx.max_samples))
        self._program = self.ctx.program(vertex_shader=_VERTEX_SHADER, fragment_shader=_FRAGMENT_SHADER)
        self._background = self.ctx.program(vertex_shader=_BACKGROUND_VERTEX, fragment_shader=_BACKGROUND_FRAGMENT)
        quad = np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32)
        self._quad_buffer = self.ctx.buffer(quad.tobytes())
        self._quad = self.ctx.vertex_array(self._background, [(self._quad_buffer, "2f", "in_xy")])
        self._background["top"].value = BACKGROUND_TOP
        self._background["bottom"].value = BACKGROUND_BOTTOM
        self._msaa = self.ctx.framebuffer(
            color_attachments=[self.ctx.renderbuffer(self.size, 4, samples=self.samples)],
            depth_attachment=self.ctx.depth_renderbuffer(self.size, samples=self.samples),
        )
        self._resolved = self.ctx.framebuffer(color_attachments=[self.ctx.renderbuffer(self.size, 4)])
        self._buffers: dict[str, _Buffers] = {}

    def _buffers_for(self, mesh: Mesh) -> _Buffers:
        buffers = self._buffers.get(mesh.key)
        if buffers is not None and (buffers.n_vertices, buffers.n_faces) != (len(mesh.vertices), len(mesh.faces)):
            buffers.release()
            buffers = None
        if buffers is None:
            buffers = self._buffers[mesh.key] = _Buffers(self.ctx, self._program, mesh)
        return buffers

    def draw(self, meshes: Sequence[Mesh], camera: Camera) -> np.ndarray:
        """Render meshes seen by `camera`; returns the image, top row first."""
        width, height = self.size
        self._msaa.use()
        self.ctx.viewport = (0, 0, width, height)
        self.ctx.disable(self.ctx.DEPTH_TEST | self.ctx.CULL_FACE)
        self._msaa.clear(*BACKGROUND_BOTTOM, 1.0, depth=1.0)
        self._quad.render(mode=self.ctx.TRIANGLE_STRIP)
        self.ctx.enable(self.ctx.DEPTH_TEST)

        right, up, forward = camera.basis()
        key = -forward + 0.9 * up - 0.7 * right  # from above, camera left
        fill = -forward + 0.2 * up + 0.9 * right
        self._program["view_projection"].write(camera.view_projection(width / height).T.astype("f4").tobytes())
        self._program["eye"].value = tuple(float(x) for x in camera.eye)
        self._program["key_direction"].value = tuple(float(x) for x in key / np.linalg.norm(key))
        self._program["fill_direction"].value = tuple(float(x) for x in fill / np.linalg.norm(fill))
        for mesh in meshes:
            buffers = self._buffers_for(mesh)
            vertices = np.asarray(mesh.vertices, np.float32)
            normals = buffers.normals(vertices) if mesh.normals is None else np.asarray(mesh.normals, np.float32)
            buffers.geometry.write(np.ascontiguousarray(np.concatenate([vertices, normals], axis=1)).tobytes())
            if mesh.cull_back:
                self.ctx.enable(self.ctx.CULL_FACE)
            else:
                self.ctx.disable(self.ctx.CULL_FACE)
            buffers.vao.render()
        self.ctx.copy_framebuffer(self._resolved, self._msaa)
        raw = self._resolved.read(components=3, alignment=1)
        return np.frombuffer(raw, np.uint8).reshape(height, width, 3)[::-1].copy()

    def release(self) -> None:
        for buffers in self._buffers.values():
            buffers.release()
        self._buffers.clear()
        self.ctx.release()

    def __enter__(self) -> GLRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.release()
