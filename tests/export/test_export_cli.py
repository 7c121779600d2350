"""`s25d bake` and `s25d turntable` end to end on the sample models, through the real renderer."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageSequence

from s25d import resources
from s25d.cli.main import main
from s25d.export.normal_maps import MIN_RELIABLE_ALPHA, decode_normals, view_rotation
from s25d.io.archive import load_document
from s25d.render.cpu.camera import Camera
from s25d.render.renderer import render_image

pytestmark = pytest.mark.gl

BUNNY = str(resources.sample("bunny.s25d"))
FISH = str(resources.sample("fish.s25d"))


def sheet(out: Path, name: str, kind: str) -> tuple[dict, np.ndarray]:
    manifest = json.loads((out / f"{name}.json").read_text())
    return manifest, np.asarray(Image.open(out / manifest["sheets"][kind]))


def cells(manifest: dict, image: np.ndarray):
    for frame in manifest["frames"]:
        direction = manifest["directions"][frame["direction"]]
        yield direction, image[frame["y"] : frame["y"] + frame["h"], frame["x"] : frame["x"] + frame["w"]]


def manifest_camera(manifest: dict) -> Camera:
    cam = manifest["camera"]
    return Camera(tuple(cam["center"]), cam["pixels_per_unit"], manifest["cell"]["w"], manifest["cell"]["h"])


def signed(yaw: float) -> float:
    return (yaw + 180) % 360 - 180


def test_bake_colour_cells_are_the_model_seen_from_each_direction(gl, tmp_path, capsys):
    assert main(["bake", BUNNY, "--yaws", "4", "--size", "64", "-o", str(tmp_path), "--maps", "color"]) == 0
    assert capsys.readouterr().err == ""  # not a terminal: no progress bar
    manifest, color = sheet(tmp_path, "bunny", "color")
    assert color.shape == (manifest["size"]["h"], manifest["size"]["w"], 4) == (68, 272, 4)
    doc = load_document(BUNNY)
    camera = manifest_camera(manifest)
    for direction, cell in cells(manifest, color):
        expected = render_image(doc, direction["pitch"], signed(direction["yaw"]), 64, 64, camera=camera)
        drawn = expected[..., 3] > 0
        assert np.array_equal(cell[..., 3], expected[..., 3]), direction
        assert np.array_equal(cell[drawn], expected[drawn]), direction  # straight alpha, as rendered
        assert cell[~drawn][:, :3].any()  # transparent pixels carry the nearest sprite colour
        assert (cell[..., 3] == 255).sum() > 200  # the bunny is in every cell
        assert (cell[0, :, 3] == 0).all() and (cell[-1, :, 3] == 0).all()  # and nowhere cut off


@pytest.mark.parametrize(("pitch", "yaw", "space"), [
    (0.0, 0.0, "view"), (0.0, 60.0, "view"), (30.0, -120.0, "view"), (-45.0, 20.0, "view"),
    (30.0, -120.0, "model"), (-45.0, 20.0, "model"), (60.0, 135.0, "model"),
])
def test_normal_map_decodes_to_the_unit_normals_of_s25d_render(gl, tmp_path, pitch, yaw, space):
    """At any pitch, in view or model space: unit vectors, and (turned back into view space for
    model space) the normals ``s25d render --normals`` draws with the bake's camera."""
    out = tmp_path / "bake"
    assert main(["bake", FISH, "--yaws", "1", "--yaw-offset", str(yaw), f"--pitches={pitch}", "--size", "96",
                 "--maps", "normal", "--normal-space", space, "-o", str(out), "-q"]) == 0
    manifest, normal = sheet(out, "fish", "normal")
    baked = next(cells(manifest, normal))[1]
    rendered = render_image(load_document(FISH), pitch, signed(yaw), 96, 96, mode="normals", camera=manifest_camera(manifest))
    assert np.array_equal(baked[..., 3], rendered[..., 3])  # the same coverage, pixel for pixel
    covered = rendered[..., 3] > 0
    assert covered.sum() > 500
    assert np.abs(np.linalg.norm(decode_normals(baked[covered]), axis=-1) - 1).max() < 0.012  # all unit vectors
    baked_view = decode_normals(baked)
    if space == "model":
        baked_view = baked_view @ view_rotation(pitch, yaw).T  # R n_model: back into the frame's view space
    assert (baked_view[covered][:, 2] > -0.03).all()  # view-space normals face the viewer
    reliable = rendered[..., 3] >= MIN_RELIABLE_ALPHA  # faint fringe pixels hold 8-bit noise
    baked_n, rendered_n = baked_view[reliable], decode_normals(rendered[reliable])
    unit = np.abs(np.linalg.norm(rendered_n, axis=-1) - 1) < 0.012  # all but part-boundary pixels
    assert unit.mean() > 0.85  # a 96 px fish: the parts' one-pixel anti-aliased bands are many pixels
    tolerance = 0.012 if space == "view" else 0.025  # model space: rounded to 8 bits in another frame
    assert np.abs(baked_n[unit] - rendered_n[unit]).max() < tolerance  # the same normals as s25d render
    blended = ~unit & (np.linalg.norm(rendered_n, axis=-1) > 0.3)
    direction = rendered_n[blended] / np.linalg.norm(rendered_n[blended], axis=-1, keepdims=True)
    assert (np.sum(direction * baked_n[blended], axis=-1) > 0.99).all()  # boundary pixels: same direction


def test_green_down_flips_y_and_model_space_turns_back_with_the_view(gl, tmp_path):
    runs = {"up": ["--normal-green", "up"], "down": ["--normal-green", "down"], "model": ["--normal-space", "model"]}
    for name, extra in runs.items():
        assert main(["bake", FISH, "--yaws", "3", "--pitches", "0,30", "--size", "64", "--maps", "normal",
                     "-o", str(tmp_path / name), "-q", *extra]) == 0
    manifest, up = sheet(tmp_path / "up", "fish", "normal")
    _, down = sheet(tmp_path / "down", "fish", "normal")
    _, model = sheet(tmp_path / "model", "fish", "normal")
    assert np.array_equal(down[..., 1], 255 - up[..., 1])
    assert np.array_equal(down[..., [0, 2, 3]], up[..., [0, 2, 3]])
    for (direction, view_cell), (_, model_cell) in zip(cells(manifest, up), cells(manifest, model)):
        covered = view_cell[..., 3] == 255
        rotation = view_rotation(direction["pitch"], direction["yaw"])
        back = decode_normals(model_cell[covered]) @ rotation.T
        assert np.abs(back - decode_normals(view_cell[covered])).max() < 0.03, direction


def test_batch_with_a_broken_model_reports_one_line_and_finishes_the_others(gl, tmp_path, capsys):
    broken = tmp_path / "broken.s25d"
    broken.write_bytes(b"this is not a zip archive")
    out = tmp_path / "out"
    code = main(["bake", BUNNY, str(broken), FISH, "--yaws", "2", "--size", "48", "--jobs", "2", "-o", str(out)])
    assert code == 1
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"s25d: {broken}: "), lines
    assert sorted(p.name for p in out.glob("*.json")) == ["bunny.json", "fish.json"]


def test_turntable_gif_has_every_frame_at_the_frame_rate(gl, tmp_path):
    target = tmp_path / "bunny.gif"
    assert main(["turntable", BUNNY, "--frames", "8", "--fps", "10", "--size", "64", "-o", str(target), "-q"]) == 0
    with Image.open(target) as gif:
        assert gif.n_frames == 8 and gif.info["loop"] == 0
        durations = [frame.info["duration"] for frame in ImageSequence.Iterator(gif)]
        alphas = [np.asarray(frame.convert("RGBA"))[..., 3] for frame in ImageSequence.Iterator(gif)]
    assert durations == [100] * 8
    assert all((a == 255).sum() > 100 and (a == 0).sum() > 100 for a in alphas)
    assert not np.array_equal(alphas[0], alphas[2])  # it turns


def test_turntable_png_sequence_for_several_models_into_a_folder(gl, tmp_path):
    out = tmp_path / "frames"
    assert main(["turntable", BUNNY, FISH, "--frames", "3", "--size", "32", "--format", "png", "-o", f"{out}/", "-q"]) == 0
    assert sorted(p.name for p in out.iterdir()) == [f"{m}_{i:04d}.png" for m in ("bunny", "fish") for i in range(3)]


def test_bad_arguments_are_one_line_errors(gl, tmp_path, capsys):
    assert main(["bake", BUNNY, "--yaws", "0", "-o", str(tmp_path)]) == 1
    assert capsys.readouterr().err.strip() == "s25d: --yaws 0: needs at least one direction"
    assert main(["turntable", BUNNY, FISH, "-o", str(tmp_path / "t.gif")]) == 1
    assert "with several models give a folder" in capsys.readouterr().err


def test_animated_material_moves_between_frames_while_the_shape_stays(gl, tmp_path):
    assert main(["bake", FISH, "--yaws", "1", "--frames", "3", "--fps", "4", "--size", "64", "-o", str(tmp_path), "-q"]) == 0
    manifest, color = sheet(tmp_path, "fish", "color")
    _, normal = sheet(tmp_path, "fish", "normal")
    assert [f["time"] for f in manifest["frames"]] == [0.0, 0.25, 0.5]
    assert manifest["grid"] == {"columns": 3, "rows": 1}
    colours = [cell for _, cell in cells(manifest, color)]
    normals = [cell for _, cell in cells(manifest, normal)]
    assert not np.array_equal(colours[0][..., :3], colours[1][..., :3])  # the animated texture moved
    assert all(np.array_equal(c[..., 3], colours[0][..., 3]) for c in colours)  # the silhouette did not
    assert all(np.array_equal(n, normals[0]) for n in normals)
