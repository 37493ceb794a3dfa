"""One flight of a campaign, in a dask worker: the row of runs.parquet.

The SSP reaches every worker, present or joining later, through a worker plugin (`SspOnWorkers`)
that writes it under the worker's temporary folder by its hash; the checked scenario travels with
the task. A task depends on no other (so the scheduler gives a flight to whichever worker is free)
and the worker reuses its unpacked FMUs from flight to flight. So a worker needs this package and
its dependencies, not the repository's files.

A flight runs through the runner's own stages (`flight_plan.from_file`, `cli.fly_plan`,
`summary.summarise`), so a campaign row holds the numbers `run` prints for the same flight. What
the flight comes to is its status: "ok", "departed" (a departure bound stopped it) or "failed"
(a component refused its initialisation or a step, the time limit passed), with the reason.
"""

from __future__ import annotations

import os
import tempfile
import threading
import time
from pathlib import Path

from distributed.diagnostics.plugin import WorkerPlugin

from spanmorph_runner import cosim, flight_plan, output, summary
from spanmorph_runner.scenario_file import ScenarioError
from spanmorph_runner.ssp import SspError, read_ssp

# Summary metrics of a row: column -> where summarise() has it.
METRICS = {
    "max_altitude_loss_ft": ("max_altitude_loss_ft",),
    "max_altitude_loss_time_s": ("max_altitude_loss_time_s",),
    "final_altitude_error_ft": ("final_altitude_error_ft",),
    "worst_ground_speed_longitudinal_kt": ("worst_ground_speed_error_kt", "longitudinal"),
    "worst_ground_speed_lateral_kt": ("worst_ground_speed_error_kt", "lateral"),
    "worst_vertical_speed_error_ft_per_min": ("worst_ground_speed_error_kt", "vertical_ft_per_min"),
    "worst_heading_error_deg": ("worst_heading_error_deg",),
    "worst_rotor_speed_pct": ("rpm_excursion", "max_abs_percent"),
    "flown_s": ("stop_s",),
}
# fmpy's logger proxy is one per process: two flights logging at once in one process could swap
# their messages, so a worker with several threads flies one flight at a time.
_ONE_AT_A_TIME = threading.Lock()
_SYSTEMS: dict[str, tuple] = {}


class FlightTimeout(Exception):
    def __init__(self, limit_s: float, flown_s: float):
        self.limit_s, self.flown_s = limit_s, flown_s
        super().__init__(f"timed out: {limit_s:g} s of wall time reached at t = {flown_s:.2f} s")


class _Deadline:
    """The runner's progress callback (1 % of the flight at a time) that stops a slow flight."""

    def __init__(self, limit_s: float, stop_s: float, t0: float):
        self.limit_s, self.stop_s, self.t0 = limit_s, stop_s, t0

    def __call__(self, fraction: float) -> None:
        if time.perf_counter() - self.t0 > self.limit_s:
            raise FlightTimeout(self.limit_s, fraction * self.stop_s)


def _ssp_path(ssp_sha256: str) -> Path:
    return Path(tempfile.gettempdir()) / "spanmorph-campaign" / ssp_sha256 / "system.ssp"


class SspOnWorkers(WorkerPlugin):
    """The campaign's SSP on every worker, written once per machine (renamed into place, so two
    workers of one machine never read half a file)."""

    def __init__(self, ssp_bytes: bytes, ssp_sha256: str):
        self.ssp_bytes, self.ssp_sha256 = ssp_bytes, ssp_sha256
        self.name = f"spanmorph-ssp-{ssp_sha256[:16]}"

    def setup(self, worker=None) -> None:
        path = _ssp_path(self.ssp_sha256)
        if not path.is_file():
            path.parent.mkdir(parents=True, exist_ok=True)
            part = path.with_name(f"system.ssp.{os.getpid()}.part")
            part.write_bytes(self.ssp_bytes)
            part.replace(path)


def _system(ssp_sha256: str):
    """The SSP (read once per worker process), its FMUs' variables and the flights' work folder."""
    if ssp_sha256 not in _SYSTEMS:
        ssp = _ssp_path(ssp_sha256)
        if not ssp.is_file():
            raise SspError(f"no SSP {ssp_sha256[:16]} on this worker (its plugin did not run)")
        work = ssp.parent / f"work-{os.getpid()}"
        system = read_ssp(ssp)
        _SYSTEMS[ssp_sha256] = (system, cosim.model_variables(system, work), work)
    return _SYSTEMS[ssp_sha256]


def one_line(e: BaseException) -> str:
    lines = [line.strip() for line in str(e).splitlines() if line.strip()]
    return "; ".join(lines) or type(e).__name__


def failed_row(run_id: str, reason: str, wall_s: float = 0.0, status: str = "failed") -> dict:
    """The row of a flight that gave no summary: its status and reason, no metrics."""
    return {"run_id": run_id, "status": status, "reason": reason, "wall_s": wall_s} | {
        k: None for k in METRICS
    }


def fly(
    ssp_sha256: str,
    run_id: str,
    scenario,
    stop_s: float,
    step_s: float,
    timeout_s: float,
    signals: bool = False,
) -> dict:
    """The row of one flight: run id, status, reason, the summary's metrics, wall time, and the
    worker that flew it; with `signals`, under SIGNALS the flight's signals as Parquet bytes (what
    was flown, to a departure too; none for a flight that gave no run)."""
    with _ONE_AT_A_TIME:
        row = _flight(ssp_sha256, run_id, scenario, stop_s, step_s, timeout_s, signals)
    return row | {"worker": _worker_address()}


# The row's key of the signals' Parquet bytes (taken out before the row is stored).
SIGNALS = "signals_parquet"


def signals_parquet(run: cosim.RunResult) -> bytes:
    """Every recorded signal of a flight as Parquet (zstd): the file `run` writes,
    signals.parquet (`time [s]`, `vehicle.altitude [m]`, ...), SI, every bit kept."""
    return output.signals_parquet(run)


def _worker_address() -> str | None:
    from distributed import get_worker

    try:
        return get_worker().address
    except ValueError:  # not in a worker (called directly)
        return None


def _flight(ssp_sha256, run_id, scenario, stop_s, step_s, timeout_s, signals) -> dict:
    from spanmorph_runner.cli import fly_plan

    t0 = time.perf_counter()
    try:
        system, variables, work = _system(ssp_sha256)
        plan = flight_plan.from_file(scenario, system, variables, run_id)
        run = fly_plan(plan, work, stop_s, step_s, _Deadline(timeout_s, stop_s, t0))
        s = summary.summarise(run, plan.scenario)
    except (FlightTimeout, cosim.RunError, ScenarioError, SspError, OSError, ValueError) as e:
        return failed_row(run_id, one_line(e), time.perf_counter() - t0)
    row = {"run_id": run_id, "status": "ok", "reason": None}
    if s["status"] == "failed":
        f = s["failure"]
        row["status"] = "departed" if f["cause"] == "departure" else "failed"
        row["reason"] = f["reason"]
    for column, path in METRICS.items():
        value = s
        for k in path:
            value = value[k]
        row[column] = value
    row["controller_health_ok"] = s.get("health", {}).get("ok")
    row["init_wall_s"], row["stepping_wall_s"] = run.init_wall_s, run.wall_s
    row["wall_s"] = time.perf_counter() - t0
    if signals:
        row[SIGNALS] = signals_parquet(run)
    return row
