"""Posterize: Phong lighting with each colour channel cut into a few flat levels."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_text
from s25d.plugin_host import hookimpl


@hookimpl
def s25d_register_effects() -> list[EffectSpec]:
    return [
        EffectSpec(
            id="s25d-posterize.posterize",
            name="Posterize",
            version="1.0.0",
            description="Lit colours in a few flat levels per channel, like a screen print.",
            parameters=[
                Param("color", "color", (0.2, 0.6, 0.9, 1.0), "Colour", "Colour of the lit surface."),
                Param("levels", "int", 4, "Levels", "Flat levels per colour channel.", 2, 16, 1),
                Param("shininess", "float", 24.0, "Shininess", "Specular exponent before posterizing.", 1.0, 128.0, 1.0),
            ],
            sphere_glsl=read_package_text(__name__, "posterize.glsl"),
            glsl_labels={"sphere": "posterize.glsl"},
            albedo="color",
            alpha="color",
            presets=[Preset("s25d-posterize.pop", "Pop art", {"color": (0.95, 0.3, 0.5, 1.0), "levels": 3},
                           fallback=(0.95, 0.3, 0.5, 1.0))],
        )
    ]
