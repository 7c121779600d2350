"""Installing: two installs of one checkout at the same time both succeed and leave the source
tree as it was (each builds in a scratch folder of its own, see setup.py)."""
from __future__ import annotations

import subprocess
import sys
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def tree(root: Path) -> set[str]:
    """Files and folders of the checkout, without caches and virtual environments."""
    skip = {".git", ".venv", "__pycache__", ".pytest_cache", ".hypothesis", "test-artifacts"}
    return {str(p.relative_to(root)) for p in root.rglob("*") if not skip & set(p.relative_to(root).parts)}


def test_two_installs_at_once_both_succeed_and_write_nothing_into_the_checkout(tmp_path):
    before = tree(ROOT)
    runs = []
    for name in ("one", "two"):
        target = tmp_path / name
        venv.create(target, with_pip=False)
        python = target / "bin" / "python"
        runs.append((python, subprocess.Popen(
            [sys.executable, "-m", "pip", "--python", str(python), "install", "-q", "--no-deps", str(ROOT)],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)))
    for python, run in runs:
        output, _ = run.communicate(timeout=600)
        assert run.returncode == 0, output
        found = subprocess.run([str(python), "-c", "import s25d.resources as r; print(r.sample('bunny.s25d').is_file())"],
                               capture_output=True, text=True, timeout=60)
        assert found.stdout.strip() == "True", found.stderr
    assert tree(ROOT) - before == set()
