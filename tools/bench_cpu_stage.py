"""Time the CPU stages of a frame warm, without drawing: what the code costs, not the machine's mood.

    .venv/bin/python tools/bench_cpu_stage.py [EFFECT] [--rounds 7] [--orientations 60] [--normal-field F]

The bunny sample, every part with EFFECT's default material (default s25d.phong), at 1024x768
as `s25d bench` fits it. Each round runs each stage over the same orbit's orientations back to
back (interpolation; the renderer's plan; build_frame, the whole CPU stage; lights and the host
block) and the lowest mean per orientation over the rounds is printed, in ms. Run back to back,
the caches stay warm, so the figures move little with the load of the machine (a few percent)
and show what a code change saves; the benchmark's CPU part of a frame is larger (the
rasteriser's threads use the caches between frames: docs/PERFORMANCE.md).
"""
from __future__ import annotations

import argparse
import time

from s25d.render.gl import platform as _platform  # noqa: F401  (EGL before OpenGL.GL)

# isort: split
from s25d.bench import scenarios
from s25d.bench.harness import BenchOptions, BenchSession, default_model
from s25d.io.archive import load_document
from s25d.model.anchors import view_rotation
from s25d.model.document import NORMAL_FIELDS, with_normal_field
from s25d.model.interpolate import interpolate_view
from s25d.render.cpu.frame import build_frame
from s25d.render.cpu.host_block import light_state, pack
from s25d.render.cpu.plan import shape_plans


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("effect", nargs="?", default="s25d.phong")
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--orientations", type=int, default=60)
    parser.add_argument("--normal-field", choices=NORMAL_FIELDS, default=None, help="every part's normal field")
    args = parser.parse_args()
    session = BenchSession(BenchOptions(), lambda *_: None)
    doc = load_document(default_model())
    if args.normal_field is not None:
        doc = with_normal_field(doc, args.normal_field)
    camera = session.fitted_camera(doc)
    doc = scenarios.with_effect_everywhere(doc, {spec.id: spec for spec in session.effects.all()}[args.effect])
    angles = list(scenarios.orbit(args.orientations, 0.1))
    renderer = session.renderer
    views = [interpolate_view(doc, pitch, yaw) for pitch, yaw in angles]
    plans = [shape_plans(renderer.scene(doc, view), "color", renderer.effect_compiles)[0] for view in views]

    def interpolation() -> None:
        for pitch, yaw in angles:
            interpolate_view(doc, pitch, yaw)

    def plan() -> None:
        for view in views:
            renderer.scene(doc, view)

    def build() -> None:
        for view, chosen in zip(views, plans):
            build_frame(view, camera, chosen, renderer.grid, renderer.segment_px, 1)

    def lights() -> None:
        for view in views:
            rotation = view_rotation(view.pitch, view.yaw)
            pack(rotation, light_state(doc, rotation), 0.0, camera, renderer.grid, 1)

    stages = {"interpolate": interpolation, "plan": plan, "build_frame": build, "lights+pack": lights}
    best = {name: float("inf") for name in stages}
    for _ in range(args.rounds):
        for name, stage in stages.items():
            start = time.perf_counter()
            stage()
            best[name] = min(best[name], (time.perf_counter() - start) / len(angles) * 1e3)
    for name, ms in best.items():
        print(f"{name:12s} {ms:.3f} ms")
    print(f"{'total':12s} {sum(best.values()):.3f} ms")


if __name__ == "__main__":
    main()
