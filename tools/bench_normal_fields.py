"""Time the paper's normal field against the shape-aware one, frame by frame in turn.

    .venv/bin/python tools/bench_normal_fields.py [MODEL] [--effect s25d.phong] [--frames 120] [--zoom 1]

Every part of MODEL (default the bunny sample) gets EFFECT's default material and is drawn
orbiting at 1024x768, as `s25d bench` draws it, once with every part on the paper's field
and once with every part on the shape-aware one. The two alternate frame by frame (A B B A
...), so that a shared machine's slow seconds fall on both alike; printed per field: the
median and 10th percentile of a whole frame (renderer.render with its CPU stage, then glFinish)
and of the CPU stage alone (build_frame with its medial radii), in ms.
"""
from __future__ import annotations

import argparse
import time

from s25d.render.gl import platform as _platform  # noqa: F401  (EGL before OpenGL.GL)

# isort: split
from OpenGL import GL

from s25d.bench import scenarios
from s25d.bench.frames import median, percentile
from s25d.bench.harness import BenchOptions, BenchSession, default_model
from s25d.io.archive import load_document
from s25d.model.document import NORMAL_FIELDS, with_normal_field
from s25d.model.interpolate import interpolate_view
from s25d.render.cpu.frame import build_frame
from s25d.render.cpu.plan import shape_plans


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", nargs="?", default=None)
    parser.add_argument("--effect", default="s25d.phong")
    parser.add_argument("--frames", type=int, default=120, help="timed frames per field")
    parser.add_argument("--zoom", type=float, default=1.0, help="the fitted camera's scale times this (larger parts, larger grids)")
    args = parser.parse_args()
    session = BenchSession(BenchOptions(), lambda *_: None)
    base = load_document(args.model or default_model())
    camera = session.fitted_camera(base, args.zoom)
    spec = {s.id: s for s in session.effects.all()}[args.effect]
    docs = {field: scenarios.with_effect_everywhere(with_normal_field(base, field), spec) for field in NORMAL_FIELDS}
    angles = list(scenarios.orbit(args.frames, 0.1))
    renderer, target = session.renderer, session.target
    frame_ms: dict[str, list[float]] = {field: [] for field in NORMAL_FIELDS}
    cpu_ms: dict[str, list[float]] = {field: [] for field in NORMAL_FIELDS}
    for index, (pitch, yaw) in enumerate([angles[0]] * 10 + angles):
        order = NORMAL_FIELDS if index % 2 == 0 else NORMAL_FIELDS[::-1]
        for field in order:
            doc = docs[field]
            view = interpolate_view(doc, pitch, yaw)
            plans = shape_plans(renderer.scene(doc, view), "color", renderer.effect_compiles)[0]
            start = time.perf_counter()
            build_frame(view, camera, plans, renderer.grid, renderer.segment_px, 1)
            built = time.perf_counter()
            renderer.render(doc, view, camera, framebuffer=target.framebuffer)
            GL.glFinish()
            done = time.perf_counter()
            if index >= 10:
                cpu_ms[field].append((built - start) * 1e3)
                frame_ms[field].append((done - built) * 1e3)
    print(f"{args.model or 'bunny.s25d'}, {args.effect} on every part, zoom {args.zoom:g}, {len(angles)} frames per field,"
          " alternating")
    for field in NORMAL_FIELDS:
        print(f"{field:12s} frame {median(frame_ms[field]):7.2f} ms (p10 {percentile(frame_ms[field], 0.1):7.2f})"
              f"   CPU stage {median(cpu_ms[field]):6.2f} ms (p10 {percentile(cpu_ms[field], 0.1):6.2f})")


if __name__ == "__main__":
    main()
