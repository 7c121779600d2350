"""Per-pixel depth: each part's relief integrated from its normal field, held at its silhouette."""
from __future__ import annotations

import numpy as np
import pytest

from s25d.export.depth import encode_depth, relief, relief_depth, silhouette_pixels


def disc(size: int, cx: float, cy: float, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Pixels inside a disc, and a hemisphere's unit normals there (y up, rows down)."""
    ys, xs = np.mgrid[0:size, 0:size] + 0.5
    dx, dy = (xs - cx) / radius, (cy - ys) / radius
    r2 = dx * dx + dy * dy
    inside = r2 < 1.0
    normals = np.dstack([dx, dy, np.sqrt(np.clip(1.0 - r2, 0.0, 1.0))])
    normals[~inside] = (0.0, 0.0, 1.0)
    return inside, normals


def test_a_hemisphere_integrates_to_its_height():
    inside, normals = disc(64, 32, 32, 24)
    labels = inside.astype(int)
    height = relief(labels, normals, np.array([-np.inf, 0.0]))
    ys, xs = np.mgrid[0:64, 0:64] + 0.5
    exact = np.sqrt(np.clip(24.0**2 - (xs - 32) ** 2 - (ys - 32) ** 2, 0.0, None))
    assert height[32, 32] == pytest.approx(24.0, rel=0.05)  # the top, one radius up
    assert np.abs(height[inside] - exact[inside]).mean() < 0.05 * 24.0
    core = inside & (exact > 12.0)
    assert np.abs(height[core] - exact[core]).max() < 0.05 * 24.0
    assert (height[~inside] == 0).all()
    edge = silhouette_pixels(labels, np.array([-np.inf, 0.0]))
    assert height[edge].max() < 0.3 * 24.0  # near the part's depth along its silhouette


def test_a_front_part_is_raised_over_a_back_part_whose_hidden_side_is_left_free():
    back, back_normals = disc(80, 30, 40, 26)
    front, front_normals = disc(80, 56, 40, 14)
    labels = np.where(front, 2, np.where(back, 1, 0))
    normals = np.where(front[..., None], front_normals, back_normals)
    z = relief_depth(labels, np.array([np.nan, -1.0, 3.0]), normals, pixels_per_unit=10.0)
    assert np.isnan(z[labels == 0]).all() and z.dtype == np.float32
    assert z[40, 56] == pytest.approx(3.0 + 1.4, abs=0.25)  # front: its depth plus its radius (14 px = 1.4)
    assert z[40, 30] == pytest.approx(-1.0 + 2.6, abs=0.35)  # back: 26 px = 2.6 units up at its centre
    edge = silhouette_pixels(labels, np.array([-np.inf, -1.0, 3.0]))
    assert not edge[labels == 1][np.nonzero(front[labels == 1])].any()
    hidden_side = (labels == 1) & np.roll(front, -1, axis=1)  # back pixels just left of the front disc
    assert not edge[hidden_side].any()  # the back part's boundary behind the front one is not its silhouette
    assert (z[hidden_side] > -1.0 + 0.5).all()  # so it keeps rising under the front part


def test_depth_encodes_near_white_in_16_or_8_bits():
    depth = np.array([[np.nan, -2.0, 0.0, 6.0]], np.float32)
    sixteen, span = encode_depth(depth, 16)
    eight, _ = encode_depth(depth, 8)
    assert span == (-2.0, 6.0)
    assert sixteen.dtype == np.uint16 and sixteen.tolist() == [[0, 1, 16384, 65535]]
    assert eight.dtype == np.uint8 and eight.tolist() == [[0, 1, 64, 255]]
    assert encode_depth(np.full((2, 2), np.nan, np.float32))[1] is None


def test_a_large_part_is_not_flattened():
    inside, normals = disc(256, 128, 128, 110)
    height = relief(inside.astype(int), normals, np.array([-np.inf, 0.0]))
    assert height[128, 128] == pytest.approx(110.0, rel=0.08)
