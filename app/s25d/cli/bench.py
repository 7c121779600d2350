"""``s25d bench [MODEL] [--size 1024x768] [--frames N] [--json [OUT]]``: the Table I benchmark.

Prints the renderer string and LP_NUM_THREADS, then fps per effect (every part with that
effect's default material, orbiting), fps against the number of shaded parts, the
scaling sweep, the CPU split of a frame and whether each target of docs/PERFORMANCE.md
holds. ``--parts [N,...]`` times generated models of N parts instead (s25d.bench.scaled).
``--json`` alone writes the report to stdout (the log goes to stderr); ``--json OUT``
writes it to a file.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from s25d.bench.scaled import MAX_PARTS, SCALING_COUNTS
from s25d.cli.args import image_size, int_in, samples_count
from s25d.errors import S25DError
from s25d.model.document import NORMAL_FIELDS

BENCH_TABLES = ("effects", "shaded", "shadows")  # s25d.bench.harness.TABLES (not imported: it loads the renderer)


def table_list(text: str) -> tuple[str, ...]:
    """``--only``: some of the benchmark's tables, comma-separated."""
    tables = tuple(part.strip() for part in text.split(",") if part.strip())
    unknown = [table for table in tables if table not in BENCH_TABLES]
    if unknown or not tables:
        raise argparse.ArgumentTypeError(f"expected some of {','.join(BENCH_TABLES)}, got {text!r}")
    return tables


def _part_counts(text: str) -> tuple[int, ...]:
    """``--parts``: comma-separated counts of parts, each 1 to MAX_PARTS."""
    try:
        counts = tuple(int(item) for item in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected counts of parts such as 17,300,2000, got {text!r}") from None
    if not counts or any(not 1 <= count <= MAX_PARTS for count in counts):
        raise argparse.ArgumentTypeError(f"each count of parts must be 1 to {MAX_PARTS}, got {text!r}")
    return counts


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "bench",
        help="measure frame rates per effect and per number of shaded parts (the paper's Table I)",
        description="Measure the renderer as the paper's Table I does, on this machine, headless.",
    )
    parser.add_argument("model", nargs="?", help="a .s25d model (default: the bunny sample)")
    parser.add_argument("--size", type=image_size(16384), default=(1024, 768), metavar="WxH", help="framebuffer size (default 1024x768)")
    parser.add_argument("--frames", type=int, default=60, metavar="N", help="timed frames per figure (default 60; figures need at least 50)")
    parser.add_argument("--warmup", type=int, default=None, metavar="N", help="untimed frames before each figure (default frames/5, 2 to 10)")
    parser.add_argument("--samples", type=samples_count, default=None, metavar="S",
                        help="supersampling samples per pixel: 1, 4, 9 or 16 (default: the renderer's default quality)")
    parser.add_argument("--threads", type=int_in(1), default=None, metavar="N", help="LP_NUM_THREADS for Mesa llvmpipe (default: the core count)")
    parser.add_argument("--gl-thread", choices=("on", "off"), default=None,
                        help="Mesa's driver thread (mesa_glthread): GL calls return at once and the driver works on "
                             "its own thread (default: on, unless the environment sets mesa_glthread)")
    parser.add_argument("--repeat", type=int, default=1, metavar="R",
                        help="time each figure R times (a full orbit each; the tables in R passes) and keep the "
                             "lowest median: on a shared machine, the run least disturbed by other processes (default 1)")
    parser.add_argument("--no-sweeps", action="store_true", help="skip the scaling sweeps")
    parser.add_argument("--only", type=table_list, default=None, metavar="TABLES",
                        help="run only these tables, comma-separated: effects (a), shaded (b), shadows (c); "
                             "no sweeps then (default: all, and the sweeps)")
    parser.add_argument("--parts", type=_part_counts, nargs="?", const=SCALING_COUNTS, default=None, metavar="N,N,...",
                        help="instead of the tables: frame time, CPU part and interpolation against the number of "
                             "parts, on generated models of N ellipsoids covering the same area (solid and Phong; "
                             f"default counts {','.join(map(str, SCALING_COUNTS))})")
    parser.add_argument("--normal-field", choices=NORMAL_FIELDS, default=None,
                        help="shade every part with this normal field (default: each part's own)")
    parser.add_argument("--json", nargs="?", const="-", default=None, metavar="OUT", help="write the report as JSON to OUT (stdout when no OUT)")
    parser.add_argument("--markdown", default=None, metavar="OUT", help="also write the tables as Markdown to OUT")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from s25d.bench.harness import BenchOptions, run_benchmark
    from s25d.bench.report import markdown_tables, summary_lines

    json_to_stdout = args.json == "-"
    stream = sys.stderr if json_to_stdout else sys.stdout

    def log(line: str) -> None:
        print(line, file=stream, flush=True)

    width, height = args.size
    options = BenchOptions(
        model=args.model, width=width, height=height, frames=args.frames, warmup=args.warmup,
        samples=args.samples, threads=args.threads,
        gl_thread=None if args.gl_thread is None else args.gl_thread == "on", sweeps=not args.no_sweeps, repeat=args.repeat,
        normal_field=args.normal_field, parts=args.parts, **({} if args.only is None else {"tables": args.only}),
    )
    report = run_benchmark(options, log)
    for line in summary_lines(report):
        log(line)
    text = json.dumps(report, indent=2)
    if json_to_stdout:
        print(text)
    elif args.json:
        _write(Path(args.json), text + "\n")
    if args.markdown:
        _write(Path(args.markdown), markdown_tables(report))
    return 0


def _write(path: Path, text: str) -> None:
    try:
        path.write_text(text, encoding="utf-8")
    except OSError as error:
        raise S25DError(f"{path}: cannot write: {error.strerror}") from None
