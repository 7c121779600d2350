"""Frame rate of the real editor window while orbiting the bunny with Phong on every part.

Issue 7's "feel" figure, measured through the whole editor path (the viewport's QOpenGLWindow
in its window container, the renderer, the QPainter overlays, the buffer swap and Qt's events),
not only the renderer:

    xvfb-run -a -s "-screen 0 1600x1000x24" .venv/bin/python tools/bench_editor.py [--frames 120]

Every frame sets a new orientation (so the model is re-interpolated), repaints synchronously
(paintGL, then the swap that puts the picture in the X window), waits for GL to finish and lets
Qt process its events; the median wall time per frame is reported. The swap interval is 0 so
that a vsync wait cannot cap the rate. ``--samples`` overrides the surface's sample count
(the editor's rule: 4 on a GPU, single-sampled on a software renderer).

A second figure is the rate the editor itself keeps while orbiting: for ``--orbit-seconds`` the
event loop runs freely while a zero-interval timer turns the model (``Viewport.orbit``, what a
middle-button drag calls) at every pass, so frames come from Qt's own update requests.
"""
from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", nargs="?", default=str(ROOT / "samples" / "bunny.s25d"))
    parser.add_argument("--frames", type=int, default=120)
    parser.add_argument("--effect", default="s25d.phong")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--samples", type=int, choices=(0, 4), help="surface samples instead of the editor's rule")
    parser.add_argument("--orbit-seconds", type=float, default=3.0)
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))

    from s25d.ui.app import configure_qt_gl

    configure_qt_gl()
    from OpenGL import GL
    from PyQt6.QtCore import QSettings, QTimer
    from PyQt6.QtGui import QSurfaceFormat
    from PyQt6.QtWidgets import QApplication

    from s25d.model.document import Material
    from s25d.model.interpolate import invalidate
    from s25d.ui import viewport as viewport_module
    from s25d.ui.main_window import MainWindow

    fmt = QSurfaceFormat.defaultFormat()
    fmt.setSwapInterval(0)
    QSurfaceFormat.setDefaultFormat(fmt)
    if args.samples is not None:
        viewport_module.surface_samples = lambda _renderer: args.samples

    app = QApplication.instance() or QApplication(sys.argv[:1])
    scratch = Path(tempfile.mkdtemp())
    window = MainWindow(QSettings(str(scratch / "s.ini"), QSettings.Format.IniFormat), scratch / "recovery")
    window.show()
    window.open_path(args.model)
    doc = window.editor.doc
    doc.materials["bench"] = Material("bench", args.effect, name="bench")
    for part in doc.parts:
        if part.kind == "fill":
            part.material = "bench"
            for view in part.views.values():
                view.material = None
    invalidate(doc)  # edited in place, not through commands: the interpolator must be told
    window.resize(window.width() + width - window.viewport.width(), window.height() + height - window.viewport.height())
    for _ in range(20):
        app.processEvents()
    viewport = window.viewport
    viewport.makeCurrent()
    samples = int(GL.glGetIntegerv(GL.GL_SAMPLES))
    viewport.doneCurrent()
    print(f"viewport {viewport.width()}x{viewport.height()} ({type(viewport).__bases__[0].__name__}), "
          f"GL_SAMPLES of the window surface: {samples}, swap interval {viewport.format().swapInterval()}, "
          f"{viewport.gl_renderer_string}", flush=True)
    times, paints, splits = [], [], []
    for frame in range(args.frames + 10):
        yaw = -180.0 + 360.0 * frame / (args.frames + 10)
        window.editor.set_orientation(15.0 * (1 if frame % 2 else -1) * (frame % 7) / 7, yaw)
        start = time.perf_counter()
        viewport.repaint()
        t1 = time.perf_counter()
        viewport.makeCurrent()
        GL.glFinish()
        viewport.doneCurrent()
        t2 = time.perf_counter()
        app.processEvents()
        if frame >= 10:
            times.append((time.perf_counter() - start) * 1e3)
            paints.append(viewport.last_frame_ms)
            splits.append(((t1 - start) * 1e3, (t2 - t1) * 1e3, (time.perf_counter() - t2) * 1e3))
    median = statistics.median(times)
    print(f"{args.effect} on every part: median frame {median:.1f} ms ({1000 / median:.1f} fps), "
          f"paintGL {statistics.median(paints):.1f} ms, over {len(times)} frames")
    parts = [statistics.median(column) for column in zip(*splits)]
    print(f"split: repaint + swap {parts[0]:.1f} ms, glFinish {parts[1]:.1f} ms, Qt events {parts[2]:.1f} ms")
    turning = QTimer()
    turning.setInterval(0)
    turning.timeout.connect(lambda: viewport.orbit(2.0, 0.3))
    frames, start = viewport.frames_drawn, time.perf_counter()
    turning.start()
    while time.perf_counter() - start < args.orbit_seconds:
        app.processEvents()
    turning.stop()
    rate = (viewport.frames_drawn - frames) / (time.perf_counter() - start)
    print(f"orbiting through Qt's update requests: {rate:.1f} fps over {args.orbit_seconds:g} s")
    window.editor.stack.setClean()
    window.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
