"""Commands that change clips between parts (``Part.clip``), refused before anything changes
when they would leave a clip that names no part or clips that form a cycle (model/clips.py):
the editor must never make a document that the reader refuses."""
from __future__ import annotations

from collections.abc import Sequence

from s25d.commands.operations import Command, Compound, RemoveItem, SetValue
from s25d.errors import S25DError
from s25d.model.clips import clip_refusal, clip_targets, cycle_through, parts_clipped_to
from s25d.model.document import Clip, Document


class ClipRefused(S25DError):
    """A clip that would name a missing part, the part itself, or close a cycle."""


def set_clip(doc: Document, part_ids: Sequence[str], clip: Clip | None, label: str = "Clip to") -> Compound:
    """One undo step that gives every part of ``part_ids`` the clip ``clip`` (None: unclipped);
    ClipRefused, saying why, when any of them may not have it."""
    commands: list[Command] = []
    for part_id in part_ids:
        problem = clip_refusal(doc, part_id, clip)
        if problem is not None:
            raise ClipRefused(f"{part_id}: {problem}")
        if doc.part(part_id).clip != clip:
            commands.append(SetValue(("parts", part_id, "clip"), clip, label))
    return Compound(commands, label=label)


def delete_parts(doc: Document, part_ids: Sequence[str], label: str = "Delete") -> Command:
    """Delete parts as one undo step; the parts clipped to them lose their clip in the same step
    (the clip would name a part that is gone), and undo gives it back."""
    gone = set(part_ids)
    unclip: list[Command] = [
        SetValue(("parts", part_id, "clip"), None, label) for part_id in parts_clipped_to(doc, gone) if part_id not in gone
    ]
    return Compound(unclip + [RemoveItem(("parts",), part_id, label) for part_id in part_ids], label=label)


def retarget_clips(doc: Document, old_id: str, new_id: str, label: str) -> list[Command]:
    """Commands that point the clips naming part ``old_id`` (about to go: merged into ``new_id``)
    at ``new_id``; a clip that would then name its own part, or close a cycle, is removed."""
    targets = clip_targets(doc.parts)
    commands: list[Command] = []
    for part_id in parts_clipped_to(doc, [old_id]):
        clip = doc.part(part_id).clip
        assert clip is not None
        moved = None if part_id == new_id else Clip(new_id, clip.mode, dict(clip.extras))
        if moved is not None:
            targets[part_id] = new_id
            if cycle_through(targets, part_id) is not None:
                moved = None
        if moved is None:
            targets.pop(part_id, None)
        commands.append(SetValue(("parts", part_id, "clip"), moved, label))
    return commands
