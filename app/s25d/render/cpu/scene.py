"""A Scene: one interpolated view of a document with everything needed to draw it, as a value.

The second stage of the frame pipeline (docs/DEVELOPING.md): ``Document -> ViewAt`` (the
interpolator) ``-> Scene -> FramePlan -> GL passes``. A Scene holds the view's shapes, each
shape's resolved material (``Shading``), the lights, the background and the assets, so nothing
after it reads the Document. Render options that are not the document's (the editor's backdrop
behind a transparent background) are given when the Scene is made, not by copying the document.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from s25d.model.document import Document, Light
from s25d.model.view import ViewAt
from s25d.render.cpu.materials import RGBA, EffectSource, MaterialResolver, Shading


@dataclass(frozen=True)
class Scene:
    """What one frame shows, independent of the camera and of the GL state."""

    view: ViewAt
    shadings: tuple[Shading, ...]  # per shape of ``view``, in order
    lights: tuple[Light, ...]
    light_space: str  # "view" or "model" (Document.light_space)
    background: RGBA  # straight alpha
    assets: Mapping[str, bytes]  # archive name -> PNG bytes (an effect's image parameters)

    @property
    def shapes(self) -> Sequence:
        return self.view.shapes


def build_scene(
    doc: Document,
    view: ViewAt,
    effects: EffectSource,
    cache: dict[str, tuple] | None = None,
    background: RGBA | None = None,
) -> Scene:
    """The Scene of ``view`` (interpolated from ``doc``): its materials resolved against ``effects``
    (``cache``: MaterialResolver's, kept from frame to frame); ``background`` replaces the document's."""
    resolver = MaterialResolver(doc, effects, cache)
    shadings = tuple(resolver.resolve(shape) for shape in view.shapes)
    shown = tuple(float(c) for c in (doc.background if background is None else background))
    return Scene(view, shadings, tuple(doc.lights), doc.light_space, shown, doc.assets)  # type: ignore[arg-type]
