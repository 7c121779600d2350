"""A turntable: the model orbiting once, with its materials, as GIF, APNG or PNG frames.

Frame i shows yaw ``start_yaw + direction * 360 * i / frames`` at a fixed pitch and time
``i / fps`` (so animated effects move as they would in the editor), all with one camera
fitted to every yaw of the turn: the model turns in place instead of breathing.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from s25d.errors import S25DError
from s25d.export.animation import AnimationWriter, format_for_path
from s25d.export.frames import FrameSource, gl_frame_source
from s25d.export.manifest import Direction
from s25d.model.document import Document

ProgressFn = Callable[[int, int], bool]


class TurntableError(S25DError):
    """The turntable's options make no animation."""


@dataclass(frozen=True)
class TurntableOptions:
    """Frames per turn, view and timing; ``background`` None keeps the model's own background."""

    frames: int = 72
    pitch: float = 0.0
    start_yaw: float = 0.0
    clockwise: bool = False
    fps: float = 24.0
    width: int = 512
    height: int = 512
    samples: int = 4
    margin: float | None = None
    background: tuple[float, float, float, float] | None = None
    matte: tuple[int, int, int] = (255, 255, 255)
    shadows: bool = False  # every light casts shadows (--shadows)
    light: tuple[float, float, float] | None = None  # one view-space light for the model's (--light)

    def directions(self) -> list[Direction]:
        sign = -1.0 if self.clockwise else 1.0
        return [Direction(self.pitch, round((self.start_yaw + sign * 360.0 * i / self.frames) % 360.0, 6)) for i in range(self.frames)]

    def check(self) -> None:
        if self.frames < 1:
            raise TurntableError(f"--frames {self.frames}: needs at least one frame")
        if not self.fps > 0:
            raise TurntableError(f"--fps {self.fps:g}: must be positive")
        if not -90.0 <= self.pitch <= 90.0:
            raise TurntableError(f"--pitch {self.pitch:g}: a pitch lies in [-90, 90] degrees")
        if self.width < 1 or self.height < 1:
            raise TurntableError(f"--size {self.width}x{self.height}: both sides must be at least 1 pixel")


@dataclass
class TurntableResult:
    """The files written (none when cancelled)."""

    files: list[Path] = field(default_factory=list)
    cancelled: bool = False


def over_background(frame: np.ndarray, background: tuple[float, float, float, float] | None) -> np.ndarray:
    """``frame`` composited over a straight-alpha background colour (unchanged for None)."""
    if background is None:
        return frame
    fg = frame.astype(np.float32) / 255.0
    bg = np.asarray(background, np.float32)
    alpha = fg[..., 3:4] + bg[3] * (1.0 - fg[..., 3:4])
    rgb = (fg[..., :3] * fg[..., 3:4] + bg[:3] * bg[3] * (1.0 - fg[..., 3:4])) / np.maximum(alpha, 1e-6)
    out = np.concatenate([rgb, alpha], axis=-1)
    return np.rint(np.clip(out, 0.0, 1.0) * 255.0).astype(np.uint8)


def render_turntable(
    doc: Document,
    output: str | Path,
    options: TurntableOptions = TurntableOptions(),
    progress: ProgressFn | None = None,
    source: FrameSource | None = None,
) -> TurntableResult:
    """Render every frame of the turn and write ``output`` (its name chooses the format)."""
    options.check()
    format_for_path(output)
    directions = options.directions()
    if source is not None:
        return _render_frames(output, options, progress, source, directions)
    own = gl_frame_source(doc, directions, options.width, options.height, options.samples, options.margin)
    try:
        return _render_frames(output, options, progress, own, directions)
    finally:
        own.release()


def _render_frames(
    output: str | Path, options: TurntableOptions, progress: ProgressFn | None, source: FrameSource, directions: list[Direction]
) -> TurntableResult:
    writer = AnimationWriter(output, options.fps, options.matte)
    for index, direction in enumerate(directions):
        frame = source.render(direction.pitch, direction.yaw, index / options.fps, "color")
        writer.add(over_background(frame, options.background))
        if progress is not None and progress(index + 1, len(directions)) is False:
            for path in writer.written:
                path.unlink(missing_ok=True)
            return TurntableResult(cancelled=True)
    return TurntableResult(writer.close())


def turntable_file(model: str, progress: ProgressFn | None = None, *, output: str, options: TurntableOptions) -> TurntableResult:
    """Load a .s25d file and write its turntable; ``{name}`` in ``output`` is the file stem (a batch task)."""
    from s25d.io.archive import load_document
    from s25d.model.document import with_lights

    doc = load_document(Path(model))
    doc = with_lights(doc, options.shadows, options.light)
    return render_turntable(doc, output.replace("{name}", Path(model).stem), options, progress)
