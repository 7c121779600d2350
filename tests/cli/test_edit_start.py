"""``s25d edit`` where no window can open: one line saying why and what works, exit 1 (not
Qt's abort with five lines)."""
from __future__ import annotations

import os
import subprocess
import sys

from s25d.cli.edit import HEADLESS, display_problem


def test_without_a_display_edit_says_so_in_one_line():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    done = subprocess.run([sys.executable, "-m", "s25d.cli.main", "edit"], env=env, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 1
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "needs a display" in lines[0] and HEADLESS in lines[0], done.stderr


def test_display_problems_are_found_before_qt_starts():
    assert "needs a display" in display_problem({}, "linux", lambda name: "found")
    missing = display_problem({"DISPLAY": ":0"}, "linux", lambda name: None)
    assert "apt-get install libxcb-cursor0" in missing
    assert display_problem({"DISPLAY": ":0"}, "linux", lambda name: "libxcb-cursor.so.0") is None
    assert display_problem({"WAYLAND_DISPLAY": "wayland-0"}, "linux", lambda name: None) is None
    assert display_problem({"QT_QPA_PLATFORM": "offscreen"}, "linux", lambda name: None) is None
    assert display_problem({}, "darwin", lambda name: None) is None
