"""The 3D viewport: a QOpenGLWindow that draws the model and the editing overlays.

The model is drawn by the same renderer as ``s25d render`` into the window's own framebuffer;
tools, selection, control points and the view cube are painted over it with QPainter. It
redraws only when the document, the selection, the orientation or the camera change (or on a
timer while an animated effect is shown).

It is a QOpenGLWindow embedded in the main window by ``QWidget.createWindowContainer`` (the
``widget`` attribute), not a QOpenGLWidget: a frame goes to the screen by a buffer swap,
where a QOpenGLWidget's goes through Qt's widget composition (a read back into the backing
store, then a copy to the X window), which on a software renderer cost more than drawing the
model (docs/PERFORMANCE.md). Mouse, wheel and key events arrive on this window; drops on it
go to the main window. The surface is multisampled (4) on a GPU and single-sampled on a
software renderer, where multisampling is slow and the renderer's edge fringes already
anti-alias the model.

Mouse: left goes to the active tool (or the view cube); middle drag or Alt+left orbits
(a trackball in pitch/yaw: 2.5D models turn in those two angles); right drag or
Shift+middle pans; the wheel zooms at the cursor.
"""
from __future__ import annotations

import dataclasses
import functools
import time

import numpy as np
from PyQt6.QtCore import QCoreApplication, QEvent, QPointF, QRect, QSize, Qt, QTimer
from PyQt6.QtGui import (
    QColor,
    QImage,
    QKeyEvent,
    QMouseEvent,
    QOffscreenSurface,
    QOpenGLContext,
    QPainter,
    QPainterPath,
    QPen,
    QSurfaceFormat,
    QWheelEvent,
)
from PyQt6.QtOpenGL import QOpenGLWindow
from PyQt6.QtWidgets import QWidget

from s25d.model.view import ViewAt
from s25d.plugin_host.manager import EffectRegistry
from s25d.render.gl import GL
from s25d.render.renderer import Renderer
from s25d.ui.editor_state import Editor
from s25d.ui.geometry import orientation_facing
from s25d.ui.onion import onion_outlines
from s25d.ui.scene import Outline, editor_outlines, hit_part
from s25d.ui.signals import signal
from s25d.ui.tools.base import CLICK_SLOP_PX, Tool
from s25d.ui.tools.constraint import ConstraintTool
from s25d.ui.tools.move import MoveTool
from s25d.ui.tools.pen import PenTool
from s25d.ui.tools.redraw import RedrawTool
from s25d.ui.tools.select import SelectTool
from s25d.ui.view_camera import ViewCamera
from s25d.ui.view_cube import ViewCube

ORBIT_DEG_PER_PX = 0.4
WHEEL_ZOOM_PER_NOTCH = 1.15
ANIMATION_INTERVAL_MS = 33
BACKGROUND = (0.93, 0.93, 0.95, 1.0)
SELECTION_COLOR = QColor(30, 120, 230)
GUESS_OPACITY = 0.45
GUESS_OUTLINE_COLOR = QColor(90, 96, 112)
ONION_COLOR = QColor(230, 120, 40, 150)
SOFTWARE_RENDERERS = ("llvmpipe", "softpipe", "swrast")
OVERLAY_TILE_PX = 32
DRAG_EVENTS = (QEvent.Type.DragEnter, QEvent.Type.DragMove, QEvent.Type.DragLeave, QEvent.Type.Drop)


@functools.cache
def probe_gl_renderer() -> str:
    """GL_RENDERER of a context made with Qt's default format (before the viewport has one)."""
    context = QOpenGLContext()
    context.setFormat(QSurfaceFormat.defaultFormat())
    surface = QOffscreenSurface()
    surface.setFormat(context.format())
    surface.create()
    if not context.create() or not context.makeCurrent(surface):
        return ""
    try:
        return GL.glGetString(GL.GL_RENDERER).decode()
    finally:
        context.doneCurrent()


def surface_samples(gl_renderer: str) -> int:
    """Samples per pixel of the viewport's surface: 4 on a GPU, none on a software renderer."""
    return 0 if any(name in gl_renderer.lower() for name in SOFTWARE_RENDERERS) else 4


def viewport_format() -> QSurfaceFormat:
    """Qt's default format (configure_qt_gl) with the sample count for this machine's GL."""
    fmt = QSurfaceFormat(QSurfaceFormat.defaultFormat())
    fmt.setSamples(surface_samples(probe_gl_renderer()))
    return fmt


def painted_rects(image: QImage, tile: int = OVERLAY_TILE_PX) -> list[QRect]:
    """Rectangles (in tiles of ``tile`` pixels) covering every pixel of ``image`` that is not
    fully transparent (premultiplied ARGB32): runs of painted tiles along each row of tiles,
    merged down the rows while a run keeps its columns."""
    width, height = image.width(), image.height()
    bits = image.constBits()
    assert bits is not None, "painted_rects takes a non-null image"
    bits.setsize(image.sizeInBytes())
    raw = np.frombuffer(bits, np.uint32)  # type: ignore[call-overload]  # sip.voidptr has the buffer protocol
    pixels = raw.reshape(height, image.bytesPerLine() // 4)[:, :width]
    whole = height // tile * tile  # whole tiles by reshape and max: several times faster than reduceat
    rows = [pixels[:whole].reshape(-1, tile, width).max(axis=1)]
    if whole < height:
        rows.append(pixels[whole:].max(axis=0, keepdims=True))
    by_row = np.vstack(rows)
    columns = -(-width // tile)
    padded = np.zeros((by_row.shape[0], columns * tile), np.uint32)
    padded[:, :width] = by_row
    tiles = padded.reshape(by_row.shape[0], columns, tile).max(axis=2) != 0
    rects: list[QRect] = []
    open_runs: dict[tuple[int, int], int] = {}  # (first column, end column) -> first row
    for row in range(tiles.shape[0] + 1):
        line = tiles[row] if row < tiles.shape[0] else np.zeros(tiles.shape[1], bool)
        edges = np.flatnonzero(np.diff(np.concatenate(([False], line, [False])).astype(np.int8)))
        runs = set(zip(edges[::2].tolist(), edges[1::2].tolist()))
        for run in [run for run in open_runs if run not in runs]:
            first = open_runs.pop(run)
            x, y = run[0] * tile, first * tile
            rects.append(QRect(x, y, min(run[1] * tile, width) - x, min(row * tile, height) - y))
        for run in runs:
            open_runs.setdefault(run, row)
    return rects


def faded_guesses(view: ViewAt) -> ViewAt:
    """The editor's view with its guesses drawn lighter (``GUESS_OPACITY``), as a new value."""
    if not any(shape.guess for shape in view.shapes):
        return view
    shapes = [dataclasses.replace(shape, opacity=shape.opacity * GUESS_OPACITY) if shape.guess else shape
              for shape in view.shapes]
    return ViewAt(view.pitch, view.yaw, shapes)


def over(color: tuple, backdrop: tuple) -> tuple[float, float, float, float]:
    """``color`` (straight alpha) composited over an opaque ``backdrop``."""
    alpha = float(color[3])
    r, g, b = (float(c) * alpha + float(b) * (1.0 - alpha) for c, b in zip(color[:3], backdrop[:3]))
    return r, g, b, 1.0


class Viewport(QOpenGLWindow):
    """Draws the interpolated model at the editor's orientation and routes mouse gestures.

    ``widget`` is the container to put in a widget layout (it takes the keyboard focus
    for this window and sets the minimum size).
    """

    statusMessage = signal(str)
    toolChanged = signal(str)
    effectErrorsChanged = signal()  # an effect failed to compile (renderer.effect_errors grew)

    def __init__(self, editor: Editor, effects: EffectRegistry, parent: QWidget | None = None) -> None:
        super().__init__(QOpenGLWindow.UpdateBehavior.NoPartialUpdate)
        self._drawn_ahead = False  # see event()
        self._overlay: QImage | None = None  # see _paint_overlays_antialiased()
        self._overlay_rects: list[QRect] = []
        self.setFormat(viewport_format())
        self.widget = QWidget.createWindowContainer(self, parent)  # type: ignore[type-var]  # PyQt6 6.12's stub types parent as Self
        self.widget.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.widget.setMinimumSize(320, 240)
        self.editor = editor
        self.effects = effects
        self.renderer: Renderer | None = None
        self.last_frame_ms = 0.0
        self.camera = ViewCamera(roll=editor.drawing_roll)
        self.cube = ViewCube()
        self.tools: dict[str, Tool] = {
            tool.name: tool
            for tool in (PenTool(self), RedrawTool(self), MoveTool(self), SelectTool(self), ConstraintTool(self))
        }
        self.tool = self.tools["select"]
        self.onion_skin = False
        self.gl_renderer_string = ""
        self.frames_drawn = 0
        self._drag: str | None = None  # "tool", "orbit", "pan", "cube"
        self._last = QPointF()
        self._press = QPointF()
        self._outline_cache: tuple[tuple, list[Outline]] | None = None
        self._fit_when_sized = False  # a fit asked for before the window had a size
        self._started = time.monotonic()
        self.animation = QTimer(self)
        self.animation.setInterval(ANIMATION_INTERVAL_MS)
        self.animation.timeout.connect(self.update)
        editor.changed.connect(self.update)
        editor.selectionChanged.connect(self.update)
        editor.orientationChanged.connect(self.update)
        editor.documentReplaced.connect(self.fit_to_model)

    # tools and status --------------------------------------------------------------
    def set_tool(self, name: str) -> None:
        if self.tool.name == name:
            return
        self.tool.deactivate()
        self.tool = self.tools[name]
        self.toolChanged.emit(name)
        self.status(self.tool.tooltip)
        self.update()

    def status(self, message: str) -> None:
        self.statusMessage.emit(message)

    # scene queries -----------------------------------------------------------------
    def outlines(self) -> list[Outline]:
        """Every part's outline at the current orientation, guesses included (cached per revision)."""
        key = (self.editor.revision, self.editor.pitch, self.editor.yaw, id(self.editor.doc))
        if self._outline_cache is None or self._outline_cache[0] != key:
            self._outline_cache = (key, editor_outlines(self.editor))
        return self._outline_cache[1]

    def part_at(self, x: float, y: float, tolerance_px: float) -> str | None:
        return hit_part(self.outlines(), self.camera.to_model(x, y), tolerance_px / self.camera.scale)

    def fit_to_model(self) -> None:
        """Frame the whole model (F); asked before the window has a size (a model opened before
        it is shown), it frames the model once the window is laid out."""
        self.camera.width, self.camera.height = self.width(), self.height()  # resizeGL comes at the first paint
        self._fit_when_sized = self.width() <= 0 or self.height() <= 0
        outlines = self.outlines()
        if outlines:
            shown = np.vstack([np.vstack(outline.polylines) for outline in outlines]) @ self.camera.roll().T
            self.camera.fit((*shown.min(axis=0), *shown.max(axis=0)))
        else:
            self.camera.fit((-100.0, -100.0, 100.0, 100.0))
        self.update()

    # GL ----------------------------------------------------------------------------
    def initializeGL(self) -> None:
        self.gl_renderer_string = GL.glGetString(GL.GL_RENDERER).decode()
        # The renderer draws straight into the window's framebuffer: its edge fringes
        # anti-alias the model, and on a GPU the surface's 4 samples smooth the overlays too.
        self.renderer = Renderer(self.effects, samples=0)
        self.context().aboutToBeDestroyed.connect(self._release_gl)

    def _release_gl(self) -> None:
        if self.renderer is not None:
            self.makeCurrent()
            self.renderer.release()
            self.renderer = None
            self.doneCurrent()

    def resizeGL(self, width: int, height: int) -> None:
        self.camera.width, self.camera.height = self.width(), self.height()
        if self._fit_when_sized and self.width() > 0 and self.height() > 0:
            self.fit_to_model()

    def paintGL(self) -> None:
        start = time.perf_counter()
        self._draw()
        self.frames_drawn += 1
        self.last_frame_ms = (time.perf_counter() - start) * 1e3

    def update(self) -> None:
        """Schedule a redraw (Qt coalesces calls until the window's next update request)."""
        self._drawn_ahead = False
        super().update()

    def repaint(self) -> None:
        """Draw and swap now (QWidget.repaint's counterpart; update() schedules it)."""
        super().update()
        QCoreApplication.sendEvent(self, QEvent(QEvent.Type.UpdateRequest))
        self._drawn_ahead = True  # the update request already pending would draw the same again

    def grabFramebuffer(self) -> QImage:
        """The picture as it is now, drawn afresh (the back buffer is undefined after a swap)."""
        if not self.isValid():
            return QImage()
        self.makeCurrent()
        try:
            self._draw()
            return super().grabFramebuffer()
        finally:
            self.doneCurrent()

    def _draw(self) -> None:
        doc = self.editor.doc
        view = faded_guesses(self.editor.view_here())
        ratio = self.devicePixelRatio()
        camera = self.camera.render_camera()
        if ratio != 1.0:
            camera = type(camera)(camera.center, camera.scale * ratio, round(camera.width * ratio), round(camera.height * ratio))
        errors_before = len(self.renderer.effect_errors)
        backdrop = over(doc.background, BACKGROUND)  # the editor's backdrop shows through a transparent background
        self.renderer.render(doc, view, camera, framebuffer=self.defaultFramebufferObject(), time=self.clock(),
                             background=backdrop)
        # Hand the frame to the driver now: on llvmpipe its threads rasterise it while the
        # overlays are painted (the swap would start them only after; docs/PERFORMANCE.md).
        GL.glFlush()
        if len(self.renderer.effect_errors) != errors_before:
            QTimer.singleShot(0, self.effectErrorsChanged.emit)
        self._update_animation(view)
        self._paint_overlays_antialiased()

    def _paint_overlays_antialiased(self) -> None:
        """The overlays over the picture, antialiased on any surface.

        Qt's GL paint engine antialiases only through the surface's samples; on a
        single-sampled surface the overlays are painted by the raster engine into an
        image first, and only its painted tiles are drawn over the picture (uploading
        and blending the whole window-sized image costs more than the tiles; docs/PERFORMANCE.md).
        """
        if self.format().samples() > 1:
            painter = QPainter(self)
            painter.setRenderHint(QPainter.RenderHint.Antialiasing)
            self._paint_overlays(painter)
            painter.end()
            return
        ratio = self.devicePixelRatio()
        size = QSize(round(self.width() * ratio), round(self.height() * ratio))
        if self._overlay is None or self._overlay.size() != size:
            self._overlay = QImage(size, QImage.Format.Format_ARGB32_Premultiplied)
            self._overlay.fill(Qt.GlobalColor.transparent)
            self._overlay_rects = []
        painter = QPainter(self._overlay)
        painter.setCompositionMode(QPainter.CompositionMode.CompositionMode_Clear)
        for rect in self._overlay_rects:  # what the last frame painted
            painter.fillRect(rect, Qt.GlobalColor.transparent)
        painter.setCompositionMode(QPainter.CompositionMode.CompositionMode_SourceOver)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        painter.scale(ratio, ratio)
        self._paint_overlays(painter)
        painter.end()
        self._overlay_rects = painted_rects(self._overlay)
        painter = QPainter(self)
        for rect in self._overlay_rects:
            piece = self._overlay.copy(rect)
            piece.setDevicePixelRatio(ratio)
            painter.drawImage(QPointF(rect.x() / ratio, rect.y() / ratio), piece)
        painter.end()

    def clock(self) -> float:
        """Seconds since the viewport started: the time animated effects see."""
        return time.monotonic() - self._started

    def _update_animation(self, view: ViewAt) -> None:
        """Keep redrawing on a timer only while an animated effect is on screen."""
        animated = False
        for shape in view.shapes:
            material = self.editor.doc.materials.get(shape.material) if shape.material else None
            spec = self.renderer.effects.get(material.effect) if material is not None else None
            animated = animated or bool(spec is not None and spec.animated)
        if animated and not self.animation.isActive():
            self.animation.start()
        elif not animated and self.animation.isActive():
            self.animation.stop()

    # overlays ----------------------------------------------------------------------
    def _paint_overlays(self, painter: QPainter) -> None:
        selected = set(self.editor.selection)
        if self.onion_skin:
            for outline in onion_outlines(self.editor):
                self._paint_outline(painter, outline, QPen(ONION_COLOR, 1.2))
        guesses = any(shape.guess for shape in self.editor.view_here().shapes)
        for outline in self.outlines() if selected or guesses else []:
            if outline.guess:
                color = SELECTION_COLOR if outline.part_id in selected else GUESS_OUTLINE_COLOR
                self._paint_outline(painter, outline, QPen(color, 1.3, Qt.PenStyle.DashLine))
            elif outline.part_id in selected:
                self._paint_outline(painter, outline, QPen(SELECTION_COLOR, 1.5))
        self._paint_control_points(painter)
        self.tool.paint(painter)
        self.cube.paint(painter, self.width(), self.editor.pitch, self.editor.yaw)
        self._paint_caption(painter)

    def _paint_outline(self, painter: QPainter, outline: Outline, pen: QPen) -> None:
        painter.setPen(pen)
        painter.setBrush(Qt.BrushStyle.NoBrush)
        for polyline, closed in zip(outline.polylines, outline.closed):
            screen = self.camera.to_screen(polyline)
            path = QPainterPath(QPointF(*screen[0]))
            for x, y in screen[1:]:
                path.lineTo(float(x), float(y))
            if closed:
                path.closeSubpath()
            painter.drawPath(path)

    def _paint_control_points(self, painter: QPainter) -> None:
        here = self.editor.key_view_here()
        if here is None or self.tool.name not in ("move", "select"):
            return
        chosen = self.editor.selected_points
        for part_id in self.editor.selection:
            for path_index, path in enumerate(self.editor.paths_here(part_id)):
                screen = self.camera.to_screen(path.points)
                n = len(screen)
                painter.setPen(QPen(QColor(120, 130, 150), 1.0))
                for i in range(0, n, 3):
                    for j in (i - 1, i + 1):
                        if 0 <= j < n or (path.closed and j == -1):
                            painter.drawLine(QPointF(*screen[i]), QPointF(*screen[j % n]))
                for i, (x, y) in enumerate(screen):
                    anchor = i % 3 == 0
                    painter.setPen(QPen(SELECTION_COLOR, 1.0))
                    if anchor:
                        picked = (part_id, path_index, i) in chosen
                        painter.setBrush(SELECTION_COLOR if picked else QColor(255, 255, 255))
                        painter.drawRect(int(x) - 3, int(y) - 3, 7, 7)
                    else:
                        painter.setBrush(SELECTION_COLOR)
                        painter.drawEllipse(QPointF(x, y), 2.5, 2.5)

    def _paint_caption(self, painter: QPainter) -> None:
        painter.setPen(QColor(70, 74, 86))
        painter.drawText(12, 22, self.caption())

    def caption(self) -> str:
        """Where the viewer is: the angles, the cube face seen head-on, the key view (or none),
        and how many parts show as guesses here."""
        here = self.editor.key_view_here()
        name = f"key view: {here.name or here.id}" if here else "between key views (editing adds one)"
        face = self.cube.face_label(self.editor.pitch, self.editor.yaw)
        seen = f"{face} face   " if face else ""
        guesses = sum(1 for shape in self.editor.view_here().shapes if shape.guess)
        note = ""
        if guesses:
            note = f"   {guesses} part{'s' if guesses != 1 else ''} not drawn here (dashed: guesses; move or Redraw to draw)"
        return f"pitch {self.editor.pitch:.0f}°  yaw {self.editor.yaw:.0f}°   {seen}{name}{note}"

    # events ------------------------------------------------------------------------
    def event(self, event: QEvent) -> bool:
        """Drags over the viewport are the main window's (it opens dropped files).

        Qt's QOpenGLWindow draws on every update request, dirty or not: one still pending
        after a repaint() with no update() since is dropped.
        """
        if event.type() == QEvent.Type.UpdateRequest and self._drawn_ahead:
            self._drawn_ahead = False
            return True
        if event.type() in DRAG_EVENTS:
            target = self.widget.window()
            if target is not self.widget and target.acceptDrops():
                return QCoreApplication.sendEvent(target, event)
        return super().event(event)

    def mousePressEvent(self, event: QMouseEvent) -> None:
        self._last = self._press = event.position()
        button, alt = event.button(), bool(event.modifiers() & Qt.KeyboardModifier.AltModifier)
        shift = bool(event.modifiers() & Qt.KeyboardModifier.ShiftModifier)
        pos = event.position()
        if button == Qt.MouseButton.LeftButton and self.cube.rect(self.width()).contains(pos):
            self._drag = "cube"
        elif button == Qt.MouseButton.MiddleButton and shift or button == Qt.MouseButton.RightButton:
            self._drag = "pan"
        elif button == Qt.MouseButton.MiddleButton or (button == Qt.MouseButton.LeftButton and alt):
            self._drag = "orbit"
        elif button == Qt.MouseButton.LeftButton:
            self._drag = "tool"
            self.tool.press(event)

    def mouseMoveEvent(self, event: QMouseEvent) -> None:
        pos = event.position()
        dx, dy = pos.x() - self._last.x(), pos.y() - self._last.y()
        self._last = pos
        if self._drag == "tool":
            self.tool.move(event)
        elif self._drag == "orbit" or (self._drag == "cube" and self._moved(pos)):
            self.orbit(dx, dy)
        elif self._drag == "pan":
            self.camera.pan_pixels(dx, dy)
            self.update()
        elif self._drag is None:
            self._hover(event)

    def mouseReleaseEvent(self, event: QMouseEvent) -> None:
        drag, self._drag = self._drag, None
        if drag == "tool":
            self.tool.release(event)
        elif drag == "cube" and not self._moved(event.position()):
            self.snap_to_cube(event.position().x(), event.position().y())

    def mouseDoubleClickEvent(self, event: QMouseEvent) -> None:
        if event.button() == Qt.MouseButton.LeftButton and not self.cube.rect(self.width()).contains(event.position()):
            self.tool.double_click(event)

    def _moved(self, pos: QPointF) -> bool:
        return abs(pos.x() - self._press.x()) > CLICK_SLOP_PX or abs(pos.y() - self._press.y()) > CLICK_SLOP_PX

    def _hover(self, event: QMouseEvent) -> None:
        pos = event.position()
        hover = self.cube.pick(pos.x(), pos.y(), self.width(), self.editor.pitch, self.editor.yaw)
        if hover != self.cube.hover:
            self.cube.hover = hover
            self.update()
        if hover is None:
            self.tool.move(event)

    def orbit(self, dx: float, dy: float) -> None:
        """Turn the model: horizontal drag changes yaw, vertical drag pitch."""
        self.editor.set_orientation(self.editor.pitch + dy * ORBIT_DEG_PER_PX, self.editor.yaw + dx * ORBIT_DEG_PER_PX)

    def snap_to_cube(self, x: float, y: float) -> bool:
        """A click on the cube: look at the face, edge or corner under it, or turn by an arrow."""
        direction = self.cube.pick(x, y, self.width(), self.editor.pitch, self.editor.yaw)
        if direction is None:
            turn = self.cube.pick_arrow(x, y, self.width())
            if turn is None:
                return False
            snap = lambda angle: round(angle / 45.0) * 45.0  # noqa: E731
            self.editor.set_orientation(snap(self.editor.pitch + turn[0]), snap(self.editor.yaw + turn[1]))
            return True
        pitch, yaw = orientation_facing(np.array(direction, dtype=float))
        self.editor.set_orientation(round(pitch, 6), round(yaw, 6))
        return True

    def wheelEvent(self, event: QWheelEvent) -> None:
        notches = event.angleDelta().y() / 120.0
        pos = event.position()
        self.camera.zoom_at(WHEEL_ZOOM_PER_NOTCH**notches, pos.x(), pos.y())
        self.update()

    def keyPressEvent(self, event: QKeyEvent) -> None:
        if self.tool.key(event):
            return
        if event.key() == Qt.Key.Key_F:
            self.fit_to_model()
            return
        super().keyPressEvent(event)
