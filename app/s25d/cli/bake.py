"""``s25d bake MODEL... -o OUT/``: sprite sheets (colour, albedo, normal, depth) and a JSON manifest.

Each model becomes ``OUT/NAME_color.png``, ``NAME_albedo.png``, ``NAME_normal.png``,
``NAME_depth.png`` and ``NAME.json`` (NAME is the file stem); ``--engine`` picks the
conventions of a game engine (``s25d.export.engines``). Several models with ``--jobs N`` bake in parallel
processes; a model that fails is one line on stderr and the exit code is 1, the others
complete.
"""
from __future__ import annotations

import argparse
import functools
from collections.abc import Callable
from pathlib import Path

from s25d.cli.args import (
    add_light_arguments,
    image_size,
    int_in,
    pitch_list,
    positive_float,
    samples_count,
    yaw_degrees,
)
from s25d.cli.progress import TerminalProgress, add_batch_arguments, report_batch
from s25d.cli.render import WarnedTask
from s25d.errors import S25DError
from s25d.export.bake import ALL_MAPS, DEPTH_BITS, BakeOptions, bake_file, plan_cells
from s25d.export.batch import run_batch
from s25d.export.engines import COLOR_SPACES, ENGINES, PIVOT_RULES

MAX_CELL_SIDE = 8192
cell_size = image_size(MAX_CELL_SIDE, single=True)
"""``256`` or ``256x128`` (width x height) in pixels."""


def map_list(text: str) -> tuple[str, ...]:
    kinds = tuple(part.strip() for part in text.split(","))
    if not all(kinds) or any(kind not in ALL_MAPS for kind in kinds):
        raise argparse.ArgumentTypeError(f"{text!r}: choose from {','.join(ALL_MAPS)}")
    return kinds


def one_of(values: tuple[str, ...]) -> Callable[[str], str]:
    """An argparse type accepting one of ``values``, whose error lists them all."""

    def parse(text: str) -> str:
        if text not in values:
            raise argparse.ArgumentTypeError(f"{text!r}: choose from {', '.join(values)}")
        return text

    return parse


def depth_bits(text: str) -> int:
    return int(one_of(tuple(str(bits) for bits in DEPTH_BITS))(text))


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "bake",
        help="bake sprite sheets (colour, albedo, normal map, depth) and a JSON manifest",
        description="Render every direction (and animation frame) of each model into sprite sheets "
        "that share one layout, with a JSON manifest of frame rects, directions and pivot.",
    )
    add_batch_arguments(parser)
    parser.add_argument("-o", "--output", required=True, metavar="OUT", help="output folder (created if missing)")
    parser.add_argument("--yaws", type=int, default=8, metavar="N", help="directions round the model (default 8)")
    parser.add_argument("--yaw-offset", type=yaw_degrees, default=0.0, metavar="DEG", help="yaw of the first direction (any value, wrapped; default 0)")
    parser.add_argument("--pitches", type=pitch_list, default=(0.0,), metavar="DEG[,DEG...]",
                        help="pitches in degrees (default 0; a negative first one as --pitches=-30,0)")
    parser.add_argument("--frames", type=int, default=1, metavar="F", help="animation frames per direction (default 1)")
    parser.add_argument("--fps", type=positive_float, default=12.0, metavar="R", help="frame rate of the animation (default 12)")
    parser.add_argument("--size", type=cell_size, default=(256, 256), metavar="N|WxH", help="cell size in pixels (default 256)")
    parser.add_argument("--padding", type=int_in(0), default=2, metavar="PX", help="gutter around each cell (default 2)")
    parser.add_argument("--no-extrude", dest="extrude", action="store_false", help="leave gutters transparent instead of repeating edge pixels")
    parser.add_argument("--no-bleed", dest="bleed", action="store_false",
                        help="leave transparent pixels black instead of the nearest sprite colour")
    parser.add_argument("--pot", action="store_true", help="round sheet sides up to powers of two")
    parser.add_argument("--columns", type=int_in(1), default=None, metavar="N", help="cells per sheet row (default: frames, or yaws)")
    parser.add_argument("--engine", type=one_of(tuple(ENGINES)), default="generic", metavar="|".join(ENGINES),
                        help="the game engine's conventions (normal-map green, colour space, pivot): godot3 = down, "
                        "srgb, ground; godot4 and unity = up, srgb, ground; generic = up, srgb, origin (default generic)")
    parser.add_argument("--normal-green", type=one_of(("up", "down")), default=None, metavar="up|down",
                        help="normal map green channel: up = +y up (OpenGL: Godot 4, Unity), down = +y down "
                        "(DirectX, Unreal, and Godot 3's 2D lights, which read canvas y down); default from --engine")
    parser.add_argument("--normal-space", type=one_of(("view", "model")), default="view", metavar="view|model",
                        help="normals as seen in each frame (sprites) or in model space")
    parser.add_argument("--color-space", type=one_of(COLOR_SPACES), default=None, metavar="|".join(COLOR_SPACES),
                        help="colour and albedo sheets as sRGB (what engines import sprites as) or linear values; default from --engine")
    parser.add_argument("--pivot", type=one_of(PIVOT_RULES), default=None, metavar="|".join(PIVOT_RULES),
                        help="the manifest's pivot: the model's origin, the ground point under it (the feet), or the "
                        "centre of the covered box; whole pixels; default from --engine")
    parser.add_argument("--maps", type=map_list, default=ALL_MAPS, metavar="LIST",
                        help="which sheets: color (lit, pre-lit sprites), albedo (unlit, for engine lights), normal, depth "
                        "(default all)")
    parser.add_argument("--depth-bits", type=depth_bits, default=16, metavar="8|16",
                        help="depth sheet precision: 16-bit (default) or 8-bit gray PNG, near white")
    parser.add_argument("--samples", type=samples_count, default=4, metavar="N",
                        help="supersampling: 1 (none, edges still anti-aliased), 4, 9 or 16 samples per pixel (default 4)")
    add_light_arguments(parser)
    parser.set_defaults(func=run)


def options_from(args: argparse.Namespace) -> BakeOptions:
    width, height = args.size
    options = BakeOptions(
        yaws=args.yaws, yaw_offset=args.yaw_offset, pitches=tuple(args.pitches), frames=args.frames, fps=args.fps,
        width=width, height=height, padding=args.padding, extrude=args.extrude, power_of_two=args.pot,
        columns=args.columns, normal_space=args.normal_space, normal_green=args.normal_green,
        maps=tuple(args.maps), samples=args.samples, bleed=args.bleed, engine=args.engine,
        color_space=args.color_space, pivot=args.pivot, depth_bits=args.depth_bits,
        shadows=args.shadows, light=args.light,
    )
    plan_cells(options)  # every option, the sheet layout included, is checked before any model loads
    return options


def check_distinct_names(models: list[str]) -> None:
    """Two models with one file stem would overwrite each other's sheets."""
    seen: dict[str, str] = {}
    for model in models:
        stem = Path(model).stem
        if stem in seen:
            raise S25DError(f"{seen[stem]} and {model} would both write {stem}.json: rename one")
        seen[stem] = model


def run(args: argparse.Namespace) -> int:
    options = options_from(args)
    check_distinct_names(args.models)
    out_dir = Path(args.output)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise S25DError(f"{out_dir}: cannot create the output folder: {error.strerror}") from None
    task = functools.partial(WarnedTask(bake_file), out_dir=str(out_dir), options=options)
    with TerminalProgress("bake", quiet=args.quiet) as progress:
        report = run_batch(task, args.models, jobs=args.jobs, progress=progress)
    if not args.quiet:
        for model in (m for m in args.models if m in report.completed):
            print(f"wrote {out_dir / Path(model).stem}.json and its sheets")
    return report_batch(report)
