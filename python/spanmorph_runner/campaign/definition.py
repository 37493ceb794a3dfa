"""A campaign file (TOML), checked before any flight, and the flights it expands into.

```toml
[campaign]
name = "rate-by-speed"          # absent: the file's stem
base = "cruise40-retract"       # a scenario file (relative to this file) or a shipped name
stop_s = 60.0                   # optional: fly each flight to this time (default: its duration_s)
[sweep]                         # Cartesian product, in the order written
"flight.airspeed_kt" = [20, 40, 60, 80]
"morph.duration_s" = [30, 60, 90]
[random]                        # optional: n draws per sweep point
n = 10
seed = 1
"turbulence.seed" = "integer"                           # uniform over the key's range
"flight.gross_weight_lb" = { uniform = [16000, 20000] }
```

Every flight is the base file with the varied keys set as a `--set` would set them, then checked
by the scenario file's own reader (`scenario_file.parse`) and by the FMUs' variables
(`flight_plan.from_file`), so a varied key is refused exactly as in a scenario file; the refusal
names the campaign table and the value (`camp.toml: [sweep] flight.airspeed_kt = 300: 300 is out
of range 0 to 140`). The run id of a flight is a hash of its resolved scenario (every key's value,
defaults included) and of its stop time and step: the same flight has the same id whichever file
or order produced it, which is what a resumed campaign skips by.
"""

from __future__ import annotations

import copy
import dataclasses
import difflib
import hashlib
import itertools
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from spanmorph_runner import cosim, flight_plan, scenario_file
from spanmorph_runner.scenario_file import Problem, ScenarioError
from spanmorph_runner.scenario_schema import ScenarioFile, key_type, scalar_keys
from spanmorph_runner.ssp import SspSystem

TABLES = ("campaign", "sweep", "random")
# [campaign] keys: type, lower bound (exclusive), meaning.
CAMPAIGN_KEYS = {
    "name": (str, None, "the campaign's name (absent: the file's stem)"),
    "base": (str, None, "the base scenario: a file (relative to the campaign file) or a name"),
    "stop_s": (float, 0.0, "stop time of every flight (absent: each scenario's duration_s)"),
    "step_s": (float, 0.0, "communication step"),
    "timeout_s": (float, 0.0, "wall time a flight may take before it is stopped"),
}
DEFAULT_STEP_S = 0.01
DEFAULT_TIMEOUT_S = 600.0
DISTRIBUTIONS = ("integer", "uniform")
# Scenario fields left out of the run id: names and where the file came from change no flight.
NOT_FLOWN = ("name", "description", "source", "given")


@dataclass(frozen=True)
class Draw:
    """A Monte Carlo field: "integer" (uniform over the key's range) or uniform over [lo, hi]."""

    key: str
    kind: str
    lo: float
    hi: float

    def sample(self, rng: np.random.Generator, size: int) -> list:
        if self.kind == "integer":
            return [int(x) for x in rng.integers(int(self.lo), int(self.hi), size, endpoint=True)]
        return [float(x) for x in rng.uniform(self.lo, self.hi, size)]


@dataclass(frozen=True)
class Flight:
    index: int  # its place in the campaign's order
    run_id: str
    inputs: dict  # varied key -> its value as the scenario holds it
    scenario: ScenarioFile
    stop_s: float


@dataclass(frozen=True)
class Campaign:
    name: str
    source: Path
    base: Path
    swept: tuple[str, ...]
    sweep_values: dict[str, list]
    draws: tuple[Draw, ...]
    n: int
    seed: int
    stop_s: float | None
    step_s: float
    timeout_s: float
    flights: tuple[Flight, ...]
    duplicates: int = 0  # flights dropped for having the run id of an earlier one

    @property
    def varied(self) -> tuple[str, ...]:
        return self.swept + tuple(d.key for d in self.draws)


# --- the run id ---------------------------------------------------------------------------------


def run_id(sc: ScenarioFile, stop_s: float, step_s: float) -> str:
    """A hash of what is flown: every key of the resolved scenario, the stop time, the step."""
    flown = {k: v for k, v in dataclasses.asdict(sc).items() if k not in NOT_FLOWN}
    text = json.dumps(
        {"scenario": flown, "stop_s": float(stop_s), "step_s": float(step_s)},
        sort_keys=True,
        default=repr,
    )
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def value_of(sc: ScenarioFile, dotted: str):
    """The value a scenario holds for a key (`flight.airspeed_kt`, `controller.set."roll.kp"`)."""
    obj = sc
    for part in scenario_file.key_path(dotted):
        obj = obj.get(part) if isinstance(obj, dict) else getattr(obj, part, None)
        if obj is None:
            return None
    return obj


# --- reading the file ---------------------------------------------------------------------------


def _flatten(table: dict, leaf=lambda v: not isinstance(v, dict), prefix: str = ""):
    """Dotted keys of a table written with quoted keys ("flight.airspeed_kt") or bare dotted ones
    (flight.airspeed_kt, which TOML nests); `leaf` says which tables are values."""
    for k, v in table.items():
        dotted = f"{prefix}{k}"
        if leaf(v):
            yield dotted, v
        else:
            yield from _flatten(v, leaf, dotted + ".")


def _is_distribution(v) -> bool:
    """A [random] value: "integer" or a table of numbers ({ uniform = [a, b] }), where a table of
    tables is a dotted key's nesting."""
    return not isinstance(v, dict) or not all(isinstance(x, dict) for x in v.values())


class _Reader:
    def __init__(self, source: Path):
        self.source = source
        self.problems: list[Problem] = []
        self.random_keys: list[str] = []

    def bad(self, key: str, reason: str) -> None:
        if Problem(key, reason) not in self.problems:
            self.problems.append(Problem(key, reason))

    def campaign_table(self, raw: dict) -> dict:
        out = {}
        for k, v in raw.items():
            spec = CAMPAIGN_KEYS.get(k)
            if spec is None:
                close = difflib.get_close_matches(k, list(CAMPAIGN_KEYS), n=1)
                hint = f" (did you mean {close[0]}?)" if close else ""
                self.bad(f"[campaign] {k}", f"unknown key{hint}; known: {', '.join(CAMPAIGN_KEYS)}")
                continue
            tp, lo, _ = spec
            if tp is str:
                if not isinstance(v, str) or not v:
                    self.bad(f"[campaign] {k}", f"{v!r} is not a non-empty string")
                    continue
            elif isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                self.bad(f"[campaign] {k}", f"{v!r} is not a finite number")
                continue
            elif v <= lo:
                self.bad(f"[campaign] {k}", f"{v:g} is out of range: must be > {lo:g}")
                continue
            out[k] = float(v) if tp is float else v
        if "base" not in raw:
            self.bad("[campaign] base", "missing: the scenario file or shipped name to vary")
        return out

    def sweep_table(self, raw) -> dict[str, list]:
        if not isinstance(raw, dict) or not raw:
            self.bad("[sweep]", "empty sweep: give each key to sweep a list of values")
            return {}
        out = {}
        for k, v in _flatten(raw):
            if not isinstance(v, list) or not v:
                self.bad(f"[sweep] {k}", f"{v!r} is not a non-empty list of values")
            elif len({json.dumps(x, sort_keys=True) for x in v}) < len(v):
                self.bad(f"[sweep] {k}", f"{v!r} repeats a value")
            else:
                out[k] = v
        return out

    def random_table(self, raw) -> tuple[tuple[Draw, ...], int, int]:
        if not isinstance(raw, dict):
            self.bad("[random]", "must be a table")
            return (), 1, 0
        n, seed = raw.get("n"), raw.get("seed", 0)
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            self.bad("[random] n", f"{n!r} is not a whole number >= 1 (draws per sweep point)")
            n = 1
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            self.bad("[random] seed", f"{seed!r} is not a whole number >= 0")
            seed = 0
        fields = {k: v for k, v in raw.items() if k not in ("n", "seed")}
        draws = []
        for k, v in _flatten(fields, _is_distribution):
            self.random_keys.append(k)
            d = self.draw(k, v)
            if d is not None:
                draws.append(d)
        if not fields:
            self.bad("[random]", 'no field to draw: "KEY" = "integer" or { uniform = [a, b] }')
        return tuple(draws), n, seed

    def draw(self, k: str, v) -> Draw | None:
        where = f"[random] {k}"
        keys = scalar_keys()
        if v == "integer":
            f = keys.get(k)
            if f is None or key_type(k)[0] is not int:
                self.bad(where, '"integer" draws a whole-number key (such as turbulence.seed)')
                return None
            lo, hi = f.metadata.get("lo"), f.metadata.get("hi")
            if lo is None or hi is None:
                self.bad(where, '"integer" needs a key with a range; give { uniform = [a, b] }')
                return None
            return Draw(k, "integer", lo, hi)
        if isinstance(v, dict) and set(v) == {"uniform"}:
            ab = v["uniform"]
            ok = (
                isinstance(ab, list)
                and len(ab) == 2
                and all(isinstance(x, int | float) and not isinstance(x, bool) for x in ab)
                and all(math.isfinite(x) for x in ab)
            )
            if not ok or not ab[0] < ab[1]:
                self.bad(where, f"uniform = {ab!r}: must be [a, b], two finite numbers, a < b")
                return None
            if k in keys and key_type(k)[0] is not float:
                self.bad(where, "uniform draws a number key; a whole-number key takes integer")
                return None
            return Draw(k, "uniform", float(ab[0]), float(ab[1]))
        self.bad(where, f'{v!r}: a distribution is "integer" or {{ uniform = [a, b] }}')
        return None


def _base_path(token: str, campaign_file: Path) -> Path | None:
    """The base scenario: a file beside the campaign file, any path, or a shipped name."""
    from spanmorph_runner.cli import scenario_path

    beside = campaign_file.parent / token
    if beside.is_file():
        return beside
    if (beside.with_suffix(".toml")).is_file() and beside.suffix != ".toml":
        return beside.with_suffix(".toml")
    p = scenario_path(token)
    return p if p is not None and p.is_file() else None


# --- the flights --------------------------------------------------------------------------------


class _Checker:
    """Each flight read as a scenario file (the base's tables with the varied keys set) and
    checked against the FMUs; problems named by the campaign table and value that caused them."""

    def __init__(self, source: Path, base: Path, system: SspSystem | None, variables):
        self.source, self.base = source, base
        self.raw = scenario_file.read_toml(base)
        self.system, self.variables = system, variables
        self.problems: list[Problem] = []

    def flight(self, values: dict, where: dict[str, str]) -> ScenarioFile | None:
        raw = copy.deepcopy(self.raw)
        for k, v in values.items():
            scenario_file.apply_override(raw, k, v)
        try:
            sc = scenario_file.parse(raw, self.base)
            if self.system is not None:
                flight_plan.from_file(sc, self.system, self.variables)
            return sc
        except ScenarioError as e:
            for p in e.problems:
                if p.key in values and p.reason.startswith("unknown key"):
                    key = f"{where[p.key]} {p.key}"
                elif p.key in values:
                    key = f"{where[p.key]} {p.key} = {values[p.key]!r}"
                else:
                    key = f"{p.key} (base {self.base.name})" if p.key else f"base {self.base.name}"
                if Problem(key, p.reason) not in self.problems:
                    self.problems.append(Problem(key, p.reason))
            return None


def load(
    path: Path,
    system: SspSystem | None = None,
    work: Path | None = None,
    stop_s: float | None = None,
) -> Campaign:
    """The campaign of a file, every flight checked; raises ScenarioError (every problem, one line
    each) before anything flies. With `system` the FMUs' checks are made too (`work`: where its
    FMUs are unpacked to read their variables); `stop_s` overrides the file's."""
    path = Path(path)
    raw = scenario_file.read_toml(path)
    r = _Reader(path)
    for k in raw:
        if k not in TABLES:
            close = difflib.get_close_matches(k, TABLES, n=1)
            hint = f" (did you mean [{close[0]}]?)" if close else ""
            r.bad(f"[{k}]", f"unknown table{hint}; a campaign has [campaign], [sweep], [random]")
    head = r.campaign_table(
        raw.get("campaign", {}) if isinstance(raw.get("campaign"), dict) else {}
    )
    sweep = r.sweep_table(raw["sweep"]) if "sweep" in raw else {}
    draws, n, seed = r.random_table(raw["random"]) if "random" in raw else ((), 1, 0)
    if "sweep" not in raw and "random" not in raw:
        r.bad("", "nothing to vary: give a [sweep] table, a [random] table or both")
    for k in r.random_keys:
        if k in sweep:
            r.bad(f"[random] {k}", "also in [sweep]: vary a key in one table")
    base = None
    if "base" in head:
        base = _base_path(head["base"], path)
        if base is None:
            r.bad(
                "[campaign] base",
                f"{head['base']!r}: no scenario file (a path, relative to {path.name}, or "
                "scenarios/<name>.toml)",
            )
    if r.problems:
        raise ScenarioError(path, r.problems)
    stop_s = stop_s if stop_s is not None else head.get("stop_s")
    step_s = head.get("step_s", DEFAULT_STEP_S)
    variables = cosim.model_variables(system, work) if system is not None else None
    check = _Checker(path, base, system, variables)
    flights = _expand(check, sweep, draws, n, seed, stop_s, step_s)
    if check.problems:
        raise ScenarioError(path, check.problems)
    unique = list({f.run_id: f for f in reversed(flights)}.values())[::-1]
    return Campaign(
        name=head.get("name", path.stem),
        source=path,
        base=base,
        swept=tuple(sweep),
        sweep_values=sweep,
        draws=draws,
        n=n,
        seed=seed,
        stop_s=stop_s,
        step_s=step_s,
        timeout_s=head.get("timeout_s", DEFAULT_TIMEOUT_S),
        flights=tuple(dataclasses.replace(f, index=i) for i, f in enumerate(unique)),
        duplicates=len(flights) - len(unique),
    )


def _expand(check: _Checker, sweep, draws, n, seed, stop_s, step_s) -> list[Flight]:
    """The sweep's points in order, each with its n draws; every flight checked. A uniform
    field's ends are checked as flights of their own, so a range that reaches outside a key's
    bounds is refused whatever was drawn."""
    points = list(itertools.product(*sweep.values())) if sweep else [()]
    where = {k: "[sweep]" for k in sweep} | {d.key: "[random]" for d in draws}
    first = dict(zip(sweep, points[0], strict=True))
    for d in draws:
        for end in (d.lo, d.hi):
            check.flight(first | {d.key: end}, where)
    if check.problems:
        return []
    rng = np.random.default_rng(seed)
    drawn = {d.key: d.sample(rng, len(points) * n) for d in draws}
    flights = []
    for i, point in enumerate(points):
        for j in range(n):
            values = dict(zip(sweep, point, strict=True))
            values |= {k: v[i * n + j] for k, v in drawn.items()}
            sc = check.flight(values, where)
            if sc is None:
                continue
            stop = stop_s if stop_s is not None else sc.duration_s
            inputs = {k: value_of(sc, k) for k in values}
            flights.append(Flight(len(flights), run_id(sc, stop, step_s), inputs, sc, stop))
    return flights
