"""``s25d turntable MODEL... --frames 72 -o OUT.gif``: the model orbiting, for sharing and review.

The output's name picks the format: ``.gif``, ``.apng`` or ``.png`` (animated PNG), or a
pattern such as ``frames/turn_{frame:04d}.png`` (or ``%04d``) for a PNG sequence. With
several models, ``-o`` is a folder (``--format`` picks the type) or a name holding
``{name}``, the model's file stem.
"""
from __future__ import annotations

import argparse
import functools
from pathlib import Path

from s25d.cli.args import add_light_arguments, check_placeholders, pitch_degrees, positive_float, samples_count, yaw_degrees
from s25d.cli.bake import cell_size
from s25d.cli.progress import TerminalProgress, add_batch_arguments, report_batch
from s25d.cli.render import WarnedTask
from s25d.errors import S25DError
from s25d.export.animation import AnimationWriteError, format_for_path
from s25d.export.batch import run_batch
from s25d.export.turntable import TurntableOptions, turntable_file

FOLDER_PATTERNS = {"gif": "{name}.gif", "apng": "{name}.png", "png": "{name}_{frame:04d}.png"}


def color(text: str) -> tuple[float, float, float, float] | None:
    """``#rrggbb``, ``#rrggbbaa`` or ``transparent`` (None: keep the model's own background)."""
    if text == "model":
        return None
    if text == "transparent":
        return (0.0, 0.0, 0.0, 0.0)
    digits = text.removeprefix("#")
    if len(digits) not in (6, 8) or any(c not in "0123456789abcdefABCDEF" for c in digits):
        raise argparse.ArgumentTypeError(f"{text!r}: expected #rrggbb, #rrggbbaa, transparent or model")
    values = [int(digits[i : i + 2], 16) / 255.0 for i in range(0, len(digits), 2)]
    return (values[0], values[1], values[2], values[3] if len(values) == 4 else 1.0)


def matte_color(text: str) -> tuple[float, float, float, float]:
    """``#rrggbb``: the opaque colour GIF edges are blended onto."""
    digits = text.removeprefix("#")
    if len(digits) != 6 or any(c not in "0123456789abcdefABCDEF" for c in digits):
        raise argparse.ArgumentTypeError(f"{text!r}: expected an opaque colour #rrggbb, e.g. #ffffff")
    return color(text) or (1.0, 1.0, 1.0, 1.0)


def turntable_output(text: str) -> str:
    """``-o``: a folder, or a file whose name picks the format; only {name} and {frame...} placeholders."""
    if text.endswith(("/", "\\")) or Path(text).is_dir():
        return text
    check_placeholders(text, ("name", "frame"))
    named = text.replace("{name}", "model")
    try:
        kind = format_for_path(named)
    except AnimationWriteError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    if kind == "png" and Path(named).suffix.lower() != ".png":
        raise argparse.ArgumentTypeError(f"{text!r}: a frame sequence is PNG files: end the name in .png")
    return text


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "turntable",
        help="render the model orbiting as a GIF, APNG or PNG sequence",
        description="Render each model turning once round, with its materials, as a GIF, an animated "
        "PNG or a PNG sequence.",
    )
    add_batch_arguments(parser)
    parser.add_argument("-o", "--output", required=True, metavar="OUT", type=turntable_output,
                        help="OUT.gif, OUT.apng, OUT.png, a pattern with {frame:04d}, or a folder")
    parser.add_argument("--format", choices=("gif", "apng", "png"), default="gif",
                        help="file type when OUT is a folder (png: a PNG sequence; default gif)")
    parser.add_argument("--frames", type=int, default=72, metavar="N", help="frames per turn (default 72)")
    parser.add_argument("--fps", type=positive_float, default=24.0, metavar="R", help="frames per second (default 24)")
    parser.add_argument("--pitch", type=pitch_degrees, default=0.0, metavar="DEG", help="view pitch (default 0)")
    parser.add_argument("--start-yaw", type=yaw_degrees, default=0.0, metavar="DEG", help="yaw of the first frame (any value, wrapped; default 0)")
    parser.add_argument("--clockwise", action="store_true", help="turn clockwise seen from above")
    parser.add_argument("--size", type=cell_size, default=(512, 512), metavar="N|WxH", help="frame size in pixels (default 512)")
    parser.add_argument("--background", type=color, default=None, metavar="COLOR",
                        help="#rrggbb[aa], transparent, or model (the model's own background, default)")
    parser.add_argument("--matte", type=matte_color, default=(1.0, 1.0, 1.0, 1.0), metavar="#RRGGBB",
                        help="colour GIF edges are blended onto (GIF has no partial transparency; default white)")
    parser.add_argument("--samples", type=samples_count, default=4, metavar="N",
                        help="supersampling: 1 (none, edges still anti-aliased), 4, 9 or 16 samples per pixel (default 4)")
    add_light_arguments(parser)
    parser.set_defaults(func=run)


def output_pattern(output: str, output_format: str, models: list[str]) -> str:
    """The output name with ``{name}`` for the model; a folder gets one file (or sequence) per model."""
    if output.endswith(("/", "\\")) or Path(output).is_dir():
        Path(output).mkdir(parents=True, exist_ok=True)
        return str(Path(output) / FOLDER_PATTERNS[output_format])
    if len(models) > 1 and "{name}" not in output:
        raise S25DError(f"-o {output}: with several models give a folder or a name with {{name}} in it")
    format_for_path(output)
    Path(output.replace("{name}", "x")).parent.mkdir(parents=True, exist_ok=True)
    return output


def run(args: argparse.Namespace) -> int:
    width, height = args.size
    red, green, blue = (int(round(c * 255)) for c in (args.matte or (1.0, 1.0, 1.0, 1.0))[:3])
    options = TurntableOptions(
        frames=args.frames, pitch=args.pitch, start_yaw=args.start_yaw, clockwise=args.clockwise, fps=args.fps,
        width=width, height=height, samples=args.samples, background=args.background, matte=(red, green, blue),
        shadows=args.shadows, light=args.light,
    )
    options.check()
    stems = [Path(model).stem for model in args.models]
    if len(set(stems)) != len(stems):
        raise S25DError("two models share a file name: their turntables would overwrite each other")
    pattern = output_pattern(args.output, args.format, args.models)
    task = functools.partial(WarnedTask(turntable_file), output=pattern, options=options)
    with TerminalProgress("turntable", quiet=args.quiet) as progress:
        report = run_batch(task, args.models, jobs=args.jobs, progress=progress)
    if not args.quiet:
        for model in (m for m in args.models if m in report.completed):
            print(f"wrote {pattern.replace('{name}', Path(model).stem)}")
    return report_batch(report)
