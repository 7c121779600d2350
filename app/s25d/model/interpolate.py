"""The model at any orientation: ``interpolate_view(doc, pitch, yaw) -> ViewAt``.

Rivers et al. 2010: the key views' weights come from a Delaunay triangulation of the
(yaw, pitch) plane (``view_weights``); each part's shape is the weighted sum of its
corresponding samples in the key views that hold it (``correspondence``), placed at its 3D
anchor rotated to the orientation (``anchors``). Each view's samples hold its drawing's
offset from the 3D anchor's projection, so the sum blends the offsets too: at a key view
every part is exactly where and as it was drawn, whether or not the views' anchors agree.

Appear and disappear: a part's *presence* is the total weight of the key views where it
is drawn and visible. It is drawn fully at presence >= ``APPEAR_THRESHOLD + FADE``,
not at all below ``APPEAR_THRESHOLD - FADE``, and fades linearly (``ShapeAt.opacity``)
in between. Its shape blends only the views that hold it, so it never collapses.

Guesses (the editor's view, ``guesses=True``): a part whose drawings do not carry all the
weight here (at a key view where it is not drawn, or turning toward one) is shown whole as
its *guess*, flagged ``ShapeAt.guess``: the blend of the weighing views that hold it, as a
render shapes it; where none of them holds it (at a key view it is not drawn in), the blend
of its own drawn views by a triangulation of those alone, as if the views without it did
not exist (what Rivers et al.'s tool shows at a new key view). Its opacity follows only the
visibility of the views that hold it. Renders and exports never ask for guesses: there the
fade rules above apply.

Depth order: parts are sorted by depth, back to front; depths closer than a tolerance
(``DEPTH_TOLERANCE`` times the model's size) tie, and ties keep the drawing order, so
an orbit never flickers between equal depths. The depth is z' of the rotated 3D anchor
when the key views pin down all three axes. When they do not (only front and/or back
views), the z axis is unknown and a rotated anchor's z' would only reflect its x: then
the depth is z' in the key views' blended rotation, so such a drawing behaves as a
stack of layers in its drawing order (or as its depth hints say) at every orientation.
"""
from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from s25d.model.anchors import pole_roll_angle, view_rotation
from s25d.model.document import ConstraintKind, DerivedCache, Document
from s25d.model.pole_alignment import lookup, start_fractions
from s25d.model.prepared import PartCache, PoleTracks, PreparedModel, document_signature, prepare, views_signature
from s25d.model.view import ConstraintAt, ShapeAt, ViewAt
from s25d.model.view_weights import ViewWeights, wrap_yaw

APPEAR_THRESHOLD = 0.5
FADE = 0.1
DEPTH_TOLERANCE = 1e-7
GUESS_TOLERANCE = 1e-9


class Interpolator:
    """Interpolates one document; caches its preprocessing until the document changes.

    ``view_at`` notices edits made through commands (each records itself, and they replace
    objects) by a fingerprint and redoes only the parts that changed; after changing a
    document any other way (an array in place, a field set by hand) call ``invalidate()``
    (or ``interpolate.invalidate(doc)``). Adding, removing or replacing parts and changing
    key views are noticed without.
    """

    def __init__(self, doc: Document, weak: bool = False) -> None:
        self._doc: Document | weakref.ref[Document] = weakref.ref(doc) if weak else doc
        self._signature: tuple[Any, ...] | None = None
        self._shallow: tuple[Any, ...] | None = None
        self._model: PreparedModel | None = None
        self._weights: ViewWeights | None = None
        self._parts: PartCache = {}
        self._per_model: _ModelTables | None = None  # see _model_tables
        self._own_model: PreparedModel | None = None
        self._own: dict[tuple[int, ...], ViewWeights] = {}  # see _own_weights

    @property
    def doc(self) -> Document:
        doc = self._doc() if isinstance(self._doc, weakref.ref) else self._doc
        if doc is None:
            raise ReferenceError("the document of this Interpolator no longer exists")
        return doc

    def holds(self, doc: Document) -> bool:
        """Whether this interpolates ``doc`` itself (not a copy of it)."""
        mine = self._doc() if isinstance(self._doc, weakref.ref) else self._doc
        return mine is doc

    def invalidate(self) -> None:
        """Forget all preprocessing (after editing geometry arrays in place)."""
        self._signature = None
        self._shallow = None
        self._model = None
        self._parts.clear()

    def prepare(self, progress: Callable[[int, int], bool] | None = None) -> PreparedModel:
        """Preprocess the document now, reporting ``progress(done, total)`` (see ``prepared.prepare``);
        what the next frames read. Raises PreparationCancelled when progress says stop."""
        doc = self.doc
        signature = document_signature(doc)
        if self._model is None or signature != self._signature:
            self._model = prepare(doc, self._parts, progress)
            if self._weights is None or self._signature is None or signature[0] != self._signature[0]:
                self._weights = ViewWeights(self._model.orientations)
            self._signature = signature
        self._shallow = (doc.revision, id(doc.parts), tuple(map(id, doc.parts)), views_signature(doc))
        return self._model

    @property
    def model(self) -> PreparedModel:
        """The preprocessed document, rebuilt (changed parts only) when it has changed.

        The full fingerprint (every part, view, path and array by identity: ~600 calls on the
        bunny, a fifth of a frame's interpolation) is taken only after an edit was recorded
        (``Document.revision``: every command counts its own) or when the key views or
        the list of parts differ; in between, that shallow check is all a frame pays."""
        doc = self.doc
        shallow = (doc.revision, id(doc.parts), tuple(map(id, doc.parts)), views_signature(doc))
        if self._model is not None and shallow == self._shallow:
            return self._model
        return self.prepare()

    def weights(self, pitch: float, yaw: float) -> np.ndarray:
        """The key views' barycentric weights at (pitch, yaw), in doc.key_views order."""
        _ = self.model  # builds the weights when the document changed
        assert self._weights is not None
        return self._weights(pitch, yaw)

    def view_at(self, pitch: float, yaw: float, guesses: bool = False) -> ViewAt:
        """Every visible part at (pitch, yaw), back to front; ValueError for a non-finite angle.

        ``guesses``: show every part, those not wholly drawn here as their guesses (see the
        module docstring); the editor's view."""
        if not (math.isfinite(pitch) and math.isfinite(yaw)):
            raise ValueError(f"orientation ({pitch}, {yaw}): pitch and yaw must be finite degrees")
        model = self.model
        pitch = min(max(float(pitch), -90.0), 90.0)
        yaw = wrap_yaw(float(yaw))
        result = ViewAt(pitch, yaw)
        if not model.parts:
            return result
        assert self._weights is not None  # built by self.model, checked once per call: no second signature
        weights = self._weights(pitch, yaw)
        part_weights = model.holds * weights
        part_total = part_weights.sum(axis=1)
        track_weights = model.track_holds * weights
        if guesses:
            guess = part_total < 1.0 - GUESS_TOLERANCE
            part_weights, track_weights = self._guess_weights(model, part_weights, part_total, track_weights, pitch, yaw)
            part_total = part_weights.sum(axis=1)
            presence = (model.visible * part_weights).sum(axis=1) / np.where(part_total > 0, part_total, 1.0)
        else:
            guess = np.zeros(len(model.parts), dtype=bool)
            presence = (model.visible * weights).sum(axis=1)
        opacity = np.minimum(np.maximum((presence - (APPEAR_THRESHOLD - FADE)) / (2.0 * FADE), 0.0), 1.0)
        track_total = track_weights.sum(axis=1)
        track_weights = track_weights / np.where(track_total > 0, track_total, 1.0)[:, None]
        points = self._blend(model, track_weights, np.flatnonzero(track_weights.any(axis=0)).tolist(), yaw)
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = view_rotation(pitch, yaw).tolist()
        tables = self._model_tables(model)
        track_parts, (ax, ay, az) = tables.track_parts, tables.anchors
        # The rotated anchors, column by column in plain float coefficients: a (P, 3) @ (3, 3)
        # product goes through BLAS, whose code is cold at the start of every frame.
        points += (ax * complex(r00, r10) + ay * complex(r01, r11) + az * complex(r02, r12))[model.point_part]
        if not tables.drawn_in_order:
            points = points[model.drawn_order]
        points = points.view(np.float64).reshape(-1, 2)
        if model.spans_depth:
            depth = ax * r20 + ay * r21 + az * r22
        else:
            b20, b21, b22 = self._blended_rotation(model, weights, yaw)[2].tolist()
            depth = ax * b20 + ay * b21 + az * b22
        key = np.round(depth / (DEPTH_TOLERANCE * model.scale))
        order = np.lexsort((model.part_index, key))
        normalised = part_weights / np.where(part_total > 0, part_total, 1.0)[:, None]
        fills = (normalised[:, :, None] * model.fills).sum(axis=1).tolist()  # all parts at once
        strongest = np.argmax(normalised, axis=1).tolist()
        track_share = (track_total / np.where(part_total > 0, part_total, 1.0)[track_parts]).tolist()
        guessed, held, depths, opacities = guess.tolist(), (part_total > 0).tolist(), depth.tolist(), opacity.tolist()
        shapes, materials, parts = result.shapes, model.materials, model.parts
        for p in order.tolist():
            if opacities[p] <= 0.0:
                continue
            static, part = tables.parts[p], parts[p]  # the part's own fields read live: a command may set them
            # in place without changing what the interpolation prepared
            constraints = [] if not static.constraints or not held[p] else [
                ConstraintAt(points[start:end], kind, flip)
                for t, start, end, kind, flip in static.constraints if track_share[t] >= APPEAR_THRESHOLD
            ]
            shapes.append(ShapeAt(
                part.id, [points[start:end] for start, end in static.paths], list(static.closed), part.kind,
                part.fill_rule, tuple(fills[p]), part.stroke, materials[p][strongest[p]],
                depths[p], opacities[p], constraints, guessed[p], part.clip, part.normal_field,
            ))
        return result

    def drawing_at(self, part_id: str, view_index: int, pitch: float, yaw: float) -> list[tuple[np.ndarray, bool]]:
        """A part's drawing in one key view alone, placed at the part's anchor turned to (pitch,
        yaw) (a top or bottom drawing also turned by the yaw), as (polyline, closed) pairs: the
        editor's onion skin. [] where the part is not drawn in that view."""
        model = self.model
        p = next((i for i, part in enumerate(model.parts) if part.id == part_id), None)
        if p is None or not model.holds[p, view_index]:
            return []
        tables = self._model_tables(model)
        ax, ay, az = tables.anchors
        tracks = [t for t in tables.by_part[p] if model.tracks[t].constraint is None]
        track_weights = np.zeros((len(model.tracks), len(model.orientations)))
        track_weights[tracks, view_index] = 1.0
        points = self._blend(model, track_weights, [view_index], wrap_yaw(float(yaw)))
        rotation = view_rotation(min(max(float(pitch), -90.0), 90.0), wrap_yaw(float(yaw)))
        points += complex(*(rotation[:2] @ np.array([ax[p], ay[p], az[p]])))
        points = points[model.drawn_order].view(np.float64).reshape(-1, 2)
        return [(points[model.tracks[t].start:model.tracks[t].start + model.tracks[t].count], model.tracks[t].closed)
                for t in tracks]

    def _guess_weights(self, model: PreparedModel, part_weights: np.ndarray, part_total: np.ndarray,
                       track_weights: np.ndarray, pitch: float, yaw: float) -> tuple[np.ndarray, np.ndarray]:
        """The weights with every part that no weighing view holds given its own views' weights."""
        empty = np.flatnonzero(part_total <= 0.0).tolist()
        if not empty:
            return part_weights, track_weights
        part_weights, track_weights = part_weights.copy(), track_weights.copy()
        track_parts = self._model_tables(model).track_parts
        for p in empty:
            held = tuple(np.flatnonzero(model.holds[p]).tolist())
            own = self._own_weights(model, held)
            part_weights[p] = 0.0
            part_weights[p, list(held)] = own(pitch, yaw)
            rows = track_parts == p
            track_weights[rows] = model.track_holds[rows] * part_weights[p]
        return part_weights, track_weights

    def _own_weights(self, model: PreparedModel, held: tuple[int, ...]) -> ViewWeights:
        """The view weights of a triangulation of the key views ``held`` alone (kept per model)."""
        if self._own_model is not model:
            self._own_model, self._own = model, {}
        own = self._own.get(held)
        if own is None:
            own = self._own[held] = ViewWeights([model.orientations[v] for v in held])
        return own

    def _blend(self, model: PreparedModel, track_weights: np.ndarray, views: list[int], yaw: float) -> np.ndarray:
        """The weighted sum of the key views' samples, as complex x + iy (a turn is one multiply)."""
        points: np.ndarray | None = None
        for v in views:
            column = track_weights[:, v]
            weight = float(column[0]) if len(column) and column.min() == column.max() else None
            # One weight for every track (every part held by the view, the usual case): a scalar,
            # not a weight per point gathered from the tracks.
            per_point = weight if weight is not None else column[model.point_track]
            samples = self._pole_samples(model, v, yaw) if model.poles[v] else model.complex_samples[v]
            if points is None:
                points = per_point * samples
            else:
                points += per_point * samples
        return points if points is not None else np.zeros(len(model.point_track), dtype=np.complex128)

    @staticmethod
    def _pole_samples(model: PreparedModel, v: int, yaw: float) -> np.ndarray:
        """A top or bottom view's samples turned to ``yaw``, start points re-picked (complex x + iy)."""
        pitch, drawn_yaw = model.orientations[v]
        angle = pole_roll_angle(pitch, drawn_yaw, yaw)
        turn = complex(math.cos(angle), math.sin(angle))  # pole_roll's [[c, -s], [s, c]] as c + is
        samples = model.complex_samples[v] * turn
        pole: PoleTracks | None = model.pole_tracks.get(v)
        if pole is not None:
            phi = np.full(len(pole.turn), angle)
            fraction = start_fractions(pole.tables, pole.turn, pole.alpha0, pole.target, phi)
            start = fraction * pole.dense_count + lookup(pole.corrections, yaw) * pole.samples_per_point
            # Each curve is stored twice over (plus its first sample again), so a start taken
            # modulo its length plus a step below its length never needs a second modulo.
            position = (start % pole.dense_count)[pole.gather] + pole.step
            index = position.astype(np.int64)  # position >= 0: truncation is floor
            t = position - index
            index += pole.doubled_base
            first = pole.doubled[index]
            samples[pole.points] = (first + (pole.doubled[index + 1] - first) * t) * turn
        return samples

    @staticmethod
    def _blended_rotation(model: PreparedModel, weights: np.ndarray, yaw: float) -> np.ndarray:
        blended = np.zeros((3, 3))
        for v in np.flatnonzero(weights > 0):
            pitch, drawn_yaw = model.orientations[v]
            blended += weights[v] * view_rotation(pitch, yaw if model.poles[v] else drawn_yaw)
        return blended

    def _model_tables(self, model: PreparedModel) -> _ModelTables:
        """What a frame reads of the prepared model in another arrangement, made once per model."""
        kept = self._per_model
        if kept is None or kept.model is not model:
            kept = self._per_model = _ModelTables.of(model)
        return kept


@dataclass(frozen=True)
class _PartTable:
    """Where a part's tracks' points lie in the prepared model (what its tracks fix)."""

    paths: tuple[tuple[int, int], ...]  # (start, end) of each drawn path's points
    closed: tuple[bool, ...]
    constraints: tuple[tuple[int, int, int, ConstraintKind, bool], ...]  # (track, start, end, kind, flip)


@dataclass(frozen=True)
class _ModelTables:
    """A prepared model rearranged for a frame: each part's tracks, each track's part, the
    anchors' x, y and z columns (contiguous), whether the points are already in drawn order,
    and each part's track spans (so a frame's Python step per part only slices and builds)."""

    model: PreparedModel
    by_part: list[list[int]]
    track_parts: np.ndarray
    anchors: tuple[np.ndarray, np.ndarray, np.ndarray]
    drawn_in_order: bool
    parts: list[_PartTable]

    @staticmethod
    def of(model: PreparedModel) -> _ModelTables:
        by_part: list[list[int]] = [[] for _ in model.parts]
        for t, track in enumerate(model.tracks):
            by_part[track.part].append(t)
        ax, ay, az = (np.ascontiguousarray(model.anchors[:, axis], dtype=np.float64) for axis in range(3))
        order = model.drawn_order
        parts = []
        for tracks in by_part:
            drawn = [model.tracks[t] for t in tracks if model.tracks[t].constraint is None]
            constraints = tuple((t, model.tracks[t].start, model.tracks[t].start + model.tracks[t].count,
                                 *model.constraint_info[t]) for t in tracks if model.tracks[t].constraint is not None)
            parts.append(_PartTable(tuple((t.start, t.start + t.count) for t in drawn), tuple(t.closed for t in drawn),
                                    constraints))
        return _ModelTables(model, by_part, np.array([t.part for t in model.tracks], dtype=np.int64), (ax, ay, az),
                            bool(np.array_equal(order, np.arange(len(order)))), parts)


def interpolator_for(doc: Document) -> Interpolator:
    """The Interpolator of ``doc``, kept with it (``Document.derived``) for as long as it lives."""
    kept = doc.derived.values.get("interpolator")
    if isinstance(kept, Interpolator) and kept.holds(doc):
        return kept
    interpolator = Interpolator(doc, weak=True)  # weak: the document holds its interpolator
    if kept is not None:  # a shallow copy's, shared with the document it was copied from: its own now
        doc.derived = DerivedCache()
    doc.derived.values["interpolator"] = interpolator
    return interpolator


def invalidate(doc: Document) -> None:
    """Drop the kept preprocessing of ``doc`` (after editing its geometry in place)."""
    kept = doc.derived.values.get("interpolator")
    if isinstance(kept, Interpolator):
        kept.invalidate()


def interpolate_view(doc: Document, pitch: float, yaw: float, guesses: bool = False) -> ViewAt:
    """Every visible part of ``doc`` at (pitch, yaw) degrees, back to front (``guesses``: see
    ``Interpolator.view_at``)."""
    return interpolator_for(doc).view_at(pitch, yaw, guesses)
