"""Reading the tessellated grid back from the GPU (transform feedback), for tests and tools.

``capture_grid`` runs the same vertex, tessellation and evaluation shaders as the shape
pass, with rasterisation off, and returns each shaded part's grid vertices (pixels of the
scene target) with the normals the evaluation shader computed, and the contour samples
they came from, so they can be checked against the float64 reference in contour.py.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from OpenGL import GL

from s25d.model.document import Document
from s25d.model.view import ViewAt
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.contour import ContourSamples
from s25d.render.gl.objects import Buffer
from s25d.render.gl.programs import build_program
from s25d.render.gl.shaded_pass import GRID_STAGES

if TYPE_CHECKING:
    from s25d.render.renderer import Renderer

FLOATS_PER_VERTEX = 5  # te_px (2), te_normal (3)


@dataclass
class CapturedGrid:
    """One part's grid: vertices (V, 2) in scene pixels, GPU normals (V, 3), its samples."""

    positions: np.ndarray
    normals: np.ndarray
    samples: ContourSamples


def capture_grid(renderer: Renderer, doc: Document, view: ViewAt, camera: Camera) -> list[CapturedGrid]:
    """Every fill shape's grid vertices and GPU normals, as the normal-map pass computes them."""
    plan = renderer.plan(renderer.scene(doc, view), camera, mode="normals")
    frame, scene = plan.frame, plan.camera
    renderer.host.upload(plan.host_block)
    renderer.shaded.upload(frame.shaded)
    program = renderer.programs.get(
        ("grid-capture",),
        lambda: build_program(
            "grid capture", {**GRID_STAGES, "frag": "core/normals.frag"}, feedback=["te_px", "te_normal"]
        ),
    )
    buffer = Buffer(GL.GL_TRANSFORM_FEEDBACK_BUFFER, GL.GL_STREAM_READ)
    query = int(np.ravel(GL.glGenQueries(1))[0])
    out = []
    previous = int(GL.glGetIntegerv(GL.GL_FRAMEBUFFER_BINDING))
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, renderer.scene_target(scene.width, scene.height).id)
    try:
        program.use()
        renderer.shaded.bind_inputs()
        GL.glEnable(GL.GL_RASTERIZER_DISCARD)
        for index, ranges in enumerate(frame.shaded.draws):
            patches = frame.shaded.patches
            levels = patches["levels"][patches["part"] == index].astype(np.int64)  # as the control shader uses them
            vertices = int(sum(6 * lx * ly for lx, ly in levels))
            buffer.upload(np.zeros(vertices * FLOATS_PER_VERTEX, np.float32))
            GL.glBindBufferBase(GL.GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer.id)
            GL.glBeginQuery(GL.GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query)
            GL.glBeginTransformFeedback(GL.GL_TRIANGLES)
            for first, count in ranges:
                GL.glDrawArrays(GL.GL_PATCHES, first, count)
            GL.glEndTransformFeedback()
            GL.glEndQuery(GL.GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN)
            written = 3 * int(GL.glGetQueryObjectuiv(query, GL.GL_QUERY_RESULT))
            raw = GL.glGetBufferSubData(GL.GL_TRANSFORM_FEEDBACK_BUFFER, 0, min(written, vertices) * FLOATS_PER_VERTEX * 4)
            data = np.frombuffer(raw, dtype=np.float32).reshape(-1, FLOATS_PER_VERTEX).astype(np.float64)
            out.append(CapturedGrid(data[:, :2], data[:, 2:], frame.shaded.samples[index]))
    finally:
        GL.glDisable(GL.GL_RASTERIZER_DISCARD)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, previous)
        GL.glBindBufferBase(GL.GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0)
        GL.glBindVertexArray(0)
        GL.glUseProgram(0)
        GL.glDeleteQueries(1, [query])
        buffer.release()
    return out
