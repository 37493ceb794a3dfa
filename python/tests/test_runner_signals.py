"""Inputs driven by the runner (`cosim.fly(signals=...)`): a pilot's vertical-speed command flown
through the controller climbs the aircraft by the commanded amount, and bad signals are refused
before anything is instantiated."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest

from harness.runner import system
from spanmorph_runner import cosim

STEP_S = 0.01
STOP_S = 20.0
N = round(STOP_S / STEP_S)
# The morph moved past the end of the flight: the climb is the only disturbance.
NO_MORPH = {"actuator": {"profile.startTime": 1000.0}}


def fly(signals: dict) -> cosim.RunResult:
    with tempfile.TemporaryDirectory() as tmp:
        return cosim.fly(
            system(),
            "cruise40-retract",
            Path(tmp),
            STOP_S,
            STEP_S,
            overrides=NO_MORPH,
            signals=signals,
        )


def test_vertical_speed_command_climbs_by_its_integral() -> None:
    # 1 m/s of climb commanded from t = 2 s to t = 7 s: 5 m of climb, reached through the heave
    # filter (2 s) and held afterwards by the heave integrators (altitude hold).
    t = np.arange(N + 1) * STEP_S
    vz = np.where((t >= 2.0) & (t < 7.0), 1.0, 0.0)
    run = fly({"controller.command.verticalSpeed": vz})
    h = run.get("vehicle.altitude")
    # Tolerance 0.5 m: the filter's and the integrators' transients settle to within a few
    # percent of the commanded 5 m by t = 20 s (13 s after the command ends, > 6 filter lags).
    assert h[-1] - h[0] == pytest.approx(5.0, abs=0.5)
    # Model following: the climb tracks the filtered command. The 2 s heave filter's response to
    # the 1 m/s step from t = 2 s integrates to 4 - 2 (1 - e^-2) = 2.27 m by t = 6 s; tolerance
    # 0.3 m for the inner loop's own lag (well below the filter's 2 s).
    expected_6s = 4.0 - 2.0 * (1.0 - np.exp(-2.0))
    assert h[t.searchsorted(6.0)] - h[0] == pytest.approx(expected_6s, abs=0.3)


@pytest.mark.parametrize(
    ("signals", "reason"),
    [
        ({"controller.command.noSuchInput": np.zeros(N + 1)}, "not a Real input"),
        ({"vehicle.altitude": np.zeros(N + 1)}, "not a Real input"),
        ({"controller.body.u": np.zeros(N + 1)}, "already fed by a connection"),
        ({"controller.command.yawRate": np.zeros(N)}, "communication points"),
        ({"controller.command.yawRate": np.full(N + 1, np.nan)}, "not finite"),
    ],
)
def test_bad_signals_are_refused_by_name(signals: dict, reason: str) -> None:
    with pytest.raises(cosim.RunError, match=reason) as e:
        fly(signals)
    assert next(iter(signals)) in str(e.value)
