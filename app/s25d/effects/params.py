"""Parameter schema validation (for plugin authors) and parameter values (for files).

Two different strictness levels, on purpose:

* ``schema_problems(spec)`` checks what a plugin *declares*. Any problem disables the
  effect at load time (the plugin author must fix it).
* ``coerce_params(spec, values, where)`` checks values read from a ``.s25d`` file or a
  library entry. A value out of range is **clamped** (with a message); a value of the
  wrong type is **refused** and the parameter's default is used (with a message); a
  parameter the effect does not declare is ignored for rendering (with a message) but
  kept in the material, so that saving writes it back unchanged.
"""
from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from s25d.effects.spec import EffectSpec, Param, Preset, params_key

if TYPE_CHECKING:
    from s25d.model.document import Document, Material

HOST_API_VERSION = 1
"""The newest ``EffectSpec.api_version`` this host understands."""

MAX_PARAMETERS = 32
"""At most this many parameters per effect (each one is a uniform)."""

ID_PATTERN = re.compile(r"^[a-z0-9][a-z0-9_-]*(\.[a-z0-9][a-z0-9_-]*)+$")
SEMVER_PATTERN = re.compile(r"^\d+\.\d+\.\d+(?:[-+][0-9A-Za-z.-]+)?$")
GLSL_NAME_PATTERN = re.compile(r"^[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*$")
PARAM_TYPES = ("float", "int", "bool", "color", "enum", "texture")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
HEX_COLOR = re.compile(r"^#([0-9a-fA-F]{6}|[0-9a-fA-F]{8})$")


class ValueRefused(ValueError):
    """A parameter value of the wrong type: the default is used instead."""


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _clamp(value: float, param: Param, original: Any) -> tuple[float, str | None]:
    low = -math.inf if param.min is None else param.min
    high = math.inf if param.max is None else param.max
    if value < low or value > high:
        clamped = min(max(value, low), high)
        return clamped, f"{original!r} is out of range [{param.min}, {param.max}]: clamped to {clamped!r}"
    return value, None


def _rgba(channels: list[float]) -> tuple[float, float, float, float]:
    """3 or 4 channels as RGBA, alpha 1 when left out."""
    alpha = channels[3] if len(channels) > 3 else 1.0
    return channels[0], channels[1], channels[2], alpha


def parse_color(value: Any) -> tuple[float, float, float, float]:
    """RGBA floats from 3 or 4 numbers or '#rrggbb(aa)' (not clamped); ValueRefused otherwise."""
    if isinstance(value, str) and HEX_COLOR.match(value):
        digits = value[1:]
        channels = [int(digits[i:i + 2], 16) / 255.0 for i in range(0, len(digits), 2)]
        return _rgba(channels)
    if isinstance(value, (list, tuple)) and len(value) in (3, 4) and all(_is_number(c) for c in value):
        channels = [float(c) for c in value]
        return _rgba(channels)
    raise ValueRefused(f"{value!r} is not a colour (3 or 4 numbers in [0, 1], or '#rrggbb')")


def coerce_value(param: Param, value: Any) -> tuple[Any, str | None]:
    """The value to use for ``param`` and a message if it had to be clamped.

    Raises ValueRefused for a value of the wrong type (the caller uses the default).
    """
    kind = param.type
    if kind == "float":
        if not _is_number(value):
            raise ValueRefused(f"{value!r} is not a number")
        return _clamp(float(value), param, value)
    if kind == "int":
        if not _is_number(value) or float(value) != int(value):
            raise ValueRefused(f"{value!r} is not a whole number")
        clamped, message = _clamp(int(value), param, value)
        return int(clamped), message
    if kind == "bool":
        if not isinstance(value, bool):
            raise ValueRefused(f"{value!r} is not true or false")
        return value, None
    if kind == "color":
        rgba = parse_color(value)
        clamped_rgba = tuple(min(max(c, 0.0), 1.0) for c in rgba)
        if clamped_rgba != rgba:
            return clamped_rgba, f"{list(rgba)} has channels outside [0, 1]: clamped to {list(clamped_rgba)}"
        return rgba, None
    if kind == "enum":
        if not isinstance(value, str) or value not in param.choices:
            raise ValueRefused(f"{value!r} is not one of {', '.join(param.choices)}")
        return value, None
    if kind == "texture":
        if not isinstance(value, str):
            raise ValueRefused(f"{value!r} is not an asset name")
        return value, None
    raise ValueRefused(f"unknown parameter type {kind!r}")


def coerce_params(spec: EffectSpec, values: dict[str, Any], where: str = "") -> tuple[dict[str, Any], list[str]]:
    """Every parameter of ``spec`` with a usable value, and the messages for the user.

    ``where`` prefixes each message (e.g. ``"bunny.s25d: materials.fur"``). ``values`` is
    never modified.
    """
    prefix = f"{where}: " if where else ""
    resolved = spec.defaults()
    messages: list[str] = []
    for param in spec.parameters:
        if param.name not in values:
            continue
        try:
            value, message = coerce_value(param, values[param.name])
        except ValueRefused as refused:
            messages.append(f"{prefix}params.{param.name}: {refused}: refused, using the default {param.default!r}")
            continue
        if message:
            messages.append(f"{prefix}params.{param.name}: {message}")
        resolved[param.name] = value
    declared = {param.name for param in spec.parameters}
    for name in values:
        if name not in declared:
            messages.append(f"{prefix}params.{name}: not a parameter of {spec.id} {spec.version}: ignored (kept on save)")
    return resolved, messages


def uniform_value(param: Param, value: Any) -> Any:
    """The value of uniform ``p_<name>``: enum -> index, bool -> int, colour -> 4 floats.

    Texture values are returned as they are (the renderer binds the asset or the default).
    """
    if param.type == "enum":
        return param.choices.index(value)
    if param.type == "bool":
        return int(bool(value))
    if param.type == "color":
        return tuple(float(c) for c in parse_color(value))
    return value


def _param_problems(param: Param, spec: EffectSpec) -> list[str]:
    where = f"parameters.{param.name}"
    if param.type not in PARAM_TYPES:
        return [f"{where}: type {param.type!r} is not one of {', '.join(PARAM_TYPES)}"]
    problems = []
    if param.type in ("float", "int"):
        for bound in ("min", "max"):
            if getattr(param, bound) is None or not _is_number(getattr(param, bound)):
                problems.append(f"{where}: {bound} must be a number")
        if problems:
            return problems
        assert param.min is not None and param.max is not None  # checked just above
        if param.min > param.max:
            problems.append(f"{where}: min {param.min} is greater than max {param.max}")
        if param.step is not None and (not _is_number(param.step) or param.step <= 0):
            problems.append(f"{where}: step must be a positive number")
    if param.type == "enum":
        if not param.choices or not all(isinstance(c, str) and c for c in param.choices):
            problems.append(f"{where}: choices must be non-empty strings")
        elif len(set(param.choices)) != len(param.choices):
            problems.append(f"{where}: choices repeat")
    if param.type == "texture" and param.default == "":
        png = spec.textures.get(param.name)
        if not isinstance(png, bytes) or not png.startswith(PNG_MAGIC):
            problems.append(f"{where}: default '' needs a built-in PNG in textures[{param.name!r}]")
    if problems:
        return problems
    try:
        value, message = coerce_value(param, param.default)
    except ValueRefused as refused:
        return [f"{where}: default {refused}"]
    if message:
        problems.append(f"{where}: default {message}")
    return problems


def albedo_problems(spec: EffectSpec) -> list[str]:
    """What is wrong with ``spec.albedo``: a colour parameter's name, or GLSL defining effect_albedo."""
    if not isinstance(spec.albedo, str):
        return [f"albedo {spec.albedo!r} must be a colour parameter's name or GLSL"]
    if not spec.albedo:
        return []
    if spec.albedo.isidentifier():
        param = next((p for p in spec.parameters if isinstance(p, Param) and p.name == spec.albedo), None)
        if param is None or param.type != "color":
            return [f"albedo {spec.albedo!r} must name a colour parameter, or be GLSL defining vec4 effect_albedo(S25DSurface s)"]
        return []
    if "effect_albedo" not in spec.albedo:
        return ["albedo GLSL must define vec4 effect_albedo(S25DSurface s)"]
    return []


def alpha_problems(spec: EffectSpec) -> list[str]:
    """What is wrong with ``spec.alpha``: empty, "1", or a colour parameter's name."""
    if spec.alpha in ("", "1"):
        return []
    param = next((p for p in spec.parameters if isinstance(p, Param) and p.name == spec.alpha), None)
    if not isinstance(spec.alpha, str) or param is None or param.type != "color":
        return [f"alpha {spec.alpha!r} must be \"1\" (always opaque), a colour parameter's name, or empty (unknown)"]
    return []


def _fallback_problems(preset: Preset) -> list[str]:
    where = f"presets.{preset.id}.fallback"
    try:
        rgba = parse_color(preset.fallback)
    except ValueRefused as refused:
        return [f"{where}: {refused}"]
    return [] if all(0.0 <= c <= 1.0 for c in rgba) else [f"{where}: {list(rgba)} has channels outside [0, 1]"]


def schema_problems(spec: EffectSpec) -> list[str]:
    """Everything wrong with what an effect declares (empty when it is valid)."""
    problems: list[str] = []
    if not isinstance(spec, EffectSpec):
        return [f"{spec!r} is not an EffectSpec"]
    if not isinstance(spec.id, str) or not ID_PATTERN.match(spec.id):
        problems.append(f"id {spec.id!r} is not 'namespace.name' (lower case letters, digits, '_' or '-')")
    if not isinstance(spec.version, str) or not SEMVER_PATTERN.match(spec.version):
        problems.append(f"version {spec.version!r} is not SemVer (e.g. '1.0.0')")
    if not isinstance(spec.api_version, int) or not 1 <= spec.api_version <= HOST_API_VERSION:
        problems.append(f"api_version {spec.api_version!r} is not supported (this host: 1..{HOST_API_VERSION})")
    if not isinstance(spec.name, str) or not spec.name.strip():
        problems.append("name is empty")
    if not spec.solid and "effect_sphere" not in spec.sphere_glsl:
        problems.append("sphere_glsl must define vec4 effect_sphere(vec3 n, vec3 v)")
    if spec.surface_glsl and "effect_surface" not in spec.surface_glsl:
        problems.append("surface_glsl must define vec4 effect_surface(vec4 lit, S25DSurface s)")
    if spec.geometry_glsl and "effect_geometry" not in spec.geometry_glsl:
        problems.append("geometry_glsl must define void effect_geometry(S25DGrid g)")
    if spec.geometry_reach:
        reach = next((param for param in spec.parameters if isinstance(param, Param) and param.name == spec.geometry_reach), None)
        if not spec.geometry_glsl:
            problems.append(f"geometry_reach {spec.geometry_reach!r}: the effect has no geometry_glsl")
        elif reach is None or reach.type != "float":
            problems.append(f"geometry_reach {spec.geometry_reach!r} must name a float parameter (model units)")
    problems.extend(albedo_problems(spec))
    problems.extend(alpha_problems(spec))
    if len(spec.parameters) > MAX_PARAMETERS:
        problems.append(f"parameters: {len(spec.parameters)} declared, at most {MAX_PARAMETERS}")
    seen: set[str] = set()
    for index, param in enumerate(spec.parameters):
        if not isinstance(param, Param):
            problems.append(f"parameters[{index}]: {param!r} is not a Param")
            continue
        if not isinstance(param.name, str) or not GLSL_NAME_PATTERN.match(param.name):
            problems.append(f"parameters[{index}]: name {param.name!r} is not a GLSL identifier (letters, digits, single '_')")
            continue
        if param.name in seen:
            problems.append(f"parameters[{index}]: name {param.name!r} is declared twice")
        seen.add(param.name)
        problems.extend(_param_problems(param, spec))
    preset_ids: set[str] = set()
    for preset in spec.presets:
        if preset.id in preset_ids or not preset.id:
            problems.append(f"presets.{preset.id!r}: id is empty or repeated")
        preset_ids.add(preset.id)
        if problems:
            continue
        _, messages = coerce_params(spec, preset.params, f"presets.{preset.id}")
        problems.extend(messages)
        if preset.fallback is not None:
            problems.extend(_fallback_problems(preset))
    return problems


@dataclass
class ResolvedMaterial:
    """What the renderer draws for a material: its effect (None: use ``fallback``) and values."""

    spec: EffectSpec | None
    values: dict[str, Any]
    fallback: tuple[float, float, float, float]
    messages: list[str] = field(default_factory=list)

    @property
    def key(self) -> tuple[str, str]:
        """(program key, values key): the program is cached by the first, the sphere by both."""
        if self.spec is None:
            return ("fallback", params_key({"fallback": list(self.fallback)}))
        return (self.spec.program_key(), params_key(self.values))


def resolve_material(material: Material, lookup: Callable[[str], EffectSpec | None], where: str = "") -> ResolvedMaterial:
    """Resolve a ``s25d.model.document.Material`` against the installed effects.

    An effect that is not installed gives a warning and the material's fallback colour;
    the material itself is never modified (it is saved back unchanged).
    """
    prefix = f"{where}: " if where else ""
    fallback = _rgba([float(c) for c in material.fallback])
    spec = lookup(material.effect)
    if spec is None:
        message = (f"{prefix}effect {material.effect!r} is not installed: "
                   f"drawn with the fallback colour, the material is kept as it is")
        return ResolvedMaterial(None, {}, fallback, [message])
    values, messages = coerce_params(spec, material.params, where)
    return ResolvedMaterial(spec, values, fallback, messages)


def material_messages(doc: Document, lookup: Callable[[str], EffectSpec | None], where: str = "") -> list[str]:
    """What a user should be told about a document's materials when it is opened: effects that
    are not installed (drawn in the fallback colour, kept on save), values clamped or refused."""
    prefix = f"{where}: " if where else ""
    messages: list[str] = []
    for material in doc.materials.values():
        messages.extend(resolve_material(material, lookup, f"{prefix}materials.{material.id}").messages)
    return messages
