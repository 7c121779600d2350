"""The ``s25d`` console script: argparse with one subcommand per module in s25d.cli.

Each module of this package that defines ``register(subparsers)`` adds its subcommand
(and sets ``func`` on its parser); ``main`` discovers them, so adding a command is adding
a module. Every S25DError, and every wrong argument, becomes one line on stderr and exit
code 1, never a traceback; an unexpected exception (a bug) is one line too, naming its type,
with the traceback shown only when S25D_TRACEBACK=1.
"""
from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import re
import sys

import s25d
from s25d.errors import S25DError


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line (``s25d render: argument --size: ...``), exit 1."""

    def error(self, message: str) -> None:  # type: ignore[override]
        first = message.splitlines()[0] if message else "invalid arguments"
        self.exit(1, f"{self.prog}: {first} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="s25d",
        description="s25d: draw a few 2D views, get a 2.5D model that turns in 3D, lit and shaded live.",
    )
    parser.add_argument("--version", action="version", version=f"s25d {s25d.__version__}")
    parser.add_argument("--no-plugins", action="store_true", help="do not load third-party effect plugins")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    import s25d.cli as cli_package

    for info in sorted(pkgutil.iter_modules(cli_package.__path__), key=lambda m: m.name):
        if info.name == "main" or info.name.startswith("_"):
            continue
        module = importlib.import_module(f"s25d.cli.{info.name}")
        register = getattr(module, "register", None)
        if register is not None:
            register(subparsers)
    return parser


_NEGATIVE_VALUE = re.compile(r"^-[\d.]")


def join_negative_values(argv: list[str]) -> list[str]:
    """``--view -90,0=bottom.svg`` -> ``--view=-90,0=bottom.svg``.

    argparse takes a value that starts with "-" for an option unless it is a plain number;
    no s25d option looks like "-9", so a long option followed by such a token takes it.
    """
    out: list[str] = []
    for token in argv:
        previous = out[-1] if out else ""
        if _NEGATIVE_VALUE.match(token) and previous.startswith("--") and "=" not in previous:
            out[-1] = f"{previous}={token}"
        else:
            out.append(token)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    argv = join_negative_values(list(sys.argv[1:] if argv is None else argv))
    args = parser.parse_args(argv)
    if args.no_plugins:
        os.environ["S25D_DISABLE_PLUGINS"] = "1"
    if args.command is None:
        args = parser.parse_args([*argv, "edit"])
    try:
        return int(args.func(args) or 0)
    except S25DError as error:
        print(f"s25d: {str(error).splitlines()[0]}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("s25d: interrupted", file=sys.stderr)
        return 130
    except Exception as error:  # a bug: one line for the user, the traceback on request
        if os.environ.get("S25D_TRACEBACK"):
            raise
        detail = str(error).splitlines()[0] if str(error) else ""
        print(f"s25d: internal error ({type(error).__name__}: {detail}); "
              "set S25D_TRACEBACK=1 to see the traceback", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
