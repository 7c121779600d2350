"""The CPU side of clipping between parts (``Part.clip``): what the stencil passes of a clipped
part draw, as ranges into the frame's arrays (the GL side is render/gl/fill_pass.py, ``ClipStencil``).

A clipped part P may be seen only where ``A(P)`` holds: inside (or outside) the region where its
clip part C1 is seen, which is C1's fill restricted by C1's own clip, and so on down a chain
C1 -> C2 -> ... -> Cn that ends at an unclipped part (a part clipped inside a part drawn in
front of it that is opaque cannot be seen, and is not drawn: ``hidden_behind_clip_parts``).
The stencil computes ``A(P)`` from the chain's end: each step stencils one chain part's fans
and folds them, by that step's mode, into one bit; the last step (C1) writes the bit the
part's passes test. The fans are the very stencil rings each part is drawn with at this
orientation (inset half a pixel, as its cover is), moved half a pixel outward instead for an
``outside`` step, so that the clip edge's anti-aliasing fringe (C1's contour near P, carrying
P's shading) blends across the same band as C1's own fringe does. Consecutive clipped parts with the same chain share the stencil work, and
a part that no contour of its chain comes near, and that lies where it may be seen, is drawn as
if unclipped (``clip_has_no_effect``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from s25d.model.view import ViewAt
from s25d.render.cpu.fringe import FRINGE_PX, fringe_quads

CLIP_EDGE_REACH_PX = 2.0  # the clip edge's fringe is kept where it passes this near the part's bounds


@dataclass(slots=True)
class ClipStep:
    """One chain part's fans and how they fold into the clip bit (``mode`` of the part clipped
    to it); an absent chain part (hidden, a stroke, not drawn here) has no fans: an empty region."""

    fan: tuple[int, int]
    fan_counts: tuple[int, ...]
    fill_rule: str
    mode: str


@dataclass(slots=True)
class ClipDraw:
    """What the passes of one clipped part need: the chain's steps (its end first, C1 last),
    the clip edge's fringe (triangles), the rectangle quads the stencil work is done over, and
    whether this part builds the clip stencil (the first of a run that shares it) and clears it
    (the last of the run)."""

    steps: list[ClipStep]
    key: tuple
    fringe: tuple[int, int] = (0, 0)
    region_first: int = -1  # cover quad over everything the run's stencil work touches
    clean_first: int = -1  # cover quad over this part's own fill, fringe and stroke
    builds: bool = True
    clears: bool = True
    target: int | None = None  # the clip part's shape index (C1), None when it is absent
    built_by: int | None = None  # the index in the frame's parts of the part whose cover builds it
    holds: bool = False  # the run's end keeps the clip bit for the next run of the same chain

    @property
    def nested(self) -> bool:
        """Whether the clip part is itself clipped (the clip edge then tests its region too)."""
        return len(self.steps) > 1


def chain_of(view: ViewAt, index: int, shape_index: dict[str, int]) -> list[tuple[int | None, str]]:
    """(shape index or None when absent, mode) from C1 to the chain's end for shape ``index``;
    a chain that comes back to a part it passed stops there (the reader refuses such files)."""
    shape = view.shapes[index]
    chain: list[tuple[int | None, str]] = []
    seen = {shape.part_id}
    clip = shape.clip
    while clip is not None and clip.part not in seen:
        target = shape_index.get(clip.part)
        chain.append((target, clip.mode))
        seen.add(clip.part)
        clip = view.shapes[target].clip if target is not None else None
    return chain


def hidden_behind_clip_parts(view: ViewAt, plans: list, drawn: list[bool]) -> set[int]:
    """The shapes that cannot be seen because they are clipped inside a part drawn in front of
    them (later in ``view.shapes``) whose fill is opaque: such a part covers all of the region
    it clips to (the far eye and cheek as the head turns away). They are not drawn at all.
    ``plans``: each shape's ``ShapePlan`` (``opaque``); ``drawn``: whether it has a fill here.
    A clip part that fades (opacity below 1) or whose effect does not say its alpha
    (``EffectSpec.alpha``) hides nothing."""
    shape_index = {shape.part_id: index for index, shape in enumerate(view.shapes)}
    hidden: set[int] = set()
    for index, shape in enumerate(view.shapes):
        clip = shape.clip
        if clip is None or clip.mode != "inside":
            continue
        target = shape_index.get(clip.part)
        if target is None or target <= index or not drawn[target]:
            continue
        if plans[target].opaque and view.shapes[target].opacity >= 1.0:
            hidden.add(index)
    return hidden


def union_rect(rects: list[tuple[float, float, float, float]]) -> tuple[float, float, float, float]:
    boxes = [r for r in rects if r[2] > r[0] and r[3] > r[1]]
    if not boxes:
        return (0.0, 0.0, 0.0, 0.0)
    return (min(r[0] for r in boxes), min(r[1] for r in boxes), max(r[2] for r in boxes), max(r[3] for r in boxes))


def shape_points(outlines, shape: int) -> slice | None:
    """The slice of the stencil rings' points that belong to ``shape`` (rings are stored shape
    after shape), or None when it has none."""
    owner = outlines.ring_owner
    thin = outlines.thin
    if owner is None or thin is None:
        return None
    rings = np.flatnonzero(owner == shape)
    if not len(rings):
        return None
    first, last = int(rings[0]), int(rings[-1])
    return slice(int(thin.starts[first]), int(thin.starts[last] + thin.lengths[last]))


def outset_fans(outlines, shape: int, inset_px: float) -> np.ndarray:
    """``shape``'s stencil fans over its rings moved ``inset_px`` outward instead of inward."""
    first, count = outlines.fan_ranges[shape]
    source = outlines.fan_source[first:first + count]
    return np.take(outlines.thin.points, source, axis=0) + np.take(outlines.offsets, source, axis=0) * inset_px


@dataclass
class _Edges:
    """A chain shape's contour edges in pixels (each point and its successor around its ring)
    and their bounds: what every clipped part of a frame that this shape clips tests, made once."""

    z: np.ndarray
    following: np.ndarray
    x0: np.ndarray
    y0: np.ndarray
    x1: np.ndarray
    y1: np.ndarray
    points: slice


def _edges(outlines, shape: int, next_index: np.ndarray, kept: dict[int, _Edges | None]) -> _Edges | None:
    if shape in kept:
        return kept[shape]
    points = shape_points(outlines, shape)
    edges = None
    if points is not None:
        z = outlines.thin.points[points]
        following = outlines.thin.points[next_index[points]]
        edges = _Edges(z, following, np.minimum(z[:, 0], following[:, 0]), np.minimum(z[:, 1], following[:, 1]),
                       np.maximum(z[:, 0], following[:, 0]), np.maximum(z[:, 1], following[:, 1]), points)
    kept[shape] = edges
    return edges


def clip_edge_fringe(outlines, shape: int, near: tuple[float, float, float, float], outside: bool,
                     part: float, next_index: np.ndarray, kept: dict[int, _Edges | None] | None = None) -> np.ndarray:
    """Fringe triangles along ``shape``'s contour where it passes near the rectangle ``near``,
    facing outward (``inside`` clips: coverage falls outside the clip part) or inward
    (``outside`` clips), carrying shaded-part index ``part`` (``next_index``: the stencil
    rings' ``Rings.next_index``; ``kept``: the frame's edges already made, by shape)."""
    edges = _edges(outlines, shape, next_index, {} if kept is None else kept)
    if edges is None:
        return np.zeros((0, 6))
    reach = CLIP_EDGE_REACH_PX
    keep = ((edges.x1 >= near[0] - reach) & (edges.x0 <= near[2] + reach)
            & (edges.y1 >= near[1] - reach) & (edges.y0 <= near[3] + reach))
    if not keep.any():
        return np.zeros((0, 6))
    sign = -1.0 if outside else 1.0
    kept_points = np.flatnonzero(keep) + edges.points.start
    offsets = outlines.offsets[kept_points] * sign
    following_offsets = outlines.offsets[next_index[kept_points]] * sign
    return fringe_quads(edges.z[keep], edges.following[keep], offsets, following_offsets, part, FRINGE_PX)


def add_clips(builder, view: ViewAt, outlines, parts: list, fans_first: int, inset_px: float) -> None:
    """Give every clipped part of the frame (``parts``: frame.PartDraw, drawing order) its
    ClipDraw: the chain's fans (outset ones added to ``builder`` for ``outside`` steps; the
    frame's fans start at ``fans_first``), the clip edge's fringe and the stencil quads."""
    shape_index = {shape.part_id: index for index, shape in enumerate(view.shapes)}
    outset: dict[int, tuple[int, int]] = {}
    next_index = outlines.thin.next_index() if outlines.thin is not None else np.zeros(0, dtype=np.int64)
    clipped = [part for part in parts if part.shape.clip is not None]
    kept: dict[int, _Edges | None] = {}  # each chain shape's edges, made once a frame
    for part in clipped:
        chain = chain_of(view, part.view_index, shape_index)
        if not chain:  # clipped to itself: the reader and the editor refuse it; drawn unclipped
            continue
        steps: list[ClipStep] = []
        rects = [part.rect_px if part.fill != "none" else (0.0, 0.0, 0.0, 0.0), part.stroke_rect_px]
        if clip_has_no_effect(outlines, view, chain, union_rect(rects), next_index, kept):
            continue  # the part is wholly where it may be seen: drawn (and batched) as unclipped
        for target, mode in reversed(chain):
            if target is None or not outlines.fan_ranges[target][1]:
                steps.append(ClipStep((0, 0), (), "nonzero", mode))
                continue
            first, count = outlines.fan_ranges[target]
            fan = (fans_first + first, count)
            if mode == "outside":
                if target not in outset:
                    outset[target] = builder.add_triangles(outset_fans(outlines, target, inset_px))
                fan = outset[target]
            steps.append(ClipStep(fan, outlines.fan_counts[target], view.shapes[target].fill_rule, mode))
            rects.append(outlines.rects[target])
        clip = ClipDraw(steps, tuple((step.fan, step.mode) for step in steps), target=chain[0][0])
        own = union_rect(rects[:2])
        clip.clean_first = builder.add_cover(own, np.zeros(4))
        edge = chain[0][0] if chain else None
        if edge is not None and own[2] > own[0]:
            vertices = clip_edge_fringe(outlines, edge, own, chain[0][1] == "outside", float(max(part.shaded_index, 0)),
                                        next_index, kept)
            if len(vertices):
                clip.fringe = builder.add_fringe(vertices)
        part.clip = clip
        part.clip_rects = rects
    _share_runs(builder, parts)


def clip_has_no_effect(outlines, view: ViewAt, chain: list[tuple[int | None, str]],
                       rect: tuple[float, float, float, float], next_index: np.ndarray,
                       kept: dict[int, _Edges | None] | None = None) -> bool:
    """Whether a part within ``rect`` may be seen all over it: no contour of its chain passes
    near the rectangle (so each chain part's fill is either all over it or nowhere on it) and,
    folded from the chain's end as the stencil folds it, that says seen everywhere. Most of the
    time an eye is well inside its head, and then it costs nothing to clip."""
    if not rect[2] > rect[0]:
        return False
    margin = CLIP_EDGE_REACH_PX + FRINGE_PX + 1.0
    near = (rect[0] - margin, rect[1] - margin, rect[2] + margin, rect[3] + margin)
    centre = (0.5 * (rect[0] + rect[2]), 0.5 * (rect[1] + rect[3]))
    seen = True  # A(Cn): where the chain's end may be seen is everywhere
    kept = {} if kept is None else kept
    for target, mode in reversed(chain):
        covered = False
        if target is not None:
            edges = _edges(outlines, target, next_index, kept)
            if edges is not None:
                found = _covers(edges, near, centre, view.shapes[target].fill_rule)
                if found is None:
                    return False
                covered = found
        inside = covered and seen
        seen = inside if mode == "inside" else not inside
    return seen


def _covers(edges: _Edges, near: tuple[float, float, float, float], centre: tuple[float, float],
            fill_rule: str) -> bool | None:
    """Whether the fill of the rings of ``edges`` covers ``centre``; None when one of their
    edges passes through the rectangle ``near`` (then it covers part of it)."""
    z, following = edges.z, edges.following
    if ((edges.x1 >= near[0]) & (edges.x0 <= near[2]) & (edges.y1 >= near[1]) & (edges.y0 <= near[3])).any():
        return None
    qx, qy = centre
    up = (z[:, 1] <= qy) & (following[:, 1] > qy)
    down = (z[:, 1] > qy) & (following[:, 1] <= qy)
    side = (following[:, 0] - z[:, 0]) * (qy - z[:, 1]) - (qx - z[:, 0]) * (following[:, 1] - z[:, 1])
    winding = int(np.count_nonzero(up & (side > 0))) - int(np.count_nonzero(down & (side < 0)))
    return winding % 2 == 1 if fill_rule == "evenodd" else winding != 0


def _share_runs(builder, parts: list) -> None:
    """Consecutive clipped parts with the same chain build the clip stencil once: the first of
    a run builds it over the union of the run's rectangles, the last clears it; or the run's
    clip part builds it with its own cover, where that can be done (``_clip_part_builds``); and
    a run of the same chain as the run before it, with only unclipped parts between, takes the
    region that run leaves (it does not clear it, and what is drawn between keeps it)."""
    run: list = []
    first = 0  # where the run starts in ``parts``
    previous: tuple[int, ClipDraw] | None = None  # the last run's end (index in ``parts``) and its last clip
    for index, part in enumerate([*parts, None]):
        clip = part.clip if part is not None else None
        if run and (clip is None or clip.key != run[0].clip.key):
            region = builder.add_cover(union_rect([rect for member in run for rect in member.clip_rects]), np.zeros(4))
            for position, member in enumerate(run):
                member.clip.region_first = region
                member.clip.builds = position == 0
                member.clip.clears = position == len(run) - 1
            builder_index = _clip_part_builds(run[0].clip, parts, first)
            if builder_index is not None:
                parts[builder_index].keeps_clip = True
                run[0].clip.builds = False
                run[0].clip.built_by = builder_index
            elif previous is not None and _takes_region(previous, run[0].clip, parts, first):
                previous[1].clears = False
                previous[1].holds = True
                run[0].clip.builds = False
            previous = (index - 1, run[-1].clip)
            run = []
        if clip is not None:
            if not run:
                first = index
            run.append(part)


def _takes_region(previous: tuple[int, ClipDraw], clip: ClipDraw, parts: list, first: int) -> bool:
    """Whether the run starting at ``first`` can take the clip region the run before it leaves
    (``previous``: that run's last index in ``parts`` and its last clip): both clipped by one
    chain, and only unclipped parts drawn between them."""
    end, before = previous
    return before.key == clip.key and all(part.clip is None and not part.keeps_clip for part in parts[end + 1:first])


def _clip_part_builds(clip: ClipDraw, parts: list, first: int) -> int | None:
    """The index in ``parts`` of the clip part of the run starting at ``first`` when its cover
    can build the run's clip region, else None: the run is clipped inside it, it is drawn
    unclipped and alone in its batch, and what is drawn from it to the run is unclipped and
    builds no other run. Its cover then leaves the clip bit where it draws
    (render/gl/fill_pass.begin_cover), which is what the clip fans and their fold give (the same
    fans, inset as its cover is), and what is drawn until the run leaves that bit alone
    (``StencilState.hold``). Faces are drawn this way: the eyes, cheeks and mouth in front of
    the head, with the nose among them."""
    if len(clip.steps) != 1 or clip.steps[0].mode != "inside" or clip.target is None:
        return None
    found = next((index for index in range(first - 1, -1, -1) if parts[index].view_index == clip.target), None)
    if found is None:
        return None
    target = parts[found]
    if target.clip is not None or target.fill == "none" or target.keeps_clip:
        return None
    if any(between.clip is not None or between.keeps_clip for between in parts[found + 1:first]):
        return None
    return found
