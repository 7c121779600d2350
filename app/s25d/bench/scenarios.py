"""The documents and camera paths the benchmark times (pure model code, no GL).

Table I of the paper has two halves: (a) every shape with one effect, (b) k shapes shaded
and the others solid. Both are built here as copies of the user's document whose fill
parts get a default material of the effect under test; the orbit gives every frame a new
orientation, so every frame re-interpolates the model as it does while a user turns it.
"""
from __future__ import annotations

import copy
import math
import random
from collections.abc import Iterator, Sequence

from s25d.effects.spec import EffectSpec
from s25d.model.document import Document, Material, Part

SHADED_COUNTS = (0, 1, 2, 5, 10, 15, 17)
ORBIT_PITCH_DEG = 20.0
PHONG = "s25d.phong"
SOLID = "s25d.solid"
MIXED_EFFECTS = ("s25d.phong", "s25d.cartoon", "s25d.gooch", "s25d.hatch_object", "s25d.envmap", "s25d.fur")


def fill_parts(doc: Document) -> list[Part]:
    """The parts a material shades: visible fills (strokes are drawn as strokes)."""
    return [part for part in doc.parts if part.kind == "fill" and not part.hidden]


def default_material(spec: EffectSpec) -> Material:
    """The material a user gets when picking the effect: every parameter at its default."""
    return Material(
        id=f"bench.{spec.id}",
        effect=spec.id,
        name=f"{spec.name} (defaults)",
        params=spec.defaults(),
        effect_version=spec.version,
    )


def _assign(part: Part, material_id: str | None) -> None:
    part.material = material_id
    for view in part.views.values():
        view.material = None


def with_effect_everywhere(doc: Document, spec: EffectSpec) -> Document:
    """A copy of ``doc`` whose every fill part uses ``spec``'s default material."""
    variant = copy.deepcopy(doc)
    material = default_material(spec)
    variant.materials = {material.id: material}
    for part in fill_parts(variant):
        _assign(part, material.id)
    return variant


def shading_order(doc: Document, seed: int = 0) -> list[str]:
    """A fixed random order of the fill parts; the first k are the shaded ones for count k.

    Nested sets (the parts shaded at k are shaded at every larger k) make the rows of
    Table I (b) comparable; a fixed seed makes them repeatable.
    """
    ids = [part.id for part in fill_parts(doc)]
    random.Random(seed).shuffle(ids)
    return ids


def with_shaded_parts(doc: Document, specs: Sequence[EffectSpec], count: int, seed: int = 0) -> Document:
    """A copy of ``doc`` with ``count`` fill parts shaded and the others solid (their fill colour).

    The shaded parts cycle through ``specs`` in a seeded random order (one spec: all
    shaded parts use it, as Table I (b) with Phong).
    """
    variant = copy.deepcopy(doc)
    materials = [default_material(spec) for spec in specs]
    variant.materials = {material.id: material for material in materials}
    shaded = set(shading_order(variant, seed)[:count])
    rng = random.Random(seed + 1)
    for part in fill_parts(variant):
        _assign(part, rng.choice(materials).id if part.id in shaded else None)
    return variant


def shaded_counts(doc: Document) -> list[int]:
    """Table I (b)'s counts 0, 1, 2, 5, 10, 15, 17, clipped to the model's fill parts."""
    available = len(fill_parts(doc))
    counts = sorted({min(count, available) for count in SHADED_COUNTS})
    return counts


def orbit(frames: int, phase: float = 0.0) -> Iterator[tuple[float, float]]:
    """(pitch, yaw) in degrees for ``frames`` frames: a full turn in yaw, pitch swinging ±20°.

    ``phase`` (in turns) shifts the start so that two runs never share an orientation and
    no interpolation result can come from a cache.
    """
    for index in range(frames):
        turn = index / max(frames, 1) + phase
        yaw = (turn * 360.0 + 180.0) % 360.0 - 180.0
        pitch = ORBIT_PITCH_DEG * math.sin(2.0 * math.pi * turn * 2.0)
        yield pitch, yaw


def with_shadow_light(doc: Document) -> Document:
    """``doc`` with its first light casting shadows and no other light casting them (the
    shadow rows: one shadow-casting light)."""
    from dataclasses import replace

    lights = [replace(light, cast_shadows=index == 0) for index, light in enumerate(doc.lights)]
    return replace(doc, lights=lights)
