"""Per-pixel depth for the depth sheet: each part's relief, integrated from its normal field.

A part is drawn flat at its depth ``z'`` (the view depth of its anchor), but its normal field
says how it bulges toward the viewer. ``relief_depth`` integrates that field per part: the
height h whose gradient best matches the normals' slopes (least squares over the part's
visible pixels, ``dh/dx = -nx/nz`` and ``dh/dy = -ny/nz`` with y up), held near 0 along the
part's own silhouette (where it borders nothing, or a part behind it). A silhouette pixel's
centre lies half a pixel inside the contour, where a round profile (the normal turning
edge-on at the contour, as 2.5D normal fields do) has already risen by about its slope
times one pixel (at most ``MAX_SILHOUETTE_RISE``): it is held at that height. The depth of a pixel is then ``z' + h``: the
contour at the part's depth, the middle nearer by the relief.

``encode_depth`` writes it as 16-bit (or 8-bit) gray, near white.
"""
from __future__ import annotations

import numpy as np
from scipy import sparse
from scipy.sparse.linalg import spsolve

#: Slopes are clamped where the normal turns almost edge-on (nz below this), at silhouettes.
MIN_FACING = 0.1
#: The most a silhouette pixel is raised, in pixels: where the normal is nearly edge-on the
#: slope says little about how far inside the contour the pixel's centre lies.
MAX_SILHOUETTE_RISE = 5.0
#: Weight of the silhouette pixels' heights against the slope equations.
SILHOUETTE_WEIGHT = 4.0
#: A faint pull of every pixel toward h = 0, so a part with no visible silhouette stays solvable.
REGULARISATION = 1e-9


def slopes(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Height change per pixel step right and per step down, from unit view-space normals (H, W, 3)."""
    nz = np.maximum(normals[..., 2], MIN_FACING)
    return -normals[..., 0] / nz, normals[..., 1] / nz


def _neighbour_pairs(labels: np.ndarray, axis: int) -> tuple[np.ndarray, np.ndarray]:
    """Flat indices (i, j) of neighbouring pixels one step right (axis 1) or down (axis 0) in one part."""
    index = np.arange(labels.size).reshape(labels.shape)
    if axis == 1:
        a, b, la, lb = index[:, :-1], index[:, 1:], labels[:, :-1], labels[:, 1:]
    else:
        a, b, la, lb = index[:-1, :], index[1:, :], labels[:-1, :], labels[1:, :]
    same = (la == lb) & (la > 0)
    return a[same], b[same]


def silhouette_pixels(labels: np.ndarray, depth_of_label: np.ndarray) -> np.ndarray:
    """Pixels of a part next to a pixel of no part or of a part behind it (H, W) bool."""
    padded = np.pad(labels, 1)
    own = depth_of_label[labels]
    edge = np.zeros(labels.shape, bool)
    h, w = labels.shape
    for dy, dx in ((0, 1), (0, -1), (1, 0), (-1, 0)):
        other = padded[1 + dy : 1 + dy + h, 1 + dx : 1 + dx + w]
        edge |= (other == 0) | ((other != labels) & (depth_of_label[other] < own))
    return edge & (labels > 0)


def relief(labels: np.ndarray, normals: np.ndarray, depth_of_label: np.ndarray) -> np.ndarray:
    """Height in pixels (H, W) of every part's visible pixels above its silhouette (0 elsewhere).

    ``labels`` (H, W) int: the front-most part at each pixel (0: none); ``normals`` (H, W, 3):
    unit view-space normals; ``depth_of_label``: each label's depth, to tell which neighbour
    lies behind."""
    covered = labels > 0
    if not covered.any():
        return np.zeros(labels.shape)
    gx, gy = slopes(normals)
    rows, cols, values = [], [], []
    rhs = []
    equation = 0
    for axis, g in ((1, gx), (0, gy)):
        i, j = _neighbour_pairs(labels, axis)
        target = 0.5 * (g.ravel()[i] + g.ravel()[j])
        count = len(i)
        eq = np.arange(equation, equation + count)
        rows += [eq, eq]
        cols += [j, i]
        values += [np.ones(count), -np.ones(count)]
        rhs.append(target)
        equation += count
    edge = np.flatnonzero(silhouette_pixels(labels, depth_of_label))
    eq = np.arange(equation, equation + len(edge))
    rows.append(eq)
    cols.append(edge)
    values.append(np.full(len(edge), SILHOUETTE_WEIGHT))
    rise = np.minimum(np.hypot(gx.ravel()[edge], gy.ravel()[edge]), MAX_SILHOUETTE_RISE)
    rhs.append(SILHOUETTE_WEIGHT * rise)
    equation += len(edge)
    a = sparse.csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))), shape=(equation, labels.size))
    inside = np.flatnonzero(covered)
    a = a[:, inside]
    normal = (a.T @ a + REGULARISATION * sparse.identity(len(inside))).tocsc()
    solution = spsolve(normal, a.T @ np.concatenate(rhs))
    height = np.zeros(labels.size)
    height[inside] = np.maximum(solution, 0.0)
    return height.reshape(labels.shape)


def relief_depth(labels: np.ndarray, part_depths: np.ndarray, normals: np.ndarray, pixels_per_unit: float) -> np.ndarray:
    """Per-pixel depth (H, W) float32 in model units, larger nearer, NaN where no part is drawn.

    ``part_depths[k]`` is label k's depth (index 0 unused)."""
    depth_of_label = np.asarray(part_depths, np.float64).copy()
    depth_of_label[0] = -np.inf
    height = relief(labels, normals, depth_of_label) / max(pixels_per_unit, 1e-12)
    out = np.where(labels > 0, depth_of_label[labels] + height, np.nan)
    return out.astype(np.float32)


def encode_depth(depth: np.ndarray, bits: int = 16) -> tuple[np.ndarray, tuple[float, float] | None]:
    """Float depth (NaN where empty, larger is nearer) as gray: 0 empty, 1 far .. 2^bits - 1 near
    (uint16 for 16 bits, uint8 for 8), and the (far, near) range in model units."""
    top = (1 << bits) - 1
    dtype = np.uint16 if bits == 16 else np.uint8
    finite = np.isfinite(depth)
    if not finite.any():
        return np.zeros(depth.shape, dtype), None
    far, near = float(depth[finite].min()), float(depth[finite].max())
    span = near - far if near > far else 1.0
    scaled = np.where(finite, 1.0 + (np.nan_to_num(depth, nan=far) - far) / span * (top - 1), 0.0)
    return np.rint(scaled).astype(dtype), (far, near)
