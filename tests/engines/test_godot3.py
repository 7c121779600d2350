"""A real engine: Godot 3 lights a baked cell with its normal map (``make test-engines``).

tests/engines/godot3_project/light_sprite.gd puts cell 0 of the albedo sheet on a Sprite with
the normal sheet as its normal map, lit only by a Light2D far to the left, right, above and
below, and saves each viewport read back. Divided by the albedo, a pixel's value is how much
light it turns to; the half of the sprite facing the light must turn to more of it. Needs
Debian's ``godot3`` and Xvfb (``tools/sysdeps.sh engines``); ``make test`` leaves it out.
"""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from s25d.export.bake import BakeOptions, bake_document

pytestmark = pytest.mark.engine

PROJECT = Path(__file__).parent / "godot3_project"
SIDES = ("left", "right", "above", "below")
#: The half facing the light must turn to at least this much more light than the other half.
LIT_RATIO = 1.2


def run_godot(manifest: Path, out: Path) -> dict[str, np.ndarray]:
    """The viewport images (H, W, 3) float of the four lights, from Godot 3 under Xvfb."""
    godot = shutil.which("godot3")
    assert godot is not None, "godot3 is not installed: run `bash tools/sysdeps.sh engines` (Debian package godot3)"
    env = {**os.environ, "S25D_MANIFEST": str(manifest), "S25D_OUT": str(out)}
    command = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24", godot, "--path", str(PROJECT), "-s", "light_sprite.gd"]
    result = subprocess.run(command, env=env, capture_output=True, text=True, timeout=180)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    images = {}
    for side in SIDES:
        path = out / f"lit_{side}.png"
        assert path.exists(), f"Godot wrote no {path.name}:\n{result.stdout[-2000:]}"
        images[side] = np.asarray(Image.open(path).convert("RGB"), np.float64) / 255.0
    return images


def light_turned(lit: np.ndarray, albedo: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per pixel, the lit luminance over the albedo's, and where that ratio is meaningful."""
    weights = np.array([0.2126, 0.7152, 0.0722])
    base = albedo[..., :3].astype(np.float64) / 255.0 @ weights
    usable = (albedo[..., 3] >= 250) & (base > 0.15)
    return np.where(usable, lit @ weights / np.maximum(base, 1e-6), 0.0), usable


def halves(usable: np.ndarray) -> dict[str, np.ndarray]:
    """Masks of the sprite's left, right, top and bottom halves (split at its covered box's middle)."""
    rows, cols = np.nonzero(usable)
    cy, cx = (rows.min() + rows.max()) / 2, (cols.min() + cols.max()) / 2
    ys, xs = np.mgrid[0 : usable.shape[0], 0 : usable.shape[1]]
    return {"left": usable & (xs < cx), "right": usable & (xs > cx), "above": usable & (ys < cy), "below": usable & (ys > cy)}


OPPOSITE = {"left": "right", "right": "left", "above": "below", "below": "above"}


def bake_and_light(bunny, tmp_path: Path, artifacts: Path, **options) -> dict[str, float]:
    """For each light, how much more light the half facing it turns to than the other half."""
    bake_document(bunny, tmp_path, "bunny", BakeOptions(yaws=1, width=160, height=160, maps=("albedo", "normal"), **options))
    images = run_godot(tmp_path / "bunny.json", tmp_path)
    albedo = np.asarray(Image.open(tmp_path / "bunny_albedo.png"))[2:162, 2:162]
    ratios = {}
    for side, lit in images.items():
        name = f"godot3_{options.get('engine', 'generic')}_{options.get('normal_green', 'preset')}_{side}.png"
        Image.fromarray(np.rint(lit * 255).astype(np.uint8)).save(artifacts / name)
        turned, usable = light_turned(lit, albedo)
        masks = halves(usable)
        ratios[side] = float(turned[masks[side]].mean() / max(turned[masks[OPPOSITE[side]]].mean(), 1e-6))
    return ratios


def test_godot3_preset_lights_the_side_facing_each_light(gl, bunny, tmp_path, artifacts):
    ratios = bake_and_light(bunny, tmp_path, artifacts, engine="godot3")
    print("Godot 3, --engine godot3: facing half / other half, light from " + ", ".join(f"{k} {v:.2f}" for k, v in ratios.items()))
    for side, ratio in ratios.items():
        assert ratio > LIT_RATIO, f"light from the {side}: the facing half turned {ratio:.2f}x the light of the other"


def test_green_up_is_lit_upside_down_in_godot3(gl, bunny, tmp_path, artifacts):
    """The OpenGL convention in Godot 3: left and right still right, above and below swapped
    (Godot 3's canvas is y down and it reads the green channel as it is)."""
    ratios = bake_and_light(bunny, tmp_path, artifacts, engine="godot3", normal_green="up")
    print("Godot 3, --normal-green up: " + ", ".join(f"{k} {v:.2f}" for k, v in ratios.items()))
    assert ratios["left"] > LIT_RATIO and ratios["right"] > LIT_RATIO
    assert ratios["above"] < 1.0 / LIT_RATIO and ratios["below"] < 1.0 / LIT_RATIO
