"""Write the parts-count benchmark's models as .s25d files, to open in the editor or to time
with another build's ``s25d bench MODEL``.

    .venv/bin/python tools/make_scaled_models.py OUTDIR [--parts 17,50,100,300,1000,2000] [--seed 0]

Writes OUTDIR/parts-N.s25d for each N: the models ``s25d bench --parts`` times
(s25d.bench.scaled: N ellipsoids in front, side and top views covering the area of 17).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from s25d.bench.scaled import SCALING_COUNTS, scaled_model
from s25d.io.archive import save_document


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", type=Path)
    parser.add_argument("--parts", default=",".join(map(str, SCALING_COUNTS)), help="comma-separated counts")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    args.outdir.mkdir(parents=True, exist_ok=True)
    for count in (int(item) for item in args.parts.split(",")):
        path = args.outdir / f"parts-{count}.s25d"
        save_document(scaled_model(count, args.seed), path)
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
