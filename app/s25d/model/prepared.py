"""A whole document ready for interpolation: every part's tracks in one set of arrays.

Each part is preprocessed on its own (``correspondence.prepare_part``) and cached by a
fingerprint of what it reads, so after an edit only the edited parts are redone; the
concatenation here is cheap. The fingerprints hold ids of geometry arrays: commands
replace objects (so they change the ids) and record each edit (``document.note_edit``),
which is when the interpolator takes them again; editing a document any other way needs
an explicit ``Interpolator.invalidate()``.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from s25d.model.anchors import is_pole, spans_depth
from s25d.model.correspondence import PartData, Track, prepare_part
from s25d.model.document import ConstraintKind, Document, Part
from s25d.model.geometry import as_complex
from s25d.model.view_weights import ViewWeights

PROGRESS_EVERY = 25

PartCache = dict[tuple[Any, ...], tuple[PartData, list[Any]]]
"""Prepared parts by fingerprint, each with the objects whose ids the fingerprint holds: kept
alive with it, so that no new object can take one of those ids and pass for the old one."""


@dataclass
class PoleTracks:
    """A pole view's closed tracks of all parts, for re-picking start points per call."""

    dense: np.ndarray  # (sum M_i, 2) about the anchor's projection (offset kept), unrotated
    dense_start: np.ndarray  # (k,) offsets into dense
    dense_count: np.ndarray  # (k,) M_i
    tables: np.ndarray  # (k, table size + 1)
    alpha0: np.ndarray  # (k,)
    turn: np.ndarray  # (k,)
    target: np.ndarray  # (k,)
    corrections: np.ndarray  # (k, pole_alignment.CORRECTION_STEPS + 1) start shifts in samples, by yaw
    samples_per_point: np.ndarray  # (k,) dense samples per output sample
    gather: np.ndarray  # (n,) point -> curve k
    step: np.ndarray  # (n,) dense samples from the curve's start to each point
    points: np.ndarray  # (n,) rows of these points in PreparedModel.samples
    point_base: np.ndarray  # (n,) dense_start of each point's curve
    point_count: np.ndarray  # (n,) dense_count of each point's curve
    doubled: np.ndarray  # (sum 2 M_i + 1,) complex x + iy: each curve twice over, then its first sample
    doubled_base: np.ndarray  # (n,) offset of each point's curve in ``doubled``


@dataclass
class PreparedModel:
    """Everything interpolation needs that does not depend on the orientation."""

    orientations: list[tuple[float, float]]
    poles: np.ndarray  # (V,) bool
    parts: list[Part]
    part_index: np.ndarray  # (P,) index of each prepared part in doc.parts
    holds: np.ndarray  # (P, V) the part has a shape in the view
    visible: np.ndarray  # (P, V) ... and is visible there
    fills: np.ndarray  # (P, V, 4)
    materials: list[list[str | None]]  # [P][V]
    anchors: np.ndarray  # (P, 3)
    tracks: list[Track]
    track_holds: np.ndarray  # (n_tracks, V) views a track's weights run over
    point_track: np.ndarray  # (N,)
    point_part: np.ndarray  # (N,)
    samples: np.ndarray  # (V, N, 2) aligned samples about the anchor's projection, each view's offset kept (pole views: closed tracks unset)
    complex_samples: np.ndarray  # (V, N) the same as x + iy (a view of ``samples``: a turn is one multiply)
    drawn_order: np.ndarray  # (N,) permutation giving each path its drawn direction back
    pole_tracks: dict[int, PoleTracks]
    spans_depth: bool
    scale: float
    constraint_info: dict[int, tuple[ConstraintKind, bool]]  # track -> (kind, flip)


def views_signature(doc: Document) -> tuple[Any, ...]:
    return tuple((kv.id, kv.pitch, kv.yaw) for kv in doc.key_views)


def part_objects(part: Part) -> list[Any]:
    """The objects ``part_signature`` takes by identity."""
    objects: list[Any] = [part]
    for pv in part.views.values():
        objects.append(pv)
        for path in pv.paths:
            objects += (path, path.points)
        for c in pv.constraints:
            objects += (c, c.path.points)
    return objects


def part_signature(part: Part) -> tuple[Any, ...]:
    """What the preprocessing of a part reads, with geometry arrays by identity, as one flat
    tuple (counts keep it unambiguous): built every frame, so flat is twice as fast as nested."""
    items: list[Any] = [id(part), part.id, part.hidden, part.material, len(part.views)]
    for vid, pv in part.views.items():
        items += (vid, id(pv), pv.visible, pv.fill, pv.material, pv.depth, pv.anchor, len(pv.paths), len(pv.constraints))
        for path in pv.paths:
            items += (id(path), id(path.points))
        for c in pv.constraints:
            items += (id(c), id(c.path.points), c.kind, c.flip)
    return tuple(items)


def document_signature(doc: Document) -> tuple[Any, ...]:
    return views_signature(doc), tuple(part_signature(part) for part in doc.parts)


class PreparationCancelled(Exception):
    """``prepare``'s progress callback asked to stop."""


def prepare(doc: Document, cache: PartCache | None = None,
            progress: Callable[[int, int], bool] | None = None) -> PreparedModel:
    """Preprocess a document; ``cache`` (kept by the caller) saves unchanged parts' work.

    ``progress(done, total)`` is called every PROGRESS_EVERY parts; False stops with
    PreparationCancelled (the cache is then left as it was)."""
    orientations = [(float(kv.pitch), float(kv.yaw)) for kv in doc.key_views]
    view_ids = [kv.id for kv in doc.key_views]
    views_key = views_signature(doc)
    fresh: PartCache = {}
    prepared: list[tuple[int, Part, PartData]] = []
    weights: ViewWeights | None = None
    for index, part in enumerate(doc.parts):
        if part.hidden:
            continue
        key = (views_key, part_signature(part))
        kept = cache.get(key) if cache is not None else None
        data = kept[0] if kept is not None else None
        if data is None:
            if weights is None:
                weights = ViewWeights(orientations)
            data = prepare_part(part, orientations, view_ids, weights)
        if progress is not None and index % PROGRESS_EVERY == 0 and not progress(index, len(doc.parts)):
            raise PreparationCancelled()
        if data is None:
            continue
        fresh[key] = (data, kept[1] if kept is not None else part_objects(part))
        prepared.append((index, part, data))
    if progress is not None and not progress(len(doc.parts), len(doc.parts)):  # the events handled before the assembly
        raise PreparationCancelled()
    if cache is not None:
        cache.clear()
        cache.update(fresh)
    return _assemble(orientations, prepared)


def _assemble(orientations: list[tuple[float, float]], prepared: list[tuple[int, Part, PartData]]) -> PreparedModel:
    v_count = len(orientations)
    poles = np.array([is_pole(p) for p, _ in orientations], dtype=bool)
    tracks: list[Track] = []
    track_holds: list[np.ndarray] = []
    blocks: list[np.ndarray] = []
    constraint_info: dict[int, tuple[ConstraintKind, bool]] = {}
    pole_items: dict[int, list[tuple[int, Any]]] = {}
    cursor = 0
    for p, (_, _, data) in enumerate(prepared):
        first = len(tracks)
        for local, track in enumerate(data.tracks):
            tracks.append(Track(p, cursor, track.count, track.closed, track.constraint, track.flip))
            track_holds.append(data.track_holds[local])
            blocks.append(data.samples[local])
            cursor += track.count
            if local in data.constraint_info:
                constraint_info[first + local] = data.constraint_info[local]
        for v, curves in data.pole_curves.items():
            pole_items.setdefault(v, []).extend((first + curve.track, curve) for curve in curves)
    samples = np.ascontiguousarray(np.concatenate(blocks, axis=1) if blocks else np.zeros((v_count, 0, 2)), dtype=np.float64)
    point_track = np.repeat(np.arange(len(tracks)), [t.count for t in tracks]).astype(np.int64)
    point_part = np.array([t.part for t in tracks], dtype=np.int64)[point_track] if tracks else np.zeros(0, np.int64)
    anchors = np.array([data.anchor for _, _, data in prepared]).reshape(len(prepared), 3)
    extent = max(float(np.abs(anchors).max(initial=0.0)), float(np.abs(samples).max(initial=0.0)))
    return PreparedModel(
        orientations=orientations, poles=poles, parts=[part for _, part, _ in prepared],
        part_index=np.array([index for index, _, _ in prepared], dtype=np.int64),
        holds=np.array([d.hold for _, _, d in prepared], dtype=bool).reshape(len(prepared), v_count),
        visible=np.array([d.visible for _, _, d in prepared], dtype=bool).reshape(len(prepared), v_count),
        fills=np.array([d.fills for _, _, d in prepared], dtype=float).reshape(len(prepared), v_count, 4),
        materials=[d.materials for _, _, d in prepared], anchors=anchors, tracks=tracks,
        track_holds=np.array(track_holds, dtype=bool).reshape(len(tracks), v_count),
        point_track=point_track, point_part=point_part, samples=samples, complex_samples=as_complex(samples),
        drawn_order=_drawn_order(tracks),
        pole_tracks={v: _pole_tracks(items, tracks) for v, items in pole_items.items()},
        spans_depth=spans_depth(orientations), scale=1.0 + extent, constraint_info=constraint_info,
    )


def _pole_tracks(items: list[tuple[int, Any]], tracks: list[Track]) -> PoleTracks:
    counts = np.array([len(curve.dense) for _, curve in items], dtype=np.int64)
    point_counts = [tracks[t].count for t, _ in items]
    oversampling = counts / np.array(point_counts)
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
    gather = np.repeat(np.arange(len(items)), point_counts).astype(np.int64)
    dense = np.vstack([curve.dense for _, curve in items])
    doubled = [np.concatenate([curve.dense, curve.dense, curve.dense[:1]]) for _, curve in items]
    doubled_starts = np.cumsum(2 * counts + 1) - (2 * counts + 1)
    return PoleTracks(
        dense=dense,
        dense_start=starts,
        dense_count=counts,
        tables=np.array([curve.table for _, curve in items]),
        alpha0=np.array([curve.alpha0 for _, curve in items]),
        turn=np.array([curve.turn for _, curve in items]),
        target=np.array([curve.target for _, curve in items]),
        corrections=np.array([curve.corrections for _, curve in items]),
        samples_per_point=oversampling,
        gather=gather, point_base=starts[gather], point_count=counts[gather],
        step=np.concatenate([np.arange(n) * oversampling[k] for k, n in enumerate(point_counts)]),
        points=np.concatenate([np.arange(tracks[t].start, tracks[t].start + tracks[t].count) for t, _ in items]),
        doubled=as_complex(np.ascontiguousarray(np.vstack(doubled), dtype=np.float64)),
        doubled_base=doubled_starts[gather],
    )


def _drawn_order(tracks: list[Track]) -> np.ndarray:
    """Point indices that undo the winding normalisation where the reference view was reversed."""
    order = []
    for track in tracks:
        local = np.arange(track.count)
        if track.flip:
            local = np.roll(local[::-1], 1) if track.closed else local[::-1]
        order.append(track.start + local)
    return np.concatenate(order) if order else np.zeros(0, dtype=np.int64)
