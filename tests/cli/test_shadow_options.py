"""``--shadows`` and ``--light X,Y,Z`` of ``s25d render``, ``bake`` and ``turntable``."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image, ImageSequence

from s25d.cli.main import main
from s25d.resources import sample

pytestmark = pytest.mark.gl

SIDE_LIGHT = "-1,0.6,0.5"  # from the upper left: the left ear and the head shadow what is to their right


@pytest.fixture(scope="module")
def bunny(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("model") / "bunny.s25d"
    path.write_bytes(sample("bunny.s25d").read_bytes())
    return str(path)


def rgb(path) -> np.ndarray:
    with Image.open(path) as image:
        return np.asarray(image.convert("RGBA")).astype(np.int16)


def render(bunny: str, out, *options: str) -> np.ndarray:
    assert main(["render", bunny, "--size", "240x240", "--yaw", "30", "--samples", "1", "-q", "-o", str(out), *options]) == 0
    return rgb(out)


def test_render_shadows_only_take_light_away(gl, bunny, tmp_path):
    lit = render(bunny, tmp_path / "lit.png", "--light", SIDE_LIGHT)
    shadowed = render(bunny, tmp_path / "shadowed.png", "--light", SIDE_LIGHT, "--shadows")
    own = render(bunny, tmp_path / "own.png")
    assert np.abs(own - lit).max() > 40, "--light replaces the model's lights"
    assert np.array_equal(lit[..., 3], shadowed[..., 3]), "shadows change no coverage"
    darker = (lit[..., :3] - shadowed[..., :3]).max(axis=-1)
    assert (darker > 25).sum() > 300, "some of the model is in shadow"
    luma = np.array([0.2126, 0.7152, 0.0722])
    assert (shadowed[..., :3] @ luma - lit[..., :3] @ luma).max() <= 3, "a shadow never brightens (Gooch's turns cool: by luminance)"


@pytest.mark.parametrize("value, message", [
    ("0,0,0", "s25d render: argument --light: the direction must not be the zero vector"),
    ("1,2", "s25d render: argument --light: expected X,Y,Z (three numbers), got '1,2'"),
    ("1,nan,1", "s25d render: argument --light: expected a finite number, got 'nan'"),
])
def test_a_bad_light_is_a_one_line_error(gl, bunny, tmp_path, capsys, value, message):
    with pytest.raises(SystemExit) as exit_info:
        main(["render", bunny, "--light", value, "-o", str(tmp_path / "x.png")])
    assert exit_info.value.code == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith(message) and len(err.splitlines()) == 1


def test_bake_takes_shadows_and_a_light(gl, bunny, tmp_path):
    sheets = {}
    for name, options in (("plain", []), ("shadows", ["--shadows", "--light", SIDE_LIGHT]), ("light", ["--light", SIDE_LIGHT])):
        out = tmp_path / name
        assert main(["bake", bunny, "-o", str(out), "--yaws", "2", "--size", "96", "--maps", "color,albedo",
                     "--samples", "1", "-q", *options]) == 0
        sheets[name] = {path.name: rgb(path) for path in sorted(out.glob("*.png"))}
    colour = [key for key in sheets["plain"] if "albedo" not in key]
    albedo = [key for key in sheets["plain"] if "albedo" in key]
    assert colour and albedo
    assert all(np.abs(sheets["shadows"][k] - sheets["light"][k]).max() > 25 for k in colour), "the colour sheet is shadowed"
    assert all(np.array_equal(sheets["shadows"][k], sheets["plain"][k]) for k in albedo), "the unlit sheet is not"


def test_turntable_takes_shadows_and_a_light(gl, bunny, tmp_path):
    frames = {}
    for name, options in (("light", ["--light", SIDE_LIGHT]), ("shadows", ["--shadows", "--light", SIDE_LIGHT])):
        out = tmp_path / f"{name}.gif"
        assert main(["turntable", bunny, "-o", str(out), "--frames", "2", "--size", "96", "--samples", "1", "-q", *options]) == 0
        with Image.open(out) as gif:
            frames[name] = [np.asarray(frame.convert("RGB")).astype(np.int16) for frame in ImageSequence.Iterator(gif)]
    assert len(frames["light"]) == len(frames["shadows"]) == 2
    assert all(np.abs(a - b).max() > 25 for a, b in zip(frames["light"], frames["shadows"]))


def test_a_supersampled_render_has_the_same_shadows(gl, bunny, tmp_path):
    """The scene target a supersampled render draws into is made after the shadow map: the
    map must still be what the shape pass reads (the same shadows as at one sample)."""
    luma = np.array([0.2126, 0.7152, 0.0722])
    drops = []
    for samples in ("1", "4"):
        lit = render(bunny, tmp_path / f"lit{samples}.png", "--light", SIDE_LIGHT, "--samples", samples)
        shadowed = render(bunny, tmp_path / f"shadowed{samples}.png", "--light", SIDE_LIGHT, "--shadows", "--samples", samples)
        drops.append(float(np.sum(lit[..., :3] @ luma - shadowed[..., :3] @ luma)))
    assert drops[0] > 0 and 0.7 < drops[1] / drops[0] < 1.4, drops
