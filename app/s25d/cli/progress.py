"""Terminal feedback for long commands: a progress bar and the per-model batch report.

``TerminalProgress`` is a ``progress(done, total) -> bool`` callback (the one every export
function takes) that draws ``bake [#####.....] 12/64 frames  0:03 left`` on stderr. It
draws only on a terminal, only once a run has lasted a second (short runs stay silent),
never with ``--quiet``, and at most ten times a second. Any command can use it::

    with TerminalProgress("render", quiet=args.quiet) as progress:
        export(..., progress=progress)

``add_batch_arguments`` and ``report_batch`` give export commands the shared batch
options (several models, ``--jobs N``, ``--quiet``) and their failure report.
"""
from __future__ import annotations

import argparse
import math
import os
import shutil
import sys
import time
from collections.abc import Callable
from typing import TextIO

from s25d.export.batch import BatchReport

REDRAW_INTERVAL_S = 0.1


def format_duration(seconds: float) -> str:
    """``m:ss`` (or ``h:mm:ss``) for a bar; ``--:--`` when unknown."""
    if not math.isfinite(seconds) or seconds < 0:
        return "--:--"
    whole = int(round(seconds))
    hours, rest = divmod(whole, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours}:{minutes:02d}:{secs:02d}" if hours else f"{minutes}:{secs:02d}"


def _is_terminal(stream: TextIO) -> bool:
    isatty = getattr(stream, "isatty", None)
    return bool(isatty and isatty())


class TerminalProgress:
    """A progress callback that draws a one-line bar on a terminal (see the module doc)."""

    def __init__(
        self,
        label: str = "",
        *,
        unit: str = "frames",
        quiet: bool = False,
        stream: TextIO | None = None,
        delay_s: float = 1.0,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.label = label
        self.unit = unit
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = not quiet and _is_terminal(self.stream)
        self.delay_s = delay_s
        self.clock = clock
        self.started = clock()
        self.shown = False
        self._last_draw = -math.inf
        self._state = (0, 0)
        self._drawn: tuple[int, int] | None = None
        self._first: tuple[float, int] | None = None

    def __call__(self, done: int, total: int) -> bool:
        self._state = (done, total)
        if self._first is None:
            self._first = (self.clock(), done)
        if not self.enabled:
            return True
        now = self.clock()
        if now - self.started < self.delay_s:
            return True
        if self._drawn == self._state:
            return True
        if now - self._last_draw >= REDRAW_INTERVAL_S or (total and done >= total):
            self._draw(now)
        return True

    def line(self, done: int, total: int, now: float, width: int) -> str:
        """The text of the bar for ``done`` of ``total`` at time ``now``, fitted to ``width``."""
        elapsed = now - self.started
        if total and done >= total:
            tail = f"{done}/{total} {self.unit}  done in {format_duration(elapsed)}"
        else:
            left = self.time_left(done, total, now)
            tail = f"{done}/{total} {self.unit}  {format_duration(left)} left"
        head = f"{self.label} " if self.label else ""
        room = width - len(head) - len(tail) - 4
        bar_width = max(10, min(40, room))
        filled = bar_width if not total else min(bar_width, int(bar_width * done / total))
        bar = "#" * filled + "." * (bar_width - filled)
        return f"{head}[{bar}] {tail}"[: max(width - 1, 20)]

    def time_left(self, done: int, total: int, now: float) -> float:
        """Seconds to go at the rate since the first report (setup time before it does not count)."""
        if self._first is None:
            return math.inf
        since, first_done = self._first
        if done <= first_done or now <= since:
            return math.inf
        return (now - since) * (total - done) / (done - first_done)

    def _draw(self, now: float) -> None:
        width = shutil.get_terminal_size((80, 24)).columns
        self.stream.write("\r" + self.line(*self._state, now, width) + "\x1b[K")
        self.stream.flush()
        self.shown = True
        self._last_draw = now
        self._drawn = self._state

    def close(self) -> None:
        """End the bar's line (only if it was ever drawn), showing the last state."""
        if self.shown:
            if self._drawn != self._state:
                self._draw(self.clock())
            self.stream.write("\n")
            self.stream.flush()
            self.shown = False

    def __enter__(self) -> TerminalProgress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def positive_jobs(text: str) -> int:
    """argparse type of ``--jobs``: a count of processes, 0 meaning one per CPU core."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected 0 (one per CPU core) or more, got {text!r}")
    return value or (os.cpu_count() or 1)


def add_batch_arguments(parser: argparse.ArgumentParser) -> None:
    """The options every export command shares: MODEL..., --jobs N, --quiet."""
    parser.add_argument("models", nargs="+", metavar="MODEL", help="one or more .s25d models")
    parser.add_argument(
        "-j", "--jobs", type=positive_jobs, default=1, metavar="N",
        help="render N models at a time in separate processes (0: one per CPU core; default 1)",
    )
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bar and no list of files written")


def report_batch(report: BatchReport, stream: TextIO | None = None) -> int:
    """Print one line per failed model; the exit code (0 all done, 1 failures, 130 cancelled)."""
    stream = stream if stream is not None else sys.stderr
    for failure in report.failures:
        print(f"s25d: {failure.message}", file=stream)
    if report.failures:
        return 1
    return 130 if report.cancelled else 0
