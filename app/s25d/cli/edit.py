"""``s25d edit [FILE]``: open the editor (the default when s25d runs with no command)."""
from __future__ import annotations

import argparse
import ctypes.util
import os
import sys
from collections.abc import Callable, Mapping

from s25d.cli.args import pitch_degrees, yaw_degrees
from s25d.errors import S25DError

HEADLESS = "render, bake, turntable, export-svg, import-svg, validate, effects, bench"


def display_problem(env: Mapping[str, str] = os.environ, platform: str = sys.platform,
                    find_library: Callable[[str], str | None] = ctypes.util.find_library) -> str | None:
    """Why the editor cannot open a window here, as one sentence, or None.

    Checked before Qt starts: without a display, or on X11 without libxcb-cursor0 (which
    PyQt6's xcb plugin needs since Qt 6.5), Qt prints several lines and aborts the process.
    A platform chosen in QT_QPA_PLATFORM (offscreen, wayland...) is left to Qt.
    """
    if not platform.startswith("linux") or env.get("QT_QPA_PLATFORM"):
        return None
    if not env.get("DISPLAY") and not env.get("WAYLAND_DISPLAY"):
        return (f"the editor needs a display (neither DISPLAY nor WAYLAND_DISPLAY is set); "
                f"these commands work without one: {HEADLESS}")
    if not env.get("WAYLAND_DISPLAY") and find_library("xcb-cursor") is None:
        return ("the editor needs the system library libxcb-cursor0 to open a window on X11: "
                "sudo apt-get install libxcb-cursor0")
    return None


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("edit", help="open the editor", description="Open the s25d editor, optionally on FILE.")
    parser.add_argument("file", nargs="?", help="a .s25d model (or .svg drawing) to open")
    parser.add_argument("--pitch", type=pitch_degrees, default=None, metavar="P",
                        help="open turned to this pitch in degrees (-90..90), as render takes it")
    parser.add_argument("--yaw", type=yaw_degrees, default=None, metavar="Y",
                        help="open turned to this yaw in degrees (wrapped into -180..180)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    problem = display_problem()
    if problem is not None:
        raise S25DError(problem)
    from s25d.ui.app import run_editor  # lazy: only the editor needs Qt

    orientation = None
    if args.pitch is not None or args.yaw is not None:
        orientation = (args.pitch or 0.0, args.yaw or 0.0)
    return run_editor(args.file, orientation)
