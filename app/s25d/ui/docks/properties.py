"""The properties dock: name, fill colour, material, fill rule, normal field, stroke, depth and clip of the selection.

Each change is one undo step applied to every selected part; the fill colour is set in
every key view of a part, so it stays one colour as the model turns.
"""
from __future__ import annotations

from PyQt6.QtWidgets import QComboBox, QDoubleSpinBox, QFormLayout, QLabel, QLineEdit, QWidget

from s25d.commands.clips import ClipRefused, set_clip
from s25d.commands.operations import Command, Compound, PutEntry, SetValue
from s25d.model.clips import clip_refusal
from s25d.model.document import NORMAL_FIELDS, Clip, ClipMode
from s25d.ui.editor_state import Editor
from s25d.ui.widgets import ColorButton

SOLID = "(solid fill)"
NOT_CLIPPED = "(not clipped)"
DEPTH_AUTO = -10_000.0  # the spin box's lowest value reads "auto": depth from the other views


class PropertiesDock(QWidget):
    def __init__(self, editor: Editor) -> None:
        super().__init__()
        self.editor = editor
        self.summary = QLabel("Nothing selected")
        self.name_edit = QLineEdit()
        self.name_edit.setToolTip("The part's name (Enter to apply)")
        self.name_edit.editingFinished.connect(self._rename)
        self.fill_button = ColorButton()
        self.fill_button.setToolTip("Fill colour of the selected parts (every key view)")
        self.fill_button.colorChanged.connect(self._set_fill)
        self.material_combo = QComboBox()
        self.material_combo.setToolTip("The material that shades the selected parts")
        self.material_combo.activated.connect(self._set_material)
        self.rule_combo = QComboBox()
        self.rule_combo.addItems(["nonzero", "evenodd"])
        self.rule_combo.setToolTip("How overlapping subpaths fill: non-zero winding or even-odd (holes)")
        self.rule_combo.activated.connect(self._set_rule)
        self.field_combo = QComboBox()
        self.field_combo.addItems(list(NORMAL_FIELDS))
        self.field_combo.setToolTip(
            "How the shading normals fill the part: paper (the paper's field, rounder on compact shapes) or "
            "shape-aware (follows the part's medial axis: bent arms, tails and C shapes stay tubes)"
        )
        self.field_combo.activated.connect(self._set_normal_field)
        self.stroke_width = QDoubleSpinBox()
        self.stroke_width.setRange(0.1, 200.0)
        self.stroke_width.setToolTip("Line width of an open curve, in model units")
        self.stroke_width.editingFinished.connect(self._set_stroke_width)
        self.depth_field = QDoubleSpinBox()
        self.depth_field.setRange(DEPTH_AUTO, 10_000.0)
        self.depth_field.setSpecialValueText("auto")
        self.depth_field.setToolTip(
            "Depth of the part in this key view (larger is nearer); auto takes it from the views that "
            "see the model from the side"
        )
        self.depth_field.editingFinished.connect(self._set_depth)
        self.clip_combo = QComboBox()
        self.clip_combo.setToolTip("Show the selected parts only inside (or outside) another part's outline, in every view")
        self.clip_combo.activated.connect(self._set_clip)
        self.clip_mode = QComboBox()
        self.clip_mode.addItems(["inside", "outside"])
        self.clip_mode.setToolTip("inside: only where the clip part is (eyes in a head); outside: only where it is not (a hole)")
        self.clip_mode.activated.connect(self._set_clip)
        layout = QFormLayout(self)
        layout.addRow(self.summary)
        layout.addRow("Name", self.name_edit)
        layout.addRow("Fill", self.fill_button)
        layout.addRow("Material", self.material_combo)
        layout.addRow("Fill rule", self.rule_combo)
        layout.addRow("Normals", self.field_combo)
        layout.addRow("Stroke width", self.stroke_width)
        layout.addRow("Depth here", self.depth_field)
        layout.addRow("Clip to", self.clip_combo)
        layout.addRow("Clip mode", self.clip_mode)
        editor.selectionChanged.connect(self.refresh)
        editor.changed.connect(self.refresh)
        editor.orientationChanged.connect(self.refresh)
        self.refresh()

    def _parts(self) -> list:
        return [self.editor.doc.part(pid) for pid in self.editor.selection]

    def refresh(self) -> None:
        parts = self._parts()
        for widget in (self.name_edit, self.fill_button, self.material_combo, self.rule_combo, self.field_combo,
                       self.stroke_width, self.depth_field, self.clip_combo):
            widget.setEnabled(bool(parts))
        self._fill_clip_list(parts)
        self.material_combo.clear()
        self.material_combo.addItem(SOLID, None)
        for material in self.editor.doc.materials.values():
            self.material_combo.addItem(material.name or material.id, material.id)
        if not parts:
            self.summary.setText("Nothing selected")
            self.name_edit.clear()
            return
        first = parts[0]
        self.summary.setText(f"{len(parts)} parts selected" if len(parts) > 1 else f"{first.id} ({first.kind})")
        self.name_edit.setText(first.name)
        views = list(first.views.values())
        if views:
            self.fill_button.set_color(views[0].fill)
        self.material_combo.setCurrentIndex(max(0, self.material_combo.findData(first.material)))
        self.rule_combo.setCurrentText(first.fill_rule)
        self.field_combo.setCurrentText(first.normal_field)
        self.stroke_width.setEnabled(first.stroke is not None)
        if first.stroke is not None:
            self.stroke_width.setValue(first.stroke.width)
        here = self.editor.key_view_here()
        part_view = first.views.get(here.id) if here is not None else None
        self.depth_field.setEnabled(here is not None)  # on a guess, setting a depth draws the part here
        depth = part_view.depth if part_view is not None else None
        self.depth_field.setValue(DEPTH_AUTO if depth is None else depth)

    def _fill_clip_list(self, parts: list) -> None:
        """The clip part list: every part but the selected ones, those the selection may not be
        clipped to (a cycle) shown disabled with why; the first selected part's clip chosen."""
        self.clip_combo.clear()
        self.clip_combo.addItem(NOT_CLIPPED, None)
        selected = {part.id for part in parts}
        doc = self.editor.doc
        for candidate in reversed(doc.parts):  # front-most first, as the Parts dock lists them
            if candidate.id in selected:
                continue
            self.clip_combo.addItem(candidate.name or candidate.id, candidate.id)
            problems = [clip_refusal(doc, part.id, Clip(candidate.id)) for part in parts]
            problem = next((p for p in problems if p is not None), None)
            if problem is not None:
                item = self.clip_combo.model().item(self.clip_combo.count() - 1)
                item.setEnabled(False)
                item.setToolTip(problem)
        clip = parts[0].clip if parts else None
        self.clip_combo.setCurrentIndex(max(0, self.clip_combo.findData(clip.part if clip is not None else None)))
        self.clip_mode.setCurrentText(clip.mode if clip is not None else "inside")
        self.clip_mode.setEnabled(clip is not None)

    def _push_all(self, commands: list[Command], label: str) -> None:
        if commands:
            self.editor.push(commands[0] if len(commands) == 1 else Compound(commands, label=label))

    def _rename(self) -> None:
        name = self.name_edit.text().strip()
        parts = self._parts()
        if len(parts) == 1 and name and name != parts[0].name:
            self.editor.push(SetValue(("parts", parts[0].id, "name"), name, "Rename part"))

    def _set_fill(self, rgba: tuple) -> None:
        commands: list[Command] = [
            SetValue(("parts", part.id, "views", view_id, "fill"), tuple(rgba), "Fill colour")
            for part in self._parts()
            for view_id in part.views
        ]
        self._push_all(commands, "Fill colour")

    def _set_material(self, index: int) -> None:
        material_id = self.material_combo.itemData(index)
        commands: list[Command] = [
            SetValue(("parts", part.id, "material"), material_id, "Assign material")
            for part in self._parts()
            if part.material != material_id
        ]
        self._push_all(commands, "Assign material")

    def _set_rule(self, index: int) -> None:
        rule = self.rule_combo.itemText(index)
        commands: list[Command] = [
            SetValue(("parts", p.id, "fill_rule"), rule, "Fill rule") for p in self._parts() if p.fill_rule != rule
        ]
        self._push_all(commands, "Fill rule")

    def _set_normal_field(self, index: int) -> None:
        field = self.field_combo.itemText(index)
        commands: list[Command] = [
            SetValue(("parts", p.id, "normal_field"), field, "Normal field") for p in self._parts() if p.normal_field != field
        ]
        self._push_all(commands, "Normal field")

    def _set_stroke_width(self) -> None:
        width = self.stroke_width.value()
        commands: list[Command] = [
            SetValue(("parts", p.id, "stroke", "width"), width, "Stroke width")
            for p in self._parts()
            if p.stroke is not None and p.stroke.width != width
        ]
        self._push_all(commands, "Stroke width")

    def _set_depth(self) -> None:
        here = self.editor.key_view_here()
        if here is None:
            return
        value = None if self.depth_field.value() <= DEPTH_AUTO else self.depth_field.value()
        parts = self._parts()
        guesses = [p.id for p in parts if here.id not in p.views] if value is not None else []
        commands: list[Command] = self.editor.adopt_commands(guesses)
        drawn = {p.id for p in parts if here.id in p.views} | {c.path[1] for c in commands if isinstance(c, PutEntry)}
        commands += [
            SetValue(("parts", p.id, "views", here.id, "depth"), value, "Depth")
            for p in parts
            if p.id in drawn and (here.id not in p.views or p.views[here.id].depth != value)
        ]
        self._push_all(commands, "Depth")

    def _set_clip(self, _index: int = 0) -> None:
        """Clip the selection to the chosen part and mode (or unclip it): one undo step."""
        target = self.clip_combo.currentData()
        mode: ClipMode = "outside" if self.clip_mode.currentText() == "outside" else "inside"
        clip = None if target is None else Clip(target, mode)
        parts = self._parts()
        if not parts:
            return
        try:
            command = set_clip(self.editor.doc, [part.id for part in parts], clip,
                               "Clip" if clip is not None else "Unclip")
        except ClipRefused as refused:
            self.summary.setText(str(refused))
            return
        if command.commands:
            self.editor.push(command)
