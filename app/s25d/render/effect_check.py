"""Effects that cannot be drawn, found before they are drawn, said in one line each.

The renderer draws an effect that does not compile in its materials' fallback colours, so
that one broken plugin never blanks a model. Whoever draws must also *say* so: every
command that draws a document asks ``document_faults`` first, ``s25d render --effect``
asks ``compile_fault`` and stops, and ``s25d effects --check`` asks ``check_effect`` of
each effect (compile, then draw a test sphere). Each needs a current GL 4.2 core context.
A line reads ``plugin 'posterize' (s25d-posterize 1.0.0): effect 's25d-posterize.posterize'
does not compile: s25d-posterize.posterize: posterize.glsl:7: <the compiler's message>``.
"""
from __future__ import annotations

import numpy as np

from s25d.effects.spec import EffectSpec
from s25d.errors import S25DError, ShaderCompileError
from s25d.model.document import BezierPath, Document, KeyView, Material, Part, PartView
from s25d.plugin_host.manager import effect_fault
from s25d.render.gl.shaded_pass import renderer_glsl_check
from s25d.render.renderer import Renderer

__all__ = ["check_effect", "compile_fault", "document_faults", "renderer_glsl_check"]

TEST_SPHERE_RADIUS = 48.0  # model units: the size of a typical part, so lengths in model units read right
TEST_SPHERE_PX = 96
CIRCLE_K = 0.5522847498  # cubic Bézier circle handle length


def compile_fault(spec: EffectSpec, renderer: Renderer | None = None) -> str | None:
    """The line saying why ``spec`` does not compile in the renderer's programs, or None.

    With ``renderer``, its own programs are built (and kept for drawing), else scratch ones."""
    if renderer is not None:
        return None if renderer.effect_compiles(spec) else effect_fault(spec, renderer.effect_errors[spec.id])
    try:
        renderer_glsl_check(spec)
    except ShaderCompileError as error:
        return effect_fault(spec, str(error).splitlines()[0])
    return None


def document_faults(doc: Document, effects: object, where: str = "", renderer: Renderer | None = None) -> list[str]:
    """One line per effect that ``doc``'s materials use and that does not compile (their
    parts are drawn in the fallback colour); ``effects`` has ``get(id)``, ``where`` prefixes;
    ``renderer``: the one that will draw ``doc`` (see ``compile_fault``)."""
    prefix = f"{where}: " if where else ""
    used = dict.fromkeys(material.effect for material in doc.materials.values())
    specs = [spec for spec in (effects.get(effect_id) for effect_id in used) if spec is not None]  # type: ignore[attr-defined]
    return [f"{prefix}{line}; its materials are drawn in their fallback colour"
            for line in (compile_fault(spec, renderer) for spec in specs) if line is not None]


def circle_path(radius: float) -> BezierPath:
    """A closed cubic Bézier circle (four arcs), counter-clockwise."""
    r, k = radius, radius * CIRCLE_K
    points = [(r, 0), (r, k), (k, r), (0, r), (-k, r), (-r, k), (-r, 0), (-r, -k), (-k, -r), (0, -r), (k, -r), (r, -k)]
    return BezierPath(np.array(points, dtype=float), closed=True)


def sphere_model(spec: EffectSpec) -> Document:
    """One round part shaded with ``spec``'s default values, lit by the default key light."""
    material = Material("check", spec.id, spec.name, effect_version=spec.version)
    part = Part("sphere", views={"front": PartView([circle_path(TEST_SPHERE_RADIUS)], fill=material.fallback)},
                material=material.id)
    return Document(key_views=[KeyView("front")], parts=[part], materials={material.id: material},
                    background=(0.0, 0.0, 0.0, 0.0))


def check_effect(spec: EffectSpec) -> str | None:
    """Compile ``spec`` and draw its test sphere; None when both work, else the one line why.

    The sphere must come out with some visible pixel: an effect whose defaults draw nothing
    at all is reported too (it would look like a missing part)."""
    from s25d.render.renderer import render_image

    renderer = Renderer([spec], samples=1)
    try:
        fault = compile_fault(spec, renderer)
        if fault is not None:
            return fault
        image = render_image(sphere_model(spec), 0.0, 0.0, TEST_SPHERE_PX, TEST_SPHERE_PX, renderer=renderer)
    except S25DError as error:
        return effect_fault(spec, str(error).splitlines()[0], "cannot be drawn")
    finally:
        renderer.release()
    if not (image[..., 3] > 0).any():
        return effect_fault(spec, "every pixel of the test sphere is transparent with the default values",
                            "draws nothing")
    return None

