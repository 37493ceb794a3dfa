"""The physical limits a departure names (`spanmorph_runner.diagnosis`): a stalled rotor (more
collective, less thrust coefficient, a faster sink) and the throttle at its full stop, on made-up
histories: a stall named at its row; a climb, a drooping rotor and an extension are not stall.
The flight that shows them (60 kt, 20,000 lb, retracted to 22.8 ft) is in test_runner_failures."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from spanmorph_runner import acceptance, diagnosis
from spanmorph_runner.acceptance import Case
from spanmorph_runner.cosim import Column
from spanmorph_runner.departure import REFERENCES, VEHICLE, DepartureMonitor
from spanmorph_runner.scenario_schema import Limits

STEP_S = 0.01
N = 2001  # 20 s
T = np.arange(N) * STEP_S
OMEGA = 27.0
CT0 = 0.0137
THETA0 = 0.30  # rad


def ramp(t0: float, rate: float, t1: float = np.inf) -> np.ndarray:
    """0 before t0, rising at `rate` per second to t1, held after."""
    return rate * (np.clip(T, t0, t1) - t0)


def signals(**changed: np.ndarray) -> dict[str, np.ndarray]:
    """Level trim at 27 rad/s, half throttle, changed where told (keys of diagnosis.SIGNALS)."""
    base = {
        "ct": CT0,
        "theta0": THETA0,
        "vz": 0.0,
        "omega": OMEGA,
        "throttle": 50.0,
        "engine_power": 1.0e6,
        "load_torque": 1.0e6 / OMEGA,
    }
    return {k: np.broadcast_to(changed.get(k, v), T.shape).astype(float) for k, v in base.items()}


# The made-up stall: the collective rises 1 deg/s from t = 5 s; C_T gains 1 % up to its peak at
# t = 6 s, then loses 1 %/s while the aircraft sinks ever faster; the throttle reaches its stop at
# t = 12 s and the rotor speed falls 2 %/s from t = 10 s, 10 % off at t = 15 s.
STALL = signals(
    theta0=THETA0 + ramp(5.0, np.radians(1.0)),
    ct=CT0 * (1.0 + ramp(5.0, 0.01, 6.0) - ramp(6.0, 0.01)),
    vz=-ramp(6.0, 0.2),
    omega=OMEGA * (1.0 - ramp(10.0, 0.02)),
    throttle=np.minimum(50.0 + ramp(5.0, 50.0 / 7.0), 100.0),
)


# The revolution means the criteria read: 23 rows (2 pi / 27 rad/s at 0.01 s), trailing, so a
# mean lags its row by 0.11 s; at the C_T corner of t = 6 s it peaks at 6.11 s, lower by the
# mean |tau| of its window (2 (0.01 + ... + 0.11) / 23 s) times 1 %/s.
LAG_S = 0.11
PEAK = 1.01 - 0.01 * 2.0 * sum(0.01 * k for k in range(1, 12)) / 23.0  # of CT0


def ct_mean_at(t: float) -> float:
    """The revolution mean of the made-up C_T (over CT0) at row t > 6.22 s."""
    return 1.01 - 0.01 * (t - LAG_S - 6.0)


def test_a_stall_is_named_where_thrust_fell_with_the_collective_up() -> None:
    stall = diagnosis.rotor_stall(T, STALL)
    assert stall is not None
    assert stall.peak_time_s == pytest.approx(6.0 + LAG_S, abs=1e-9)
    assert stall.peak_ct == pytest.approx(CT0 * PEAK, rel=1e-12)
    # C_T 2 % below the peak: ct_mean_at(t) < 0.98 PEAK from t = 8.186 s, the row of 8.19 s
    # (the collective is 3 deg up, the aircraft sinking faster: both hold already).
    assert stall.time_s == pytest.approx(8.19, abs=1e-9)
    # The largest fall up to the last row (t = 20 s), and the collective there (15 deg up,
    # its mean lagging by 0.11 s).
    assert stall.largest_fall == pytest.approx(1.0 - ct_mean_at(20.0) / PEAK, rel=1e-9)
    assert np.degrees(stall.last_theta0_rad - THETA0) == pytest.approx(15.0 - LAG_S, rel=1e-9)
    throttle = diagnosis.full_throttle(T, STALL)
    assert throttle is not None and throttle.time_s == pytest.approx(12.0)


@pytest.mark.parametrize(
    ("case", "history"),
    [
        # A commanded climb: 2 deg more collective, C_T 3 % up and back to trim, climbing 2.5 m/s.
        (
            "climb",
            signals(
                theta0=THETA0 + ramp(5.0, np.radians(1.0), 7.0),
                ct=CT0 * (1.0 + ramp(5.0, 0.03, 6.0) - ramp(6.0, 0.015, 8.0)),
                vz=ramp(5.0, 1.25, 7.0),
            ),
        ),
        # A drooping rotor: thrust falls as Omega^2, C_T does not; the collective rises.
        (
            "droop",
            signals(theta0=THETA0 + ramp(5.0, np.radians(1.0)), omega=OMEGA - ramp(5.0, 0.3)),
        ),
        # An extension: C_T halves ((R_start / R_end)^4), the collective goes down, a slight sink.
        (
            "extension",
            signals(
                theta0=THETA0 - ramp(5.0, np.radians(0.3), 15.0),
                ct=CT0 * (1.0 - ramp(5.0, 0.05, 15.0)),
                vz=-ramp(5.0, 0.01, 15.0),
            ),
        ),
    ],
)
def test_what_is_not_stall(case: str, history: dict) -> None:
    assert diagnosis.rotor_stall(T, history) is None, case
    assert diagnosis.full_throttle(T, history) is None, case


def _columns(extra: dict[str, np.ndarray]) -> tuple[list[Column], np.ndarray]:
    """The departure monitor's vehicle columns (level flight at 27 rad/s) and `extra`."""
    base = {name: 0.0 for name in [*VEHICLE.values(), *REFERENCES.values()]}
    base[VEHICLE["h"]] = 60.96
    base[VEHICLE["omega"]] = OMEGA
    data = base | extra
    cols = [Column(*name.split(".", 1), "", None) for name in data]
    return cols, np.column_stack([np.broadcast_to(v, T.shape) for v in data.values()])


def _stop(cols, values):
    m = DepartureMonitor(Limits())
    m.bind(cols)
    for i0 in range(1, N, 100):
        stop = m.check(T, values, i0, min(i0 + 100, N))
        if stop is not None:
            return stop
    return None


def test_the_departure_message_names_the_limits_after_the_bound() -> None:
    named = {diagnosis.SIGNALS[k]: v for k, v in STALL.items()}
    stop = _stop(*_columns(named))
    assert stop is not None and stop.time_s == pytest.approx(15.0, abs=0.011)
    bound, stall, throttle = stop.reason.split("; ")
    assert bound.startswith("rotor speed 10.0 % off its trim value") and "t = 15.0" in bound
    assert stall.startswith("rotor stall (more collective, less thrust) from t = 8.2 s")
    fall = float(re.search(r"fell by up to ([0-9.]+) %", stall)[1])
    assert fall == pytest.approx(100.0 * (1.0 - ct_mean_at(15.0) / PEAK), abs=0.05)
    assert throttle.startswith("throttle at full from t = 12.0 s")
    # Without the rotor's and the engines' outputs the bound alone, as before.
    omega_only = {VEHICLE["omega"]: STALL["omega"]}
    alone = _stop(*_columns(omega_only))
    assert alone is not None and ";" not in alone.reason


def test_a_failed_acceptance_cell_names_the_limits() -> None:
    o = acceptance.Outcome("fmpy", 180.0, None, 16179.7, 97.0, 48.0, 179.0, 35.4, False)
    o.limits = "rotor stall from t = 64.0 s (thrust coefficient's peak at t = 61.4 s)"
    r = acceptance.CaseResult(Case(60.0, 20000.0, 22.8, 30.0), outcomes=[o])
    back = acceptance.from_json(json.loads(json.dumps(r.to_json())))
    assert "16179.7 / 97.00 / 48.00 / 179.00 / 35.40; rotor stall from t = 64.0 s" in (
        acceptance.table([back], ("fmpy",))
    )
