"""Thin wrappers over raw OpenGL 4.2 core (PyOpenGL), the GL passes and their programs.

Importing this package configures PyOpenGL (``platform``) before anything imports
``OpenGL.GL``: every module under render/gl/ is imported through it, so this is the one
place the import-order rule lives. Modules elsewhere import ``GL`` from here.
"""
from s25d.render.gl import platform as _platform  # noqa: F401  (must run before OpenGL.GL)

# isort: split
from OpenGL import GL

__all__ = ["GL"]
