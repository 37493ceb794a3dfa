"""The scenario file's schema: one dataclass per TOML table, one field per key with its default,
meaning, bounds and command-line flag in the field's metadata; the unit is the key name's suffix
(`airspeed_kt`, `start_s`, converted by `units.to_si`). `key_table_markdown` writes the key table
of docs/scenarios.md from the same fields.

Why dataclasses and not pydantic: the schema is small, the refusals must carry the file and key in
the runner's one-line form with a "did you mean", and the same metadata writes the documentation;
pydantic would add a dependency to every master's environment and its messages would still need
rewriting.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from spanmorph_runner.units import unit_of

# Flight envelope of the scenarios (issue 10): beyond it the vehicle data and the controller's
# schedule are not claimed to hold.
RADIUS_FT = (22.8, 31.5)
INF = math.inf


def key(default, doc: str, lo=None, hi=None, lo_open=False, flag=None, inf_off=False):
    """A scenario key: default, meaning, closed bounds (`lo_open`: lower bound excluded), the
    command-line flag that overrides it, and whether `inf` is allowed (a bound switched off)."""
    meta = {"doc": doc, "lo": lo, "hi": hi, "lo_open": lo_open, "flag": flag, "inf_off": inf_off}
    return field(default=default, metadata=meta)


def bound(default: float, doc: str):
    """A departure bound: positive, `inf` switches it off."""
    return key(default, doc, 0.0, lo_open=True, inf_off=True)


@dataclass(frozen=True)
class Flight:
    airspeed_kt: float = key(
        40.0, "true airspeed of the level-flight trim", 0.0, 140.0, flag="--airspeed-kt"
    )
    gross_weight_lb: float = key(
        18300.0, "gross weight", 14000.0, 22000.0, flag="--gross-weight-lb"
    )
    altitude_ft: float = key(
        200.0, "altitude of the trim (ISA)", 0.0, 10000.0, flag="--altitude-ft"
    )
    heading_deg: float = key(0.0, "heading of the trim", flag="--heading-deg")
    cg_station_in: float = key(358.0, "fuselage station of the c.g.", flag="--cg-station-in")
    temperature_offset_k: float = key(
        0.0, "temperature offset from ISA", -20.0, 20.0, flag="--temperature-offset-k"
    )


@dataclass(frozen=True)
class Morph:
    from_ft: float = key(
        26.8, "rotor radius of the trim and at t = 0", *RADIUS_FT, flag="--morph-from-ft"
    )
    to_ft: float | None = key(
        None, "radius at the end of the morph (absent: no morph)", *RADIUS_FT, flag="--morph-to-ft"
    )
    start_s: float = key(30.0, "time the morph starts", 0.0, flag="--morph-start-s")
    duration_s: float = key(
        60.0, "time the morph takes", 0.0, lo_open=True, flag="--morph-duration-s"
    )
    shape: Literal["smooth", "linear"] = key(
        "smooth", 'radius ramp: "smooth" (1 - cos(pi s))/2 or "linear"', flag="--morph-shape"
    )
    table: tuple[tuple[float, float], ...] | None = key(
        None,
        "[[time_s, radius_ft], ...]: the radius command, linear between points, held after the "
        "last (excludes the other morph keys; the first radius is the trim radius)",
    )


@dataclass(frozen=True)
class Controller:
    enabled: bool = key(
        True, "false: no controller, the sticks at trim plus the pilot's stick inputs"
    )
    heave: Literal["pi", "pii"] = key("pii", 'heave compensator: "pi" or "pii"', flag="--heave")
    model: Literal["scheduled", "study-40kt", "study-hover"] | None = key(
        None,
        'inversion model: "scheduled" over the flight condition, or the study\'s fixed '
        '"study-40kt" / "study-hover" (absent: the controller FMU\'s default)',
        flag="--controller-model",
    )
    outer_loop: bool = key(
        True,
        "false: the pilot's command.phi / command.theta fly the attitudes, ground speeds are free",
    )
    set: dict[str, float | int | bool | str] = key(
        None, 'controller parameters by FMU variable name: `"roll.kp" = 11.0`'
    )


@dataclass(frozen=True)
class Turbulence:
    level: Literal["none", "light", "moderate", "severe"] | None = key(
        None,
        'Dryden intensity of the standard at the altitude: "none", "light", "moderate", '
        '"severe" (or give the six sigmas and lengths)',
        flag="--turbulence",
    )
    seed: int | None = key(
        None, "random seed (absent: the Turbulence FMU's)", 0, 2**31 - 1, flag="--seed"
    )
    altitude_ft: float | None = key(
        None,
        "height above ground for the standard's intensities and scales (absent: "
        "flight.altitude_ft, the ground at sea level)",
        0.0,
    )
    wind_at_20ft_kt: float | None = key(
        None,
        "low-altitude model's wind at 20 ft (absent: the Turbulence FMU's, the intensity's own)",
        0.0,
    )
    sigma_u_ft_per_s: float | None = key(None, "custom intensity, longitudinal", 0.0)
    sigma_v_ft_per_s: float | None = key(None, "custom intensity, lateral", 0.0)
    sigma_w_ft_per_s: float | None = key(None, "custom intensity, vertical", 0.0)
    length_u_ft: float | None = key(None, "custom scale length, longitudinal", 0.0, lo_open=True)
    length_v_ft: float | None = key(None, "custom scale length, lateral", 0.0, lo_open=True)
    length_w_ft: float | None = key(None, "custom scale length, vertical", 0.0, lo_open=True)
    ramp_s: float | None = key(
        None,
        "time over which the turbulence ramps in from calm, (1 - cos(pi t / T)) / 2; 0: "
        "stationary from t = 0 (absent: the Turbulence FMU's, 10 s)",
        0.0,
    )


@dataclass(frozen=True)
class Gust:
    amplitude_ft_per_s: float | None = key(
        None, "peak of the 1 - cos gust, its sign the direction (all four keys needed)"
    )
    length_ft: float | None = key(
        None, "whole length of the gust, build-up and decay", 0.0, lo_open=True
    )
    start_s: float | None = key(None, "time the gust starts", 0.0)
    axis: Literal["north", "east", "down"] | None = key(None, 'wind axis: "north", "east", "down"')


# Pilot-input axes: the FMU input, its amplitude unit (the amplitude key is `amplitude_<unit>`).
# With the controller the increments are added to its commands (zero = hold the trim); without
# it, to the vehicle's sticks at their trim values.
COMMAND_AXES = {
    "command.groundSpeed.longitudinal": "kt",
    "command.groundSpeed.lateral": "kt",
    "command.verticalSpeed": "ft_per_min",
    "command.yawRate": "deg_per_s",
    "command.phi": "deg",
    "command.theta": "deg",
}
STICK_AXES = {
    "stick.lateral": "pct",
    "stick.longitudinal": "pct",
    "stick.collective": "pct",
    "pedal": "pct",
    "throttle": "pct",
}
AXES = COMMAND_AXES | STICK_AXES
# Keys each shape needs, besides `axis` and `shape` (the amplitude key depends on the axis).
SHAPE_KEYS = {
    "step": ("start_s", "amplitude"),
    "doublet": ("start_s", "amplitude", "width_s"),
    "3211": ("start_s", "amplitude", "pulse_s"),
    "sweep": ("start_s", "amplitude", "omega_start_rad_per_s", "omega_end_rad_per_s", "duration_s"),
    "csv": ("file",),
}


@dataclass(frozen=True)
class PilotInput:
    axis: str = key(None, "the input: " + ", ".join(f"`{a}`" for a in AXES))
    shape: Literal["step", "doublet", "3211", "sweep", "csv"] = key(
        None, '"step", "doublet", "3211", "sweep" (logarithmic) or "csv" (a time history)'
    )
    start_s: float = key(0.0, "time the input starts", 0.0)
    amplitude: float = key(
        0.0, "`amplitude_<unit>`, the axis's unit: kt, ft_per_min, deg_per_s, deg, pct"
    )
    width_s: float = key(0.0, "doublet: width of each half", 0.0, lo_open=True)
    pulse_s: float = key(0.0, "3211: the unit pulse width", 0.0, lo_open=True)
    omega_start_rad_per_s: float = key(0.0, "sweep: start frequency", 0.0, lo_open=True)
    omega_end_rad_per_s: float = key(0.0, "sweep: end frequency", 0.0, lo_open=True)
    duration_s: float = key(0.0, "sweep: its duration", 0.0, lo_open=True)
    file: str = key(
        "", "csv: the file (relative to the scenario), columns `time_s` and `<name>_<unit>`"
    )
    column: str = key("", "csv: the value column when there are several")
    # Read from `file` when the shape is "csv": (time_s, value in the axis's unit).
    points: tuple[tuple[float, float], ...] = field(default=(), metadata={"internal": True})

    @property
    def unit(self) -> str:
        return AXES[self.axis]


@dataclass(frozen=True)
class Limits:
    """Departure bounds (set one to `inf` to switch it off)."""

    altitude_loss_ft: float = bound(100.0, "altitude below the commanded altitude")
    bank_deg: float = bound(60.0, "bank angle, abs(phi)")
    pitch_deg: float = bound(40.0, "pitch attitude, abs(theta)")
    rotor_speed_pct: float = bound(10.0, "rotor speed off its trim value")
    ground_speed_error_kt: float = bound(
        10.0, "ground speed (longitudinal, lateral) off the commanded"
    )
    heading_error_deg: float = bound(30.0, "heading off the commanded")


@dataclass(frozen=True)
class ScenarioFile:
    name: str = key("", "the results folder's name (absent: the file's stem)")
    description: str = key("", "one line (absent: made from the values)")
    duration_s: float = key(180.0, "length of the flight", 0.0, lo_open=True, flag="--duration-s")
    flight: Flight = field(default_factory=Flight)
    morph: Morph = field(default_factory=Morph)
    controller: Controller = field(default_factory=Controller)
    turbulence: Turbulence = field(default_factory=Turbulence)
    gust: Gust = field(default_factory=Gust)
    pilot: tuple[PilotInput, ...] = field(default=(), metadata={"doc": "[[pilot]] inputs"})
    limits: Limits = field(default_factory=Limits)
    # Where it came from, and the dotted keys it (or a command-line flag) set.
    source: Path = field(default=Path("<none>"), metadata={"internal": True})
    given: frozenset[str] = field(default=frozenset(), metadata={"internal": True})

    def has(self, dotted: str) -> bool:
        return dotted in self.given

    @property
    def wants_turbulence(self) -> bool:
        level = self.turbulence.level
        return (level not in (None, "none")) or any(
            k.startswith(("turbulence.sigma", "turbulence.length", "gust.")) for k in self.given
        )


SECTIONS = {
    "flight": Flight,
    "morph": Morph,
    "controller": Controller,
    "turbulence": Turbulence,
    "gust": Gust,
    "limits": Limits,
}


# --- keys and their documentation ---------------------------------------------------------------


def public_fields(cls) -> list[dataclasses.Field]:
    return [f for f in dataclasses.fields(cls) if not f.metadata.get("internal")]


def scalar_keys() -> dict[str, dataclasses.Field]:
    """Every scalar key by dotted name (`flight.airspeed_kt`), top level included."""
    out = {}
    for f in public_fields(ScenarioFile):
        if f.name in SECTIONS:
            for g in public_fields(SECTIONS[f.name]):
                out[f"{f.name}.{g.name}"] = g
        elif f.name != "pilot":
            out[f.name] = f
    return out


def flags() -> dict[str, str]:
    """Command-line flag -> dotted key."""
    return {f.metadata["flag"]: k for k, f in scalar_keys().items() if f.metadata.get("flag")}


def _num(x: float) -> str:
    return f"{int(x):,}" if float(x).is_integer() else f"{x:,g}"


def _fmt_default(f: dataclasses.Field, section: str) -> str:
    if section == "pilot" and f.name != "column":
        return "-"  # what a shape needs is required
    d = f.default
    if d is None:
        return "absent"
    if isinstance(d, bool):
        return "true" if d else "false"
    if isinstance(d, str):
        return f'"{d}"' if d else "-"
    if isinstance(d, float):
        return _num(d)
    return str(d)


def _fmt_range(f: dataclasses.Field) -> str:
    lo, hi, lo_open = f.metadata.get("lo"), f.metadata.get("hi"), f.metadata.get("lo_open")
    if lo is None and hi is None:
        return ""
    if hi is None:
        return f"> {lo:g}" if lo_open else f">= {lo:g}"
    return f"{_num(lo)} to {_num(hi)}"


UNIT_NAMES = {
    "k": "K",
    "pct": "%",
    "ft_per_s": "ft/s",
    "ft_per_min": "ft/min",
    "deg_per_s": "deg/s",
    "rad_per_s": "rad/s",
}


def key_table_markdown() -> str:
    """The key table of docs/scenarios.md (a test checks the document holds this very text)."""
    rows = ["| key | unit | default | range | meaning | flag |", "|---|---|---|---|---|---|"]

    def add(name, f, section):
        unit = unit_of(name.rsplit(".", 1)[-1]) or ""
        flag = f.metadata.get("flag") or ""
        rows.append(
            f"| `{name}` | {UNIT_NAMES.get(unit, unit)} | {_fmt_default(f, section)} | "
            f"{_fmt_range(f)} | {f.metadata.get('doc', '')} | {f'`{flag}`' if flag else ''} |"
        )

    for f in public_fields(ScenarioFile):
        if f.name in SECTIONS:
            for g in public_fields(SECTIONS[f.name]):
                add(f"{f.name}.{g.name}", g, f.name)
        elif f.name == "pilot":
            for g in public_fields(PilotInput):
                name = "amplitude_<unit>" if g.name == "amplitude" else g.name
                add(f"pilot[].{name}", g, "pilot")
        else:
            add(f.name, f, "")
    return "\n".join(rows) + "\n"


# The six keys of custom turbulence (all or none).
TURBULENCE_CUSTOM = (
    "sigma_u_ft_per_s",
    "sigma_v_ft_per_s",
    "sigma_w_ft_per_s",
    "length_u_ft",
    "length_v_ft",
    "length_w_ft",
)


def key_type(dotted: str) -> tuple[type, tuple[str, ...]]:
    """A scalar key's base type (float, int, bool, str) and its choices (for a Literal)."""
    section, _, name = dotted.rpartition(".")
    cls = SECTIONS[section] if section else ScenarioFile
    tp = typing.get_type_hints(cls)[name]
    args = [a for a in typing.get_args(tp) if a is not type(None)]
    if typing.get_origin(tp) in (typing.Union, types.UnionType) and args:
        tp = args[0]
    if typing.get_origin(tp) is Literal:
        return str, typing.get_args(tp)
    return tp, ()
