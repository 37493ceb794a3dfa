"""One small fixed-step master that flies an FMU, or the closed-loop SSP's components, through
fmpy in FMI 2.0 or in FMI 3.0 with the same calls in the same order, so that the two versions of
an FMU can be compared output for output (the FMI 3.0 FMUs are `dist/fmi3/<same name>.fmu`).

Only the calls differ by version: fmi2SetupExperiment + fmi2EnterInitializationMode against
fmi3EnterInitializationMode, fmi2GetReal / fmi2SetReal against fmi3GetFloat64 / fmi3SetFloat64,
fmi2DoStep against fmi3DoStep. The closed loop is the runner's exchange (connections propagated
once per component in initialisation mode, then each step "all components step from t, then every
connection is copied"), written here independently of the runner."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from harness.paths import DIST_DIR

REAL = {"2.0": "Real", "3.0": "Float64"}


def fmu_path(name: str, version: str) -> Path:
    """`dist/<name>` for FMI 2.0, `dist/fmi3/<name>` for FMI 3.0."""
    return DIST_DIR / name if version == "2.0" else DIST_DIR / "fmi3" / name


class Slave:
    """One instance of an FMU in either version, addressed by variable name."""

    def __init__(self, path: Path, instance: str, unzip_root: Path):
        self.md = read_model_description(str(path))
        self.version = self.md.fmiVersion
        unzip = extract(str(path), str(unzip_root / f"{instance}_{self.version}"))
        cls = FMU2Slave if self.version == "2.0" else FMU3Slave
        token = self.md.guid if self.version == "2.0" else self.md.instantiationToken
        self.fmu = cls(
            guid=token,
            unzipDirectory=unzip,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance,
        )
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu.instantiate()

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def set(self, name: str, value) -> None:
        v = self.vars[name]
        ty = {"Float64": "Real", "Int32": "Integer"}.get(v.type, v.type)
        f = self.fmu
        if ty == "Real":
            setter = f.setReal if self.version == "2.0" else f.setFloat64
            setter([v.valueReference], [float(value)])
        elif ty in ("Integer", "Enumeration"):
            setter = f.setInteger if self.version == "2.0" else f.setInt32
            setter([v.valueReference], [int(value)])
        elif ty == "Boolean":
            f.setBoolean([v.valueReference], [bool(value)])
        else:
            f.setString([v.valueReference], [str(value)])

    def enter_init(self, start_s: float = 0.0) -> None:
        if self.version == "2.0":
            self.fmu.setupExperiment(startTime=start_s)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=start_s)

    def get_reals(self, vrs: list[int]) -> list[float]:
        if self.version == "2.0":
            return self.fmu.getReal(vrs)
        return self.fmu.getFloat64(vrs)

    def set_reals(self, vrs: list[int], values: list[float]) -> None:
        if not vrs:
            return
        if self.version == "2.0":
            self.fmu.setReal(vrs, values)
        else:
            self.fmu.setFloat64(vrs, values)

    def step(self, t_s: float, h_s: float) -> None:
        self.fmu.doStep(t_s, h_s)

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()

    def real_outputs(self) -> list[str]:
        return [
            v.name
            for v in self.md.modelVariables
            if v.causality == "output" and v.type == REAL[self.version]
        ]


def fly_one(
    name: str, version: str, params: dict, outputs: list[str], step_s: float, stop_s: float
) -> np.ndarray:
    """One FMU alone, parameters set before initialisation; rows of `outputs` at every
    communication point from the start."""
    tmp = Path(tempfile.mkdtemp(prefix="spanmorph-fmi-versions-"))
    try:
        s = Slave(fmu_path(name, version), "alone", tmp)
        for k, v in params.items():
            s.set(k, v)
        s.enter_init()
        s.fmu.exitInitializationMode()
        vrs = [s.vr(o) for o in outputs]
        n = round(stop_s / step_s)
        rows = [s.get_reals(vrs)]
        for k in range(n):
            s.step(k * step_s, step_s)
            rows.append(s.get_reals(vrs))
        s.close()
        return np.array(rows)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def fly_system(system, version: str, step_s: float, stop_s: float) -> dict[str, np.ndarray]:
    """The SSP system's components at the default set's parameters (an
    `spanmorph_runner.ssp.SspSystem`); every Real output of every component, one row per
    communication point, keyed `component.variable`."""
    tmp = Path(tempfile.mkdtemp(prefix="spanmorph-fmi-versions-"))
    slaves: dict[str, Slave] = {}
    try:
        default = next(iter(system.parameter_sets.values()), {})
        for comp, source in system.components.items():
            slaves[comp] = Slave(fmu_path(Path(source).name, version), comp, tmp)
        for comp, s in slaves.items():
            for k, v in default.get(comp, {}).items():
                s.set(k, v)
            s.enter_init()
        wires = [
            (slaves[c.start_component], slaves[c.start_component].vr(c.start_variable),
             slaves[c.end_component], slaves[c.end_component].vr(c.end_variable))
            for c in system.connections
        ]  # fmt: skip

        def exchange() -> None:
            for src, out_vr, dst, in_vr in wires:
                dst.set_reals([in_vr], src.get_reals([out_vr]))

        for _ in slaves:  # in initialisation mode, once per component so chains settle
            exchange()
        for s in slaves.values():
            s.fmu.exitInitializationMode()
        exchange()
        names = {c: s.real_outputs() for c, s in slaves.items()}
        vrs = {c: [slaves[c].vr(n) for n in names[c]] for c in slaves}

        def record() -> list[float]:
            return [x for c, s in slaves.items() for x in s.get_reals(vrs[c])]

        rows = [record()]
        for k in range(round(stop_s / step_s)):
            for s in slaves.values():
                s.step(k * step_s, step_s)
            exchange()
            rows.append(record())
        for s in slaves.values():
            s.close()
        data = np.array(rows)
        keys = [f"{c}.{n}" for c in slaves for n in names[c]]
        return {k: data[:, i] for i, k in enumerate(keys)}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
