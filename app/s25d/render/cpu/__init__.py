"""The renderer's CPU stage: from a Scene and a camera to a FramePlan, pure numpy (no OpenGL).

An import-linter contract (pyproject.toml) keeps OpenGL and the GL passes out of it, so every
module here can be tested and profiled without a GL context.
"""
