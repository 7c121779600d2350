"""Consecutive parts drawn as one: fewer passes, the same picture.

Each part is drawn by three passes (stencil, fringe, cover), about 25 GL calls, in back-to-front
order. Consecutive parts whose rectangles are apart (by more than a fringe can reach past its
cover rectangle: the miter limit, in pixels, plus one) touch disjoint pixels and stencil samples,
so their stencils can be written by one draw, their fringes by one and their covers by one: the
order between them cannot show. A batch also needs the same fill rule, the same way of drawing
(one material, or one solid colour), no strokes, the same clip run (render/cpu/clip_plan.py), and ranges that follow each other in the frame's buffers
(they do: the CPU stage lays parts out in drawing order). An effect with a geometry pass (fur)
draws past its parts' outlines: its parts join a batch only when the effect declares how far
(``EffectSpec.geometry_reach``) and they are that much farther apart; their grid triangles are
captured together and their strands drawn by one call. On the bunny, 17 parts make 7 to 11
batches (fur 9 to 12); each batch saves its extra parts' state changes (``docs/PERFORMANCE.md``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from s25d.render.cpu.frame import PartDraw
from s25d.render.cpu.grid import MAX_TES_VERTICES, ShadedParts
from s25d.render.cpu.materials import Shading
from s25d.render.cpu.strokes import MITER_LIMIT

APART_PX = MITER_LIMIT + 1.0  # a fringe reaches at most the miter limit past its contour


@dataclass
class Batch:
    """Parts drawn together; ``parts[0]`` gives the state (rule, colour), ``shading`` the
    material they share (its effect, values and solid colour)."""

    parts: list[PartDraw] = field(default_factory=list)
    shading: Shading | None = None

    @property
    def fan(self) -> tuple[int, int]:
        return _joined([part.fan for part in self.parts])

    @property
    def fan_counts(self) -> tuple[int, ...]:
        parts = self.parts
        if len(parts) == 1:
            return parts[0].fan_counts
        return tuple([count for part in parts for count in part.fan_counts])

    @property
    def fringe(self) -> tuple[int, int]:
        return _joined([part.fringe for part in self.parts])

    @property
    def clip_fringe(self) -> tuple[int, int]:
        """The clip edge's fringe of a batch of clipped parts (render/cpu/clip_plan.py)."""
        ranges = [part.clip.fringe for part in self.parts if part.clip is not None and part.clip.fringe[1]]
        return _joined(ranges) if ranges else (0, 0)


def _joined(ranges: list[tuple[int, int]]) -> tuple[int, int]:
    """One (first, count) range over consecutive ranges (a batch's parts follow each other)."""
    if len(ranges) == 1:
        return ranges[0]
    return ranges[0][0], sum([count for _, count in ranges])


def _apart(a: tuple[float, float, float, float], b: tuple[float, float, float, float], margin: float) -> bool:
    return a[2] + margin < b[0] or b[2] + margin < a[0] or a[3] + margin < b[1] or b[3] + margin < a[1]


def _follows(first: tuple[int, int], second: tuple[int, int]) -> bool:
    return first[0] + first[1] == second[0]


def _same_clip_run(last: PartDraw, part: PartDraw) -> bool:
    """Whether two parts are both unclipped, or clipped parts of one run that shares its clip
    stencil (render/cpu/clip_plan.py: a run's clip edge fringes are laid out one after another)."""
    if last.clip is None or part.clip is None:
        return last.clip is None and part.clip is None
    return last.clip.region_first == part.clip.region_first


def geometry_margin(shading: Shading, reach_scale: float, reach_extra: float) -> float | None:
    """How much farther apart than a fringe's reach two parts of a geometry effect must be to be
    drawn as one batch: the effect's declared reach (``EffectSpec.geometry_reach``, model units,
    times ``reach_scale`` pixels per unit) plus ``reach_extra`` pixels (a strand's width); None
    when the effect declares none or no scale is given (then its parts are never batched)."""
    spec = shading.effect
    if spec is None or not spec.geometry_reach or reach_scale <= 0.0:
        return None
    try:
        reach = float(shading.values.get(spec.geometry_reach, 0.0))
    except (TypeError, ValueError):
        return None
    return max(reach, 0.0) * reach_scale + reach_extra


def joins(batch: Batch, part: PartDraw, shadings: list[Shading], margin: float = APART_PX,
          reach_scale: float = 0.0, reach_extra: float = 0.0) -> bool:
    """Whether ``part`` (next in drawing order) can be drawn with ``batch``; ``reach_scale``
    (pixels per model unit) and ``reach_extra`` let parts of a geometry effect that declares
    its reach join too (``geometry_margin``)."""
    head, last = batch.parts[0], batch.parts[-1]
    fill = part.fill
    if fill != head.fill or fill == "none" or part.fill_rule != head.fill_rule or head.stroke_cover_first >= 0:
        return False
    if part.stroke_cover_first >= 0 or not _follows(last.fan, part.fan) or not _follows(last.fringe, part.fringe):
        return False
    if not _same_clip_run(last, part) or head.keeps_clip or part.keeps_clip:
        return False  # a part whose cover builds the next run's clip region is drawn alone
    if fill == "shaded":
        mine, theirs = shadings[part.view_index], shadings[head.view_index]
        if mine.effect is None or mine.material is None or theirs.material is None:
            return False
        if mine.material.id != theirs.material.id or mine.effect is not theirs.effect:
            return False
        if part.shaded_index != last.shaded_index + 1:
            return False
        if mine.effect.geometry_glsl:  # its strands reach past the part: only as far as declared
            extra = geometry_margin(mine, reach_scale, reach_extra)
            if extra is None:
                return False
            margin += extra
    elif part.color is not head.color and part.color.tolist() != head.color.tolist():
        return False
    rect = part.rect_px
    for other in batch.parts:
        if not _apart(rect, other.rect_px, margin):
            return False
    return True


def group_parts(parts: list[PartDraw], shadings: list[Shading], margin: float = APART_PX,
                reach_scale: float = 0.0, reach_extra: float = 0.0) -> list[Batch]:
    """The frame's parts in drawing order, as batches of consecutive parts (most of one part)."""
    batches: list[Batch] = []
    for part in parts:
        if batches and joins(batches[-1], part, shadings, margin, reach_scale, reach_extra):
            batches[-1].parts.append(part)
        else:
            batches.append(Batch([part], shadings[part.view_index]))
    return batches


def triangle_bases(batches: list[Batch], shaded: ShadedParts) -> dict[int, int]:
    """For each shaded part of a geometry effect batched after others (by shaded index), how
    many grid triangles the earlier parts of its batch capture; it goes into the part's record
    (texel 3, y: ``shaders/lib/parts.glsl``, render/cpu/plan.py). The geometry pass numbers each
    part's triangles from 0 however its part is batched, so what it grows per triangle (fur's
    strands, seeded by that number) does not change when the batches do. (Records hold 0 there
    from ``pack_parts``: a part alone, or first in its batch, needs nothing.)"""
    bases: dict[int, int] = {}
    for batch in batches:
        head = batch.parts[0]
        if len(batch.parts) < 2 or head.fill != "shaded":
            continue
        effect = batch.shading.effect if batch.shading is not None else None
        if effect is None or not effect.geometry_glsl:
            continue
        base = 0
        for part in batch.parts:
            if base:
                bases[part.shaded_index] = base
            base += shaded.triangles[part.shaded_index]
    return bases


def grid_ranges(batch: Batch, shaded: ShadedParts) -> list[tuple[int, int]]:
    """The batch's patch ranges, consecutive parts' merged while a draw stays under llvmpipe's
    limit of MAX_TES_VERTICES evaluation vertices (grid.py)."""
    if len(batch.parts) == 1:
        return shaded.draws[batch.parts[0].shaded_index]
    ranges: list[tuple[int, int]] = []
    budget = 0
    tes = shaded.tes_vertices
    for part in batch.parts:
        own = shaded.draws[part.shaded_index]
        cost = tes[part.shaded_index] if tes is not None else MAX_TES_VERTICES
        if len(own) == 1 and ranges and budget + cost <= MAX_TES_VERTICES and _follows(ranges[-1], own[0]):
            first, count = ranges[-1]
            ranges[-1] = (first, count + own[0][1])
            budget += cost
        else:
            ranges.extend(own)
            budget = cost if len(own) == 1 else MAX_TES_VERTICES  # a split part starts no merge
    return ranges
