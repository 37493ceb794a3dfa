"""FMU state across processes.

save    <dir> --state-file F --out R : run to the split step, serialize the state to F, then
                                       continue (the uninterrupted trajectory) and also replay
                                       the rest after fmi2SetFMUstate in the same process
restore <dir> --state-file F --out R : fresh process and instance: deserialize F, set it,
                                       continue from the split step
refuse  <dir> --state-file F --mode M --out R : deserialize damaged bytes (M: flip-middle,
                                       flip-last, truncate-1, truncate-half, empty)

--params (JSON start values), --split, --steps and --all-outputs choose the run; the defaults
are SpanActuator with the rate limit active at the split (45 s, the limit acts from ~37 s).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from harness import drive
from harness.fmi2 import OK, Fmi2Library, Instance, read_unpacked

H_S = 0.05
SPLIT_STEP = 900  # 45 s: in the middle of the ramp, where the state matters
N_STEPS = 1800  # 90 s
PARAMS = {"profile.startTime": 20.0, "limits.rate": 0.025}  # the rate limit is active at the split


class Run:
    def __init__(self, fmu, lib, params: dict, split: int, n_steps: int, all_outputs: bool):
        self.fmu, self.lib, self.params = fmu, lib, params
        self.split, self.n_steps = split, n_steps
        self.outputs = drive.real_outputs(fmu) if all_outputs else None

    def instance(self) -> Instance:
        inst = Instance(self.lib, self.fmu.guid, self.fmu.resource_uri, name="state")
        drive.start(self.fmu, inst, self.params)
        return inst

    def steps(self, inst: Instance, first: int, last: int) -> list[list[float]]:
        return drive.steps(self.fmu, inst, first, last, H_S, self.outputs)


def save(run: Run, state_file: Path) -> dict:
    inst = run.instance()
    before = run.steps(inst, 0, run.split)
    status, state = inst.get_state()
    assert status == OK, inst.logger.messages()
    status, data = inst.serialize(state)
    assert status == OK and data, inst.logger.messages()
    state_file.write_bytes(data)
    uninterrupted = run.steps(inst, run.split, run.n_steps)
    assert inst.set_state(state) == OK, inst.logger.messages()
    replayed = run.steps(inst, run.split, run.n_steps)
    assert inst.free_state(state) == OK
    inst.free()
    return {
        "before": before,
        "uninterrupted": uninterrupted,
        "replayed": replayed,
        "size": len(data),
    }


def restore(run: Run, state_file: Path) -> dict:
    inst = run.instance()
    status, state = inst.deserialize(state_file.read_bytes())
    assert status == OK, inst.logger.messages()
    assert inst.set_state(state) == OK, inst.logger.messages()
    restored = run.steps(inst, run.split, run.n_steps)
    inst.free_state(state)
    inst.free()
    return {"restored": restored}


def damage(data: bytes, mode: str) -> bytes:
    if mode == "flip-middle":
        i = len(data) // 2
        return data[:i] + bytes([data[i] ^ 0x5A]) + data[i + 1 :]
    if mode == "flip-last":
        return data[:-1] + bytes([data[-1] ^ 0x01])
    if mode == "truncate-1":
        return data[:-1]
    if mode == "truncate-half":
        return data[: len(data) // 2]
    if mode == "empty":
        return b""
    raise ValueError(mode)


def refuse(run: Run, state_file: Path, mode: str) -> dict:
    inst = run.instance()
    status, state = inst.deserialize(damage(state_file.read_bytes(), mode))
    result = {"deserialize": status, "set": None}
    if status == OK:  # it should not be, but then see whether the bogus state is accepted
        result["set"] = inst.set_state(state)
    result["log"] = [r.__dict__ for r in inst.logger.records]
    inst.free()
    return result


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser()
    p.add_argument("action", choices=["save", "restore", "refuse"])
    p.add_argument("root", type=Path)
    p.add_argument("--state-file", type=Path, required=True)
    p.add_argument("--mode")
    p.add_argument("--params", help="JSON start values (default: the rate-limited actuator case)")
    p.add_argument("--split", type=int, default=SPLIT_STEP)
    p.add_argument("--steps", type=int, default=N_STEPS)
    p.add_argument("--all-outputs", action="store_true", help="record every Real output")
    p.add_argument("--out", type=Path, required=True)
    a = p.parse_args(argv)
    fmu = read_unpacked(a.root)
    params = PARAMS if a.params is None else json.loads(a.params)
    run = Run(fmu, Fmi2Library(fmu.so_path), params, a.split, a.steps, a.all_outputs)
    if a.action == "save":
        result = save(run, a.state_file)
    elif a.action == "restore":
        result = restore(run, a.state_file)
    else:
        result = refuse(run, a.state_file, a.mode)
    a.out.write_text(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
