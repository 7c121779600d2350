"""Exports through the real GL renderer, on hand-made views (one camera, depth by part, release)."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from s25d.export.bake import BakeOptions, bake_document
from s25d.export.frames import gl_frame_source, pivot_of
from s25d.export.layout import bleed_color
from s25d.model.document import Document, Stroke
from s25d.model.view import ShapeAt, ViewAt
from s25d.render.gl.objects import live_objects
from s25d.render.renderer import render_view_image

pytestmark = pytest.mark.gl


def ring(cx: float, cy: float, rx: float, ry: float, n: int = 256) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([cx + rx * np.cos(t), cy + ry * np.sin(t)])


def views(pitch: float, yaw: float) -> ViewAt:
    """A wide back ellipse (depth -1) and a front disc (depth 2) that swings sideways with yaw."""
    swing = 3.0 * np.sin(np.radians(yaw))
    back = ShapeAt("back", [ring(0, 0, 6, 3)], [True], fill=(1.0, 0.2, 0.1, 1.0), depth=-1.0)
    front = ShapeAt("front", [ring(swing, 1, 1.5, 1.5)], [True], fill=(0.1, 0.3, 1.0, 1.0), depth=2.0)
    faded = ShapeAt("faded", [ring(0, -2.5, 1, 1)], [True], fill=(0, 1, 0, 1), depth=5.0, opacity=0.3)
    whisker = ShapeAt("whisker", [np.array([[-5.5, -2.0], [-2.5, -2.0]])], [False], kind="stroke",
                      stroke=Stroke(width=0.6, color=(0, 0, 0, 1)), depth=0.5)
    return ViewAt(pitch, yaw, [back, whisker, front, faded])


def decoded_depth(manifest: dict, values: np.ndarray) -> np.ndarray:
    """Depth sheet values back to model units (NaN where nothing is drawn), as the manifest says."""
    near, far = manifest["depth"]["near"], manifest["depth"]["far"]
    top = (1 << manifest["depth"]["bits"]) - 1
    return np.where(values > 0, far + (values.astype(np.float64) - 1) / (top - 1) * (near - far), np.nan)


def test_bake_cells_are_the_renderer_frames_with_one_camera_and_relief_depths(gl, tmp_path):
    doc = Document()
    options = BakeOptions(yaws=4, width=96, height=64, maps=("color", "depth"))
    source = gl_frame_source(doc, options.directions(), 96, 64, 4, None, view_at=views, effects=[])
    before = live_objects()
    try:
        result = bake_document(doc, tmp_path, "m", options, source=source)
        color = np.asarray(Image.open(result.sheets["color"]))
        depth = np.asarray(Image.open(result.sheets["depth"]))
        manifest = result.manifest
        origin = pivot_of(source.camera)
        assert origin == (round(origin[0]), round(origin[1]))  # the camera puts the origin on a pixel corner
        assert manifest["pivot"] == manifest["origin"] == {"x": round(origin[0]), "y": round(origin[1])}
        assert -1.0 < manifest["depth"]["far"] < -1.0 + 0.3  # the back ellipse's contour, half a pixel in
        for frame in manifest["frames"]:
            yaw = manifest["directions"][frame["direction"]]["yaw"]
            box = np.s_[frame["y"] : frame["y"] + frame["h"], frame["x"] : frame["x"] + frame["w"]]
            expected = render_view_image(doc, views(0, (yaw + 180) % 360 - 180), source.camera, effects=[])
            assert np.array_equal(color[box], bleed_color(expected))
            z = decoded_depth(manifest, depth[box])
            assert np.isnan(z[expected[..., 3] == 0]).all()

            def at(x: float, y: float) -> float:  # used within this iteration only
                px, py = source.camera.to_pixels(np.array([[x, y]]))[0]
                return float(z[int(64 - py), int(px)])  # noqa: B023 - this iteration's z

            swing = 3.0 * np.sin(np.radians(yaw))
            centre = at(swing, 1.0)
            assert centre == pytest.approx(np.nanmax(z), abs=0.02)  # the front disc's middle is nearest
            assert 2.0 + 0.6 * 1.5 < centre < 2.0 + 1.2 * 1.5, centre  # its depth, plus a relief about its radius
            rim = at(swing + 1.5 - 1.0 / source.camera.scale, 1.0)  # a pixel inside its contour
            assert 2.0 < rim < 2.0 + 0.5 * (centre - 2.0), rim  # a round profile: steep there, still low
            assert -1.0 < at(-5.0, 0.0) < 2.0  # only the back ellipse there, raised above its depth
            assert at(-4.0, -2.0) == pytest.approx(0.5, abs=0.02)  # a stroke is flat, at its depth
            assert -1.0 < np.nanmin(z) < -1.0 + 0.3
    finally:
        source.release()
    assert live_objects() <= before


def test_a_half_transparent_part_keeps_its_full_colour_in_the_sheet(gl, tmp_path):
    def half(pitch: float, yaw: float) -> ViewAt:
        return ViewAt(pitch, yaw, [ShapeAt("glass", [ring(0, 0, 4, 4)], [True], fill=(1.0, 0.2, 0.1, 1.0), opacity=0.5)])

    doc = Document()
    options = BakeOptions(yaws=2, width=48, height=48, maps=("color",))
    source = gl_frame_source(doc, options.directions(), 48, 48, 4, None, view_at=half, effects=[])
    try:
        result = bake_document(doc, tmp_path, "glass", options, source=source)
    finally:
        source.release()
    color = np.asarray(Image.open(result.sheets["color"])).astype(int)
    rect = result.manifest["frames"][0]
    centre = color[rect["y"] + 24, rect["x"] + 24]
    assert abs(centre[3] - 128) <= 1
    assert abs(centre[0] - 255) <= 1 and abs(centre[1] - 51) <= 2 and abs(centre[2] - 26) <= 2  # not (128, 26, 13)
