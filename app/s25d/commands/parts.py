"""Operations on whole parts that the generic commands compose: merging one part into another.

Pure Python, no Qt: each returns one command (a ``Compound``) or raises ``MergeError`` with the
sentence to show, leaving the document unchanged.
"""
from __future__ import annotations

import copy

from s25d.commands.clips import retarget_clips
from s25d.commands.operations import Command, Compound, PutEntry, RemoveItem
from s25d.errors import S25DError
from s25d.model.document import Document, Part
from s25d.model.ids import unique_id


class MergeError(S25DError):
    """Two parts cannot be merged; the message says why in one sentence."""


def _name(part: Part) -> str:
    return f"'{part.name or part.id}'"


def merge_part_command(doc: Document, source_id: str, target_id: str) -> Command:
    """``source``'s drawings become ``target``'s drawings in their key views, and ``source`` goes.

    For a part drawn by mistake as a new part in another view (or imported with an id that did
    not match). The drawings take the target's colour and material, so the part stays one part;
    their shading constraints keep their strokes (renamed where an id is taken). Refused, with
    nothing changed, when both parts are drawn in one key view, or one is filled and the other
    an open curve.
    """
    if source_id == target_id:
        raise MergeError("a part cannot be merged into itself")
    source, target = doc.part(source_id), doc.part(target_id)
    if source.kind != target.kind:
        kinds = {"fill": "a filled shape", "stroke": "a curve"}
        raise MergeError(f"cannot merge {_name(source)} into {_name(target)}: "
                         f"{_name(source)} is {kinds[source.kind]}, {_name(target)} {kinds[target.kind]}")
    names = {view.id: view.name or view.id for view in doc.key_views}
    shared = [names.get(view_id, view_id) for view_id in source.views if view_id in target.views]
    if shared:
        raise MergeError(f"cannot merge {_name(source)} into {_name(target)}: both are drawn in "
                         f"{', '.join(shared)}; delete one of the two drawings there first")
    fill = next(iter(target.views.values())).fill if target.views else None
    taken = {c.id for view in target.views.values() for c in view.constraints}
    commands: list[Command] = []
    for view_id, part_view in source.views.items():
        moved = copy.deepcopy(part_view)
        moved.fill = fill if fill is not None else moved.fill
        moved.material = None
        for constraint in moved.constraints:
            if constraint.id in taken:
                constraint.id = unique_id(constraint.id, taken)
            taken.add(constraint.id)
        commands.append(PutEntry(("parts", target_id, "views"), view_id, moved, label="Merge parts"))
    commands += retarget_clips(doc, source_id, target_id, "Merge parts")  # what was clipped to source
    commands.append(RemoveItem(("parts",), source_id, label="Merge parts"))
    return Compound(commands, label=f"Merge {source.name or source.id} into {target.name or target.id}")
