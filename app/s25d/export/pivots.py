"""The pivot of a baked sheet in whole pixels: the model's origin, its ground point, or its centre.

Every cell is rendered with one camera whose origin falls on a pixel corner
(``frames.snap_to_pixel``), so the three points are the same whole-pixel point of every cell
and an engine places the sprite without resampling it. Points are pixel corners counted from
the cell's top-left, y down.

* ``origin``: where the model's origin is.
* ``ground``: straight below the origin, at the bottom edge of the lowest row that any cell
  covers (at least half covered): where the model stands on the floor, in every direction.
* ``centre``: the centre of the box around everything any cell covers, rounded.
"""
from __future__ import annotations

import numpy as np

#: A pixel at least this opaque (of 255) counts as covered for the ground point and the centre.
COVERED_ALPHA = 128


def covered_rows_and_columns(coverage: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the rows and the columns of ``coverage`` (H, W bool) holding a covered pixel."""
    return np.flatnonzero(coverage.any(axis=1)), np.flatnonzero(coverage.any(axis=0))


def pivot_points(origin: tuple[float, float], coverage: np.ndarray | None) -> dict[str, tuple[int, int]]:
    """The origin, ground and centre points of a cell, whole pixels; ``coverage`` is the union
    of every cell's covered pixels (None or empty: ground and centre fall back to the origin)."""
    ox, oy = int(round(origin[0])), int(round(origin[1]))
    points = {"origin": (ox, oy), "ground": (ox, oy), "centre": (ox, oy)}
    if coverage is None or not coverage.any():
        return points
    rows, columns = covered_rows_and_columns(coverage)
    points["ground"] = (ox, int(rows[-1]) + 1)
    points["centre"] = (int(round((columns[0] + columns[-1] + 1) / 2)), int(round((rows[0] + rows[-1] + 1) / 2)))
    return points

