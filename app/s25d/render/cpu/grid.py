"""The dynamic grid's CPU side: patches per part and the per-frame sample buffer layout.

Each shaded part's bounding rectangle (pixels) is covered by patches no larger than
``max_level * cell_px`` on a side; the TCS then picks each patch's levels from its size on
screen, one per direction (the paper takes the longest side for both: per direction keeps
the cells square, which halves the grid of an ear-shaped part or more). Draws are split so that no tessellated draw emits more than MAX_TES_VERTICES
evaluation-shader vertices: llvmpipe uses 16-bit indices inside a draw and renders garbage
beyond 65,536.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from s25d.render.cpu.contour import ContourSamples
from s25d.render.cpu.host_block import GridSettings

MAX_TES_VERTICES = 65536
RECORD_TEXELS = 4  # per part: ranges, rectangle, (opacity, depth, half extent, cell), (fill rule, triangle base, radii, field)
PATCH_DTYPE = np.dtype([("rect", np.float32, 4), ("part", np.int32), ("levels", np.float32, 2)])
"""One grid patch: its rectangle (pixels), shaded part, and tessellation levels (x, y), which the
CPU sets (``patch_level``) and the control shader uses as they are: the triangles and evaluation
vertices counted here are exactly those drawn (the budget of MAX_TES_VERTICES, and a geometry
pass's triangle numbering, rely on it)."""


def part_cell(rect: tuple[float, float, float, float], grid: GridSettings) -> float:
    """A part's grid cell size in pixels: ``cell_px``, or smaller so that the part's longest
    side gets at least ``min_level`` cells (small parts keep their accuracy)."""
    longest = max(rect[2] - rect[0], rect[3] - rect[1], 1e-6)
    return float(np.float32(min(grid.cell_px, longest / grid.min_level)))


def patch_level(width: float, height: float, cell: float, grid: GridSettings) -> tuple[int, int]:
    """The (x, y) tessellation levels of a patch of this size (the patch buffer hands them to
    grid.tesc): each side's length over the part's cell size, clamped to [1, max level]."""
    levels = np.ceil(np.array([width, height], np.float32) / np.float32(cell))
    x, y = np.clip(levels, 1, grid.max_level)
    return int(x), int(y)


def tes_vertices(levels: tuple[int, int]) -> int:
    """Evaluation-shader invocations of one quad patch at (x, y) levels (equal spacing)."""
    return (levels[0] + 1) * (levels[1] + 1)


def split_rect(rect: tuple[float, float, float, float], cell: float, grid: GridSettings) -> np.ndarray:
    """(K, 4) patch rectangles tiling ``rect``, each at most max_level * cell on a side."""
    x0, y0, x1, y1 = rect
    span = grid.max_level * cell
    nx = max(1, int(np.ceil((x1 - x0) / span)))
    ny = max(1, int(np.ceil((y1 - y0) / span)))
    if nx == ny == 1:  # the common case, without the meshgrid's per-call cost
        return np.array([[x0, y0, x1, y1]], dtype=np.float64)
    xs = np.linspace(x0, x1, nx + 1)
    ys = np.linspace(y0, y1, ny + 1)
    gx0, gy0 = np.meshgrid(xs[:-1], ys[:-1])
    gx1, gy1 = np.meshgrid(xs[1:], ys[1:])
    return np.column_stack([gx0.ravel(), gy0.ravel(), gx1.ravel(), gy1.ravel()])


def clip_rect(
    rect: tuple[float, float, float, float], bounds: tuple[float, float, float, float]
) -> tuple[float, float, float, float] | None:
    """The part of ``rect`` inside ``bounds``, or None when they do not overlap."""
    x0, y0 = max(rect[0], bounds[0]), max(rect[1], bounds[1])
    x1, y1 = min(rect[2], bounds[2]), min(rect[3], bounds[3])
    if x1 <= x0 or y1 <= y0:
        return None
    return (x0, y0, x1, y1)


def draw_ranges(rects: np.ndarray, first: int, cell: float, grid: GridSettings) -> list[tuple[int, int]]:
    """Consecutive (first patch, count) ranges, each under MAX_TES_VERTICES TES vertices."""
    if len(rects) == 0:
        return []
    if len(rects) == 1:  # one patch is at most (max_level + 1)^2 vertices, far under the cap
        return [(first, 1)]
    ranges: list[tuple[int, int]] = []
    start, budget = first, 0
    for i, (x0, y0, x1, y1) in enumerate(rects):
        cost = tes_vertices(patch_level(x1 - x0, y1 - y0, cell, grid))
        if budget + cost > MAX_TES_VERTICES and budget > 0:
            ranges.append((start, first + i - start))
            start, budget = first + i, 0
        budget += cost
    ranges.append((start, first + len(rects) - start))
    return ranges


@dataclass
class ShadedParts:
    """Everything the grid draws need for a frame: one TBO array, one patch array, draw ranges."""

    texels: np.ndarray  # (T, 4) float32: part records, then segments and constraint points
    patches: np.ndarray  # PATCH_DTYPE
    draws: list[list[tuple[int, int]]]  # per shaded part, its patch ranges
    samples: list[ContourSamples]  # per shaded part (kept for inspection and tests)
    triangles: list[int]  # per shaded part, the triangles its grid tessellates into
    tes_vertices: list[int] | None = None  # per shaded part, its evaluation-shader invocations


def pack_parts(
    samples: list[ContourSamples],
    rects: list[tuple[float, float, float, float]],
    extras: list[tuple[float, float, float]],
    grid: GridSettings,
    viewport: tuple[float, float, float, float] | None = None,
    fill_rules: Sequence[str] | None = None,
) -> ShadedParts:
    """Lay out every shaded part's record and samples in one array, and its patches.

    ``extras[k]`` = (opacity, depth, half extent in model units) of part k, ``fill_rules[k]``
    its fill rule (default "nonzero"; the shaders sign the distance to the contour by it). Patches cover
    only the part of each rectangle inside ``viewport`` (x0, y0, x1, y1), so a part that is
    half off screen costs half the grid and one wholly off screen costs none.

    The texels are the records, then every part's segments, then every part's constraint
    points, then the medial radii (R_a, R_b, 0, 0) of each segment of the parts shaded by
    the shape-aware field (each record gives its part's ranges and field). Cells, clipping, patch levels and triangle
    counts are computed for all parts at once; only a part larger than one patch
    (``max_level`` cells) on a side is split in a Python step of its own.
    """
    count = len(samples)
    if count == 0:
        return ShadedParts(np.zeros((0, 4), np.float32), np.zeros(0, dtype=PATCH_DTYPE), [], samples, [], [])
    box = np.asarray(rects, dtype=np.float64).reshape(count, 4)
    seg_counts = np.array([len(s.segments) for s in samples], dtype=np.int64)
    con_counts = np.array([len(s.constraints) for s in samples], dtype=np.int64)
    seg_first = count * RECORD_TEXELS + np.cumsum(2 * seg_counts) - 2 * seg_counts
    con_first = count * RECORD_TEXELS + 2 * int(seg_counts.sum()) + np.cumsum(con_counts) - con_counts
    radii = [s.radii for s in samples]
    rad_counts = np.array([0 if r is None else len(r) for r in radii], dtype=np.int64)
    rad_first = count * RECORD_TEXELS + 2 * int(seg_counts.sum()) + int(con_counts.sum()) + np.cumsum(rad_counts) - rad_counts
    longest = np.maximum(np.maximum(box[:, 2] - box[:, 0], box[:, 3] - box[:, 1]), 1e-6)
    cells = np.minimum(grid.cell_px, longest / grid.min_level).astype(np.float32).astype(np.float64)
    records = np.zeros((count, RECORD_TEXELS, 4), dtype=np.float64)
    records[:, 0, 0], records[:, 0, 1] = seg_first, seg_counts
    records[:, 0, 2], records[:, 0, 3] = con_first, con_counts
    records[:, 1] = box
    records[:, 2, :3] = np.asarray(extras, dtype=np.float64).reshape(count, 3)
    records[:, 2, 3] = cells
    if fill_rules is not None:
        records[:, 3, 0] = [float(rule == "evenodd") for rule in fill_rules]
    records[:, 3, 2] = rad_first
    records[:, 3, 3] = [float(r is not None) for r in radii]
    shape_aware = [r for r in radii if r is not None]
    radii_texels = [np.zeros((int(rad_counts.sum()), 4))] if shape_aware else []
    if shape_aware:
        radii_texels[0][:, :2] = np.concatenate(shape_aware)
    texels = np.concatenate(
        [records.reshape(-1, 4)] + [s.segments.reshape(-1, 4) for s in samples] + [s.constraints.reshape(-1, 4) for s in samples]
        + radii_texels
    ).astype(np.float32)

    visible = box.copy()
    if viewport is not None:
        visible[:, :2] = np.maximum(visible[:, :2], viewport[:2])
        visible[:, 2:] = np.minimum(visible[:, 2:], viewport[2:])
    shown = (visible[:, 2] > visible[:, 0]) & (visible[:, 3] > visible[:, 1])
    span = grid.max_level * cells
    splits = np.maximum(1, np.ceil((visible[:, 2:] - visible[:, :2]) / span[:, None]))
    single = shown & (splits.max(axis=1) == 1)
    pieces = [visible[k:k + 1] if single[k] else split_rect(tuple(visible[k]), float(cells[k]), grid) if shown[k]
              else np.zeros((0, 4)) for k in range(count)] if not single.all() else None
    patch_rects = visible if pieces is None else np.concatenate(pieces)
    per_part = np.ones(count, dtype=np.int64) if pieces is None else np.array([len(r) for r in pieces], dtype=np.int64)
    owner = np.repeat(np.arange(count), per_part)
    levels = np.clip(np.ceil((patch_rects[:, 2:] - patch_rects[:, :2]).astype(np.float32) / cells[owner, None].astype(np.float32)),
                     1, grid.max_level).astype(np.int64)
    triangles = np.bincount(owner, weights=2 * levels[:, 0] * levels[:, 1], minlength=count).astype(np.int64).tolist()
    tes = np.bincount(owner, weights=(levels[:, 0] + 1) * (levels[:, 1] + 1), minlength=count).astype(np.int64).tolist()
    first = (np.cumsum(per_part) - per_part).tolist()
    draws = [[] if n == 0 else [(f, 1)] if n == 1 else draw_ranges(pieces[k], f, float(cells[k]), grid)  # type: ignore[index]
             for k, (f, n) in enumerate(zip(first, per_part.tolist()))]
    patches = np.zeros(len(patch_rects), dtype=PATCH_DTYPE)
    patches["rect"] = patch_rects
    patches["part"] = owner
    patches["levels"] = levels
    return ShadedParts(texels, patches, draws, samples, triangles, tes)
