"""A worked example: fly a case of your own through the closed loop, read its CSV, plot it.

The case is none of the shipped scenarios: 70 kt at 3,000 ft and 17,500 lb, the rotor retracting
26.8 -> 24 ft over 40 s from t = 20 s in light Dryden turbulence, PII heave, the controller's
scheduled inversion holding ground speed, vertical speed and heading.

    bash scripts/setup.sh && cargo run --release --bin pack      # once: .venv and dist/
    PYTHONPATH=python .venv/bin/python examples/fly_custom_case.py
    PYTHONPATH=python .venv/bin/python examples/fly_custom_case.py --stop 5   # a quick look
    PYTHONPATH=python .venv/bin/python examples/fly_custom_case.py --scenario my-case.toml

Steps: (1) write the scenario TOML (or take yours: `--scenario FILE`; the keys are in
docs/scenarios.md), (2) fly it with the runner's Python API `spanmorph_runner.cli.run_one`, the
same call as `python -m spanmorph_runner run --scenario FILE --csv`, which writes
`<out>/<name>/signals.parquet` and, asked here, `signals.csv` (every signal, SI, units in the
header), `summary.json` and the runner's figures, (3) read `signals.csv` with numpy (or
`signals.parquet` with polars or pandas: the same columns), (4) plot altitude, rotor radius, attitudes
and rotor speed into `<out>/<name>/custom_case.png`.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from spanmorph_runner import cli, summary
from spanmorph_runner.units import DEG_PER_RAD, FT_PER_M, RPM_PER_RADPS

ROOT = Path(__file__).resolve().parents[1]

# (1) The case, in the scenario file's units (the runner converts them to the FMUs' SI).
CASE = """\
# 70 kt, 3,000 ft, 17,500 lb: the rotor retracting 26.8 -> 24 ft over 40 s in light turbulence.
duration_s = 120.0

[flight]
airspeed_kt = 70.0
altitude_ft = 3000.0
gross_weight_lb = 17500.0

[morph]
from_ft = 26.8
to_ft = 24.0
start_s = 20.0
duration_s = 40.0
shape = "smooth"

[controller]
heave = "pii"

[turbulence]
level = "light"
seed = 3
"""


def fly(ssp: Path, scenario: Path, out: Path, stop_s: float | None) -> Path:
    """(2) The flight, as `run --scenario FILE`; returns its results folder."""
    s = cli.run_one(
        ssp, str(scenario), out, stop_s=stop_s, make_figures=False, show_progress=True, csv=True
    )
    print("\n".join(summary.table_lines(s)))
    if s["status"] != "ok":
        print(f"{s['scenario']}: FAILED: {s['failure']['reason']}", file=sys.stderr)
    return out / s["scenario"]


def read_signals(path: Path) -> dict[str, np.ndarray]:
    """(3) signals.csv as columns by name: "vehicle.altitude [m]" -> "vehicle.altitude"."""
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {h.split(" [")[0]: data[:, i] for i, h in enumerate(header)}


def plot(sig: dict[str, np.ndarray], title: str, png: Path) -> Path:
    """(4) Altitude, rotor radius, attitudes and rotor speed against time."""
    t = sig["time"]
    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    ax[0].plot(t, sig["vehicle.altitude"] * FT_PER_M)
    ax[0].set_ylabel("altitude, ft")
    ax[1].plot(t, sig["actuator.rotor.radius"] * FT_PER_M, label="commanded (actuator)")
    ax[1].plot(t, sig["vehicle.rotor.radiusActual"] * FT_PER_M, "--", label="vehicle")
    ax[1].set_ylabel("rotor radius, ft")
    ax[1].legend(loc="best", fontsize="small")
    for angle, label in (("phi", "roll phi"), ("theta", "pitch theta")):
        ax[2].plot(t, sig[f"vehicle.euler.{angle}"] * DEG_PER_RAD, label=label)
    psi = sig["vehicle.euler.psi"] * DEG_PER_RAD
    ax[2].plot(t, psi - psi[0], label="heading change psi - psi(0)")
    ax[2].set_ylabel("attitude, deg")
    ax[2].legend(loc="best", fontsize="small")
    ax[3].plot(t, sig["vehicle.rotor.omega"] * RPM_PER_RADPS)
    ax[3].set_ylabel("rotor speed, rpm")
    ax[3].set_xlabel("time, s")
    for a in ax:
        a.grid(True, alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument(
        "--scenario", type=Path, help="your scenario TOML (default: the case above)"
    )
    p.add_argument(
        "--stop", type=float, help="stop time, s (default: the scenario's duration_s)"
    )
    p.add_argument("--out", type=Path, default=ROOT / "results" / "examples")
    p.add_argument(
        "--ssp", type=Path, default=cli.DEFAULT_SSP, help="the closed-loop SSP"
    )
    a = p.parse_args(argv)
    out = a.out.resolve()  # fmpy wants absolute paths
    out.mkdir(parents=True, exist_ok=True)
    scenario = a.scenario
    if scenario is None:
        scenario = out / "cruise70-retract24-light.toml"
        scenario.write_text(CASE)
    try:
        folder = fly(a.ssp.resolve(), scenario, out, a.stop)
    except cli.FLIGHT_ERRORS as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    sig = read_signals(folder / "signals.csv")
    png = plot(sig, f"{folder.name}: {scenario.name}", folder / "custom_case.png")
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
