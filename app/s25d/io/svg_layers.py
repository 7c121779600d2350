"""One SVG file, several key views: its top-level layers, each labelled with an orientation.

A layer is an Inkscape layer (``<g inkscape:groupmode="layer">``); in a file without Inkscape
layers, every top-level group (Illustrator and Affinity write their layers so). Its label
(``inkscape:label``, ``data-name``, else its id) names the orientation: ``front``,
``side``/``left``, ``right``, ``back``, ``top``, ``bottom``, ``3/4`` (front and left),
``3/4 right``, ``3/4 back``, ``3/4 back right``, or ``PITCH,YAW`` in degrees; case, a
trailing ``view`` and ``side`` (``left side``) do not matter. Hidden layers are skipped.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from xml.etree import ElementTree

from s25d.errors import S25DFormatError
from s25d.io.svg_names import INKSCAPE_GROUPMODE, INKSCAPE_LABEL, is_layer
from s25d.io.svg_notes import is_hidden, local_name

ORIENTATIONS: dict[str, tuple[float, float]] = {
    "front": (0.0, 0.0), "side": (0.0, 90.0), "left": (0.0, 90.0), "right": (0.0, -90.0),
    "back": (0.0, 180.0), "rear": (0.0, 180.0), "top": (90.0, 0.0), "bottom": (-90.0, 0.0),
    "3/4": (0.0, 45.0), "3/4 left": (0.0, 45.0), "3/4 front": (0.0, 45.0), "3/4 right": (0.0, -45.0),
    "3/4 back": (0.0, 135.0), "3/4 back left": (0.0, 135.0), "3/4 back right": (0.0, -135.0),
}
"""Layer labels and their (pitch, yaw) in degrees, as the view cube names the faces."""
ANGLES = re.compile(r"^\s*([-+]?\d+(?:\.\d*)?)\s*,\s*([-+]?\d+(?:\.\d*)?)\s*$")


@dataclass
class SvgLayer:
    """A top-level layer of a drawing: its label, position among the root's visible groups,
    XML element and the orientation its label names (None for a hidden layer)."""

    label: str
    index: int | None  # among the root's visible <g> children (as svgelements keeps them); None: hidden
    element: ElementTree.Element
    orientation: tuple[float, float] | None


def orientation_of(label: str) -> tuple[float, float] | None:
    """The (pitch, yaw) a layer label names, or None when it names none."""
    match = ANGLES.match(label)
    if match:
        return float(match.group(1)), float(match.group(2))
    words = " ".join(label.lower().replace("_", " ").replace("-", " ").split())
    words = re.sub(r"\s+(view|side)$", "", words) if words not in ("side", "view") else words
    return ORIENTATIONS.get(words)


def layer_label(element: ElementTree.Element) -> str:
    """What a layer is called in the drawing program: its label, data-name, else its id."""
    for key in (INKSCAPE_LABEL, "data-name", "id"):
        value = (element.get(key) or "").strip()
        if value:
            return value
    return ""


def read_layers(name: str, root: ElementTree.Element) -> list[SvgLayer]:
    """The top-level layers of a drawing, in document order; S25DFormatError naming the file and
    the layer when a visible layer's label names no orientation, or when there is no layer."""
    layers: list[SvgLayer] = []
    visible_groups = 0
    groups = [child for child in root if local_name(child.tag) == "g"]
    inkscape = any(child.get(INKSCAPE_GROUPMODE) == "layer" for child in groups)
    for child in groups:
        hidden = is_hidden(child)
        index = None if hidden else visible_groups
        visible_groups += 0 if hidden else 1
        if inkscape and not is_layer(child.attrib, top_level=True):
            continue
        label = layer_label(child)
        orientation = orientation_of(label)
        if orientation is None and not hidden:
            raise S25DFormatError(
                f"{name}: layer {label!r} names no orientation (label each layer front, side, left, right, "
                "back, top, bottom, 3/4 or PITCH,YAW)")
        layers.append(SvgLayer(label, index, child, orientation))
    if not any(layer.index is not None for layer in layers):
        raise S25DFormatError(f"{name}: no visible top-level layers (one layer per key view, labelled front, side...)")
    return layers
