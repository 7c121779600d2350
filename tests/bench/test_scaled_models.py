"""The parts-count scenario (``s25d bench --parts``): deterministic models of N parts covering
the same area at every N, and the table and targets it reports."""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from s25d.bench.report import markdown_tables, parts_targets
from s25d.bench.scaled import REFERENCE_PARTS, scaled_model
from s25d.io.document_json import document_to_json
from s25d.model.document import Document
from s25d.model.geometry import flatten_path, signed_area


def _front_area(doc: Document) -> float:
    return sum(abs(signed_area(flatten_path(path, 16))) for part in doc.parts for path in part.views["front"].paths)


def test_a_scaled_model_is_the_same_for_the_same_count():
    assert document_to_json(scaled_model(50)) == document_to_json(scaled_model(50))
    assert document_to_json(scaled_model(50)) != document_to_json(scaled_model(50, seed=1))


@pytest.mark.parametrize("parts", [17, 300, 2000])
def test_a_scaled_model_has_its_parts_in_three_views_and_the_area_of_17(parts):
    doc = scaled_model(parts)
    assert len(doc.parts) == parts and [view.id for view in doc.key_views] == ["front", "side", "top"]
    assert all(set(part.views) == {"front", "side", "top"} for part in doc.parts)
    reference = _front_area(scaled_model(REFERENCE_PARTS))
    assert math.isclose(_front_area(doc), reference, rel_tol=0.15), "the summed area stays that of 17 parts"


def test_a_count_out_of_range_is_refused():
    with pytest.raises(ValueError, match="parts: expected 1 to"):
        scaled_model(0)


def _figures(fps: float, cpu_ms: float, interpolate_ms: float) -> dict:
    return {"fps": fps, "frame_ms": 1e3 / fps, "cpu": {"cpu_part_thread_ms": cpu_ms, "interpolate_ms": interpolate_ms,
                                                         "draw_calls": 10}}


def test_the_parts_targets_are_judged_where_their_counts_ran():
    rows = [{"parts": 17, "s25d.solid": _figures(200, 2, 0.5), "s25d.phong": _figures(100, 3, 0.5)},
            {"parts": 300, "s25d.solid": _figures(61, 7, 2.5), "s25d.phong": _figures(40, 9, 2.9)},
            {"parts": 2000, "s25d.solid": _figures(4, 90, 30), "s25d.phong": {"error": "x"}}]
    targets = {target["name"]: target for target in parts_targets(rows)}
    assert targets["300 parts solid fps"]["met"] and targets["300 parts Phong fps"]["met"]
    assert targets["Phong frame, 300 parts / 17 parts"]["value"] == pytest.approx(2.5)
    assert not targets["Phong frame, 300 parts / 17 parts"]["met"]
    assert targets["CPU part of a 300-part frame (ms of CPU time)"]["value"] == 9 and not targets["CPU part of a 300-part frame (ms of CPU time)"]["met"]
    assert targets["interpolation of 300 parts (ms)"]["met"]
    assert not targets["2000 parts solid fps"]["met"]
    assert parts_targets(rows[:1]) == [], "no 300- or 2,000-part figure: nothing to judge"


@pytest.mark.gl
def test_bench_parts_times_each_count_solid_and_phong():
    env = dict(os.environ, S25D_GL_DEBUG="0")
    result = subprocess.run(
        [sys.executable, "-m", "s25d.cli.main", "bench", "--parts", "5,40", "--frames", "3", "--warmup", "1",
         "--size", "320x240", "--json"],
        capture_output=True, text=True, timeout=240, env=env,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    assert "generated models of 5, 40 parts" in result.stderr
    report = json.loads(result.stdout)
    assert report["effects"] == [] and report["shaded_parts"] == {}
    rows = report["sweeps"]["parts"]
    assert [row["parts"] for row in rows] == [5, 40]
    for row in rows:
        for effect in ("s25d.solid", "s25d.phong"):
            figures = row[effect]
            assert "error" not in figures and figures["frames"] == 3 and figures["fps"] > 0
            assert figures["drawn_fraction"] > 0.05, "the model fills the frame"
    assert rows[1]["s25d.solid"]["cpu"]["draw_calls"] > 0
    table = markdown_tables(report)
    assert "| 40 |" in table and "Generated models of 5, 40 parts" in table
    assert np.isfinite(rows[0]["s25d.phong"]["cpu"]["interpolate_ms"])


def test_bench_parts_refuses_a_bad_count():
    result = subprocess.run([sys.executable, "-m", "s25d.cli.main", "bench", "--parts", "10,zero"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 1 and "Traceback" not in result.stderr
    assert "--parts: expected counts of parts such as 17,300,2000, got '10,zero'" in result.stderr
