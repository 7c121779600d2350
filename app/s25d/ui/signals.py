"""``signal``: ``pyqtSignal`` as the UI declares its signals, typed.

PyQt6's stub declares ``pyqtSignal(*types, name=..., revision=..., arguments)`` with no default
for ``arguments``, so a type checker rejects every plain ``pyqtSignal(str)``; the one call here
carries the exception instead of each signal of the UI.
"""
from __future__ import annotations

from PyQt6.QtCore import pyqtSignal


def signal(*types: type) -> pyqtSignal:
    """A class-level signal carrying ``types``: ``changed = signal(str)``."""
    return pyqtSignal(*types)  # type: ignore[call-arg]  # the stub's `arguments` lacks its default
