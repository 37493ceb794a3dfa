"""What the aircraft was at when it left controlled flight, read from the vehicle's outputs: the
physical limits a departure message (`departure.py`) and the acceptance grid's table name beside
the bound that was crossed, which is only the last symptom (a rotor-speed bound crossed because
the engines could not carry a stalled rotor says nothing of the stall).

Two limits:
- **rotor stall, the rotor past its maximum thrust**: after the highest thrust coefficient of the
  flight so far, the blade collective rose by more than `THETA0_RISE_RAD` while the thrust
  coefficient fell by more than `CT_FALL` of that peak and the aircraft sank faster than it did at
  the peak: more collective, less thrust, the heave control reversed. The thrust coefficient
  C_T = T / (rho pi R^2 (Omega R)^2) takes out the rotor speed, the air and the radius, so a
  drooping or retracting rotor is not mistaken for a stalled one; the sink rate keeps out a climb,
  where C_T also falls back from its peak with the collective up. Each signal is a mean over the
  last revolution (the 4/rev blade passage).
- **power, the throttle at its full stop**: with the power the drive train takes (load torque
  times rotor speed) and what the engines give.

A limit is named only where every signal it needs was recorded (a flight without the controller
has no throttle column: no power clause).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from spanmorph_runner.units import DEG_PER_RAD, FPM_PER_MPS, HP_PER_W

SIGNALS = {
    "ct": "vehicle.rotor.ct",
    "theta0": "vehicle.rotor.theta0",
    "vz": "vehicle.groundSpeed.vertical",
    "omega": "vehicle.rotor.omega",
    "throttle": "controller.throttle",
    "engine_power": "vehicle.engine.power",
    "load_torque": "vehicle.drivetrain.loadTorque",
}

# Why these (revolution means): in the 16 study flights and the passing 60 kt retractions to
# 22.8 ft (18,300 lb) C_T falls at most 0.9 % below its peak so far with the collective at most
# 0.05 deg above its value there (an extension lowers C_T by half, as (R_end / R_start)^4, with the
# collective down); the stalled rotors of the 60 kt / 20,000 lb retractions fell 4.9 and 4.7 %
# below their peaks with the collective 6.2 and 6.1 deg above. 1 deg is about 6 % of stick.
THETA0_RISE_RAD = math.radians(1.0)
CT_FALL = 0.02
# The throttle's full stop, %.
FULL_THROTTLE_PCT = 100.0


def _revolution_mean(x: np.ndarray, n: int) -> np.ndarray:
    """Mean of the last `n` rows at each row from row n-1 on (len(x) - n + 1 values)."""
    return np.convolve(x, np.full(n, 1.0 / n), mode="valid")


@dataclass(frozen=True)
class RotorStall:
    """The first row where the criteria hold and the peak they are measured from; the largest
    fall of C_T below that peak up to the last row given, and the collective and vertical speed
    there."""

    time_s: float
    peak_time_s: float
    peak_ct: float
    peak_theta0_rad: float
    peak_vz_m_per_s: float
    largest_fall: float
    last_theta0_rad: float
    last_vz_m_per_s: float

    def describe(self) -> str:
        sink = lambda vz: max(0.0, -vz) * FPM_PER_MPS  # noqa: E731
        return (
            f"rotor stall (more collective, less thrust) from t = {self.time_s:.1f} s: past the "
            f"thrust coefficient's peak ({self.peak_ct:.5f} at t = {self.peak_time_s:.1f} s, blade "
            f"collective {self.peak_theta0_rad * DEG_PER_RAD:.1f} deg) the collective rose to "
            f"{self.last_theta0_rad * DEG_PER_RAD:.1f} deg while the thrust coefficient fell by up "
            f"to {100.0 * self.largest_fall:.1f} % and the sink rate grew "
            f"{sink(self.peak_vz_m_per_s):.0f} -> {sink(self.last_vz_m_per_s):.0f} ft/min"
        )


def rotor_stall(time_s: np.ndarray, s: dict[str, np.ndarray]) -> RotorStall | None:
    """The rotor past its maximum thrust (module docs), or None; `s` by the keys of SIGNALS."""
    if not all(k in s for k in ("ct", "theta0", "vz", "omega")) or len(time_s) < 2:
        return None
    dt = float(time_s[1] - time_s[0])
    n = max(1, round(2.0 * math.pi / float(s["omega"][0]) / dt))
    if len(time_s) <= n:
        return None
    ct, th, vz = (_revolution_mean(s[k], n) for k in ("ct", "theta0", "vz"))
    peak = np.maximum.accumulate(ct)
    at_peak = np.maximum.accumulate(np.where(ct >= peak, np.arange(ct.size), 0))
    hit = (ct < (1.0 - CT_FALL) * peak) & (th - th[at_peak] > THETA0_RISE_RAD) & (vz < vz[at_peak])
    if not hit.any():
        return None
    j = int(np.argmax(hit))
    p = int(at_peak[j])
    return RotorStall(
        float(time_s[j + n - 1]),
        float(time_s[p + n - 1]),
        float(ct[p]),
        float(th[p]),
        float(vz[p]),
        float(1.0 - ct[j:].min() / ct[p]),
        float(th[-1]),
        float(vz[-1]),
    )


@dataclass(frozen=True)
class FullThrottle:
    """The throttle at its full stop from `time_s` to the last row, and the powers there."""

    time_s: float
    load_power_w: float
    engine_power_w: float

    def describe(self) -> str:
        return (
            f"throttle at full from t = {self.time_s:.1f} s: the drive train takes "
            f"{self.load_power_w * HP_PER_W:,.0f} hp, the engines give "
            f"{self.engine_power_w * HP_PER_W:,.0f} hp"
        )


def full_throttle(time_s: np.ndarray, s: dict[str, np.ndarray]) -> FullThrottle | None:
    """The throttle at its full stop at the last row (since the start of that stretch), or None."""
    if not all(k in s for k in ("throttle", "engine_power", "load_torque", "omega")):
        return None
    full = s["throttle"] >= FULL_THROTTLE_PCT
    if not full.size or not full[-1]:
        return None
    below = np.flatnonzero(~full)
    first = int(below[-1]) + 1 if below.size else 0
    return FullThrottle(
        float(time_s[first]),
        float(s["load_torque"][-1] * s["omega"][-1]),
        float(s["engine_power"][-1]),
    )


def explain(time_s: np.ndarray, s: dict[str, np.ndarray]) -> str:
    """The limits the aircraft was at by the last row, "; "-joined ("" when none)."""
    found = [rotor_stall(time_s, s), full_throttle(time_s, s)]
    return "; ".join(f.describe() for f in found if f is not None)


def signals_of(names: dict[str, int], values: np.ndarray) -> dict[str, np.ndarray]:
    """The diagnosis signals among recorded columns (`names`: column name -> index)."""
    return {k: values[:, names[v]] for k, v in SIGNALS.items() if v in names}


def first_limits(time_s: np.ndarray, s: dict[str, np.ndarray]) -> str:
    """When the aircraft first reached each limit over the whole flight, in short ("" when
    never): for a table, where the flight was not stopped at its departure."""
    found = []
    stall = rotor_stall(time_s, s)
    if stall is not None:
        found.append(
            f"rotor stall from t = {stall.time_s:.1f} s (thrust coefficient's peak at "
            f"t = {stall.peak_time_s:.1f} s)"
        )
    if "throttle" in s:
        full = np.flatnonzero(s["throttle"] >= FULL_THROTTLE_PCT)
        if full.size:
            found.append(f"throttle at full from t = {time_s[full[0]]:.1f} s")
    return "; ".join(found)
