"""``s25d effects [--json] [--check [ID ...]]``: the installed shading effects, or a check of them.

The listing gives id, version, package and parameters; disabled plugins and effects are
listed on stderr (one line each, naming the plugin and the fault) and the exit code is 0 as
long as the listing itself worked.

``--check`` is a gate a plugin's CI can run: it compiles every effect (or the ones named) in
the renderer's own programs and draws a test sphere of each (headless GL context), prints
``ID VERSION: ok`` or ``ID VERSION: FAILED`` per effect on stdout and each fault as one line
on stderr, and exits 1 if anything failed: an effect, a plugin that did not load (when no id
is named), or a named id that is not installed. Otherwise it exits 0.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from typing import Any

from s25d.effects.spec import EffectSpec, Param
from s25d.plugin_host.manager import EffectRegistry, load_effects

PLUGIN_FAULT = re.compile(r"^plugin '[^']*'(?: \([^)]*\))?: disabled: ")
"""A report line about a whole plugin (it did not load, its hook raised), not one effect."""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "effects",
        help="list the installed shading effects",
        description="List the installed shading effects with id, version, source package and parameters. "
        "Plugins that failed to load are reported on stderr.",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON list of objects instead of text")
    parser.add_argument("--check", nargs="*", metavar="ID", default=None,
                        help="compile and draw a test sphere of every effect, or of the ones named (needs OpenGL 4.2 "
                        "through EGL); prints 'ok' per effect, exits 1 on any failure")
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
    registry = load_effects()
    if args.check is not None:
        return check(registry, args.check, args.json)
    if args.json:
        print(json.dumps([effect_json(spec) for spec in registry.all()], indent=2))
    else:
        print("\n".join(effect_text(spec) for spec in registry.all()) if len(registry) else "no effects installed")
    for line in registry.report:
        print(f"s25d: {line}", file=sys.stderr)
    return 0


def check(registry: EffectRegistry, ids: list[str], as_json: bool = False) -> int:
    """Compile and draw each effect (all, or ``ids``); one result line each; 1 if any failed."""
    from s25d.render.context import headless_context
    from s25d.render.effect_check import check_effect

    if ids:
        missing = [effect_id for effect_id in ids if effect_id not in registry]
        report = [line for line in registry.report if any(repr(effect_id) in line for effect_id in ids)
                  or (missing and PLUGIN_FAULT.search(line))]  # a plugin that did not load may hold a missing id
        report += [f"effects --check: no effect {effect_id!r} is installed" for effect_id in missing
                   if not any(repr(effect_id) in line for line in report)]
        specs = [spec for spec in (registry.get(effect_id) for effect_id in dict.fromkeys(ids)) if spec is not None]
    else:
        report, missing, specs = list(registry.report), [], registry.all()
    headless_context()
    results = [(spec, check_effect(spec)) for spec in specs]
    ok = not report and not missing and all(fault is None for _, fault in results)
    if as_json:
        print(json.dumps({"ok": ok,
                          "effects": [{"id": spec.id, "version": spec.version, "package": spec.package,
                                       "entry_point": spec.source_label, "ok": fault is None, "error": fault}
                                      for spec, fault in results],
                          "report": report}, indent=2))
    else:
        for spec, fault in results:
            print(f"{spec.id} {spec.version}: {'ok' if fault is None else 'FAILED'}")
        for effect_id in missing:
            print(f"{effect_id}: FAILED")
    for line in report + [fault for _, fault in results if fault is not None]:
        print(f"s25d: {line}", file=sys.stderr)
    return 0 if ok else 1
