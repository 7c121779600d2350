"""Sprite-sheet layout: a grid of equal cells with gutters, and packing images into it.

Every cell has a gutter of ``padding`` pixels on each side, so two neighbouring cells are
``2 * padding`` apart and the outer cells are ``padding`` from the sheet's edge. With
``extrude`` on, the gutter repeats the cell's edge pixels: a bilinear or mipmapped lookup
near a cell's border then reads the cell's own colours, never its neighbour's (what
TexturePacker calls extrusion). Colour, albedo, normal and depth sheets share one layout, so a
frame rect in the manifest addresses the same pixels in each of them.

Images are numpy arrays (H, W, C), row 0 at the top, as the renderer returns them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy import ndimage

from s25d.errors import S25DError

#: The largest sheet side s25d writes: what Godot 4 and Unity accept for a texture.
MAX_SHEET_SIDE = 16384


class SheetLayoutError(S25DError):
    """The requested sheet cannot be laid out (too large, no cells, bad sizes)."""


@dataclass(frozen=True)
class CellRect:
    """Where one cell's image lies in the sheet, in pixels from the top-left corner."""

    x: int
    y: int
    w: int
    h: int


@dataclass(frozen=True)
class SheetLayout:
    """A grid of ``count`` cells, ``columns`` wide, in a sheet of ``width`` by ``height``."""

    count: int
    cell_width: int
    cell_height: int
    columns: int
    rows: int
    padding: int
    extrude: bool
    width: int
    height: int

    @property
    def stride_x(self) -> int:
        return self.cell_width + 2 * self.padding

    @property
    def stride_y(self) -> int:
        return self.cell_height + 2 * self.padding

    def rect(self, index: int) -> CellRect:
        """The content rectangle (gutter excluded) of cell ``index``, in row-major order."""
        if not 0 <= index < self.count:
            raise IndexError(f"cell {index} outside 0..{self.count - 1}")
        row, column = divmod(index, self.columns)
        return CellRect(
            column * self.stride_x + self.padding,
            row * self.stride_y + self.padding,
            self.cell_width,
            self.cell_height,
        )

    def rects(self) -> list[CellRect]:
        return [self.rect(index) for index in range(self.count)]


def next_power_of_two(value: int) -> int:
    """The smallest power of two not below ``value`` (1 for 0 or 1)."""
    return 1 if value <= 1 else 1 << (int(value) - 1).bit_length()


def plan_layout(
    count: int,
    cell_width: int,
    cell_height: int,
    *,
    columns: int | None = None,
    padding: int = 2,
    extrude: bool = True,
    power_of_two: bool = False,
    max_side: int = MAX_SHEET_SIDE,
) -> SheetLayout:
    """Lay ``count`` cells out on one sheet.

    ``columns`` defaults to a near-square grid; a requested column count that would make
    the sheet wider than ``max_side`` is reduced so that it fits. ``power_of_two`` rounds
    each side of the sheet up to a power of two (the grid stays at the top-left).
    """
    if count < 1:
        raise SheetLayoutError("a sprite sheet needs at least one cell")
    if cell_width < 1 or cell_height < 1:
        raise SheetLayoutError(f"cell size {cell_width}x{cell_height}: both sides must be at least 1 pixel")
    if padding < 0:
        raise SheetLayoutError(f"padding {padding}: must not be negative")
    stride_x, stride_y = cell_width + 2 * padding, cell_height + 2 * padding
    fit_columns = max_side // stride_x
    if fit_columns < 1 or max_side // stride_y < 1:
        raise SheetLayoutError(f"cell {cell_width}x{cell_height} with padding {padding} exceeds {max_side} pixels")
    wanted = columns if columns is not None else math.ceil(math.sqrt(count))
    if wanted < 1:
        raise SheetLayoutError(f"columns {wanted}: must be at least 1")
    cols = max(1, min(wanted, count, fit_columns))
    rows = math.ceil(count / cols)
    width, height = cols * stride_x, rows * stride_y
    if power_of_two:
        width, height = next_power_of_two(width), next_power_of_two(height)
    if width > max_side or height > max_side:
        raise SheetLayoutError(
            f"{count} cells of {cell_width}x{cell_height} need a {width}x{height} sheet, "
            f"more than {max_side} pixels: use a smaller --size or fewer directions or frames"
        )
    return SheetLayout(count, cell_width, cell_height, cols, rows, padding, extrude, width, height)


class SheetCanvas:
    """One sheet being filled cell by cell (so a bake never holds every frame at once)."""

    def __init__(
        self, layout: SheetLayout, channels: int = 4, dtype: npt.DTypeLike = np.uint8, fill: float | tuple[float, ...] = 0
    ) -> None:
        self.layout = layout
        self.pixels: np.ndarray = np.full((layout.height, layout.width, channels), fill, dtype=dtype)

    def put(self, index: int, image: np.ndarray) -> None:
        """Write ``image`` (cell-sized, same channels) into cell ``index`` and its gutter."""
        put_cell(self.pixels, self.layout, index, image)


def put_cell(sheet: np.ndarray, layout: SheetLayout, index: int, image: np.ndarray) -> None:
    """Copy one cell image into ``sheet``, extruding its edge pixels into the gutter."""
    rect = layout.rect(index)
    if image.shape[:2] != (rect.h, rect.w):
        raise SheetLayoutError(f"cell {index}: image is {image.shape[1]}x{image.shape[0]}, the layout wants {rect.w}x{rect.h}")
    sheet[rect.y : rect.y + rect.h, rect.x : rect.x + rect.w] = image
    pad = layout.padding
    if not (layout.extrude and pad):
        return
    padded = np.pad(image, ((pad, pad), (pad, pad)) + ((0, 0),) * (image.ndim - 2), mode="edge")
    sheet[rect.y - pad : rect.y + rect.h + pad, rect.x - pad : rect.x + rect.w + pad] = padded


def bleed_color(image: np.ndarray) -> np.ndarray:
    """Straight-alpha RGBA with every fully transparent pixel's RGB taken from the nearest
    covered pixel (alpha stays 0): bilinear filtering at a silhouette then blends in the
    sprite's own colour, not black (TexturePacker's "alpha bleeding")."""
    empty = image[..., 3] == 0
    if not empty.any() or empty.all():
        return image
    _, (rows, cols) = ndimage.distance_transform_edt(empty, return_indices=True)
    out = image.copy()
    out[empty, :3] = image[rows[empty], cols[empty], :3]
    return out


def pack_cells(layout: SheetLayout, images: list[np.ndarray]) -> np.ndarray:
    """A whole sheet from ``layout.count`` equal images, in cell order."""
    if len(images) != layout.count:
        raise SheetLayoutError(f"{len(images)} images for a layout of {layout.count} cells")
    first = images[0]
    channels = first.shape[2] if first.ndim == 3 else 1
    canvas = SheetCanvas(layout, channels, first.dtype)
    for index, image in enumerate(images):
        canvas.put(index, image.reshape(image.shape[0], image.shape[1], channels))
    return canvas.pixels
