"""``s25d render MODEL... -o OUT.png``: render a view headless (EGL surfaceless, no X server).

With several models, ``-o`` holds ``{name}`` (the model's file stem) and ``--jobs N``
renders N models at a time in separate processes; a model that fails is one line on
stderr and the exit code is 1, the others complete.

An effect that does not compile never passes in silence: ``--effect`` naming one is an
error (exit 1, nothing written); a model whose materials use one is drawn with their
fallback colours and a warning line per effect names the plugin, its file and line and the
compiler's message.
"""
from __future__ import annotations

import argparse
import functools
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from s25d.cli.args import (
    add_light_arguments,
    check_batch_output,
    finite_float,
    image_size,
    make_parent,
    model_output,
    output_file,
    pitch_degrees,
    samples_count,
    yaw_degrees,
)
from s25d.cli.progress import TerminalProgress, add_batch_arguments, report_batch
from s25d.effects.spec import EffectSource
from s25d.errors import S25DError
from s25d.export.batch import ProgressFn, run_batch
from s25d.model.document import NORMAL_FIELDS, Document, NormalField, with_lights, with_normal_field

MAX_SIDE = 16384


@dataclass(frozen=True)
class RenderOptions:
    """What one ``s25d render`` draws; plain values, so a batch can send it to a worker process."""

    pitch: float = 0.0
    yaw: float = 0.0
    width: int = 1024
    height: int = 768
    time: float = 0.0
    effect: str | None = None
    samples: int = 4
    normals: bool = False
    normal_field: NormalField | None = None  # every part's normal field for this render; None: each part's own
    shadows: bool = False  # every light casts shadows
    light: tuple[float, float, float] | None = None  # one view-space light in place of the model's


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "render",
        help="render a model to PNG without a display",
        description="Render MODEL at (pitch, yaw) into a PNG, headless. --normals writes the normal map "
        "(RGB = n*0.5+0.5, y up, alpha = coverage) instead of the shaded colours. With several models "
        "-o holds {name}, the model's file name without .s25d.",
    )
    add_batch_arguments(parser)
    parser.add_argument("-o", "--output", required=True, metavar="OUT.png", type=output_file(".png", patterns=("name",)),
                        help="the PNG to write (its folder is created if missing); {name} is the model's file stem")
    parser.add_argument("--pitch", type=pitch_degrees, default=0.0, help="degrees, -90..90 (default 0)")
    parser.add_argument("--yaw", type=yaw_degrees, default=0.0,
                        help="degrees, any value, wrapped into -180..180 (default 0)")
    parser.add_argument("--size", type=image_size(MAX_SIDE), default=(1024, 768),
                        help="WIDTHxHEIGHT in pixels (default 1024x768)")
    parser.add_argument("--time", type=finite_float, default=0.0, help="seconds, for animated effects (default 0)")
    parser.add_argument("--effect", default=None, help="render every part with this effect's default material")
    parser.add_argument("--samples", type=samples_count, default=4,
                        help="supersampling: 1 (none, edges still anti-aliased), 4 (2x2), 9 (3x3) or 16 (4x4) "
                        "samples per pixel (default 4)")
    parser.add_argument("--normals", action="store_true", help="write the normal field instead of colours")
    parser.add_argument("--normal-field", choices=NORMAL_FIELDS, default=None,
                        help="shade every part with this normal field for this render: the paper's eq. (1), or "
                        "shape-aware (follows bent tubes); default: each part's own (saved in the file)")
    add_light_arguments(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.effect is not None:
        check_effect_option(args.effect)
    check_batch_output(args.output, args.models)
    if "{name}" not in str(Path(args.output).parent):
        make_parent(args.output)  # an option error, before any model loads
    width, height = args.size
    options = RenderOptions(args.pitch, args.yaw, width, height, args.time, args.effect, args.samples, args.normals,
                            args.normal_field, args.shadows, args.light)
    task = functools.partial(render_file, output=args.output, options=options)
    with TerminalProgress("render", unit="images", quiet=args.quiet) as progress:
        report = run_batch(task, args.models, jobs=args.jobs, progress=progress)
    if not args.quiet:
        for model in (m for m in args.models if m in report.completed):
            print(f"wrote {model_output(args.output, model)} ({width}x{height})")
    return report_batch(report)


def drawing_warnings(doc: Document, model: str, effects: EffectSource, shaded: bool = True, renderer: Any = None) -> list[str]:
    """What to tell the user before ``doc`` is drawn: effects missing, values clamped or refused
    and, when its own materials are drawn (``shaded``), effects that do not compile (built in
    ``renderer``'s programs when given: the renderer that will draw it)."""
    from s25d.effects.params import material_messages
    from s25d.render.context import headless_context
    from s25d.render.effect_check import document_faults

    warnings = material_messages(doc, effects.get, os.path.basename(model))
    if shaded:
        headless_context()
        warnings += document_faults(doc, effects, os.path.basename(model), renderer)
    return warnings


def print_warnings(lines: list[str]) -> None:
    for line in lines:
        print(f"s25d: warning: {line}", file=sys.stderr)


@dataclass(frozen=True)
class WarnedTask:
    """A batch task (``turntable_file``, ``bake_file``) that first prints ``drawing_warnings``
    for its model; picklable, so it runs in spawned workers as the task does."""

    task: Callable[..., Any]

    def __call__(self, model: str, progress: ProgressFn | None = None, **options: Any) -> Any:
        from s25d.io.archive import load_document
        from s25d.render.renderer import EffectTable

        print_warnings(drawing_warnings(load_document(model), model, EffectTable()))
        return self.task(model, progress, **options)


def check_effect_option(effect_id: str) -> None:
    """S25DError unless ``--effect`` names an installed effect that compiles."""
    from s25d.render.context import headless_context
    from s25d.render.effect_check import compile_fault
    from s25d.render.renderer import EffectTable

    spec = EffectTable().get(effect_id)
    if spec is None:
        raise S25DError(f"--effect: no installed effect {effect_id!r}")
    headless_context()
    fault = compile_fault(spec)
    if fault is not None:
        raise S25DError(f"--effect: {fault}")


def render_file(model: str, progress: ProgressFn | None = None, *, output: str, options: RenderOptions) -> str:
    """Load one model, render it and write ``output`` (``{name}``: its stem); a batch task."""
    from s25d.io.archive import load_document
    from s25d.render.context import headless_context
    from s25d.render.renderer import EffectTable, Renderer, render_image

    doc = load_document(model)
    if options.normal_field is not None:
        doc = with_normal_field(doc, options.normal_field)
    doc = with_lights(doc, options.shadows, options.light)
    headless_context()
    effects = EffectTable()
    renderer = Renderer(effects, samples=options.samples)
    try:
        shaded = options.effect is None and not options.normals
        print_warnings(drawing_warnings(doc, model, effects, shaded, renderer))
        if progress is not None:
            progress(0, 1)
        image = render_image(
            doc, options.pitch, options.yaw, options.width, options.height, time=options.time,
            mode="normals" if options.normals else "color", effect=options.effect, renderer=renderer,
        )
    finally:
        renderer.release()
    path = model_output(output, model)
    make_parent(path)
    write_png(image, path)
    if progress is not None:
        progress(1, 1)
    return path


def write_png(image: np.ndarray, path: str) -> None:
    """Save an (H, W, 4) uint8 RGBA image as PNG; an unwritable path is a one-line error."""
    from PIL import Image

    try:
        Image.fromarray(image, "RGBA").save(path, format="PNG")
    except OSError as error:
        raise S25DError(f"{path}: cannot write: {error.strerror or error}") from None
