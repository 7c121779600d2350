"""With the real Inkscape program (``make test-inkscape``; left out of ``make test``): the
committed fixtures are what tools/make_inkscape_fixtures.py makes, and Inkscape opens what
export-svg writes at the size it was drawn, looking as drawn."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from s25d.io.svg_export import export_svg
from s25d.io.svg_import import import_svg_layers, import_svg_views
from s25d.model.geometry import flatten_path
from svg_raster import coverage_iou

pytestmark = pytest.mark.inkscape
ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures" / "inkscape"
VIEWS = {(0.0, 0.0): "front.svg", (0.0, 90.0): "side.svg", (90.0, 0.0): "top.svg"}


@pytest.fixture(scope="module")
def inkscape() -> str:
    path = shutil.which("inkscape")
    assert path is not None, "inkscape is not installed: make sysdeps-inkscape"
    return path


def _summary(doc) -> list[tuple[str, str, tuple[float, ...]]]:
    """Each part's drawings as (part, view, rounded bounds): what an import makes of the files."""
    rows = []
    for part in doc.parts:
        for view_id, view in part.views.items():
            points = np.vstack([flatten_path(path) for path in view.paths])
            rows.append((part.id, view_id, tuple(np.round(np.r_[points.min(0), points.max(0)], 2))))
    return rows


def _render(inkscape: str, svg: Path, out: Path) -> np.ndarray:
    """Inkscape's rendering of the page at 96 dpi, as alpha in [0, 1]."""
    subprocess.run([inkscape, str(svg), "--export-type=png", f"--export-filename={out}", "--export-area-page",
                    "--export-dpi=96"], check=True, capture_output=True)
    return np.asarray(Image.open(out).convert("RGBA"))[..., 3] / 255.0


def test_the_committed_fixtures_are_what_the_script_makes(inkscape, tmp_path):
    subprocess.run([sys.executable, str(ROOT / "tools" / "make_inkscape_fixtures.py"), "--out", str(tmp_path),
                    "--inkscape", inkscape], check=True, capture_output=True)
    for folder in (FIXTURES, tmp_path):
        assert sorted(p.name for p in folder.glob("*.svg")) == sorted(p.name for p in FIXTURES.glob("*.svg"))
    made = {view: tmp_path / name for view, name in VIEWS.items()}
    committed = {view: FIXTURES / name for view, name in VIEWS.items()}
    assert _summary(import_svg_views(made)) == _summary(import_svg_views(committed))
    assert _summary(import_svg_layers(tmp_path / "cat-layers.svg")) == _summary(import_svg_layers(FIXTURES / "cat-layers.svg"))


@pytest.mark.parametrize("view", list(VIEWS), ids=["front", "side", "top"])
def test_inkscape_opens_an_export_at_the_drawn_size_looking_as_drawn(inkscape, tmp_path, view):
    doc = import_svg_views({v: FIXTURES / name for v, name in VIEWS.items()})
    exported = tmp_path / "exported.svg"
    exported.write_text(export_svg(doc, *view), encoding="utf-8")
    drawn = _render(inkscape, FIXTURES / VIEWS[view], tmp_path / "drawn.png")
    again = _render(inkscape, exported, tmp_path / "again.png")
    assert again.shape == drawn.shape == (1123, 794)  # A4 at 96 dpi
    assert coverage_iou(drawn, again) >= 0.99


def test_an_export_resaved_by_inkscape_imports_as_the_same_parts(inkscape, tmp_path):
    doc = import_svg_views({v: FIXTURES / name for v, name in VIEWS.items()})
    exported = tmp_path / "turned.svg"
    exported.write_text(export_svg(doc, 20.0, 30.0), encoding="utf-8")
    resaved = tmp_path / "resaved.svg"
    subprocess.run([inkscape, str(exported), "--export-type=svg", f"--export-filename={resaved}"], check=True,
                   capture_output=True)
    again = import_svg_views({(20.0, 30.0): resaved})
    assert [part.id for part in again.parts] == [part.id for part in import_svg_views({(20.0, 30.0): exported}).parts]
    assert "sodipodi:namedview" in resaved.read_text(encoding="utf-8")  # Inkscape wrote it
