"""The rules of clips between parts (``Part.clip``): chains, depth, references and cycles.

A part clipped to another is seen only inside (or outside) that part's visible outline, which
may itself be clipped: clips form chains (pupil -> eye -> head) that must end, so a chain that
comes back to a part it passed (a cycle) is refused, by the reader as a format error and by
the editor's command before it changes anything.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping

from s25d.model.document import Clip, Document, Part


def clip_targets(parts: Iterable[Part]) -> dict[str, str]:
    """Part id -> the id of the part it is clipped to, for the clipped parts."""
    return {part.id: part.clip.part for part in parts if part.clip is not None}


def chain_from(targets: Mapping[str, str], part_id: str) -> list[str]:
    """The ids a clip chain passes from ``part_id`` (not included) to its end; a cycle stops
    where it would repeat, so the result is finite for any mapping."""
    chain: list[str] = []
    seen = {part_id}
    current = targets.get(part_id)
    while current is not None and current not in seen:
        chain.append(current)
        seen.add(current)
        current = targets.get(current)
    if current is not None:
        chain.append(current)  # the repeated id, so a caller can name the cycle
    return chain


def cycle_through(targets: Mapping[str, str], part_id: str) -> list[str] | None:
    """The cycle ``part_id`` starts, as ids from it back to it (``["a", "b", "a"]``), or None
    when its chain ends (it may still lead into a cycle of other parts)."""
    chain = chain_from(targets, part_id)
    if chain and chain[-1] == part_id:
        return [part_id, *chain]
    return None


def clip_depth(doc: Document, part_id: str) -> int:
    """How many clips a part's chain has (0: not clipped; 2: a pupil in an eye in a head)."""
    return clip_depths(doc.parts).get(part_id, 0)


def clip_depths(parts: Iterable[Part]) -> dict[str, int]:
    """Every clipped part's ``clip_depth``, in one pass over the parts (unclipped ones are left out)."""
    targets = clip_targets(parts)
    return {part_id: len(dict.fromkeys(chain_from(targets, part_id))) for part_id in targets}


def clip_refusal(doc: Document, part_id: str, clip: Clip | None) -> str | None:
    """Why ``part_id`` may not be given ``clip`` (a missing part, itself, a cycle), or None."""
    if clip is None:
        return None
    ids = {part.id for part in doc.parts}
    if clip.part not in ids:
        return f"there is no part {clip.part!r} to clip to"
    if clip.part == part_id:
        return "a part cannot be clipped to itself"
    targets = clip_targets(doc.parts)
    targets[part_id] = clip.part
    cycle = cycle_through(targets, part_id)
    if cycle is not None:
        return "the clips would form a cycle: " + " -> ".join(cycle)
    return None


def parts_clipped_to(doc: Document, part_ids: Iterable[str]) -> list[str]:
    """The parts (in document order) whose clip names one of ``part_ids``."""
    wanted = set(part_ids)
    return [part.id for part in doc.parts if part.clip is not None and part.clip.part in wanted]
