"""runs.parquet: one row per flight, written whole to a temporary file and renamed over the old
one, so a reader (or a campaign stopped by Ctrl-C or a kill) only ever sees a complete table.
Rows are written as they arrive, at most once per `every_s` (a table of 10^5 rows rewritten per
row would cost more than the flights), and always when the campaign ends or is interrupted.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import polars as pl

from spanmorph_runner.campaign.task import METRICS

FILE = "runs.parquet"
SIGNALS_FOLDER = "signals"
# The columns every row has besides the varied inputs, with their types (a column that is null
# in every row so far still has its type).
SCHEMA = (
    {"run_id": pl.String, "index": pl.Int64, "status": pl.String, "reason": pl.String}
    | dict.fromkeys(METRICS, pl.Float64)
    | {
        "controller_health_ok": pl.Boolean,
        "init_wall_s": pl.Float64,
        "stepping_wall_s": pl.Float64,
        "wall_s": pl.Float64,
        "worker": pl.String,
    }
)
STATUSES = ("ok", "departed", "failed")


class RunsTable:
    def __init__(self, folder: Path, every_s: float = 1.0):
        self.path = Path(folder) / FILE
        self.every_s = every_s
        self.table = pl.read_parquet(self.path) if self.path.is_file() else None
        self.new: list[dict] = []
        self.written_at = 0.0

    def done_ids(self) -> set[str]:
        return set(self.table["run_id"]) if self.table is not None else set()

    def add(self, row: dict) -> None:
        self.new.append(row)
        if time.monotonic() - self.written_at >= self.every_s:
            self.write()

    def frame(self) -> pl.DataFrame:
        """Every row, old and new: run id and index first, then the varied inputs, then the
        outcome (SCHEMA's columns, typed even where every row so far is null)."""
        frames = [] if self.table is None else [self.table]
        if self.new:
            new = pl.DataFrame(self.new, infer_schema_length=None)
            frames.append(
                new.with_columns(pl.col(k).cast(v) for k, v in SCHEMA.items() if k in new.columns)
            )
        if not frames:
            return pl.DataFrame(schema=SCHEMA)
        df = pl.concat(frames, how="diagonal_relaxed")
        df = df.with_columns(
            pl.lit(None, v).alias(k) for k, v in SCHEMA.items() if k not in df.columns
        )
        inputs = [c for c in df.columns if c not in SCHEMA]
        return df.select(
            "run_id", "index", *inputs, *[k for k in SCHEMA if k not in ("run_id", "index")]
        )

    def write(self) -> None:
        """The whole table to `runs.parquet.<pid>.part`, then renamed over `runs.parquet`."""
        if not self.new:
            return
        self.table, self.new = self.frame(), []
        part = self.path.with_name(f"{FILE}.{os.getpid()}.part")
        self.table.write_parquet(part)
        part.replace(self.path)
        self.written_at = time.monotonic()


def write_signals(folder: Path, run_id: str, parquet: bytes | None) -> Path | None:
    """A flight's signals to `folder/signals/<run_id>.parquet` (written whole, then renamed into
    place); nothing without them."""
    if parquet is None:
        return None
    path = Path(folder) / SIGNALS_FOLDER / f"{run_id}.parquet"
    path.parent.mkdir(exist_ok=True)
    part = path.with_name(f"{path.name}.{os.getpid()}.part")
    part.write_bytes(parquet)
    part.replace(path)
    return path
