"""Departure detection while a flight is flown: the first row where the aircraft is beyond one of
the scenario's bounds (`limits.*`) stops the flight, with the cause and the time.

Each error is measured from what was commanded, so that a pilot's manoeuvre is not a departure:
the commanded altitude is the trim altitude, climbing at the trim's rate, plus the integral of the
controller's vertical-speed reference (its filtered pilot command), the commanded heading the trim
heading plus the integral of its yaw-rate reference, the commanded ground speeds the trim ones plus
its ground-speed references. The trim's ground speeds are those of the vehicle's trim outputs (what
the controller holds), not the first row's: a wind at t = 0 carries the aircraft with it from the
start, and the first row's vertical speed taken as a commanded climb would read a level flight in an
up-gust as a departure.
Without the controller in the loop the altitude and heading references are the trim values, and
the ground speeds, which nothing holds then (nor with the outer loop off), are not checked. Bank
and pitch are absolute; the rotor speed is measured from its trim value. A non-finite output of the
vehicle is a departure too.

The message names the bound crossed, and after it the physical limits the aircraft was at by then
(`diagnosis.py`: a stalled rotor, the throttle at its full stop), which are the cause where the
bound is only the last symptom.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from spanmorph_runner import diagnosis
from spanmorph_runner.cosim import Column, Stop
from spanmorph_runner.scenario_schema import Limits
from spanmorph_runner.units import DEG_PER_RAD, FT_PER_M, KT_PER_MPS, to_si

VEHICLE = {
    "h": "vehicle.altitude",
    "phi": "vehicle.euler.phi",
    "theta": "vehicle.euler.theta",
    "psi": "vehicle.euler.psi",
    "omega": "vehicle.rotor.omega",
    "vx": "vehicle.groundSpeed.longitudinal",
    "vy": "vehicle.groundSpeed.lateral",
    "vz": "vehicle.groundSpeed.vertical",
}
# The vehicle's trim outputs, which give the trim's ground speeds (absent: the first row's).
TRIM = {
    "u": "vehicle.trim.body.u",
    "v": "vehicle.trim.body.v",
    "w": "vehicle.trim.body.w",
    "phi": "vehicle.trim.phi",
    "theta": "vehicle.trim.theta",
}
REFERENCES = {
    "ref_vz": "controller.reference.verticalSpeed",
    "ref_r": "controller.reference.yawRate",
    "ref_vx": "controller.reference.groundSpeed.longitudinal",
    "ref_vy": "controller.reference.groundSpeed.lateral",
}


def heading_frame_velocity(u, v, w, phi, theta) -> tuple[float, float, float]:
    """Ground speed along the heading, to its right and up, m/s, of the body-axis velocity
    (u, v, w) at the attitude (phi, theta): as the controller's `heading_frame_velocity`."""
    sp, cp, st, ct = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
    vx = ct * u + st * sp * v + st * cp * w
    vy = cp * v - sp * w
    vz_down = -st * u + ct * sp * v + ct * cp * w
    return vx, vy, -vz_down


@dataclass(frozen=True)
class Bounds:
    """The limits in SI (inf: not checked)."""

    altitude_loss_m: float
    bank_rad: float
    pitch_rad: float
    rotor_speed_fraction: float
    ground_speed_error_m_per_s: float
    heading_error_rad: float

    @classmethod
    def of(cls, limits: Limits) -> Bounds:
        return cls(
            to_si(limits.altitude_loss_ft, "ft"),
            to_si(limits.bank_deg, "deg"),
            to_si(limits.pitch_deg, "deg"),
            limits.rotor_speed_pct / 100.0,
            to_si(limits.ground_speed_error_kt, "kt"),
            to_si(limits.heading_error_deg, "deg"),
        )


# The checks, in the order of the rows of `DepartureMonitor._errors`: cause, factor from SI to the
# unit of the message, that unit.
CHECKS = [
    ("altitude loss", FT_PER_M, "ft below the commanded altitude"),
    ("bank angle", DEG_PER_RAD, "deg"),
    ("pitch attitude", DEG_PER_RAD, "deg"),
    ("rotor speed", 100.0, "% off its trim value"),
    ("heading error", DEG_PER_RAD, "deg"),
    ("longitudinal ground-speed error", KT_PER_MPS, "kt off the commanded"),
    ("lateral ground-speed error", KT_PER_MPS, "kt off the commanded"),
]


class DepartureMonitor:
    """`cosim.Monitor` of the departure bounds (see the module docs). A check is a few array
    operations: the errors of every new row against the bounds at once, the message only for a
    departure."""

    def __init__(self, limits: Limits, ground_speeds_held: bool = True):
        b = Bounds.of(limits)
        gs = b.ground_speed_error_m_per_s if ground_speeds_held else math.inf
        self.bounds = np.array(
            [
                b.altitude_loss_m,
                b.bank_rad,
                b.pitch_rad,
                b.rotor_speed_fraction,
                b.heading_error_rad,
                gs,
                gs,
            ]
        )[:, None]

    def bind(self, columns: list[Column]) -> None:
        names = {c.name: i for i, c in enumerate(columns)}
        self.i = {k: names[v] for k, v in VEHICLE.items()}
        self.ref = {k: names[v] for k, v in REFERENCES.items() if v in names}
        self.trim = (
            {k: names[v] for k, v in TRIM.items()} if set(TRIM.values()) <= names.keys() else None
        )
        self.vehicle_columns = [i for i, c in enumerate(columns) if c.component == "vehicle"]
        self.names = names
        # Running integrals of the vertical-speed and yaw-rate references up to the last row.
        self.int_vz = self.int_r = 0.0

    def _integral(self, time_s, values, i0: int, i1: int, key: str, carry: float):
        """Trapezoidal integral of a reference from t = 0 to each row of i0..i1-1 (i0 >= 1:
        row 0 is the initial state), and the new carry (its value at row i1-1)."""
        if key not in self.ref:
            return 0.0, 0.0
        y = values[i0 - 1 : i1, self.ref[key]]
        out = carry + np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(time_s[i0 - 1 : i1]))
        return out, float(out[-1])

    def _trim_ground_speeds(self, first: np.ndarray) -> dict[str, float]:
        """The trim's ground speeds "vx", "vy", "vz" (m/s): of the trim outputs where recorded,
        else the first row's."""
        if self.trim is None:
            return {k: float(first[self.i[k]]) for k in ("vx", "vy", "vz")}
        vx, vy, vz = heading_frame_velocity(*(float(first[self.trim[k]]) for k in TRIM))
        return {"vx": vx, "vy": vy, "vz": vz}

    def _errors(self, time_s, values, i0: int, i1: int) -> np.ndarray:
        """(len(CHECKS), rows): each measure of CHECKS at rows i0..i1-1, SI."""
        i, r = self.i, self.ref
        rows = values[i0:i1]
        first = values[0]
        trim = self._trim_ground_speeds(first)
        int_vz, self.int_vz = self._integral(time_s, values, i0, i1, "ref_vz", self.int_vz)
        int_r, self.int_r = self._integral(time_s, values, i0, i1, "ref_r", self.int_r)
        e = np.empty((len(CHECKS), i1 - i0))
        e[0] = first[i["h"]] + trim["vz"] * time_s[i0:i1] + int_vz - rows[:, i["h"]]
        e[1] = np.abs(rows[:, i["phi"]])
        e[2] = np.abs(rows[:, i["theta"]])
        e[3] = np.abs(rows[:, i["omega"]] / first[i["omega"]] - 1.0)
        dpsi = rows[:, i["psi"]] - (first[i["psi"]] + int_r)
        e[4] = np.abs(np.remainder(dpsi + math.pi, 2.0 * math.pi) - math.pi)
        for row, key in ((5, "vx"), (6, "vy")):
            commanded = trim[key] + (rows[:, r[f"ref_{key}"]] if f"ref_{key}" in r else 0.0)
            e[row] = np.abs(rows[:, i[key]] - commanded)
        return e

    def check(self, time_s: np.ndarray, values: np.ndarray, i0: int, i1: int) -> Stop | None:
        e = self._errors(time_s, values, i0, i1)
        over = e > self.bounds
        finite = np.isfinite(values[i0:i1, self.vehicle_columns]).all(axis=1)
        if not over.any() and finite.all():
            return None
        # The first row beyond a bound (or not finite), and the first bound there.
        k = int(np.argmax(over.any(axis=0) | ~finite))
        t = float(time_s[i0 + k])
        if not finite[k]:
            reason = "non-finite vehicle output"
        else:
            j = int(np.argmax(over[:, k]))
            cause, to_paper, unit = CHECKS[j]
            bound = float(self.bounds[j, 0])
            reason = f"{cause} {e[j, k] * to_paper:.1f} {unit} (bound {bound * to_paper:g})"
        reason = f"{reason} at t = {t:.2f} s"
        rows = slice(0, i0 + k + 1)
        limits = diagnosis.explain(time_s[rows], diagnosis.signals_of(self.names, values[rows]))
        return Stop(t, "departure", f"{reason}; {limits}" if limits else reason)
