"""What the commands write: folders created, one "wrote" line each, batches of models, SVG import notes."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from cli_helpers import one_line_error, run_cli
from s25d.io.archive import load_document
from s25d.model.interpolate import interpolate_view
from s25d.resources import sample

BUNNY = str(sample("bunny.s25d"))
FISH = str(sample("fish.s25d"))
CIRCLES = ('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">'
           '<circle id="eye" cx="30" cy="50" r="10" fill="#f00"/><circle id="eye" cx="70" cy="50" r="10" fill="#00f"/>'
           '<rect id="body" x="10" y="10" width="80" height="20" fill="#0f0"/></svg>')


def png(path) -> np.ndarray:
    with Image.open(path) as image:
        return np.asarray(image.convert("RGBA"))


@pytest.mark.gl
def test_render_creates_the_output_folder_and_wraps_the_yaw(gl, tmp_path, capsys):
    wrapped, plain = tmp_path / "new" / "deeper" / "w.png", tmp_path / "p.png"
    code, out, err = run_cli(["render", BUNNY, "--size", "64x48", "--samples", "1", "--yaw", "390", "-o", str(wrapped)], capsys)
    assert (code, err) == (0, "") and out == f"wrote {wrapped} (64x48)\n"
    assert run_cli(["render", BUNNY, "--size", "64x48", "--samples", "1", "--yaw", "30", "-o", str(plain)], capsys)[0] == 0
    assert np.array_equal(png(wrapped), png(plain))  # 390 degrees is 30 degrees


@pytest.mark.gl
def test_render_several_models_in_parallel_processes_with_one_broken(gl, tmp_path, capsys):
    broken = tmp_path / "broken.s25d"
    broken.write_bytes(b"not a zip")
    pattern = str(tmp_path / "out" / "{name}.png")
    code, out, err = run_cli(["render", BUNNY, str(broken), FISH, "--jobs", "2", "--size", "48x40",
                              "--samples", "1", "-o", pattern], capsys)
    assert code == 1
    assert err.strip().splitlines() == [err.strip()] and err.startswith(f"s25d: {broken}: ")
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["bunny.png", "fish.png"]
    assert out.splitlines() == [f"wrote {tmp_path / 'out' / 'bunny.png'} (48x40)", f"wrote {tmp_path / 'out' / 'fish.png'} (48x40)"]
    alone = tmp_path / "fish-alone.png"
    assert run_cli(["render", FISH, "--size", "48x40", "--samples", "1", "-o", str(alone)], capsys)[0] == 0
    assert np.array_equal(png(tmp_path / "out" / "fish.png"), png(alone))  # a worker renders what one process does


def test_export_svg_says_what_it_wrote_and_creates_the_folder(tmp_path, capsys):
    target = tmp_path / "svg" / "bunny.svg"
    code, out, err = run_cli(["export-svg", BUNNY, "--yaw", "-30", "-o", str(target)], capsys)
    assert (code, out, err) == (0, f"wrote {target}\n", "")
    assert "<svg" in target.read_text(encoding="utf-8")


def test_export_svg_of_several_models_names_each_file(tmp_path, capsys):
    pattern = str(tmp_path / "{name}-side.svg")
    code, out, err = run_cli(["export-svg", BUNNY, FISH, "--yaw", "90", "-q", "-o", pattern], capsys)
    assert (code, out, err) == (0, "", "")  # --quiet: no list of files
    for name in ("bunny", "fish"):
        text = (tmp_path / f"{name}-side.svg").read_text(encoding="utf-8")
        view = interpolate_view(load_document(sample(f"{name}.s25d")), 0.0, 90.0)
        assert all(f'id="{shape.part_id}"' in text for shape in view.shapes)


def test_export_svg_batch_reports_a_missing_model_and_writes_the_rest(tmp_path, capsys):
    missing = tmp_path / "none.s25d"
    code, out, err = run_cli(["export-svg", str(missing), BUNNY, "--jobs", "2", "-o", str(tmp_path / "{name}.svg")], capsys)
    assert code == 1 and err.startswith(f"s25d: {missing}") and len(err.strip().splitlines()) == 1
    assert (tmp_path / "bunny.svg").is_file() and out == f"wrote {tmp_path / 'bunny.svg'}\n"


def test_an_output_folder_that_cannot_be_made_is_an_option_error(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    for command, name in (("render", "x.png"), ("export-svg", "x.svg")):
        line = one_line_error([command, BUNNY, "-o", str(blocker / name)], capsys)
        assert line.startswith(f"s25d: -o {blocker / name}: cannot create the folder {blocker}")


@pytest.mark.gl
def test_turntable_creates_the_folder_as_render_does(gl, tmp_path, capsys):
    target = tmp_path / "missing" / "t.gif"
    code, out, _ = run_cli(["turntable", BUNNY, "--frames", "2", "--size", "24", "--samples", "1", "-o", str(target)], capsys)
    assert code == 0 and target.is_file() and out == f"wrote {target}\n"


def test_import_svg_refuses_a_shape_too_large_naming_file_and_id(tmp_path, capsys):
    huge = tmp_path / "huge.svg"
    huge.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">'
                    '<circle id="moon" cx="50" cy="50" r="1e300" fill="red"/></svg>')
    model = tmp_path / "huge.s25d"
    line = one_line_error(["import-svg", str(model), "--view", f"0,0={huge}"], capsys)
    assert line.startswith(f"s25d: {huge}: shape 'moon': coordinates ") and "1e+07" in line
    assert not model.exists()
    huge.write_text(huge.read_text().replace("1e300", "2e7"))
    assert "coordinates reach 2e+07 model units" in one_line_error(["import-svg", str(model), "--view", f"0,0={huge}"], capsys)


def test_import_svg_renames_ids_used_twice_with_a_note(tmp_path, capsys):
    drawing = tmp_path / "front.svg"
    drawing.write_text(CIRCLES)
    model = tmp_path / "new" / "m.s25d"
    code, out, err = run_cli(["import-svg", str(model), "--view", f"0,0={drawing}"], capsys)
    assert (code, err) == (0, "")
    assert out.splitlines() == [
        "matched 3 parts across 1 key view:",
        "  eye: front",
        "  eye-2: front",
        "  body: front",
        "note: front.svg: names used twice, renamed: 'eye' -> 'eye-2' (give each shape its own name so views match)",
        f"{model}: 1 key view, 3 parts",
    ]
    doc = load_document(model)
    assert [part.id for part in doc.parts] == ["eye", "eye-2", "body"]
    assert doc.key_views[0].extras["svg"]["renamed"] == {"eye-2": "eye"}


def test_import_svg_wraps_a_yaw_beyond_the_circle(tmp_path, capsys):
    drawing = tmp_path / "side.svg"
    drawing.write_text(CIRCLES.replace('id="eye" cx="70"', 'id="eye-right" cx="70"'))
    model = tmp_path / "m.s25d"
    code, out, _ = run_cli(["import-svg", str(model), "--view", f"0,450={drawing}"], capsys)
    assert code == 0 and "renamed" not in out
    assert load_document(model).key_views[0].yaw == pytest.approx(90.0)


def test_interpolation_refuses_non_finite_orientations():
    doc = load_document(BUNNY)
    for pitch, yaw in ((0.0, float("nan")), (float("inf"), 0.0), (0.0, float("-inf"))):
        with pytest.raises(ValueError, match="must be finite"):
            interpolate_view(doc, pitch, yaw)


@pytest.mark.gl
def test_renderer_refuses_a_non_finite_time(gl):
    from s25d.render.renderer import render_image

    with pytest.raises(ValueError, match="must be finite"):
        render_image(load_document(BUNNY), 0.0, 0.0, 16, 16, time=float("nan"), samples=1)


def test_import_svg_layers_errors_are_one_line_and_write_nothing(tmp_path, capsys):
    flat = tmp_path / "flat.svg"
    flat.write_text(CIRCLES)
    model = tmp_path / "m.s25d"
    line = one_line_error(["import-svg", str(model), "--layers", str(flat)], capsys)
    assert line == f"s25d: {flat}: no visible top-level layers (one layer per key view, labelled front, side...)"
    assert "give OUT.s25d" in one_line_error(["import-svg", "--layers", str(flat)], capsys)
    assert "not allowed with argument" in one_line_error(["import-svg", str(model), "--layers", str(flat),
                                                          "--view", f"0,0={flat}"], capsys)
    assert not model.exists()
