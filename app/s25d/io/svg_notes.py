"""What an SVG drawing holds that s25d does not import, counted for the import note.

Read from the XML tree (ElementTree), as the artist wrote it: ``<text>`` counts once per
text element however many ``<tspan>`` it holds; clip paths, masks and filters count once
per element that uses one; gradient paints count once per element painted with one
(they are imported as their mean colour, see ``svg_import.gradient_colors``).
"""
from __future__ import annotations

import re
from collections.abc import Iterator
from xml.etree import ElementTree

NOT_RENDERED = {"defs", "clipPath", "mask", "pattern", "symbol", "marker", "filter", "metadata", "namedview",
                "linearGradient", "radialGradient", "style", "title", "desc"}
"""Elements whose content is not drawn where it stands (definitions, metadata)."""
TEXT_KINDS = {"text": "text", "flowRoot": "text", "image": "image"}
URL = re.compile(r"url\(\s*['\"]?#([^)'\"]+)['\"]?\s*\)")


def local_name(tag: str) -> str:
    """An element's tag without its namespace (``{...svg}path`` -> ``path``)."""
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def style_value(element: ElementTree.Element, key: str) -> str:
    """A presentation property from ``style="..."`` (which wins) or the attribute of that name."""
    for item in (element.get("style") or "").split(";"):
        name, sep, value = item.partition(":")
        if sep and name.strip() == key:
            return value.strip()
    return (element.get(key) or "").strip()


def is_hidden(element: ElementTree.Element) -> bool:
    """``display: none`` on the element itself (as svgelements skips it and its content)."""
    return style_value(element, "display").lower() == "none"


def drawn_elements(root: ElementTree.Element) -> Iterator[ElementTree.Element]:
    """The elements of ``root``'s tree that are drawn where they stand (not hidden, not defs)."""
    for child in root:
        name = local_name(child.tag)
        if name in NOT_RENDERED or is_hidden(child):
            continue
        yield child
        if name not in ("text", "flowRoot"):
            yield from drawn_elements(child)


def paint_kind(value: str, kinds: dict[str, str]) -> str | None:
    """The kind of paint server (``linearGradient``, ``pattern``...) a ``url(#id)`` paint names."""
    match = URL.search(value)
    return kinds.get(match.group(1)) if match else None


def not_imported(root: ElementTree.Element, tree_root: ElementTree.Element | None = None) -> tuple[dict[str, int], int]:
    """Counts of what is not imported under ``root`` (``text``, ``image``, ``clip-path``, ``mask``,
    ``filter``, ``pattern``), and how many paints are gradients imported as their mean colour.
    ``tree_root`` is the document's root, where paint servers are looked up (default ``root``)."""
    servers = {el.get("id", ""): local_name(el.tag) for el in (tree_root if tree_root is not None else root).iter()
               if el.get("id")}
    skipped: dict[str, int] = {}
    gradients = 0
    for element in drawn_elements(root):
        name = local_name(element.tag)
        if name in TEXT_KINDS:
            skipped[TEXT_KINDS[name]] = skipped.get(TEXT_KINDS[name], 0) + 1
        for key in ("clip-path", "mask", "filter"):
            if URL.search(style_value(element, key)):
                skipped[key] = skipped.get(key, 0) + 1
        for key in ("fill", "stroke"):
            kind = paint_kind(style_value(element, key), servers)
            if kind in ("linearGradient", "radialGradient", "meshgradient"):
                gradients += 1
            elif kind == "pattern" or kind == "hatch":
                skipped["pattern"] = skipped.get("pattern", 0) + 1
    return skipped, gradients
