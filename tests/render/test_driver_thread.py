"""Mesa's driver thread (mesa_glthread): asked for unless the environment says otherwise, running
in a process with a context, and the same pictures with it as without it."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from s25d.render.gl import platform
from s25d.resources import sample


def test_the_driver_thread_is_asked_for_unless_the_environment_says(monkeypatch):
    monkeypatch.delenv("mesa_glthread", raising=False)
    assert platform.set_driver_thread() is True
    assert os.environ["mesa_glthread"] == "true"
    monkeypatch.setenv("mesa_glthread", "false")
    assert platform.set_driver_thread() is False, "a user's mesa_glthread=false is kept"
    assert os.environ["mesa_glthread"] == "false"
    assert platform.set_driver_thread(True) is True
    monkeypatch.setenv("mesa_glthread", "yes")
    assert platform.driver_thread_asked() is False, "Mesa takes only true or false"


@pytest.mark.gl
def test_a_mesa_context_runs_the_driver_thread_it_was_asked_for(gl):
    from OpenGL import GL

    if b"Mesa" not in GL.glGetString(GL.GL_VERSION):
        pytest.fail("these tests expect Mesa (llvmpipe): the driver thread is Mesa's")
    assert platform.driver_thread_running() is platform.driver_thread_asked()


def _render(tmp_path, name: str, glthread: str) -> np.ndarray:  # noqa: ANN001
    out = tmp_path / f"{name}.png"
    env = dict(os.environ, mesa_glthread=glthread, S25D_GL_DEBUG="0")
    code = ("import sys; from s25d.cli.main import main; sys.exit(main(sys.argv[1:]))")
    subprocess.run([sys.executable, "-c", code, "render", str(sample("bunny.s25d")), "--effect", "s25d.fur",
                    "--size", "400x300", "--yaw", "35", "--pitch", "15", "-q", "-o", str(out)],
                   check=True, env=env, timeout=120)
    with Image.open(out) as image:
        return np.asarray(image)


@pytest.mark.gl
def test_pictures_are_the_same_with_and_without_the_driver_thread(tmp_path):
    on = _render(tmp_path, "on", "true")
    off = _render(tmp_path, "off", "false")
    assert on.shape == (300, 400, 4) and on[..., 3].mean() > 20
    np.testing.assert_array_equal(on, off)
