"""Bad option values are refused before any work, as one line naming the option (no GL needed)."""
from __future__ import annotations

import pytest

from cli_helpers import one_line_error, run_cli
from s25d.cli.main import build_parser
from s25d.resources import sample

BUNNY = str(sample("bunny.s25d"))


@pytest.mark.parametrize("output", ["out", "shot.jpg"])
def test_render_output_without_png_extension_names_o(tmp_path, capsys, output):
    line = one_line_error(["render", BUNNY, "-o", str(tmp_path / output)], capsys)
    assert line.startswith("s25d render: argument -o/--output: ") and "must end in .png" in line
    assert list(tmp_path.iterdir()) == []


def test_render_output_that_is_a_folder_names_o(tmp_path, capsys):
    line = one_line_error(["render", BUNNY, "-o", str(tmp_path)], capsys)
    assert line.startswith("s25d render: argument -o/--output: ") and "is a folder" in line


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
@pytest.mark.parametrize("command, option", [
    (["render", BUNNY, "-o", "x.png"], "--yaw"),
    (["render", BUNNY, "-o", "x.png"], "--pitch"),
    (["render", BUNNY, "-o", "x.png"], "--time"),
    (["export-svg", BUNNY, "-o", "x.svg"], "--yaw"),
    (["export-svg", BUNNY, "-o", "x.svg"], "--pitch"),
    (["bake", BUNNY, "-o", "out"], "--yaw-offset"),
    (["bake", BUNNY, "-o", "out"], "--fps"),
    (["turntable", BUNNY, "-o", "x.gif"], "--start-yaw"),
    (["turntable", BUNNY, "-o", "x.gif"], "--pitch"),
    (["turntable", BUNNY, "-o", "x.gif"], "--fps"),
])
def test_non_finite_numbers_are_refused_naming_the_option(tmp_path, capsys, monkeypatch, command, option, value):
    monkeypatch.chdir(tmp_path)
    line = one_line_error([*command, f"{option}={value}"], capsys)
    assert line.startswith(f"s25d {command[0]}: argument {option}: ")
    assert "finite" in line or "greater than 0" in line
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("command", [["render", BUNNY, "-o", "x.png"], ["export-svg", BUNNY, "-o", "x.svg"],
                                     ["turntable", BUNNY, "-o", "x.gif"]])
def test_pitch_outside_the_sphere_is_refused_everywhere(tmp_path, capsys, monkeypatch, command):
    monkeypatch.chdir(tmp_path)
    line = one_line_error([*command, "--pitch=-91"], capsys)
    assert "argument --pitch: '-91' is outside -90..90" in line


def test_yaw_of_any_finite_value_is_wrapped_into_the_half_open_range():
    parser = build_parser()
    for command in (["render", BUNNY, "-o", "x.png"], ["export-svg", BUNNY, "-o", "x.svg"]):
        assert parser.parse_args([*command, "--yaw", "390"]).yaw == pytest.approx(30.0)
        assert parser.parse_args([*command, "--yaw", "180"]).yaw == pytest.approx(-180.0)
        assert parser.parse_args([*command, "--yaw=-540"]).yaw == pytest.approx(-180.0)
    assert parser.parse_args(["bake", BUNNY, "-o", "o", "--yaw-offset", "725"]).yaw_offset == pytest.approx(5.0)
    assert parser.parse_args(["turntable", BUNNY, "-o", "t.gif", "--start-yaw=-200"]).start_yaw == pytest.approx(160.0)


@pytest.mark.parametrize("pattern, problem", [
    ("{frame:zz}.png", "{frame:zz}: Unknown format code 'z'"),
    ("{bogus}.png", "unknown placeholder {bogus}"),
    ("turn_{frame}.gif", "end the name in .png"),
    ("turn.mp4", "unknown animation type .mp4"),
    ("turn_{frame.png", "expected '}'"),
])
def test_turntable_output_pattern_is_checked_up_front(tmp_path, capsys, monkeypatch, pattern, problem):
    monkeypatch.chdir(tmp_path)
    line = one_line_error(["turntable", BUNNY, "--frames", "2", "-o", pattern], capsys)
    assert line.startswith("s25d turntable: argument -o/--output: ") and problem in line
    assert "bunny" not in line  # an option error, not the model's
    assert list(tmp_path.iterdir()) == []


def test_size_error_names_the_option_once(capsys):
    for command in (["render", BUNNY, "-o", "x.png"], ["bake", BUNNY, "-o", "o"], ["turntable", BUNNY, "-o", "t.gif"]):
        line = one_line_error([*command, "--size", "0x3"], capsys)
        assert line.count("--size") == 1, line
        assert "each side must be from 1 to" in line


def test_matte_error_lists_only_what_matte_accepts(capsys):
    line = one_line_error(["turntable", BUNNY, "-o", "t.gif", "--matte", "red"], capsys)
    assert "argument --matte: 'red': expected an opaque colour #rrggbb" in line
    assert "transparent" not in line and "model" not in line
    assert build_parser().parse_args(["turntable", BUNNY, "-o", "t.gif", "--matte", "#102030"]).matte[:3] == pytest.approx(
        (16 / 255, 32 / 255, 48 / 255))


@pytest.mark.parametrize("option, value, expected", [
    ("--padding", "-1", "argument --padding: expected a whole number at least 0, got '-1'"),
    ("--columns", "0", "argument --columns: expected a whole number at least 1, got '0'"),
    ("--pitches", "0,,30", "argument --pitches: '0,,30': an empty entry"),
    ("--pitches", "0,95", "argument --pitches: '0,95': '95' is outside -90..90"),
    ("--maps", "color,", "argument --maps: 'color,': choose from color,albedo,normal,depth"),
    ("--maps", "colour", "argument --maps: 'colour': choose from color,albedo,normal,depth"),
    ("--engine", "godot", "argument --engine: 'godot': choose from godot3, godot4, unity, generic"),
    ("--pivot", "feet", "argument --pivot: 'feet': choose from origin, ground, centre"),
    ("--color-space", "rgb", "argument --color-space: 'rgb': choose from srgb, linear"),
    ("--normal-green", "y", "argument --normal-green: 'y': choose from up, down"),
    ("--depth-bits", "12", "argument --depth-bits: '12': choose from 8, 16"),
])
def test_bake_option_errors_do_not_blame_the_model(tmp_path, capsys, option, value, expected):
    line = one_line_error(["bake", BUNNY, "-o", str(tmp_path / "out"), f"{option}={value}"], capsys)
    assert line.startswith("s25d bake: ") and expected in line
    assert "bunny" not in line
    assert not (tmp_path / "out").exists()


def test_jobs_error_names_the_option_once(capsys):
    for value in ("-1", "two"):
        line = one_line_error(["export-svg", BUNNY, "-o", "x.svg", "--jobs", value], capsys)
        assert line.startswith("s25d export-svg: argument -j/--jobs: ") and line.count("--jobs") == 1, line


def test_a_sheet_too_large_is_refused_before_any_model_loads(tmp_path, capsys):
    line = one_line_error(["bake", str(tmp_path / "missing.s25d"), "--size", "8192", "--yaws", "8",
                           "-o", str(tmp_path / "out")], capsys)
    assert "more than 16384 pixels" in line and "missing.s25d" not in line


@pytest.mark.parametrize("samples", ["0", "2", "3", "5", "32", "x"])
@pytest.mark.parametrize("command", [["render", BUNNY, "-o", "x.png"], ["bake", BUNNY, "-o", "o"],
                                     ["turntable", BUNNY, "-o", "t.gif"]])
def test_samples_the_renderer_would_change_are_refused(capsys, command, samples):
    line = one_line_error([*command, "--samples", samples], capsys)
    assert f"argument --samples: '{samples}': use 1 (none), 4, 9 or 16" in line


def test_samples_help_says_supersampling_not_msaa(capsys):
    for name in ("render", "bake", "turntable"):
        code, out, _ = run_cli([name, "--help"], capsys)
        assert code == 0
        text = " ".join(out.split())
        assert "supersampling" in text and "MSAA" not in text and "0 for none" not in text
    parser = build_parser()
    assert [parser.parse_args(["render", BUNNY, "-o", "x.png", "--samples", s]).samples for s in "149"] == [1, 4, 9]


def test_several_models_need_name_in_the_output(tmp_path, capsys):
    for command, output in (("render", "x.png"), ("export-svg", "x.svg")):
        line = one_line_error([command, BUNNY, str(sample("fish.s25d")), "-o", str(tmp_path / output)], capsys)
        assert line.startswith(f"s25d: -o {tmp_path / output}: with several models put {{name}} in it")
    line = one_line_error(["render", BUNNY, BUNNY, "-o", str(tmp_path / "{name}.png")], capsys)
    assert "would both write" in line


def test_import_svg_output_must_be_a_model(tmp_path, capsys):
    drawing = tmp_path / "d.svg"
    drawing.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><rect id="r" width="4" height="4"/></svg>')
    line = one_line_error(["import-svg", str(tmp_path / "o1.svg"), "--view", f"0,0={drawing}"], capsys)
    assert line.startswith("s25d import-svg: argument OUT.s25d: ") and "must end in .s25d" in line
    assert not (tmp_path / "o1.svg").exists()
    line = one_line_error(["import-svg", str(tmp_path / "m.s25d"), "--view", f"0,inf={drawing}"], capsys)
    assert "yaw must be a finite number" in line


def test_every_command_has_help_and_refuses_garbage_in_one_line(capsys):
    parser = build_parser()
    commands = sorted(parser._subparsers._group_actions[0].choices)  # the registered subcommands
    assert {"render", "bake", "turntable", "export-svg", "import-svg", "validate", "effects"} <= set(commands)
    for name in commands:
        code, out, err = run_cli([name, "--help"], capsys)
        assert code == 0 and f"usage: s25d {name}" in out and err == "", name
        line = one_line_error([name, "--no-such-option"], capsys)
        assert line.startswith(("s25d: ", f"s25d {name}: ")) and "(see s25d" in line, line
