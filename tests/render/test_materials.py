"""MaterialResolver: materials resolved once, and again when they or their effect change."""
from __future__ import annotations

import numpy as np

from s25d.effects.spec import EffectSpec, Param
from s25d.model.document import Document, Material
from s25d.model.view import ShapeAt
from s25d.render.cpu.materials import MaterialResolver


def _spec(effect_id: str = "t.glow") -> EffectSpec:
    return EffectSpec(id=effect_id, name="Glow", version="1", sphere_glsl="vec3 s25d_sphere() { return vec3(1.0); }",
                      parameters=[Param("strength", "float", 0.5, min=0.0, max=1.0)])


def _shape(material: str) -> ShapeAt:
    return ShapeAt(part_id="p", paths=[np.zeros((3, 2))], closed=[True], material=material)


class Effects:
    def __init__(self, *specs: EffectSpec) -> None:
        self.specs = {spec.id: spec for spec in specs}

    def get(self, effect_id: str | None) -> EffectSpec | None:
        return self.specs.get(effect_id) if effect_id else None


def test_values_are_kept_from_frame_to_frame_until_the_material_changes():
    spec = _spec()
    effects = Effects(spec)
    doc = Document(materials={"m": Material("m", "t.glow", params={"strength": 0.25})})
    cache: dict = {}
    first = MaterialResolver(doc, effects, cache).resolve(_shape("m"))
    again = MaterialResolver(doc, effects, cache).resolve(_shape("m"))
    assert first.values == {"strength": 0.25} and again.values is first.values  # not checked and clamped again
    doc.materials["m"].params["strength"] = 3.0  # edited in place: seen, and clamped
    assert MaterialResolver(doc, effects, cache).resolve(_shape("m")).values == {"strength": 1.0}
    doc.materials["m"] = Material("m", "t.glow", params={"strength": 0.75})  # replaced
    assert MaterialResolver(doc, effects, cache).resolve(_shape("m")).values == {"strength": 0.75}
    effects.specs["t.glow"] = _spec()  # the effect reloaded: resolved against the new one
    assert MaterialResolver(doc, effects, cache).resolve(_shape("m")).effect is effects.specs["t.glow"]
    del effects.specs["t.glow"]  # uninstalled: drawn solid in the fallback colour
    shading = MaterialResolver(doc, effects, cache).resolve(_shape("m"))
    assert shading.effect is None and shading.color == tuple(doc.materials["m"].fallback)
