"""Misuse scenarios driven through raw ctypes, one per child process.

`python -m harness.misuse <case> <unpacked-fmu-dir> --out result.json` runs one case and writes what
happened: the status of the offending call, values read before and after, every logged record, and
whether a fresh instance still works afterwards (the process and the library survived).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from harness.fmi2 import OK, Fmi2Library, Instance, Logger, read_unpacked

BAD_GUID = "{00000000-0000-0000-0000-000000000000}"
H_S = 0.01


class Case:
    def __init__(self, root: Path):
        self.fmu = read_unpacked(root)
        self.lib = Fmi2Library(self.fmu.so_path)
        self.logger = Logger()
        self.result: dict = {}

    def vr(self, name: str) -> int:
        return self.fmu.var(name).vr

    def new(self, name: str = "misuse", guid: str | None = None) -> Instance:
        return Instance(self.lib, guid or self.fmu.guid, self.fmu.resource_uri, name=name,
                        logger=self.logger)  # fmt: skip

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
        inst = Instance(self.lib, self.fmu.guid, self.fmu.resource_uri, name="after",
                        logger=Logger())  # fmt: skip
        if not inst:
            return False
        ok = (inst.setup(0.0) == OK and inst.enter_init() == OK and inst.exit_init() == OK
              and inst.do_step(0.0, H_S) == OK)  # fmt: skip
        inst.free()
        return ok

    def radius(self, inst: Instance) -> dict:
        names = ["rotor.radius", "command.radius"]
        status, values = inst.get_real([self.vr(n) for n in names])
        return {"status": status, **dict(zip(names, values))}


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
    c.result["before"] = c.radius(inst)
    c.result["status"] = inst.set_real([c.vr("command.radius")], [math.nan])
    c.result["after"] = c.radius(inst)
    inst.free()


def case_inf_parameter(c: Case) -> None:
    inst = c.new()
    vr = c.vr("profile.targetRadius")
    c.result["status"] = inst.set_real([vr], [math.inf])
    # Instantiated is not a state where Get is allowed; read back in initialisation mode.
    inst.setup(0.0)
    inst.enter_init()
    status, (value,) = inst.get_real([vr])
    c.result["after"] = {"status": status, "profile.targetRadius": value}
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
    inst = c.initialised()
    c.run_steps(inst, 5)
    vr = c.vr("rotor.radius")
    c.result["before"] = inst.get_real([vr])[1][0]
    c.result["status"] = inst.set_real([vr], [7.5])
    c.result["after"] = inst.get_real([vr])[1][0]
    inst.free()


def case_set_fixed_parameter(c: Case) -> None:
    inst = c.initialised()
    vr = c.vr("profile.targetRadius")
    c.result["before"] = inst.get_real([vr])[1][0]
    c.result["status"] = inst.set_real([vr], [7.0])
    c.result["after"] = inst.get_real([vr])[1][0]
    inst.free()


def case_set_tunable_parameter(c: Case) -> None:
    """The positive control of the two above: a tunable parameter may change after init."""
    inst = c.initialised()
    vr = c.vr("limits.rate")
    c.result["status"] = inst.set_real([vr], [0.05])
    c.result["after"] = inst.get_real([vr])[1][0]
    inst.free()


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


CASES = {name[len("case_"):]: f for name, f in globals().items() if name.startswith("case_")}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser()
    p.add_argument("case", choices=sorted(CASES))
    p.add_argument("root", type=Path)
    p.add_argument("--out", type=Path, required=True)
    a = p.parse_args(argv)
    c = Case(a.root)
    CASES[a.case](c)
    c.result["survived"] = c.fresh_instance_works()
    c.result["log"] = [r.__dict__ for r in c.logger.records]
    a.out.write_text(json.dumps(c.result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
