"""Eigenvalues vs radius from a CSV written by `spanmorph robustness` (any of its options,
e.g. `--no-outer-loop`, `--heave-pi`), drawn with the scenario runner's eigenvalue figure
(all modes, low-frequency zoom, one colour per radius). For the shipped controller the runner
makes these figures itself: `python -m spanmorph_runner eigen`.

    .venv/bin/python python/plots/eigenvalues.py results/robustness_eigenvalues.csv \
        --png results/robustness_eigenvalues.png [--system closed|open_reduced|open_full]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from spanmorph_runner import eigen  # noqa: E402

TITLES = {
    "closed": "Closed-loop eigenvalues vs R_span",
    "open_reduced": "Open-loop eigenvalues vs R_span, reduced (8-state) vehicle model",
    "open_full": "Open-loop eigenvalues vs R_span, full vehicle model",
}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("csv", type=Path)
    p.add_argument("--png", type=Path, required=True)
    p.add_argument("--system", choices=list(TITLES), default="closed")
    a = p.parse_args(argv)
    data = eigen.read_robustness_csv(a.csv)
    if a.system not in data:
        print(f"{a.csv}: no rows of system {a.system!r}", file=sys.stderr)
        return 1
    eigen.plot(data[a.system], TITLES[a.system], a.png)
    print(f"wrote {a.png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
