"""Misuse scenarios driven through raw ctypes, one per child process.

`python -m harness.misuse <case> <unpacked-fmu-dir> --out result.json` runs one case and writes what
happened: the status of the offending call, values read before and after, every logged record, and
whether a fresh instance still works afterwards (the process and the library survived).

The cases work on any FMU of the project: the variables they misuse are picked by role from the
model description (the first Real input, output, fixed and tunable parameter), and the result
names them so the test can ask for the name in the logged reason.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from harness.cases import CaseBase, case_arguments, cases_of, write_result
from harness.fmi2 import ERROR, OK, Instance, Logger

BAD_GUID = "{00000000-0000-0000-0000-000000000000}"
H_S = 0.01
MISSING_ROLE_EXIT = 3


class MissingRole(Exception):
    """The FMU has no variable for this case (the test skips it)."""


ROLES = {
    "input": lambda v: v.causality == "input",
    "output": lambda v: v.causality == "output",
    "fixed": lambda v: v.causality == "parameter" and v.variability == "fixed",
    "tunable": lambda v: v.causality == "parameter" and v.variability == "tunable",
}


def pick_roles(variables) -> dict[str, str]:
    """The first Real variable of each role, in model-description order."""
    names = {}
    for role, test in ROLES.items():
        match = [v.name for v in variables.values() if v.type == "Real" and test(v)]
        if match:
            names[role] = match[0]
    return names


class Case(CaseBase):
    def __init__(self, root: Path):
        super().__init__(root)
        self.names = pick_roles(self.fmu.variables)
        self.result["names"] = self.names

    def role(self, role: str) -> int:
        """Value reference of the variable playing `role` (the case needs one)."""
        if role not in self.names:
            raise MissingRole(role)
        return self.vr(self.names[role])

    def other_valid_value(self, role: str) -> float:
        """A value inside [min, max] and different from the start value."""
        v = self.fmu.var(self.names[role])
        start = float(v.start)
        if v.max is not None and float(v.max) != start:
            return (start + float(v.max)) / 2.0
        if v.min is not None and float(v.min) != start:
            return (start + float(v.min)) / 2.0
        return start + 1.0

    def new(self, name: str = "misuse", guid: str | None = None) -> Instance:
        return Instance(
            self.lib, guid or self.fmu.guid, self.fmu.resource_uri, name=name, logger=self.logger
        )

    def initialised(self) -> Instance:
        inst = self.new()
        assert inst, f"fmi2Instantiate failed: {self.logger.messages()}"
        inst.initialize(0.0)
        return inst

    def run_steps(self, inst: Instance, n: int) -> float:
        t = 0.0
        for k in range(n):
            assert inst.do_step(t, H_S) == OK, self.logger.messages()
            t = (k + 1) * H_S
        return t

    def fresh_instance_works(self) -> bool:
        """A new instance in the same process instantiates, initialises and steps."""
        inst = Instance(
            self.lib, self.fmu.guid, self.fmu.resource_uri, name="after", logger=Logger()
        )
        if not inst:
            return False
        ok = (
            inst.setup(0.0) == OK
            and inst.enter_init() == OK
            and inst.exit_init() == OK
            and inst.do_step(0.0, H_S) == OK
        )
        inst.free()
        return ok

    def observe(self, inst: Instance) -> dict:
        """Status and values of the output and input roles."""
        roles = [r for r in ("output", "input") if r in self.names]
        status, values = inst.get_real([self.role(r) for r in roles])
        return {"status": status, **dict(zip(roles, values, strict=True))}


def case_wrong_guid(c: Case) -> None:
    inst = c.new(guid=BAD_GUID)
    c.result["handle_null"] = not inst
    inst.free()


def case_dostep_before_init(c: Case) -> None:
    inst = c.new()
    c.result["status"] = inst.do_step(0.0, H_S)
    inst.free()


def case_exit_init_without_enter(c: Case) -> None:
    inst = c.new()
    c.result["status"] = inst.exit_init()
    inst.free()


def case_nan_input(c: Case) -> None:
    inst = c.initialised()
    c.run_steps(inst, 10)
    vr = c.role("input")
    c.result["before"] = c.observe(inst)
    c.result["status"] = inst.set_real([vr], [math.nan])
    c.result["after"] = c.observe(inst)
    inst.free()


def case_inf_parameter(c: Case) -> None:
    vr = c.role("fixed")
    inst = c.new()
    c.result["status"] = inst.set_real([vr], [math.inf])
    # After fmi2Error the instance is in the Error state, where Get is allowed (FMI 2.0, 4.2.4).
    status, (value,) = inst.get_real([vr])
    c.result["after"] = {"status": status, "fixed": value}
    inst.free()


def _step_with(c: Case, h: float) -> None:
    inst = c.initialised()
    c.result["status"] = inst.do_step(0.0, h)
    inst.free()


def case_step_zero(c: Case) -> None:
    _step_with(c, 0.0)


def case_step_negative(c: Case) -> None:
    _step_with(c, -H_S)


def case_step_nan(c: Case) -> None:
    _step_with(c, math.nan)


def case_set_output(c: Case) -> None:
    vr = c.role("output")
    inst = c.initialised()
    c.run_steps(inst, 5)
    c.result["before"] = inst.get_real([vr])[1][0]
    c.result["status"] = inst.set_real([vr], [c.result["before"] + 1.0])
    c.result["after"] = inst.get_real([vr])[1][0]
    inst.free()


def case_set_fixed_parameter(c: Case) -> None:
    vr = c.role("fixed")
    inst = c.initialised()
    c.result["before"] = inst.get_real([vr])[1][0]
    c.result["status"] = inst.set_real([vr], [c.other_valid_value("fixed")])
    c.result["after"] = inst.get_real([vr])[1][0]
    inst.free()


def case_set_tunable_parameter(c: Case) -> None:
    """The positive control of the two above: a tunable parameter may change after init."""
    vr = c.role("tunable")
    inst = c.initialised()
    c.result["value"] = c.other_valid_value("tunable")
    c.result["status"] = inst.set_real([vr], [c.result["value"]])
    c.result["after"] = inst.get_real([vr])[1][0]
    inst.free()


def case_reset_after_error(c: Case) -> None:
    """fmi2Reset leaves the Error state and restores start values: a run after it equals a run
    on a fresh instance (the first run had another value of a fixed parameter)."""
    fixed, bad = c.role("fixed"), c.role("input")
    inst = c.new()
    assert inst.set_real([fixed], [c.other_valid_value("fixed")]) == OK
    inst.initialize(0.0)
    c.run_steps(inst, 10)
    c.result["status"] = inst.set_real([bad], [math.nan])
    c.result["reset"] = inst.reset()
    vrs = [c.role("output"), fixed]
    rows = {}
    for label, target in [("after_reset", inst), ("fresh", c.new("fresh"))]:
        target.initialize(0.0)
        t_steps = []
        for k in range(200):
            assert target.do_step(k * 0.05, 0.05) == OK, c.logger.messages()
            if k % 20 == 19:
                t_steps.append(target.get_real(vrs)[1])
        rows[label] = t_steps
        target.free()
    c.result.update(rows)


def resource_location_forms(root: Path) -> dict[str, str | None]:
    """The resource-location spellings masters really pass (fmi.md, exporter checklist 5)."""
    res = (root / "resources").resolve()
    p = str(res)
    return {
        "NULL": None,
        "empty": "",
        "file:/p": "file:" + p,
        "file:///p": "file://" + p,
        "file:////p (ecos)": "file:///" + p,
        "file://localhost/p": "file://localhost" + p,
        "trailing slash": res.as_uri() + "/",
        "percent-encoded": "file://" + p.replace("/", "%2F").replace("%2F", "/", 1),
        "missing folder": (res / "no-such-folder").as_uri(),
    }


# FMUs that cannot initialise without a file in their resources folder, and those files: with no
# folder they may fail fmi2ExitInitializationMode, with fmi2Error and a log line naming the file.
REQUIRED_RESOURCES = {"DynamicInversionFCS": ["inversion_schedule.json"]}
# The forms above that give the FMU no usable resources folder.
NO_FOLDER_FORMS = ["NULL", "empty", "missing folder"]


def case_resource_locations(c: Case) -> None:
    """Every form instantiates; the outcome of initialising and stepping, and the error lines
    logged, per form."""
    outcome, errors = {}, {}
    for label, uri in resource_location_forms(c.fmu.root).items():
        log = Logger()
        inst = Instance(c.lib, c.fmu.guid, uri, name="res", logger=log)
        if not inst:
            outcome[label] = "fmi2Instantiate returned NULL"
        elif not (inst.setup(0.0) == OK and inst.enter_init() == OK):
            outcome[label] = "failed before fmi2ExitInitializationMode"
        elif (status := inst.exit_init()) != OK:
            outcome[label] = "init error" if status == ERROR else f"init status {status}"
        else:
            outcome[label] = "ok" if inst.do_step(0.0, H_S) == OK else "failed after init"
        errors[label] = log.messages(ERROR)
        c.logger.records.extend(log.records)
        inst.free()
    c.result["outcome"] = outcome
    c.result["errors"] = errors
    c.result["required"] = REQUIRED_RESOURCES.get(c.fmu.model_identifier, [])
    c.result["status"] = OK if all(v == "ok" for v in outcome.values()) else ERROR


def _quiet_run(c: Case, logging_on: bool, categories: list[str] | None) -> list[dict]:
    """A normal run (init, 20 steps, terminate); the records it logged."""
    log = Logger()
    inst = Instance(
        c.lib, c.fmu.guid, c.fmu.resource_uri, name="log", logging_on=logging_on, logger=log
    )
    if categories is not None:
        assert inst.set_debug_logging(True, categories) == OK, log.messages()
    log.clear()
    inst.initialize(0.0)
    c.run_steps(inst, 20)
    inst.terminate()
    inst.free()
    return [r.__dict__ for r in log.records]


def case_logging_filters(c: Case) -> None:
    """loggingOn and fmi2SetDebugLogging decide what is logged."""
    inst = c.new()
    c.result["declared"] = c.fmu.log_categories
    c.result["accept_declared"] = inst.set_debug_logging(True, c.fmu.log_categories)
    c.result["accept_all"] = inst.set_debug_logging(True, [])
    inst.free()
    c.result["off"] = _quiet_run(c, logging_on=False, categories=None)
    c.result["errors_only"] = _quiet_run(c, logging_on=True, categories=["logStatusError"])
    c.result["everything"] = _quiet_run(c, logging_on=True, categories=[])
    c.result["status"] = OK


UNKNOWN_VR = 987654


def case_unknown_vr_get(c: Case) -> None:
    inst = c.initialised()
    c.result["status"] = inst.get_real([UNKNOWN_VR])[0]
    inst.free()


def case_unknown_vr_set(c: Case) -> None:
    inst = c.initialised()
    c.result["status"] = inst.set_real([UNKNOWN_VR], [1.0])
    inst.free()


def case_null_arrays(c: Case) -> None:
    """nvr == 0 with NULL arrays, for every type and both directions, before and after init."""
    statuses = {}
    inst = c.new()
    lib = c.lib.lib
    for phase in ["instantiated", "initialisation", "stepComplete"]:
        if phase == "initialisation":
            inst.setup(0.0)
            inst.enter_init()
        elif phase == "stepComplete":
            inst.exit_init()
        for ty in ["Real", "Integer", "Boolean", "String"]:
            for op in ["Get", "Set"]:
                if op == "Get" and phase == "instantiated":
                    continue  # Get is not allowed before initialisation mode
                statuses[f"{phase}:fmi2{op}{ty}"] = getattr(lib, f"fmi2{op}{ty}")(
                    inst.handle, None, 0, None
                )
    c.result["statuses"] = statuses
    c.result["status"] = max(statuses.values())
    inst.free()


CASES = cases_of(globals())


def main(argv: list[str] | None = None) -> int:
    a = case_arguments(CASES, argv)
    c = Case(a.root)
    try:
        CASES[a.case](c)
    except MissingRole as e:
        print(f"{c.fmu.model_identifier} has no Real variable of role {e}", file=sys.stderr)
        return MISSING_ROLE_EXIT
    c.result["survived"] = c.fresh_instance_works()
    write_result(c, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
