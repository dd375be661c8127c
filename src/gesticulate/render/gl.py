"""Headless OpenGL drawing with moderngl over EGL (Mesa llvmpipe on machines without a GPU).

One `GLRenderer` owns a context, its framebuffers and the GPU buffers of every mesh key it has
seen, so a video reuses all of them from frame to frame and only uploads vertex positions.

Edges are smoothed by FXAA by default: one screen pass after the scene, where 4x MSAA shades
every pixel's four samples. On llvmpipe that shading is CPU time: with FXAA a dyadic frame takes
two thirds of MSAA's time (benchmarks/render_speed.py); "msaa" stays for stills that want it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal, get_args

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

# FXAA (after Lottes' FXAA 2): from the luma of the four diagonal neighbours, the direction along the
# edge, and the mean of two taps along it. FXAA 2's further four-tap blend is left out: on the edge pixels
# of a dyadic frame it moved the image away from a 16-sample reference (mean error 11.5 against 10.4)
# and cost three more texture reads a pixel (of nine).
_FXAA_FRAGMENT = """
#version 330
uniform sampler2D image;
uniform vec2 texel;
in vec2 v_uv;
out vec4 frag_color;
const vec3 LUMA = vec3(0.299, 0.587, 0.114);
const float REDUCE_MIN = 1.0 / 128.0;
const float REDUCE_MUL = 1.0 / 8.0;
const float SPAN_MAX = 8.0;
void main() {
    float nw = dot(texture(image, v_uv + vec2(-1.0, -1.0) * texel).rgb, LUMA);
    float ne = dot(texture(image, v_uv + vec2(1.0, -1.0) * texel).rgb, LUMA);
    float sw = dot(texture(image, v_uv + vec2(-1.0, 1.0) * texel).rgb, LUMA);
    float se = dot(texture(image, v_uv + vec2(1.0, 1.0) * texel).rgb, LUMA);
    vec2 dir = vec2(-((nw + ne) - (sw + se)), (nw + sw) - (ne + se));
    float reduce = max((nw + ne + sw + se) * 0.25 * REDUCE_MUL, REDUCE_MIN);
    dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + reduce), -SPAN_MAX, SPAN_MAX) * texel;
    frag_color = vec4(0.5 * (texture(image, v_uv + dir * (1.0 / 3.0 - 0.5)).rgb
                             + texture(image, v_uv + dir * (2.0 / 3.0 - 0.5)).rgb), 1.0);
}
"""

_SCREEN_VERTEX = """
#version 330
in vec2 in_xy;
out vec2 v_uv;
void main() { gl_Position = vec4(in_xy, 0.0, 1.0); v_uv = in_xy * 0.5 + 0.5; }
"""

Antialias = Literal["fxaa", "msaa", "none"]
ANTIALIAS: tuple[str, ...] = get_args(Antialias)
MSAA_SAMPLES = 4

BACKGROUND_TOP = (0.80, 0.82, 0.85)
BACKGROUND_BOTTOM = (0.62, 0.63, 0.66)


contexts_made = 0  # in this process: a fork would copy a context whose llvmpipe threads it lacks


def _context():
    import moderngl

    global contexts_made
    contexts_made += 1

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

    def __init__(self, size: tuple[int, int] = (512, 512), antialias: Antialias = "fxaa") -> None:
        width, height = size
        if width < 1 or height < 1:
            raise ValueError(f"image size must be positive, got {size}")
        if antialias not in ANTIALIAS:
            raise ValueError(f"unknown antialias {antialias!r}; choose from {', '.join(ANTIALIAS)}")
        self.size = (int(width), int(height))
        self.antialias = antialias
        self.ctx = _context()
        samples = min(MSAA_SAMPLES, self.ctx.max_samples) if antialias == "msaa" else 0
        self._program = self.ctx.program(vertex_shader=_VERTEX_SHADER, fragment_shader=_FRAGMENT_SHADER)
        self._background = self.ctx.program(vertex_shader=_BACKGROUND_VERTEX, fragment_shader=_BACKGROUND_FRAGMENT)
        quad = np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32)
        self._quad_buffer = self.ctx.buffer(quad.tobytes())
        self._quad = self.ctx.vertex_array(self._background, [(self._quad_buffer, "2f", "in_xy")])
        self._background["top"].value = BACKGROUND_TOP
        self._background["bottom"].value = BACKGROUND_BOTTOM
        # the scene is drawn into `_scene`; `_out` is what is read back (MSAA resolved, or FXAA applied)
        self._out = self.ctx.framebuffer(color_attachments=[self.ctx.renderbuffer(self.size, 4)])
        if antialias == "fxaa":
            self._image = self.ctx.texture(self.size, 4)
            self._image.filter = (self.ctx.LINEAR, self.ctx.LINEAR)
            self._image.repeat_x = self._image.repeat_y = False
            self._scene = self.ctx.framebuffer(color_attachments=[self._image],
                                               depth_attachment=self.ctx.depth_renderbuffer(self.size))
            self._fxaa = self.ctx.program(vertex_shader=_SCREEN_VERTEX, fragment_shader=_FXAA_FRAGMENT)
            self._fxaa["texel"].value = (1.0 / width, 1.0 / height)
            self._fxaa_quad = self.ctx.vertex_array(self._fxaa, [(self._quad_buffer, "2f", "in_xy")])
        else:
            self._scene = self.ctx.framebuffer(
                color_attachments=[self.ctx.renderbuffer(self.size, 4, samples=samples)],
                depth_attachment=self.ctx.depth_renderbuffer(self.size, samples=samples),
            )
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
        with self.ctx:  # current: another renderer of this process may have been drawing
            return self._draw(meshes, camera)

    def _draw(self, meshes: Sequence[Mesh], camera: Camera) -> np.ndarray:
        width, height = self.size
        self._scene.use()
        self.ctx.viewport = (0, 0, width, height)
        self.ctx.disable(self.ctx.DEPTH_TEST | self.ctx.CULL_FACE)
        self._scene.clear(*BACKGROUND_BOTTOM, 1.0, depth=1.0)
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
        if self.antialias == "fxaa":
            self._out.use()
            self.ctx.disable(self.ctx.DEPTH_TEST | self.ctx.CULL_FACE)
            self._image.use(0)
            self._fxaa_quad.render(mode=self.ctx.TRIANGLE_STRIP)
        else:
            self.ctx.copy_framebuffer(self._out, self._scene)
        raw = self._out.read(components=3, alignment=1)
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
