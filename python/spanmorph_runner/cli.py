"""Command line: `python -m spanmorph_runner run <scenario>... | run --all | list | scenarios |
eigen | sweep | report`.

Exit codes of `run`: 0 every flight flown within its bounds; 1 refused or failed before flying (a
bad scenario file, a trim the vehicle cannot reach, a component's error), nothing written for it;
2 usage; 3 a flight FAILED (a departure, or a component refused a step): what was flown is written,
its summary.json says "status": "failed" and why; 130 interrupted (Ctrl-C), nothing of the
unfinished flights kept. Every error is one line on stderr. `--ssp` and `--out` go before or after
the subcommand. A result appears whole (summary.json written last) or not at all: it is written in
a hidden temporary folder of `--out` and moved into place when complete.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import sys
import tempfile
import time
import tomllib
from concurrent.futures import FIRST_COMPLETED, wait
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from spanmorph_runner import (
    cosim,
    disk,
    flight_plan,
    output,
    pilot,
    scenario_file,
    scenario_schema,
    staging,
    summary,
)
from spanmorph_runner.arguments import (
    Parser,
    add_global_options,
    finite_float,
    positive_float,
    positive_int,
)
from spanmorph_runner.departure import DepartureMonitor
from spanmorph_runner.lazy import lazy_import
from spanmorph_runner.paths import ROOT
from spanmorph_runner.scenarios import scenarios
from spanmorph_runner.ssp import SspError, SspSystem, read_ssp

figures = lazy_import("spanmorph_runner.figures")  # matplotlib: only when a figure is drawn

DEFAULT_SSP = ROOT / "dist" / "SpanMorphClosedLoop.ssp"
SCENARIOS = ROOT / "scenarios"
EXIT_ERROR, EXIT_USAGE, EXIT_FAILED, EXIT_INTERRUPTED = 1, 2, 3, 130
# What refuses a flight before it is flown (reported in one line each, exit 1).
FLIGHT_ERRORS = (scenario_file.ScenarioError, SspError, cosim.RunError, OSError, ValueError)


class Progress:
    """A plain one-line progress bar on stderr (only when it is a terminal, or when forced); the
    elapsed time is counted from its creation."""

    line_open = False  # a bar is drawn and its line not ended (another message starts anew)

    def __init__(self, label: str, enabled: bool, clock=time.perf_counter):
        self.label, self.enabled, self.clock = label, enabled, clock
        self.t0 = clock()

    def __call__(self, fraction: float, label: str | None = None) -> None:
        if not self.enabled:
            return
        if label is not None:
            self.label = label
        sys.stderr.write(self.line(fraction))
        Progress.line_open = fraction < 1.0
        if not Progress.line_open:
            sys.stderr.write("\n")
        sys.stderr.flush()

    @staticmethod
    def end_line() -> None:
        """Ends a bar's open line, so that a message that follows has its own."""
        if Progress.line_open:
            sys.stderr.write("\n")
            Progress.line_open = False

    def line(self, fraction: float) -> str:
        n = int(fraction * 30)
        dt = self.clock() - self.t0
        return f"\r{self.label:<28} [{'#' * n}{'.' * (30 - n)}] {fraction * 100:5.1f} % {dt:5.1f} s"


@dataclass(frozen=True)
class Request:
    """What to fly: a scenario file (path or shipped name) or, `from_ssp`, a parameter set of the
    SSP as it stands; `overrides` (dotted key -> value) replace the file's keys."""

    token: str
    overrides: dict = field(default_factory=dict)
    name: str | None = None
    from_ssp: bool = False


def scenario_path(token: str) -> Path | None:
    """The scenario file a name or path means: an existing file, or scenarios/<token>.toml."""
    p = Path(token)
    if p.suffix == ".toml" or p.is_file():
        return p
    shipped = SCENARIOS / f"{token}.toml"
    return shipped if shipped.is_file() else None


def _override_suffix(overrides: dict) -> str:
    def text(v):
        return f"{v:g}" if isinstance(v, float) else str(v).lower()

    return "".join(
        f"+{scenario_file.key_path(k)[-1]}={text(v)}".replace("/", "_")
        for k, v in overrides.items()
    )


def make_plan(system: SspSystem, req: Request, work: Path) -> flight_plan.FlightPlan:
    path = None if req.from_ssp else scenario_path(req.token)
    if path is None:
        if req.token not in system.parameter_sets and Path(req.token).is_dir():
            raise SspError(f"{req.token}: a folder, not a scenario file")
        if req.token not in system.parameter_sets:
            files = (
                []
                if req.from_ssp
                else [str(p.relative_to(SCENARIOS).with_suffix("")) for p in _scenario_files()]
            )
            known = ", ".join(dict.fromkeys([*system.parameter_sets, *files]))
            where = (
                ""
                if req.from_ssp
                else f"no scenario file {req.token!r} (scenarios/<name>.toml or a path) and "
            )
            raise SspError(
                f"{where}no parameter set {req.token!r} in {system.path.name}; known: {known}"
            )
        if req.overrides:
            raise SspError(
                f"{req.token}: flags and --set change a scenario file's keys; this is a "
                f"parameter set of {system.path.name} (fly a file to change it)"
            )
        return flight_plan.from_set(system, req.token)
    sc = scenario_file.load(path, req.overrides)
    name = req.name or sc.name + _override_suffix(req.overrides)
    plan = flight_plan.from_file(sc, system, cosim.model_variables(system, work), name)
    if not req.overrides and name in system.parameter_sets:
        _warn_if_drifted(system, plan)
    return plan


def _warn_if_drifted(system: SspSystem, plan: flight_plan.FlightPlan) -> None:
    """The SSP's set of the same name should be the file's (the files write it); say so if not."""
    packed = system.parameter_sets[plan.name]
    differs = sorted(
        f"{comp}.{var}"
        for comp in set(packed) | set(plan.values)
        for var in set(packed.get(comp, {})) | set(plan.values.get(comp, {}))
        if packed.get(comp, {}).get(var) != plan.values.get(comp, {}).get(var)
    )
    if differs:
        print(
            f"warning: {plan.name}: {system.path.name}'s parameter set differs from "
            f"{plan.source} ({', '.join(differs)}); flying the file (`scenarios --write-system`"
            " and pack update the SSP; `run --from-ssp` flies the set)",
            file=sys.stderr,
        )


def _scenario_files() -> list[Path]:
    """The shipped scenario files in their order, then every other one (examples/) by name."""
    from spanmorph_runner import system_file

    if not SCENARIOS.is_dir():
        return []
    shipped = system_file.shipped(ROOT)
    others = sorted(
        p for p in SCENARIOS.rglob("*.toml") if p not in shipped and p.name != "shipped.toml"
    )
    return shipped + others


def run_one(
    ssp: Path,
    token: str,
    out_root: Path,
    stop_s: float | None = None,
    step_s: float = 0.01,
    make_figures: bool = True,
    show_progress: bool = False,
    overrides: dict | None = None,
    name: str | None = None,
    from_ssp: bool = False,
    csv: bool = False,
) -> dict:
    """Fly one scenario into out_root/<name>/ and return its summary (`status` "ok", or
    "failed" with the departure or the refused step). Everything is written into a temporary
    folder of out_root that is moved into place when complete and removed in any case. Raises,
    writing nothing, when the file is refused, a component refuses initialisation (the vehicle's
    trim among them) or the run is interrupted; a previous result of that name is then removed,
    so that nothing stale looks like this run's."""
    system = read_ssp(ssp)
    req = Request(token, dict(overrides or {}), name, from_ssp)
    out_root.mkdir(parents=True, exist_ok=True)
    with staging.staging(out_root, Path(token).stem) as (work, stage):
        plan = make_plan(system, req, work)
        out = out_root / plan.name
        try:
            s = _fly_into(plan, work, stage, stop_s, step_s, make_figures, show_progress, csv)
        except BaseException:
            staging.remove_stale(out)
            raise
        staging.publish(stage, out)
    return s


def _fly_into(
    plan: flight_plan.FlightPlan,
    work: Path,
    stage: Path,
    stop_s: float | None,
    step_s: float,
    make_figures: bool,
    show_progress: bool,
    csv: bool = False,
) -> dict:
    """The flight of `plan` and its files (signals.parquet, signals.csv with `csv`, figures,
    summary.json, written last) in `stage`; the summary."""
    sc = plan.scenario
    stop_s = plan.duration_s if stop_s is None else stop_s
    check_steps(stop_s, step_s)
    disk_job = _start_disk_job(sc, stage) if make_figures else None
    t0 = time.perf_counter()
    try:
        run = fly_plan(plan, work, stop_s, step_s, Progress(plan.name, show_progress))
    except BaseException:
        if disk_job is not None:
            disk_job.cancel()
        raise
    t_sim = time.perf_counter() - t0
    s = summary.summarise(run, sc)
    s["source"] = plan.source
    s["limits"] = dataclasses.asdict(plan.limits)
    if run.stop is None:
        try:
            s["trim_end"] = summary.trim_table(
                cosim.trim_point(plan.system, plan.name, work, sc.target_radius_m)
            )
        except cosim.InitError as e:
            s["trim_end"], s["trim_end_error"] = {}, str(e)
    else:
        # A trim that cannot converge takes the vehicle's whole iteration budget (minutes):
        # not spent on a flight that already failed.
        s["trim_end"], s["trim_end_error"] = {}, "not computed: the flight failed"
    s["step_s"] = step_s
    s["wall_s"] = {"stepping": run.wall_s, "initialisation": run.init_wall_s, "run": t_sim}
    t1 = time.perf_counter()
    output.write_signals(run, stage, csv=csv)
    s["wall_s"]["signals"] = time.perf_counter() - t1
    if make_figures:
        t2 = time.perf_counter()
        failed = " FAILED" if run.stop is not None else ""
        figures.run_figures(
            run, stage, f"{plan.name} ({sc.airspeed_kt:g} kt, {sc.compensator}){failed}"
        )
        if disk_job is not None:
            try:
                disk_job.finish(f"{plan.name}: rotor disk at trim, {sc.airspeed_kt:g} kt")
            except disk.DiskError as e:
                print(f"{plan.name}: no rotor-disk figure: {e}", file=sys.stderr)
        s["wall_s"]["figures"] = time.perf_counter() - t2
    output.write_json(s, stage / "summary.json")
    return s


def check_steps(stop_s: float, step_s: float) -> None:
    """A stop time the communication step divides (both finite and > 0), before any work."""
    if not (math.isfinite(step_s) and step_s > 0.0):
        raise ValueError(f"--step {step_s:g}: must be a finite number of seconds > 0")
    if not (math.isfinite(stop_s) and stop_s > 0.0):
        raise ValueError(f"stop time {stop_s:g} s: must be a finite number of seconds > 0")
    n = round(stop_s / step_s)
    if n < 1 or abs(n * step_s - stop_s) > 1e-9 * max(stop_s, 1.0):
        raise ValueError(f"stop time {stop_s:g} s is not a whole number of {step_s:g} s steps")


def fly_plan(plan: flight_plan.FlightPlan, work: Path, stop_s: float, step_s: float, progress):
    """The flight of a plan: the trim sticks first when the controller is off (the sticks are
    then the runner's), the signals, the departure monitor; a refused step ends it as failed."""
    trim = None
    if not plan.controller_in_loop:
        trim = pilot.trim_sticks(cosim.trim_point(plan.system, plan.name, work))
    n = round(stop_s / step_s)
    signals = plan.signals(np.arange(n + 1) * step_s, trim)
    monitor = DepartureMonitor(plan.limits, plan.ground_speeds_held)
    try:
        return cosim.fly(
            plan.system,
            plan.name,
            work,
            stop_s,
            step_s,
            progress,
            signals=signals,
            monitor=monitor,
            watch=flight_plan.HEALTH,
        )
    except cosim.StepFailed as e:
        return e.partial


def _start_disk_job(sc, out: Path):
    """The rotor-disk trims beside the flight; `spanmorph disk` trims at its own configuration's
    weight and c.g. (18,300 lb, FS 358), so other weights get no disk figure rather than a wrong
    one."""
    if (sc.gross_weight_lb or 18300.0) != 18300.0 or (sc.cg_station_in or 358.0) != 358.0:
        print(
            f"{sc.name}: no rotor-disk figure: `spanmorph disk` trims at 18,300 lb and FS 358 only",
            file=sys.stderr,
        )
        return None
    try:
        return disk.DiskJob(
            out,
            sc.airspeed_kt,
            (sc.initial_radius_ft, sc.target_radius_ft),
            disk.CLI,
            altitude_ft=sc.altitude_ft,
            temperature_offset_k=sc.temperature_offset_k,
        )
    except disk.DiskError as e:
        print(f"{sc.name}: no rotor-disk figure: {e}", file=sys.stderr)
        return None


def _cmd_list(a) -> int:
    for name, sc in scenarios(read_ssp(a.ssp)).items():
        print(f"{name:<28} {sc.description}")
    return 0


def _cmd_variant(a) -> int:
    """A copy of the SSP whose SystemStructure.ssd flies `a.set` (for masters that open only the
    default SSD), written whole or not at all."""
    from spanmorph_runner.ssp import with_set_as_default

    out = Path(a.file).resolve()
    if not out.parent.is_dir():
        raise OSError(f"{out.parent}: no such folder")
    with tempfile.TemporaryDirectory(dir=out.parent) as tmp:
        part = with_set_as_default(a.ssp, a.set, Path(tmp) / out.name)
        part.replace(out)
    print(f"wrote {out}: {a.set} as its SystemStructure.ssd")
    return 0


def _cmd_scenarios(a) -> int:
    from spanmorph_runner import system_file
    from spanmorph_runner.scenario_schema import key_table_markdown

    if a.keys:
        print(key_table_markdown(), end="")
        return 0
    if a.write_system:
        for p in system_file.write_systems(ROOT):
            print(f"wrote {p}")
        return 0
    files = [Path(f) for f in a.check] if a.check else _scenario_files()
    system = read_ssp(a.ssp) if a.ssp.is_file() else None
    variables = None
    if system is not None:
        with tempfile.TemporaryDirectory() as work:
            variables = cosim.model_variables(system, Path(work))
    bad = 0
    for path in files:
        try:
            sc = scenario_file.load(path)
            if system is not None:
                flight_plan.from_file(sc, system, variables)
        except scenario_file.ScenarioError as e:
            bad += 1
            for line in str(e).splitlines():
                print(f"error: {line}", file=sys.stderr)
            continue
        rel = path.relative_to(SCENARIOS) if path.is_relative_to(SCENARIOS) else path
        print(f"{str(rel.with_suffix('')):<28} {sc.description or scenario_file.describe(sc)}")
    return EXIT_ERROR if bad else 0


def _print_summary(s: dict, out: Path) -> None:
    print("\n".join(summary.table_lines(s)))
    w = s["wall_s"]
    print(
        f"  wall: {w['run']:.2f} s run ({w['stepping']:.2f} s stepping), "
        f"{w['signals']:.2f} s signals, {w.get('figures', 0.0):.2f} s figures"
    )
    print(f"  results: {out / s['scenario']}/")
    if s["status"] == "failed":
        f = s["failure"]
        print(f"{s['scenario']}: FAILED ({f['cause']}): {f['reason']}", file=sys.stderr)


def _report_error(token: str, e: Exception) -> None:
    Progress.end_line()
    for line in str(e).splitlines() or [type(e).__name__]:
        print(
            f"error: {line}" if line.startswith(token) else f"error: {token}: {line}",
            file=sys.stderr,
        )


def _cmd_run(a) -> int:
    tokens = list(a.scenario) + list(a.scenario_file or [])
    if a.all:
        from spanmorph_runner import system_file

        tokens = (
            [p.stem for p in system_file.shipped(ROOT)]
            if not a.from_ssp
            else list(read_ssp(a.ssp).parameter_sets)
        )
    if not tokens:
        print(
            "name a scenario, give --scenario FILE or --all (see `list`, `scenarios`)",
            file=sys.stderr,
        )
        return EXIT_USAGE
    try:
        overrides = _overrides(a)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_USAGE
    if a.name and len(tokens) > 1:
        print("error: --name names one flight; several were given", file=sys.stderr)
        return EXIT_USAGE
    if a.name is not None and (not a.name or Path(a.name).name != a.name or a.name in ("..", ".")):
        print(f"error: --name {a.name!r}: a folder name, not a path", file=sys.stderr)
        return EXIT_USAGE
    if a.stop is not None:
        try:
            check_steps(a.stop, a.step)
        except ValueError as e:
            print(f"error: {e}", file=sys.stderr)
            return EXIT_USAGE
    read_ssp(a.ssp)  # a bad archive is one line before anything is started
    staging.writable_dir(a.out)
    show = sys.stderr.isatty() or a.progress
    args = (a.out, a.stop, a.step, not a.no_figures)
    extra = {"overrides": overrides, "name": a.name, "from_ssp": a.from_ssp, "csv": a.csv}
    results: dict[str, dict] = {}
    errors = 0
    if len(tokens) == 1 or a.jobs == 1:
        for tok in tokens:
            try:
                results[tok] = run_one(a.ssp, tok, *args, show, **extra)
            except FLIGHT_ERRORS as e:
                errors += 1
                _report_error(tok, e)
    else:
        progress = Progress(f"0/{len(tokens)} scenarios", show)
        with staging.WorkerPool(min(a.jobs, len(tokens))) as pool:
            futs = {pool.submit(run_one, a.ssp, tok, *args, False, **extra): tok for tok in tokens}
            pending = set(futs)
            while pending:
                progress(1.0 - len(pending) / len(tokens))
                # A second at most between redraws: the elapsed time moves on between flights.
                done, pending = wait(pending, timeout=1.0, return_when=FIRST_COMPLETED)
                for f in done:
                    try:
                        results[futs[f]] = f.result()
                    except FLIGHT_ERRORS as e:
                        errors += 1
                        _report_error(futs[f], e)
                progress.label = f"{len(tokens) - len(pending)}/{len(tokens)} scenarios"
            progress(1.0)
    for tok in tokens:
        if tok in results:
            _print_summary(results[tok], a.out)
    if errors:
        return EXIT_ERROR
    return EXIT_FAILED if any(s["status"] == "failed" for s in results.values()) else 0


def _overrides(a) -> dict:
    """Dotted key -> value from the scenario flags and `--set KEY=VALUE` (a TOML value; a bare
    word is a string)."""
    out = {
        k.removeprefix("o:"): v for k, v in vars(a).items() if k.startswith("o:") and v is not None
    }
    for item in a.set or []:
        k, sep, text = item.partition("=")
        if not sep or not k.strip():
            raise ValueError(f"--set {item!r}: expected KEY=VALUE")
        try:
            value = tomllib.loads(f"v = {text}")["v"]
        except tomllib.TOMLDecodeError:
            value = text
        out[k.strip()] = value
    return out


def _add_scenario_flags(r: argparse.ArgumentParser) -> None:
    g = r.add_argument_group("scenario keys (override the file's)")
    keys = scenario_schema.scalar_keys()
    for flag, dotted in scenario_schema.flags().items():
        tp, choices = scenario_schema.key_type(dotted)
        g.add_argument(
            flag,
            dest=f"o:{dotted}",
            type=finite_float if tp is float else tp,
            choices=choices or None,
            metavar=None if choices else tp.__name__.upper(),
            help=f"{dotted}: {keys[dotted].metadata['doc']}",
        )
    g.add_argument(
        "--set",
        action="append",
        metavar="KEY=VALUE",
        help="any key, VALUE in TOML: --set limits.bank_deg=80",
    )


def _cmd_eigen(a) -> int:
    from spanmorph_runner import eigen

    radii_ft = a.radii_ft or eigen.RADII_FT
    _check_cli(a.cli)
    staging.writable_dir(a.out / "eigen")
    for v in a.airspeed_kt:
        if a.loop in ("open", "both"):
            print(f"wrote {eigen.sweep(a.cli, a.out / 'eigen', v, radii_ft)}")
        if a.loop in ("closed", "both"):
            print(f"wrote {eigen.closed_sweep(a.cli, a.out / 'eigen', v, radii_ft)}")
    return 0


def _check_cli(cli: Path) -> None:
    """The `spanmorph` binary the command runs, before any folder is made."""
    if not cli.is_file():
        raise FileNotFoundError(f"--cli {cli}: missing (`cargo build --release -p spanmorph-cli`)")


def _cmd_sweep(a) -> int:
    from spanmorph_runner import sweep

    _check_cli(a.cli)
    staging.writable_dir(a.out / "sweep")
    for png in sweep.report_sweeps(a.cli, a.out / "sweep"):
        print(f"wrote {png}")
    return 0


def _cmd_report(a) -> int:
    from spanmorph_runner import report, system_file

    if a.doc.is_dir():
        print(f"error: --doc {a.doc}: a folder; the report is a file", file=sys.stderr)
        return EXIT_USAGE
    staging.writable_dir(a.doc.parent, "--doc's folder")
    expected = [p.stem for p in system_file.shipped(ROOT)]
    path, gaps = report.write_report(a.out, a.doc, a.ssp, expected)
    for line in gaps:
        print(f"warning: {line}", file=sys.stderr)
    print(f"wrote {path}")
    return 0


def main(argv: list[str] | None = None) -> int:
    p = Parser(prog="spanmorph_runner", description=__doc__)
    add_global_options(p, DEFAULT_SSP, ROOT / "results")
    sub = p.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="the scenarios (parameter sets) of the SSP").set_defaults(
        func=_cmd_list
    )
    v = sub.add_parser(
        "variant",
        help="a copy of the SSP whose SystemStructure.ssd flies one scenario (its variant SSD)",
    )
    v.add_argument("set", help="the scenario (parameter set), as `list` names it")
    v.add_argument("file", help="the .ssp to write")
    v.set_defaults(func=_cmd_variant)
    r = sub.add_parser("run", help="fly scenarios, write results/<scenario>/")
    r.add_argument(
        "scenario", nargs="*", help="scenario files or names (scenarios/<name>.toml, SSP sets)"
    )
    r.add_argument(
        "--scenario",
        dest="scenario_file",
        action="append",
        metavar="FILE",
        help="a scenario file (repeatable)",
    )
    r.add_argument("--all", action="store_true", help="every shipped scenario")
    r.add_argument(
        "--from-ssp",
        action="store_true",
        help="fly the SSP's parameter sets of those names as they stand (an edited .ssv)",
    )
    r.add_argument("--name", help="the results folder of the flight (default: the scenario's)")
    r.add_argument(
        "--stop", type=positive_float, help="stop time, s (default: the scenario's duration_s)"
    )
    r.add_argument(
        "--step",
        type=positive_float,
        default=0.01,
        help="communication step, s (default: %(default)s)",
    )
    r.add_argument(
        "--jobs",
        type=positive_int,
        default=os.cpu_count() or 1,
        help="processes for several scenarios",
    )
    r.add_argument("--no-figures", action="store_true")
    r.add_argument(
        "--csv",
        action="store_true",
        help="also write signals.csv (every signal as text) beside signals.parquet",
    )
    r.add_argument("--progress", action="store_true", help="progress bar even when not a terminal")
    _add_scenario_flags(r)
    r.set_defaults(func=_cmd_run)
    sc = sub.add_parser("scenarios", help="the scenario files: list, check, write the SSP's sets")
    sc.add_argument("--check", nargs="+", metavar="FILE", help="check these files only")
    sc.add_argument(
        "--write-system",
        action="store_true",
        help="write the parameter sets of systems/*.toml from the shipped scenario files",
    )
    sc.add_argument("--keys", action="store_true", help="print the table of keys (markdown)")
    sc.set_defaults(func=_cmd_scenarios)
    e = sub.add_parser(
        "eigen", help="open- and closed-loop eigenvalues vs R_span -> results/eigen/"
    )
    e.add_argument("--cli", type=Path, default=ROOT / "target" / "release" / "spanmorph")
    e.add_argument("--airspeed-kt", type=finite_float, nargs="+", default=[40.0, 0.0])
    e.add_argument(
        "--radii-ft",
        type=finite_float,
        nargs="+",
        help="rotor radii, ft (default: 22.8 24.0 25.4 26.8 28.4 30.0 31.5)",
    )
    e.add_argument(
        "--loop",
        choices=["open", "closed", "both"],
        default="both",
        help="open loop (spanmorph linearize), closed loop (spanmorph robustness) or both",
    )
    e.set_defaults(func=_cmd_eigen)
    sw = sub.add_parser(
        "sweep", help="trim vs R_span and vs airspeed (spanmorph sweep) -> results/sweep/"
    )
    sw.add_argument("--cli", type=Path, default=ROOT / "target" / "release" / "spanmorph")
    sw.set_defaults(func=_cmd_sweep)
    rep = sub.add_parser("report", help="write docs/results.md from results/")
    rep.add_argument("--doc", type=Path, default=ROOT / "docs" / "results.md")
    rep.set_defaults(func=_cmd_report)
    from spanmorph_runner.hq import command as hq

    hq.add_parser(sub, ROOT)
    from spanmorph_runner import acceptance

    acceptance.add_parser(sub)
    from spanmorph_runner.campaign import command as campaign

    campaign.add_parser(sub)
    for command in sub.choices.values():
        add_global_options(command, None, None)
    a = p.parse_args(argv)
    a.ssp, a.out = a.ssp.resolve(), a.out.resolve()  # fmpy needs absolute resource URIs
    try:
        return a.func(a)
    except (*FLIGHT_ERRORS, RuntimeError) as e:
        for line in str(e).splitlines() or [type(e).__name__]:
            print(f"error: {line}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        Progress.end_line()
        print("error: interrupted; nothing of the unfinished work was kept", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as e:
        if os.environ.get("SPANMORPH_TRACEBACK"):
            raise
        print(
            f"error: {type(e).__name__}: {e} (a fault of the runner; "
            "SPANMORPH_TRACEBACK=1 shows where)",
            file=sys.stderr,
        )
        return EXIT_ERROR
