"""The departure monitor on made-up time histories (no FMU): each bound stops at the first row
beyond it, errors are measured from the commanded values (a commanded climb or turn is not a
departure), and the controller's health outputs are reported when present."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spanmorph_runner import summary
from spanmorph_runner.cosim import Column, LogLine, RunResult
from spanmorph_runner.departure import REFERENCES, TRIM, VEHICLE, DepartureMonitor
from spanmorph_runner.scenario_schema import Limits
from spanmorph_runner.units import M_PER_FT as FT
from spanmorph_runner.units import MPS_PER_KT as KT
from spanmorph_runner.units import RAD_PER_DEG as DEG

STEP_S = 0.01
N = 1001  # 10 s
T = np.arange(N) * STEP_S


def history(**signals) -> tuple[list[Column], np.ndarray]:
    """A level 40 kt trim at 60.96 m and 27 rad/s, changed where `signals` says."""
    base = {
        "h": 60.96,
        "phi": 0.0,
        "theta": 0.05,
        "psi": 0.0,
        "omega": 27.0,
        "vx": 40 * KT,
        "vy": 0.0,
        "vz": 0.0,
        "ref_vz": 0.0,
        "ref_r": 0.0,
        "ref_vx": 0.0,
        "ref_vy": 0.0,
    }
    names = {**VEHICLE, **REFERENCES}
    columns = [Column(*names[k].split(".", 1), "", None) for k in base]
    values = np.column_stack([np.broadcast_to(signals.get(k, v), T.shape) for k, v in base.items()])
    return columns, values


def first_stop(columns, values, limits: Limits | None = None, held=True, every=25):
    """The monitor driven as cosim.fly drives it: rows 1.. in blocks of `every`."""
    m = DepartureMonitor(limits or Limits(), held)
    m.bind(columns)
    for i0 in range(1, N, every):
        stop = m.check(T, values, i0, min(i0 + every, N))
        if stop is not None:
            return stop
    return None


def test_level_flight_is_not_a_departure() -> None:
    assert first_stop(*history()) is None


@pytest.mark.parametrize(
    ("signal", "value_at_t", "cause"),
    [
        ("h", lambda t: 60.96 - 20.0 * FT * t, "altitude loss"),  # 20 ft/s down: 100 ft at 5 s
        ("phi", lambda t: 12.0 * DEG * t, "bank angle"),  # 60 deg at 5 s
        ("theta", lambda t: -8.0 * DEG * t, "pitch attitude"),  # 40 deg at 5 s
        ("omega", lambda t: 27.0 * (1.0 - 0.02 * t), "rotor speed"),  # 10 % at 5 s
        ("vx", lambda t: 40 * KT + 2.0 * KT * t, "longitudinal ground-speed error"),  # 10 kt
        ("vy", lambda t: -2.0 * KT * t, "lateral ground-speed error"),
        ("psi", lambda t: 6.0 * DEG * t, "heading error"),  # 30 deg at 5 s
    ],
)
def test_each_bound_stops_at_its_first_row_beyond(signal, value_at_t, cause) -> None:
    # Each ramp crosses its default bound at t = 5 s; the first row beyond is 5.01 s
    # (or 5.00 s where rounding puts the crossing row there).
    stop = first_stop(*history(**{signal: value_at_t(T)}))
    assert stop is not None and stop.cause == "departure"
    assert stop.reason.startswith(cause), stop.reason
    assert stop.time_s == pytest.approx(5.0, abs=0.011)
    assert "t = 5.0" in stop.reason


def test_commanded_climb_and_turn_are_not_departures() -> None:
    # The controller's references command 30 ft/s of descent and 10 deg/s of turn after t = 1 s;
    # the aircraft follows them 0.5 s late: errors of 15 ft and 5 deg, within the bounds.
    ref_vz = np.where(T >= 1.0, -30.0 * FT, 0.0)
    ref_r = np.where(T >= 1.0, 10.0 * DEG, 0.0)
    lag = np.clip(T - 1.5, 0.0, None)
    cols, values = history(
        ref_vz=ref_vz, ref_r=ref_r, h=60.96 - 30.0 * FT * lag, psi=10 * DEG * lag
    )
    assert first_stop(cols, values) is None
    # Without the references (a vehicle flown alone) the same history is a departure.
    keep = [i for i, c in enumerate(cols) if c.component == "vehicle"]
    stop = first_stop([cols[i] for i in keep], values[:, keep])
    assert stop is not None and stop.reason.startswith(("altitude loss", "heading error"))


def test_commanded_speed_change_is_not_a_ground_speed_error() -> None:
    # 15 kt more commanded as a ramp over 5 s (the controller's references are filtered), flown
    # 0.5 s late: 1.5 kt of error; 15 kt off the trim speed.
    ref = np.clip(T - 1.0, 0.0, 5.0) * 3.0 * KT
    late = np.clip(T - 1.5, 0.0, 5.0) * 3.0 * KT
    cols, values = history(ref_vx=ref, vx=40 * KT + late)
    assert first_stop(cols, values) is None


def test_ground_speeds_not_held_are_not_checked_and_inf_switches_a_bound_off() -> None:
    cols, values = history(vx=40 * KT + 3.0 * KT * T)
    assert first_stop(cols, values, held=False) is None
    cols, values = history(phi=20.0 * DEG * T)
    assert first_stop(cols, values, Limits(bank_deg=math.inf)) is None
    assert first_stop(cols, values, Limits(bank_deg=100.0)).time_s == pytest.approx(5.0, abs=0.011)


def test_a_wind_at_the_start_is_not_a_commanded_climb() -> None:
    # An up-gust of 5 m/s and a tailwind of 3 m/s at t = 0 carry the aircraft with them at first
    # (decaying over 2 s as the controller takes the trim's ground speeds back); the trim outputs
    # are level flight at 40 kt (u = V cos theta, w = V sin theta: no climb).
    decay = np.exp(-T / 2.0)
    cols, values = history(vz=5.0 * decay, h=60.96 + 10.0 * (1.0 - decay), vx=40 * KT + 3.0 * decay)
    trim = {"u": 40 * KT * math.cos(0.05), "v": 0.0, "w": 40 * KT * math.sin(0.05), "phi": 0.0}
    trim["theta"] = 0.05
    trim_cols = [Column(*TRIM[k].split(".", 1), "", None) for k in TRIM]
    trim_values = np.column_stack([np.full(N, trim[k]) for k in TRIM])
    assert first_stop(cols + trim_cols, np.column_stack([values, trim_values])) is None
    # The first row's 5 m/s taken as the commanded climb: 40 m (131 ft) below it at 10 s; the
    # loss passes its 100 ft bound at t = 8.1 s (5 t - 10 (1 - exp(-t / 2)) = 30.48 m).
    stop = first_stop(cols, values)
    assert stop is not None and stop.reason.startswith("altitude loss"), stop
    assert stop.time_s == pytest.approx(8.1, abs=0.05)


def test_non_finite_vehicle_output_is_a_departure() -> None:
    h = np.full(N, 60.96)
    h[700:] = np.nan
    stop = first_stop(*history(h=h))
    assert stop.time_s == pytest.approx(7.0) and "non-finite" in stop.reason


def _run(extra: dict[str, np.ndarray], log=()) -> RunResult:
    cols, values = history()
    names = [Column(*k.split(".", 1), "", None) for k in extra]
    return RunResult(
        T, np.column_stack([values, *extra.values()]), cols + names, 0.0, 0.0, log=list(log)
    )


def test_health_reports_the_first_bad_time_code_and_the_controllers_message() -> None:
    ok = np.where(T >= 3.0, 0.0, 1.0)
    code = np.where(T >= 3.0, 4.0, 0.0)
    log = [
        LogLine(1.0, "vehicle", "Warning", "logStatusWarning", "unrelated"),
        LogLine(3.0, "controller", "Warning", "logStatusWarning", "collective saturated 2 s"),
    ]
    h = summary.health(_run({"controller.health.ok": ok, "controller.health.code": code}, log))
    assert h == {
        "health": {
            "ok": False,
            "first_bad_time_s": pytest.approx(3.0),
            "code": 4,
            "reason": "collective saturated 2 s",
        }
    }
    assert summary.health(_run({"controller.health.ok": np.ones(N)})) == {"health": {"ok": True}}
    assert summary.health(_run({})) == {}


def test_health_ok_of_a_failed_flight_says_up_to_the_stop() -> None:
    s = {
        "scenario": "x",
        "description": "made up",
        "status": "failed",
        "failure": {"cause": "departure", "time_s": 68.71, "reason": "rotor speed ..."},
        "stop_s": 68.71,
        "max_altitude_loss_ft": 67.4,
        "max_altitude_loss_time_s": 68.7,
        "final_altitude_error_ft": -67.4,
        "worst_ground_speed_error_kt": {
            "longitudinal": 0.4,
            "lateral": 1.2,
            "vertical_ft_per_min": 868,
        },
        "worst_heading_error_deg": 3.0,
        "rpm_excursion": {"max_rpm": 1.8, "min_rpm": -25.9, "max_abs_percent": 10.0},
        "thrust_over_initial": {"min": 0.73, "max": 1.01},
        "health": {"ok": True},
    }
    (line,) = [x for x in summary.table_lines(s) if "controller health" in x]
    assert line.endswith("ok up to the stop (t = 68.71 s)")
    (line,) = [x for x in summary.table_lines(s | {"status": "ok"}) if "controller health" in x]
    assert line.endswith("  ok")
