"""``s25d plugin new NAME``: a new effect plugin package, ready to install, check and test.

It writes ``NAME/`` from the template in ``samples/plugin_template`` (installed with s25d):
``pyproject.toml`` (entry point and package data), the effect module and its GLSL, a README
and ``tests/test_effect.py``. The effect id is ``NAME.EFFECT``: its namespace is the
distribution's name, as the plugin host requires (docs/PLUGINS.md, "Who owns an effect id").
``pip install -e NAME && s25d effects --check NAME.EFFECT`` prints ``ok`` as it comes.
"""
from __future__ import annotations

import argparse
import re
from dataclasses import dataclass
from pathlib import Path
from string import Template

from s25d.errors import S25DError
from s25d.plugin_host.manager import normalized_name
from s25d.resources import samples

DIST_NAME = re.compile(r"^[A-Za-z0-9](?:[A-Za-z0-9._-]*[A-Za-z0-9])?$")  # PEP 508 project names
TEMPLATE = "plugin_template"
# template file -> the file it becomes ({module}, {effect} filled in)
TEMPLATE_FILES = {
    "pyproject.toml.tmpl": "pyproject.toml",
    "README.md.tmpl": "README.md",
    "package/__init__.py.tmpl": "{module}/__init__.py",
    "package/effect.glsl.tmpl": "{module}/{effect}.glsl",
    "tests/test_effect.py.tmpl": "tests/test_effect.py",
}


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("plugin", help="make a new effect plugin package",
                                   description="Tools for effect plugin authors.")
    commands = parser.add_subparsers(dest="plugin_command", metavar="COMMAND", required=True)
    new = commands.add_parser(
        "new", help="write a new effect plugin package from the template",
        description="Write NAME/ (pyproject.toml, the effect module and its GLSL, a README, a pytest file): "
        "an effect plugin that installs with pip and passes s25d effects --check.",
    )
    new.add_argument("name", metavar="NAME", help="the distribution name, e.g. s25d-glow (the effect id is NAME.glow)")
    new.add_argument("--dir", default=".", metavar="DIR", help="the folder to create NAME/ in (default: the current one)")
    new.set_defaults(func=run_new)


@dataclass(frozen=True)
class PluginNames:
    """The names a new plugin is written with, all derived from its distribution name."""

    dist: str
    namespace: str
    module: str
    effect: str

    @property
    def effect_id(self) -> str:
        return f"{self.namespace}.{self.effect}"

    @property
    def title(self) -> str:
        return self.effect.replace("_", " ").capitalize()

    def substitutions(self) -> dict[str, str]:
        return {"dist": self.dist, "namespace": self.namespace, "module": self.module, "effect": self.effect,
                "effect_id": self.effect_id, "entry_point": self.effect, "title": self.title}


def plugin_names(dist: str) -> PluginNames:
    """Names for distribution ``dist``: ``s25d-glow`` -> module ``s25d_glow``, effect ``glow``,
    id ``s25d-glow.glow``; S25DError for a name pip would not accept."""
    if not DIST_NAME.match(dist):
        raise S25DError(f"plugin new: {dist!r} is not a distribution name (letters, digits, '-', '_', '.')")
    namespace = normalized_name(dist)
    module = namespace.replace("-", "_")
    if not module[0].isalpha():
        module = f"s25d_{module}"  # an import name starts with a letter
    effect = module.removeprefix("s25d_") or module
    if not effect[0].isalpha():
        effect = f"effect_{effect}"
    return PluginNames(dist, namespace, module, effect)


def write_plugin(dist: str, parent: Path) -> tuple[Path, PluginNames]:
    """Write the package of a new plugin into ``parent/dist``; S25DError if that exists."""
    names = plugin_names(dist)
    root = parent / dist
    if root.exists():
        raise S25DError(f"plugin new: {root}: already exists")
    template = samples().joinpath(TEMPLATE)
    files = {target.format(module=names.module, effect=names.effect):
             Template(template.joinpath(source).read_text(encoding="utf-8")).substitute(names.substitutions())
             for source, target in TEMPLATE_FILES.items()}
    try:
        for relpath, text in files.items():
            path = root / relpath
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
    except OSError as error:
        raise S25DError(f"plugin new: {root}: cannot write: {error.strerror or error}") from None
    return root, names


def run_new(args: argparse.Namespace) -> int:
    root, names = write_plugin(args.name, Path(args.dir))
    print(f"wrote {root}/ with the effect {names.effect_id}; next:\n"
          f"    pip install -e {root}\n"
          f"    s25d effects --check {names.effect_id}\n"
          f"    pytest {root / 'tests'}")
    return 0
