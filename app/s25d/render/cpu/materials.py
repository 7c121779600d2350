"""Which effect and parameter values shade each shape: the document's materials resolved.

Values go through ``s25d.effects.params.resolve_material`` (checked and clamped), once per
material per frame. A shape with no material, or whose material names a solid effect, is
drawn solid in its fill colour (the paper's fast path; a solid material's explicit ``color``
wins); a material whose effect is not installed is drawn solid in its fallback colour.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

from s25d.effects.params import ResolvedMaterial, resolve_material
from s25d.effects.spec import EffectSpec
from s25d.model.document import Document, Material
from s25d.model.view import ShapeAt, ViewAt

RGBA = tuple[float, float, float, float]


class EffectSource(Protocol):
    """Installed effects by id: a plugin registry, or the renderer's ``EffectTable``."""

    def get(self, effect_id: str) -> EffectSpec | None: ...


@dataclass
class Shading:
    """How one shape is shaded: its material (None: solid), effect, values and solid colour."""

    material: Material | None
    effect: EffectSpec | None
    values: dict[str, Any] = field(default_factory=dict)
    color: RGBA = (0.8, 0.8, 0.8, 1.0)

    @property
    def shaded(self) -> bool:
        return self.effect is not None and not self.effect.solid and bool(self.effect.sphere_glsl)


class MaterialResolver:
    """Resolves each material of a document once per frame (``resolve`` per shape).

    ``cache`` (kept by the renderer from frame to frame) saves checking and clamping the
    parameters of a material again while it, its parameters and its installed effect are
    what they were: each frame then compares them instead (the parameters by value, so an
    edit in place is seen)."""

    def __init__(self, doc: Document, effects: EffectSource, cache: dict[str, tuple] | None = None) -> None:
        self.doc = doc
        self.effects = effects
        self._resolved: dict[str, ResolvedMaterial] = {}
        self._cache = cache

    def _material(self, material: Material) -> ResolvedMaterial:
        resolved = self._resolved.get(material.id)
        if resolved is None:
            spec = self.effects.get(material.effect)
            kept = self._cache.get(material.id) if self._cache is not None else None
            if (kept is not None and kept[0] is material and kept[1] is spec and kept[2] == material.effect
                    and kept[3] == material.fallback and kept[4] == material.params):
                resolved = kept[5]
            else:
                resolved = resolve_material(material, lambda _effect: spec, f"materials.{material.id}")
                if self._cache is not None:
                    if len(self._cache) > 256:  # materials of documents long closed
                        self._cache.clear()
                    self._cache[material.id] = (material, spec, material.effect, copy.deepcopy(material.fallback),
                                                copy.deepcopy(material.params), resolved)
            self._resolved[material.id] = resolved
        return resolved

    def resolve(self, shape: ShapeAt) -> Shading:
        fill: RGBA = tuple(map(float, shape.fill))  # type: ignore[assignment]
        material = self.doc.materials.get(shape.material) if shape.material else None
        if material is None:
            return Shading(None, None, {}, fill)
        resolved = self._material(material)
        if resolved.spec is None:
            return Shading(material, None, {}, resolved.fallback)
        color = fill
        if resolved.spec.solid and "color" in material.params and "color" in resolved.values:
            color = tuple(map(float, resolved.values["color"]))[:4]  # type: ignore[assignment]
        return Shading(material, resolved.spec, resolved.values, color)


def with_effect_everywhere(doc: Document, view: ViewAt, effect_id: str) -> tuple[Document, ViewAt]:
    """A copy of ``doc`` and ``view`` where every fill shape uses ``effect_id``'s default material."""
    material_id = f"__all__{effect_id}"
    doc = copy.copy(doc)
    doc.materials = dict(doc.materials)
    doc.materials[material_id] = Material(material_id, effect_id, name=f"{effect_id} (default)")
    shapes = [replace(shape, material=material_id) if shape.kind == "fill" else shape for shape in view.shapes]
    return doc, ViewAt(view.pitch, view.yaw, shapes)
