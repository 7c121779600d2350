"""Format versions of document.json and the one place where old files are brought up to date.

``format_version`` is "MAJOR.MINOR". A reader accepts its own major version: an older
minor is migrated step by step (one function per step in ``STEPS``), a newer minor is
read as it is (minor versions only add optional fields, which this reader keeps in
``extras``). Another major version is refused with a message that says which.

Adding format 1.N: set ``CURRENT = (1, N)`` and register ``STEPS[(1, N - 1)] = ((1, N), fn)``
where ``fn`` turns a 1.(N-1) dict into a 1.N dict; add a test for ``fn``. 1.1 added the
optional ``clip`` of a part (docs/FORMAT.md), whose absence means what 1.0 meant, so its
step changes nothing but the version.
"""
from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

from s25d.errors import S25DFormatError

Version = tuple[int, int]
Migration = Callable[[dict[str, Any]], dict[str, Any]]

CURRENT: Version = (1, 1)


def _to_1_1(data: dict[str, Any]) -> dict[str, Any]:
    """1.0 -> 1.1: a part without ``clip`` is not clipped, as in 1.0; nothing to change."""
    return data


STEPS: dict[Version, tuple[Version, Migration]] = {(1, 0): ((1, 1), _to_1_1)}

_VERSION = re.compile(r"(0|[1-9][0-9]{0,5})\.(0|[1-9][0-9]{0,5})\Z")


def version_text(version: Version) -> str:
    return f"{version[0]}.{version[1]}"


def parse_version(value: Any, where: str) -> Version:
    """The (major, minor) of a ``format_version`` value."""
    if not isinstance(value, str) or not _VERSION.match(value):
        raise S25DFormatError(f'{where}: format_version: must be a string "MAJOR.MINOR", got {value!r:.40}')
    major, minor = value.split(".")
    return int(major), int(minor)


def migrate(data: dict[str, Any], where: str) -> dict[str, Any]:
    """``data`` in the current version (or a newer minor of it); refuses other majors."""
    if "format_version" not in data:
        raise S25DFormatError(f"{where}: format_version: missing")
    version = parse_version(data["format_version"], where)
    current = CURRENT
    if version[0] > current[0]:
        raise S25DFormatError(
            f"{where}: format_version: {version_text(version)} is a newer major version than this s25d reads "
            f"({version_text(current)}); update s25d to open it"
        )
    while version < current:
        step = STEPS.get(version)
        if step is None:
            raise S25DFormatError(
                f"{where}: format_version: {version_text(version)} is older than this s25d can migrate "
                f"(it reads {current[0]}.x)"
            )
        target, function = step
        data = function(data)
        data["format_version"] = version_text(target)
        version = target
    if version[0] != current[0]:
        raise S25DFormatError(f"{where}: format_version: {version_text(version)} is not supported")
    return data
