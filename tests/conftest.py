"""Shared fixtures: one headless EGL context for the session, GL error state checked per test."""
from __future__ import annotations

import os
from pathlib import Path

os.environ.setdefault("S25D_GL_DEBUG", "1")  # PyOpenGL error checking on in tests
os.environ.setdefault("S25D_DISABLE_PLUGINS", "third-party")  # tests never autoload third-party plugins
os.environ.setdefault("QT_XCB_GL_INTEGRATION", "xcb_egl")

import pytest

from s25d.render.gl import platform as _platform  # noqa: F401

ARTIFACTS = Path(__file__).parent.parent / "test-artifacts"


@pytest.fixture(scope="session")
def gl_context():
    """The session's EGL surfaceless OpenGL 4.2 core context (fails loudly if unavailable)."""
    from s25d.render.context import headless_context

    return headless_context()


@pytest.fixture
def gl(gl_context):
    """A current GL context whose error state is clean before and after the test."""
    from OpenGL import GL

    gl_context.make_current()
    assert GL.glGetError() == GL.GL_NO_ERROR, "GL error left over from an earlier test"
    yield gl_context
    gl_context.make_current()
    assert GL.glGetError() == GL.GL_NO_ERROR, "the test left a GL error behind"


@pytest.fixture
def artifacts(request) -> Path:
    """A folder for images a test writes (kept for inspection after failures)."""
    folder = ARTIFACTS / request.node.name
    folder.mkdir(parents=True, exist_ok=True)
    return folder


@pytest.fixture(scope="module")
def bunny():
    """The bunny sample, loaded once per test module (tests copy it before changing it)."""
    from s25d.io.archive import load_document
    from s25d.resources import sample

    return load_document(sample("bunny.s25d"))


@pytest.fixture(scope="module")
def effects():
    """The built-in effects (third-party plugins off), loaded once per test module."""
    from s25d.plugin_host.manager import load_effects

    return load_effects(disable="third-party")
