"""Write the Inkscape fixtures of tests/io/test_svg_inkscape.py with the real Inkscape program.

    python tools/make_inkscape_fixtures.py [--out tests/fixtures/inkscape] [--inkscape inkscape]

A cat's head in three views (front, left side, top), each on an A4 page as Inkscape starts
one, and the same three as layers of one page; a drawing with what s25d does not import.
Each source below holds plain geometry with a class per shape and nothing Inkscape-specific;
Inkscape opens it and, through its command-line actions (``--actions``), does what an artist
does in the editor: names shapes in Object Properties (``inkscape:label``), groups an eye's
pieces and names the group, makes layers and names them, hides the sketch layer, duplicates,
moves the drawing away from the page centre, clips and masks; then saves it as Inkscape SVG
(``--export-type=svg``). So the fixtures carry Inkscape's own ids (``ellipse2``, ``g20``: a
counter per element type that restarts in every file), labels, layers, transforms and page.
Needs Inkscape 1.2 or later (``make sysdeps-inkscape``); the tests only read the results.
"""
from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

PAGE = 'width="210mm" height="297mm" viewBox="0 0 210 297"'
LANDSCAPE = 'width="297mm" height="210mm" viewBox="0 0 297 210"'
CENTRE = (105.0, 148.5)

# Model coordinates (y up, the head's centre at 0) of each view's shapes, as SVG elements.
FRONT = [
    ("head", '<ellipse cx="0" cy="0" rx="30" ry="26" fill="#e0b080"/>'),
    ("ear-left", '<path d="M -26,14 L -20,40 L -8,24 Z" fill="#c89060"/>'),
    ("ear-right", '<path d="M 26,14 L 20,40 L 8,24 Z" fill="#c89060"/>'),
    ("sclera-left", '<circle cx="-10" cy="5" r="6" fill="#ffffff"/>'),
    ("pupil-left", '<circle cx="-10" cy="5" r="3" fill="#202020"/>'),
    ("sclera-right", '<circle cx="10" cy="5" r="6" fill="#ffffff"/>'),
    ("pupil-right", '<circle cx="10" cy="5" r="3" fill="#202020"/>'),
    ("nose", '<path d="M -3,-4 L 3,-4 L 0,-9 Z" fill="#804030"/>'),
    ("whisker", '<path d="M 14,-8 C 20,-6 28,-6 34,-3" fill="none" stroke="#000000" stroke-width="1"/>'),
]
SIDE = [  # the left side (yaw 90): screen x is the model's z; drawn in another order
    ("nose", '<path d="M 28,-4 L 34,-6 L 28,-7 Z" fill="#804030"/>'),
    ("head", '<ellipse cx="0" cy="0" rx="28" ry="26" fill="#e0b080"/>'),
    ("sclera-left", '<ellipse cx="22" cy="5" rx="4" ry="6" fill="#ffffff"/>'),
    ("pupil-left", '<circle cx="23" cy="5" r="2.5" fill="#202020"/>'),
    ("ear-left", '<path d="M -6,14 L 0,40 L 6,24 Z" fill="#c89060"/>'),
]
TOP = [  # from above (pitch 90): screen x is x, screen y is -z
    ("head", '<ellipse cx="0" cy="0" rx="30" ry="28" fill="#e0b080"/>'),
    ("ear-left", '<ellipse cx="-18" cy="0" rx="6" ry="3" fill="#c89060"/>'),
    ("ear-right", '<ellipse cx="18" cy="0" rx="6" ry="3" fill="#c89060"/>'),
    ("sclera-left", '<ellipse cx="-10" cy="-22" rx="6" ry="3" fill="#ffffff"/>'),
    ("pupil-left", '<ellipse cx="-10" cy="-23" rx="3" ry="1.5" fill="#202020"/>'),
    ("sclera-right", '<ellipse cx="10" cy="-22" rx="6" ry="3" fill="#ffffff"/>'),
    ("pupil-right", '<ellipse cx="10" cy="-23" rx="3" ry="1.5" fill="#202020"/>'),
    ("nose", '<circle cx="0" cy="-30" r="3" fill="#804030"/>'),
]
VIEWS = {"front": FRONT, "side": SIDE, "top": TOP}
OFF_CENTRE = {"front": (-120, -250), "side": (90, 170), "top": (-60, 260)}
"""Where Inkscape moves each drawing on its page, px (Inkscape's transform-translate unit)."""
SIDE_BY_SIDE = {"front": (-90.0, 0.0), "side": (0.0, 0.0), "top": (90.0, 0.0)}
"""Where each view's drawing lies on the landscape page of the layered file, mm from its centre."""


def placed(shapes: list[tuple[str, str]], view: str, at: tuple[float, float]) -> str:
    """The view's shapes as SVG, y flipped, centred at ``at`` (user units), a class per shape."""
    body = "".join(element.replace(" ", f' class="{name} in-{view}" ', 1) for name, element in shapes)
    return f'<g class="drawing-{view}" transform="translate({at[0]} {at[1]}) scale(1 -1)">{body}</g>'


def name_actions(view: str, shapes: list[tuple[str, str]]) -> list[str]:
    """Object Properties ▸ Label for each shape; each eye's two pieces grouped and the group named."""
    actions = []
    names = {name for name, _ in shapes}
    for name, _ in shapes:
        if name.startswith(("sclera", "pupil")) or name == "whisker":
            continue  # the eye pieces stay unnamed (their group is named); the whisker is never named
        actions += [f"select-by-selector:.{name}.in-{view}", f"object-set-attribute:inkscape:label,{name}", "select-clear"]
    for side in ("left", "right"):
        if f"sclera-{side}" in names:
            actions += [f"select-by-selector:.sclera-{side}.in-{view},.pupil-{side}.in-{view}", "selection-group",
                        f"object-set-attribute:inkscape:label,eye-{side}", "select-clear"]
    return actions


def layer_actions(selector: str, label: str, hidden: bool = False) -> list[str]:
    """Turn a group into a layer (Layer ▸ Layers and Objects) named ``label``."""
    actions = [f"select-by-selector:{selector}", "object-set-attribute:inkscape:groupmode,layer",
               f"object-set-attribute:inkscape:label,{label}"]
    if hidden:
        actions.append("object-set-attribute:style,display:none")
    return actions + ["select-clear"]


def run_inkscape(inkscape: str, source: Path, actions: list[str], out: Path) -> None:
    """Open ``source`` in Inkscape, run ``actions``, save as Inkscape SVG at ``out``."""
    command = [inkscape, str(source), f"--actions={';'.join(actions)}", "--export-type=svg",
               f"--export-filename={out}"]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if result.returncode != 0 or not out.is_file():
        sys.exit(f"inkscape failed on {source.name}: {result.stderr.strip().splitlines()[-1:]}")


def source(page: str, body: str) -> str:
    return f'<svg xmlns="http://www.w3.org/2000/svg" {page}>{body}</svg>\n'


def make_view(inkscape: str, work: Path, out: Path, view: str) -> None:
    """One view per file: the drawing in Inkscape's "Layer 1", moved off the page centre."""
    path = work / f"{view}.svg"
    shapes = VIEWS[view]
    path.write_text(source(PAGE, f'<g class="layer">{placed(shapes, view, CENTRE)}</g>'), encoding="utf-8")
    dx, dy = OFF_CENTRE[view]
    actions = name_actions(view, shapes) + layer_actions(".layer", "Layer 1")
    actions += ["select-by-selector:.layer", f"transform-translate:{dx},{dy}", "select-clear"]
    run_inkscape(inkscape, path, actions, out / f"{view}.svg")


def make_layers(inkscape: str, work: Path, out: Path) -> None:
    """The three views as layers of one landscape page, side by side, and a hidden sketch layer."""
    path = work / "cat-layers.svg"
    centre = (148.5, 105.0)
    sketch = '<g class="sketch"><rect x="10" y="10" width="277" height="190" fill="#ff00ff" opacity="0.3"/></g>'
    layers = "".join(
        f'<g class="layer-{view}">{placed(VIEWS[view], view, (centre[0] + dx, centre[1] + dy))}</g>'
        for view, (dx, dy) in SIDE_BY_SIDE.items())
    path.write_text(source(LANDSCAPE, sketch + layers), encoding="utf-8")
    actions = layer_actions(".sketch", "sketch", hidden=True)
    for view in VIEWS:
        actions += name_actions(view, VIEWS[view]) + layer_actions(f".layer-{view}", view)
    run_inkscape(inkscape, path, actions, out / "cat-layers.svg")


def make_unsupported(inkscape: str, work: Path, out: Path) -> None:
    """A drawing with a gradient, a clip path, a mask, a filter and two-line text."""
    path = work / "not-imported.svg"
    defs = ('<defs><linearGradient id="sky"><stop offset="0" stop-color="#ff0000"/><stop offset="1" stop-color="#0000ff"/>'
            '</linearGradient><filter id="blur"><feGaussianBlur stdDeviation="2"/></filter></defs>')
    body = (
        '<rect class="sky" x="20" y="20" width="170" height="60" fill="url(#sky)"/>'
        '<circle class="sun" cx="60" cy="140" r="30" fill="#ffcc00"/>'
        '<rect class="sun-clip" x="30" y="110" width="60" height="30" fill="#000000"/>'
        '<circle class="moon" cx="150" cy="140" r="30" fill="#8888ff"/>'
        '<rect class="moon-mask" x="120" y="110" width="60" height="60" fill="#ffffff"/>'
        '<ellipse class="cloud" cx="105" cy="210" rx="50" ry="20" fill="#cccccc"/>'
        '<text class="caption" x="30" y="260" font-size="10">first line<tspan x="30" dy="12">second line</tspan></text>'
    )
    path.write_text(source(PAGE, defs + body), encoding="utf-8")
    actions = [
        "select-by-selector:.sky", "object-set-attribute:inkscape:label,sky", "select-clear",
        "select-by-selector:.sun,.sun-clip", "object-set-clip", "select-clear",
        "select-by-selector:.sun", "object-set-attribute:inkscape:label,sun", "select-clear",
        "select-by-selector:.moon,.moon-mask", "object-set-mask", "select-clear",
        "select-by-selector:.moon", "object-set-attribute:inkscape:label,moon", "select-clear",
        "select-by-selector:.cloud", "object-set-attribute:inkscape:label,cloud",
        "object-set-property:filter,url(#blur)", "select-clear",
    ]
    run_inkscape(inkscape, path, actions, out / "not-imported.svg")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "inkscape")
    parser.add_argument("--inkscape", default="inkscape")
    args = parser.parse_args()
    if shutil.which(args.inkscape) is None:
        sys.exit(f"{args.inkscape}: not found (install it: make sysdeps-inkscape)")
    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        for view in VIEWS:
            make_view(args.inkscape, work, args.out, view)
        make_layers(args.inkscape, work, args.out)
        make_unsupported(args.inkscape, work, args.out)
    print(f"wrote {', '.join(sorted(p.name for p in args.out.glob('*.svg')))} in {args.out}")


if __name__ == "__main__":
    main()
