"""MatCap (lit sphere): the proxy sphere is an image of a lit sphere the user supplies."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_file, read_package_text
from s25d_effects._common import PACKAGE, rim_params


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.matcap",
        name="MatCap",
        version="1.0.0",
        description="Any look from a picture of a shaded ball (MatCap libraries); lights do not change it.",
        parameters=[
            Param("image", "texture", "", "Lit sphere", "A square picture of a lit sphere filling the image; empty for the built-in clay."),
            Param("tint", "color", (1.0, 1.0, 1.0, 1.0), "Tint", "Colour the picture is multiplied by."),
            *rim_params(),
        ],
        sphere_glsl=read_package_text(PACKAGE, "matcap.glsl"),
        albedo=read_package_text(PACKAGE, "matcap_albedo.glsl"),
        alpha="tint",
        glsl_labels={"sphere": "matcap.glsl", "albedo": "matcap_albedo.glsl"},
        textures={"image": read_package_file(PACKAGE, "textures/matcap_clay.png")},
        presets=[
            Preset("s25d.matcap.clay", "Clay", {}),
            Preset("s25d.matcap.clay_rim", "Clay with rim", {"rim": True, "rim_color": (0.8, 0.9, 1.0, 1.0)}),
            Preset("s25d.matcap.bronze", "Bronze tint", {"tint": (1.0, 0.8, 0.45, 1.0)}),
        ],
    )
