"""``s25d bench --frames 3 --json`` runs end to end and reports every field (no timing asserts).

It runs in a subprocess: LP_NUM_THREADS must be pinned before the process's first GL
context, and the test session already holds one.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

FRAME_FIELDS = {"fps", "frame_ms", "frame_ms_p10", "frame_ms_p90", "frames", "interpolate_ms", "render_call_ms",
                "finish_ms", "gpu_ms", "process_cpu_ms", "main_thread_cpu_ms", "cpu", "drawn_fraction"}
CPU_FIELDS = {"interpolate_ms", "contours_ms", "upload_ms", "draw_python_ms", "cpu_part_ms", "in_draw_calls_ms",
              "renderer_stages_ms", "gl_calls", "draw_calls", "cpu_part_thread_ms", "in_draw_calls_thread_ms"}
BUILTIN_EFFECTS = {"s25d.solid", "s25d.phong", "s25d.cartoon", "s25d.gooch", "s25d.envmap", "s25d.fur",
                   "s25d.animated", "s25d.hatch_object", "s25d.hatch_screen", "s25d.matcap"}


def _check_frame_row(row: dict, frames: int, min_drawn: float = 0.05) -> None:
    assert "error" not in row, row
    assert FRAME_FIELDS <= set(row), FRAME_FIELDS - set(row)
    assert row["frames"] == frames and len(row["attempts_frame_ms"]) == 2
    assert row["frame_ms"] == min(row["attempts_frame_ms"])
    assert row["fps"] > 0 and row["frame_ms"] > 0 and row["frame_ms_p10"] <= row["frame_ms"] <= row["frame_ms_p90"]
    assert row["gpu_ms"] is None  # llvmpipe: no GL_TIME_ELAPSED figures
    assert 0 < row["main_thread_cpu_ms"] <= row["process_cpu_ms"] * 1.01 + 0.1
    assert CPU_FIELDS <= set(row["cpu"]), CPU_FIELDS - set(row["cpu"])
    assert row["cpu"]["draw_calls"] > 0 and row["cpu"]["cpu_part_ms"] > 0
    assert row["drawn_fraction"] > min_drawn, "the benchmark timed an empty picture"


@pytest.mark.gl
def test_bench_json_reports_every_field():
    env = dict(os.environ, S25D_GL_DEBUG="0")
    result = subprocess.run(
        [sys.executable, "-m", "s25d.cli.main", "bench", "--frames", "3", "--warmup", "1", "--size", "320x240",
         "--threads", "2", "--repeat", "2", "--json"],
        capture_output=True, text=True, timeout=240, env=env,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    assert "LP_NUM_THREADS=2" in result.stderr and "renderer: " in result.stderr
    report = json.loads(result.stdout)
    machine = report["machine"]
    assert machine["lp_num_threads"] == 2 and machine["software_renderer"] is True
    assert "llvmpipe" in machine["renderer"].lower()
    assert machine["gl_thread"] is (env.get("mesa_glthread", "true") == "true"), "Mesa's driver thread: on unless told"
    assert "driver thread (mesa_glthread): " in result.stderr
    assert report["size"] == [320, 240] and report["frames"] == 3 and report["fill_parts"] >= 17
    assert {row["effect"] for row in report["effects"]} >= BUILTIN_EFFECTS
    for row in report["effects"]:
        _check_frame_row(row, 3)
    for mix in ("phong", "mixed"):
        rows = report["shaded_parts"][mix]
        assert [row["shaded"] for row in rows] == [0, 1, 2, 5, 10, 15, 17]
        for row in rows:
            _check_frame_row(row, 3)
    sizes = report["sweeps"]["size"]
    assert len(sizes) >= 4 and sorted(r["model_height_px"] for r in sizes) == [r["model_height_px"] for r in sizes]
    for row in sizes:
        _check_frame_row(row, 3, min_drawn=0.0005)
    samples = report["sweeps"]["samples"]
    assert len(samples) >= 4
    assert sorted(r["samples_per_part"] for r in samples) == [r["samples_per_part"] for r in samples]
    assert samples[-1]["samples_per_part"] > 2 * samples[0]["samples_per_part"]
    for row in samples:
        _check_frame_row(row, 3)
    names = {target["name"] for target in report["targets"]}
    assert {f"{effect} fps" for effect in BUILTIN_EFFECTS} <= names
    assert all(isinstance(target["met"], bool) for target in report["targets"])
    assert report["load_average"]["start"] and report["load_average"]["end"]
    assert report["normal_field"] is None, "each part keeps its own field unless asked"


@pytest.mark.gl
def test_bench_puts_every_part_on_the_normal_field_asked_for():
    env = dict(os.environ, S25D_GL_DEBUG="0")
    result = subprocess.run(
        [sys.executable, "-m", "s25d.cli.main", "bench", "--frames", "2", "--warmup", "0", "--size", "160x120",
         "--no-sweeps", "--normal-field", "shape-aware", "--json"],
        capture_output=True, text=True, timeout=240, env=env,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    assert "normal field: shape-aware on every part" in result.stderr
    report = json.loads(result.stdout)
    assert report["normal_field"] == "shape-aware"
    for row in report["effects"]:
        assert "error" not in row, row
        assert row["frames"] == 2 and row["fps"] > 0 and row["drawn_fraction"] > 0.05


def test_bench_rejects_a_bad_size_in_one_line():
    result = subprocess.run([sys.executable, "-m", "s25d.cli.main", "bench", "--size", "big"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 1
    assert "--size: expected WIDTHxHEIGHT" in result.stderr and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_bench_names_a_missing_model(tmp_path):
    missing = tmp_path / "nope.s25d"
    result = subprocess.run([sys.executable, "-m", "s25d.cli.main", "bench", str(missing)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 1
    assert result.stderr.strip() == f"s25d: {missing}: no such model file"


@pytest.mark.gl
def test_bench_only_shadows_runs_table_c_and_judges_its_target_alone():
    env = dict(os.environ, S25D_GL_DEBUG="0")
    result = subprocess.run(
        [sys.executable, "-m", "s25d.cli.main", "bench", "--frames", "2", "--warmup", "0", "--size", "160x120",
         "--only", "shadows", "--json"],
        capture_output=True, text=True, timeout=240, env=env,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    report = json.loads(result.stdout)
    assert report["tables"] == ["shadows"] and report["effects"] == [] and report["shaded_parts"] == {}
    assert report["sweeps"] == {}, "--only runs no sweeps"
    assert [(row["scenario"], row["shadows"]) for row in report["shadows"]] == [("phong", False), ("phong + shadows", True)]
    for row in report["shadows"]:
        assert "error" not in row and row["frames"] == 2 and row["fps"] > 0, row
    assert [target["name"] for target in report["targets"]] == ["one shadow-casting light / no shadows frame time (Phong)"]


def test_bench_rejects_an_unknown_table_in_one_line():
    result = subprocess.run([sys.executable, "-m", "s25d.cli.main", "bench", "--only", "shadows,fur"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 1
    assert "--only: expected some of effects,shaded,shadows, got 'shadows,fur'" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
