"""A scenario file (TOML) read and checked before anything flies: every problem named as
`FILE: KEY: reason` (unknown key with a "did you mean", wrong type, out of range, keys that
contradict each other, an unreadable CSV). The schema is `scenario_schema.py`; what the keys become
in the FMUs is `flight_plan.py`'s job, where the checks that need the FMUs are made (gain names, a
turbulence component), also before the flight.
"""

from __future__ import annotations

import csv
import dataclasses
import difflib
import math
import re
import tomllib
import types
import typing
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from spanmorph_runner.scenario_schema import (
    AXES,
    COMMAND_AXES,
    INF,
    RADIUS_FT,
    SHAPE_KEYS,
    STICK_AXES,
    TURBULENCE_CUSTOM,
    PilotInput,
    ScenarioFile,
    public_fields,
    scalar_keys,
)


@dataclass(frozen=True)
class Problem:
    key: str
    reason: str


class ScenarioError(Exception):
    """A scenario file refused: every problem, one line each, `FILE: KEY: reason`."""

    def __init__(self, source: Path | str, problems: list[Problem]):
        self.source, self.problems = Path(source), problems
        super().__init__(
            "\n".join(
                f"{source}: {p.key}: {p.reason}" if p.key else f"{source}: {p.reason}"
                for p in problems
            )
        )


# --- reading ------------------------------------------------------------------------------------


def _check_scalar(value, tp, f: dataclasses.Field) -> tuple[object, str | None]:
    """(converted value, None) or (None, reason)."""
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        tp, origin = args[0], typing.get_origin(args[0])
    if origin is Literal:
        choices = typing.get_args(tp)
        if value not in choices:
            return None, f"{value!r} is not one of {', '.join(repr(c) for c in choices)}"
        return value, None
    if tp is bool:
        return (
            (value, None) if isinstance(value, bool) else (None, f"{value!r} is not true or false")
        )
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            return None, f"{value!r} is not an integer"
    elif tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            return None, f"{value!r} is not a number"
        value = float(value)
        if math.isnan(value):
            return None, "nan is not a number"
    elif tp is str:
        return (value, None) if isinstance(value, str) else (None, f"{value!r} is not a string")
    lo, hi, lo_open = f.metadata.get("lo"), f.metadata.get("hi"), f.metadata.get("lo_open")
    if not math.isfinite(value) and not (value == INF and f.metadata.get("inf_off")):
        return None, f"{value!r} is not finite"
    below = lo is not None and (value < lo or (lo_open and value == lo))
    if below or (hi is not None and value > hi):
        if hi is None:
            return None, f"{value:g} is out of range: must be {'>' if lo_open else '>='} {lo:g}"
        if lo is None:
            return None, f"{value:g} is out of range: must be <= {hi:g}"
        return None, f"{value:g} is out of range {lo:,g} to {hi:,g}"
    return value, None


def _suggest(bad: str, known: list[str]) -> str:
    """` (did you mean x?)` for a close or same-named key, else "" (`pilot[2].x` is matched as
    `pilot[].x` and suggested with its index)."""
    m = re.match(r"pilot\[(\d+)\]", bad)
    if m:
        known = [k for k in known if k.startswith("pilot[].")]
        hint = _suggest("pilot[]" + bad[m.end() :], known)
        return hint.replace("pilot[]", f"pilot[{m.group(1)}]")
    leaf = bad.rsplit(".", 1)[-1]
    same_leaf = [k for k in known if k.rsplit(".", 1)[-1] == leaf]
    close = same_leaf or difflib.get_close_matches(bad, known, n=1, cutoff=0.6)
    if not close:
        close = [
            k
            for k in known
            if difflib.get_close_matches(leaf, [k.rsplit(".", 1)[-1]], n=1, cutoff=0.75)
        ][:1]
    return f" (did you mean {close[0]}?)" if close else ""


class _Reader:
    """Builds the dataclasses from the TOML tables, collecting problems instead of stopping."""

    def __init__(self, source: Path):
        self.source = source
        self.problems: list[Problem] = []
        self.given: set[str] = set()
        self.all_keys = list(scalar_keys()) + [
            f"pilot[].{f.name}" for f in public_fields(PilotInput)
        ]

    def bad(self, k: str, reason: str) -> None:
        self.problems.append(Problem(k, reason))

    def section(self, cls, raw: dict, prefix: str):
        hints = typing.get_type_hints(cls)
        fields = {f.name: f for f in public_fields(cls)}
        values = {}
        for k, v in raw.items():
            dotted = f"{prefix}{k}"
            f = fields.get(k)
            if f is None:
                self.bad(dotted, "unknown key" + _suggest(dotted, self.all_keys))
                continue
            tp = hints[k]
            if dataclasses.is_dataclass(tp):
                if not isinstance(v, dict):
                    self.bad(dotted, f"must be a table ([{dotted}])")
                    continue
                values[k] = self.section(tp, v, dotted + ".")
                continue
            self.given.add(dotted)
            if k == "table":
                values[k] = self.radius_table(v, dotted)
            elif k == "set":
                values[k] = self.parameter_table(v, dotted)
            else:
                x, reason = _check_scalar(v, tp, f)
                if reason is not None:
                    self.bad(dotted, reason)
                else:
                    values[k] = x
        return cls(**values)

    def radius_table(self, v, dotted: str):
        ok = (
            isinstance(v, list)
            and len(v) >= 1
            and all(
                isinstance(p, list)
                and len(p) == 2
                and all(isinstance(x, int | float) and not isinstance(x, bool) for x in p)
                for p in v
            )
        )
        if not ok:
            self.bad(dotted, "must be a list of [time_s, radius_ft] pairs of numbers")
            return None
        pts = tuple((float(t), float(r)) for t, r in v)
        for i, (t, r) in enumerate(pts):
            if not (math.isfinite(t) and math.isfinite(r)):
                self.bad(f"{dotted}[{i}]", "not finite")
            elif t < 0.0:
                self.bad(f"{dotted}[{i}]", f"time {t:g} s is negative")
            elif not RADIUS_FT[0] <= r <= RADIUS_FT[1]:
                self.bad(f"{dotted}[{i}]", f"radius {r:g} ft is out of range 22.8 to 31.5")
            if i and t <= pts[i - 1][0]:
                self.bad(f"{dotted}[{i}]", "times must increase strictly")
        return pts

    def parameter_table(self, v, dotted: str):
        if not isinstance(v, dict):
            self.bad(dotted, 'must be a table of FMU variable names: `"roll.kp" = 11.0`')
            return None
        out = {}
        for name, x in _flatten(v):
            if not isinstance(x, int | float | bool | str):
                self.bad(f'{dotted}."{name}"', f"{x!r} is not a number, true/false or a string")
            elif isinstance(x, float) and not math.isfinite(x):
                self.bad(f'{dotted}."{name}"', f"{x!r} is not finite")
            else:
                out[name] = x
        return out

    def pilot(self, v, base: Path) -> tuple[PilotInput, ...]:
        if not isinstance(v, list) or not all(isinstance(p, dict) for p in v):
            self.bad("pilot", "must be an array of tables ([[pilot]])")
            return ()
        return tuple(
            p for p in (self.pilot_input(p, f"pilot[{i}]", base) for i, p in enumerate(v)) if p
        )

    def pilot_input(self, raw: dict, where: str, base: Path) -> PilotInput | None:
        n0 = len(self.problems)
        axis, shape = raw.get("axis"), raw.get("shape")
        if axis not in AXES:
            self.bad(
                f"{where}.axis",
                (f"{axis!r} is not one of " if axis is not None else "missing: one of ")
                + ", ".join(AXES)
                + _suggest_axis(axis),
            )
            return None
        if shape not in SHAPE_KEYS:
            self.bad(
                f"{where}.shape",
                (f"{shape!r} is not one of " if shape is not None else "missing: one of ")
                + ", ".join(f'"{s}"' for s in SHAPE_KEYS),
            )
            return None
        unit = AXES[axis]
        amp_key = f"amplitude_{unit}"
        raw = dict(raw)
        for k in [k for k in raw if k.startswith("amplitude")]:
            if k != amp_key:
                self.bad(f"{where}.{k}", f"{axis} takes {amp_key}")
                raw.pop(k)
        if amp_key in raw:
            raw["amplitude"] = raw.pop(amp_key)
        needed = SHAPE_KEYS[shape]
        for k in needed:
            if k not in raw:
                self.bad(
                    f"{where}.{amp_key if k == 'amplitude' else k}", f"missing: a {shape} needs it"
                )
        optional = ("column",) if shape == "csv" else ()
        for k in list(raw):
            if k in ("axis", "shape") or k in needed or k in optional:
                continue
            if k in {f.name for f in public_fields(PilotInput)}:
                self.bad(f"{where}.{k}", f"not used by a {shape}")
                raw.pop(k)
        p = self.section(PilotInput, raw, where + ".")
        if len(self.problems) > n0:
            return None
        if shape == "csv":
            pts = self.csv_points(base / p.file, p.column, unit, f"{where}.file")
            if pts is None:
                return None
            p = dataclasses.replace(p, points=pts)
        return p

    def csv_points(self, path: Path, column: str, unit: str, where: str):
        try:
            with open(path, newline="") as fh:
                rows = list(csv.reader(fh))
        except (OSError, UnicodeDecodeError) as e:
            self.bad(where, f"cannot read {path}: {e.strerror if isinstance(e, OSError) else e}")
            return None
        if len(rows) < 2:
            self.bad(where, f"{path}: needs a header and at least one row")
            return None
        header = [h.strip() for h in rows[0]]
        if "time_s" not in header:
            self.bad(where, f"{path}: no time_s column (header: {', '.join(header)})")
            return None
        values = [h for h in header if h != "time_s"]
        if column:
            if column not in values:
                self.bad(where, f"{path}: no column {column!r} (header: {', '.join(header)})")
                return None
        elif len(values) != 1:
            self.bad(where, f"{path}: {len(values)} value columns; name one with column")
            return None
        else:
            column = values[0]
        if not column.endswith("_" + unit):
            self.bad(where, f"{path}: column {column!r} must be in {unit} (name ending _{unit})")
            return None
        it, iv = header.index("time_s"), header.index(column)
        pts = []
        for line, row in enumerate(rows[1:], start=2):
            try:
                t, x = float(row[it]), float(row[iv])
            except (ValueError, IndexError):
                self.bad(where, f"{path}, line {line}: not two numbers")
                return None
            if not (math.isfinite(t) and math.isfinite(x)):
                self.bad(where, f"{path}, line {line}: not finite")
                return None
            if pts and t <= pts[-1][0]:
                self.bad(where, f"{path}, line {line}: times must increase strictly")
                return None
            pts.append((t, x))
        return tuple(pts)


def _suggest_axis(axis) -> str:
    if not isinstance(axis, str):
        return ""
    close = difflib.get_close_matches(axis, list(AXES), n=1, cutoff=0.5)
    return f" (did you mean {close[0]}?)" if close else ""


def _flatten(d: dict, prefix: str = ""):
    """Dotted names of a TOML table written with bare dotted keys (`roll.kp = 1`) or quoted ones."""
    for k, v in d.items():
        if isinstance(v, dict):
            yield from _flatten(v, f"{prefix}{k}.")
        else:
            yield f"{prefix}{k}", v


def parse(raw: dict, source: Path, base: Path | None = None) -> ScenarioFile:
    """The scenario of a TOML document (already read), checked; raises ScenarioError."""
    r = _Reader(source)
    top = {k: v for k, v in raw.items() if k != "pilot"}
    sc = r.section(ScenarioFile, top, "")
    pilots = r.pilot(raw["pilot"], base or source.parent) if "pilot" in raw else ()
    sc = dataclasses.replace(
        sc,
        pilot=pilots,
        source=source,
        given=frozenset(r.given),
        name=sc.name or source.stem,
    )
    if not r.problems:
        r.problems += consistency(sc)
    if r.problems:
        raise ScenarioError(source, r.problems)
    return sc


def read_toml(path: Path) -> dict:
    """A TOML file's tables, or ScenarioError naming the file (unreadable, not TOML)."""
    path = Path(path)
    try:
        return tomllib.loads(path.read_text())
    except OSError as e:
        raise ScenarioError(path, [Problem("", f"cannot read: {e.strerror}")]) from e
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise ScenarioError(path, [Problem("", f"not valid TOML: {e}")]) from e


def load(path: Path, overrides: dict[str, object] | None = None) -> ScenarioFile:
    """Read and check a scenario file; `overrides` (dotted key -> value) replace its keys."""
    path = Path(path)
    raw = read_toml(path)
    for dotted, value in (overrides or {}).items():
        apply_override(raw, dotted, value)
    try:
        return parse(raw, path)
    except ScenarioError as e:
        if not overrides:
            raise
        # Say which refused values came from the command line rather than the file.
        marked = [
            Problem(f"{p.key} (from the command line)", p.reason) if p.key in overrides else p
            for p in e.problems
        ]
        raise ScenarioError(path, marked) from None


def key_path(dotted: str) -> list[str]:
    """The tables and key a TOML key names: `controller.set."roll.kp"` ->
    ["controller", "set", "roll.kp"]."""
    try:
        d = tomllib.loads(f"{dotted} = 0")
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError("<command line>", [Problem(dotted, "not a TOML key")]) from e
    path = []
    while isinstance(d, dict):
        ((k, d),) = d.items()
        path.append(k)
    return path


def apply_override(raw: dict, dotted: str, value) -> None:
    """Set `dotted` (a TOML key: `flight.airspeed_kt`, `controller.set."roll.kp"`) in `raw`."""
    path = key_path(dotted)
    target = raw
    for k in path[:-1]:
        target = target.setdefault(k, {})
        if not isinstance(target, dict):
            return  # the file's own value of that table is refused by the checks
    target[path[-1]] = value


# --- checks between keys ------------------------------------------------------------------------


def consistency(sc: ScenarioFile) -> list[Problem]:
    out: list[Problem] = []
    m, c = sc.morph, sc.controller
    if m.table is not None:
        for k in ("from_ft", "to_ft", "start_s", "duration_s", "shape"):
            if sc.has(f"morph.{k}"):
                out.append(
                    Problem(f"morph.{k}", "morph.table gives the radius: leave this key out")
                )
        if m.table and m.table[-1][0] > sc.duration_s:
            out.append(
                Problem(
                    "morph.table",
                    f"its last time {m.table[-1][0]:g} s is past the end of the flight "
                    f"(duration_s = {sc.duration_s:g} s)",
                )
            )
    elif m.to_ft is not None:
        end = m.start_s + m.duration_s
        if end > sc.duration_s:
            out.append(
                Problem(
                    "morph.duration_s" if sc.has("morph.duration_s") else "morph.start_s",
                    f"the morph ends at t = {end:g} s, past the end of the flight "
                    f"(duration_s = {sc.duration_s:g} s)",
                )
            )
    else:
        for k in ("start_s", "duration_s", "shape"):
            if sc.has(f"morph.{k}"):
                out.append(Problem(f"morph.{k}", "no morph.to_ft: there is no morph to shape"))
    for i, p in enumerate(sc.pilot):
        where = f"pilot[{i}]"
        if c.enabled and p.axis in STICK_AXES:
            out.append(
                Problem(
                    f"{where}.axis",
                    f"{p.axis} is the controller's output: with the "
                    "controller on, pilot inputs go to command.* (or controller.enabled = false)",
                )
            )
        if not c.enabled and p.axis in COMMAND_AXES:
            out.append(
                Problem(
                    f"{where}.axis",
                    f"{p.axis} is a controller command and controller.enabled "
                    "is false: give a stick axis",
                )
            )
        if c.enabled and c.outer_loop and p.axis in ("command.phi", "command.theta"):
            out.append(
                Problem(
                    f"{where}.axis",
                    f"{p.axis} acts only with the outer loop off "
                    "(controller.outer_loop = false); with it on, command ground speeds",
                )
            )
        if c.enabled and not c.outer_loop and p.axis.startswith("command.groundSpeed"):
            out.append(Problem(f"{where}.axis", f"{p.axis} acts only with the outer loop on"))
        if p.shape != "csv" and p.start_s >= sc.duration_s:
            out.append(
                Problem(
                    f"{where}.start_s",
                    f"{p.start_s:g} s is not before the end of the flight ({sc.duration_s:g} s)",
                )
            )
        if p.shape == "sweep" and p.start_s + p.duration_s > sc.duration_s:
            out.append(Problem(f"{where}.duration_s", "the sweep ends past the end of the flight"))
    if not c.enabled:
        for k in sorted(sc.given):
            if k.startswith("controller.") and k != "controller.enabled":
                out.append(Problem(k, "controller.enabled is false: no controller to set"))
    t = sc.turbulence
    for k in ("altitude_ft", "wind_at_20ft_kt"):
        if sc.has(f"turbulence.{k}") and t.level in (None, "none"):
            out.append(
                Problem(
                    f"turbulence.{k}", "serves the standard's intensities: give turbulence.level"
                )
            )
    custom = [k for k in TURBULENCE_CUSTOM if sc.has(f"turbulence.{k}")]
    if custom and t.level is not None:
        out.append(Problem("turbulence.level", "give either level or the sigmas and lengths"))
    elif custom and len(custom) < len(TURBULENCE_CUSTOM):
        missing = [k for k in TURBULENCE_CUSTOM if k not in custom]
        out.append(
            Problem(
                f"turbulence.{missing[0]}",
                "custom turbulence needs all six sigmas "
                "and lengths; missing: " + ", ".join(missing),
            )
        )
    gust_given = [
        k for k in ("amplitude_ft_per_s", "length_ft", "start_s", "axis") if sc.has(f"gust.{k}")
    ]
    if gust_given and len(gust_given) < 4:
        missing = [
            k for k in ("amplitude_ft_per_s", "length_ft", "start_s", "axis") if k not in gust_given
        ]
        out.append(
            Problem(
                f"gust.{missing[0]}",
                "a gust needs amplitude_ft_per_s, length_ft, "
                "start_s and axis; missing: " + ", ".join(missing),
            )
        )
    elif gust_given and sc.gust.start_s >= sc.duration_s:
        out.append(
            Problem(
                "gust.start_s",
                f"{sc.gust.start_s:g} s is not before the end of the flight ({sc.duration_s:g} s)",
            )
        )
    return out


# --- a one-line description from the values -----------------------------------------------------


def _num(x: float) -> str:
    return f"{int(x):,}" if float(x).is_integer() else f"{x:,g}"


def describe(sc: ScenarioFile) -> str:
    """The description of the shipped scenarios' form: "40 kt, 200 ft, 18,300 lb: retract 26.8 ->
    22.8 ft over 60 s from t = 30 s (smooth ramp), PII heave"."""
    f, m, c = sc.flight, sc.morph, sc.controller
    cond = "Hover" if f.airspeed_kt == 0.0 else f"{_num(f.airspeed_kt)} kt"
    parts = [f"{cond}, {_num(f.altitude_ft)} ft, {_num(f.gross_weight_lb)} lb: "]
    if m.table is not None:
        r = [p[1] for p in m.table]
        parts.append(
            f"radius table from {_num(r[0])} ft ({_num(min(r))} to {_num(max(r))} ft), "
            f"{_num(r[-1])} ft from t = {_num(m.table[-1][0])} s"
        )
    elif m.to_ft is None or m.to_ft == m.from_ft:
        parts.append(f"no morph ({_num(m.from_ft)} ft)")
    else:
        kind = "retract" if m.to_ft < m.from_ft else "extend"
        parts.append(
            f"{kind} {_num(m.from_ft)} -> {_num(m.to_ft)} ft over {_num(m.duration_s)} s "
            f"from t = {_num(m.start_s)} s ({m.shape} ramp)"
        )
    parts.append(f", {c.heave.upper()} heave" if c.enabled else ", controller off")
    if sc.pilot:
        parts.append(", pilot: " + ", ".join(f"{p.shape} on {p.axis}" for p in sc.pilot))
    if sc.wants_turbulence:
        parts.append(
            f", turbulence {sc.turbulence.level or 'custom'}"
            if sc.turbulence.level or sc.has("turbulence.sigma_u_ft_per_s")
            else ""
        )
        if sc.has("gust.axis"):
            parts.append(f", gust {_num(sc.gust.amplitude_ft_per_s)} ft/s {sc.gust.axis}")
    return "".join(parts)
