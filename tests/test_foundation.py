"""The installable project, the CLI skeleton and the headless GL harness."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from s25d.cli.main import build_parser, main

ROOT = Path(__file__).parent.parent


def test_help_lists_subcommands(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--help"])
    assert exit_info.value.code == 0
    out = capsys.readouterr().out
    assert "edit" in out


def test_every_subcommand_has_help(capsys):
    parser = build_parser()
    names = list(parser._subparsers._group_actions[0].choices)
    assert "edit" in names
    for name in names:
        with pytest.raises(SystemExit) as exit_info:
            main([name, "--help"])
        assert exit_info.value.code == 0, name
        assert "usage: s25d " + name in capsys.readouterr().out


@pytest.mark.gl
def test_egl_context_is_gl42_core_and_compiles_tessellation(gl):
    from OpenGL import GL

    from s25d.render.gl.program import StageSource, link_program

    major = GL.glGetIntegerv(GL.GL_MAJOR_VERSION)
    minor = GL.glGetIntegerv(GL.GL_MINOR_VERSION)
    assert (int(major), int(minor)) >= (4, 2)
    assert GL.glGetIntegerv(GL.GL_CONTEXT_PROFILE_MASK) & GL.GL_CONTEXT_CORE_PROFILE_BIT
    stages = {
        "vert": StageSource("t.vert", "#version 420 core\nlayout(location=0) in vec2 p;\nvoid main(){gl_Position=vec4(p,0,1);}\n"),
        "tesc": StageSource("t.tesc", "#version 420 core\nlayout(vertices=4) out;\nvoid main(){\n"
                            "gl_out[gl_InvocationID].gl_Position=gl_in[gl_InvocationID].gl_Position;\n"
                            "gl_TessLevelInner[0]=gl_TessLevelInner[1]=8.0;\n"
                            "gl_TessLevelOuter[0]=gl_TessLevelOuter[1]=gl_TessLevelOuter[2]=gl_TessLevelOuter[3]=8.0;}\n"),
        "tese": StageSource("t.tese", "#version 420 core\nlayout(quads, equal_spacing, ccw) in;\nvoid main(){\n"
                            "vec4 a=mix(gl_in[0].gl_Position,gl_in[1].gl_Position,gl_TessCoord.x);\n"
                            "vec4 b=mix(gl_in[3].gl_Position,gl_in[2].gl_Position,gl_TessCoord.x);\n"
                            "gl_Position=mix(a,b,gl_TessCoord.y);}\n"),
        "frag": StageSource("t.frag", "#version 420 core\nout vec4 c;\nvoid main(){c=vec4(1);}\n"),
    }
    program = link_program(stages, "tess-test")
    assert GL.glIsProgram(program)
    GL.glDeleteProgram(program)


@pytest.mark.gl
def test_compile_error_names_file_and_line(gl):
    from s25d.errors import ShaderCompileError
    from s25d.render.gl.program import StageSource, compile_stage

    source = StageSource("broken.frag", "#version 420 core\nout vec4 c;\nvoid main(){\n  c = undefined_thing;\n}\n")
    with pytest.raises(ShaderCompileError, match=r"broken\.frag:4:"):
        compile_stage("frag", source)


def test_package_data_found_through_importlib_resources():
    from s25d import resources

    assert resources.shaders().joinpath("__init__.py").is_file()
    assert resources.formats().is_dir()
    assert resources.samples().is_dir()


def _fresh_venv(tmp_path: Path) -> Path:
    """A new venv whose only s25d is a non-editable `pip install .`; other deps come from ours."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    ours = [p for p in sys.path if p.endswith("site-packages") and Path(p).is_dir()]
    site = next((venv / "lib").glob("python3*/site-packages"))
    (site / "test_deps.pth").write_text("\n".join(ours) + "\n")
    subprocess.run(
        [str(venv / "bin" / "python"), "-m", "pip", "install", "--no-deps", "--no-build-isolation", "-q",
         "--disable-pip-version-check", str(ROOT)],
        check=True, cwd=tmp_path,
    )
    return venv


@pytest.mark.gl
def test_non_editable_install_works(tmp_path):
    """`pip install .` (no -e): s25d --help works, data is package data, and it renders."""
    venv = _fresh_venv(tmp_path)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    python = str(venv / "bin" / "python")
    where = subprocess.run(
        [python, "-c", "import s25d, s25d.resources as r; print(s25d.__file__); print(r.sample('bunny.s25d'))"],
        check=True, cwd=tmp_path, env=env, capture_output=True, text=True,
    ).stdout.split()
    assert where[0].startswith(str(venv)), "the installed package, not the source tree, was imported"
    assert not list(venv.glob("lib/python3*/site-packages/app")), "nothing may install a top-level module app"
    s25d_exe = str(venv / "bin" / "s25d")
    help_out = subprocess.run([s25d_exe, "--help"], check=True, cwd=tmp_path, env=env, capture_output=True, text=True).stdout
    assert "usage: s25d" in help_out and "render" in help_out
    out_png = tmp_path / "bunny.png"
    subprocess.run([s25d_exe, "render", where[1], "--size", "160x120", "-o", str(out_png)],
                   check=True, cwd=tmp_path, env=env, capture_output=True, text=True)
    import numpy as np
    from PIL import Image

    image = np.asarray(Image.open(out_png).convert("RGBA"))
    assert image.shape == (120, 160, 4)
    assert (image[..., 3] > 0).mean() > 0.05, "the installed package rendered an empty picture"


def test_wrong_arguments_are_one_line_and_exit_1(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["render"])
    assert exit_info.value.code == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("s25d render: ")
    with pytest.raises(SystemExit) as exit_info:
        main(["no-such-command"])
    assert exit_info.value.code == 1
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_unexpected_exceptions_are_one_line(monkeypatch, capsys):
    import s25d.cli.validate as validate

    def boom(args):
        raise RuntimeError("something broke\nsecond line")

    monkeypatch.delenv("S25D_TRACEBACK", raising=False)
    parser = build_parser()
    args = parser.parse_args(["validate", "x.s25d"])
    monkeypatch.setattr(validate, "run", boom)
    monkeypatch.setattr("s25d.cli.main.build_parser", lambda: _Fixed(parser, boom))
    assert main(["validate", "x.s25d"]) == 1
    err = capsys.readouterr().err.strip()
    assert err.splitlines() == ["s25d: internal error (RuntimeError: something broke); set S25D_TRACEBACK=1 to see the traceback"]
    assert args.command == "validate"


class _Fixed:
    """A parser whose parse_args gives a namespace running ``func``."""

    def __init__(self, parser, func):
        self.parser, self.func = parser, func

    def parse_args(self, argv):
        args = self.parser.parse_args(argv)
        args.func = self.func
        return args


def test_negative_values_after_long_options():
    from s25d.cli.main import join_negative_values

    assert join_negative_values(["import-svg", "o.s25d", "--view", "-90,0=b.svg", "--view", "0,0=f.svg"]) == [
        "import-svg", "o.s25d", "--view=-90,0=b.svg", "--view", "0,0=f.svg"]
    assert join_negative_values(["render", "m.s25d", "--pitch", "-30", "-o", "x.png"]) == [
        "render", "m.s25d", "--pitch=-30", "-o", "x.png"]
    args = build_parser().parse_args(join_negative_values(["render", "m.s25d", "--yaw", "-.5", "-o", "x.png"]))
    assert args.yaw == -0.5
