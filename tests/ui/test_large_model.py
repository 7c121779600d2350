"""A 2,000-part model in the editor (issue 23): it opens, orbits and saves, and the window never
stops answering for more than MAX_STALL_S at a time (longer work shows a progress window).

The session (large_model_session.py) runs in a child pytest with S25D_GL_DEBUG=0, as users run
the editor: the suite's per-call GL error checking waits for the driver thread at every call,
and at 2,000 parts that alone would double the frame."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from large_model_session import STALLS_TAG

pytestmark = [pytest.mark.ui, pytest.mark.slow]

HERE = Path(__file__).resolve().parent
MAX_STALL_S = 1.0


@pytest.mark.timeout(900)
def test_a_2000_part_model_opens_orbits_and_saves_without_freezing(tmp_path):
    env = dict(os.environ, S25D_GL_DEBUG="0")
    child = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-s", "-p", "no:cacheprovider", "--basetemp", str(tmp_path / "session"),
         str(HERE / "large_model_session.py")],
        cwd=HERE.parents[1], env=env, capture_output=True, text=True, timeout=880,
    )
    print(child.stdout[-4000:], child.stderr[-2000:])
    assert child.returncode == 0, "the session failed (its output is above)"
    line = next(line for line in child.stdout.splitlines() if line.startswith(STALLS_TAG))
    stalls = json.loads(line[len(STALLS_TAG):])
    assert set(stalls) == {"open", "orbit", "save"}
    assert max(stalls.values()) <= MAX_STALL_S, stalls
