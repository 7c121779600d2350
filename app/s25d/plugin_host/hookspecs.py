"""The hooks an s25d plugin may implement (pluggy project ``s25d``).

A plugin is a module (or any object) exposed through the ``s25d`` entry point group,
whose functions are marked with ``hookimpl``::

    from s25d.plugin_host import hookimpl

    @hookimpl
    def s25d_register_effects():
        return [EffectSpec(...)]

Hooks are few and declarative: they return data, the host does the rest. Every hook
here has a section in docs/PLUGINS.md and a test (tests/plugin_host/test_hookspecs_documented.py).
"""
from __future__ import annotations

import pluggy

from s25d.effects.spec import EffectSpec

PROJECT_NAME = "s25d"
ENTRY_POINT_GROUP = "s25d"

hookspec = pluggy.HookspecMarker(PROJECT_NAME)
hookimpl = pluggy.HookimplMarker(PROJECT_NAME)


@hookspec
def s25d_register_effects() -> list[EffectSpec]:
    """Return the shading effects this plugin provides.

    Called once per plugin when s25d starts. Each ``EffectSpec`` declares a stable id
    (``namespace.name``, the namespace being this plugin's distribution name), a SemVer version, a display name, a typed parameter schema, the GLSL
    of its proxy-sphere pass (``vec4 effect_sphere(vec3 n, vec3 v)``), optionally a surface
    snippet and a geometry snippet, and its preset materials. The host validates the schema
    and compiles the GLSL; an effect that fails is disabled and reported, the others load.
    A hook that raises disables this plugin only.
    """
    raise NotImplementedError  # a specification: pluggy calls the plugins' implementations
