"""The actuator's radius profile in closed form, independent of the FMU's code.

R(t) = R0 + (R1 - R0) f(s), s = clamp((t - t0) / T, 0, 1), f(s) = s (shape 1, linear) or
(1 - cos(pi s)) / 2 (shape 2, smooth). A zero duration is a step at t0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

SHAPE_LINEAR = 1
SHAPE_SMOOTH = 2


@dataclass(frozen=True)
class Profile:
    initial_radius_m: float = 8.16864
    target_radius_m: float = 6.94944
    start_time_s: float = 30.0
    duration_s: float = 60.0
    shape: int = SHAPE_SMOOTH

    @classmethod
    def from_parameters(cls, params: dict) -> Profile:
        """From FMU parameter names (`profile.*`); missing names keep the spec's start values."""
        d = cls()
        return cls(
            initial_radius_m=float(params.get("profile.initialRadius", d.initial_radius_m)),
            target_radius_m=float(params.get("profile.targetRadius", d.target_radius_m)),
            start_time_s=float(params.get("profile.startTime", d.start_time_s)),
            duration_s=float(params.get("profile.duration", d.duration_s)),
            shape=int(params.get("profile.shape", d.shape)),
        )

    def progress(self, t_s: float) -> float:
        if self.duration_s <= 0.0:
            return 1.0 if t_s >= self.start_time_s else 0.0
        return min(max((t_s - self.start_time_s) / self.duration_s, 0.0), 1.0)

    def radius_m(self, t_s: float) -> float:
        s = self.progress(t_s)
        f = s if self.shape == SHAPE_LINEAR else (1.0 - math.cos(math.pi * s)) / 2.0
        return self.initial_radius_m + (self.target_radius_m - self.initial_radius_m) * f

    def peak_rate_m_per_s(self) -> float:
        """Largest |dR/dt| of the profile: the mean rate, times pi/2 for the smooth shape."""
        if self.duration_s <= 0.0:
            return math.inf
        mean = abs(self.target_radius_m - self.initial_radius_m) / self.duration_s
        return mean if self.shape == SHAPE_LINEAR else mean * math.pi / 2.0

    def peak_acceleration_m_per_s2(self) -> float:
        """Largest |d2R/dt2| away from the linear ramp's corners: |dR| pi^2 / (2 T^2) (smooth)."""
        if self.shape == SHAPE_LINEAR or self.duration_s <= 0.0:
            return 0.0
        dr = abs(self.target_radius_m - self.initial_radius_m)
        return dr * math.pi**2 / (2.0 * self.duration_s**2)


def rate_limited_linear_radius_m(profile: Profile, rate_m_per_s: float, t_s: float) -> float:
    """Closed form of a linear ramp seen through a rate limit slower than the ramp itself: the
    output leaves R0 at t0 at exactly the limit rate and stops on R1 (the command leads throughout,
    so the limit is active from the first step until the target is reached)."""
    assert profile.shape == SHAPE_LINEAR and rate_m_per_s < profile.peak_rate_m_per_s()
    r0, r1 = profile.initial_radius_m, profile.target_radius_m
    travelled = rate_m_per_s * max(t_s - profile.start_time_s, 0.0)
    if r1 < r0:
        return max(r1, r0 - travelled)
    return min(r1, r0 + travelled)
