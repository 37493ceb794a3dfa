"""Campaign throughput: the same 8 flights of 30 s (40 kt, 16,000 lb and up in steps of 250 lb,
the rotor retracting 26.8 -> 25.8 ft from 1 s to 5 s) as a campaign on a LocalCluster of 1 and of
2 workers, and each flown by a direct `run` (one interpreter per flight, no figures), one after
the other.

Prints, per case: the command's wall time, the flying time (first task submitted to last row, as
the campaign reports it), flights per minute over that time, the worker time beyond the tasks'
own wall per flight (flying time x workers - the tasks' walls: the cluster's messages, the gaps
between flights, the first task's imports; with several workers also their idle end), the mean
task wall in
the worker against the mean `run` flight wall (`wall_s.run` of its summary: plan, initialisation,
steps), with the load average beside. Not a test: the machine is shared, so run it when it is
quiet, and read the load beside the numbers.

    PYTHONPATH=python .venv/bin/python python/bench/campaign_scaling.py [--flights 8] [--stop 30]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import polars as pl

ROOT = Path(__file__).resolve().parents[2]
ENV = dict(os.environ, PYTHONPATH=str(ROOT / "python"), MPLBACKEND="Agg")
BASE = """\
duration_s = {stop}
[flight]
airspeed_kt = 40.0
[morph]
to_ft = 25.8
start_s = 1.0
duration_s = 4.0
"""


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def runner(*args: str) -> tuple[float, subprocess.CompletedProcess]:
    t0 = time.perf_counter()
    cmd = [sys.executable, "-m", "spanmorph_runner", *args]
    p = subprocess.run(cmd, capture_output=True, text=True, env=ENV, cwd=ROOT)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}: {p.stderr.strip().splitlines()[-1:]}")
    return time.perf_counter() - t0, p


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--flights", type=int, default=8)
    ap.add_argument("--stop", type=float, default=30.0)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--no-direct", action="store_true", help="the campaigns only")
    a = ap.parse_args()
    weights = [16000.0 + 250.0 * i for i in range(a.flights)]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        (work / "base.toml").write_text(BASE.format(stop=a.stop))
        (work / "camp.toml").write_text(
            f'[campaign]\nname = "scaling"\nbase = "base.toml"\n[sweep]\n'
            f'"flight.gross_weight_lb" = {json.dumps(weights)}\n'
        )
        for workers in a.workers:
            before = load()
            out = work / f"out{workers}"
            wall, p = runner(
                "campaign", str(work / "camp.toml"), "--workers", str(workers),
                "--out", str(out), "--dashboard", ":0", "--no-figures",
            )  # fmt: skip
            flying = float(re.search(r"flights in ([0-9.]+) s", p.stderr).group(1))
            rows = pl.read_parquet(out / "runs.parquet")
            assert (rows["status"] == "ok").all(), rows.select("status", "reason")
            print(
                f"campaign, {workers} worker(s): {wall:.1f} s command, {flying:.1f} s flying, "
                f"{60.0 * a.flights / flying:.2f} flights/min; "
                f"{(flying * workers - rows['wall_s'].sum()) / a.flights:.3f} s per flight "
                "beyond the tasks; "
                f"task wall in the worker "
                f"{rows['wall_s'].mean():.2f} s per flight (init {rows['init_wall_s'].mean():.2f}"
                f" s, steps {rows['stepping_wall_s'].mean():.2f} s); load {before} -> {load()}",
                flush=True,
            )
        if a.no_direct:
            return
        before = load()
        t0 = time.perf_counter()
        flights = []
        for w in weights:
            _, p = runner(
                "--out", str(work / "direct"), "run", "--scenario", str(work / "base.toml"),
                "--gross-weight-lb", repr(w), "--no-figures",
            )  # fmt: skip
            name = f"base+gross_weight_lb={w:g}"
            flights.append(json.loads((work / "direct" / name / "summary.json").read_text()))
        wall = time.perf_counter() - t0
        run_s = sum(s["wall_s"]["run"] for s in flights) / len(flights)
        print(
            f"direct run, one after the other: {wall:.1f} s for {a.flights} commands "
            f"({60.0 * a.flights / wall:.2f} flights/min); flight wall {run_s:.2f} s per flight "
            f"(init {sum(s['wall_s']['initialisation'] for s in flights) / len(flights):.2f} s, "
            f"steps {sum(s['wall_s']['stepping'] for s in flights) / len(flights):.2f} s); "
            f"load {before} -> {load()}"
        )


if __name__ == "__main__":
    main()
