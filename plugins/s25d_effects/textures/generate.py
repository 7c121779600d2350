"""Make the built-in effects' default images: ``python plugins/s25d_effects/textures/generate.py``.

* ``environment.png``: an equirectangular sky and checkered ground with a sun (envmap);
* ``matcap_clay.png``: a lit sphere of warm clay with a cool fill and a rim (MatCap);
* ``hatching_tam.png``: a tonal art map of six nested hatching tones, tileable (screen hatching).

Deterministic (fixed seeds), so the committed PNGs are exactly what this script writes; a
test checks that they match.
"""
from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
from PIL import Image

HERE = Path(__file__).parent


def _normalize(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def environment(width: int = 512, height: int = 256) -> np.ndarray:
    """Equirectangular environment, u = 0.5 + atan(x, -z) / 2pi, t = acos(y) / pi (t = 0 at the top)."""
    u = (np.arange(width) + 0.5) / width
    t = (np.arange(height) + 0.5) / height
    phi = (u[None, :] - 0.5) * 2.0 * np.pi
    theta = t[:, None] * np.pi
    x, y, z = np.sin(theta) * np.sin(phi), np.cos(theta) * np.ones_like(phi), -np.sin(theta) * np.cos(phi)
    horizon, zenith = np.array([0.96, 0.93, 0.86]), np.array([0.18, 0.40, 0.85])
    up = np.clip(y, 0.0, 1.0)[..., None]
    sky = horizon + (zenith - horizon) * np.sqrt(up)
    sun_dir = _normalize(np.array([0.5, 0.55, -0.67]))
    sun = np.clip((x * sun_dir[0] + y * sun_dir[1] + z * sun_dir[2] - 0.985) / 0.01, 0.0, 1.0)[..., None]
    sky = sky + (np.array([1.0, 0.97, 0.85]) - sky) * sun
    cloud = 0.5 + 0.5 * np.sin(phi * 5.0 + np.sin(theta * 9.0) * 2.0) * np.sin(theta * 14.0)
    # Clouds thin out toward the zenith, where their bands would pinch into a star.
    cloud_cover = np.clip(cloud - 0.75, 0.0, 1.0) * 2.0 * (y > 0.05) * np.clip((0.8 - y) * 4.0, 0.0, 1.0)
    sky = sky + (1.0 - sky) * cloud_cover[..., None] * 0.6
    down = np.clip(-y, 1e-3, 1.0)
    gx, gz = x / down, z / down
    checker = ((np.floor(gx * 1.5) + np.floor(gz * 1.5)) % 2)[..., None]
    ground = np.array([0.30, 0.25, 0.20]) + checker * np.array([0.30, 0.28, 0.25])
    fade = np.clip(down * 6.0, 0.0, 1.0)[..., None]
    ground = horizon * 0.7 + (ground - horizon * 0.7) * fade
    image = np.where((y >= 0.0)[..., None], sky, ground)
    return (np.clip(image, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def matcap(size: int = 256) -> np.ndarray:
    """A clay lit sphere: uv = (0.5 + 0.49 n.x, 0.5 - 0.49 n.y), as matcap.glsl reads it."""
    c = (np.arange(size) + 0.5) / size
    nx = (c[None, :] - 0.5) / 0.49
    ny = -(c[:, None] - 0.5) / 0.49
    r = np.sqrt(nx * nx + ny * ny)
    scale = np.where(r > 0.999, 0.999 / np.maximum(r, 1e-6), 1.0)
    nx, ny = nx * scale, ny * scale
    nz = np.sqrt(np.clip(1.0 - nx * nx - ny * ny, 0.0, 1.0))
    n = np.stack([nx, ny, nz], axis=-1)
    key = _normalize(np.array([-0.45, 0.6, 0.66]))
    fill = _normalize(np.array([0.7, -0.5, 0.5]))
    base = np.array([0.80, 0.42, 0.30])
    diffuse = np.clip(n @ key, 0.0, 1.0)[..., None]
    wrap = np.clip((n @ fill + 0.3) / 1.3, 0.0, 1.0)[..., None]
    half = _normalize(key + np.array([0.0, 0.0, 1.0]))
    specular = (np.clip(n @ half, 0.0, 1.0) ** 60.0)[..., None]
    rim = (np.clip(1.0 - nz, 0.0, 1.0) ** 3.0)[..., None]
    image = base * (0.18 + 0.85 * diffuse) + np.array([0.15, 0.22, 0.35]) * wrap * 0.5
    image = image + specular * 0.9 + rim * np.array([0.55, 0.5, 0.45])
    return (np.clip(image, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def _stroke(tile: int, rng: np.random.Generator, position: float, direction: str) -> np.ndarray:
    """Coverage in [0, 1] of one slightly tilted, tileable pen stroke across row ``position``."""
    yy, xx = np.mgrid[0:tile, 0:tile].astype(np.float64)
    if direction == "vertical":
        xx, yy = yy, xx
    x0, y0 = rng.uniform(0, tile), position * tile + rng.uniform(-1.0, 1.0)
    slope = rng.uniform(-0.04, 0.04) + (1.0 if direction == "diagonal" else 0.0)
    length = rng.uniform(0.55, 0.95) * tile
    width = rng.uniform(0.8, 1.3)
    along = (xx - x0) % tile
    offset = (yy - (y0 + slope * along) + tile / 2.0) % tile - tile / 2.0
    body = np.clip(width - np.abs(offset) + 0.5, 0.0, 1.0)
    ends = np.clip(np.minimum(along, length - along) / 3.0, 0.0, 1.0)
    return body * ends


def tonal_art_map(tile: int = 128, targets: tuple[float, ...] = (0.015, 0.07, 0.15, 0.27, 0.42, 0.6)) -> np.ndarray:
    """Tones side by side, lightest left; each tone holds every stroke of the lighter ones.

    Strokes go at evenly spread rows (golden-ratio sequence): horizontal ones first, then
    vertical ones from the fourth tone, then diagonal ones for the darkest.
    """
    rng = np.random.default_rng(2512)
    golden = 0.6180339887
    counts = {"horizontal": 0, "vertical": 0, "diagonal": 0}
    ink = np.zeros((tile, tile))
    tiles = []
    for index, target in enumerate(targets):
        directions = ["horizontal"] + (["vertical"] if index >= 3 else []) + (["diagonal"] if index >= 5 else [])
        while ink.mean() < target:
            direction = directions[sum(counts.values()) % len(directions)]
            counts[direction] += 1
            position = (counts[direction] * golden) % 1.0
            ink = np.maximum(ink, _stroke(tile, rng, position, direction))
        tiles.append(1.0 - ink)
    grey = np.concatenate(tiles, axis=1)
    return (np.repeat(grey[..., None], 3, axis=2) * 255.0 + 0.5).astype(np.uint8)


IMAGES: dict[str, Callable[[], np.ndarray]] = {
    "environment.png": environment,
    "matcap_clay.png": matcap,
    "hatching_tam.png": tonal_art_map,
}


def main() -> None:
    for name, make in IMAGES.items():
        Image.fromarray(make(), "RGB").save(HERE / name, optimize=True)
        print(f"wrote {HERE / name}")


if __name__ == "__main__":
    main()
