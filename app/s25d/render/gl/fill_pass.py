"""Per-pixel clipping by stencil-then-cover, and the solid fill (the paper's fast path).

Why stencil-then-cover: the paper clips each shape's shaded bounding rectangle to its
contour per pixel. We do it in two draws per shape: (1) a *stencil* draw of fan triangles
from one anchor over every ring, which leaves the winding number of each sample in the
stencil buffer (front faces +1, back faces -1; even-odd toggles bit 0), with colour writes
off; (2) a *cover* draw of the bounding rectangle (a quad for solid parts, the tessellated
grid for shaded ones) that passes only where the stencil is non-zero (or odd) and zeroes the
stencil as it goes, ready for the next shape. Holes, self-intersections and both fill rules
come out exactly; edges are anti-aliased by the fringe pass (render/cpu/fringe.py), drawn
between the two where the stencil says outside (and supersampling on top when asked for,
render/gl/targets.py).

Clipping between parts (render/cpu/clip_plan.py) uses two more stencil bits while a clipped part
is drawn: ``CLIP_BIT`` where the part may be seen, ``OUTER_BIT`` where its clip part may be
(nested clips), both built from the chain parts' fans by quads over the stencil (``build_clip``);
the winding count then has five bits. The part's fringe passes only where ``CLIP_BIT`` is set,
its cover only where it is set and the winding says inside; the clip edge's own fringe passes
where the winding is left (inside the part, outside the clip) and zeroes it, so it blends once.
A per-pixel winding-number loop in the fragment shader was several times slower on llvmpipe
(docs/PERFORMANCE.md), and a constrained triangulation would cost CPU time per frame.
"""
from __future__ import annotations

import numpy as np
from OpenGL import GL

from s25d.render.cpu.clip_plan import ClipDraw
from s25d.render.cpu.frame import FrameGeometry
from s25d.render.cpu.fringe import FLOATS as FRINGE_FLOATS
from s25d.render.gl import fast
from s25d.render.gl.objects import Buffer, Program, VertexArray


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
        self.held = 0  # stencil bits held for a clipped run drawn later: no state writes or tests them
        self.hold_next = 0  # bits held from the next state on (set by the cover that writes them)

    def forget(self) -> None:
        self.color = self.mask = self.func = self.ops = None
        self.held = self.hold_next = 0

    def hold(self, bits: int) -> None:
        """Keep ``bits`` out of every state set after the current one, until ``release``."""
        self.hold_next = bits

    def release(self) -> None:
        self.held = self.hold_next = 0

    def set(self, color: bool, mask: int, func: tuple[int, int, int], ops: tuple) -> None:
        if self.hold_next:
            self.held, self.hold_next = self.hold_next, 0
        if self.held:  # the pass's own bits only: the held ones are neither written nor tested
            keep = 0xFF & ~self.held
            mask &= keep
            func = (func[0], func[1] & keep, func[2] & keep)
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
CLIP_BIT = 0x40  # while a clipped part is drawn: where it may be seen
OUTER_BIT = 0x20  # while a clipped part is drawn: where its clip part may be seen
CLIPPED_WINDING = 0x1F  # the winding count (mod 32) while the clip bits are in use
_NONZERO_OPS = ((GL.GL_KEEP, GL.GL_KEEP, GL.GL_INCR_WRAP), (GL.GL_KEEP, GL.GL_KEEP, GL.GL_DECR_WRAP))
_INVERT_OPS = (GL.GL_KEEP, GL.GL_KEEP, GL.GL_INVERT)
_ZERO_OPS = (GL.GL_ZERO, GL.GL_ZERO, GL.GL_ZERO)
_ZERO_PASSED = (GL.GL_KEEP, GL.GL_KEEP, GL.GL_ZERO)
_KEEP_OPS = (GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
_FOLD_OPS = (GL.GL_ZERO, GL.GL_ZERO, GL.GL_REPLACE)  # a clip step: the bit where it passes, else zero


_ALWAYS = (GL.GL_ALWAYS, 0, 0xFF)
_FRINGE_FUNC = {rule: (GL.GL_EQUAL, 0, (0x01 if rule == "evenodd" else WINDING_BITS) | FRINGE_MARK)
                for rule in ("evenodd", "nonzero")}
_COVER_FUNC = {rule: (GL.GL_NOTEQUAL, 0, 0x01 if rule == "evenodd" else WINDING_BITS) for rule in ("evenodd", "nonzero")}


def clipped_winding(fill_rule: str) -> int:
    """The stencil bits of a winding count while the clip bits are in use."""
    return 0x01 if fill_rule == "evenodd" else CLIPPED_WINDING


def begin_stencil(fill_rule: str, state: StencilState, clipped: bool = False) -> None:
    """State for writing a shape's winding numbers into the stencil (no colour); ``clipped``:
    into the low bits only, the clip bits kept."""
    if fill_rule == "evenodd":
        state.set(False, 0x01, _ALWAYS, _INVERT_OPS)
    else:
        state.set(False, CLIPPED_WINDING if clipped else 0xFF, _ALWAYS, _NONZERO_OPS)


def begin_fringe(fill_rule: str, state: StencilState, clipped: bool = False) -> None:
    """State for the anti-aliasing fringe: colour only where the stencil says outside and no
    fringe of this shape has blended yet (its overlapping quads at sharp corners blend once);
    ``clipped``: only where the part may be seen, too."""
    if clipped:
        winding = clipped_winding(fill_rule)
        state.set(True, FRINGE_MARK, (GL.GL_EQUAL, CLIP_BIT, FRINGE_MARK | CLIP_BIT | winding), _INVERT_OPS)
        return
    state.set(True, FRINGE_MARK, _FRINGE_FUNC["evenodd" if fill_rule == "evenodd" else "nonzero"], _INVERT_OPS)


def begin_cover(fill_rule: str, state: StencilState, clipped: bool = False, keeps_clip: bool = False) -> None:
    """State for drawing colour where the stencil says inside, zeroing it (fringe marks
    included: the cover rectangle holds the whole fringe) on the way; ``clipped``: only where
    the part may be seen too (the clip bit set and a winding count above it), zeroing only the
    count where it draws: the rest of the count is the clip edge's (``begin_clip_edge``).
    ``keeps_clip`` (``PartDraw.keeps_clip``): where it draws it leaves ``CLIP_BIT`` instead of
    zero, the clip region of the next clipped run, which then needs no stencil work of its own
    to build it (the count is tested mod 64 there, not 128: the bit is kept out of the
    comparison); every state set from then until that run (``build_clip``) leaves the clip bits
    alone (``StencilState.hold``), its count taken mod 32 as a clipped part's is."""
    if keeps_clip:
        state.set(True, 0xFF, (GL.GL_NOTEQUAL, CLIP_BIT, 0x01 if fill_rule == "evenodd" else WINDING_BITS & ~CLIP_BIT),
                  _FOLD_OPS)  # CLIP_BIT where it draws, else zero, as a clip step's fold
        state.hold(CLIP_BIT | OUTER_BIT)  # what is drawn until the run (its strands, stroke, parts between) keeps it
        return
    if clipped:
        winding = clipped_winding(fill_rule)
        state.set(True, winding, (GL.GL_LESS, CLIP_BIT, CLIP_BIT | winding), _ZERO_PASSED)
        return
    state.set(True, 0xFF, _COVER_FUNC["evenodd" if fill_rule == "evenodd" else "nonzero"], _ZERO_OPS)


def begin_clip_edge(fill_rule: str, state: StencilState, nested: bool) -> None:
    """State for a clipped part's fringe along the clip edge, after its cover: colour where the
    part's winding count is left (inside the part, outside the clip region), zeroed as it
    blends; ``nested``: only where the clip part may be seen too."""
    winding = clipped_winding(fill_rule)
    func = (GL.GL_LESS, OUTER_BIT, OUTER_BIT | winding) if nested else (GL.GL_NOTEQUAL, 0, winding)
    state.set(True, winding, func, _ZERO_PASSED)


def begin_unclipped(state: StencilState, clipped: bool = False) -> None:
    """State for colour everywhere (the fur strands over a part's fill), the stencil test passing
    always; what it writes is zero, which the stencil holds everywhere between parts.
    ``clipped``: only where a clipped part may be seen, the stencil kept."""
    if clipped:
        state.set(True, 0, (GL.GL_EQUAL, CLIP_BIT, CLIP_BIT), _KEEP_OPS)
        return
    state.set(True, 0xFF, _ALWAYS, _ZERO_OPS)


def clip_fold(step: int, steps: int, mode: str, fill_rule: str) -> tuple[int, tuple[int, int, int]]:
    """The write mask and stencil function of clip step ``step`` of ``steps`` (render/cpu/clip_plan.py):
    it folds the chain part's winding count (just stencilled) into ``OUTER_BIT``, or into
    ``CLIP_BIT`` at the last step, with what that bit held (nothing at the first step): for
    ``inside``, where both say inside; for ``outside``, where they do not. The count is zeroed."""
    winding = clipped_winding(fill_rule)
    target = CLIP_BIT if step == steps - 1 else OUTER_BIT
    reference = target | OUTER_BIT  # what the fold replaces with, masked by the write mask
    if step == 0:
        func = (GL.GL_NOTEQUAL if mode == "inside" else GL.GL_EQUAL, reference, winding)
    else:
        func = (GL.GL_LESS if mode == "inside" else GL.GL_GEQUAL, reference, OUTER_BIT | winding)
    return target | winding, func


class FillPass:
    """Owns the fan and cover buffers and programs; draws stencils and solid covers.
    ``clipped`` is set while a clipped part is drawn (``build_clip`` to ``end_clip``)."""

    def __init__(self, fan_program: Program, cover_program: Program, fringe_program: Program) -> None:
        self.state = StencilState()
        self.clipped = False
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
        mask = CLIPPED_WINDING if self.clipped else 0xFF
        self.state.set(False, mask, (GL.GL_ALWAYS, 1, 0xFF), (GL.GL_KEEP, GL.GL_KEEP, GL.GL_REPLACE))
        self.fan_program.use()
        self.fan_vao.bind()
        GL.glDrawArrays(GL.GL_TRIANGLES, triangles[0], triangles[1])

    def fringe_solid(self, fringe: tuple[int, int], fill_rule: str, color: np.ndarray, strip: bool = False) -> None:
        """The anti-aliased edge of a solid shape or stroke in its premultiplied ``color``;
        ``strip``: a fill's fringe (one triangle strip, fringe.fill_fringes), else triangles."""
        if fringe[1] == 0:
            return
        begin_fringe(fill_rule, self.state, self.clipped)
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

    def cover_solid_many(self, firsts: list[int], fill_rule: str, keeps_clip: bool = False) -> None:
        """Fill the stencilled shapes with the colours of their cover quads (one draw);
        ``keeps_clip``: see ``begin_cover``."""
        begin_cover(fill_rule, self.state, self.clipped, keeps_clip)
        self.cover_program.use()
        self.cover_vao.bind()
        if len(firsts) == 1:
            GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, firsts[0], 4)
        else:
            fast.glMultiDrawArrays(GL.GL_TRIANGLE_STRIP, fast.int_array(firsts), fast.int_array([4] * len(firsts)), len(firsts))

    def build_clip(self, clip: ClipDraw) -> int:
        """Write where a clipped part may be seen into the clip bits (render/cpu/clip_plan.py), step
        by step from the chain's end; sets ``clipped``. Returns the number of draws."""
        self.clipped = True
        self.state.release()  # a region a clip part's cover kept: the clipped states use its bits
        calls = 0
        if not clip.builds:
            return calls
        for index, step in enumerate(clip.steps):
            if step.fan[1]:
                self.stencil(step.fan, step.fill_rule, step.fan_counts)
                calls += 1
            mask, func = clip_fold(index, len(clip.steps), step.mode, step.fill_rule)
            self.state.set(False, mask, func, _FOLD_OPS)
            self._quad(clip.region_first)
            calls += 1
        return calls

    def clip_edge_solid(self, fringe: tuple[int, int], nested: bool, fill_rule: str, color: np.ndarray) -> int:
        """Clipped solid fills' (or a stroke's) anti-aliased edge along the clip edge: the
        ``fringe`` triangles (ClipDraw.fringe, or a batch's joined ranges of them)."""
        if not fringe[1]:
            return 0
        begin_clip_edge(fill_rule, self.state, nested)
        self.fringe_program.use()
        GL.glUniform4f(self.fringe_program.location("u_color"), *(float(c) for c in color))
        self.draw_fringe(fringe)
        return 1

    def clean_clipped(self, clip: ClipDraw) -> int:
        """Zero a clipped part's winding counts and fringe marks, keeping the clip bits (before its
        stroke, which stencils again)."""
        self.state.set(False, FRINGE_MARK | CLIPPED_WINDING, _ALWAYS, _ZERO_OPS)
        self._quad(clip.clean_first)
        return 1

    def end_clip(self, clips: list[ClipDraw]) -> int:
        """After clipped parts (a batch of one run, in order): zero what they left, the clip bits
        too when the last ends the run."""
        self.clipped = False
        if clips[-1].clears:
            self.state.set(False, 0xFF, _ALWAYS, _ZERO_OPS)
            self._quad(clips[-1].region_first)
            return 1
        for clip in clips:
            self.clean_clipped(clip)
        if clips[-1].holds:  # the next run of this chain uses the region: what is drawn until then keeps it
            self.state.hold(CLIP_BIT | OUTER_BIT)
        return len(clips)

    def _quad(self, first: int) -> None:
        """Cover quad ``first`` with the current state (the stencil-only quads of clipping)."""
        self.cover_program.use()
        self.cover_vao.bind()
        GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, first, 4)

    def release(self) -> None:
        for item in (self.fan_vao, self.cover_vao, self.fringe_vao, self.fan_buffer, self.cover_buffer, self.fringe_buffer):
            item.release()

