"""Solid colour: one flat colour, no lighting (the 2.5D Cartoon Models look)."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_text
from s25d_effects._common import PACKAGE


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.solid",
        name="Solid colour",
        version="1.0.0",
        description="A flat colour, as in 2.5D Cartoon Models; the fastest effect.",
        solid=True,
        parameters=[
            Param("color", "color", (0.85, 0.85, 0.85, 1.0), "Colour",
                  "The flat colour. A material that does not set it draws each part in its own fill colour."),
        ],
        albedo="color",
        alpha="color",
        sphere_glsl=read_package_text(PACKAGE, "solid.glsl"),
        glsl_labels={"sphere": "solid.glsl"},
        presets=[
            Preset("s25d.solid.fill", "Fill colour", {}),
            Preset("s25d.solid.white", "White", {"color": (0.96, 0.96, 0.94, 1.0)}),
            Preset("s25d.solid.pink", "Bunny pink", {"color": (0.96, 0.70, 0.74, 1.0)}),
            Preset("s25d.solid.ink", "Ink", {"color": (0.08, 0.08, 0.1, 1.0)}),
        ],
    )
