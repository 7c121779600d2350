"""What clipping between parts costs: the bunny as shipped against the bunny with its eyes and
cheeks clipped to the head, in one process, in alternating blocks of one orbit each.

    .venv/bin/python tools/bench_clip.py [EFFECT] [--blocks 6] [--orientations 36]

Without EFFECT every part keeps its own material (as authored); with one, every part gets that
effect's default material. Each block renders the orbit (pitch 10°, 1024x768, fringes only) and
waits for the GPU after every frame; blocks alternate A, B, B, A, ... so that a slow spell of a
shared machine falls on both. Prints, per model, the CPU time per frame of the calling thread and
of the whole process (llvmpipe's threads included), wall time and draw calls, then the lowest
block's and the median block's difference (docs/PERFORMANCE.md, "Clipping between parts").
"""
from __future__ import annotations

import argparse
import statistics
import time

from s25d.render.gl import platform as _platform  # noqa: F401  (EGL before OpenGL.GL)

# isort: split
from OpenGL import GL

from s25d.bench.harness import default_model
from s25d.io.archive import load_document
from s25d.model.document import Clip, Document
from s25d.model.interpolate import interpolate_view
from s25d.plugin_host.manager import load_effects
from s25d.render.context import headless_context
from s25d.render.cpu.camera import fit_camera
from s25d.render.cpu.materials import with_effect_everywhere
from s25d.render.gl.targets import RenderTarget
from s25d.render.renderer import Renderer

CLIPPED = ("eye-left", "eye-right", "cheek-left", "cheek-right")


def clipped(doc: Document) -> Document:
    """The bunny with its eyes and cheeks clipped inside the head."""
    for part_id in CLIPPED:
        doc.part(part_id).clip = Clip("head")
    return doc


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("effect", nargs="?", default=None)
    parser.add_argument("--blocks", type=int, default=6)
    parser.add_argument("--orientations", type=int, default=36)
    args = parser.parse_args()
    headless_context()
    effects = load_effects(disable="third-party")
    renderer = Renderer(effects, samples=1)
    target = RenderTarget(1024, 768)
    orbits = {}
    for key, doc in (("A", load_document(default_model())), ("B", clipped(load_document(default_model())))):
        frames = []
        for step in range(args.orientations):
            view = interpolate_view(doc, 10.0, -180.0 + 360.0 * step / args.orientations)
            drawn, view = with_effect_everywhere(doc, view, args.effect) if args.effect else (doc, view)
            frames.append((drawn, view, fit_camera(view, 1024, 768)))
        orbits[key] = frames

    def block(key: str) -> tuple[float, float, float, float]:
        thread, process, wall, draws = time.thread_time(), time.process_time(), time.perf_counter(), 0
        for doc, view, camera in orbits[key]:
            draws += renderer.render(doc, view, camera, framebuffer=target.id).draw_calls
            GL.glFinish()
        n = len(orbits[key]) / 1e3
        return (time.thread_time() - thread) / n, (time.process_time() - process) / n, (time.perf_counter() - wall) / n, draws / n / 1e3

    block("A"), block("B")  # warm: programs, spheres, caches
    results: dict[str, list[tuple[float, float, float, float]]] = {"A": [], "B": []}
    for index in range(args.blocks):
        for key in ("AB" if index % 2 == 0 else "BA"):
            results[key].append(block(key))
    for key, label in (("A", "as shipped"), ("B", "4 parts clipped")):
        rows = results[key]
        print(f"{key} {label:16s} thread ms {[round(r[0], 2) for r in rows]}  process ms {[round(r[1], 2) for r in rows]}  "
              f"wall ms {[round(r[2], 1) for r in rows]}  draws {rows[0][3]:.1f}")
    for index, name in ((0, "thread"), (1, "process")):
        low_a, low_b = (min(r[index] for r in results[k]) for k in "AB")
        mid_a, mid_b = (statistics.median(r[index] for r in results[k]) for k in "AB")
        print(f"{name:8s} lowest {low_a:.2f} -> {low_b:.2f} ms ({low_b / low_a - 1:+.1%}), "
              f"median {mid_a:.2f} -> {mid_b:.2f} ms ({mid_b / mid_a - 1:+.1%})")
    target.release()
    renderer.release()


if __name__ == "__main__":
    main()
