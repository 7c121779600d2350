"""Random user actions on the real editor window, for the seeded random-action tests.

Each action is what a user does with the mouse, the keyboard, the tool bar, the menus and the
docks: draw, move a part or a point, redraw, hide in a key view, merge, assign a material and
change its parameters, add, visit and delete key views, turn the model, add, move and remove
lights, rename, set a depth, delete, undo, redo, save and reopen. An action that cannot apply
(nothing to move, say) does what the window does then: nothing, or a message.
"""
from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtWidgets import QApplication

from s25d.ui.scene import Outline
from ui_gestures import LEFT, NO_MODS, click_tool, drag, pixel

SHIFT = Qt.KeyboardModifier.ShiftModifier
MARGIN_PX = 8
MIDDLE = Qt.MouseButton.MiddleButton


class RandomUser:
    """Plays random actions on ``window``; ``log`` keeps what was done, for the failure report."""

    def __init__(self, qtbot, window, rng: np.random.Generator, folder: Path) -> None:
        self.qtbot, self.window, self.rng, self.folder = qtbot, window, rng, folder
        self.log: list[str] = []
        self.saves = 0
        self.actions: list[tuple[float, Callable[[], str]]] = [
            (6, self.draw), (5, self.move_part), (3, self.move_point), (3, self.redraw), (2, self.hide_here),
            (1, self.merge), (2, self.material), (2, self.parameter), (2, self.fill), (2, self.add_preset),
            (3, self.visit_key_view), (1, self.add_here), (1, self.delete_key_view), (4, self.orbit),
            (1, self.add_light), (2, self.drag_light), (1, self.remove_light), (1, self.rename), (1, self.depth),
            (1, self.delete), (1, self.constraint), (2, self.clip), (6, self.undo), (3, self.redo),
            (1, self.save_and_reopen),
        ]

    # choosing ----------------------------------------------------------------------
    @property
    def editor(self):
        return self.window.editor

    @property
    def viewport(self):
        return self.window.viewport

    def step(self) -> str:
        weights = np.array([w for w, _ in self.actions], dtype=float)
        _, action = self.actions[int(self.rng.choice(len(self.actions), p=weights / weights.sum()))]
        done = action()
        QApplication.processEvents()
        self.log.append(done)
        return done

    def on_screen(self, x: float, y: float, margin: int = MARGIN_PX) -> bool:
        point = pixel(self.viewport, x, y)
        return margin <= point.x() < self.viewport.width() - margin and margin <= point.y() < self.viewport.height() - margin

    def point(self) -> tuple[float, float]:
        """A model point under a random pixel of the viewport (away from its edges)."""
        x = int(self.rng.integers(3 * MARGIN_PX, self.viewport.width() - 3 * MARGIN_PX))
        y = int(self.rng.integers(3 * MARGIN_PX, self.viewport.height() - 3 * MARGIN_PX))
        return self.viewport.camera.to_model(x, y)

    def shown_part(self) -> Outline | None:
        outlines = [o for o in self.viewport.outlines() if any(self.on_screen(*p[0]) for p in o.polylines)]
        return outlines[int(self.rng.integers(len(outlines)))] if outlines else None

    def inside(self, outline) -> tuple[float, float]:
        """A point of the outline on screen (on it: hit-testing takes the curve's neighbourhood too)."""
        points = [p for poly in outline.polylines for p in poly if self.on_screen(*p)]
        return tuple(float(v) for v in points[int(self.rng.integers(len(points)))])  # type: ignore[return-value]

    def nudge(self, x: float, y: float, reach_px: float) -> tuple[float, float]:
        """A point up to ``reach_px`` pixels from (x, y), kept on screen."""
        start = pixel(self.viewport, x, y)
        dx, dy = self.rng.uniform(-reach_px, reach_px, 2)
        px = min(max(start.x() + dx, MARGIN_PX), self.viewport.width() - MARGIN_PX)
        py = min(max(start.y() + dy, MARGIN_PX), self.viewport.height() - MARGIN_PX)
        return self.viewport.camera.to_model(px, py)

    def click(self, x: float, y: float, modifier=NO_MODS) -> None:
        self.qtbot.mouseClick(self.viewport, LEFT, modifier, pixel(self.viewport, x, y))

    def select_some_part(self) -> str | None:
        outline = self.shown_part()
        if outline is None:
            return None
        click_tool(self.qtbot, self.window, "select")
        self.click(*self.inside(outline))
        return outline.part_id

    def polygon(self, tool: str, closed: bool, shift: bool = False) -> None:
        click_tool(self.qtbot, self.window, tool)
        centre = self.point()
        count = int(self.rng.integers(3, 7))
        points = np.array([self.nudge(*centre, 60.0) for _ in range(count)])
        angles = np.arctan2(*(points - np.mean(points, axis=0)).T[::-1])
        points = points[np.argsort(angles)]  # a star-shaped polygon, most of the time
        for x, y in points:
            self.click(x, y)
        if closed:
            self.click(*points[0], SHIFT if shift else NO_MODS)
        else:
            self.qtbot.keyClick(self.viewport, Qt.Key.Key_Return, SHIFT if shift else NO_MODS)

    # the actions -------------------------------------------------------------------
    def draw(self) -> str:
        closed = bool(self.rng.random() < 0.8)
        self.polygon("pen", closed)
        return f"draw {'shape' if closed else 'curve'}"

    def move_part(self) -> str:
        outline = self.shown_part()
        if outline is None:
            return "move: nothing shown"
        click_tool(self.qtbot, self.window, "move")
        x, y = self.inside(outline)
        drag(self.qtbot, self.viewport, pixel(self.viewport, x, y), pixel(self.viewport, *self.nudge(x, y, 60.0)), steps=3)
        return f"move {outline.part_id}"

    def move_point(self) -> str:
        part_id = self.select_some_part()
        paths = self.editor.paths_here(part_id) if part_id and part_id in self.editor.selection else []
        if not paths:
            return "move point: none here"
        click_tool(self.qtbot, self.window, "move")
        points = [p for p in paths[int(self.rng.integers(len(paths)))].points if self.on_screen(*p)]
        if not points:
            return "move point: none on screen"
        x, y = points[int(self.rng.integers(len(points)))]
        drag(self.qtbot, self.viewport, pixel(self.viewport, x, y), pixel(self.viewport, *self.nudge(x, y, 30.0)), steps=2)
        return f"move a point of {part_id}"

    def redraw(self) -> str:
        part_id = self.select_some_part()
        if part_id is None or self.editor.selection != [part_id]:
            return "redraw: nothing selected"
        fill = self.editor.doc.part(part_id).kind == "fill"
        self.polygon("redraw", closed=fill, shift=bool(self.rng.random() < 0.2))
        return f"redraw {part_id}"

    def hide_here(self) -> str:
        part_id = self.select_some_part()
        self.window.hide_here_action.trigger()
        return f"hide here {part_id}"

    def merge(self) -> str:
        parts = self.editor.doc.parts
        if len(parts) < 2:
            return "merge: too few parts"
        source, target = self.rng.choice(len(parts), 2, replace=False)
        self.editor.select([parts[int(source)].id])
        target_id = parts[int(target)].id
        self.window.fill_merge_menu(self.window.merge_menu)
        for action in self.window.merge_menu.actions():
            if action.text() == (self.editor.doc.part(target_id).name or target_id):
                action.trigger()
                break
        return f"merge into {target_id}"

    def material(self) -> str:
        if self.select_some_part() is None:
            return "material: nothing selected"
        combo = self.window.properties_dock.material_combo
        index = int(self.rng.integers(combo.count()))
        combo.setCurrentIndex(index)
        combo.activated.emit(index)
        return f"material {combo.itemText(index)}"

    def parameter(self) -> str:
        materials = list(self.editor.doc.materials)
        if not materials:
            return "parameter: no material in the model"
        self.window.show_material_library()
        library = self.window.material_window
        library._thumb_timer.setInterval(10**6)  # thumbnails are not what is tested here
        doc_rows = [r for r in range(library.list.count()) if library.list.item(r).data(Qt.ItemDataRole.UserRole)[0] == "doc"]
        if not doc_rows:
            return "parameter: no model material listed"
        library.list.setCurrentRow(int(self.rng.choice(doc_rows)))
        material = self.editor.doc.materials[library.current[1]]
        spec = library.effects.get(material.effect)
        numbers = [p for p in (spec.parameters if spec else []) if p.type == "float" and p.min is not None and p.max is not None]
        if not numbers:
            return f"parameter: {material.effect} has no number"
        param = numbers[int(self.rng.integers(len(numbers)))]
        value = float(self.rng.uniform(param.min, param.max))
        library._begin_gesture()
        library.set_param(param.name, value)
        return f"parameter {material.id}.{param.name} = {value:.3f}"

    def fill(self) -> str:
        if self.select_some_part() is None:
            return "fill: nothing selected"
        rgba = tuple(float(v) for v in self.rng.uniform(0, 1, 3)) + (1.0,)
        self.window.properties_dock.fill_button.colorChanged.emit(rgba)
        return "fill colour"

    def add_preset(self) -> str:
        actions = self.window.key_views_dock.preset_menu.actions()
        action = actions[int(self.rng.integers(len(actions)))]
        action.trigger()
        return f"preset {action.text().split('   ')[0]}"

    def visit_key_view(self) -> str:
        views = self.editor.doc.key_views
        row = int(self.rng.integers(len(views)))
        self.window.key_views_dock.jump_to(row)
        return f"turn to {views[row].id}"

    def add_here(self) -> str:
        self.orbit()
        self.window.key_views_dock.add_here()
        return "add key view here"

    def delete_key_view(self) -> str:
        dock = self.window.key_views_dock
        views = self.editor.doc.key_views
        row = int(self.rng.integers(len(views)))
        dock.list.setCurrentIndex(dock.model.index(row))
        dock.delete_selected()
        return f"delete key view {views[row].id if row < len(views) else row}"

    def orbit(self) -> str:
        start, end = (pixel(self.viewport, *self.point()) for _ in range(2))
        drag(self.qtbot, self.viewport, start, end, steps=3, button=MIDDLE)
        return f"orbit to {self.editor.pitch:.0f}, {self.editor.yaw:.0f}"

    def add_light(self) -> str:
        self.window.lights_dock.add_light()
        return "add light"

    def drag_light(self) -> str:
        sphere = self.window.lights_dock.sphere
        rect = sphere.rect()
        start = rect.center()
        end = QPoint(int(self.rng.integers(rect.left() + 5, rect.right() - 5)),
                     int(self.rng.integers(rect.top() + 5, rect.bottom() - 5)))
        drag(self.qtbot, sphere, start, end, steps=3)
        return "drag light"

    def remove_light(self) -> str:
        self.window.lights_dock.remove_light()
        return "remove light"

    def rename(self) -> str:
        if self.select_some_part() is None:
            return "rename: nothing selected"
        field = self.window.properties_dock.name_edit
        field.selectAll()
        self.qtbot.keyClicks(field, f"part {int(self.rng.integers(1000))}")
        self.qtbot.keyClick(field, Qt.Key.Key_Return)
        return "rename"

    def depth(self) -> str:
        if self.select_some_part() is None:
            return "depth: nothing selected"
        dock = self.window.properties_dock
        dock.depth_field.setValue(float(self.rng.uniform(-50, 50)))
        dock._set_depth()
        return "depth here"

    def delete(self) -> str:
        part_id = self.select_some_part()
        self.window.delete_action.trigger()
        return f"delete {part_id}"

    def constraint(self) -> str:
        outline = self.shown_part()
        if outline is None:
            return "constraint: nothing shown"
        self.editor.select([outline.part_id])
        click_tool(self.qtbot, self.window, "constraint")
        x, y = self.inside(outline)
        drag(self.qtbot, self.viewport, pixel(self.viewport, x, y), pixel(self.viewport, *self.nudge(x, y, 20.0)), steps=4)
        return f"constraint in {outline.part_id}"

    def clip(self) -> str:
        """Properties ▸ Clip to: a random entry that is enabled (a cycle is greyed out), and a mode."""
        if self.select_some_part() is None:
            return "clip: nothing selected"
        dock = self.window.properties_dock
        combo = dock.clip_combo
        enabled = [i for i in range(combo.count()) if combo.model().item(i).isEnabled()]
        index = int(self.rng.choice(enabled))
        combo.setCurrentIndex(index)
        combo.activated.emit(index)
        mode = int(self.rng.integers(dock.clip_mode.count()))
        if dock.clip_mode.isEnabled():
            dock.clip_mode.setCurrentIndex(mode)
            dock.clip_mode.activated.emit(mode)
        return f"clip to {combo.itemText(index)}"

    def undo(self) -> str:
        self.window.undo_action.trigger()
        return "undo"

    def redo(self) -> str:
        self.window.redo_action.trigger()
        return "redo"

    def save_and_reopen(self) -> str:
        self.saves += 1
        path = self.folder / f"saved-{self.saves}.s25d"
        assert self.window.files.save_to(path), f"saving {path} failed"
        assert self.window.files.open(path, ask=False), f"reopening {path} failed"
        return "save and reopen"
