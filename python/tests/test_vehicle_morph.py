"""Open-loop span morphing of SpanMorphUH60 through fmpy: trimmed at 40 kt, sticks and throttle
frozen at trim, the radius ramped from 26.8 ft to 22.8 ft (retraction) or 31.5 ft (extension).

The ramp runs over 10 s from t = 0.5 s (the scenarios use 60 s; faster here so that the response
shows within a short run; the rotor is quasi-steady on either time scale). With
`engine.enabled = false` the rotor speed is held (an ideal governor), which isolates the
aerodynamic effect of the span; with the engine integrated and no governor, the rotor speed
follows the drive train's angular momentum instead.

The governor holds the shaft's speed against the airframe, and nothing holds the airframe in yaw:
the sliding section's Coriolis torque (dJ/dt Omega, about 9-10 kN m on this fast ramp) yaws it,
nose left while retracting and nose right while extending (about 4-10 deg/s within 2 s). The
rotor turns counter-clockwise seen from above, so the blades move through the air at
Omega - r (r the body yaw rate, positive nose right). Where a test compares the span's
aerodynamic effect with a closed form it takes that speed out with the closed form's own power of
the blade speed (`air_speed_ratio`)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_vehicle_flight import FT, KT, Flight

R0_FT = 26.8
RAMP_S = (0.5, 10.5)
H_S = 0.01
NAMES = ["altitude", "groundSpeed.vertical", "rotor.thrust", "rotor.torque", "rotor.omega",
         "rotor.power.induced", "rotor.power.profile", "rotor.radiusActual", "body.r"]  # fmt: skip


def radius_m(t: float, r_end_ft: float) -> float:
    f = min(max((t - RAMP_S[0]) / (RAMP_S[1] - RAMP_S[0]), 0.0), 1.0)
    return (R0_FT + (r_end_ft - R0_FT) * f) * FT


def morph(vehicle, r_end_ft: float, engine: bool, stop_s: float) -> dict[str, np.ndarray]:
    f = Flight(vehicle, {"trim.airspeed": 40.0 * KT}, {"engine.enabled": engine})
    f.s.exitInitializationMode()
    rows = [f.real(NAMES)]
    times = [0.0]
    for _ in range(round(stop_s / H_S)):
        f.step(H_S, radius_m(f.t + H_S, r_end_ft))
        rows.append(f.real(NAMES))
        times.append(f.t)
    f.free()
    data = np.array(rows)
    out = {n: data[:, i] for i, n in enumerate(NAMES)}
    out["time"] = np.array(times)
    return out


@pytest.fixture(scope="module")
def held(vehicle):
    """Retraction and extension with the rotor speed held."""
    return {r: morph(vehicle, r, engine=False, stop_s=3.0) for r in (22.8, 31.5)}


def at(run: dict, name: str, t: float) -> float:
    return float(run[name][round(t / H_S)])


def air_speed_ratio(run: dict, t: float) -> float:
    """The blades' speed through the air at t over the start's: (Omega - r) / (Omega0 - r0)."""
    return (at(run, "rotor.omega", t) - at(run, "body.r", t)) / (
        run["rotor.omega"][0] - run["body.r"][0]
    )


def test_retraction_loses_thrust_and_the_aircraft_descends(held) -> None:
    r = held[22.8]
    t0 = r["rotor.thrust"][0]
    # At a fixed collective and inflow ratio the thrust goes as the blade speed squared: the
    # thrust the span gives at the trim's blade speed (the yaw from the sliding section's torque
    # raises the blade speed by 0.3 % at 1 s and 0.55 % at 2 s).
    for t in (1.0, 2.0):
        assert at(r, "rotor.thrust", t) / air_speed_ratio(r, t) ** 2 < t0, t
    # Starts to descend: 0.040 m below the trim and sinking at 0.058 m/s at 2 s (measured); a
    # climb or a hold would be a sign error. Not later: by 2 s the airframe yaws at 8.5 deg/s
    # (module doc), the sideslip that builds with it changes the frozen-stick aircraft's response
    # (it climbs from 3.5 s), so what follows is no longer the span's effect alone.
    assert at(r, "altitude", 2.0) < r["altitude"][0] - 0.02
    assert at(r, "groundSpeed.vertical", 2.0) < 0.0


def test_extension_loses_less_thrust_initially(held) -> None:
    ret, ext = held[22.8], held[31.5]
    t0 = ret["rotor.thrust"][0]
    assert ext["rotor.thrust"][0] == t0  # the same trim
    loss_ret = t0 - at(ret, "rotor.thrust", 1.0)
    loss_ext = t0 - at(ext, "rotor.thrust", 1.0)
    # At held rotor speed the larger disk even gains thrust at first.
    assert loss_ext < loss_ret
    assert loss_ext < 0.0 < loss_ret


@pytest.mark.parametrize("r_end_ft", [22.8, 31.5])
def test_profile_power_scales_as_radius_to_the_fourth(held, r_end_ft: float) -> None:
    # Closed form: P0 = (sigma Cd0 / 8) rho A (Omega R)^3 (1 + 4.65 mu^2) with sigma A = N c R,
    # so at fixed Omega P0 ~ R^4 (the advance-ratio term changes it by < 1 % here). The band
    # [3, 5] allows for the sliding section's smaller chord and the section drag changing with
    # the local angle of attack and Mach number; a wrong power or radius wiring falls far
    # outside (R^2 or R^3 scaling from a missing tip-speed or area term).
    # Omega in the closed form is the blades' speed through the air, the shaft's less the
    # airframe's yaw rate (module doc): its cube is taken out before the radius exponent.
    r = held[r_end_ft]
    t = 1.0
    power_ratio = at(r, "rotor.power.profile", t) / r["rotor.power.profile"][0]
    exponent = math.log(power_ratio / air_speed_ratio(r, t) ** 3) / math.log(
        at(r, "rotor.radiusActual", t) / r["rotor.radiusActual"][0]
    )
    assert 3.0 < exponent < 5.0, exponent


def test_retraction_at_held_speed_and_frozen_collective_lowers_torque(held) -> None:
    # With the collective frozen the smaller rotor does less work: profile power falls as R^4
    # and induced power barely changes at 40 kt, so the torque falls (it rises in the closed
    # loop, where the collective is raised to recover the lost thrust).
    r = held[22.8]
    assert at(r, "rotor.torque", 1.0) < r["rotor.torque"][0]
    assert np.all(r["rotor.omega"] == r["rotor.omega"][0])


@pytest.mark.parametrize("r_end_ft,sign", [(22.8, 1.0), (31.5, -1.0)])
def test_a_free_rotor_spins_up_on_retraction(vehicle, r_end_ft: float, sign: float) -> None:
    # Engine integrated, throttle frozen, no governor: the blade polar inertia changes with the
    # span and the drive train keeps its angular momentum (I Omega), so the rotor speeds up on
    # retraction and slows down on extension.
    r = morph(vehicle, r_end_ft, engine=True, stop_s=1.5)
    omega = r["rotor.omega"]
    assert omega[0] == pytest.approx(27.0, abs=1e-9)
    assert sign * (omega[-1] - omega[0]) > 0.5, omega[-1]
