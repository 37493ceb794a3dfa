"""What a flight is made of: the FMUs' parameter values (SI) of a scenario file, the signals the
runner drives (pilot inputs, a radius table), the departure bounds, the system to fly (without the
controller when it is off), and the description the summary reports. Also the checks a scenario
needs the FMUs for (made before anything is instantiated): gain names and types, a turbulence
component, the controller's model parameter.

A flight comes from a scenario file (`from_file`) or from a parameter set of the SSP as it is
(`from_set`: an edited `.ssv`, or an SSP of one's own).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from spanmorph_runner import inputs, pilot
from spanmorph_runner.scenario_file import Problem, ScenarioError, describe
from spanmorph_runner.scenario_schema import Limits, PilotInput, ScenarioFile
from spanmorph_runner.scenarios import Scenario, scenarios
from spanmorph_runner.ssp import SspSystem
from spanmorph_runner.units import to_si, unit_of

# controller.model -> the controller FMU's parameter and value: the Integer `model.inversion`
# (1 scheduled over airspeed, 2 the study's 40 kt model, 3 its hover model; docs/controller.md).
CONTROLLER_MODELS = {
    "scheduled": ("model.inversion", 1),
    "study-40kt": ("model.inversion", 2),
    "study-hover": ("model.inversion", 3),
}
HEAVE = {"pi": 1, "pii": 2}  # heave.compensator
MORPH_SHAPES = {"linear": 1, "smooth": 2}  # profile.shape
TURBULENCE_LEVELS = {"light": 1, "moderate": 2, "severe": 3}  # turbulence.intensity (0: custom)
GUST_AXES = {"north": 1, "east": 2, "down": 3}  # gust.axis
# Controller parameters set by a named key, not through controller.set.
NAMED_CONTROLLER = {
    "heave.compensator": "controller.heave",
    "model.file": "controller.model",
    "model.inversion": "controller.model",
    "outerLoop.enabled": "controller.outer_loop",
}
# Keys that are one parameter each: dotted key -> (component, variable); unit from the key name.
DIRECT = {
    "flight.airspeed_kt": ("vehicle", "trim.airspeed"),
    "flight.altitude_ft": ("vehicle", "trim.altitude"),
    "flight.gross_weight_lb": ("vehicle", "mass.grossWeight"),
    "flight.heading_deg": ("vehicle", "trim.heading"),
    "flight.cg_station_in": ("vehicle", "mass.cg.station"),
    "flight.temperature_offset_k": ("vehicle", "environment.temperatureOffset"),
    "turbulence.seed": ("turbulence", "turbulence.seed"),
    "turbulence.wind_at_20ft_kt": ("turbulence", "turbulence.windAt20ft"),
    "turbulence.sigma_u_ft_per_s": ("turbulence", "turbulence.sigma.u"),
    "turbulence.sigma_v_ft_per_s": ("turbulence", "turbulence.sigma.v"),
    "turbulence.sigma_w_ft_per_s": ("turbulence", "turbulence.sigma.w"),
    "turbulence.length_u_ft": ("turbulence", "turbulence.length.u"),
    "turbulence.length_v_ft": ("turbulence", "turbulence.length.v"),
    "turbulence.length_w_ft": ("turbulence", "turbulence.length.w"),
    "turbulence.ramp_s": ("turbulence", "turbulence.rampTime"),
    "gust.amplitude_ft_per_s": ("turbulence", "gust.amplitude"),
    "gust.length_ft": ("turbulence", "gust.length"),
    "gust.start_s": ("turbulence", "gust.startTime"),
}
# Integer and Boolean outputs recorded beside the Real ones when the FMUs have them.
HEALTH = ("controller.health.ok", "controller.health.code")


class Values:
    """Parameter values by component, each remembering the scenario key it came from."""

    def __init__(self):
        self.by_component: dict[str, dict[str, object]] = {}
        self.origin: dict[tuple[str, str], str] = {}

    def put(self, key: str, component: str, variable: str, value) -> None:
        self.by_component.setdefault(component, {})[variable] = value
        self.origin[(component, variable)] = key


def _si(sc: ScenarioFile, dotted: str) -> float | int:
    """A key's value in SI (converted by its unit suffix; a count such as the seed as it is)."""
    section, _, name = dotted.partition(".")
    value = getattr(getattr(sc, section), name)
    unit = unit_of(name)
    return value if unit is None else to_si(value, unit)


def parameter_values(sc: ScenarioFile) -> Values:
    """The FMUs' parameter values (SI) of a scenario. A key the file leaves out sets nothing (the
    FMU's start value holds: the schema's defaults are those, a test checks it), except the morph,
    which is always complete (the actuator's own defaults are a retraction) and the heave
    compensator."""
    v = Values()

    def direct(dotted: str) -> None:
        if sc.has(dotted):
            comp, var = DIRECT[dotted]
            v.put(dotted, comp, var, _si(sc, dotted))

    m = sc.morph
    table = m.table
    r0_ft = table[0][1] if table else m.from_ft
    r0_key = "morph.table" if table else "morph.from_ft"
    # In the order of the shipped parameter sets as they were written by hand.
    direct("flight.airspeed_kt")
    direct("flight.altitude_ft")
    v.put(r0_key, "vehicle", "trim.radius", to_si(r0_ft, "ft"))
    for k in (
        "flight.gross_weight_lb",
        "flight.heading_deg",
        "flight.cg_station_in",
        "flight.temperature_offset_k",
    ):
        direct(k)
    c = sc.controller
    if c.enabled:
        v.put("controller.heave", "controller", "heave.compensator", HEAVE[c.heave])
        if c.model is not None:
            var, value = CONTROLLER_MODELS[c.model]
            v.put("controller.model", "controller", var, value)
        if sc.has("controller.outer_loop"):
            v.put("controller.outer_loop", "controller", "outerLoop.enabled", c.outer_loop)
        for name, value in (c.set or {}).items():
            v.put(f'controller.set."{name}"', "controller", name, value)
    if table:
        v.put("morph.table", "actuator", "profile.initialRadius", to_si(r0_ft, "ft"))
        v.put("morph.table", "actuator", "command.useExternal", True)
    else:
        to_ft = m.to_ft if m.to_ft is not None else m.from_ft
        v.put("morph.from_ft", "actuator", "profile.initialRadius", to_si(m.from_ft, "ft"))
        v.put("morph.to_ft", "actuator", "profile.targetRadius", to_si(to_ft, "ft"))
        v.put("morph.start_s", "actuator", "profile.startTime", float(m.start_s))
        v.put("morph.duration_s", "actuator", "profile.duration", float(m.duration_s))
        v.put("morph.shape", "actuator", "profile.shape", MORPH_SHAPES[m.shape])
    _turbulence(sc, v, direct)
    return v


def _turbulence(sc: ScenarioFile, v: Values, direct) -> None:
    t = sc.turbulence
    if t.level is not None and t.level != "none":
        v.put("turbulence.level", "turbulence", "turbulence.intensity", TURBULENCE_LEVELS[t.level])
        alt_ft = t.altitude_ft if t.altitude_ft is not None else sc.flight.altitude_ft
        v.put("turbulence.altitude_ft", "turbulence", "turbulence.altitude", to_si(alt_ft, "ft"))
    elif sc.has("turbulence.sigma_u_ft_per_s"):
        v.put("turbulence.sigma_u_ft_per_s", "turbulence", "turbulence.intensity", 0)
    for k in DIRECT:
        if k.startswith(("turbulence.", "gust.")):
            direct(k)
    if sc.has("gust.axis"):
        v.put("gust.axis", "turbulence", "gust.axis", GUST_AXES[sc.gust.axis])


def check_against_fmus(
    sc: ScenarioFile, values: Values, system: SspSystem, variables: dict[str, dict]
) -> list[Problem]:
    """What only the system's FMUs can tell: every value names a parameter of a component the
    system has, of the right type and within its bounds."""
    out: list[Problem] = []
    if sc.wants_turbulence and "turbulence" not in system.components:
        first = min(k for k in sc.given if k.startswith(("turbulence.", "gust.")))
        out.append(
            Problem(
                first,
                f"{system.path.name} has no turbulence component (components: "
                f"{', '.join(system.components)}): no turbulence or gust can be flown with it",
            )
        )
    for comp, params in values.by_component.items():
        if comp == "turbulence" and "turbulence" not in system.components:
            continue
        md = variables.get(comp)
        for var, value in params.items():
            key = values.origin[(comp, var)]
            reason = _parameter_problem(md, comp, var, value)
            if reason is None and comp == "controller" and key.startswith("controller.set"):
                if var in NAMED_CONTROLLER:
                    reason = f"set it with {NAMED_CONTROLLER[var]}"
            if reason is not None:
                if key == "controller.model":
                    reason += f" (controller.model = {sc.controller.model!r})"
                out.append(Problem(key, reason))
    return out


def _parameter_problem(md: dict | None, comp: str, var: str, value) -> str | None:
    if md is None:
        return f"the system has no {comp} component"
    v = md.get(var)
    if v is None:
        close = [n for n in md if n.lower() == var.lower()]
        hint = f" (did you mean {close[0]}?)" if close else ""
        return f"the {comp} FMU has no variable {var}{hint}"
    if v.causality != "parameter":
        return f"{comp}.{var} is an {v.causality}, not a parameter"
    kinds = {
        "Real": (float, int),
        "Integer": (int,),
        "Boolean": (bool,),
        "String": (str,),
        "Enumeration": (int,),
    }[v.type]
    if isinstance(value, bool) != (v.type == "Boolean") or not isinstance(value, kinds):
        return f"{comp}.{var} is {v.type}; {value!r} is not"
    if v.type in ("Real", "Integer"):
        lo = float(v.min) if v.min is not None else None
        hi = float(v.max) if v.max is not None else None
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            return f"{value!r} is outside {comp}.{var}'s range {v.min} to {v.max}"
    return None


@dataclass(frozen=True)
class FlightPlan:
    name: str
    system: SspSystem  # holding the one parameter set `name`
    scenario: Scenario
    duration_s: float
    limits: Limits
    pilot: tuple[PilotInput, ...] = ()
    radius_table_m: tuple[tuple[float, float], ...] = ()
    controller_in_loop: bool = True
    ground_speeds_held: bool = True
    source: str = ""

    @property
    def values(self) -> dict[str, dict]:
        return self.system.parameter_sets[self.name]

    def signals(self, t_s: np.ndarray, trim_sticks: dict[str, float] | None) -> dict:
        out = pilot.signals(self.pilot, t_s, None if self.controller_in_loop else trim_sticks)
        if self.radius_table_m:
            times, radii = zip(*self.radius_table_m, strict=True)
            out["actuator.command.radius"] = inputs.table(t_s, list(times), list(radii))
        return out


def _descriptor(sc: ScenarioFile, name: str, description: str) -> Scenario:
    m = sc.morph
    if m.table:
        r = [p[1] for p in m.table]
        t = [p[0] for p in m.table]
        moving = [i for i in range(1, len(r)) if r[i] != r[i - 1]]
        start = t[moving[0] - 1] if moving else 0.0
        end = t[moving[-1]] if moving else 0.0
        r0, r1 = r[0], r[-1]
    else:
        r0, r1 = m.from_ft, m.to_ft if m.to_ft is not None else m.from_ft
        start, end = (m.start_s, m.start_s + m.duration_s) if r1 != r0 else (0.0, 0.0)
    return Scenario(
        name=name,
        description=description,
        airspeed_kt=sc.flight.airspeed_kt,
        initial_radius_ft=r0,
        target_radius_ft=r1,
        target_radius_m=to_si(r1, "ft"),
        start_s=start,
        duration_s=end - start,
        compensator=sc.controller.heave.upper() if sc.controller.enabled else "off",
        gross_weight_lb=sc.flight.gross_weight_lb,
        altitude_ft=sc.flight.altitude_ft,
        temperature_offset_k=sc.flight.temperature_offset_k,
        cg_station_in=sc.flight.cg_station_in,
    )


def from_file(
    sc: ScenarioFile, system: SspSystem, variables: dict[str, dict], name: str | None = None
) -> FlightPlan:
    """The flight of a checked scenario file through `system` (`variables`: its FMUs' model
    variables, `cosim.model_variables`); raises ScenarioError for what the FMUs refuse."""
    values = parameter_values(sc)
    problems = check_against_fmus(sc, values, system, variables)
    if problems:
        raise ScenarioError(sc.source, problems)
    name = name or sc.name
    description = sc.description or describe(sc)
    components, connections = system.components, system.connections
    if not sc.controller.enabled:
        components = {k: v for k, v in components.items() if k != "controller"}
        connections = [
            c for c in connections if "controller" not in (c.start_component, c.end_component)
        ]
    flown = dataclasses.replace(
        system,
        components=components,
        connections=connections,
        parameter_sets={name: values.by_component},
        set_descriptions={name: description},
    )
    return FlightPlan(
        name=name,
        system=flown,
        scenario=_descriptor(sc, name, description),
        duration_s=sc.duration_s,
        limits=sc.limits,
        pilot=sc.pilot,
        radius_table_m=tuple((t, to_si(r, "ft")) for t, r in (sc.morph.table or ())),
        controller_in_loop=sc.controller.enabled,
        ground_speeds_held=sc.controller.enabled and sc.controller.outer_loop,
        source=str(sc.source),
    )


def from_set(system: SspSystem, name: str) -> FlightPlan:
    """The flight of one of the SSP's parameter sets as it stands, with the default bounds."""
    fcs = system.parameter_sets[name].get("controller", {})
    flown = dataclasses.replace(
        system,
        parameter_sets={name: system.parameter_sets[name]},
        set_descriptions={name: system.set_descriptions.get(name, "")},
    )
    return FlightPlan(
        name=name,
        system=flown,
        scenario=scenarios(system)[name],
        duration_s=system.stop_time_s or 180.0,
        limits=Limits(),
        controller_in_loop="controller" in system.components,
        ground_speeds_held="controller" in system.components and fcs.get("outerLoop.enabled", True),
        source=f"{system.path.name}, parameter set {name}",
    )
