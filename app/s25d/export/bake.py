"""Bake a model into sprite sheets: colour, unlit albedo, normal map and depth map for every direction.

``bake_document`` renders each (direction, frame) cell with one fixed camera (so the sprite
neither jumps nor scales between directions and the pivot is one whole-pixel point), packs
the maps into sheets that share a layout, and writes them with a JSON manifest
(``s25d.export.manifest``). Nothing is written until every cell is rendered: a cancelled
bake leaves no half sheets behind.

It runs wherever a GL context is current (the CLI's EGL context, a worker process, or an
editor thread with its own context): rendering goes through a ``FrameSource``.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

import numpy as np

from s25d.errors import S25DError
from s25d.export.animation import write_png
from s25d.export.depth import encode_depth
from s25d.export.engines import COLOR_SPACES, DEFAULT_ENGINE, ENGINES, PIVOT_RULES, ColorSpace, PivotRule, engine_preset
from s25d.export.frames import FrameSource, gl_frame_source
from s25d.export.layout import SheetCanvas, SheetLayout, bleed_color, plan_layout
from s25d.export.manifest import CellContent, Direction, build_manifest, write_manifest
from s25d.export.normal_maps import GreenConvention, NormalSpace, convert_normal_map
from s25d.export.pivots import COVERED_ALPHA, pivot_points
from s25d.model.document import Document

ProgressFn = Callable[[int, int], bool]
MapKind = Literal["color", "albedo", "normal", "depth"]
ALL_MAPS: tuple[MapKind, ...] = ("color", "albedo", "normal", "depth")
NEUTRAL_NORMAL = (128, 128, 255, 0)  # what uncovered normal-sheet pixels hold: facing the viewer
DEPTH_BITS = (8, 16)


class BakeError(S25DError):
    """The bake's options make no sheet (no directions, no maps, bad frame rate)."""


@dataclass(frozen=True)
class BakeOptions:
    """Everything a bake can be asked for; the defaults suit an 8-direction sprite.

    ``normal_green``, ``color_space`` and ``pivot`` left None take the ``engine``'s preset
    (``export.engines``); ``resolved()`` fills them in."""

    yaws: int = 8
    yaw_offset: float = 0.0
    pitches: tuple[float, ...] = (0.0,)
    frames: int = 1
    fps: float = 12.0
    width: int = 256
    height: int = 256
    padding: int = 2
    extrude: bool = True
    power_of_two: bool = False
    columns: int | None = None
    normal_space: NormalSpace = "view"
    normal_green: GreenConvention | None = None
    maps: tuple[MapKind, ...] = ALL_MAPS
    samples: int = 4
    margin: float | None = None
    bleed: bool = True
    engine: str = DEFAULT_ENGINE
    color_space: ColorSpace | None = None
    pivot: PivotRule | None = None
    depth_bits: int = 16
    shadows: bool = False  # every light casts shadows (--shadows)
    light: tuple[float, float, float] | None = None  # one view-space light for the model's (--light)

    def resolved(self) -> BakeOptions:
        """These options with the engine preset's green, colour space and pivot where unset."""
        self.check()
        preset = engine_preset(self.engine)
        return replace(
            self,
            normal_green=self.normal_green or preset.green,
            color_space=self.color_space or preset.color_space,
            pivot=self.pivot or preset.pivot,
        )

    def directions(self) -> list[Direction]:
        """Pitches outer, yaws inner; yaws evenly round the circle from ``yaw_offset``, in [0, 360)."""
        return [
            Direction(float(pitch), round((self.yaw_offset + 360.0 * i / self.yaws) % 360.0, 6))
            for pitch in self.pitches
            for i in range(self.yaws)
        ]

    def check(self) -> None:
        if self.yaws < 1:
            raise BakeError(f"--yaws {self.yaws}: needs at least one direction")
        if not self.pitches:
            raise BakeError("--pitches: needs at least one pitch")
        for pitch in self.pitches:
            if not -90.0 <= pitch <= 90.0:
                raise BakeError(f"--pitches {pitch:g}: a pitch lies in [-90, 90] degrees")
        if self.frames < 1:
            raise BakeError(f"--frames {self.frames}: needs at least one frame")
        if not self.fps > 0:
            raise BakeError(f"--fps {self.fps:g}: must be positive")
        if not self.maps or any(kind not in ALL_MAPS for kind in self.maps):
            raise BakeError(f"--maps {','.join(map(str, self.maps))}: choose from {','.join(ALL_MAPS)}")
        if self.engine not in ENGINES:
            raise BakeError(f"--engine {self.engine}: choose from {', '.join(ENGINES)}")
        if self.color_space is not None and self.color_space not in COLOR_SPACES:
            raise BakeError(f"--color-space {self.color_space}: choose from {', '.join(COLOR_SPACES)}")
        if self.pivot is not None and self.pivot not in PIVOT_RULES:
            raise BakeError(f"--pivot {self.pivot}: choose from {', '.join(PIVOT_RULES)}")
        if self.normal_green is not None and self.normal_green not in ("up", "down"):
            raise BakeError(f"--normal-green {self.normal_green}: choose from up, down")
        if self.depth_bits not in DEPTH_BITS:
            raise BakeError(f"--depth-bits {self.depth_bits}: choose from 8, 16")


@dataclass
class BakeResult:
    """The files a bake wrote (none when cancelled) and its manifest as a dict."""

    manifest_path: Path | None = None
    sheets: dict[str, Path] = field(default_factory=dict)
    manifest: dict | None = None
    cancelled: bool = False


def sheet_names(name: str, maps: tuple[MapKind, ...]) -> dict[str, str]:
    """File names of the sheets of model ``name``: ``NAME_color.png``, ``NAME_normal.png``..."""
    return {kind: f"{name}_{kind}.png" for kind in maps}


def plan_cells(options: BakeOptions) -> tuple[list[Direction], list[CellContent], SheetLayout]:
    """Directions, what each cell shows (direction-major), and the shared sheet layout.

    By default each row of the sheet is one direction's animation (``frames`` columns), or,
    for a still bake, one pitch's ring of yaws.
    """
    options.check()
    directions = options.directions()
    cells = [
        CellContent(d, f, f / options.fps if options.frames > 1 else 0.0)
        for d in range(len(directions))
        for f in range(options.frames)
    ]
    columns = options.columns
    if columns is None:
        columns = options.frames if options.frames > 1 else options.yaws
    layout = plan_layout(
        len(cells), options.width, options.height, columns=columns, padding=options.padding,
        extrude=options.extrude, power_of_two=options.power_of_two,
    )
    return directions, cells, layout


def srgb_to_linear(image: np.ndarray) -> np.ndarray:
    """Straight-alpha RGBA8 with its RGB decoded from sRGB to linear values (alpha kept)."""
    c = image[..., :3].astype(np.float64) / 255.0
    linear = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    out = image.copy()
    out[..., :3] = np.rint(linear * 255.0).astype(np.uint8)
    return out


def bake_document(
    doc: Document,
    out_dir: Path,
    name: str,
    options: BakeOptions = BakeOptions(),
    progress: ProgressFn | None = None,
    source: FrameSource | None = None,
) -> BakeResult:
    """Render, pack and write the sheets of ``doc`` into ``out_dir`` as ``name_*.png`` + ``name.json``.

    ``progress(done, total)`` counts cells; returning False cancels (nothing is written).
    ``source`` renders the frames; by default the GL renderer in the current context.
    """
    options = options.resolved()
    directions, cells, layout = plan_cells(options)
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise BakeError(f"{out_dir}: output folder does not exist")
    if source is not None:
        return _bake_cells(doc, out_dir, name, options, progress, source, directions, cells, layout)
    own = gl_frame_source(doc, directions, options.width, options.height, options.samples, options.margin)
    try:
        return _bake_cells(doc, out_dir, name, options, progress, own, directions, cells, layout)
    finally:
        own.release()


def _cell_images(source: FrameSource, options: BakeOptions, direction: Direction, time: float) -> dict[str, np.ndarray]:
    """The images of one cell, one per sheet asked for, as the sheets hold them."""
    images: dict[str, np.ndarray] = {}
    for kind, mode in (("color", "color"), ("albedo", "albedo")):
        if kind in options.maps:
            image = source.render(direction.pitch, direction.yaw, time, mode)
            image = bleed_color(image) if options.bleed else image
            images[kind] = srgb_to_linear(image) if options.color_space == "linear" else image
    if "normal" in options.maps:
        assert options.normal_green is not None, "options.resolved() sets it"
        normals = source.render(direction.pitch, direction.yaw, time, "normals")
        images["normal"] = convert_normal_map(normals, direction.pitch, direction.yaw, options.normal_space, options.normal_green)
    if "depth" in options.maps:
        depth = source.render(direction.pitch, direction.yaw, time, "depth")
        images["depth"] = depth.reshape(options.height, options.width, 1)
    return images


def _coverage(images: dict[str, np.ndarray]) -> np.ndarray:
    """The pixels a cell covers, from whichever of its images tells."""
    for kind in ("color", "albedo", "normal"):
        if kind in images:
            return images[kind][..., 3] >= COVERED_ALPHA
    return np.isfinite(images["depth"][..., 0])


def _bake_cells(
    doc: Document,
    out_dir: Path,
    name: str,
    options: BakeOptions,
    progress: ProgressFn | None,
    source: FrameSource,
    directions: list[Direction],
    cells: list[CellContent],
    layout: SheetLayout,
) -> BakeResult:
    assert options.pivot and options.normal_green and options.color_space, "options.resolved() sets them"
    fills: dict[str, float | tuple[float, ...]] = {"color": 0, "albedo": 0, "normal": NEUTRAL_NORMAL, "depth": np.nan}
    canvases: dict[str, SheetCanvas] = {
        kind: SheetCanvas(layout, 1 if kind == "depth" else 4, np.float32 if kind == "depth" else np.uint8, fills[kind])
        for kind in options.maps
    }
    coverage = np.zeros((options.height, options.width), bool)
    for index, cell in enumerate(cells):
        images = _cell_images(source, options, directions[cell.direction], cell.time)
        for kind, image in images.items():
            canvases[kind].put(index, image)
        coverage |= _coverage(images)
        if progress is not None and progress(index + 1, len(cells)) is False:
            return BakeResult(cancelled=True)
    files = sheet_names(name, options.maps)
    depth_range = None
    paths: dict[str, Path] = {}
    for kind in options.maps:
        pixels = canvases[kind].pixels
        if kind == "depth":
            pixels, depth_range = encode_depth(pixels[..., 0], options.depth_bits)
        paths[kind] = out_dir / files[kind]
        write_png(paths[kind], pixels, srgb=kind in ("color", "albedo") and options.color_space == "srgb")
    manifest = build_manifest(
        model=name, layout=layout, cells=cells, directions=directions, sheets=files, fps=options.fps,
        frame_count=options.frames, points=pivot_points(source.pivot, coverage), pivot_rule=options.pivot,
        camera=source.camera_info(), normal_space=options.normal_space, normal_green=options.normal_green,
        depth_range=depth_range, depth_bits=options.depth_bits, color_bleed=options.bleed, engine=options.engine,
        color_space=options.color_space,
    )
    manifest_path = out_dir / f"{name}.json"
    write_manifest(manifest_path, manifest)
    return BakeResult(manifest_path, paths, manifest)


def bake_file(model: str, progress: ProgressFn | None = None, *, out_dir: str, options: BakeOptions) -> BakeResult:
    """Load a .s25d file and bake it into ``out_dir`` under its file stem (a batch task)."""
    from s25d.io.archive import load_document
    from s25d.model.document import with_lights

    doc = load_document(Path(model))
    doc = with_lights(doc, options.shadows, options.light)
    return bake_document(doc, Path(out_dir), Path(model).stem, options, progress)
