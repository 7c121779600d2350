"""The 2.5D document: key views, parts drawn in them, materials and lights.

Plain dataclasses with stable string ids; geometry is numpy inside and lists in JSON.
Angles are degrees everywhere in the model and the file (pitch in [-90, 90], yaw in
[-180, 180)). Model y is up; see docs/FORMAT.md for the projection convention.

Every field that s25d does not know, read from a file, is kept in ``extras`` of the
object that held it (and ``Document.unknown_assets`` for archive entries), so that a save
writes it back unchanged.

Contour geometry: a *path* is a cubic Bézier spline given by its control points in the
usual SVG order ``[p0, c0a, c0b, p1, c1a, c1b, p2, ...]``. An open path with k segments
has 3k+1 points; a closed path with k segments has 3k points, its last segment running
from ``p(k-1)`` back to ``p0``. Coordinates are model units in the key view's screen
plane (x right, y up), relative to the view's origin, not to the anchor.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np

RGBA = tuple[float, float, float, float]
FillRule = Literal["nonzero", "evenodd"]
LineCap = Literal["butt", "round", "square"]
LineJoin = Literal["miter", "round", "bevel"]
NormalField = Literal["paper", "shape-aware"]
NORMAL_FIELDS: tuple[NormalField, ...] = ("paper", "shape-aware")
PartKind = Literal["fill", "stroke"]
ConstraintKind = Literal["crease", "ridge"]
ClipMode = Literal["inside", "outside"]
LightSpace = Literal["view", "model"]


def note_edit(doc: Document) -> None:
    """Record that ``doc`` was edited (every command does, after apply and revert): its
    ``revision`` goes up, and its interpolator checks what changed before its next frame."""
    doc.revision += 1


class DerivedCache:
    """What is derived from one document and kept with it (its interpolator: model/interpolate.py).

    A copy of the document (``copy``, ``deepcopy``, ``pickle``) gets an empty one and derives its
    own: nothing derived from a document is ever copied with it, or taken for another's."""

    __slots__ = ("values",)

    def __init__(self) -> None:
        self.values: dict[str, Any] = {}

    def __reduce__(self) -> tuple[type, tuple[()]]:
        return (DerivedCache, ())


def _points(value: Any) -> np.ndarray:
    array = np.asarray(value, dtype=np.float64)
    if array.size == 0:
        return np.zeros((0, 2), dtype=np.float64)
    return array.reshape(-1, 2)


@dataclass(eq=False)
class BezierPath:
    """One subpath: cubic Bézier control points (see the module docstring) and closedness."""

    points: np.ndarray
    closed: bool = True
    extras: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.points = _points(self.points)

    @property
    def segment_count(self) -> int:
        n = len(self.points)
        return n // 3 if self.closed else max(0, (n - 1) // 3)

    def segments(self) -> np.ndarray:
        """The (k, 4, 2) array of segment control points, closing segment included."""
        pts = self.points
        k = self.segment_count
        if k == 0:
            return np.zeros((0, 4, 2))
        idx = np.arange(k)[:, None] * 3 + np.arange(4)[None, :]
        if self.closed:
            idx = idx % len(pts)
        return pts[idx]

    def copy(self) -> BezierPath:
        return BezierPath(self.points.copy(), self.closed, dict(self.extras))

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, BezierPath)
            and self.closed == other.closed
            and self.points.shape == other.points.shape
            and bool(np.array_equal(self.points, other.points))
            and self.extras == other.extras
        )

    @staticmethod
    def smooth_through(points: Any, closed: bool = True) -> BezierPath:
        """A smooth path through ``points``: cubic segments with Catmull-Rom tangents (each
        anchor's handles along the line from its previous to its next point, a sixth of that
        line long), so neighbouring segments join with the same tangent; the ends of an open
        path take their one-sided neighbour."""
        p = _points(points)
        n = len(p)
        if n < 3:
            return BezierPath.from_polyline(p, closed)
        if closed:
            previous, following = np.roll(p, 1, axis=0), np.roll(p, -1, axis=0)
        else:
            previous = np.vstack([p[:1], p[:-1]])
            following = np.vstack([p[1:], p[-1:]])
        tangent = (following - previous) / 6.0
        if not closed:
            tangent[0] = (p[1] - p[0]) / 3.0
            tangent[-1] = (p[-1] - p[-2]) / 3.0
        starts = p if closed else p[:-1]
        out_handles = (p + tangent) if closed else (p + tangent)[:-1]
        in_handles = np.roll(p - tangent, -1, axis=0) if closed else (p - tangent)[1:]
        ctrl = np.stack([starts, out_handles, in_handles], axis=1).reshape(-1, 2)
        if not closed:
            ctrl = np.vstack([ctrl, p[-1:]])
        return BezierPath(ctrl, closed)

    @staticmethod
    def from_polyline(points: Any, closed: bool = True) -> BezierPath:
        """A path whose segments are straight lines through ``points``."""
        p = _points(points)
        q = np.roll(p, -1, axis=0) if closed else p[1:]
        starts = p if closed else p[:-1]
        a = starts + (q - starts) / 3.0
        b = starts + 2.0 * (q - starts) / 3.0
        ctrl = np.stack([starts, a, b], axis=1).reshape(-1, 2)
        if not closed:
            ctrl = np.vstack([ctrl, p[-1:]])
        return BezierPath(ctrl, closed)


@dataclass
class Stroke:
    """How an open curve or a stroke part is drawn: width in model units, cap, join, colour."""

    width: float = 2.0
    color: RGBA = (0.0, 0.0, 0.0, 1.0)
    cap: LineCap = "round"
    join: LineJoin = "round"
    extras: dict[str, Any] = field(default_factory=dict)


@dataclass
class ShadingConstraint:
    """A crease or ridge stroke drawn inside a part (an open Bézier path, part-view coordinates).

    ``flip`` chooses the side its normals point to (the user's orientation choice).
    """

    id: str
    path: BezierPath
    kind: ConstraintKind = "crease"
    flip: bool = False
    extras: dict[str, Any] = field(default_factory=dict)


@dataclass
class PartView:
    """What a part looks like in one key view."""

    paths: list[BezierPath]
    visible: bool = True
    fill: RGBA = (0.8, 0.8, 0.8, 1.0)
    material: str | None = None
    depth: float | None = None
    anchor: tuple[float, float] | None = None
    constraints: list[ShadingConstraint] = field(default_factory=list)
    extras: dict[str, Any] = field(default_factory=dict)


@dataclass
class Clip:
    """Where a part may be seen: inside another part's outline (eyes in a head) or outside it
    (a hole). The outline is the other part's, blended at the same orientation and itself
    clipped by that part's own clip (so clips nest); see docs/FORMAT.md, section 3.5."""

    part: str
    mode: ClipMode = "inside"
    extras: dict[str, Any] = field(default_factory=dict)


@dataclass
class Part:
    """One shape seen from several key views; ``views`` maps key-view id to PartView.

    The drawing order of parts is their order in ``Document.parts`` (first = back), and
    breaks depth ties. ``material`` is the default for views that do not name one;
    ``clip`` restricts where the part is seen (``Clip``). ``normal_field`` picks how its
    shading normals are propagated from the contour: the paper's eq. (1) or the
    shape-aware field that follows bent tubes (s25d.render.cpu.medial).
    """

    id: str
    name: str = ""
    views: dict[str, PartView] = field(default_factory=dict)
    kind: PartKind = "fill"
    fill_rule: FillRule = "nonzero"
    stroke: Stroke | None = None
    material: str | None = None
    locked: bool = False
    hidden: bool = False
    extras: dict[str, Any] = field(default_factory=dict)
    clip: Clip | None = None
    normal_field: NormalField = "paper"


@dataclass
class KeyView:
    """An orientation where the artist drew the model; degrees."""

    id: str
    pitch: float = 0.0
    yaw: float = 0.0
    name: str = ""
    extras: dict[str, Any] = field(default_factory=dict)


@dataclass
class Material:
    """An effect plus parameter values plus a name.

    ``params`` holds the values by parameter name; values of parameters the installed
    effect does not declare (or of an effect that is not installed) are kept as they are.
    ``fallback`` is the colour used where the effect is not available.
    """

    id: str
    effect: str
    name: str = ""
    params: dict[str, Any] = field(default_factory=dict)
    effect_version: str = ""
    fallback: RGBA = (0.8, 0.8, 0.8, 1.0)
    extras: dict[str, Any] = field(default_factory=dict)


@dataclass
class Light:
    """A directional light; ``direction`` points from the surface toward the light."""

    id: str
    direction: tuple[float, float, float] = (0.4, 0.5, 0.77)
    color: tuple[float, float, float] = (1.0, 1.0, 1.0)
    intensity: float = 1.0
    extras: dict[str, Any] = field(default_factory=dict)
    # Cast shadows and self-shadowing (render/cpu/shadows.py, render/gl/shadow_pass.py): whether
    # the light casts them, the edge's softness (0 hard, 1 soft: the penumbra widens with the
    # distance from the occluder) and how much of the light a shadow takes away (0 none, 1 all).
    cast_shadows: bool = False
    shadow_softness: float = 0.3
    shadow_strength: float = 1.0


@dataclass
class Document:
    """A whole 2.5D model.

    ``light_space``: "view" keeps the lights with the camera; "model" turns them with the
    scene. ``assets`` maps archive names ("assets/env.png") to PNG bytes.
    """

    key_views: list[KeyView] = field(default_factory=list)
    parts: list[Part] = field(default_factory=list)
    materials: dict[str, Material] = field(default_factory=dict)
    lights: list[Light] = field(default_factory=lambda: [Light("key")])
    light_space: LightSpace = "view"
    name: str = ""
    background: RGBA = (1.0, 1.0, 1.0, 0.0)
    assets: dict[str, bytes] = field(default_factory=dict)
    unknown_assets: dict[str, bytes] = field(default_factory=dict)
    extras: dict[str, Any] = field(default_factory=dict)
    revision: int = field(default=0, init=False, repr=False, compare=False)  # edits recorded (note_edit)
    derived: DerivedCache = field(default_factory=DerivedCache, init=False, repr=False, compare=False)
    _positions: dict[str, int] = field(default_factory=dict, init=False, repr=False, compare=False)

    def key_view(self, view_id: str) -> KeyView:
        for view in self.key_views:
            if view.id == view_id:
                return view
        raise KeyError(view_id)

    def part(self, part_id: str) -> Part:
        return self.parts[self.part_index(part_id)]

    def part_index(self, part_id: str) -> int:
        """The position of the part in ``parts``, looked up in a remembered index that is checked
        at each hit and rebuilt on a miss (``parts`` is edited in place by commands)."""
        index = self._positions.get(part_id)
        parts = self.parts
        if index is not None and index < len(parts) and parts[index].id == part_id:
            return index
        self._positions = {part.id: i for i, part in reversed(list(enumerate(parts)))}
        if part_id not in self._positions:
            raise KeyError(part_id)
        return self._positions[part_id]

    def material_of(self, part: Part, view_id: str | None = None) -> Material | None:
        """The material a part uses (in a given key view, else its default), or None (solid)."""
        ref = None
        if view_id is not None and view_id in part.views:
            ref = part.views[view_id].material
        ref = ref or part.material
        return self.materials.get(ref) if ref else None


def with_normal_field(doc: Document, normal_field: NormalField) -> Document:
    """A copy of ``doc`` (parts copied, geometry shared) whose every part uses ``normal_field``:
    the one-render override of ``s25d render --normal-field`` and ``s25d bench --normal-field``."""
    return replace(doc, parts=[replace(part, normal_field=normal_field) for part in doc.parts])


def with_lights(doc: Document, shadows: bool = False, light: tuple[float, float, float] | None = None) -> Document:
    """A copy of ``doc`` (lights copied, the rest shared) for one render, bake or turntable:
    ``light`` replaces its lights by one directional light toward that view-space direction
    (y up, z toward the viewer); ``shadows`` makes every light cast shadows. The options
    ``--light X,Y,Z`` and ``--shadows`` of ``s25d render``, ``bake`` and ``turntable``."""
    if light is None and not shadows:
        return doc
    lights = [Light("light", tuple(float(v) for v in light))] if light is not None else list(doc.lights)  # type: ignore[arg-type]
    if shadows:
        lights = [replace(item, cast_shadows=True) for item in lights]
    return replace(doc, lights=lights, light_space="view" if light is not None else doc.light_space)
