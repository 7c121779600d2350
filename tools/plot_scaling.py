"""Plot how frame time grows, from an ``s25d bench --json`` report, into docs/images/perf-*.png.

    .venv/bin/python tools/plot_scaling.py bench.json [--out docs/images]
    .venv/bin/python tools/plot_scaling.py --parts old.json new.json [--labels old,new]

Writes perf-scaling.png (frame time and CPU part against the model's size on screen, and
against contour samples per part where the report has that sweep) and perf-shaded.png
(frame time against the number of shaded parts, Table I (b)). With ``--parts``, from reports
of ``s25d bench --parts`` (one per build), perf-parts.png: frame time, CPU part and
interpolation against the number of parts, solid and Phong, log-log.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = Path(__file__).resolve().parent.parent


def _good(rows: list[dict]) -> list[dict]:
    return [row for row in rows if "error" not in row]


def _caption(report: dict) -> str:
    machine = report["machine"]
    thread = "driver thread on" if machine.get("gl_thread") else "driver thread off"
    return (f"{machine['renderer']}, LP_NUM_THREADS={machine['lp_num_threads']}, {thread}, "
            f"{report['size'][0]}x{report['size'][1]}, {report['antialias']}, "
            f"load {report['load_average']['start'][0]:.1f}")


def _frame_and_cpu(axis: plt.Axes, xs: list[float], rows: list[dict], xlabel: str) -> None:
    """Wall time, and CPU time (which the load of a shared machine barely moves) by where it goes."""
    axis.plot(xs, [row["frame_ms"] for row in rows], "o-", label="frame, wall time (median)")
    axis.fill_between(xs, [row["frame_ms_p10"] for row in rows], [row["frame_ms_p90"] for row in rows],
                      alpha=0.2, label="frame p10–p90")
    axis.plot(xs, [row["process_cpu_ms"] for row in rows], "D-", label="CPU time, all threads")
    axis.plot(xs, [row["main_thread_cpu_ms"] for row in rows], "v-", label="CPU time, calling thread")
    axis.plot(xs, [row["cpu"]["cpu_part_thread_ms"] for row in rows], "s--", label="CPU part (CPU time)")
    axis.plot(xs, [row["cpu"]["in_draw_calls_thread_ms"] for row in rows], "^:",
              label="driver work inside draw calls (CPU time)")
    axis.axhline(1000.0 / 30.0, color="grey", linewidth=0.8, linestyle="--")
    axis.text(xs[0], 1000.0 / 30.0, " 30 fps", va="bottom", fontsize=8, color="grey")
    axis.set_xlabel(xlabel)
    axis.set_ylabel("ms per frame")
    axis.set_ylim(bottom=0)
    axis.grid(alpha=0.3)
    axis.legend(fontsize=8)


def plot_scaling(report: dict, out: Path) -> Path:
    """Frame time against size on screen (and samples per part, where measured)."""
    sweeps = report.get("sweeps", {})
    panels = [(name, _good(sweeps.get(name, []))) for name in ("size", "samples")]
    panels = [(name, rows) for name, rows in panels if rows]
    if not panels:
        raise SystemExit("plot_scaling: the report has no scaling sweep (run s25d bench without --no-sweeps)")
    figure, axes = plt.subplots(1, len(panels), figsize=(6.0 * len(panels), 4.2), squeeze=False)
    for axis, (name, rows) in zip(axes[0], panels):
        if name == "size":
            _frame_and_cpu(axis, [row["model_height_px"] for row in rows], rows, "model height on screen (px)")
            axis.set_title("Phong on every part, zoomed")
        else:
            _frame_and_cpu(axis, [row["samples_per_part"] for row in rows], rows, "contour samples per part")
            axis.set_title("Phong on every part, contour density forced")
    figure.suptitle(_caption(report), fontsize=9)
    figure.tight_layout()
    path = out / "perf-scaling.png"
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


def plot_shaded(report: dict, out: Path) -> Path:
    """Frame time against the number of shaded parts, the others solid (Table I (b))."""
    figure, axis = plt.subplots(figsize=(7.5, 4.2))
    for (mix, rows), color in zip(report["shaded_parts"].items(), ("tab:blue", "tab:orange", "tab:green")):
        rows = _good(rows)
        if rows:
            counts = [row["shaded"] for row in rows]
            axis.plot(counts, [row["frame_ms"] for row in rows], "o-", color=color, label=f"{mix}: wall time")
            axis.plot(counts, [row["process_cpu_ms"] for row in rows], "D--", color=color,
                      label=f"{mix}: CPU time, all threads")
    axis.axhline(1000.0 / 30.0, color="grey", linewidth=0.8, linestyle="--")
    axis.set_xlabel("shaded parts (the others solid)")
    axis.set_ylabel("ms per frame (median)")
    axis.set_ylim(bottom=0)
    axis.grid(alpha=0.3)
    axis.legend(fontsize=8)
    axis.set_title("Table I (b) on this machine")
    figure.suptitle(_caption(report), fontsize=8)
    figure.tight_layout()
    path = out / "perf-shaded.png"
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


def plot_parts(reports: list[dict], labels: list[str], out: Path) -> Path:
    """Frame time, CPU part and interpolation against the number of parts, one line per build."""
    figure, axes = plt.subplots(1, 3, figsize=(15.0, 4.4))
    styles = ("o-", "s--", "^:", "D-.")
    for report, label, style in zip(reports, labels, styles):
        rows = report.get("sweeps", {}).get("parts", [])
        if not rows:
            raise SystemExit(f"plot_scaling: the {label} report has no parts table (run s25d bench --parts)")
        for effect, color in (("s25d.solid", "tab:blue"), ("s25d.phong", "tab:orange")):
            good = [row for row in rows if effect in row and "error" not in row[effect]]
            counts = [row["parts"] for row in good]
            name = effect.removeprefix("s25d.")
            axes[0].plot(counts, [row[effect]["frame_ms"] for row in good], style, color=color, label=f"{name}, {label}")
            axes[1].plot(counts, [row[effect]["cpu"]["cpu_part_thread_ms"] for row in good], style, color=color,
                         label=f"{name}, {label}")
            axes[2].plot(counts, [row[effect]["cpu"]["interpolate_ms"] for row in good], style, color=color,
                         label=f"{name}, {label}")
    for axis, title in zip(axes, ("frame, wall time (median)", "CPU part of a frame (CPU time)", "interpolation")):
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("parts (the same covered area)")
        axis.set_ylabel("ms")
        axis.set_title(title)
        axis.grid(alpha=0.3, which="both")
        axis.legend(fontsize=8)
    axes[0].axhline(1000.0 / 60.0, color="grey", linewidth=0.8, linestyle="--")
    axes[0].axhline(1000.0 / 30.0, color="grey", linewidth=0.8, linestyle=":")
    figure.suptitle(_caption(reports[-1]), fontsize=9)
    figure.tight_layout()
    path = out / "perf-parts.png"
    figure.savefig(path, dpi=100)
    plt.close(figure)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", type=Path, nargs="+", help="JSON written by s25d bench --json OUT")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images", help="folder for the PNGs")
    parser.add_argument("--parts", action="store_true", help="plot the parts tables of the reports (one per build)")
    parser.add_argument("--labels", default=None, help="the builds' names, comma-separated (default: the file names)")
    args = parser.parse_args(argv)
    reports = []
    for path in args.report:
        try:
            reports.append(json.loads(path.read_text(encoding="utf-8")))
        except (OSError, json.JSONDecodeError) as error:
            print(f"plot_scaling: {path}: {error}", file=sys.stderr)
            return 1
    args.out.mkdir(parents=True, exist_ok=True)
    if args.parts:
        labels = args.labels.split(",") if args.labels else [path.stem for path in args.report]
        print(plot_parts(reports, labels, args.out))
        return 0
    report = reports[0]
    for path in (plot_scaling(report, args.out), plot_shaded(report, args.out)):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
