"""Run the span actuator of an SSP parameter set in fmpy and print what it did.

fmpy's SSP runner ignores SSD parameter bindings, so the set's values are read from the SSD and
given to the SSP's own FMU as start values. Prints a few rows, the final radius, the peak rate and
the largest deviation from the closed-form profile; optionally writes every row to a CSV file.
"""

from __future__ import annotations

import argparse
import csv
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

from harness.analytic import Profile
from harness.fmi2 import read_unpacked
from harness.ssp import SspArchive

M_TO_FT = 1.0 / 0.3048
OUTPUTS = ["rotor.radius", "rotor.radiusRate", "profile.commandedRadius"]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--ssp", type=Path, required=True)
    p.add_argument("--set", dest="set_name", required=True)
    p.add_argument("--step", type=float, default=0.01, help="communication step, s")
    p.add_argument("--stop", type=float, default=120.0, help="stop time, s")
    p.add_argument("--csv", type=Path, help="write all rows here")
    a = p.parse_args(argv)

    archive = SspArchive(a.ssp)
    sets = archive.parameter_sets()
    if a.set_name not in sets:
        print(f"{a.ssp}: no parameter set {a.set_name!r} (has {sorted(sets)})", file=sys.stderr)
        return 2
    (component,) = archive.components()
    params = sets[a.set_name].get(component.name, {})
    with tempfile.TemporaryDirectory() as tmp:
        fmu = archive.extract_fmu(component, Path(tmp))
        with zipfile.ZipFile(fmu) as z:
            z.extract("modelDescription.xml", tmp)
        starts = {n: v.start for n, v in read_unpacked(Path(tmp)).variables.items()}
        res = simulate_fmu(
            str(fmu),
            start_time=0.0,
            stop_time=a.stop,
            output_interval=a.step,
            start_values=params,
            output=OUTPUTS,
        )

    profile = Profile.from_parameters({**starts, **params})
    t = res["time"]
    radius, rate = res["rotor.radius"], res["rotor.radiusRate"]
    closed_form = np.array([profile.radius_m(x) for x in t])

    print(f"SpanActuator, parameter set {a.set_name!r} of {a.ssp.name}, fmpy, h = {a.step} s")
    print("  " + ", ".join(f"{k} = {v}" for k, v in sorted(params.items())))
    print(f"{'t [s]':>8} {'R [m]':>10} {'R [ft]':>8} {'dR/dt [m/s]':>12} {'R_cmd [m]':>10}")
    every = max(1, round(10.0 / a.step))
    for i in range(0, len(t), every):
        print(
            f"{t[i]:8.2f} {radius[i]:10.5f} {radius[i] * M_TO_FT:8.3f} {rate[i]:12.6f} "
            f"{res['profile.commandedRadius'][i]:10.5f}"
        )
    peak = float(np.max(np.abs(rate)))
    print(f"final radius     {radius[-1]:.6f} m = {radius[-1] * M_TO_FT:.4f} ft")
    print(
        f"max |dR/dt|      {peak:.6f} m/s = {peak * M_TO_FT:.5f} ft/s "
        f"(closed form {profile.peak_rate_m_per_s():.6f} m/s)"
    )
    print(f"max |R - R_closed_form| {float(np.max(np.abs(radius - closed_form))):.3e} m")

    if a.csv:
        a.csv.parent.mkdir(parents=True, exist_ok=True)
        with a.csv.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(
                ["time_s", "rotor_radius_m", "rotor_radius_rate_m_per_s", "commanded_radius_m"]
            )
            for row in zip(t, radius, rate, res["profile.commandedRadius"], strict=True):
                w.writerow([repr(float(x)) for x in row])
        print(f"wrote {a.csv}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
