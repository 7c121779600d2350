"""Per-pixel clipping by stencil-then-cover, and the solid fill (the paper's fast path).

Why stencil-then-cover: the paper clips each shape's shaded bounding rectangle to its
contour per pixel. We do it in two draws per shape: (1) a *stencil* draw of fan triangles
from one anchor over every ring, which leaves the winding number of each sample in the
stencil buffer (front faces +1, back faces -1; even-odd toggles bit 0), with colour writes
off; (2) a *cover* draw of the bounding rectangle (a quad for solid parts, the tessellated
grid for shaded ones) that passes only where the stencil is non-zero (or odd) and zeroes the
stencil as it goes, ready for the next shape. Holes, self-intersections and both fill rules
come out exactly; edges are anti-aliased by the fringe pass (render/fringe.py), drawn
between the two where the stencil says outside (and supersampling on top when asked for,
render/targets.py). A per-pixel winding-number loop in the fragment shader measured 6-20 times
slower on llvmpipe, and a constrained triangulation would cost CPU time per frame.
"""
from __future__ import annotations

import numpy as np

from s25d.render.gl import platform as _platform  # noqa: F401
from OpenGL import GL

from s25d.render.gl import fast

from s25d.render.gl.objects import Buffer, Program, VertexArray
from s25d.render.frame import FrameGeometry
from s25d.render.fringe import FLOATS as FRINGE_FLOATS


class StencilState:
    """The colour mask and stencil state the passes last set, so that each pass sets only what
    changed (every part's three passes switch between three states; about a fifth of the calls
    were no change). ``forget()`` before the first pass of a frame: other code may have changed
    the state, and after the passes ``SavedState.restore`` sets it all again. One per FillPass,
    so per renderer and GL context: the editor's viewport may draw while an export's frame waits."""

    def __init__(self) -> None:
        self.color: bool | None = None
        self.mask: int | None = None
        self.func: tuple[int, int, int] | None = None
        self.ops: tuple | None = None

    def forget(self) -> None:
        self.color = self.mask = self.func = self.ops = None

    def set(self, color: bool, mask: int, func: tuple[int, int, int], ops: tuple) -> None:
        if color != self.color:
            flag = GL.GL_TRUE if color else GL.GL_FALSE
            GL.glColorMask(flag, flag, flag, flag)
            self.color = color
        if mask != self.mask:
            GL.glStencilMask(mask)
            self.mask = mask
        if func != self.func:
            GL.glStencilFunc(*func)
            self.func = func
        if ops != self.ops:
            if len(ops) == 2:  # (front ops, back ops)
                GL.glStencilOpSeparate(GL.GL_FRONT, *ops[0])
                GL.glStencilOpSeparate(GL.GL_BACK, *ops[1])
            else:
                GL.glStencilOp(*ops)
            self.ops = ops


FRINGE_MARK = 0x80  # stencil bit a fringe sets where it has blended, so overlaps blend once
WINDING_BITS = 0x7F  # the winding count of nonzero fills (|winding| < 64 in practice)
_NONZERO_OPS = ((GL.GL_KEEP, GL.GL_KEEP, GL.GL_INCR_WRAP), (GL.GL_KEEP, GL.GL_KEEP, GL.GL_DECR_WRAP))
_INVERT_OPS = (GL.GL_KEEP, GL.GL_KEEP, GL.GL_INVERT)
_ZERO_OPS = (GL.GL_ZERO, GL.GL_ZERO, GL.GL_ZERO)


_ALWAYS = (GL.GL_ALWAYS, 0, 0xFF)
_FRINGE_FUNC = {rule: (GL.GL_EQUAL, 0, (0x01 if rule == "evenodd" else WINDING_BITS) | FRINGE_MARK)
                for rule in ("evenodd", "nonzero")}
_COVER_FUNC = {rule: (GL.GL_NOTEQUAL, 0, 0x01 if rule == "evenodd" else WINDING_BITS) for rule in ("evenodd", "nonzero")}


def begin_stencil(fill_rule: str, state: StencilState) -> None:
    """State for writing a shape's winding numbers into the stencil (no colour)."""
    if fill_rule == "evenodd":
        state.set(False, 0x01, _ALWAYS, _INVERT_OPS)
    else:
        state.set(False, 0xFF, _ALWAYS, _NONZERO_OPS)


def begin_fringe(fill_rule: str, state: StencilState) -> None:
    """State for the anti-aliasing fringe: colour only where the stencil says outside and no
    fringe of this shape has blended yet (its overlapping quads at sharp corners blend once)."""
    state.set(True, FRINGE_MARK, _FRINGE_FUNC["evenodd" if fill_rule == "evenodd" else "nonzero"], _INVERT_OPS)


def begin_cover(fill_rule: str, state: StencilState) -> None:
    """State for drawing colour where the stencil says inside, zeroing it (fringe marks
    included: the cover rectangle holds the whole fringe) on the way."""
    state.set(True, 0xFF, _COVER_FUNC["evenodd" if fill_rule == "evenodd" else "nonzero"], _ZERO_OPS)


def begin_unclipped(state: StencilState) -> None:
    """State for colour everywhere (the fur strands over a part's fill), the stencil test passing
    always; what it writes is zero, which the stencil holds everywhere between parts."""
    state.set(True, 0xFF, _ALWAYS, _ZERO_OPS)


class FillPass:
    """Owns the fan and cover buffers and programs; draws stencils and solid covers."""

    def __init__(self, fan_program: Program, cover_program: Program, fringe_program: Program) -> None:
        self.state = StencilState()
        self.fan_program = fan_program
        self.cover_program = cover_program
        self.fringe_program = fringe_program
        self.fan_buffer = Buffer()
        self.cover_buffer = Buffer()
        self.fringe_buffer = Buffer()
        self.fringe_vao = VertexArray()
        stride = 4 * FRINGE_FLOATS
        self.fringe_vao.attribute(self.fringe_buffer, 0, 2, stride, 0)
        self.fringe_vao.attribute(self.fringe_buffer, 1, 2, stride, 8)
        self.fringe_vao.attribute(self.fringe_buffer, 2, 1, stride, 16)
        self.fringe_vao.attribute(self.fringe_buffer, 3, 1, stride, 20)
        self.fan_vao = VertexArray()
        self.fan_vao.attribute(self.fan_buffer, 0, 2, 8, 0)
        self.cover_vao = VertexArray()
        self.cover_vao.attribute(self.cover_buffer, 0, 2, 24, 0)
        self.cover_vao.attribute(self.cover_buffer, 1, 4, 24, 8)
        GL.glBindVertexArray(0)

    def upload(self, frame: FrameGeometry) -> None:
        """One buffer update each for all fans and all covers of the frame."""
        self.fan_buffer.upload(frame.fan_vertices)
        self.cover_buffer.upload(frame.cover_vertices)
        self.fringe_buffer.upload(frame.fringe_vertices)

    def stencil(self, fan: tuple[int, int], fill_rule: str, counts: tuple[int, ...] | None = None) -> None:
        """Write shapes' winding numbers into the stencil: the triangle fans (one per ring, of
        ``counts`` vertices each, consecutive from ``fan[0]``) of the fan buffer; without
        ``counts``, range ``fan`` as separate triangles."""
        begin_stencil(fill_rule, self.state)
        self.fan_program.use()
        self.fan_vao.bind()
        if counts is None:
            GL.glDrawArrays(GL.GL_TRIANGLES, fan[0], fan[1])
        elif len(counts) == 1:
            GL.glDrawArrays(GL.GL_TRIANGLE_FAN, fan[0], counts[0])
        elif counts:
            firsts, at = [], fan[0]  # a few fans: plain ints, no numpy calls
            for size in counts:
                firsts.append(at)
                at += size
            fast.glMultiDrawArrays(GL.GL_TRIANGLE_FAN, fast.int_array(firsts), fast.int_array(counts), len(counts))

    def stencil_union(self, triangles: tuple[int, int]) -> None:
        """Mark every sample under the triangles (a stroke's overlapping pieces) as inside."""
        self.state.set(False, 0xFF, (GL.GL_ALWAYS, 1, 0xFF), (GL.GL_KEEP, GL.GL_KEEP, GL.GL_REPLACE))
        self.fan_program.use()
        self.fan_vao.bind()
        GL.glDrawArrays(GL.GL_TRIANGLES, triangles[0], triangles[1])

    def fringe_solid(self, fringe: tuple[int, int], fill_rule: str, color: np.ndarray, strip: bool = False) -> None:
        """The anti-aliased edge of a solid shape or stroke in its premultiplied ``color``;
        ``strip``: a fill's fringe (one triangle strip, fringe.fill_fringes), else triangles."""
        if fringe[1] == 0:
            return
        begin_fringe(fill_rule, self.state)
        self.fringe_program.use()
        GL.glUniform4f(self.fringe_program.location("u_color"), *(float(c) for c in color))
        self.draw_fringe(fringe, strip)

    def draw_fringe(self, fringe: tuple[int, int], strip: bool = False) -> None:
        """Draw a fringe range with the current program and state (``strip``: see fringe_solid)."""
        self.fringe_vao.bind()
        GL.glDrawArrays(GL.GL_TRIANGLE_STRIP if strip else GL.GL_TRIANGLES, fringe[0], fringe[1])

    def cover_solid(self, first: int, fill_rule: str) -> None:
        """Fill the stencilled shape with the colour of cover quad ``first``."""
        self.cover_solid_many([first], fill_rule)

    def cover_solid_many(self, firsts: list[int], fill_rule: str) -> None:
        """Fill the stencilled shapes with the colours of their cover quads (one draw)."""
        begin_cover(fill_rule, self.state)
        self.cover_program.use()
        self.cover_vao.bind()
        if len(firsts) == 1:
            GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, firsts[0], 4)
        else:
            fast.glMultiDrawArrays(GL.GL_TRIANGLE_STRIP, fast.int_array(firsts), fast.int_array([4] * len(firsts)), len(firsts))

    def release(self) -> None:
        for item in (self.fan_vao, self.cover_vao, self.fringe_vao, self.fan_buffer, self.cover_buffer, self.fringe_buffer):
            item.release()

