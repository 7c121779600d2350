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


_THREAD_CHECK = (
    "from s25d.render.context import headless_context; from s25d.render.gl import platform; "
    "c = headless_context(); c.make_current(); from OpenGL import GL; "
    "assert b'Mesa' in GL.glGetString(GL.GL_VERSION), 'these tests expect Mesa (llvmpipe)'; "
    "[GL.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE) for _ in range(50)]; "
    "print(platform.driver_thread_running())"
)


@pytest.mark.gl
@pytest.mark.parametrize("asked", ["true", "false"])
def test_a_mesa_context_runs_the_driver_thread_it_was_asked_for(asked):
    # In a process of its own with error checking off, as users run it: PyOpenGL's per-call
    # error checking (S25D_GL_DEBUG=1, on in tests) synchronises with the driver after every
    # call, and Mesa then stops its thread.
    env = dict(os.environ, mesa_glthread=asked, S25D_GL_DEBUG="0")
    done = subprocess.run([sys.executable, "-c", _THREAD_CHECK], env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == ("True" if asked == "true" else "False")


def _render(tmp_path, name: str, glthread: str) -> np.ndarray:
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
