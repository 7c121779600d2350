"""Write frame sequences as GIF, APNG or numbered PNG files (Pillow), with straight alpha.

Frames are (H, W, 4) uint8 arrays, straight alpha, row 0 at the top. GIF has one
transparent palette entry and no partial alpha, so a GIF frame is flattened first:
pixels at least half covered are blended over the ``matte`` colour and kept, the rest
become transparent (the usual way to keep antialiased edges clean on a known page
colour). APNG and PNG keep the full 8-bit alpha unchanged.
"""
from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any, Literal

import numpy as np
from PIL import Image, PngImagePlugin

from s25d.errors import S25DError

AnimationFormat = Literal["gif", "apng", "png"]
TRANSPARENT_INDEX = 255


class AnimationWriteError(S25DError):
    """An animation could not be written (bad output name, unwritable folder)."""


def format_for_path(path: str | os.PathLike[str]) -> AnimationFormat:
    """The format an output name asks for: ``.gif``; ``.apng`` or ``.png`` (one animated
    file); a frame pattern (``{frame}`` or ``%04d`` in the name) for a PNG sequence."""
    name = os.fspath(path)
    if is_sequence_pattern(name):
        return "png"
    suffix = Path(name).suffix.lower()
    if suffix == ".gif":
        return "gif"
    if suffix in (".apng", ".png"):
        return "apng"
    raise AnimationWriteError(
        f"{name}: unknown animation type {suffix or '(no extension)'}: use .gif, .apng, .png "
        "or a PNG sequence pattern such as frames/turn_{frame:04d}.png"
    )


_PRINTF_FRAME = re.compile(r"%0?(\d*)d")


def is_sequence_pattern(name: str) -> bool:
    return "{frame" in name or bool(_PRINTF_FRAME.search(name))


def sequence_frame_path(pattern: str, index: int) -> Path:
    """The file of frame ``index`` of a ``{frame:04d}`` or ``%04d`` pattern."""
    if "{frame" in pattern:
        return Path(pattern.format(frame=index))
    return Path(_PRINTF_FRAME.sub(lambda m: f"{index:0{m.group(1) or 1}d}", pattern, count=1))


def flatten_for_gif(frame: np.ndarray, matte: tuple[int, int, int]) -> Image.Image:
    """A palette image (255 colours + one transparent entry) for one RGBA frame."""
    alpha = frame[..., 3:4].astype(np.float32) / 255.0
    rgb = frame[..., :3].astype(np.float32) * alpha + np.asarray(matte, np.float32) * (1.0 - alpha)
    opaque = frame[..., 3] >= 128
    rgb_image = Image.fromarray(np.rint(rgb).astype(np.uint8))
    paletted = rgb_image.quantize(colors=255, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    indices = np.asarray(paletted, dtype=np.uint8).copy()
    indices[~opaque] = TRANSPARENT_INDEX
    palette = (paletted.getpalette() or [])[: 255 * 3]
    palette += [0] * (255 * 3 - len(palette)) + list(matte)
    result = Image.frombytes("P", paletted.size, indices.tobytes())
    result.putpalette(palette)
    result.info["transparency"] = TRANSPARENT_INDEX
    return result


def _durations(count: int, fps: float) -> list[int]:
    """Per-frame durations in ms whose running total follows ``fps`` without drifting."""
    edges = [round(1000.0 * i / fps) for i in range(count + 1)]
    return [max(1, edges[i + 1] - edges[i]) for i in range(count)]


def _check_folder(path: Path) -> None:
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise AnimationWriteError(f"{path}: folder {folder} does not exist")


def _save(path: Path, picture: Image.Image, **params: Any) -> None:  # Pillow's writer options
    """Save through a temporary file and rename, so a reader never sees half a file."""
    _check_folder(path)
    temporary = path.with_name(path.name + ".tmp")
    try:
        picture.save(temporary, **params)
        os.replace(temporary, path)
    except OSError as error:
        temporary.unlink(missing_ok=True)
        raise AnimationWriteError(f"{path}: cannot write: {error.strerror or error}") from None


def write_gif(path: Path, frames: list[np.ndarray], fps: float, matte: tuple[int, int, int] = (255, 255, 255), loop: int = 0) -> None:
    """An endlessly looping GIF (``loop=0``); each frame replaces the previous one."""
    images = [flatten_for_gif(frame, matte) for frame in frames]
    _save(
        path, images[0], format="GIF", save_all=True, append_images=images[1:], duration=_durations(len(images), fps),
        loop=loop, disposal=2, transparency=TRANSPARENT_INDEX, optimize=False,
    )


def write_apng(path: Path, frames: list[np.ndarray], fps: float, loop: int = 0) -> None:
    """An animated PNG with full alpha; each frame replaces the previous one."""
    images = [Image.fromarray(np.ascontiguousarray(frame)) for frame in frames]
    _save(
        path, images[0], format="PNG", save_all=True, append_images=images[1:], duration=_durations(len(images), fps),
        loop=loop, disposal=PngImagePlugin.Disposal.OP_BACKGROUND, blend=PngImagePlugin.Blend.OP_SOURCE,
        default_image=False,
    )


def write_png(path: Path, image: np.ndarray, srgb: bool = False) -> None:
    """One PNG, written atomically: RGBA (straight alpha), RGB, or gray (uint16 or (H, W, 1) uint8).

    ``srgb`` marks the file's colours as sRGB (an ``sRGB`` chunk, perceptual intent)."""
    if image.ndim == 3 and image.shape[2] == 1:
        image = image.reshape(image.shape[0], image.shape[1])
    info = None
    if srgb:
        info = PngImagePlugin.PngInfo()
        info.add(b"sRGB", b"\x00")
    _save(path, Image.fromarray(np.ascontiguousarray(image)), format="PNG", pnginfo=info)


class AnimationWriter:
    """Collects frames for one output and writes it on ``close`` (PNG sequences at once)."""

    def __init__(self, path: str | os.PathLike[str], fps: float, matte: tuple[int, int, int] = (255, 255, 255)) -> None:
        self.target = os.fspath(path)
        self.format = format_for_path(self.target)
        self.fps = fps
        self.matte = matte
        self.frames: list[np.ndarray] = []
        self.written: list[Path] = []
        self.count = 0

    def add(self, frame: np.ndarray) -> None:
        if self.format == "png":
            path = sequence_frame_path(self.target, self.count)
            write_png(path, frame)
            self.written.append(path)
        else:
            self.frames.append(frame)
        self.count += 1

    def close(self) -> list[Path]:
        """Write the collected frames; the files written, in order."""
        if self.format == "png":
            return list(self.written)
        if not self.frames:
            raise AnimationWriteError(f"{self.target}: no frames to write")
        path = Path(self.target)
        if self.format == "gif":
            write_gif(path, self.frames, self.fps, self.matte)
        else:
            write_apng(path, self.frames, self.fps)
        return [path]
