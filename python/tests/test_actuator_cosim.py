"""SpanActuator alone in fmpy, libcosimpy and ecospy against the closed-form profile.

Tolerances, and why:
- RADIUS_TOL_M = 1e-12 m where the rate limit is inactive. The FMU evaluates the profile at the
  step's end time, so the only differences from this file's evaluation of the same formula are
  floating-point: operation order (a few ulps of ~9 m, i.e. ~1e-15 m) and a master's time that may
  differ from k*h by an ulp or two (~1e-14 s times at most 0.08 m/s). 1e-12 m leaves a factor of
  ~100 over that and is nine orders of magnitude below a millimetre, so no modelling error hides
  in it.
- RATE_LIMITED_TOL_M = 1e-9 m while the rate limit acts: the output is then a sum of up to 3600
  steps of rate*h, each rounded (3600 * 2.2e-16 * 9 m ~ 7e-12 m); 1e-9 m bounds that with margin.
- Communication times: fmpy and libcosim pass k*h (to ~3e-14 s); ecos accumulates t += h and
  drifts by up to 7e-12 s after 3600 steps (measured), i.e. at most 6e-13 m of radius at the
  fastest profile here (0.08 m/s): still inside RADIUS_TOL_M.
- RATE_TOL_M_PER_S = 2 * RADIUS_TOL_M / h between masters: a rate formed as a change over one
  step divides the radius round-off by h. At the corners of a linear ramp the derivative jumps,
  and ecos's drifting time lands an ulp before the corner where the others land on it; the FMU
  takes a communication point within round-off of a corner as the corner, so the rates agree
  there too, and the comparison covers every sample.
- The radius rate may be the analytic derivative or the change over the last step divided by h;
  the two differ by at most h * max|d2R/dt2| / 2 (Taylor), so the rate is checked against the
  finite difference of the radius within h * max|d2R/dt2| + 1e-9 m/s.
"""

from __future__ import annotations

import numpy as np
import pytest

from harness import runs
from harness.analytic import SHAPE_LINEAR, Profile, rate_limited_linear_radius_m
from harness.runs import step_rows

MASTERS = ["fmpy", "libcosim", "ecos"]
STEP_S = 0.05  # exactly 50 000 000 ns for libcosim
STOP_S = 180.0
RADIUS_TOL_M = 1e-12
RATE_LIMITED_TOL_M = 1e-9
RATE_TOL_M_PER_S = 2 * RADIUS_TOL_M / STEP_S
TOLERANCES = {
    "rotor.radius": RADIUS_TOL_M,
    "profile.commandedRadius": RADIUS_TOL_M,
    "rotor.radiusRate": RATE_TOL_M_PER_S,
}

# The spec's start values (fmi.md / task contract), in SI units: 26.8 ft, 22.8 ft, 31.5 ft.
SPEC_STARTS = {
    "profile.initialRadius": 8.16864,
    "profile.targetRadius": 6.94944,
    "profile.startTime": 30.0,
    "profile.duration": 60.0,
    "profile.shape": 2,
    "limits.rate": 0.1,
    "limits.minRadius": 6.94944,
    "limits.maxRadius": 9.6012,
}

CASES = {
    "defaults": {},  # 60 s smooth retraction 26.8 -> 22.8 ft from 30 s
    "extend-linear-30s": {
        "profile.targetRadius": 9.6012,
        "profile.duration": 30.0,
        "profile.shape": 1,
    },
    "retract-smooth-early": {"profile.startTime": 10.0, "profile.duration": 45.0},
}


def assert_masters_agree(runs_by_master: dict) -> None:
    ref = runs_by_master["fmpy"]
    for master, other in runs_by_master.items():
        for name, tol in TOLERANCES.items():
            np.testing.assert_allclose(
                other[name],
                ref[name],
                rtol=0,
                atol=tol,
                err_msg=f"{master} vs fmpy: {name}",
            )


def expected_radius(profile: Profile, times: np.ndarray) -> np.ndarray:
    return np.array([profile.radius_m(t) for t in times])


def test_start_values_are_the_specified_ones(actuator) -> None:
    for name, value in SPEC_STARTS.items():
        v = actuator.var(name)
        assert float(v.start) == pytest.approx(value, abs=1e-12), f"start of {name}"
    assert actuator.var("command.useExternal").start in ("false", "0")
    for name in ["rotor.radius", "rotor.radiusRate", "profile.commandedRadius"]:
        assert actuator.var(name).causality == "output"
    assert actuator.var("command.radius").causality == "input"
    assert actuator.var("limits.rate").variability == "tunable"


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("master", MASTERS)
def test_follows_analytic_profile(master: str, case: str, actuator_fmu) -> None:
    params = CASES[case]
    profile = Profile.from_parameters(params)
    assert profile.peak_rate_m_per_s() < SPEC_STARTS["limits.rate"], "case must not rate-limit"
    rows = step_rows(runs.fmu_run(master, actuator_fmu, params, STEP_S, STOP_S))
    n = round(STOP_S / STEP_S)
    assert len(rows["time"]) == n, f"{master} recorded {len(rows['time'])} steps, expected {n}"
    np.testing.assert_allclose(rows["time"], STEP_S * np.arange(1, n + 1), rtol=0, atol=1e-9)
    want = expected_radius(profile, rows["time"])
    np.testing.assert_allclose(rows["profile.commandedRadius"], want, rtol=0, atol=RADIUS_TOL_M)
    np.testing.assert_allclose(rows["rotor.radius"], want, rtol=0, atol=RADIUS_TOL_M)
    # The end points are reached: R0 before t0, R1 after t0 + T.
    assert rows["rotor.radius"][0] == pytest.approx(profile.initial_radius_m, abs=RADIUS_TOL_M)
    assert rows["rotor.radius"][-1] == pytest.approx(profile.target_radius_m, abs=RADIUS_TOL_M)


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("master", MASTERS)
def test_radius_rate_is_the_derivative(master: str, case: str, actuator_fmu) -> None:
    profile = Profile.from_parameters(CASES[case])
    rows = step_rows(runs.fmu_run(master, actuator_fmu, CASES[case], STEP_S, STOP_S))
    fd = np.diff(rows["rotor.radius"]) / STEP_S
    rate = rows["rotor.radiusRate"][1:]
    # A linear ramp has corners at t0 and t0+T where the derivative jumps; skip those two steps.
    corner = np.zeros_like(fd, dtype=bool)
    if profile.shape == SHAPE_LINEAR:
        t = rows["time"][1:]
        for tc in (profile.start_time_s, profile.start_time_s + profile.duration_s):
            corner |= np.abs(t - tc) <= STEP_S * 1.5
    tol = STEP_S * profile.peak_acceleration_m_per_s2() + 1e-9
    np.testing.assert_allclose(rate[~corner], fd[~corner], rtol=0, atol=tol)
    assert np.max(np.abs(rows["rotor.radiusRate"])) <= profile.peak_rate_m_per_s() + 1e-9


@pytest.mark.parametrize("case", sorted(CASES))
def test_masters_agree(case: str, actuator_fmu) -> None:
    by_master = {
        m: step_rows(runs.fmu_run(m, actuator_fmu, CASES[case], STEP_S, STOP_S)) for m in MASTERS
    }
    assert_masters_agree(by_master)


@pytest.mark.parametrize("master", MASTERS)
def test_rate_limit_closed_form(master: str, actuator_fmu) -> None:
    """A linear 60 s retraction needs 0.02032 m/s; limited to 0.01 m/s the output leaves R0 at
    t0 at exactly 0.01 m/s and stops on R1 (closed form), while the command keeps its profile."""
    rate = 0.01
    params = {"profile.shape": 1, "limits.rate": rate}
    profile = Profile.from_parameters(params)
    rows = step_rows(runs.fmu_run(master, actuator_fmu, params, STEP_S, STOP_S))
    t = rows["time"]
    want = np.array([rate_limited_linear_radius_m(profile, rate, ti) for ti in t])
    np.testing.assert_allclose(rows["rotor.radius"], want, rtol=0, atol=RATE_LIMITED_TOL_M)
    np.testing.assert_allclose(
        rows["profile.commandedRadius"], expected_radius(profile, t), rtol=0, atol=RADIUS_TOL_M
    )
    limiting = (t > profile.start_time_s + STEP_S) & (want > profile.target_radius_m + 1e-6)
    assert limiting.sum() > 1000, "the limit must act over a long stretch for this test to bite"
    np.testing.assert_allclose(rows["rotor.radiusRate"][limiting], -rate, rtol=0, atol=1e-9)
    assert np.all(np.abs(rows["rotor.radiusRate"]) <= rate + 1e-12)
