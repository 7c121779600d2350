"""Object-space hatching: ink lines fixed to the shape, turning with it."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_text
from s25d_effects._common import PACKAGE


def hatching_params(ink: tuple[float, float, float, float] = (0.1, 0.1, 0.15, 1.0)) -> list[Param]:
    """Parameters both hatching effects share."""
    return [
        Param("ink", "color", ink, "Ink", "Colour of the hatching lines."),
        Param("paper", "color", (0.98, 0.96, 0.9, 1.0), "Paper", "Colour between the lines."),
        Param("ambient", "float", 0.1, "Ambient", "Light everywhere: raises every tone.", 0.0, 1.0, 0.01),
        Param("contrast", "float", 1.2, "Contrast", "Spread of the tones from light to dark.", 0.2, 4.0, 0.05),
        Param("angle", "float", 30.0, "Angle", "Direction of the first layer of lines, degrees.", -180.0, 180.0, 1.0),
    ]


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.hatch_object",
        name="Hatching (object space)",
        version="1.0.0",
        description="Pen hatching whose lines stick to the shape and turn with it; darker tones cross-hatch.",
        parameters=[
            *hatching_params(),
            Param("spacing", "float", 6.0, "Spacing", "Distance between lines, model units.", 0.1, 200.0, 0.1),
            Param("width", "float", 3.0, "Line width", "Thickest line, pixels.", 0.0, 12.0, 0.1),
            Param("cross_hatch", "bool", True, "Cross-hatching", "Add crossing layers in the darkest tones."),
        ],
        albedo="paper",
        alpha="1",
        sphere_glsl=read_package_text(PACKAGE, "hatching_tone.glsl"),
        surface_glsl=read_package_text(PACKAGE, "hatch_object_surface.glsl"),
        glsl_labels={"sphere": "hatching_tone.glsl", "surface": "hatch_object_surface.glsl"},
        presets=[
            Preset("s25d.hatch_object.pen", "Pen and ink", {}),
            Preset("s25d.hatch_object.sepia", "Sepia engraving", {
                "ink": (0.35, 0.2, 0.1, 1.0), "paper": (0.96, 0.9, 0.78, 1.0), "spacing": 4.0, "width": 1.5}),
        ],
    )
