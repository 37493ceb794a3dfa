"""The closed-loop SSP flies the same in fmpy (the runner's loop), libcosim and ecos.

Each master runs in a child process (libcosim and ecos take the host down on a bad FMU). The run
covers the start of a morph so the comparison is not of a steady trim only. Long form (every
scenario to 180 s in all three masters): SPANMORPH_LONG=1."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from harness.paths import PYTHON
from harness.runner import ENV, SSP
from harness.runs import worst_relative_difference

SIGNALS = [
    "vehicle.altitude",
    "vehicle.body.u",
    "vehicle.body.w",
    "vehicle.body.q",
    "vehicle.euler.theta",
    "vehicle.euler.phi",
    "vehicle.rotor.omega",
    "vehicle.rotor.thrust",
    "vehicle.rotor.beta0",
    "vehicle.rotor.radiusActual",
    "controller.stick.collective",
    "controller.stick.longitudinal",
    "controller.pedal",
    "controller.throttle",
    "actuator.rotor.radius",
]
MASTERS = ["fmpy", "libcosim", "ecos"]
# Same FMUs, same step, same exchange order: only round-off may differ (issue: 1e-9).
TOLERANCE = 1e-9
LONG = os.environ.get("SPANMORPH_LONG") == "1"


def fly(master: str, set_name: str, steps: int, tmp: Path) -> dict[str, np.ndarray]:
    out = tmp / f"{master}-{set_name}.json"
    proc = subprocess.run(
        [PYTHON, "-m", "spanmorph_runner.masters", master, "--ssp", str(SSP), "--set", set_name]
        + ["--signals", ",".join(SIGNALS), "--step", "0.01", "--steps", str(steps)]
        + ["--out", str(out)],
        capture_output=True,
        text=True,
        timeout=1800,
        env=ENV,
    )
    assert proc.returncode == 0, f"{master} exit {proc.returncode}:\n{proc.stderr[-3000:]}"
    return {k: np.asarray(v) for k, v in json.loads(out.read_text()).items()}


def assert_agree(runs: dict[str, dict[str, np.ndarray]], steps: int) -> None:
    ref = runs["fmpy"]
    for master, rows in runs.items():
        assert len(rows["time"]) == steps, master
        np.testing.assert_allclose(rows["time"], ref["time"], rtol=0, atol=1e-9)
        for s in SIGNALS:
            err = worst_relative_difference(ref[s], rows[s])
            assert err <= TOLERANCE, f"{master} vs fmpy: {s} differs by {err:.3e} (relative)"


def test_three_masters_agree_through_a_morph_start(ssp: Path, tmp_path: Path) -> None:
    # 35 s of the 30 s extension with PI heave: 5 s into the morph, the fastest change of span.
    steps = 3500
    runs = {m: fly(m, "cruise40-extend-30s-pi", steps, tmp_path) for m in MASTERS}
    assert_agree(runs, steps)
    r = runs["fmpy"]["vehicle.rotor.radiusActual"]
    assert r[-1] > r[0] + 0.05  # the morph really started inside the compared window


@pytest.mark.skipif(
    not LONG, reason="long: every scenario to 180 s in three masters (SPANMORPH_LONG=1)"
)
@pytest.mark.parametrize(
    "set_name",
    ["cruise40-retract", "cruise40-extend", "hover-retract-pi", "hover-retract-pii"]
    + [
        f"cruise40-{k}-{d}s-{c}"
        for k in ("retract", "extend")
        for d in (30, 60, 90)
        for c in ("pi", "pii")
    ],
)
def test_every_scenario_to_180_s_in_three_masters(ssp: Path, tmp_path: Path, set_name: str) -> None:
    steps = 18000
    runs = {m: fly(m, set_name, steps, tmp_path) for m in MASTERS}
    assert_agree(runs, steps)
