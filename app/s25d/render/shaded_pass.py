"""The path docs/PLUGINS.md gave plugin tests for ``renderer_glsl_check``, kept for them; it lives in
render/gl/shaded_pass.py and is also exported by ``s25d.render.effect_check``."""
from s25d.render.gl.shaded_pass import renderer_glsl_check

__all__ = ["renderer_glsl_check"]
