"""The scenario catalogue: one SSP parameter set per scenario, described from its own values."""

from __future__ import annotations

from dataclasses import dataclass

from spanmorph_runner.ssp import SspSystem
from spanmorph_runner.units import FT_PER_M, KT_PER_MPS

COMPENSATORS = {1: "PI", 2: "PII"}


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    airspeed_kt: float
    initial_radius_ft: float
    target_radius_ft: float
    target_radius_m: float
    start_s: float
    duration_s: float
    compensator: str

    @property
    def morph(self) -> str:
        return "retract" if self.target_radius_ft < self.initial_radius_ft else "extend"

    @property
    def end_s(self) -> float:
        return self.start_s + self.duration_s


def scenarios(system: SspSystem) -> dict[str, Scenario]:
    out = {}
    for name, comps in system.parameter_sets.items():
        veh, fcs, act = (
            comps.get("vehicle", {}),
            comps.get("controller", {}),
            comps.get("actuator", {}),
        )
        out[name] = Scenario(
            name=name,
            description=system.set_descriptions.get(name, ""),
            airspeed_kt=veh.get("trim.airspeed", 0.0) * KT_PER_MPS,
            initial_radius_ft=act.get("profile.initialRadius", 0.0) * FT_PER_M,
            target_radius_ft=act.get("profile.targetRadius", 0.0) * FT_PER_M,
            target_radius_m=act.get("profile.targetRadius", 0.0),
            start_s=act.get("profile.startTime", 0.0),
            duration_s=act.get("profile.duration", 0.0),
            compensator=COMPENSATORS.get(fcs.get("heave.compensator", 2), "?"),
        )
    return out
