"""The model at any orientation: ``interpolate_view(doc, pitch, yaw) -> ViewAt``.

Rivers et al. 2010: the key views' weights come from a Delaunay triangulation of the
(yaw, pitch) plane (``view_weights``); each part's anchor-relative shape is the weighted
sum of its corresponding samples in the key views that hold it (``correspondence``),
placed at its 3D anchor rotated to the orientation (``anchors``).

Appear and disappear: a part's *presence* is the total weight of the key views where it
is drawn and visible. It is drawn fully at presence >= ``APPEAR_THRESHOLD + FADE``,
not at all below ``APPEAR_THRESHOLD - FADE``, and fades linearly (``ShapeAt.opacity``)
in between. Its shape blends only the views that hold it, so it never collapses.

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
from typing import Any

import numpy as np

from s25d.model.anchors import pole_roll_angle, view_rotation
from s25d.model.document import Document, edit_count
from s25d.model.pole_alignment import lookup, start_fractions
from s25d.model.prepared import PartCache, PoleTracks, PreparedModel, document_signature, prepare, views_signature
from s25d.model.view import ConstraintAt, ShapeAt, ViewAt
from s25d.model.view_weights import ViewWeights, wrap_yaw

APPEAR_THRESHOLD = 0.5
FADE = 0.1
DEPTH_TOLERANCE = 1e-7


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
        self._per_model: tuple[PreparedModel, list[list[int]], np.ndarray, tuple[np.ndarray, ...]] | None = None  # see _model_tables

    @property
    def doc(self) -> Document:
        doc = self._doc() if isinstance(self._doc, weakref.ref) else self._doc
        if doc is None:
            raise ReferenceError("the document of this Interpolator no longer exists")
        return doc

    def invalidate(self) -> None:
        """Forget all preprocessing (after editing geometry arrays in place)."""
        self._signature = None
        self._shallow = None
        self._model = None
        self._parts.clear()

    @property
    def model(self) -> PreparedModel:
        """The preprocessed document, rebuilt (changed parts only) when it has changed.

        The full fingerprint (every part, view, path and array by identity: ~600 calls on the
        bunny, a fifth of a frame's interpolation) is taken only after an edit was recorded
        (``model.document.note_edit``: every command records its own) or when the key views or
        the list of parts differ; in between, that shallow check is all a frame pays."""
        doc = self.doc
        shallow = (edit_count(), id(doc.parts), tuple(map(id, doc.parts)), views_signature(doc))
        if self._model is not None and shallow == self._shallow:
            return self._model
        signature = document_signature(doc)
        if self._model is None or signature != self._signature:
            self._model = prepare(doc, self._parts)
            if self._weights is None or self._signature is None or signature[0] != self._signature[0]:
                self._weights = ViewWeights(self._model.orientations)
            self._signature = signature
        self._shallow = shallow
        return self._model

    def weights(self, pitch: float, yaw: float) -> np.ndarray:
        """The key views' barycentric weights at (pitch, yaw), in doc.key_views order."""
        _ = self.model  # builds the weights when the document changed
        assert self._weights is not None
        return self._weights(pitch, yaw)

    def view_at(self, pitch: float, yaw: float) -> ViewAt:
        """Every visible part at (pitch, yaw), back to front; ValueError for a non-finite angle."""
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
        presence = (model.visible * weights).sum(axis=1)
        opacity = np.minimum(np.maximum((presence - (APPEAR_THRESHOLD - FADE)) / (2.0 * FADE), 0.0), 1.0)
        track_weights = model.track_holds * weights
        track_total = track_weights.sum(axis=1)
        track_weights = track_weights / np.where(track_total > 0, track_total, 1.0)[:, None]
        points = self._blend(model, track_weights, weights, yaw)  # complex x + iy
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = view_rotation(pitch, yaw).tolist()
        by_part, track_parts, (ax, ay, az) = self._model_tables(model)
        # The rotated anchors, column by column in plain float coefficients: a (P, 3) @ (3, 3)
        # product goes through BLAS, whose code is cold at the start of every frame.
        points += (ax * complex(r00, r10) + ay * complex(r01, r11) + az * complex(r02, r12))[model.point_part]
        points = points[model.drawn_order].view(np.float64).reshape(-1, 2)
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
        for p in order.tolist():
            if opacity[p] <= 0.0:
                continue
            result.shapes.append(self._shape(model, p, by_part[p], points, fills[p], model.materials[p][strongest[p]],
                                             track_share, part_total[p] > 0, float(depth[p]), float(opacity[p])))
        return result

    def _blend(self, model: PreparedModel, track_weights: np.ndarray, weights: np.ndarray, yaw: float) -> np.ndarray:
        """The weighted sum of the key views' samples, as complex x + iy (a turn is one multiply)."""
        points = np.zeros(len(model.point_track), dtype=np.complex128)
        for v in np.flatnonzero(weights > 0).tolist():
            per_point = track_weights[:, v][model.point_track]
            if model.poles[v]:
                points += per_point * self._pole_samples(model, v, yaw)
            else:
                points += per_point * model.complex_samples[v]
        return points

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

    def _model_tables(self, model: PreparedModel) -> tuple[list[list[int]], np.ndarray, tuple[np.ndarray, ...]]:
        """What a frame reads of the prepared model in another arrangement, made once per model:
        each part's tracks, each track's part and the anchors' x, y and z columns (contiguous)."""
        kept = self._per_model
        if kept is None or kept[0] is not model:
            by_part: list[list[int]] = [[] for _ in model.parts]
            for t, track in enumerate(model.tracks):
                by_part[track.part].append(t)
            columns = tuple(np.ascontiguousarray(model.anchors[:, axis], dtype=np.float64) for axis in range(3))
            kept = self._per_model = (model, by_part, np.array([t.part for t in model.tracks], dtype=np.int64), columns)
        return kept[1], kept[2], kept[3]

    @staticmethod
    def _shape(model: PreparedModel, p: int, tracks: list[int], points: np.ndarray, fill: list[float],
               material: str | None, track_share: list[float], held: bool, depth: float, opacity: float) -> ShapeAt:
        part = model.parts[p]
        paths, closed, constraints = [], [], []
        for t in tracks:
            track = model.tracks[t]
            polyline = points[track.start:track.start + track.count]
            if track.constraint is None:
                paths.append(polyline)
                closed.append(track.closed)
            elif held and track_share[t] >= APPEAR_THRESHOLD:
                kind, flip = model.constraint_info[t]
                constraints.append(ConstraintAt(polyline, kind, flip))  # type: ignore[arg-type]
        return ShapeAt(
            part_id=part.id, paths=paths, closed=closed, kind=part.kind, fill_rule=part.fill_rule,
            fill=tuple(fill), stroke=part.stroke, material=material,  # type: ignore[arg-type]
            depth=depth, opacity=opacity, constraints=constraints,
        )


_CACHE: dict[int, tuple[weakref.ref[Document], Interpolator]] = {}


def interpolator_for(doc: Document) -> Interpolator:
    """The cached Interpolator of ``doc`` (one per live document)."""
    entry = _CACHE.get(id(doc))
    if entry is not None and entry[0]() is doc:
        return entry[1]
    interpolator = Interpolator(doc, weak=True)
    key = id(doc)
    _CACHE[key] = (weakref.ref(doc, lambda _ref, key=key: _CACHE.pop(key, None)), interpolator)
    return interpolator


def invalidate(doc: Document) -> None:
    """Drop the cached preprocessing of ``doc`` (after editing its geometry in place)."""
    entry = _CACHE.get(id(doc))
    if entry is not None:
        entry[1].invalidate()


def interpolate_view(doc: Document, pitch: float, yaw: float) -> ViewAt:
    """Every visible part of ``doc`` at (pitch, yaw) degrees, back to front."""
    return interpolator_for(doc).view_at(pitch, yaw)
