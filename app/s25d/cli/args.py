"""argparse ``type=`` helpers shared by every command, so a bad value is refused the same way.

Each helper raises ``argparse.ArgumentTypeError`` with a message that does not repeat the
option's name (argparse prefixes ``argument --size:`` itself); the OneLineParser of
``s25d.cli.main`` turns it into one line and exit code 1. The conventions they enforce:

* numbers are finite (``nan``, ``inf`` are refused);
* a pitch lies in [-90, 90]; a yaw is any finite number of degrees, wrapped into [-180, 180);
* ``--samples`` is a supersampling count the renderer uses as given: 1, 4, 9 or 16;
* an output file name has one of the command's extensions and is not a folder; its parent
  folder is created when missing (``make_parent``).
"""
from __future__ import annotations

import argparse
import math
import re
from collections.abc import Callable
from pathlib import Path

from s25d.errors import S25DError

SUPERSAMPLING_COUNTS = (1, 4, 9, 16)
"""Samples per pixel the renderer supports: 1x1, 2x2, 3x3 and 4x4 supersampling."""


def finite_float(text: str) -> float:
    """A finite number (``nan`` and ``inf`` are refused)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def light_direction(text: str) -> tuple[float, float, float]:
    """``X,Y,Z``: a direction toward a light in view space, not the zero vector (``--light``)."""
    parts = text.split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"expected X,Y,Z (three numbers), got {text!r}")
    values = tuple(finite_float(part.strip()) for part in parts)
    if not any(values):
        raise argparse.ArgumentTypeError("the direction must not be the zero vector")
    if max(abs(v) for v in values) > 1e7:
        raise argparse.ArgumentTypeError(f"{text!r}: a component is beyond 1e7")
    return values  # type: ignore[return-value]


def add_light_arguments(parser: argparse.ArgumentParser) -> None:
    """``--shadows`` and ``--light X,Y,Z``, shared by ``render``, ``bake`` and ``turntable``."""
    parser.add_argument("--shadows", action="store_true",
                        help="every light casts shadows (and the parts shadow themselves) in this render")
    parser.add_argument("--light", type=light_direction, default=None, metavar="X,Y,Z",
                        help="replace the model's lights by one directional light toward X,Y,Z in view space "
                        "(x right, y up, z toward the viewer); with --shadows it casts shadows")


def positive_float(text: str) -> float:
    """A finite number greater than 0 (a frame rate)."""
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a number greater than 0, got {text!r}")
    return value


def pitch_degrees(text: str) -> float:
    """A pitch in degrees, -90 (from below) to 90 (from above)."""
    value = finite_float(text)
    if not -90.0 <= value <= 90.0:
        raise argparse.ArgumentTypeError(f"{text!r} is outside -90..90 degrees")
    return value


def wrap_yaw(value: float) -> float:
    """Degrees wrapped into [-180, 180)."""
    return (value + 180.0) % 360.0 - 180.0


def yaw_degrees(text: str) -> float:
    """A yaw in degrees: any finite value, wrapped into [-180, 180)."""
    return wrap_yaw(finite_float(text))


def pitch_list(text: str) -> tuple[float, ...]:
    """Comma-separated pitches in degrees, e.g. ``0`` or ``-30,0,30``; no empty entries."""
    parts = [part.strip() for part in text.split(",")]
    if any(not part for part in parts):
        raise argparse.ArgumentTypeError(f"{text!r}: an empty entry; expected degrees separated by commas, e.g. 0,30")
    try:
        return tuple(pitch_degrees(part) for part in parts)
    except argparse.ArgumentTypeError as error:
        raise argparse.ArgumentTypeError(f"{text!r}: {error}") from None


def int_in(low: int, high: int | None = None) -> Callable[[str], int]:
    """A type accepting whole numbers from ``low`` to ``high`` (no upper bound when None)."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if value < low or (high is not None and value > high):
            bounds = f"from {low} to {high}" if high is not None else f"at least {low}"
            raise argparse.ArgumentTypeError(f"expected a whole number {bounds}, got {text!r}")
        return value

    return parse


def samples_count(text: str) -> int:
    """Supersampling samples per pixel: 1 (none), 4, 9 or 16; others would be silently rounded."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value not in SUPERSAMPLING_COUNTS:
        raise argparse.ArgumentTypeError(
            f"{text!r}: use 1 (none), 4, 9 or 16 samples per pixel (supersampling 2x2, 3x3, 4x4)"
        )
    return value


def image_size(limit: int, single: bool = False) -> Callable[[str], tuple[int, int]]:
    """A type for ``WIDTHxHEIGHT`` in pixels, each side 1..``limit`` (``single``: ``N`` too)."""
    form = "N or WIDTHxHEIGHT" if single else "WIDTHxHEIGHT"

    def parse(text: str) -> tuple[int, int]:
        pattern = r"\s*(\d+)\s*(?:[xX]\s*(\d+)\s*)?" if single else r"\s*(\d+)\s*[xX]\s*(\d+)\s*"
        match = re.fullmatch(pattern, text)
        if not match:
            raise argparse.ArgumentTypeError(f"expected {form} in pixels, got {text!r}")
        width = int(match.group(1))
        height = int(match.group(2) or width)
        if not (0 < width <= limit and 0 < height <= limit):
            raise argparse.ArgumentTypeError(f"{text!r}: each side must be from 1 to {limit} pixels")
        return width, height

    return parse


def output_file(*extensions: str, patterns: tuple[str, ...] = ()) -> Callable[[str], str]:
    """A type for an output file name ending in one of ``extensions`` (``.png``), never a folder.

    ``patterns`` names the ``{field}`` placeholders the command fills in (``name``); any
    other placeholder, or a malformed one, is refused.
    """
    allowed = " or ".join(extensions)

    def parse(text: str) -> str:
        if not text.strip():
            raise argparse.ArgumentTypeError("expected a file name")
        if text.endswith(("/", "\\")) or Path(text).is_dir():
            raise argparse.ArgumentTypeError(f"{text!r} is a folder: give a file name ending in {allowed}")
        check_placeholders(text, patterns)
        if Path(text).suffix.lower() not in extensions:
            raise argparse.ArgumentTypeError(f"{text!r}: the file name must end in {allowed}")
        return text

    return parse


def check_placeholders(text: str, fields: tuple[str, ...]) -> None:
    """Refuse ``{...}`` placeholders in ``text`` other than ``fields`` (each with its spec tried)."""
    import string

    try:
        found = [(name, spec) for _, name, spec, _ in string.Formatter().parse(text) if name is not None]
    except ValueError as error:
        raise argparse.ArgumentTypeError(f"{text!r}: {error} (write {{{{ and }}}} for literal braces)") from None
    for name, spec in found:
        if name not in fields:
            known = ", ".join(f"{{{field}}}" for field in fields) or "none"
            raise argparse.ArgumentTypeError(f"{text!r}: unknown placeholder {{{name}}} (known: {known})")
        sample: object = 0 if name == "frame" else "model"
        try:
            format(sample, spec or "")
        except ValueError as error:
            raise argparse.ArgumentTypeError(f"{text!r}: {{{name}:{spec}}}: {error}") from None


def make_parent(path: str | Path, option: str = "-o") -> None:
    """Create the folder an output file goes into, if missing; an S25DError naming ``option``."""
    folder = Path(path).parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise S25DError(f"{option} {path}: cannot create the folder {folder}: {error.strerror or error}") from None


def model_output(pattern: str, model: str) -> str:
    """The output of one model: ``{name}`` in ``pattern`` is the model's file stem."""
    return pattern.replace("{name}", Path(model).stem)


def check_batch_output(pattern: str, models: list[str], option: str = "-o") -> None:
    """Several models need ``{name}`` in the output and distinct file stems."""
    if len(models) > 1 and "{name}" not in pattern:
        raise S25DError(f"{option} {pattern}: with several models put {{name}} in it, e.g. out/{{name}}{Path(pattern).suffix}")
    outputs: dict[str, str] = {}
    for model in models:
        output = model_output(pattern, model)
        if output in outputs:
            raise S25DError(f"{outputs[output]} and {model} would both write {output}: rename one")
        outputs[output] = model
