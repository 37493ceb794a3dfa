"""DynamicInversionFCS scenarios through raw ctypes, one per child process.

`python -m harness.controller_cases <case> <unpacked-fmu-dir> --out result.json [--arg X]` runs
one case and writes what happened (statuses, values, the log) as JSON (harness.cases), like
harness.misuse: a crash of the FMU is then a test failure with a reason instead of the death of
pytest.
"""

from __future__ import annotations

import ctypes
import json
import math
import sys
from pathlib import Path

from harness.cases import CaseBase, case_arguments, cases_of, write_result
from harness.fmi2 import OK, Instance, fmi2ValueReference

H_S = 0.01
STICKS = ["stick.lateral", "stick.longitudinal", "stick.collective", "pedal", "throttle"]


class Case(CaseBase):
    def __init__(self, root: Path, arg: str | None):
        super().__init__(root)
        self.arg = arg
        self.outputs = [
            v.name
            for v in self.fmu.variables.values()
            if v.causality == "output" and v.type == "Real"
        ]

    def new(self, name: str = "fcs") -> Instance:
        inst = Instance(
            self.lib, self.fmu.guid, self.fmu.resource_uri, name=name, logger=self.logger
        )
        assert inst, f"fmi2Instantiate failed: {self.logger.messages()}"
        return inst

    def set_string(self, inst: Instance, name: str, value: str) -> int:
        vr_arr = (fmi2ValueReference * 1)(self.vr(name))
        val_arr = (ctypes.c_char_p * 1)(value.encode())
        return self.lib.lib.fmi2SetString(inst.handle, vr_arr, 1, val_arr)

    def read(self, inst: Instance, names: list[str]) -> list[float]:
        status, values = inst.get_real([self.vr(n) for n in names])
        assert status == OK, self.logger.messages()
        return values

    def steps(self, inst: Instance, first: int, n: int) -> list[list[float]]:
        rows = []
        for k in range(first, first + n):
            assert inst.do_step(k * H_S, H_S) == OK, self.logger.messages()
            rows.append(self.read(inst, self.outputs))
        return rows


def case_nan_command(c: Case) -> None:
    """NaN into a pilot command after 50 steps: the status, the command read back, and every
    Real output beside a twin that never saw the NaN. (The refusal puts the instance in the
    Error state, where only Get, FMU-state restore, Reset and Free are allowed: it cannot step
    on, so the outputs, which include the filter references, the errors and the pseudo-commands,
    are what shows the state.)"""
    name = c.arg or "command.verticalSpeed"
    a, b = c.new("a"), c.new("b")
    for inst in (a, b):
        inst.initialize(0.0)
    c.steps(a, 0, 50)
    c.steps(b, 0, 50)
    c.result["before"] = c.read(a, [name])[0]
    c.result["status"] = a.set_real([c.vr(name)], [math.nan])
    c.result["after"] = c.read(a, [name])[0]
    c.result["outputs_after_refusal"] = c.read(a, c.outputs)
    c.result["twin_outputs"] = c.read(b, c.outputs)
    a.free()
    b.free()


def case_fixed_after_init(c: Case) -> None:
    """heave.compensator (fixed) written after initialisation."""
    inst = c.new()
    inst.initialize(0.0)
    vr = [c.vr("heave.compensator")]
    c.result["before"] = inst.get("Integer", vr)[1][0]
    c.result["status"] = inst.set("Integer", vr, [1])
    c.result["after"] = inst.get("Integer", vr)[1][0]
    inst.free()


def case_heave_compensator_3(c: Case) -> None:
    """heave.compensator = 3 (neither PI nor PII) before initialisation; the status of the set
    and, if it was taken, of the initialisation."""
    inst = c.new()
    c.result["set_status"] = inst.set("Integer", [c.vr("heave.compensator")], [3])
    statuses = [inst.setup(0.0), inst.enter_init(), inst.exit_init()]
    c.result["init_statuses"] = statuses
    c.result["status"] = max([c.result["set_status"], *statuses])
    inst.free()


def case_model_file(c: Case) -> None:
    """model.inversion = 4 and model.file = the case argument; the statuses of initialisation."""
    inst = c.new()
    assert inst.set("Integer", [c.vr("model.inversion")], [4]) == OK
    c.result["set_status"] = c.set_string(inst, "model.file", c.arg or "")
    statuses = [inst.setup(0.0), inst.enter_init(), inst.exit_init()]
    c.result["init_statuses"] = statuses
    c.result["status"] = statuses[-1]
    if statuses[-1] == OK:
        c.steps(inst, 0, 5)
    inst.free()


def case_open_loop_step(c: Case) -> None:
    """Open loop: the measurement and trim-stick inputs held at the values given (JSON
    {"name": ..., "value": ..., "inputs": {...}, "steps": n}); n steps with the command named
    held at `value` from t = 0, and n steps without it; the sticks at the end of each run."""
    spec = json.loads(c.arg)
    for label, value in [("step", spec["value"]), ("baseline", 0.0)]:
        inst = c.new(label)
        held = spec.get("inputs", {})
        assert inst.set_real([c.vr(k) for k in held], list(held.values())) == OK
        inst.initialize(0.0)
        assert inst.set_real([c.vr(spec["name"])], [value]) == OK, c.logger.messages()
        c.steps(inst, 0, spec["steps"])
        c.result[label] = dict(zip(STICKS, c.read(inst, STICKS), strict=True))
        inst.free()


CASES = cases_of(globals())


def main(argv: list[str] | None = None) -> int:
    a = case_arguments(CASES, argv, with_arg=True)
    c = Case(a.root, a.arg)
    CASES[a.case](c)
    c.result["outputs"] = c.outputs
    write_result(c, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
