"""Running ``s25d`` in-process for CLI tests: exit code, stdout and stderr of one command."""
from __future__ import annotations

import pytest

from s25d.cli.main import main


def run_cli(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """``s25d ARGV`` as the console script runs it; an argparse refusal gives its exit code too."""
    try:
        code = main(argv)
    except SystemExit as exit_info:
        code = int(exit_info.code or 0)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def one_line_error(argv: list[str], capsys) -> str:
    """The single stderr line of a command that must fail with exit code 1 and write nothing else."""
    code, out, err = run_cli(argv, capsys)
    assert code == 1, (argv, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, lines
    assert "Traceback" not in err and "Warning" not in err, err
    return lines[0]
