"""Phong: ambient, diffuse and specular from every light, with an optional rim light."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_text
from s25d_effects._common import PACKAGE, rim_params


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.phong",
        name="Phong",
        version="1.0.0",
        description="Smooth plastic-like shading with highlights, from all the document's lights.",
        parameters=[
            Param("color", "color", (0.8, 0.3, 0.25, 1.0), "Colour", "Diffuse colour of the surface."),
            Param("ambient", "float", 0.2, "Ambient", "Light that reaches every point, even facing away from the lights.", 0.0, 1.0, 0.01),
            Param("specular", "float", 0.6, "Specular", "Strength of the highlights.", 0.0, 2.0, 0.01),
            Param("specular_color", "color", (1.0, 1.0, 1.0, 1.0), "Highlight colour", "Colour of the highlights."),
            Param("shininess", "float", 32.0, "Shininess", "Specular exponent: larger gives smaller, sharper highlights.", 1.0, 256.0, 1.0),
            *rim_params(),
        ],
        albedo="color",
        alpha="color",
        sphere_glsl=read_package_text(PACKAGE, "phong.glsl"),
        glsl_labels={"sphere": "phong.glsl"},
        presets=[
            Preset("s25d.phong.red_plastic", "Red plastic", {}),
            Preset("s25d.phong.matte_white", "Matte white", {"color": (0.9, 0.9, 0.88, 1.0), "specular": 0.1, "shininess": 8.0}),
            Preset("s25d.phong.glossy_blue", "Glossy blue with rim", {
                "color": (0.2, 0.35, 0.8, 1.0), "specular": 1.0, "shininess": 90.0, "rim": True,
                "rim_color": (0.7, 0.85, 1.0, 1.0)}),
        ],
    )
