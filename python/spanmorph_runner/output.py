"""Per-run files: the CSV of every signal (SI, units in the header) and the JSON summary."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np

from spanmorph_runner.cosim import RunResult


def _polars():
    """polars if this processor runs its wheels (they need x86-64-v3: AVX2, FMA, ...; polars warns
    at import when a feature is missing and would crash later), else None."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        try:
            import polars
        except (ImportError, RuntimeWarning):
            return None
    return polars


def write_csv(run: RunResult, path: Path) -> Path:
    header = ["time [s]"] + [f"{c.name} [{c.unit or '1'}]" for c in run.columns]
    data = np.column_stack([run.time_s, run.values])
    pl = _polars()
    if pl is not None:
        # The shortest decimal that reads back to the same double (every bit kept: the CSV is
        # the record of the run), in compiled code: 6x faster than numpy's savetxt.
        pl.DataFrame(data, schema=header, orient="row").write_csv(path)
    else:
        # %.17g keeps every bit too.
        np.savetxt(path, data, delimiter=",", header=",".join(header), comments="", fmt="%.17g")
    return path


def read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def write_json(summary: dict, path: Path) -> Path:
    path.write_text(json.dumps(summary, indent=2) + "\n")
    return path
