"""``s25d bench``: reproduce the paper's Table I on this machine and say where the time goes.

One process, one headless GL context created after LP_NUM_THREADS is pinned, one
Renderer, one offscreen multisampled framebuffer of the requested size. Every scenario
is a copy of the model with materials assigned (see scenarios.py) timed over an orbit:
warm-up frames first (shader compiles, proxy spheres, caches), then the timed frames,
then a few profiled frames for the CPU split (see callprofile.py).
"""
from __future__ import annotations

import dataclasses
import datetime
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import s25d
from s25d.bench import scenarios
from s25d.bench.machine import BenchError, describe_machine, load_average, pin_driver_thread, pin_llvmpipe_threads
from s25d.errors import S25DError
from s25d.model.document import Document, with_normal_field

MIN_TIMED_FRAMES_FOR_FIGURES = 50
SIZE_SWEEP_ZOOMS = (0.125, 0.25, 0.5, 0.75, 1.0, 1.5)
SAMPLES_SWEEP_SEGMENT_PX = (64.0, 32.0, 16.0, 8.0, 4.0, 2.0)
GOLDEN = 0.6180339887
ORBIT_FIT_STEPS = 16
ATTEMPT_SHIFT_TURNS = 1e-3

Log = Callable[[str], None]


TABLES = ("effects", "shaded", "shadows")  # (a), (b), (c) of docs/PERFORMANCE.md


@dataclass
class BenchOptions:
    """What to run; ``None`` fields take the defaults documented in docs/PERFORMANCE.md."""

    model: str | None = None
    width: int = 1024
    height: int = 768
    frames: int = 60
    warmup: int | None = None
    samples: int | None = None
    threads: int | None = None
    gl_thread: bool | None = None  # Mesa's driver thread; None: as the environment says (default on)
    profile: int | None = None
    sweeps: bool = True
    repeat: int = 1
    normal_field: str | None = None  # every part's normal field; None: each part's own
    tables: tuple[str, ...] = TABLES  # which of the tables to run (--only); the sweeps only with all of them
    parts: tuple[int, ...] | None = None  # the parts-count table on scaled models instead of the tables

    def warmup_frames(self) -> int:
        return self.warmup if self.warmup is not None else max(2, min(10, self.frames // 5))

    def profile_frames(self) -> int:
        return self.profile if self.profile is not None else max(1, min(20, self.frames // 3))


def driver_thread_label(machine: Any) -> str:
    """How the report names the driver-thread setting."""
    if "mesa" not in f"{machine.gl_vendor} {machine.gl_version}".lower():
        return "not a Mesa driver (ignored)"
    return "on (GL calls return at once; the driver works on its own thread)" if machine.gl_thread else "off (the driver works inside each GL call)"


def default_model() -> str:
    from s25d.resources import sample

    return str(sample("bunny.s25d"))


class BenchSession:
    """The GL context, renderer and target shared by every scenario of one run."""

    def __init__(self, options: BenchOptions, log: Log) -> None:
        from s25d.bench.callprofile import wrapper_overhead_s
        from s25d.bench.frames import GpuTimer
        from s25d.bench.target import offscreen_target
        from s25d.plugin_host.manager import load_effects
        from s25d.render.context import headless_context
        from s25d.render.renderer import Renderer

        self.options = options
        self.log = log
        self.lp_threads = pin_llvmpipe_threads(options.threads)
        pin_driver_thread(options.gl_thread)
        self.context = headless_context()
        self.machine = describe_machine(self.lp_threads)
        self.effects = load_effects()
        self.renderer = Renderer(self.effects) if options.samples is None else Renderer(self.effects, samples=options.samples)
        self.target = offscreen_target(options.width, options.height)
        self.gpu_timer = None if self.machine.software_renderer else GpuTimer()
        self.wrapper_overhead_s = wrapper_overhead_s()
        self.counter_overhead_s = wrapper_overhead_s(counted=True)
        self._scenario_index = 0

    def release(self) -> None:
        if self.gpu_timer is not None:
            self.gpu_timer.release()
        self.target.release()
        self.renderer.release()

    def fitted_camera(self, doc: Document, zoom: float = 1.0) -> Any:
        """A camera that frames the model over the whole orbit (fixed for a run: no jitter)."""
        from s25d.model.interpolate import interpolate_view
        from s25d.render.renderer import fit_camera

        boxes = [interpolate_view(doc, p, y).bounds() for p, y in scenarios.orbit(ORBIT_FIT_STEPS)]
        bounds = (
            min(b[0] for b in boxes), min(b[1] for b in boxes), max(b[2] for b in boxes), max(b[3] for b in boxes)
        )
        camera = fit_camera(bounds, self.options.width, self.options.height)
        return dataclasses.replace(camera, scale=camera.scale * zoom) if zoom != 1.0 else camera

    def time_scenario(self, doc: Document, camera: Any) -> dict:
        """Warm-up, timed and profiled frames of ``doc`` orbiting, ``--repeat`` attempts one after
        the other; the summary as a dict (the tables with targets use ``time_passes``)."""
        return self.time_passes([(doc, camera)])[0]

    def time_passes(self, items: list[tuple[Document, Any]], on_pass: Callable[[int], None] | None = None) -> list[dict]:
        """Each (document, camera) of a table timed ``--repeat`` times, in that many passes over
        the whole table: a slow minute of a shared machine then spoils one attempt of several
        figures, not every attempt of one, and each figure keeps its least disturbed attempt.
        A failing item's row holds ``error`` (S25DError); the others still run."""
        from s25d.bench.frames import median

        phases = []
        for _ in items:
            phases.append((self._scenario_index * GOLDEN) % 1.0)
            self._scenario_index += 1
        results: list[list] = [[] for _ in items]
        errors: dict[int, str] = {}
        for attempt in range(self.options.repeat):
            if on_pass is not None:
                on_pass(attempt)
            for index, (doc, camera) in enumerate(items):
                if index in errors:
                    continue
                try:
                    results[index].append(self._attempt(doc, camera, phases[index], attempt))
                except S25DError as error:
                    errors[index] = str(error).splitlines()[0]
        rows: list[dict[str, Any]] = []
        for index, attempts in enumerate(results):
            if index in errors:
                rows.append({"error": errors[index]})
                continue
            best = min((times for times, _, _ in attempts), key=lambda times: median(times.total))
            split = min((one for _, one, _ in attempts), key=lambda one: median(one.cpu_part_thread))
            rows.append({
                **best.summary(),
                "attempts_frame_ms": [round(median(times.total), 3) for times, _, _ in attempts],
                "cpu": split.summary(),
                "drawn_fraction": attempts[-1][2],
            })
        return rows

    def _attempt(self, doc: Document, camera: Any, phase: float, attempt: int) -> tuple[Any, Any, float]:
        """One attempt of a figure: warm-up frames, a full orbit of timed frames (shifted a little
        per attempt: no angle repeats), then the profiled frames (the same ones every attempt);
        with the share of drawn pixels of its last frame."""
        from OpenGL import GL

        from s25d.bench.frames import profile_frames, run_frames
        from s25d.model.interpolate import interpolate_view

        opts = self.options
        warmup, frames, profiled = opts.warmup_frames(), opts.frames, opts.profile_frames()
        angles = list(scenarios.orbit(warmup, phase + 0.5 + attempt * ATTEMPT_SHIFT_TURNS))
        angles += list(scenarios.orbit(frames, phase + attempt * ATTEMPT_SHIFT_TURNS))
        angles += list(scenarios.orbit(profiled, phase + 0.25))
        renderer, target, gpu = self.renderer, self.target, self.gpu_timer

        planned: list[float] = [0.0]  # seconds of the last frame's scene + plan (the CPU stage)

        def render(index: int) -> tuple[float, float]:
            """One frame through the pipeline's stages; (interpolation s, scene + plan + draw s)."""
            pitch, yaw = angles[index]
            start = time.perf_counter()
            view = interpolate_view(doc, pitch, yaw)
            interpolated = time.perf_counter()
            plan = renderer.plan(renderer.scene(doc, view), camera, time=index / 30.0)
            drawing = time.perf_counter()
            renderer.draw(plan, framebuffer=target.framebuffer)
            planned[0] = drawing - interpolated
            return interpolated - start, time.perf_counter() - interpolated

        def timed_frame(index: int) -> tuple[float, float, float, float | None]:
            if gpu is not None:
                gpu.begin()
            interpolate_s, render_s = render(index)
            start = time.perf_counter()
            if gpu is not None:
                gpu.end()
            GL.glFinish()
            finish_s = time.perf_counter() - start
            return interpolate_s, render_s, finish_s, gpu.read_ms() if gpu is not None else None

        def profiled_frame(index: int) -> tuple[float, float, dict[str, float] | None]:
            interpolate_s, render_s = render(index)
            return interpolate_s, render_s, renderer_stages(renderer, planned[0])

        times = run_frames(timed_frame, warmup, frames)
        split = profile_frames(profiled_frame, warmup + frames, profiled, self.wrapper_overhead_s, self.counter_overhead_s)
        return times, split, self.drawn_fraction(doc)

    def drawn_fraction(self, doc: Document) -> float:
        """The share of pixels of the last frame that differ from the background: a guard
        against timing an empty picture."""
        pixels = self.target.pixels().astype(np.int16)
        background = np.round(np.asarray(doc.background) * 255.0).astype(np.int16)
        if background[3] == 0:
            differs = pixels[..., 3] > 2
        else:
            differs = np.abs(pixels[..., :3] - background[:3]).max(axis=2) > 2
        return round(float(differs.mean()), 4)


def antialias_label(renderer: Any) -> str:
    """How the renderer anti-aliases, in words: edge fringes always, plus its multisampling mode
    when it takes more than one sample per pixel."""
    mode = getattr(renderer, "antialias", "?")
    samples = getattr(renderer, "samples", 0)
    return f"fringes + {mode} ({samples} samples per pixel)" if samples > 1 else "fringes (1 sample per pixel)"


def renderer_stages(renderer: Any, plan_s: float) -> dict[str, float] | None:
    """The seconds of the last frame's stages: ``plan_s``, its scene and plan (the CPU stage,
    timed by the caller around ``Renderer.plan``), and the renderer's own split of its ``draw``
    (``Renderer.timing``), if it keeps one."""
    timing = getattr(renderer, "timing", None)
    if timing is None:
        return None
    return {
        "contours": plan_s,
        "upload": timing.upload_ms / 1e3,
        "draw_submit": timing.draw_ms / 1e3,
        "proxy_spheres": timing.proxy_ms / 1e3,
    }


def _guarded(label: str, log: Log, measure: Callable[[], dict]) -> dict:
    """Run one scenario; a failing effect is reported in its row, not fatal to the run."""
    try:
        return measure()
    except S25DError as error:
        log(f"  {label}: failed: {str(error).splitlines()[0]}")
        return {"error": str(error).splitlines()[0]}


def _pass_logger(session: BenchSession, log: Log) -> Callable[[int], None] | None:
    repeat = session.options.repeat
    return (lambda attempt: log(f"  pass {attempt + 1} of {repeat}")) if repeat > 1 else None


def bench_effects(session: BenchSession, doc: Document, camera: Any, log: Log) -> list[dict]:
    """Table I (a): every fill part with one effect's default material, per effect (``--repeat``
    passes over all effects)."""
    specs = session.effects.all()
    measured = session.time_passes([(scenarios.with_effect_everywhere(doc, spec), camera) for spec in specs],
                                   _pass_logger(session, log))
    rows = []
    for spec, figures in zip(specs, measured):
        row = {"effect": spec.id, "name": spec.name, **figures}
        if "error" in figures:
            log(f"  {spec.id}: failed: {figures['error']}")
        log(format_row(spec.id, row))
        rows.append(row)
    return rows


def bench_shaded_counts(session: BenchSession, doc: Document, camera: Any, log: Log) -> dict[str, list[dict]]:
    """Table I (b): k parts shaded, the others solid; with Phong, and with the paper's random mix."""
    by_id = {spec.id: spec for spec in session.effects.all()}
    mixes = {"phong": [by_id[scenarios.PHONG]] if scenarios.PHONG in by_id else []}
    mixes["mixed"] = [by_id[effect] for effect in scenarios.MIXED_EFFECTS if effect in by_id]
    result: dict[str, list[dict]] = {}
    for mix, specs in mixes.items():
        rows = []
        if not specs:
            log(f"  ({mix}: no such effect installed)")
        counts = scenarios.shaded_counts(doc) if specs else []
        measured = session.time_passes([(scenarios.with_shaded_parts(doc, specs, count), camera) for count in counts],
                                       _pass_logger(session, log)) if counts else []
        for count, figures in zip(counts, measured):
            row = {"shaded": count, **figures}
            if "error" in figures:
                log(f"  {mix} {count}: failed: {figures['error']}")
            log(format_row(f"{mix}: {count} shaded", row))
            rows.append(row)
        result[mix] = rows
    return result


def bench_shadows(session: BenchSession, doc: Document, camera: Any, log: Log) -> list[dict]:
    """Cast shadows: Phong everywhere without shadows and with one shadow-casting light, timed
    in the same passes one after the other (their ratio is a target)."""
    by_id = {spec.id: spec for spec in session.effects.all()}
    if scenarios.PHONG not in by_id:
        log(f"  ({scenarios.PHONG}: no such effect installed)")
        return []
    phong = scenarios.with_effect_everywhere(doc, by_id[scenarios.PHONG])
    plain = dataclasses.replace(phong, lights=[dataclasses.replace(light, cast_shadows=False) for light in phong.lights])
    items = [("phong", plain), ("phong + shadows", scenarios.with_shadow_light(phong))]
    measured = session.time_passes([(item, camera) for _, item in items], _pass_logger(session, log))
    rows = []
    for (label, _), figures in zip(items, measured):
        row = {"scenario": label, "shadows": label != "phong", **figures}
        if "error" in figures:
            log(f"  {label}: failed: {figures['error']}")
        log(format_row(label, row))
        rows.append(row)
    return rows


def bench_size_sweep(session: BenchSession, doc: Document, log: Log) -> list[dict]:
    """Frame time against the model's size on screen (Phong everywhere, zoomed camera)."""
    by_id = {spec.id: spec for spec in session.effects.all()}
    if scenarios.PHONG not in by_id:
        return []
    variant = scenarios.with_effect_everywhere(doc, by_id[scenarios.PHONG])
    rows = []
    for zoom in SIZE_SWEEP_ZOOMS:
        camera = session.fitted_camera(doc, zoom)
        row = {"zoom": zoom, "model_height_px": round(_model_height_px(doc, camera), 1)}
        row.update(_guarded(f"zoom {zoom}", log, lambda camera=camera: session.time_scenario(variant, camera)))
        log(format_row(f"zoom {zoom:g} ({row['model_height_px']:.0f} px)", row))
        rows.append(row)
    return rows


def bench_samples_sweep(session: BenchSession, doc: Document, camera: Any, log: Log) -> list[dict]:
    """Frame time against contour samples per part (Phong everywhere, segment length forced).

    The renderer picks each part's segment count from its length on screen, clamped to a
    range; the sweep lifts the upper clamp and sets the segment length, so the count
    follows the setting.
    """
    from s25d.render.cpu import contour

    by_id = {spec.id: spec for spec in session.effects.all()}
    if scenarios.PHONG not in by_id:
        return []
    variant = scenarios.with_effect_everywhere(doc, by_id[scenarios.PHONG])
    renderer = session.renderer
    saved = renderer.segment_px, contour.MAX_SEGMENTS
    rows = []
    try:
        contour.MAX_SEGMENTS = 1 << 14
        for segment_px in SAMPLES_SWEEP_SEGMENT_PX:
            renderer.segment_px = segment_px
            row = {"segment_px": segment_px, "samples_per_part": round(_samples_per_part(session, doc, camera), 1)}
            row.update(_guarded(f"segment {segment_px} px", log, lambda: session.time_scenario(variant, camera)))
            log(format_row(f"{row['samples_per_part']:.0f} samples/part", row))
            rows.append(row)
    finally:
        renderer.segment_px, contour.MAX_SEGMENTS = saved
    return rows


def bench_parts(session: BenchSession, counts: tuple[int, ...], log: Log) -> list[dict]:
    """Frame time against the number of parts (s25d.bench.scaled: the same covered area at
    every count), every part solid, then every part Phong; ``--repeat`` passes over the table."""
    from s25d.bench.scaled import scaled_model

    by_id = {spec.id: spec for spec in session.effects.all()}
    effects = [effect for effect in (scenarios.SOLID, scenarios.PHONG) if effect in by_id]
    items, labels = [], []
    for count in counts:
        doc = scaled_model(count)
        camera = session.fitted_camera(doc)
        for effect in effects:
            items.append((scenarios.with_effect_everywhere(doc, by_id[effect]), camera))
            labels.append((count, effect))
    measured = session.time_passes(items, _pass_logger(session, log))
    rows: dict[int, dict] = {}
    for (count, effect), figures in zip(labels, measured):
        rows.setdefault(count, {"parts": count})[effect] = figures
        log(format_row(f"{count} parts, {effect}", figures))
    return list(rows.values())


def _samples_per_part(session: BenchSession, doc: Document, camera: Any) -> float:
    """Mean contour segments per fill part at the front view, at the renderer's settings."""
    from s25d.model.interpolate import interpolate_view
    from s25d.render.cpu.contour import contour_samples

    renderer = session.renderer
    scene = renderer.scene_camera(camera)
    step = renderer.segment_px * renderer.supersampling
    shapes = [shape for shape in interpolate_view(doc, 0.0, 0.0).shapes if shape.kind == "fill"]
    counts = [len(contour_samples(shape, scene, step).segments) for shape in shapes]
    return float(np.mean(counts)) if counts else 0.0


def _model_height_px(doc: Document, camera: Any) -> float:
    from s25d.model.interpolate import interpolate_view

    xmin, ymin, xmax, ymax = interpolate_view(doc, 0.0, 0.0).bounds()
    return (ymax - ymin) * camera.scale


def format_row(label: str, row: dict) -> str:
    """One line of the live log: label, fps, frame ms, CPU part ms."""
    if "error" in row:
        return f"  {label:<28} error: {row['error']}"
    cpu = row["cpu"]
    return (
        f"  {label:<28} {row['fps']:8.1f} fps  {row['frame_ms']:8.2f} ms"
        f"  (p90 {row['frame_ms_p90']:.2f}; CPU time {row['process_cpu_ms']:.1f}, main thread {row['main_thread_cpu_ms']:.1f})"
        f"  cpu part {cpu['cpu_part_ms']:.2f} ms (CPU time {cpu['cpu_part_thread_ms']:.2f})"
        f"  [interp {cpu['interpolate_ms']:.2f} upload {cpu['upload_ms']:.2f} python {cpu['draw_python_ms']:.2f}"
        f" in-draw-calls {cpu['in_draw_calls_ms']:.2f}; {cpu['draw_calls']} draws]"
    )


def run_benchmark(options: BenchOptions, log: Log = print) -> dict:
    """Run every part of the benchmark and return the report (see docs/PERFORMANCE.md)."""
    from s25d.io.archive import load_document

    if options.width <= 0 or options.height <= 0:
        raise BenchError(f"--size: width and height must be positive, got {options.width}x{options.height}")
    if options.frames < 1:
        raise BenchError(f"--frames: must be at least 1, got {options.frames}")
    if not 1 <= options.repeat <= 10:
        raise BenchError(f"--repeat: must be between 1 and 10, got {options.repeat}")
    unknown = [table for table in options.tables if table not in TABLES]
    if unknown or not options.tables:
        raise BenchError(f"--only: expected some of {', '.join(TABLES)}, got {','.join(options.tables) or 'nothing'}")
    if options.warmup is not None and options.warmup < 0:
        raise BenchError(f"--warmup: must be 0 or more, got {options.warmup}")
    if options.samples is not None and not 0 <= options.samples <= 16:
        raise BenchError(f"--samples: must be between 0 and 16, got {options.samples}")
    model = options.model or default_model()
    if not Path(model).is_file():
        raise BenchError(f"{model}: no such model file")
    load_start = load_average()
    started = time.perf_counter()
    session = BenchSession(options, log)
    try:
        doc = load_document(model)
        if options.normal_field is not None:
            doc = with_normal_field(doc, options.normal_field)  # type: ignore[arg-type]
        machine = session.machine
        log(f"renderer: {machine.renderer} / OpenGL {machine.gl_version}")
        log(f"LP_NUM_THREADS={machine.lp_num_threads} (cores: {machine.cores}; {machine.cpu})")
        log(f"driver thread (mesa_glthread): {driver_thread_label(machine)}")
        log(f"load average at start: {load_start[0]:.2f} {load_start[1]:.2f} {load_start[2]:.2f}")
        if machine.gl_debug:
            log("warning: S25D_GL_DEBUG is on: GL error checking slows every call; figures are pessimistic")
        if options.frames < MIN_TIMED_FRAMES_FOR_FIGURES:
            log(f"note: {options.frames} timed frames per figure; the published figures use at least {MIN_TIMED_FRAMES_FOR_FIGURES}")
        shown = "generated models of " + ", ".join(map(str, options.parts)) + " parts" if options.parts else \
            f"{model} ({len(doc.parts)} parts, {len(scenarios.fill_parts(doc))} fills)"
        log(f"model: {shown};"
            f" {options.width}x{options.height}, anti-aliasing: {antialias_label(session.renderer)};"
            f" {options.warmup_frames()} warm-up + {options.frames} timed frames per figure")
        if options.normal_field is not None:
            log(f"normal field: {options.normal_field} on every part")
        effects: list[dict] = []
        shaded: dict[str, list[dict]] = {}
        shadows: list[dict] = []
        sweeps: dict[str, list[dict]] = {}
        if options.parts is not None:
            log("parts: frame time against the number of parts (generated ellipsoids, the same covered area):")
            sweeps["parts"] = bench_parts(session, options.parts, log)
        else:
            camera = session.fitted_camera(doc)
            if "effects" in options.tables:
                log("(a) every part with one effect's default material, orbiting:")
                effects = bench_effects(session, doc, camera, log)
            if "shaded" in options.tables:
                log("(b) shaded parts, the others solid:")
                shaded = bench_shaded_counts(session, doc, camera, log)
            if "shadows" in options.tables:
                log("(c) cast shadows: Phong everywhere, without and with one shadow-casting light:")
                shadows = bench_shadows(session, doc, camera, log)
        if options.sweeps and options.parts is None and set(options.tables) == set(TABLES):
            log("scaling: frame time against size on screen (Phong everywhere):")
            sweeps["size"] = bench_size_sweep(session, doc, log)
            log("scaling: frame time against contour samples per part (Phong everywhere):")
            sweeps["samples"] = bench_samples_sweep(session, doc, camera, log)
    finally:
        session.release()
    from s25d.bench.report import evaluate_targets

    report = {
        "s25d_version": s25d.__version__,
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "model": model,
        "parts": len(doc.parts),
        "fill_parts": len(scenarios.fill_parts(doc)),
        "size": [options.width, options.height],
        "samples": session.renderer.samples,
        "antialias": antialias_label(session.renderer),
        "warmup_frames": options.warmup_frames(),
        "frames": options.frames,
        "profiled_frames": options.profile_frames(),
        "repeat": options.repeat,
        "normal_field": options.normal_field,
        "tables": [table for table in TABLES if table in options.tables],
        "machine": machine.as_dict(),
        "load_average": {"start": list(load_start), "end": list(load_average())},
        "effects": effects,
        "shaded_parts": shaded,
        "shadows": shadows,
        "sweeps": sweeps,
        "wall_s": round(time.perf_counter() - started, 1),
    }
    report["targets"] = evaluate_targets(report)
    return report
