"""Baking: sheets and manifest agree, maps share one layout, alpha stays straight, cancel writes nothing."""
from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from s25d.errors import S25DFormatError
from s25d.export.bake import BakeError, BakeOptions, bake_document
from s25d.export.frames import pivot_of, snap_to_pixel
from s25d.export.layout import SheetLayoutError, bleed_color
from s25d.export.manifest import read_manifest
from s25d.export.normal_maps import convert_normal_map
from s25d.render.cpu.camera import Camera
from synthetic_frames import SyntheticFrames


def load(path) -> np.ndarray:
    return np.asarray(Image.open(path))


def bake(tmp_path, **kw):
    options = BakeOptions(**{"yaws": 4, "width": 24, "height": 20, "padding": 2, **kw})
    source = SyntheticFrames(options.width, options.height)
    result = bake_document(None, tmp_path, "thing", options, source=source)
    return options, source, result


def test_every_frame_rect_holds_its_direction_and_frame_in_all_three_sheets(tmp_path):
    options, source, result = bake(tmp_path, yaws=3, pitches=(0.0, 30.0), frames=2, fps=10, normal_green="down")
    manifest = read_manifest(result.manifest_path)
    color, normal = load(tmp_path / manifest["sheets"]["color"]), load(tmp_path / manifest["sheets"]["normal"])
    depth = load(tmp_path / manifest["sheets"]["depth"])
    assert color.shape == (manifest["size"]["h"], manifest["size"]["w"], 4)
    assert normal.shape == color.shape and depth.shape == color.shape[:2] and depth.dtype == np.uint16
    assert len(manifest["frames"]) == 3 * 2 * 2
    assert [d["yaw"] for d in manifest["directions"]] == [0, 120, 240, 0, 120, 240]
    assert [d["pitch"] for d in manifest["directions"]] == [0, 0, 0, 30, 30, 30]
    assert manifest["grid"]["columns"] == 2  # one direction's animation per row
    near, far = manifest["depth"]["near"], manifest["depth"]["far"]
    for frame in manifest["frames"]:
        direction = manifest["directions"][frame["direction"]]
        assert frame["time"] == pytest.approx(frame["frame"] / 10)
        box = np.s_[frame["y"] : frame["y"] + frame["h"], frame["x"] : frame["x"] + frame["w"]]
        pitch, yaw, time = direction["pitch"], direction["yaw"], frame["time"]
        assert np.array_equal(color[box], bleed_color(source.render(pitch, yaw, time, "color")))
        expected_normals = convert_normal_map(source.render(pitch, yaw, time, "normals"), pitch, yaw, "view", "down")
        assert np.array_equal(normal[box], expected_normals)
        expected_depth = source.render(pitch, yaw, time, "depth")
        drawn = np.isfinite(expected_depth)
        assert (depth[box][~drawn] == 0).all()
        decoded = far + (depth[box][drawn].astype(np.float64) - 1) / 65534 * (near - far)
        assert np.abs(decoded - expected_depth[drawn]).max() < (near - far) / 60000


def test_manifest_describes_pivot_conventions_and_layout(tmp_path):
    options, source, result = bake(tmp_path, normal_space="model", power_of_two=True)
    manifest = json.loads(result.manifest_path.read_text())
    assert manifest["pivot"] == {"x": 12.0, "y": 12.0}
    assert manifest["pivot_normalized"] == {"x": 0.5, "y": pytest.approx(0.4)}
    assert manifest["normal_map"]["space"] == "model" and manifest["normal_map"]["green"] == "up"
    assert manifest["alpha"] == "straight"
    assert manifest["size"] == {"w": 128, "h": 32} and manifest["grid"] == {"columns": 4, "rows": 1}
    assert manifest["cell"] == {"w": 24, "h": 20} and manifest["padding"] == 2 and manifest["extrude"] is True


def test_alpha_is_straight_in_the_colour_sheet(tmp_path):
    _options, _source, result = bake(tmp_path)
    color = load(result.sheets["color"])
    partial = color[..., 3] == 100
    assert partial.any()
    assert (color[partial][:, :3] == [250, 40, 10]).all()  # not premultiplied to (98, 16, 4)


def test_no_bleed_keeps_the_rendered_pixels_and_unused_normal_space_is_neutral(tmp_path):
    _options, source, result = bake(tmp_path, bleed=False, power_of_two=True)
    color, normal = load(result.sheets["color"]), load(result.sheets["normal"])
    frame = result.manifest["frames"][1]
    box = np.s_[frame["y"] : frame["y"] + frame["h"], frame["x"] : frame["x"] + frame["w"]]
    assert np.array_equal(color[box], source.render(0, 90, 0, "color"))
    assert result.manifest["color_bleed"] is False
    assert (normal[-1, -1] == [128, 128, 255, 0]).all()  # beyond the grid of a power-of-two sheet


def test_only_the_maps_asked_for_are_written(tmp_path):
    _options, source, result = bake(tmp_path, maps=("color",))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["thing.json", "thing_color.png"]
    assert {call[3] for call in source.calls} == {"color"}
    assert "depth" not in json.loads(result.manifest_path.read_text())


def test_cancel_writes_nothing(tmp_path):
    options = BakeOptions(yaws=8, width=24, height=20)
    seen = []
    result = bake_document(None, tmp_path, "thing", options, progress=lambda d, t: seen.append((d, t)) or d < 3,
                           source=SyntheticFrames(24, 20))
    assert result.cancelled and seen == [(1, 8), (2, 8), (3, 8)]
    assert list(tmp_path.iterdir()) == []


def test_bad_options_are_one_line_errors(tmp_path):
    with pytest.raises(BakeError, match="--yaws 0"):
        bake(tmp_path, yaws=0)
    with pytest.raises(BakeError, match="--pitches 95"):
        bake(tmp_path, pitches=(95.0,))
    with pytest.raises(SheetLayoutError, match="columns 0"):
        bake(tmp_path, columns=0)
    with pytest.raises(SheetLayoutError, match="padding -1"):
        bake(tmp_path, padding=-1)


def test_read_manifest_names_the_faulty_field(tmp_path):
    _options, _source, result = bake(tmp_path)
    manifest = json.loads(result.manifest_path.read_text())
    manifest["frames"][2]["x"] = manifest["size"]["w"]
    result.manifest_path.write_text(json.dumps(manifest))
    with pytest.raises(S25DFormatError, match=r"thing\.json: frames\[2\]: rect .* outside"):
        read_manifest(result.manifest_path)


@pytest.mark.parametrize(("engine", "green", "pivot"), [
    ("godot3", "down", "ground"), ("godot4", "up", "ground"), ("unity", "up", "ground"), ("generic", "up", "origin"),
])
def test_engine_presets_set_green_colour_space_and_pivot(tmp_path, engine, green, pivot):
    _options, source, result = bake(tmp_path, engine=engine)
    manifest = json.loads(result.manifest_path.read_text())
    assert manifest["engine"] == engine and manifest["normal_map"]["green"] == green and manifest["pivot_rule"] == pivot
    assert manifest["color_space"] == {"color": "srgb", "albedo": "srgb", "normal": "linear", "depth": "linear"}
    assert Image.open(result.sheets["color"]).info.get("srgb") == 0  # an sRGB chunk, perceptual
    assert "srgb" not in Image.open(result.sheets["normal"]).info  # data, not colour
    normal = load(result.sheets["normal"])
    up = convert_normal_map(source.render(0, 0, 0, "normals"), 0, 0, "view", "up")
    rect = manifest["frames"][0]
    cell = normal[rect["y"] : rect["y"] + rect["h"], rect["x"] : rect["x"] + rect["w"]]
    assert np.array_equal(cell[..., 1], up[..., 1] if green == "up" else 255 - up[..., 1])


def test_explicit_options_win_over_the_engine_preset(tmp_path):
    _options, _source, result = bake(tmp_path, engine="godot3", normal_green="up", pivot="centre", color_space="linear")
    manifest = result.manifest
    assert manifest["normal_map"]["green"] == "up" and manifest["pivot_rule"] == "centre"
    assert manifest["color_space"]["color"] == "linear" and manifest["color_space"]["normal"] == "linear"
    assert "srgb" not in Image.open(result.sheets["color"]).info


def test_linear_colour_space_decodes_the_srgb_values(tmp_path):
    (tmp_path / "s").mkdir()
    (tmp_path / "l").mkdir()
    _options, _source, srgb = bake(tmp_path / "s", color_space="srgb", bleed=False)
    _options, _source, linear = bake(tmp_path / "l", color_space="linear", bleed=False)
    a, b = load(srgb.sheets["albedo"]).astype(np.float64), load(linear.sheets["albedo"]).astype(np.float64)
    assert np.array_equal(a[..., 3], b[..., 3])
    c = a[..., :3] / 255.0
    expected = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4) * 255.0
    assert np.abs(b[..., :3] - expected).max() <= 0.5
    assert (b[..., :3] <= a[..., :3]).all() and (b[..., :3] < a[..., :3]).any()


def test_pivots_are_whole_pixels_with_the_ground_under_the_origin(tmp_path):
    points = {}
    for rule in ("origin", "ground", "centre"):
        (tmp_path / rule).mkdir()
        _options, source, result = bake(tmp_path / rule, pivot=rule)
        manifest = result.manifest
        points[rule] = (manifest["pivot"]["x"], manifest["pivot"]["y"])
        assert all(isinstance(v, int) for v in points[rule])
        assert manifest["origin"] == {"x": 12, "y": 12}
        assert manifest["pivot_normalized"] == {"x": round(points[rule][0] / 24, 6), "y": round(1 - points[rule][1] / 20, 6)}
    covered = SyntheticFrames(24, 20).render(0, 0, 0, "color")[..., 3] >= 128
    rows, cols = np.nonzero(covered)
    assert points["origin"] == (12, 12)
    assert points["ground"] == (12, rows.max() + 1)  # the bottom edge of the lowest covered row
    assert points["centre"] == (round((cols.min() + cols.max() + 1) / 2), round((rows.min() + rows.max() + 1) / 2))


def test_unknown_engine_pivot_and_colour_space_are_one_line_errors(tmp_path):
    with pytest.raises(BakeError, match=r"^--engine godot: choose from godot3, godot4, unity, generic$"):
        bake(tmp_path, engine="godot")
    with pytest.raises(BakeError, match=r"^--pivot feet: choose from origin, ground, centre$"):
        bake(tmp_path, pivot="feet")
    with pytest.raises(BakeError, match=r"^--color-space rgb: choose from srgb, linear$"):
        bake(tmp_path, color_space="rgb")
    with pytest.raises(BakeError, match=r"^--maps shade: choose from color,albedo,normal,depth$"):
        bake(tmp_path, maps=("shade",))
    with pytest.raises(BakeError, match=r"^--depth-bits 12: choose from 8, 16$"):
        bake(tmp_path, depth_bits=12)


def test_depth_sheet_in_8_bits_is_8_bit_gray(tmp_path):
    _options, _source, result = bake(tmp_path, depth_bits=8)
    image = Image.open(result.sheets["depth"])
    assert image.mode == "L" and result.manifest["depth"]["bits"] == 8
    values = np.asarray(image)
    assert values.max() == 255 and values.min() == 0 and 1 in values


@pytest.mark.parametrize(("center", "scale", "size"), [((0.3, 0.77), 3.3, (97, 64)), ((-12.5, 40.1), 0.8035, (256, 256))])
def test_the_camera_moves_less_than_half_a_pixel_to_put_the_origin_on_a_pixel_corner(center, scale, size):
    camera = Camera(center, scale, *size)
    snapped = snap_to_pixel(camera)
    x, y = pivot_of(snapped)
    assert x == pytest.approx(round(x), abs=1e-9) and y == pytest.approx(round(y), abs=1e-9)
    shift = (np.asarray(snapped.center) - np.asarray(camera.center)) * scale
    assert (np.abs(shift) <= 0.5 + 1e-9).all()
    assert (snapped.scale, snapped.width, snapped.height) == (camera.scale, camera.width, camera.height)
