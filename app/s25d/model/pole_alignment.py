"""Where a top or bottom drawing's samples start, at each yaw.

Yaw turns a pole drawing in its plane (``anchors.pole_roll``). Its closed outlines are
sampled from a start point re-picked for the turn: first the point in the screen
direction where the part's reference view starts (a polar-angle table), then shifted
along the outline by a correction that makes the samples lie closest to the side views'
blend around that yaw (the same "start point minimising distance" rule as between any
two views). The correction is tabulated per yaw when the part is prepared and
interpolated per call, so it costs a lookup and stays continuous as the yaw turns.
"""
from __future__ import annotations

import numpy as np

from s25d.model.anchors import pole_roll_angle

CORRECTION_STEPS = 36
"""Yaws (every 10 degrees) at which the start correction is tabulated."""
SIDE_PITCH = 45.0
"""Pitch (toward the pole) at which the side views' blend is taken as the target."""


def start_fractions(tables: np.ndarray, turn: np.ndarray, alpha0: np.ndarray, target: np.ndarray,
                    phi: np.ndarray) -> np.ndarray:
    """Arc fraction of each curve's start after a turn by ``phi``: the target screen direction.

    ``tables`` (k, S+1) from ``geometry.angle_table``; the other arguments (k,).
    """
    size = tables.shape[1] - 1
    u = ((turn * (target - phi - alpha0)) % (2.0 * np.pi)) / (2.0 * np.pi) * size
    cell = np.minimum(u.astype(np.int64), size - 1)
    frac = u - cell
    rows = np.arange(len(cell))
    return tables[rows, cell] * (1.0 - frac) + tables[rows, cell + 1] * frac


def correction_yaws() -> np.ndarray:
    return np.linspace(-180.0, 180.0, CORRECTION_STEPS + 1)


def lookup(corrections: np.ndarray, yaw: float) -> np.ndarray:
    """Per-curve corrections (k, CORRECTION_STEPS + 1) interpolated at ``yaw`` (periodic)."""
    u = ((yaw + 180.0) % 360.0) / 360.0 * CORRECTION_STEPS
    cell = min(int(u), CORRECTION_STEPS - 1)
    frac = u - cell
    return corrections[:, cell] * (1.0 - frac) + corrections[:, cell + 1] * frac


def correction_table(dense: np.ndarray, table: np.ndarray, turn: float, alpha0: float, target: float, count: int,
                     pitch: float, drawn_yaw: float, side_blends: np.ndarray) -> np.ndarray:
    """Start corrections, in samples, at ``correction_yaws()`` for one closed pole curve.

    ``side_blends`` (CORRECTION_STEPS, count, 2): the blend of the part's side views around
    each tabulated yaw (anchor-relative, screen plane), NaN where no side view contributes
    (correction 0 there). Only shifts within a quarter turn are considered, so symmetric
    outlines do not flip.
    """
    yaws = correction_yaws()[:-1]
    phis = np.array([pole_roll_angle(pitch, drawn_yaw, yaw) for yaw in yaws])
    k = len(yaws)
    starts = start_fractions(np.broadcast_to(table, (k, len(table))), np.full(k, turn), np.full(k, alpha0),
                             np.full(k, target), phis)
    m = len(dense)
    position = starts[:, None] * m + np.arange(count)[None, :] * (m / count)
    low = np.floor(position)
    t = (position - low)[..., None]
    index = low.astype(np.int64)
    curve = dense[index % m] * (1.0 - t) + dense[(index + 1) % m] * t  # (k, count, 2)
    c, s = np.cos(phis)[:, None], np.sin(phis)[:, None]
    turned = np.stack([c * curve[..., 0] - s * curve[..., 1], s * curve[..., 0] + c * curve[..., 1]], axis=-1)
    usable = np.isfinite(side_blends[:, 0, 0])
    result = np.zeros(CORRECTION_STEPS + 1)
    if usable.any():
        result[:-1][usable] = _windowed_shifts(side_blends[usable], turned[usable], max(1, count // 4))
    result[-1] = result[0]
    return result


def _windowed_shifts(reference: np.ndarray, points: np.ndarray, window: int) -> np.ndarray:
    """Per row, the shift s (|s| <= window samples) minimising sum |reference[k] - points[k + s]|^2."""
    count = reference.shape[1]
    ref = reference[..., 0] + 1j * reference[..., 1]
    pts = points[..., 0] + 1j * points[..., 1]
    correlation = np.fft.ifft(np.conj(np.fft.fft(ref, axis=1)) * np.fft.fft(pts, axis=1), axis=1).real
    shifts = np.arange(-window, window + 1)
    rows = np.arange(len(correlation))
    best = shifts[np.argmax(correlation[:, shifts % count], axis=1)]
    left, mid, right = (correlation[rows, (best + d) % count] for d in (-1, 0, 1))
    denominator = left - 2.0 * mid + right
    safe = np.where(np.abs(denominator) < 1e-15, 1.0, denominator)
    delta = np.where(np.abs(denominator) < 1e-15, 0.0, 0.5 * (left - right) / safe)
    return best + np.clip(delta, -0.5, 0.5)
