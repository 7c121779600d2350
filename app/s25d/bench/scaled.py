"""Models of N parts for the parts-count benchmark (``s25d bench --parts``; pure model code).

A scaled model is N ellipsoids seen in three key views (front, side, top), each view's drawing
the ellipsoid's true outline there (12 cubic Bézier segments, as a hand-drawn shape has), so
that turning it blends consistent drawings and its anchors agree. The ellipsoids' radii shrink
as 1/sqrt(N) so that the sum of their areas, and so about the screen area the model covers,
is the same at every N as for 17 parts: what grows with N is the count of parts, not the
pixels. The same N and seed give the same model on every machine (numpy's PCG64).
"""
from __future__ import annotations

import colorsys
import math

import numpy as np

from s25d.model.anchors import view_rotation
from s25d.model.document import BezierPath, Document, KeyView, Part, PartView

SCALING_COUNTS = (17, 50, 100, 300, 1000, 2000)
REFERENCE_PARTS = 17  # the bunny's count: the area of 17 parts is kept at every N
HALF_SIZE = 100.0  # model units: centres lie in the cube [-HALF_SIZE, HALF_SIZE]^3
REFERENCE_RADIUS = 38.0  # model units: the mean radius at REFERENCE_PARTS parts
SEGMENTS = 12  # cubic Bézier segments per outline
KEY_VIEWS = (("front", 0.0, 0.0), ("side", 0.0, 90.0), ("top", 90.0, 0.0))
MAX_PARTS = 100_000


def _outline(center: np.ndarray, shape: np.ndarray) -> BezierPath:
    """A closed Bézier outline whose anchor and control points lie on the ellipse
    centre + L(cos, sin), L L^T = shape (control points on the curve: a smooth, slightly
    polygonal outline, like a traced one)."""
    root = np.linalg.cholesky(shape)
    angles = np.linspace(0.0, 2.0 * np.pi, 3 * SEGMENTS, endpoint=False)
    return BezierPath(center + np.stack([np.cos(angles), np.sin(angles)], axis=1) @ root.T, True)


def scaled_model(parts: int, seed: int = 0) -> Document:
    """N ellipsoid parts in three key views covering about the area of 17 (see the module)."""
    if not 1 <= parts <= MAX_PARTS:
        raise ValueError(f"parts: expected 1 to {MAX_PARTS}, got {parts}")
    rng = np.random.default_rng([seed, parts])
    views = [KeyView(name, pitch, yaw) for name, pitch, yaw in KEY_VIEWS]
    rotations = [view_rotation(view.pitch, view.yaw) for view in views]
    doc = Document(key_views=views, background=(1.0, 1.0, 1.0, 1.0))
    scale = REFERENCE_RADIUS * math.sqrt(REFERENCE_PARTS / parts)
    centres = rng.uniform(-HALF_SIZE, HALF_SIZE, (parts, 3))
    radii = scale * rng.uniform(0.6, 1.4, (parts, 3))
    hues, values = rng.uniform(0.0, 1.0, parts), rng.uniform(0.55, 0.95, parts)
    for k in range(parts):
        fill = (*colorsys.hsv_to_rgb(float(hues[k]), 0.55, float(values[k])), 1.0)
        part = Part(f"part-{k}", name=f"Ellipsoid {k + 1}")
        for view, rotation in zip(views, rotations):
            shape = (rotation @ np.diag(radii[k] ** 2) @ rotation.T)[:2, :2]
            part.views[view.id] = PartView([_outline((rotation @ centres[k])[:2], shape)], fill=fill)
        doc.parts.append(part)
    return doc
