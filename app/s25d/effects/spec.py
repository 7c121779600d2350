"""What an effect plugin declares: EffectSpec and its typed parameter schema.

This module is part of the public plugin API (with ``s25d.plugin_host.hookspecs``).
See docs/PLUGINS.md for the GLSL contract of ``sphere_glsl``, ``surface_glsl`` and
``geometry_glsl``.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol

ParamType = Literal["float", "int", "bool", "color", "enum", "texture"]


@dataclass
class Param:
    """One effect parameter.

    float/int: ``min``, ``max``, ``step``; enum: ``choices`` (strings); color: RGB(A) floats
    in [0, 1]; texture: an asset name ("assets/x.png") or "" for the effect's built-in
    default image. ``help`` is shown as the editor's tooltip. In GLSL, the parameter is the
    uniform ``p_<name>`` (float, int, bool, vec4 for colours, int index for enums,
    sampler2D for textures).
    """

    name: str
    type: ParamType
    default: Any
    label: str = ""
    help: str = ""
    min: float | None = None
    max: float | None = None
    step: float | None = None
    choices: tuple[str, ...] = ()


@dataclass
class Preset:
    """A ready-made material of an effect: a name and parameter values (the rest default).

    ``fallback`` is the RGB(A) colour, in [0, 1], that the material is drawn with where the
    effect is not installed (or does not compile); without it the host takes the preset's
    ``color`` parameter, else its first colour parameter, else grey.
    """

    id: str
    name: str
    params: dict[str, Any] = field(default_factory=dict)
    fallback: tuple[float, ...] | None = None


@dataclass
class EffectSpec:
    """A shading effect.

    ``id`` is ``namespace.name``, the namespace being the providing distribution's name
    (the plugin host refuses others), and stable forever; ``version`` is SemVer; ``api_version``
    is the host API the GLSL was written for. ``sphere_glsl`` is required except for the
    solid fast path (``solid=True``); ``surface_glsl`` and ``geometry_glsl`` are optional.
    ``textures`` maps a texture parameter's built-in default to bytes of a PNG: the key is
    the parameter's name, used when its value is "" (``EffectSpec.default_texture``).
    ``animated`` effects are redrawn continuously (they read ``s25d_time``).
    ``glsl_labels`` names the file each snippet came from ("sphere", "surface",
    "geometry" -> "phong.glsl"), so that compile errors read ``s25d.phong: phong.glsl:14: ...``.
    ``albedo`` is the unlit base colour the albedo sheet of a bake holds; ``alpha`` says what
    the output alpha is, when the effect knows.
    ``package`` (the distribution), ``package_version`` (its version) and ``source_label``
    (the entry point) are filled by the plugin host when it loads the effect.
    """

    id: str
    name: str
    version: str
    parameters: list[Param] = field(default_factory=list)
    sphere_glsl: str = ""
    surface_glsl: str = ""
    geometry_glsl: str = ""
    presets: list[Preset] = field(default_factory=list)
    api_version: int = 1
    solid: bool = False
    animated: bool = False
    textures: dict[str, bytes] = field(default_factory=dict)
    description: str = ""
    source_label: str = ""
    package: str = ""
    package_version: str = ""
    glsl_labels: dict[str, str] = field(default_factory=dict)
    geometry_reach: str = ""
    """A float parameter (model units) that bounds how far the geometry stage draws from the
    part it grows on (fur: the strand length). With it, consecutive parts of one material
    whose rectangles are farther apart than that are drawn as one batch; without, every part
    of a geometry effect has passes of its own (docs/PLUGINS.md)."""
    albedo: str = ""
    """The effect's unlit base colour, for the albedo sprite sheet (``s25d bake --maps albedo``),
    which a game engine lights itself: the name of a colour parameter (``"color"``), or GLSL
    defining ``vec4 effect_albedo(S25DSurface s)`` (it may call the surface snippet's
    functions). Empty: the material's fallback colour (docs/PLUGINS.md, "Albedo")."""
    alpha: str = ""
    """What the effect's output alpha is all over a part: ``"1"`` when it is always opaque, or
    the name of a colour parameter whose alpha it is. Empty: unknown, so the renderer treats the
    effect's parts as possibly translucent. With it, a part clipped inside a part drawn in front
    of it that is opaque is not drawn at all (it cannot be seen; docs/PLUGINS.md, "Alpha")."""

    def param(self, name: str) -> Param:
        for param in self.parameters:
            if param.name == name:
                return param
        raise KeyError(name)

    def defaults(self) -> dict[str, Any]:
        return {param.name: param.default for param in self.parameters}

    def default_texture(self, name: str) -> bytes | None:
        """The built-in PNG of texture parameter ``name`` (its value ""), or None."""
        return self.textures.get(name)

    def glsl_label(self, stage: str) -> str:
        """The file label of a snippet ("sphere", "surface", "geometry") for error messages."""
        return self.glsl_labels.get(stage, f"{stage}.glsl")

    @property
    def albedo_glsl(self) -> str:
        """The albedo as GLSL: ``albedo`` itself, or, for a parameter name, a function returning it."""
        if self.albedo.isidentifier():
            return f"vec4 effect_albedo(S25DSurface s) {{ return p_{self.albedo}; }}"
        return self.albedo

    def program_key(self) -> str:
        """A hash of everything that changes the compiled program: cache programs by it.

        Parameter *values* are not part of it (they are uniforms), so dragging a parameter
        never changes the key; the schema's names and types are (they declare uniforms).
        """
        inputs = (self.id, self.version, self.api_version, self.sphere_glsl, self.surface_glsl, self.geometry_glsl,
                  self.solid, tuple((param.name, param.type, len(param.choices)) for param in self.parameters))
        cached = self.__dict__.get("_program_key")
        if cached is not None and cached[0] == inputs:  # the renderer asks per part per frame
            return cached[1]
        digest = hashlib.sha256()
        for part in (self.id, self.version, str(self.api_version), self.sphere_glsl, self.surface_glsl,
                     self.geometry_glsl, repr(self.solid)):
            digest.update(part.encode("utf-8"))
            digest.update(b"\0")
        for param in self.parameters:
            digest.update(f"{param.name}:{param.type}:{len(param.choices)}\0".encode())
        key = digest.hexdigest()[:16]
        self.__dict__["_program_key"] = (inputs, key)
        return key


def params_key(values: dict[str, Any]) -> str:
    """A stable hash of parameter values: the proxy sphere of a material is cached by it."""
    text = json.dumps(values, sort_keys=True, separators=(",", ":"), default=repr)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


class EffectSource(Protocol):
    """Where a renderer or an export finds effects by id: the plugin host's ``EffectRegistry``,
    or a renderer's own table of them."""

    def get(self, effect_id: str) -> EffectSpec | None:
        """The effect with this id, or None when none is installed."""
        ...

    def all(self) -> list[EffectSpec]:
        """Every effect, each once."""
        ...
