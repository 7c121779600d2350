"""The names an artist gave to SVG shapes, groups and layers, told apart from generated ids.

Drawing programs give every element an id from a counter per element type (Inkscape's
``path12``, ``ellipse18``, ``rect-4``, copies ``path12-3``; Illustrator's ``XMLID_5_``,
``Layer_1``; Affinity's ``_Path3``). Those counters restart in every file, so the same id
names different shapes in different drawings: such an id is never used to match shapes
across views. The artist's name is ``inkscape:label`` (Inkscape's Object Properties),
then ``data-name`` (Illustrator, Affinity), then an id that does not look generated.
docs/USER_GUIDE.md lists the generated patterns.
"""
from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

INKSCAPE_NS = "http://www.inkscape.org/namespaces/inkscape"
INKSCAPE_LABEL = f"{{{INKSCAPE_NS}}}label"
INKSCAPE_GROUPMODE = f"{{{INKSCAPE_NS}}}groupmode"

GENERATED_KINDS = (
    "path", "rect", "circle", "ellipse", "line", "polyline", "polygon", "g", "group", "layer", "text", "tspan",
    "flowroot", "flowpara", "use", "image", "svg", "defs", "stop", "lineargradient", "radialgradient",
    "clippath", "mask", "filter", "pattern", "marker", "symbol", "star", "spiral", "a", "switch", "shape",
    "compound", "vector", "rectangle", "ebene", "calque", "capa", "livello",
)
"""Element and layer kinds that drawing programs number: ``path``, ``rect``... and the default
layer names of Illustrator in several languages (``Layer_1``, ``Ebene_1``, ``Calque_1``...)."""
GENERATED_ID = re.compile(
    r"^_?(?:" + "|".join(GENERATED_KINDS) + r")[-_ ]?\d+(?:[-_]\d+)*_?$"
    r"|^XMLID_\d+_?$"
    r"|^_x[0-9a-f]{2}\w*$",
    re.IGNORECASE,
)
"""``path123``, ``ellipse18``, ``rect-4``, ``g12``, ``path12-3-5``, ``Layer_1``, ``_Path3``, ``XMLID_7_``,
and Illustrator's escaped ids (``_x33_D``)."""


def is_generated_id(name: str) -> bool:
    """True for an id a program numbered (see ``GENERATED_ID``), not one the artist chose."""
    return bool(GENERATED_ID.match(name.strip()))


def own_attributes(values: Mapping[str, Any]) -> Mapping[str, Any]:
    """An svgelements element's own attributes (its ``values`` also hold its parents')."""
    attributes = values.get("attributes")
    return attributes if isinstance(attributes, Mapping) else {}


def artist_name(attributes: Mapping[str, Any]) -> str | None:
    """The name the artist gave an element: its label, data-name, else an id not generated."""
    for key in (INKSCAPE_LABEL, "inkscape:label", "data-name"):
        value = str(attributes.get(key) or "").strip()
        if value:
            return value
    element_id = str(attributes.get("id") or "").strip()
    if element_id and not is_generated_id(element_id):
        return element_id
    return None


def is_layer(attributes: Mapping[str, Any], top_level: bool) -> bool:
    """An Inkscape layer, or a top-level group an Illustrator-style program wrote as its layer."""
    if str(attributes.get(INKSCAPE_GROUPMODE) or attributes.get("inkscape:groupmode") or "") == "layer":
        return True
    if not top_level:
        return False
    names = [str(attributes.get(key) or "") for key in ("id", "data-name")]
    return any(re.match(r"^(layer|ebene|calque|capa|livello)[-_ ]?\d+$", name, re.IGNORECASE) for name in names)
