"""Building GL programs from the shader tree (through the composer), cached by key.

A program is linked once per (stages, effect, defines) and kept until the renderer goes;
changing an effect's parameters only sets uniforms, it never recompiles.
"""
from __future__ import annotations

from collections.abc import Callable

from s25d.effects.spec import EffectSpec
from s25d.render.composer import compose_file
from s25d.render.gl.objects import Program
from s25d.render.gl.program import link_program
from s25d.resources import read_shader


def build_program(
    label: str,
    stages: dict[str, str],
    effect: EffectSpec | None = None,
    kinds: dict[str, tuple[str, ...]] | None = None,
    defines: dict[str, str] | None = None,
    loader: Callable[[str], str] = read_shader,
    feedback: list[str] | None = None,
) -> Program:
    """Link ``stages`` (kind -> shader path); effect code is spliced into the stages in ``kinds``."""
    sources = {}
    for kind, path in stages.items():
        wanted = (kinds or {}).get(kind, ())
        effects = [(effect, "")] if effect is not None and wanted else []
        sources[kind] = compose_file(path, loader, effects=effects, kinds=wanted, defines=defines)
    return Program(link_program(sources, label, feedback), label)


class ProgramCache:
    """Programs by key, built on first use, all released together."""

    def __init__(self) -> None:
        self._programs: dict[tuple, Program] = {}

    def get(self, key: tuple, build: Callable[[], Program]) -> Program:
        program = self._programs.get(key)
        if program is None:
            program = build()
            self._programs[key] = program
        return program

    def release(self) -> None:
        for program in self._programs.values():
            program.release()
        self._programs.clear()
