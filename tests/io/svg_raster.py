"""Rasterise SVG with resvg-py and compare coverage (alpha) of two drawings."""
from __future__ import annotations

import io

import numpy as np
import resvg_py
from PIL import Image


def coverage(svg_text: str | None = None, svg_path: str | None = None, size: int = 512) -> np.ndarray:
    """Alpha in [0, 1] of an SVG rendered at size x size pixels (96 dpi, so that pages in mm have a size)."""
    png = resvg_py.svg_to_bytes(svg_string=svg_text, svg_path=svg_path, width=size, height=size, dpi=96)
    return np.asarray(Image.open(io.BytesIO(bytes(png))).convert("RGBA"))[..., 3] / 255.0


def coverage_iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of two coverage images (soft: min over max, so edges count fairly)."""
    union = np.maximum(a, b).sum()
    return float(np.minimum(a, b).sum() / union) if union > 0 else 1.0
