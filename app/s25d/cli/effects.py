"""``s25d effects [--json] [--check]``: the installed shading effects, versions, packages, parameters.

Disabled plugins and effects are listed on stderr (one line each, naming the plugin and
the fault); the exit code is 0 as long as the listing itself worked. ``--check`` also
compiles every effect's GLSL in the renderer's own programs (headless GL context) and
disables those that fail, so a plugin author sees ``acme.x: x.glsl:14: ...`` at once.
"""
from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from s25d.effects.spec import EffectSpec, Param
from s25d.plugin_host.manager import load_effects


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "effects",
        help="list the installed shading effects",
        description="List the installed shading effects with id, version, source package and parameters. "
        "Plugins that failed to load are reported on stderr.",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON list of objects instead of text")
    parser.add_argument("--check", action="store_true", help="compile every effect's GLSL (needs OpenGL 4.2 through EGL)")
    parser.set_defaults(func=run)


def _plain(value: Any) -> Any:
    return list(value) if isinstance(value, tuple) else value


def param_json(param: Param) -> dict[str, Any]:
    """One parameter as JSON: name, type, default, label, help and its type's constraints."""
    data: dict[str, Any] = {"name": param.name, "type": param.type, "default": _plain(param.default),
                            "label": param.label or param.name, "help": param.help}
    if param.type in ("float", "int"):
        data.update({"min": param.min, "max": param.max, "step": param.step})
    if param.type == "enum":
        data["choices"] = list(param.choices)
    return data


def effect_json(spec: EffectSpec) -> dict[str, Any]:
    """One effect as JSON (what ``s25d effects --json`` prints for it)."""
    return {
        "id": spec.id, "name": spec.name, "version": spec.version, "api_version": spec.api_version,
        "package": spec.package, "entry_point": spec.source_label, "description": spec.description,
        "animated": spec.animated, "stages": [stage for stage in ("sphere", "surface", "geometry")
                                              if getattr(spec, f"{stage}_glsl")],
        "parameters": [param_json(param) for param in spec.parameters],
        "presets": [{"id": preset.id, "name": preset.name} for preset in spec.presets],
    }


def _constraint(param: Param) -> str:
    if param.type in ("float", "int"):
        return f"[{param.min:g}, {param.max:g}]"
    if param.type == "enum":
        return "{" + ", ".join(param.choices) + "}"
    return ""


def effect_text(spec: EffectSpec) -> str:
    """One effect as a few lines of text: a header, then one line per parameter."""
    lines = [f"{spec.id} {spec.version}  {spec.name}  (package {spec.package}, entry point {spec.source_label})"]
    width = max((len(param.name) for param in spec.parameters), default=0)
    for param in spec.parameters:
        default = json.dumps(_plain(param.default))
        lines.append(f"    {param.name:<{width}}  {param.type:<7} {_constraint(param):<18} default {default}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    check = None
    if args.check:
        from s25d.render.context import headless_context

        from s25d.render.shaded_pass import renderer_glsl_check

        headless_context()
        check = renderer_glsl_check
    registry = load_effects(glsl_check=check)
    if args.json:
        print(json.dumps([effect_json(spec) for spec in registry.all()], indent=2))
    else:
        print("\n".join(effect_text(spec) for spec in registry.all()) if len(registry) else "no effects installed")
    for line in registry.report:
        print(f"s25d: {line}", file=sys.stderr)
    return 0
