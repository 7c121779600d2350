"""Temporary files of saves whose process died are removed; those of live processes are kept."""
from __future__ import annotations

import os
import subprocess
import sys

from s25d.io.archive import remove_stale_temporaries, write_atomically


def dead_pid() -> int:
    done = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    return int(done.stdout)


def test_a_dead_saves_temporary_goes_and_a_live_ones_stays(tmp_path):
    target = tmp_path / "my model [v2].s25d"
    target.write_bytes(b"old")
    dead = tmp_path / f".{target.name}.{dead_pid()}.ab12.tmp"
    live = tmp_path / f".{target.name}.{os.getpid()}.cd34.tmp"
    other = tmp_path / ".another.s25d.1.ef56.tmp"
    for path in (dead, live, other):
        path.write_bytes(b"partial")
    assert remove_stale_temporaries(target) == [dead]
    assert not dead.exists() and live.exists() and other.exists() and target.read_bytes() == b"old"


def test_a_save_clears_what_a_killed_save_left(tmp_path):
    target = tmp_path / "model.s25d"
    left = tmp_path / f".model.s25d.{dead_pid()}.x1.tmp"
    left.write_bytes(b"partial")
    write_atomically(target, b"new")
    assert target.read_bytes() == b"new" and not left.exists()
    assert [p.name for p in tmp_path.iterdir()] == ["model.s25d"]
