"""Premultiplied RGBA8 (what the renderer draws) to straight alpha (what PNG files hold).

The one un-premultiply of s25d: a lookup table of every (alpha, channel) pair, each entry
``round(channel * 255 / alpha)`` clipped to 255 (0 where alpha is 0), so a frame costs one
gather per channel rather than float math per pixel.
"""
from __future__ import annotations

import numpy as np


def _straight_table() -> np.ndarray:
    """``table[alpha * 256 + channel]``: the straight value of a premultiplied channel."""
    alpha, channel = np.meshgrid(np.arange(256, dtype=np.float64), np.arange(256, dtype=np.float64), indexing="ij")
    with np.errstate(divide="ignore", invalid="ignore"):
        straight = np.where(alpha > 0, np.round(channel * 255.0 / np.maximum(alpha, 1.0)), 0.0)
    return np.clip(straight, 0, 255).astype(np.uint8).reshape(-1)


_STRAIGHT = _straight_table()


def unpremultiply(image: np.ndarray) -> np.ndarray:
    """(..., 4) uint8 premultiplied RGBA to straight alpha (alpha unchanged), a new array."""
    out = image.copy()
    index = image[..., 3:4].astype(np.intp) * 256 + image[..., :3]
    out[..., :3] = _STRAIGHT[index]
    return out
