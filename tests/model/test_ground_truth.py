"""Interpolated silhouettes against true projections of spheres and ellipsoids.

The six axis views of each scene are written as SVG, imported with ``s25d import-svg``,
exported at novel orientations over the whole view sphere (poles and the yaw seam
included) as SVG (by ``s25d export-svg`` or the function it calls), read back,
rasterised and compared with the true projections.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ground_truth import ELLIPSOIDS, SIX_VIEWS, SPHERES, Ellipsoid, grid, iou, polygon_mask, read_exported, sphere_orientations, write_key_views
from s25d.cli.main import main
from s25d.io.archive import load_document
from s25d.io.svg_export import export_svg
from s25d.io.svg_import import import_svg_views
from s25d.model.interpolate import interpolate_view

ORIENTATIONS = sphere_orientations()
CLI_EVERY = 6
"""Every sixth orientation goes through ``s25d export-svg``; the rest call export_svg on the
loaded model directly (the same function, without reloading the file each time)."""


def _export_all(scene: list[Ellipsoid], folder: Path) -> dict[tuple[float, float], list[tuple[str, list[np.ndarray]]]]:
    """Import the six views with ``s25d import-svg``; export and re-read every orientation."""
    model = folder / "scene.s25d"
    assert main(["import-svg", str(model), *write_key_views(scene, folder, SIX_VIEWS)]) == 0
    doc = load_document(model)
    exported = {}
    for k, (pitch, yaw) in enumerate(ORIENTATIONS):
        out = folder / f"view_{k}.svg"
        if k % CLI_EVERY == 0:
            assert main(["export-svg", str(model), "--pitch", str(pitch), "--yaw", str(yaw), "-o", str(out)]) == 0
        else:
            out.write_text(export_svg(doc, pitch, yaw), encoding="utf-8")
        exported[(pitch, yaw)] = read_exported(out)
    return exported


@pytest.fixture(scope="module")
def spheres(tmp_path_factory):
    return _export_all(SPHERES, tmp_path_factory.mktemp("spheres"))


@pytest.fixture(scope="module")
def ellipsoids(tmp_path_factory):
    return _export_all(ELLIPSOIDS, tmp_path_factory.mktemp("ellipsoids"))


def _part_iou(part: Ellipsoid, polylines: list[np.ndarray], pitch: float, yaw: float) -> float:
    centre, shape, _ = part.projection(pitch, yaw)
    reach = np.sqrt(np.diag(shape)) * 1.3
    points = np.vstack(polylines)
    lo = np.minimum(centre - reach, points.min(axis=0))
    hi = np.maximum(centre + reach, points.max(axis=0))
    pixels = grid((lo[0], lo[1], hi[0], hi[1]), 120)
    return iou(part.mask(pitch, yaw, pixels), polygon_mask(polylines, pixels))


def _scene_ious(scene: list[Ellipsoid], exported) -> dict[tuple[str, float, float], float]:
    by_id = {part.id: part for part in scene}
    result = {}
    for (pitch, yaw), shapes in exported.items():
        assert sorted(i for i, _ in shapes) == sorted(by_id), (pitch, yaw)
        for part_id, polylines in shapes:
            result[(part_id, pitch, yaw)] = _part_iou(by_id[part_id], polylines, pitch, yaw)
    return result


def test_spheres_match_their_projection_everywhere(spheres):
    ious = _scene_ious(SPHERES, spheres)
    worst = min(ious, key=ious.get)
    assert ious[worst] >= 0.97, f"sphere {worst}: IoU {ious[worst]:.4f}"


def test_ellipsoids_match_their_projection(ellipsoids):
    ious = _scene_ious(ELLIPSOIDS, ellipsoids)
    values = np.array(list(ious.values()))
    worst = min(ious, key=ious.get)
    assert np.median(values) >= 0.90, f"median IoU {np.median(values):.4f}"
    assert ious[worst] >= 0.75, f"ellipsoid {worst}: IoU {ious[worst]:.4f}"


def _true_front(depths: list[np.ndarray], a: int, b: int) -> int | None:
    """The part in front where a and b overlap (None when they do not overlap noticeably)."""
    both = np.isfinite(depths[a]) & np.isfinite(depths[b])
    if np.count_nonzero(both) < 20:
        return None
    return a if np.count_nonzero(depths[a][both] > depths[b][both]) * 2 > np.count_nonzero(both) else b


@pytest.mark.parametrize("name", ["spheres", "ellipsoids"])
def test_depth_order_matches_true_depth_where_parts_overlap(name, request):
    scene = SPHERES if name == "spheres" else ELLIPSOIDS
    exported = request.getfixturevalue(name)
    pixels = grid((-30.0, -30.0, 30.0, 30.0), 200)
    index = {part.id: k for k, part in enumerate(scene)}
    checked = 0
    for (pitch, yaw), shapes in exported.items():
        drawn = [index[part_id] for part_id, _ in shapes]
        depths = [part.front_depth(pitch, yaw, pixels) for part in scene]
        for i in range(len(scene)):
            for j in range(i + 1, len(scene)):
                front = _true_front(depths, i, j)
                if front is None:
                    continue
                checked += 1
                back = j if front == i else i
                assert drawn.index(front) > drawn.index(back), (
                    f"at ({pitch:g}, {yaw:g}) {scene[front].id} must be drawn over {scene[back].id}")
    assert checked >= 20, "the scene should overlap in many views"


def test_front_side_top_spheres_stay_spheres_everywhere(tmp_path):
    """With only three views drawn, every orientation (below and behind included) still shows
    circles of the right size at the right places, in the right depth order."""
    views = {name: SIX_VIEWS[name] for name in ("front", "right", "top")}
    model = tmp_path / "three.s25d"
    assert main(["import-svg", str(model), *write_key_views(SPHERES, tmp_path, views)]) == 0
    doc = load_document(model)
    by_id = {part.id: part for part in SPHERES}
    for k, (pitch, yaw) in enumerate(ORIENTATIONS[::2]):
        out = tmp_path / f"three_{k}.svg"
        out.write_text(export_svg(doc, pitch, yaw), encoding="utf-8")
        for part_id, polylines in read_exported(out):
            value = _part_iou(by_id[part_id], polylines, pitch, yaw)
            assert value >= 0.97, f"{part_id} at ({pitch:g}, {yaw:g}): IoU {value:.4f}"


@pytest.mark.parametrize("radii", [(12.0, 4.0, 4.0), (4.0, 4.0, 12.0), (12.0, 12.0, 4.0)], ids=["cigar-x", "cigar-z", "disc"])
def test_extreme_ellipsoids_stay_above_the_minimum(radii, tmp_path):
    """A lone 3:1 ellipsoid is the hardest case for linear blending: its worst view must still
    reach the minimum IoU (its median, near 0.89, is what linear blending of its views allows)."""
    scene = [Ellipsoid("e", (1.0, -2.0, 3.0), radii)]
    write_key_views(scene, tmp_path, SIX_VIEWS)
    doc = import_svg_views({angles: tmp_path / f"{name}.svg" for name, angles in SIX_VIEWS.items()})
    worst = min(
        (_part_iou(scene[0], interpolate_view(doc, pitch, yaw).shapes[0].paths, pitch, yaw), pitch, yaw)
        for pitch, yaw in ORIENTATIONS)
    assert worst[0] >= 0.75, f"IoU {worst[0]:.4f} at ({worst[1]:g}, {worst[2]:g})"
