"""Per-run files: every signal (SI, the unit in each column name) as Parquet, `signals.parquet`
(zstd, every bit kept, about a quarter of the CSV's size), and on request as CSV, `signals.csv`
(the shortest decimal that reads back to the same double); the JSON summary. Both signal files
have the same columns: `time [s]`, then `<component>.<variable> [<unit>]`."""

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


PARQUET = "signals.parquet"
CSV = "signals.csv"


def header_of(run: RunResult) -> list[str]:
    """The column names of the signal files."""
    return ["time [s]"] + [f"{c.name} [{c.unit or '1'}]" for c in run.columns]


def signals_parquet(run: RunResult) -> bytes:
    """Every recorded signal as Parquet bytes (zstd), every bit kept. Needs polars."""
    import io

    import polars as pl

    columns = [run.time_s, *run.values.T]
    buf = io.BytesIO()
    pl.DataFrame(dict(zip(header_of(run), columns, strict=True))).write_parquet(
        buf, compression="zstd"
    )
    return buf.getvalue()


def write_signals(run: RunResult, folder: Path, csv: bool = False) -> list[Path]:
    """`signals.parquet` in `folder`, and `signals.csv` too with `csv`; where polars cannot run
    (a processor without its instruction set) the CSV alone, written by numpy."""
    written = []
    if _polars() is not None:
        path = folder / PARQUET
        path.write_bytes(signals_parquet(run))
        written.append(path)
    if csv or not written:
        written.append(write_csv(run, folder / CSV))
    return written


def read_signals(path: Path) -> tuple[list[str], np.ndarray]:
    """The column names and values of a signal file, or of the one in a run's folder (Parquet
    where there is one, else CSV)."""
    path = Path(path)
    if path.is_dir():
        path = path / PARQUET if (path / PARQUET).is_file() else path / CSV
    if path.suffix == ".parquet":
        pl = _polars()
        if pl is None:
            raise RuntimeError(f"{path}: reading Parquet needs polars, which cannot run here")
        df = pl.read_parquet(path)
        return list(df.columns), df.to_numpy()
    return read_csv(path)


def write_csv(run: RunResult, path: Path) -> Path:
    header = header_of(run)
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
