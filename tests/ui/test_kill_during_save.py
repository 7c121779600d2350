"""SIGKILL at random moments of saves and autosaves (issue 23): the document is always a whole
version, old or new; the next start offers the autosaved work and leaves no temporary file."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from s25d.io.archive import load_document

pytestmark = pytest.mark.ui

ROOT = Path(__file__).resolve().parents[2]
CHILD = Path(__file__).with_name("save_under_kill.py")
KILLS = 4
SEED = 23


def child(mode: str, folder: Path) -> list[str]:
    return [sys.executable, str(CHILD), mode, str(folder / "model.s25d"), str(folder / "recovery"), str(folder / "settings.ini")]


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in [*folder.glob(".*.tmp"), *(folder / "recovery").glob(".*.tmp")])


@pytest.mark.timeout(900)
def test_a_kill_during_a_save_or_an_autosave_never_loses_a_whole_version(tmp_path):
    rng = np.random.default_rng(SEED)
    killed_with_temporaries = 0
    for trial in range(KILLS):
        folder = tmp_path / f"trial-{trial}"
        folder.mkdir()
        shutil.copy(ROOT / "samples" / "bunny.s25d", folder / "model.s25d")
        original = load_document(folder / "model.s25d").name
        saving = subprocess.Popen(child("save", folder), stdout=subprocess.PIPE, text=True)
        assert saving.stdout.readline().strip() == "ready"
        time.sleep(float(rng.uniform(0.2, 2.5)))
        saving.kill()
        out = saving.stdout.read()  # the pipe's buffer included (communicate would read past it)
        saving.wait(timeout=60)
        versions = {line.strip() for line in out.splitlines() if line.startswith("version ")}
        assert versions, "the child made no edit before it was killed"
        killed_with_temporaries += bool(leftovers(folder))
        assert load_document(folder / "model.s25d").name in versions | {original}  # whole, old or new
        recovery = folder / "recovery" / "autosave.s25d"
        autosaved = load_document(recovery).name if recovery.exists() else None
        assert autosaved is None or autosaved in versions

        restart = subprocess.run(child("restart", folder), capture_output=True, text=True, timeout=300)
        assert restart.returncode == 0, restart.stderr
        found = json.loads(restart.stdout.strip().splitlines()[-1])
        if autosaved is not None:
            assert found == {"asked": True, "name": autosaved, "modified": True}
        else:
            assert not found["asked"]
        assert leftovers(folder) == [], f"trial {trial}: temporary files left after the restart"
    print(f"{KILLS} kills, {killed_with_temporaries} of them left temporary files that the restart removed")
