"""The benchmark's pieces: scenario documents, the GL call profiler, the targets."""
from __future__ import annotations

import numpy as np
import pytest

from s25d.bench import scenarios
from s25d.bench.callprofile import call_kind, gl_calls_timed, wrapper_overhead_s
from s25d.bench.report import evaluate_targets, markdown_tables, shaded_ratio
from s25d.effects.spec import EffectSpec, Param
from s25d.model.document import BezierPath, Document, KeyView, Material, Part, PartView


def _doc(fills: int, strokes: int = 1) -> Document:
    square = BezierPath.from_polyline([[0, 0], [1, 0], [1, 1], [0, 1]])
    parts = [
        Part(f"p{i}", views={"front": PartView([square.copy()], material="old")}, material="old")
        for i in range(fills)
    ]
    parts += [Part(f"s{i}", kind="stroke", views={"front": PartView([square.copy()])}) for i in range(strokes)]
    return Document(key_views=[KeyView("front")], parts=parts, materials={"old": Material("old", "x.y")})


SPEC = EffectSpec("acme.glow", "Glow", "1.0.0", parameters=[Param("gain", "float", 0.5, min=0, max=1)])
OTHER = EffectSpec("acme.dim", "Dim", "2.0.0")


def test_effect_everywhere_gives_every_fill_the_default_material_and_leaves_the_original():
    doc = _doc(4)
    variant = scenarios.with_effect_everywhere(doc, SPEC)
    fills = scenarios.fill_parts(variant)
    assert len(fills) == 4
    for part in fills:
        material = variant.material_of(part, "front")
        assert material is not None and material.effect == "acme.glow" and material.params == {"gain": 0.5}
    assert variant.part("s0").material is None
    assert doc.material_of(doc.part("p0"), "front").id == "old"


def test_shaded_parts_are_nested_and_counted():
    doc = _doc(17)
    shaded_sets = []
    for count in scenarios.shaded_counts(doc):
        variant = scenarios.with_shaded_parts(doc, [SPEC, OTHER], count)
        shaded = {p.id for p in scenarios.fill_parts(variant) if variant.material_of(p, "front") is not None}
        assert len(shaded) == count
        shaded_sets.append(shaded)
    assert scenarios.shaded_counts(doc) == [0, 1, 2, 5, 10, 15, 17]
    assert all(a <= b for a, b in zip(shaded_sets, shaded_sets[1:]))
    mixed = scenarios.with_shaded_parts(doc, [SPEC, OTHER], 17)
    assert {mixed.material_of(p, "front").effect for p in scenarios.fill_parts(mixed)} == {"acme.glow", "acme.dim"}


def test_shaded_counts_clip_to_the_model():
    assert scenarios.shaded_counts(_doc(6)) == [0, 1, 2, 5, 6]


def test_orbit_never_repeats_an_orientation_between_phases():
    first = list(scenarios.orbit(80, 0.0))
    second = list(scenarios.orbit(80, 0.618))
    assert len(set(first)) == 80
    assert not set(first) & set(second)
    assert all(-90 <= p <= 90 and -180 <= y < 180 for p, y in first + second)


@pytest.mark.gl
def test_gl_calls_are_timed_by_kind_and_restored(gl):
    from OpenGL import GL

    original = GL.glFlush
    buffer = GL.glGenBuffers(1)
    with gl_calls_timed() as tally:
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buffer)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, np.zeros(1 << 20, np.uint8), GL.GL_STREAM_DRAW)
        GL.glFlush()
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    GL.glDeleteBuffers(1, [buffer])
    assert GL.glFlush is original
    assert tally.calls["upload"] == 1 and tally.calls["draw"] == 1 and tally.calls["state"] == 2
    assert tally.seconds["upload"] > 0.0 and tally.thread_seconds["upload"] > 0.0
    assert call_kind("glMultiDrawArraysIndirect") == "draw" and call_kind("glUniform1f") == "state"
    assert call_kind("glClear") == "draw" and call_kind("glClearColor") == call_kind("glClearStencil") == "state"
    assert 0.0 < wrapper_overhead_s(2000) < 1e-4


def _row(fps: float, cpu_ms: float = 1.0) -> dict:
    return {"fps": fps, "frame_ms": 1000.0 / fps, "frame_ms_p10": 0.0, "frame_ms_p90": 0.0, "gpu_ms": None,
            "process_cpu_ms": 30.0, "main_thread_cpu_ms": 12.0,
            "cpu": {"cpu_part_ms": cpu_ms, "cpu_part_thread_ms": cpu_ms, "interpolate_ms": 0.1, "contours_ms": None, "upload_ms": 0.1,
                    "draw_python_ms": 0.5, "in_draw_calls_ms": 2.0, "draw_calls": 9}}


def test_targets_judge_fur_apart_and_the_shaded_ratio():
    report = {
        "effects": [{"effect": "s25d.phong", **_row(31.0)}, {"effect": "s25d.fur", **_row(16.0, 4.5)},
                    {"effect": "s25d.gooch", **_row(29.0)}, {"effect": "acme.slow", **_row(2.0, 9.0)}],
        "shaded_parts": {"phong": [{"shaded": 0, **_row(90.0)}, {"shaded": 17, **_row(31.0)}]},
    }
    met = {t["name"]: t["met"] for t in evaluate_targets(report)}
    assert met["s25d.phong fps"] and met["s25d.fur fps"] and not met["s25d.gooch fps"]
    assert "acme.slow fps" not in met
    assert shaded_ratio(report["shaded_parts"]["phong"]) == pytest.approx(90.0 / 31.0)
    assert met["all shaded / all solid frame time (Phong)"]
    assert not met["CPU part of a frame, worst effect (ms of CPU time)"]
    report.update(model="m.s25d", fill_parts=17, size=[1024, 768], samples=4, antialias="supersample, 4 samples per pixel", frames=60, warmup_frames=10,
                  load_average={"start": [0.5, 0, 0], "end": [0.7, 0, 0]}, targets=evaluate_targets(report),
                  machine={"renderer": "llvmpipe", "gl_version": "4.5", "lp_num_threads": 2, "cores": 2, "cpu": "x"})
    tables = markdown_tables(report)
    assert "| s25d.fur | 16.0 |" in tables and "| 17 | 31.0 (32.3) |" in tables and "**no**" in tables


@pytest.mark.gl
def test_the_driver_thread_is_chosen_before_the_context_or_not_at_all(gl):
    from s25d.bench.machine import BenchError, pin_driver_thread
    from s25d.render.gl.platform import driver_thread_asked

    asked = driver_thread_asked()  # this test process already holds a context
    assert pin_driver_thread(None) is asked and pin_driver_thread(asked) is asked
    with pytest.raises(BenchError, match="before the GL context exists"):
        pin_driver_thread(not asked)


def test_repeats_are_passes_over_the_whole_table_and_each_figure_keeps_its_best(monkeypatch):
    from s25d.bench.frames import CpuSplit, FrameTimes
    from s25d.bench.harness import BenchOptions, BenchSession
    from s25d.errors import S25DError

    session = object.__new__(BenchSession)  # no GL: the attempts are stand-ins
    session.options, session._scenario_index = BenchOptions(repeat=3), 0
    order = []
    slow = {("b", 0): 9.0, ("a", 1): 7.0}  # a slow minute in the first pass for b, the second for a

    def attempt(doc, camera, phase, index):
        order.append((doc, index))
        if doc == "c":
            raise S25DError("c: broken effect")
        ms = slow.get((doc, index), 5.0 + index * 0.1)
        times, split = FrameTimes(total=[ms] * 3), CpuSplit()
        split.cpu_part_thread = [ms / 2]
        return times, split, 0.5

    monkeypatch.setattr(BenchSession, "_attempt", lambda self, *args: attempt(*args))
    rows = session.time_passes([("a", None), ("b", None), ("c", None)])
    assert order == [("a", 0), ("b", 0), ("c", 0), ("a", 1), ("b", 1), ("a", 2), ("b", 2)]
    assert rows[0]["attempts_frame_ms"] == [5.0, 7.0, 5.2] and rows[0]["frame_ms"] == 5.0
    assert rows[1]["attempts_frame_ms"] == [9.0, 5.1, 5.2] and rows[1]["frame_ms"] == 5.1
    assert rows[1]["cpu"]["cpu_part_thread_ms"] == 2.55, "the least disturbed split is kept"
    assert rows[2] == {"error": "c: broken effect"}
