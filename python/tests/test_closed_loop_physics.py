"""Closed-loop physics of scenarios.md: directions and orderings, not fitted numbers.

Quick form (CI): a shortened morph (15 s from t = 2 s, run to 40 s) flown by the runner's fmpy
loop, checking the directions a span change must produce. Long form (SPANMORPH_LONG=1): every
scenario of the SSP to 180 s, checking the orderings between scenarios."""

from __future__ import annotations

import functools
import os
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest

from harness.runner import SSP, system
from spanmorph_runner import cosim
from spanmorph_runner.cli import run_one

LONG = os.environ.get("SPANMORPH_LONG") == "1"
long_only = pytest.mark.skipif(not LONG, reason="long: 16 scenarios to 180 s (SPANMORPH_LONG=1)")


@functools.cache
def short_morph(set_name: str) -> cosim.RunResult:
    quick = {"actuator": {"profile.startTime": 2.0, "profile.duration": 15.0}}
    with tempfile.TemporaryDirectory() as tmp:
        return cosim.fly(system(), set_name, Path(tmp), 40.0, 0.01, overrides=quick)


def change(run: cosim.RunResult, name: str) -> float:
    """End (settled span, t = 40 s) minus start (trim) of one signal."""
    y = run.get(name)
    return float(y[-1] - y[0])


def test_quick_retraction_raises_collective_coning_torque_and_tail_rotor_pitch() -> None:
    run = short_morph("cruise40-retract")
    assert run.get("vehicle.rotor.radiusActual")[-1] == pytest.approx(22.8 * 0.3048, abs=1e-6)
    # A smaller disk carrying the same weight: higher disk loading, more collective and torque;
    # a smaller blade spins with less centrifugal stiffening, so it cones up; more torque needs
    # more anti-torque from the tail rotor.
    assert change(run, "vehicle.rotor.theta0") > 0
    assert change(run, "vehicle.rotor.beta0") > 0
    assert change(run, "vehicle.rotor.torque") > 0
    assert change(run, "vehicle.tailRotor.theta0") > 0


def test_quick_extension_lowers_coning_and_opposes_retraction_in_cyclic() -> None:
    ext, ret = short_morph("cruise40-extend"), short_morph("cruise40-retract")
    assert ext.get("vehicle.rotor.radiusActual")[-1] == pytest.approx(31.5 * 0.3048, abs=1e-6)
    assert change(ext, "vehicle.rotor.beta0") < 0
    # scenarios.md: attitude, cyclic and flapping change with opposite sense between the two.
    for name in ("vehicle.rotor.theta1s", "vehicle.rotor.theta1c", "vehicle.euler.theta"):
        assert change(ext, name) * change(ret, name) < 0, name


# --- long form ----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def runs() -> dict[str, dict]:
    names = list(system().parameter_sets)
    out = Path(tempfile.mkdtemp(prefix="spanmorph-long-"))
    with ProcessPoolExecutor(max_workers=2) as pool:
        summaries = pool.map(
            run_one,
            [SSP] * len(names),
            names,
            [out] * len(names),
            [180.0] * len(names),
            [0.01] * len(names),
            [False] * len(names),
        )
        return {s["scenario"]: s for s in summaries}


@long_only
def test_pii_ends_near_zero_altitude_error_and_beats_pi(runs) -> None:
    for pi, pii in [
        ("hover-retract-pi", "hover-retract-pii"),
        ("cruise40-retract-60s-pi", "cruise40-retract-60s-pii"),
        ("cruise40-extend-60s-pi", "cruise40-extend-60s-pii"),
    ]:
        e_pi, e_pii = runs[pi]["final_altitude_error_ft"], runs[pii]["final_altitude_error_ft"]
        assert abs(e_pii) < abs(e_pi), (pi, e_pi, e_pii)
        # "near zero": below 0.5 ft, a tenth of the paper-scale transient loss (several ft).
        assert abs(e_pii) < 0.5, (pii, e_pii)


@long_only
@pytest.mark.parametrize("kind", ["retract", "extend"])
def test_pii_transient_loss_shrinks_as_the_morph_gets_slower(runs, kind: str) -> None:
    loss = [runs[f"cruise40-{kind}-{d}s-pii"]["max_altitude_loss_ft"] for d in (30, 60, 90)]
    assert loss[0] > loss[1] > loss[2], loss


@long_only
@pytest.mark.parametrize("kind", ["retract", "extend"])
def test_pi_keeps_a_steady_altitude_error_after_the_morph(runs, kind: str) -> None:
    # 5 ft: ten times the PII end error bound above, so "steady error" is not round-off.
    for d in (30, 60, 90):
        assert abs(runs[f"cruise40-{kind}-{d}s-pi"]["final_altitude_error_ft"]) > 5.0, d


@long_only
def test_ground_speeds_within_1_kt(runs) -> None:
    for name, s in runs.items():
        g = s["worst_ground_speed_error_kt"]
        assert g["longitudinal"] < 1.0 and g["lateral"] < 1.0, (name, g)


@long_only
def test_heading_within_1_deg(runs) -> None:
    for name, s in runs.items():
        assert s["worst_heading_error_deg"] < 1.0, (name, s["worst_heading_error_deg"])


@long_only
def test_thrust_stays_near_weight(runs) -> None:
    # Vertical speed is held: thrust departs from its trim value only by the vertical
    # acceleration of the transient and the changing download; 5 % is 0.05 g, far above the
    # sub-ft/s2 accelerations of a morph over 30 s or more.
    for name, s in runs.items():
        t = s["thrust_over_initial"]
        assert 0.95 < t["min"] and t["max"] < 1.05, (name, t)


@long_only
def test_powers_change_in_the_stated_directions(runs) -> None:
    ret, ext = runs["cruise40-retract"], runs["cruise40-extend"]

    def d(s, k):
        return s["trim_end"][k] - s["trim_start"][k]

    assert d(ret, "P_induced_hp") > 0 and d(ret, "P_profile_hp") < 0 and d(ret, "P_total_hp") > 0
    assert d(ext, "P_induced_hp") < 0 and d(ext, "P_profile_hp") > 0 and d(ext, "P_total_hp") > 0
    assert d(ext, "P_total_hp") > d(ret, "P_total_hp")
