"""A child process that plays sequences of FMI 2.0 calls on fresh instances of one FMU, for the
property-based test (`test_fmi_sequences.py`): if a call crashes the library, only this process
dies, and the test sees which sequence did it.

`python -m harness.fmi_sequences <unpacked-fmu-dir> [<unpacked-fmi3-fmu-dir>]` (the second: play
through the FMI 3.0 archive's binary, `harness.fmi3`) reads one JSON sequence per line on stdin
and answers one JSON line per sequence: per call its name, status and the records the FMU logged
during it. A sequence is a list of `[name, args...]` (see `CALLS`); each runs on its own
instance, freed with every FMU state it still holds when the sequence ends. FMU states are named
by their index in the instance's list of states: the harness passes only states it holds (a
pointer the master already freed is beyond what any FMU can check).
"""

from __future__ import annotations

import json
import sys
from ctypes import c_void_p
from pathlib import Path

from harness import fmi3
from harness.fmi2 import OK, Fmi2Library, Instance, read_unpacked


def _float(x):
    """JSON has no NaN or infinity: they travel as strings."""
    return float(x) if isinstance(x, str) else x


class Player:
    def __init__(self, root: Path, fmi3_root: Path | None = None):
        self.fmu = read_unpacked(root)
        self.fmi3_root = fmi3_root
        if fmi3_root is None:
            self.lib = Fmi2Library(self.fmu.so_path)
        else:
            so = fmi3_root / "binaries" / "x86_64-linux" / f"{self.fmu.model_identifier}.so"
            self.lib = fmi3.load(so)

    def instance(self):
        if self.fmi3_root is None:
            return Instance(self.lib, self.fmu.guid, self.fmu.resource_uri, name="prop")
        return fmi3.Instance(self.lib, self.fmu.guid, f"{self.fmi3_root / 'resources'}/", "prop")

    def play(self, sequence: list[list]) -> list[dict]:
        inst = self.instance()
        assert inst, "the instantiation returned NULL"
        states: list[c_void_p] = []
        blobs: list[bytes] = []
        out = []
        try:
            for name, *args in sequence:
                inst.logger.clear()
                status = CALLS[name](inst, states, blobs, *args)
                records = [[r.status, r.category, r.message] for r in inst.logger.records]
                out.append({"call": name, "status": status, "log": records})
        finally:
            for s in states:
                inst.free_state(s)
            inst.free()
        return out


def _setup(inst, _s, _b, start, stop):
    return inst.setup(_float(start), None if stop is None else _float(stop))


def _step(inst, _s, _b, t, h):
    return inst.do_step(_float(t), _float(h))


def _set(ty):
    def call(inst, _s, _b, vrs, values):
        conv = _float if ty == "Real" else int
        return inst.set(ty, vrs, [conv(v) for v in values])

    return call


def _get(ty):
    def call(inst, _s, _b, vrs):
        return inst.get(ty, vrs)[0]

    return call


def _get_state(inst, states, _b):
    status, state = inst.get_state()
    if status == OK:
        states.append(state)
    return status


def _set_state(inst, states, _b, i):
    return inst.set_state(states[i % len(states)] if states else c_void_p(None))


def _free_state(inst, states, _b, i):
    if not states:
        return inst.free_state(c_void_p(None))
    return inst.free_state(states.pop(i % len(states)))


def _serialize(inst, states, blobs, i):
    if not states:
        return inst.serialize(c_void_p(None))[0]
    status, data = inst.serialize(states[i % len(states)])
    if status == OK:
        blobs.append(data)
    return status


def _deserialize(inst, states, blobs, i, flips):
    """A blob the FMU serialized (or nothing), its bytes at `flips` positions inverted."""
    data = bytearray(blobs[i % len(blobs)]) if blobs else bytearray(b"\0" * 8)
    for k in flips:
        if data:
            data[k % len(data)] ^= 0xFF
    status, state = inst.deserialize(bytes(data))
    if status == OK:
        states.append(state)
    return status


CALLS = (
    {
        "setup": _setup,
        "enter": lambda inst, _s, _b: inst.enter_init(),
        "exit": lambda inst, _s, _b: inst.exit_init(),
        "step": _step,
        "terminate": lambda inst, _s, _b: inst.terminate(),
        "reset": lambda inst, _s, _b: inst.reset(),
        "logging": lambda inst, _s, _b, on, cats: inst.set_debug_logging(on, cats),
        "get_state": _get_state,
        "set_state": _set_state,
        "free_state": _free_state,
        "serialize": _serialize,
        "deserialize": _deserialize,
    }
    | {f"set_{t}": _set(t) for t in ("Real", "Integer", "Boolean")}
    | {f"get_{t}": _get(t) for t in ("Real", "Integer", "Boolean")}
)


def main() -> int:
    player = Player(Path(sys.argv[1]), Path(sys.argv[2]) if len(sys.argv) > 2 else None)
    for line in sys.stdin:
        print(json.dumps(player.play(json.loads(line))), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
