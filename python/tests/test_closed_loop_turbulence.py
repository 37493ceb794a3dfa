"""The closed loop in moderate turbulence (no scenario file: the default set with the actuator's
morph moved beyond the run and the turbulence component at MIL-F-8785C moderate, 200 ft): 60 s at
40 kt flown by the runner's fmpy loop. The controller holds ground speed, vertical speed and
heading against the gusts. Measured over seeds 1-6: largest altitude change 7.6-13.6 ft (rms
3.4-5.6 ft), ground speed 0.5-7.5 kt, heading 1.5-4.0 deg, rotor speed within 2.5 %. Bounds:
20 ft (the issue's acceptance bound on altitude loss), 10 kt (about twice sigma_u = 4.6 kt),
5 deg; they guard the loop's survival, not the controller's specification."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest

from harness.runner import system
from spanmorph_runner import cosim
from spanmorph_runner.units import M_PER_FT as FT
from spanmorph_runner.units import MPS_PER_KT as KT


@pytest.fixture(scope="module")
def flight() -> cosim.RunResult:
    overrides = {
        "actuator": {"profile.startTime": 1000.0},
        "turbulence": {"turbulence.intensity": 2, "turbulence.seed": 3},
    }
    with tempfile.TemporaryDirectory() as tmp:
        return cosim.fly(system(), "cruise40-retract", Path(tmp), 60.0, 0.01, overrides=overrides)


def test_turbulence_reaches_the_vehicle(flight) -> None:
    # Moderate at 200 ft: sigma_u = 2.37 m/s along track, sigma_w = 1.54 m/s; over 60 s (a few
    # scale lengths of u at 40 kt) the sample deviations are of that order.
    u = flight.get("turbulence.turbulence.u")
    w = flight.get("turbulence.turbulence.w")
    print(f"turbulence std u {np.std(u):.2f} w {np.std(w):.2f} m/s")
    assert np.std(u) > 0.5 and np.std(w) > 0.5
    airspeed = flight.get("vehicle.air.speed")
    print(f"airspeed {np.min(airspeed) / KT:.1f} .. {np.max(airspeed) / KT:.1f} kt")
    assert np.ptp(airspeed) > 2.0


def test_the_loop_holds_altitude_speed_and_heading_in_moderate_turbulence(flight) -> None:
    alt = flight.get("vehicle.altitude")
    gs = flight.get("vehicle.groundSpeed.longitudinal")
    psi = flight.get("vehicle.euler.psi")
    d_alt_ft = np.max(np.abs(alt - alt[0])) / FT
    d_gs_kt = np.max(np.abs(gs - gs[0])) / KT
    d_psi_deg = np.degrees(np.max(np.abs(psi - psi[0])))
    print(f"max |altitude change| {d_alt_ft:.2f} ft, |ground speed change| {d_gs_kt:.2f} kt, "
          f"|heading change| {d_psi_deg:.2f} deg")  # fmt: skip
    assert d_alt_ft < 20.0
    assert d_gs_kt < 10.0
    assert d_psi_deg < 5.0
    omega = flight.get("vehicle.rotor.omega") / 27.0
    assert np.all(np.abs(omega - 1.0) < 0.05)
