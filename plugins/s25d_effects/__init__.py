"""The built-in s25d shading effects, registered through the ``s25d`` entry point group.

Nothing about them is special: s25d's own pyproject declares
``[project.entry-points.s25d] builtin_effects = "s25d_effects"`` exactly as a third-party
plugin declares its own, and each effect is one module with its GLSL beside it.
"""
from __future__ import annotations

from s25d.effects import EffectSpec
from s25d.plugin_host import hookimpl
from s25d_effects import (
    animated,
    cartoon,
    envmap,
    fur,
    gooch,
    hatch_object,
    hatch_screen,
    matcap,
    phong,
    solid,
)

EFFECT_MODULES = (solid, phong, cartoon, gooch, envmap, fur, animated, hatch_object, hatch_screen, matcap)


@hookimpl
def s25d_register_effects() -> list[EffectSpec]:
    """The ten built-in effects."""
    return [module.effect() for module in EFFECT_MODULES]
