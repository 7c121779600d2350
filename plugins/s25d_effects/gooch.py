"""Gooch: cool-to-warm tone shading for technical illustration."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_text
from s25d_effects._common import PACKAGE


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.gooch",
        name="Gooch",
        version="1.0.0",
        description="Warm where lit, cool where in shadow (Gooch et al. 1998): shape reads without dark shadows.",
        parameters=[
            Param("color", "color", (0.6, 0.6, 0.6, 1.0), "Colour", "Object colour mixed into both tones."),
            Param("warm", "color", (0.6, 0.45, 0.0, 1.0), "Warm", "Tone facing the light."),
            Param("cool", "color", (0.0, 0.1, 0.5, 1.0), "Cool", "Tone facing away from the light."),
            Param("alpha", "float", 0.25, "Cool mix", "How much object colour the cool tone takes.", 0.0, 1.0, 0.01),
            Param("beta", "float", 0.5, "Warm mix", "How much object colour the warm tone takes.", 0.0, 1.0, 0.01),
            Param("spread", "float", 1.6, "Spread", "How fast the tone turns from warm to cool across the shape.", 0.2, 4.0, 0.05),
            Param("balance", "float", 0.35, "Balance", "Light-to-surface angle (as n.l) where warm and cool meet.", -1.0, 1.0, 0.01),
            Param("highlight", "bool", True, "Highlight", "A white highlight."),
            Param("edges", "bool", False, "Dark edges", "Darken toward the silhouette, as in technical illustration."),
        ],
        albedo="color",
        alpha="color",
        sphere_glsl=read_package_text(PACKAGE, "gooch.glsl"),
        glsl_labels={"sphere": "gooch.glsl"},
        presets=[
            Preset("s25d.gooch.classic", "Classic Gooch", {}),
            Preset("s25d.gooch.sunset", "Sunset", {"warm": (0.9, 0.4, 0.1, 1.0), "cool": (0.3, 0.0, 0.4, 1.0), "edges": True}),
        ],
    )
