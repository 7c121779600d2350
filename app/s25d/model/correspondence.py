"""Preprocessing of a part for interpolation: corresponding samples across key views.

Every subpath (and every shading constraint) of a part becomes a *track*: the same
number of points in each key view that holds the part, relative to the projection of the
part's 3D anchor in that view (the drawing's offset from it kept), resampled by arc length, with the same winding and start points chosen to
lie closest to the part's reference view. ``prepared.py`` concatenates the tracks of
all parts so that an interpolation is one weighted sum over arrays.

Top and bottom views (poles) keep a dense copy of each closed track instead: yaw turns
their drawing in its plane, and the start point that matches the other views depends on
that turn, so it is picked per call (see ``PoleCurve`` and ``pole_alignment``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from s25d.model.anchors import is_pole, outline_centroid, pole_roll, solve_anchor, view_rotation
from s25d.model.document import BezierPath, ConstraintKind, Part, PartView
from s25d.model.geometry import align_closed, align_open, angle_table, centroid, flatten_path, resample, signed_area
from s25d.model.pole_alignment import CORRECTION_STEPS, SIDE_PITCH, correction_table, correction_yaws
from s25d.model.view_weights import ViewWeights

MIN_SAMPLES, MAX_SAMPLES = 128, 512
"""Points per closed or open subpath: 32 per Bézier segment, within these bounds."""
CONSTRAINT_SAMPLES = 48
POLE_OVERSAMPLING = 2
"""Dense samples per track sample of a pole view's closed curves, between which a turned start
point is interpolated linearly: twice the samples stay within 5e-5 of the model's size of
16 times' (0.01 px on the bunny at 1024x768, against 8 times; tested), and the table a frame reads
is a quarter of eight times' (280 KB, not 1.1 MB, per pole view of the bunny)."""
ANGLE_TABLE_SIZE = 720


@dataclass
class Track:
    """One subpath or constraint of one part, sampled alike in every key view."""

    part: int
    start: int
    count: int
    closed: bool
    constraint: str | None = None
    flip: bool = False  # the reference drawing runs the other way: output is reversed back


@dataclass
class PoleCurve:
    """A closed track in a top or bottom view, densely sampled, to re-pick its start per call."""

    track: int  # index among the part's tracks
    dense: np.ndarray  # (POLE_OVERSAMPLING * count, 2) about the anchor's projection (offset kept), unrotated
    table: np.ndarray  # (ANGLE_TABLE_SIZE + 1,) arc fraction per polar angle (geometry.angle_table)
    turn: float  # +1 counter-clockwise, -1 clockwise (holes)
    alpha0: float  # polar angle of the dense curve's first point
    target: float  # screen direction where the start point belongs
    corrections: np.ndarray  # (pole_alignment.CORRECTION_STEPS + 1,) start shift in samples by yaw


@dataclass
class PartData:
    """The preprocessing of one part (cached per part, so an edit redoes only that part)."""

    tracks: list[Track]  # part-local: part 0, starts from 0
    track_holds: list[np.ndarray]  # per track (V,) views its weights run over
    samples: list[np.ndarray]  # per track (V, count, 2)
    pole_curves: dict[int, list[PoleCurve]]  # per pole view
    constraint_info: dict[int, tuple[ConstraintKind, bool]]  # local track -> (kind, flip)
    hold: np.ndarray  # (V,)
    visible: np.ndarray  # (V,)
    fills: np.ndarray  # (V, 4)
    materials: list[str | None]  # (V,)
    anchor: np.ndarray  # (3,)


def _usable(view: PartView) -> bool:
    return any(len(path.points) >= 2 for path in view.paths)


def sample_count(paths: list[BezierPath]) -> int:
    """Samples for a track: 32 per Bézier segment of its most detailed view, in bounds."""
    segments = max((path.segment_count for path in paths), default=1)
    count = int(np.clip(32 * segments, MIN_SAMPLES, MAX_SAMPLES))
    return (count + 7) // 8 * 8


@dataclass
class _ViewShape:
    """One part in one key view: dense subpaths (counter-clockwise), anchor, closedness."""

    view: int
    polys: list[np.ndarray]
    paths: list[BezierPath]
    anchor: np.ndarray
    reversed: bool


def reverse(poly: np.ndarray, closed: bool) -> np.ndarray:
    """The polyline run the other way; a closed one keeps its start point."""
    return np.roll(poly[::-1], 1, axis=0) if closed else poly[::-1].copy()


def _view_shape(index: int, view: PartView) -> _ViewShape:
    paths = [path for path in view.paths if len(path.points) >= 2]
    polys = [flatten_path(path) for path in paths]
    closed_polys = [poly for poly, path in zip(polys, paths) if path.closed and len(poly) >= 3]
    flip = bool(closed_polys) and signed_area(max(closed_polys, key=lambda p: abs(signed_area(p)))) < 0
    if flip:
        polys = [reverse(poly, path.closed) for poly, path in zip(polys, paths)]
    anchor = np.asarray(view.anchor, dtype=float) if view.anchor is not None else outline_centroid(polys, [p.closed for p in paths])
    return _ViewShape(index, [poly - anchor for poly in polys], paths, anchor, flip)


def _match_subpaths(ref: _ViewShape, other: _ViewShape) -> list[int | None]:
    """For each reference subpath, the index of the corresponding subpath in ``other``."""
    ref_closed = [path.closed for path in ref.paths]
    other_closed = [path.closed for path in other.paths]
    if ref_closed == other_closed:
        return list(range(len(ref.paths)))
    centres = [centroid(poly, path.closed) for poly, path in zip(other.polys, other.paths)]
    free = set(range(len(other.paths)))
    matches: list[int | None] = []
    for poly, path in zip(ref.polys, ref.paths):
        here = centroid(poly, path.closed)
        options = [j for j in free if other_closed[j] == path.closed]
        if not options:
            matches.append(None)
            continue
        best = min(options, key=lambda j: float(np.sum((centres[j] - here) ** 2)))
        free.discard(best)
        matches.append(best)
    return matches


class _PartBuilder:
    """Builds the PartData of one part against the document's key views."""

    def __init__(self, orientations: list[tuple[float, float]], view_ids: list[str], weights: ViewWeights) -> None:
        self.orientations = orientations
        self.weights = weights
        self.poles = np.array([is_pole(p) for p, _ in orientations], dtype=bool)
        self.view_ids = view_ids
        self.tracks: list[Track] = []
        self.track_holds: list[np.ndarray] = []
        self.samples: list[np.ndarray] = []
        self.pole_curves: dict[int, list[PoleCurve]] = {}
        self.constraint_info: dict[int, tuple[ConstraintKind, bool]] = {}
        self.cursor = 0

    def build(self, part: Part) -> PartData | None:
        ids = self.view_ids
        shapes = [_view_shape(v, part.views[vid]) for v, vid in enumerate(ids) if vid in part.views and _usable(part.views[vid])]
        if not shapes:
            return None
        hold = np.zeros(len(ids), dtype=bool)
        hold[[s.view for s in shapes]] = True
        visible = np.array([hold[v] and part.views[vid].visible for v, vid in enumerate(ids)], dtype=bool)
        fills = np.array([part.views[vid].fill if hold[v] else (0.8, 0.8, 0.8, 1.0) for v, vid in enumerate(ids)],
                         dtype=float).reshape(len(ids), 4)
        materials = [(part.views[vid].material or part.material) if hold[v] else part.material for v, vid in enumerate(ids)]
        anchor = solve_anchor((*self.orientations[s.view], s.anchor, part.views[ids[s.view]].depth) for s in shapes)
        self._add_paths(shapes, hold)
        self._add_constraints(part, shapes, hold)
        self._correct_pole_starts()
        self._keep_offsets(shapes, anchor)
        return PartData(self.tracks, self.track_holds, self.samples, self.pole_curves, self.constraint_info,
                        hold, visible, fills, materials, anchor)

    def _reference(self, shapes: list[_ViewShape]) -> _ViewShape:
        side = [s for s in shapes if not self.poles[s.view]] or shapes
        return max(side, key=lambda s: (len(s.paths), -s.view))

    def _add_paths(self, shapes: list[_ViewShape], hold: np.ndarray) -> None:
        ref = self._reference(shapes)
        matches = {s.view: _match_subpaths(ref, s) for s in shapes}
        for k, ref_path in enumerate(ref.paths):
            group = [s.paths[m] for s in shapes if (m := matches[s.view][k]) is not None]
            per_view: dict[int, np.ndarray | None] = {s.view: (s.polys[m] if (m := matches[s.view][k]) is not None else None)
                                                      for s in shapes}
            t = self._add_track(ref, per_view, ref.polys[k], ref_path.closed, sample_count(group), hold, None)
            self.tracks[t].flip = ref.reversed

    def _add_constraints(self, part: Part, shapes: list[_ViewShape], hold: np.ndarray) -> None:
        by_id: dict[str, dict[int, np.ndarray]] = {}
        info: dict[str, tuple[ConstraintKind, bool]] = {}
        for s in shapes:
            for constraint in part.views[self.view_ids[s.view]].constraints:
                if len(constraint.path.points) < 2:
                    continue
                by_id.setdefault(constraint.id, {})[s.view] = flatten_path(constraint.path) - s.anchor
                info.setdefault(constraint.id, (constraint.kind, constraint.flip))
        for cid, polys in by_id.items():
            ref_view = min(polys, key=lambda v: (bool(self.poles[v]), v))
            ref = next(s for s in shapes if s.view == ref_view)
            per_view: dict[int, np.ndarray | None] = {s.view: polys.get(s.view) for s in shapes}
            t = self._add_track(ref, per_view, polys[ref_view], False, CONSTRAINT_SAMPLES, hold, cid,
                                keep_direction=True)
            holds_c = np.zeros_like(hold)
            holds_c[list(polys)] = True
            self.constraint_info[t] = info[cid]
            self.track_holds[t] = holds_c

    def _add_track(self, ref: _ViewShape, per_view: dict[int, np.ndarray | None], ref_poly: np.ndarray,
                   closed: bool, count: int, hold: np.ndarray, constraint: str | None,
                   keep_direction: bool = False) -> int:
        ref_samples = resample(ref_poly, closed, count)
        ref_center = centroid(ref_poly, closed)
        target = float(np.arctan2(*(ref_samples[0] - ref_center)[::-1])) if not self.poles[ref.view] else 0.0
        samples = np.zeros((len(self.view_ids), count, 2))
        t = len(self.tracks)
        for v, poly in per_view.items():
            if poly is None:
                samples[v] = ref_center
            elif closed and self.poles[v]:
                self.pole_curves.setdefault(v, []).append(_pole_curve(t, poly, count, target))
            else:
                samples[v] = self._aligned(v, ref, poly, ref_samples, closed, keep_direction)
        self.tracks.append(Track(0, self.cursor, count, closed, constraint))
        self.track_holds.append(hold.copy())
        self.samples.append(samples)
        self.cursor += count
        return t

    def _aligned(self, v: int, ref: _ViewShape, poly: np.ndarray, ref_samples: np.ndarray, closed: bool,
                 keep_direction: bool) -> np.ndarray:
        """``poly`` resampled like ``ref_samples``, its start and direction matched to them."""
        count = len(ref_samples)
        if v == ref.view:
            return ref_samples
        if closed:
            return align_closed(ref_samples, poly, count)
        samples = resample(poly, False, count)
        if keep_direction:
            return samples
        if self.poles[v]:  # compare as seen at the reference's yaw
            roll = pole_roll(self.orientations[v][0], self.orientations[v][1], self.orientations[ref.view][1])
            forward = np.sum((samples @ roll.T - ref_samples) ** 2)
            backward = np.sum((samples[::-1] @ roll.T - ref_samples) ** 2)
            return samples if forward <= backward else samples[::-1].copy()
        return align_open(ref_samples, samples)


    def _keep_offsets(self, shapes: list[_ViewShape], anchor: np.ndarray) -> None:
        """Add each view's 2D offset of its drawn anchor from the 3D anchor's projection to that
        view's samples (Rivers et al. keep it too): the weighted sum then blends the offsets
        between views as it blends the shapes, continuously, and at a key view the part is
        exactly where it was drawn, even where the views' anchors contradict each other. It
        costs a frame nothing. Pole views' dense curves take it in their drawn frame, so it
        turns with the drawing."""
        for shape in shapes:
            offset = shape.anchor - view_rotation(*self.orientations[shape.view])[:2] @ anchor
            if not np.any(offset):
                continue
            for samples in self.samples:
                samples[shape.view] += offset
            for curve in self.pole_curves.get(shape.view, []):
                curve.dense = curve.dense + offset

    def _correct_pole_starts(self) -> None:
        """Tabulate each pole curve's start correction against the side views around it."""
        yaws = correction_yaws()[:-1]
        for v, curves in self.pole_curves.items():
            pitch, drawn_yaw = self.orientations[v]
            weights = self.weights.table(float(np.sign(pitch)) * SIDE_PITCH, yaws)  # (K, V)
            for curve in curves:
                side = weights * (self.track_holds[curve.track] & ~self.poles)
                total = side.sum(axis=1, keepdims=True)
                blends = np.einsum("kv,vnd->knd", side / np.where(total > 1e-9, total, 1.0), self.samples[curve.track])
                blends[total[:, 0] <= 1e-9] = np.nan
                curve.corrections = correction_table(curve.dense, curve.table, curve.turn, curve.alpha0, curve.target,
                                                      self.tracks[curve.track].count, pitch, drawn_yaw, blends)


def _pole_curve(track: int, poly: np.ndarray, count: int, target: float) -> PoleCurve:
    curve = resample(poly, True, POLE_OVERSAMPLING * count)
    center = centroid(poly, True)
    table, turn = angle_table(curve, center, ANGLE_TABLE_SIZE)
    rel = curve[0] - center
    return PoleCurve(track, curve, table, turn, float(np.arctan2(rel[1], rel[0])), target,
                     np.zeros(CORRECTION_STEPS + 1))


def prepare_part(part: Part, orientations: list[tuple[float, float]], view_ids: list[str],
                 weights: ViewWeights) -> PartData | None:
    """Corresponding samples of one part in the given key views (None: drawn in none of them)."""
    return _PartBuilder(orientations, view_ids, weights).build(part)
