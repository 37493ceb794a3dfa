"""Cost of one co-simulation exchange with SpanActuator: fmi2SetReal + fmi2DoStep + fmi2GetReal.

Measured two ways on the same FMU: through fmpy's low-level `FMU2Slave` API (what a Python master
pays) and through raw ctypes with pre-built argument arrays (the floor for any Python caller).
The FMU follows its external command input, so every SetReal changes what DoStep computes.
Not a test: prints nanoseconds per exchange (best of several repeats, to damp machine noise).

    PYTHONPATH=python/tests .venv/bin/python python/bench/fmi_overhead.py [dist/SpanActuator.fmu]
"""

from __future__ import annotations

import argparse
import ctypes
import tempfile
import time
from pathlib import Path

from harness.fmi2 import OK, Fmi2Library, Instance, fmi2ValueReference, unpack_fmu
from harness.paths import DIST_DIR

H_S = 0.01


def bench_fmpy(fmu_path: Path, root: Path, n: int) -> float:
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu_path))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=str(root),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="bench",
    )
    slave.instantiate()
    slave.setBoolean([vrs["command.useExternal"]], [True])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    cmd, out = [vrs["command.radius"]], [vrs["rotor.radius"]]
    t = 0.0
    start = time.perf_counter_ns()
    for k in range(n):
        slave.setReal(cmd, [8.0 + 1e-3 * (k & 7)])
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=H_S)
        slave.getReal(out)
        t += H_S
    elapsed = time.perf_counter_ns() - start
    slave.terminate()
    slave.freeInstance()
    return elapsed / n


def bench_ctypes(root: Path, n: int) -> float:
    from harness.fmi2 import read_unpacked

    fmu = read_unpacked(root)
    lib = Fmi2Library(fmu.so_path)
    inst = Instance(lib, fmu.guid, fmu.resource_uri, name="bench", logging_on=False)
    assert inst.set("Boolean", [fmu.var("command.useExternal").vr], [1]) == OK
    inst.initialize(0.0)
    f_set, f_step, f_get = lib.lib.fmi2SetReal, lib.lib.fmi2DoStep, lib.lib.fmi2GetReal
    c = inst.handle
    cmd_vr = (fmi2ValueReference * 1)(fmu.var("command.radius").vr)
    out_vr = (fmi2ValueReference * 1)(fmu.var("rotor.radius").vr)
    value, result = (ctypes.c_double * 1)(), (ctypes.c_double * 1)()
    t = 0.0
    start = time.perf_counter_ns()
    for k in range(n):
        value[0] = 8.0 + 1e-3 * (k & 7)
        f_set(c, cmd_vr, 1, value)
        f_step(c, t, H_S, 1)
        f_get(c, out_vr, 1, result)
        t += H_S
    elapsed = time.perf_counter_ns() - start
    inst.free()
    return elapsed / n


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("fmu", type=Path, nargs="?", default=DIST_DIR / "SpanActuator.fmu")
    p.add_argument("-n", type=int, default=100_000, help="exchanges per repeat")
    p.add_argument("--repeats", type=int, default=5)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        root = unpack_fmu(a.fmu, Path(tmp)).root
        for name, run in [
            ("fmpy FMU2Slave", lambda: bench_fmpy(a.fmu, root, a.n)),
            ("raw ctypes", lambda: bench_ctypes(root, a.n)),
        ]:
            best = min(run() for _ in range(a.repeats))
            print(
                f"{name:16s} {best:8.0f} ns per SetReal+DoStep+GetReal "
                f"(best of {a.repeats} x {a.n})"
            )


if __name__ == "__main__":
    main()
