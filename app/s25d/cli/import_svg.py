"""``s25d import-svg OUT.s25d --view PITCH,YAW=FILE.svg [--view ...] | --layers FILE.svg``: SVG drawings
to a model, with a report of how the shapes were matched across views (``--dry-run``: only the report)."""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from s25d.cli.args import make_parent, output_file, wrap_yaw
from s25d.errors import S25DError
from s25d.io.svg_import import ORIGINS
from s25d.model.document import Document


def parse_view(text: str) -> tuple[tuple[float, float], str]:
    """``"PITCH,YAW=FILE"`` as ((pitch, yaw), file); S25DError naming the argument if malformed."""
    angles, sep, file = text.partition("=")
    parts = angles.split(",")
    if not sep or not file or len(parts) != 2:
        raise S25DError(f"--view {text}: expected PITCH,YAW=FILE.svg (degrees), e.g. 0,90=side.svg")
    try:
        pitch, yaw = float(parts[0]), float(parts[1])
    except ValueError:
        raise S25DError(f"--view {text}: PITCH and YAW must be numbers (degrees)") from None
    if not -90.0 <= pitch <= 90.0:
        raise S25DError(f"--view {text}: pitch must lie in [-90, 90]")
    if not math.isfinite(yaw):
        raise S25DError(f"--view {text}: yaw must be a finite number of degrees")
    return (pitch, yaw if -180.0 <= yaw <= 180.0 else wrap_yaw(yaw)), file


def collect_views(texts: list[str]) -> dict[tuple[float, float], str]:
    """The --view arguments as {(pitch, yaw): file}; a view (or file) given twice is an error."""
    views: dict[tuple[float, float], str] = {}
    for text in texts:
        key, file = parse_view(text)
        if key in views:
            raise S25DError(f"--view {text}: the view {key[0]:g},{key[1]:g} is given twice")
        views[key] = file
    return views


def plural(count: int, noun: str) -> str:
    """``1 key view``, ``2 key views``."""
    return f"{count} {noun}" if count == 1 else f"{count} {noun}s"


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "import-svg",
        help="build a model from SVG drawings of key views",
        description="Build a .s25d model from SVG drawings: one file per key view (--view), or one file "
        "whose top-level layers are the key views (--layers). Shapes are matched across views by the "
        "name the artist gave them (inkscape:label, data-name, else an id that is not generated like "
        "path12). Prints which views each part was matched in. y up, 1 user unit = 1 model unit.",
    )
    parser.add_argument("out", metavar="OUT.s25d", nargs="?", type=output_file(".s25d"),
                        help="the model to write (its folder is created if missing; may be left out with --dry-run)")
    sources = parser.add_mutually_exclusive_group(required=True)
    sources.add_argument("--view", action="append", metavar="PITCH,YAW=FILE.svg",
                         help="a key view: its orientation in degrees and its drawing (repeatable; write "
                         "--view=-90,0=bottom.svg when the pitch is negative)")
    sources.add_argument("--layers", metavar="FILE.svg",
                         help="one drawing whose visible top-level layers are the key views, each labelled "
                         "front, side/left, right, back, top, bottom, 3/4 or PITCH,YAW")
    parser.add_argument("--origin", choices=ORIGINS, default=None,
                        help="where each drawing's model origin lies (default: viewbox-centre with --view, "
                        "drawing-centre with --layers)")
    parser.add_argument("--dry-run", action="store_true", help="print the matching report and write nothing")
    parser.set_defaults(func=run)


def import_document(args: argparse.Namespace) -> Document:
    """The model that --view or --layers describes, at the chosen (or default) origin."""
    from s25d.io.svg_import import import_svg_layers, import_svg_views

    if args.layers:
        return import_svg_layers(args.layers, args.origin or "drawing-centre")
    return import_svg_views(collect_views(args.view), args.origin or "viewbox-centre")


def run(args: argparse.Namespace) -> int:
    from s25d.io.archive import save_document
    from s25d.io.svg_report import anchor_warnings, matching_lines, note_lines

    if args.out is None and not args.dry_run:
        raise S25DError("import-svg: give OUT.s25d, the model to write (or --dry-run to only see the report)")
    doc = import_document(args)
    print(f"matched {plural(len(doc.parts), 'part')} across {plural(len(doc.key_views), 'key view')}:")
    for line in matching_lines(doc):
        print(f"  {line}")
    for line in note_lines(doc):
        print(line)
    for line in anchor_warnings(doc):
        print(line, file=sys.stderr)
    if args.dry_run:
        print("dry run: nothing written")
        return 0
    doc.name = doc.name or Path(args.out).stem
    make_parent(args.out, "OUT.s25d")
    save_document(doc, args.out)
    print(f"{args.out}: {plural(len(doc.key_views), 'key view')}, {plural(len(doc.parts), 'part')}")
    return 0
