"""The benchmark's targets (issue 8) checked against a report, and the report as tables.

Targets at 1024x768, full default quality: every effect but fur at 30 fps or more, fur at
15 fps or more; all parts shaded (Phong) no more than 3 times the all-solid frame; the
CPU part of every frame under 4 ms, one shadow-casting light no more than 1.5 times the
Phong frame without shadows (issue 20), judged in CPU time of the calling thread (the wall
time of the same work grows with whatever else the machine runs; both are reported).
Only the built-in effects (ids ``s25d.*``) are judged; third-party effects that happen to
be installed are measured and listed, not judged.

The parts-count table (``--parts``, issue 19) has its own targets, judged where its counts
were run: at 300 parts solid at 60 fps or more, Phong at 30 or more, the Phong frame at most
twice the 17-part one, the CPU part at most 8 ms and interpolation at most 3 ms; at 2,000
parts solid at 10 fps or more.
"""
from __future__ import annotations

from pathlib import Path

FPS_TARGET = 30.0
FUR_FPS_TARGET = 15.0
FUR = "s25d.fur"
SHADED_RATIO_TARGET = 3.0
SHADOW_RATIO_TARGET = 1.5
CPU_PART_TARGET_MS = 4.0
BUILTIN_PREFIX = "s25d."
SOLID = "s25d.solid"
PHONG = "s25d.phong"
SCALE_PARTS = 300
SCALE_SOLID_FPS, SCALE_PHONG_FPS, SCALE_PHONG_RATIO = 60.0, 30.0, 2.0
SCALE_CPU_PART_MS, SCALE_INTERPOLATE_MS = 8.0, 3.0
LARGE_PARTS, LARGE_SOLID_FPS = 2000, 10.0


def _target(name: str, value: float | None, limit: float, higher_is_better: bool) -> dict:
    met = value is not None and (value >= limit if higher_is_better else value <= limit)
    return {
        "name": name,
        "value": None if value is None else round(value, 3),
        "limit": limit,
        "rule": ">=" if higher_is_better else "<=",
        "met": bool(met),
    }


def shaded_ratio(rows: list[dict]) -> float | None:
    """Frame time with the most parts shaded over the all-solid frame time."""
    good = [row for row in rows if "error" not in row]
    solid = [row for row in good if row["shaded"] == 0]
    most = max(good, key=lambda row: row["shaded"], default=None)
    if not solid or most is None or most["shaded"] == 0 or solid[0]["frame_ms"] <= 0:
        return None
    return most["frame_ms"] / solid[0]["frame_ms"]


def shadow_ratio(rows: list[dict]) -> float | None:
    """Frame time with one shadow-casting light over the same frame without shadows."""
    good = {row["shadows"]: row for row in rows if "error" not in row}
    if True not in good or False not in good or good[False]["frame_ms"] <= 0:
        return None
    return good[True]["frame_ms"] / good[False]["frame_ms"]


def evaluate_targets(report: dict) -> list[dict]:
    """One entry per target: name, measured value, limit, rule and whether it is met."""
    if "parts" in report.get("sweeps", {}):
        return parts_targets(report["sweeps"]["parts"])
    targets = []
    tables = report.get("tables", ["effects", "shaded", "shadows"])  # the targets of the tables that were run
    for row in report["effects"]:
        effect = row["effect"]
        if not effect.startswith(BUILTIN_PREFIX):
            continue
        limit = FUR_FPS_TARGET if effect == FUR else FPS_TARGET
        targets.append(_target(f"{effect} fps", row.get("fps"), limit, True))
    if "shaded" in tables:
        phong_rows = report["shaded_parts"].get("phong", [])
        targets.append(_target("all shaded / all solid frame time (Phong)", shaded_ratio(phong_rows), SHADED_RATIO_TARGET, False))
    if "shadows" in tables and "shadows" in report:
        targets.append(_target("one shadow-casting light / no shadows frame time (Phong)",
                               shadow_ratio(report["shadows"]), SHADOW_RATIO_TARGET, False))
    cpu_parts = [row["cpu"]["cpu_part_thread_ms"] for row in report["effects"]
                 if "cpu" in row and row["effect"].startswith(BUILTIN_PREFIX)]
    if "effects" in tables:
        targets.append(_target("CPU part of a frame, worst effect (ms of CPU time)", max(cpu_parts) if cpu_parts else None,
                               CPU_PART_TARGET_MS, False))
    return targets


def _figure(rows: list[dict], parts: int, effect: str) -> dict | None:
    row = next((row for row in rows if row["parts"] == parts), None)
    figures = None if row is None else row.get(effect)
    return None if figures is None or "error" in figures else figures


def parts_targets(rows: list[dict]) -> list[dict]:
    """The parts-count table's targets, for the counts it holds (see the module docstring)."""
    targets = []
    counts = {row["parts"] for row in rows}
    if SCALE_PARTS in counts:
        solid, phong = _figure(rows, SCALE_PARTS, SOLID), _figure(rows, SCALE_PARTS, PHONG)
        base = _figure(rows, 17, PHONG)
        targets.append(_target(f"{SCALE_PARTS} parts solid fps", solid and solid["fps"], SCALE_SOLID_FPS, True))
        targets.append(_target(f"{SCALE_PARTS} parts Phong fps", phong and phong["fps"], SCALE_PHONG_FPS, True))
        if 17 in counts:
            ratio = phong["frame_ms"] / base["frame_ms"] if phong and base and base["frame_ms"] > 0 else None
            targets.append(_target(f"Phong frame, {SCALE_PARTS} parts / 17 parts", ratio, SCALE_PHONG_RATIO, False))
        cpu = [f["cpu"]["cpu_part_thread_ms"] for f in (solid, phong) if f is not None]
        targets.append(_target(f"CPU part of a {SCALE_PARTS}-part frame (ms of CPU time)", max(cpu) if cpu else None,
                               SCALE_CPU_PART_MS, False))
        interpolation = [f["cpu"]["interpolate_ms"] for f in (solid, phong) if f is not None]
        targets.append(_target(f"interpolation of {SCALE_PARTS} parts (ms)", min(interpolation) if interpolation else None,
                               SCALE_INTERPOLATE_MS, False))
    if LARGE_PARTS in counts:
        large = _figure(rows, LARGE_PARTS, SOLID)
        targets.append(_target(f"{LARGE_PARTS} parts solid fps", large and large["fps"], LARGE_SOLID_FPS, True))
    return targets


def _fmt(value: float | None, digits: int = 1) -> str:
    return "—" if value is None else f"{value:.{digits}f}"


def markdown_tables(report: dict) -> str:
    """The report as Markdown tables, the way docs/PERFORMANCE.md shows them."""
    machine = report["machine"]
    lines = [
        (f"Generated models of {', '.join(str(row['parts']) for row in report['sweeps']['parts'])} parts (s25d.bench.scaled),"
         if "parts" in report.get("sweeps", {}) else
         f"Model `{Path(report['model']).name}` ({report['fill_parts']} fill parts),")
        + f" {report['size'][0]}×{report['size'][1]},"
        f" anti-aliasing {report['antialias']}, median of {report['frames']} frames after {report['warmup_frames']} warm-up frames.",
        f"Renderer: `{machine['renderer']}`, OpenGL `{machine['gl_version']}`; LP_NUM_THREADS={machine['lp_num_threads']};"
        f" driver thread (mesa_glthread) {'on' if machine.get('gl_thread') else 'off'};"
        f" {machine['cores']} cores ({machine['cpu']}); load average {report['load_average']['start'][0]:.2f} at start,"
        f" {report['load_average']['end'][0]:.2f} at end.",
    ]
    lines += [
        "",
        "| effect (all parts) | fps | frame ms (p90) | CPU time ms (main thread) | CPU part ms: CPU time (wall) "
        "| interp | contours | upload | draw python | in draw calls | draws | GPU ms |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ] if report["effects"] else []
    for row in report["effects"]:
        if "error" in row:
            lines.append(f"| {row['effect']} | error: {row['error']} |")
            continue
        cpu = row["cpu"]
        lines.append(
            f"| {row['effect']} | {row['fps']:.1f} | {row['frame_ms']:.1f} ({row['frame_ms_p90']:.1f}) |"
            f" {row['process_cpu_ms']:.1f} ({row['main_thread_cpu_ms']:.1f}) |"
            f" {cpu['cpu_part_thread_ms']:.2f} ({cpu['cpu_part_ms']:.2f}) | {cpu['interpolate_ms']:.2f} | {_fmt(cpu['contours_ms'], 2)} |"
            f" {cpu['upload_ms']:.2f} | {cpu['draw_python_ms']:.2f} | {cpu['in_draw_calls_ms']:.2f} |"
            f" {cpu['draw_calls']} | {_fmt(row['gpu_ms'], 2)} |"
        )
    mixes = list(report["shaded_parts"])
    lines += [] if not mixes else ["", "| shaded parts | " + " | ".join(f"{mix} fps (ms)" for mix in mixes) + " |",
              "|---:|" + "---:|" * len(mixes)]
    counts = sorted({row["shaded"] for rows in report["shaded_parts"].values() for row in rows})
    for count in counts:
        cells = []
        for mix in mixes:
            row = next((r for r in report["shaded_parts"][mix] if r["shaded"] == count), None)
            cells.append("—" if row is None or "error" in row else f"{row['fps']:.1f} ({row['frame_ms']:.1f})")
        lines.append(f"| {count} | " + " | ".join(cells) + " |")
    if report.get("shadows"):
        lines += ["", "| cast shadows (Phong, all parts) | fps | frame ms (p90) | draws |", "|---|---:|---:|---:|"]
        for row in report["shadows"]:
            lines.append(f"| {row['scenario']} | error: {row['error']} |" if "error" in row else
                         f"| {row['scenario']} | {row['fps']:.1f} | {row['frame_ms']:.1f} ({row['frame_ms_p90']:.1f}) |"
                         f" {row['cpu']['draw_calls']} |")
    parts_rows = report.get("sweeps", {}).get("parts", [])
    if parts_rows:
        lines += ["", "| parts | solid fps (ms) | Phong fps (ms) | CPU part ms, solid / Phong | interpolation ms | draws, solid / Phong |",
                  "|---:|---:|---:|---:|---:|---:|"]
        for row in parts_rows:
            solid, phong = row.get(SOLID), row.get(PHONG)
            good = [f for f in (solid, phong) if f is not None and "error" not in f]
            cells = ["—" if f is None or "error" in f else f"{f['fps']:.1f} ({f['frame_ms']:.1f})" for f in (solid, phong)]
            cpu = " / ".join("—" if f is None or "error" in f else f"{f['cpu']['cpu_part_thread_ms']:.1f}" for f in (solid, phong))
            draws = " / ".join("—" if f is None or "error" in f else str(f["cpu"]["draw_calls"]) for f in (solid, phong))
            interpolation = _fmt(min(f["cpu"]["interpolate_ms"] for f in good), 2) if good else "—"
            lines.append(f"| {row['parts']} | {cells[0]} | {cells[1]} | {cpu} | {interpolation} | {draws} |")
    lines += ["", "| target | measured | limit | met |", "|---|---:|---:|---|"]
    for target in report["targets"]:
        lines.append(f"| {target['name']} | {_fmt(target['value'], 2)} | {target['rule']} {target['limit']:g} |"
                     f" {'yes' if target['met'] else '**no**'} |")
    return "\n".join(lines) + "\n"


def summary_lines(report: dict) -> list[str]:
    """The closing lines of the text output: each target and whether it holds."""
    lines = ["targets:"]
    for target in report["targets"]:
        mark = "ok  " if target["met"] else "MISS"
        lines.append(f"  {mark} {target['name']}: {_fmt(target['value'], 2)} (target {target['rule']} {target['limit']:g})")
    return lines
