"""What an SVG import did, for the artist to check: which views each part was matched in,
the shapes that matched nothing elsewhere (likely naming mistakes), what was not imported,
and the parts whose drawings disagree on where the part is in 3D.

Lines of text, built from the imported Document alone (each PartView's ``extras["svg"]``
names the element it came from), so ``import-svg`` and the editor print the same.
"""
from __future__ import annotations

import numpy as np

from s25d.io.svg_clips import SKIPPED_KIND as SKIPPED_CLIPS
from s25d.model.anchors import anchor_residuals, view_anchor
from s25d.model.document import Document, Part
from s25d.model.geometry import flatten_path

ANCHOR_TOLERANCE = 0.02
"""A part's drawings disagree when a view's anchor lies further than this fraction of the
model's size from the projection of the fitted 3D anchor."""


def _source(part: Part, view_id: str) -> str:
    """The element a part's drawing in one view came from: ``'nose' (#path12)``."""
    element = part.views[view_id].extras.get("svg", {}).get("id")
    return f"{part.name or part.id!r}" + (f" (#{element})" if element and element != part.name else "")


def matching_lines(doc: Document) -> list[str]:
    """One line per part: the key views it was matched in; then the unmatched shapes by view."""
    names = {view.id: view.name or view.id for view in doc.key_views}
    lines = [f"{part.id}: {', '.join(names[v] for v in names if v in part.views)}" for part in doc.parts]
    if len(doc.key_views) < 2:
        return lines
    for view in doc.key_views:
        lonely = [_source(part, view.id) for part in doc.parts if set(part.views) == {view.id}]
        if lonely:
            lines.append(f"unmatched in {names[view.id]}: {', '.join(lonely)} (in no other view: give the same "
                         "shape the same name, its label in Object Properties, in every view)")
    return lines


def note_lines(doc: Document) -> list[str]:
    """What each drawing held that was not imported, or only approximated."""
    lines = []
    for view in doc.key_views:
        svg = view.extras.get("svg", {})
        where = svg.get("file", view.name) + (f" layer {svg['layer']!r}" if "layer" in svg else "")
        skipped = dict(svg.get("skipped", {}))
        clip_paths = skipped.pop(SKIPPED_CLIPS, 0)
        if skipped:
            kinds = ", ".join(f"{count} {kind}" for kind, count in sorted(skipped.items()))
            lines.append(f"note: {where}: not imported: {kinds} (text and images: convert them to paths; "
                         "masks and filters are left out)")
        if clip_paths:
            lines.append(f"note: {where}: not imported: {clip_paths} {SKIPPED_CLIPS} (a clip path imports as one "
                         "<use> of another shape or one copy of its outline; those shapes are drawn unclipped)")
        if svg.get("gradients"):
            lines.append(f"note: {where}: {svg['gradients']} gradient paint(s) imported as their mean colour")
        renamed = svg.get("renamed", {})
        if renamed:
            pairs = ", ".join(f"{old!r} -> {new!r}" for new, old in renamed.items())
            lines.append(f"note: {where}: names used twice, renamed: {pairs} (give each shape its own name so views match)")
    return lines


def model_size(doc: Document) -> float:
    """The largest side of the bounds of one key view's drawing (model units): the object's
    size, whatever the views' origins."""
    sizes = [0.0]
    for view in doc.key_views:
        points = [flatten_path(path) for part in doc.parts if view.id in part.views for path in part.views[view.id].paths]
        if points:
            sizes.append(float(np.ptp(np.vstack(points), axis=0).max()))
    return max(sizes)


def anchor_warnings(doc: Document, tolerance: float = ANCHOR_TOLERANCE) -> list[str]:
    """A warning per part whose views' positions no single 3D anchor fits (within ``tolerance``
    of the model's size), naming the views that are off."""
    limit = tolerance * model_size(doc)
    views = list(doc.key_views)
    warnings = []
    for part in doc.parts:
        held = [view for view in views if view.id in part.views and part.views[view.id].paths]
        if len(held) < 2 or limit <= 0:
            continue
        observations = [(view.pitch, view.yaw, view_anchor(part.views[view.id]), part.views[view.id].depth) for view in held]
        _, residuals = anchor_residuals(observations)
        off = [f"{view.name or view.id} ({residual:.3g})" for view, residual in zip(held, residuals) if residual > limit]
        if off:
            warnings.append(
                f"warning: part {part.id!r}: its positions in {', '.join(v.name or v.id for v in held)} fit no single "
                f"3D anchor: off by {', '.join(off)} model units, over {tolerance:.0%} of the model's size "
                f"{limit / tolerance:.3g}; the key views still show the drawings, but between them the part "
                "drifts (do the drawings share one origin? see --origin)")
    return warnings
