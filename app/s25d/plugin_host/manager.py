"""Load effect plugins through pluggy, each one isolated, and report what failed.

Every entry point of the group ``s25d`` is loaded inside its own try (the built-ins in
``s25d_effects`` come through the very same group). Then each plugin's hook is called on
its own, each returned effect's schema is validated and, when the caller gives a GLSL
check (the renderer's, which needs a current GL context), its snippets are compiled in a
scratch program. Whatever fails is disabled and listed in ``EffectRegistry.report``, one
line naming the plugin and the file and line of the fault (in the plugin's own files, never
in importlib's or s25d's); startup never aborts.

Who owns an effect id is decided by the id alone, never by load order: the part before the
first dot (the *namespace*) must be the name of the distribution that provides it (compared
as PEP 503 normalises names, so ``s25d_posterize.x`` and ``s25d-posterize.x`` both belong to
``s25d-posterize``); a plugin object given directly (``plugins=``) owns its given name.
Installed distributions have distinct names, so no plugin can take an id another one
provides, and the ``s25d.`` ids of the built-ins are the s25d distribution's alone. Should
two entry points of one distribution provide the same id, both are refused (one line names
both) until one is removed: a file never silently changes which code renders it. Preset ids
carry the same namespace.

``S25D_DISABLE_PLUGINS`` (``s25d --no-plugins`` sets it to ``third-party``):

* unset, ``""`` or ``0``: load every plugin;
* ``third-party`` (also ``1``, ``true``, ``yes``): only the plugins of the s25d
  distribution itself (the built-in effects). Tests set this: they never autoload
  third-party plugins;
* ``all``: no plugin at all (every material is drawn with its fallback colour);
* anything else: a comma-separated list of entry point names or distribution names to skip.
"""
from __future__ import annotations

import importlib.util
import inspect
import os
import re
import traceback
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

import pluggy

import s25d
from s25d.effects.params import schema_problems
from s25d.effects.spec import EffectSpec
from s25d.errors import S25DError
from s25d.plugin_host import hookspecs

BUILTIN_DISTRIBUTION = "s25d"
DISABLE_ENV = "S25D_DISABLE_PLUGINS"
DIRECT_PACKAGE = "(direct)"

GLSLCheck = Callable[[EffectSpec], None]
"""Compiles an effect's snippets; raises S25DError (ShaderCompileError) with file:line."""


@dataclass
class PluginRecord:
    """One loaded (or failed) plugin: its entry point, distribution and effects."""

    name: str
    package: str
    version: str
    effects: list[str] = field(default_factory=list)
    error: str | None = None
    roots: list[Path] = field(default_factory=list)
    """The plugin's own files (its top-level package folder or module): fault locations."""

    @property
    def label(self) -> str:
        return plugin_label(self.name, self.package, self.version)

    @property
    def namespace(self) -> str:
        """The namespace its effect ids must start with (see the module docstring)."""
        return normalized_name(self.name if self.package == DIRECT_PACKAGE else self.package)


def plugin_label(entry_point: str, package: str, version: str = "") -> str:
    """``plugin 'posterize' (s25d-posterize 1.0.0)``: how every report line names a plugin."""
    if package in (DIRECT_PACKAGE, ""):
        return f"plugin '{entry_point}'"
    return f"plugin '{entry_point}' ({package} {version})" if version else f"plugin '{entry_point}' ({package})"


def effect_fault(spec: EffectSpec, reason: str, problem: str = "does not compile") -> str:
    """One line for an effect that cannot be drawn: the plugin, the effect, what is wrong and
    why (for GLSL: ``acme.x: x.glsl:LINE: the compiler's message``)."""
    label = plugin_label(spec.source_label or "?", spec.package, spec.package_version)
    return f"{label}: effect {spec.id!r} {problem}: {reason}"


def normalized_name(name: str) -> str:
    """A distribution name as PEP 503 compares them: lower case, runs of ``-_.`` as one ``-``."""
    return re.sub(r"[-_.]+", "-", name).lower()


def id_namespace(effect_id: str) -> str:
    """The normalised namespace of an effect or preset id (the part before the first dot)."""
    return normalized_name(effect_id.split(".", 1)[0])


class EffectRegistry:
    """The effects that loaded, by id, and a report of what was disabled."""

    def __init__(self) -> None:
        self._effects: dict[str, EffectSpec] = {}
        self._contested: dict[str, str] = {}  # id -> the first plugin that provided it, both refused
        self.plugins: list[PluginRecord] = []
        self.report: list[str] = []

    def get(self, effect_id: str) -> EffectSpec | None:
        """The effect with this id, or None when it is not installed (or was disabled)."""
        return self._effects.get(effect_id)

    def all(self) -> list[EffectSpec]:
        """Every usable effect, in load order (built-ins first)."""
        return list(self._effects.values())

    def __contains__(self, effect_id: object) -> bool:
        return effect_id in self._effects

    def __iter__(self) -> Iterator[EffectSpec]:
        return iter(self.all())

    def __len__(self) -> int:
        return len(self._effects)

    def add(self, spec: EffectSpec, record: PluginRecord, where: str = "") -> None:
        """Validate and add one effect; a problem disables it with a line in the report.

        ``where`` (``module.py:LINE`` of the hook that returned it) ends the report line.
        An id outside the plugin's namespace is refused; an id two plugins provide is
        refused for both (a built-in keeps its own), see the module docstring.
        """
        problems = schema_problems(spec) or _ownership_problems(spec, record)
        effect_id = getattr(spec, "id", "?")
        suffix = f" ({where})" if where else ""
        if not problems and (effect_id in self._effects or effect_id in self._contested):
            self._refuse_clash(spec, record, suffix)
            return
        if problems:
            self.report.append(f"{record.label}: effect {effect_id!r} disabled: {'; '.join(problems)}{suffix}")
            return
        spec.package = record.package
        spec.package_version = record.version
        spec.source_label = record.name
        self._effects[spec.id] = spec
        record.effects.append(spec.id)

    def _refuse_clash(self, spec: EffectSpec, record: PluginRecord, suffix: str) -> None:
        """Two plugins provide one id: refuse both, naming both; a built-in keeps its own."""
        other = self._effects.get(spec.id)
        first = self._contested[spec.id] if other is None else \
            plugin_label(other.source_label, other.package, other.package_version)
        if other is not None and other.package == BUILTIN_DISTRIBUTION:
            outcome = " (the built-in is kept)"
        else:
            outcome = ": both are refused until one is removed"
            if other is not None:
                self._remove(spec.id)
                self._contested[spec.id] = first
        self.report.append(f"{record.label}: effect {spec.id!r} disabled: id {spec.id!r} is provided by {first} "
                           f"and {record.label}{outcome}{suffix}")

    def _remove(self, effect_id: str) -> EffectSpec | None:
        """Remove an effect from the registry and its plugin's list; the caller says why."""
        spec = self._effects.pop(effect_id, None)
        for record in self.plugins:
            if effect_id in record.effects:
                record.effects.remove(effect_id)
        return spec

    def disable(self, effect_id: str, reason: str) -> None:
        """Remove an effect (e.g. its GLSL did not compile) and say why in the report."""
        spec = self._remove(effect_id)
        if spec is not None:
            label = plugin_label(spec.source_label, spec.package, spec.package_version)
            self.report.append(f"{label}: effect {effect_id!r} disabled: {reason}")

    def check_glsl(self, check: GLSLCheck) -> None:
        """Compile every effect's GLSL with ``check``; disable those that fail."""
        for spec in self.all():
            try:
                check(spec)
            except S25DError as error:
                self.disable(spec.id, str(error).splitlines()[0])


def disabled_setting(value: str | None = None) -> str:
    """The normalised S25D_DISABLE_PLUGINS value: "", "third-party", "all" or a name list."""
    raw = (os.environ.get(DISABLE_ENV, "") if value is None else value).strip()
    if raw.lower() in ("", "0", "false", "no", "none"):
        return ""
    if raw.lower() in ("1", "true", "yes", "third-party"):
        return "third-party"
    return "all" if raw.lower() == "all" else raw


def _skipped(setting: str, name: str, package: str) -> bool:
    if setting == "":
        return False
    if setting == "all":
        return True
    if setting == "third-party":
        return package != BUILTIN_DISTRIBUTION
    names = {item.strip() for item in setting.split(",") if item.strip()}
    return name in names or package in names


def _ownership_problems(spec: EffectSpec, record: PluginRecord) -> list[str]:
    """Ids (the effect's and its presets') outside the plugin's namespace."""
    namespace = record.namespace
    whose = f"plugin {record.name!r}" if record.package == DIRECT_PACKAGE else f"distribution {record.package}"
    problems = []
    for kind, item_id in [("id", spec.id)] + [(f"presets.{preset.id!r}: id", preset.id) for preset in spec.presets]:
        if id_namespace(item_id) != namespace:
            problems.append(f"{kind} {item_id!r} must start with {namespace + '.'!r}, the namespace of {whose} "
                            "(an effect id belongs to the distribution that provides it)")
    return problems


_HOST_FILES = [Path(s25d.__file__).resolve().parent, Path(pluggy.__file__).resolve().parent,
               Path(importlib.util.__file__).resolve().parent]


def _under(path: Path, roots: Iterable[Path]) -> Path | None:
    """The root that holds ``path`` (a folder above it, or the very file), or None."""
    for root in roots:
        if path == root or root in path.parents:
            return root
    return None


def _shown(filename: str, roots: list[Path]) -> str:
    """A file as a report names it: relative to the folder above the plugin's root
    (``s25d_posterize/__init__.py``), else its base name."""
    path = Path(filename).resolve()
    root = _under(path, roots)
    return str(path.relative_to(root.parent)) if root is not None else os.path.basename(filename)


def _fault_location(error: BaseException, roots: list[Path] | None = None, fallback: str = "") -> str:
    """``file.py:LINE`` of the fault, in the plugin's own files where the traceback passes
    through them, else the innermost frame outside importlib, pluggy and s25d, else
    ``fallback`` (where the hook is defined, say)."""
    roots = roots or []
    if isinstance(error, SyntaxError) and error.filename and not error.filename.startswith("<"):
        return f"{_shown(error.filename, roots)}:{error.lineno}"
    frames = [frame for frame in traceback.extract_tb(error.__traceback__) if not frame.filename.startswith("<")]
    own = [frame for frame in frames if _under(Path(frame.filename).resolve(), roots)]
    foreign = [frame for frame in frames if not _under(Path(frame.filename).resolve(), _HOST_FILES)]
    chosen = (own or foreign)[-1] if own or foreign else None
    if chosen is None:
        return fallback or "?"
    return f"{_shown(chosen.filename, roots)}:{chosen.lineno}"


def _function_location(function: Callable, roots: list[Path] | None = None) -> str:
    """``file.py:LINE`` where a hook function is defined ("" when unknown)."""
    code = getattr(function, "__code__", None)
    return f"{_shown(code.co_filename, roots or [])}:{code.co_firstlineno}" if code is not None else ""


def _describe(error: BaseException, roots: list[Path] | None = None, fallback: str = "") -> str:
    text = str(error).splitlines()[0] if str(error) else ""
    where = _fault_location(error, roots, fallback)
    return f"{type(error).__name__}: {text} ({where})" if text else f"{type(error).__name__} ({where})"


def _entry_point_roots(ep: metadata.EntryPoint) -> list[Path]:
    """The files of the module an entry point names, found without importing it."""
    top = ep.module.split(".", 1)[0]
    try:
        found = importlib.util.find_spec(top)
    except (ImportError, ValueError):
        return []
    if found is None:
        return []
    if found.submodule_search_locations:
        return [Path(location).resolve() for location in found.submodule_search_locations]
    return [Path(found.origin).resolve()] if found.origin and os.path.isfile(found.origin) else []


def _object_roots(plugin: object) -> list[Path]:
    """The file that defines a plugin object given directly."""
    try:
        filename = inspect.getsourcefile(plugin if inspect.ismodule(plugin) else type(plugin))
    except TypeError:
        return []
    return [Path(filename).resolve()] if filename else []


def _load_error(error: BaseException, ep: metadata.EntryPoint | None, roots: list[Path]) -> str:
    """Why an entry point could not be loaded: a module it names that does not exist is said
    so, with the entry point; anything else with the file and line in the plugin."""
    if ep is None:
        return f"cannot load: {_describe(error, roots)}"
    named = f"entry point {ep.name} = {ep.value}"
    missing = getattr(error, "name", None) if isinstance(error, ModuleNotFoundError) else None
    if missing and (ep.module == missing or ep.module.startswith(missing + ".")):
        return f"cannot load: {named}: its module {missing!r} is not installed (is it listed in the package's packages?)"
    if isinstance(error, AttributeError) and not _under_any(error, roots):
        return f"cannot load: {named}: {str(error).splitlines()[0]}"
    return f"cannot load: {_describe(error, roots, named)}"


def _under_any(error: BaseException, roots: list[Path]) -> bool:
    """Whether the traceback of ``error`` passes through the plugin's own files."""
    return any(_under(Path(frame.filename).resolve(), roots) for frame in traceback.extract_tb(error.__traceback__)
               if not frame.filename.startswith("<"))


def _entry_points() -> list[metadata.EntryPoint]:
    """The ``s25d`` entry points of every installed distribution, built-ins first."""
    found = list(metadata.entry_points(group=hookspecs.ENTRY_POINT_GROUP))
    unique = {(ep.name, ep.value, _package_of(ep)[0]): ep for ep in found}
    return sorted(unique.values(), key=lambda ep: (_package_of(ep)[0] != BUILTIN_DISTRIBUTION, ep.name))


def _package_of(ep: Any) -> tuple[str, str]:
    dist = getattr(ep, "dist", None)
    if dist is None:
        return ("?", "?")
    return (dist.metadata["Name"] or "?", dist.version or "?")


def _call_hooks(pm: pluggy.PluginManager, records: dict[str, PluginRecord], registry: EffectRegistry) -> None:
    for impl in pm.hook.s25d_register_effects.get_hookimpls():
        record = records[impl.plugin_name]
        where = _function_location(impl.function, record.roots)
        try:
            specs = impl.function()
            if not isinstance(specs, (list, tuple)):
                raise TypeError(f"s25d_register_effects returned {type(specs).__name__}, not a list of EffectSpec")
        except (Exception, SystemExit) as error:  # noqa: BLE001 - a plugin's fault must not stop the host
            record.error = f"hook s25d_register_effects raised {_describe(error, record.roots, where)}"
            registry.report.append(f"{record.label}: disabled: {record.error}")
            continue
        for spec in specs:
            registry.add(spec, record, where)
    for record in records.values():
        if record.error is None and not record.effects and not any(record.label in line for line in registry.report):
            registry.report.append(f"{record.label}: provides no effect (is s25d_register_effects marked @hookimpl?)")


def _returning(plugin: object) -> Callable[[], object]:
    """A loader for a plugin object given directly (it is loaded already)."""
    return lambda: plugin


def load_effects(
    disable: str | None = None,
    glsl_check: GLSLCheck | None = None,
    plugins: Iterable[tuple[str, object]] = (),
) -> EffectRegistry:
    """Discover, load, validate (and with ``glsl_check``, compile) every effect plugin.

    ``disable`` overrides S25D_DISABLE_PLUGINS (see the module docstring). ``plugins``
    adds plugin objects directly, as ``(name, object)``, after the entry points; they are
    never skipped by ``disable`` (tests use them for plugins that are not installed).
    """
    setting = disabled_setting(disable)
    pm = pluggy.PluginManager(hookspecs.PROJECT_NAME)
    pm.add_hookspecs(hookspecs)
    registry = EffectRegistry()
    records: dict[str, PluginRecord] = {}
    candidates: list[tuple[str, str, str, metadata.EntryPoint | None, Callable[[], object]]] = []
    for entry in _entry_points():
        package, version = _package_of(entry)
        if not _skipped(setting, entry.name, package):
            candidates.append((entry.name, package, version, entry, entry.load))
    for name, plugin in plugins:
        candidates.append((name, DIRECT_PACKAGE, "", None, _returning(plugin)))
    for name, package, version, ep, load in candidates:
        record = PluginRecord(name, package, version)
        registry.plugins.append(record)
        if name in records:
            record.error = f"another plugin is already registered as {name!r}"
            registry.report.append(f"{record.label}: disabled: {record.error}")
            continue
        record.roots = _entry_point_roots(ep) if ep is not None else []
        try:
            plugin = load()
            if ep is None:
                record.roots = _object_roots(plugin)
            pm.register(plugin, name=name)
        except (Exception, SystemExit) as error:  # noqa: BLE001 - import errors, bad hookimpls, exit(): isolate
            record.error = _load_error(error, ep, record.roots)
            registry.report.append(f"{record.label}: disabled: {record.error}")
            continue
        records[name] = record
    _call_hooks(pm, records, registry)
    if glsl_check is not None:
        registry.check_glsl(glsl_check)
    return registry
