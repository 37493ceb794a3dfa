"""Drive one instance through a whole run with raw ctypes: parameters by name, fixed steps, and
the outputs recorded after every step. Shared by the thread and FMU-state tests."""

from __future__ import annotations

from harness.fmi2 import OK, STATUS_NAMES, Instance, UnpackedFmu

OUTPUTS = ["rotor.radius", "rotor.radiusRate", "profile.commandedRadius"]  # SpanActuator's


def real_outputs(fmu: UnpackedFmu) -> list[str]:
    """Every Real output of an FMU, in model-description order."""
    return [v.name for v in fmu.variables.values() if v.causality == "output" and v.type == "Real"]


def apply_parameters(fmu: UnpackedFmu, inst: Instance, params: dict) -> None:
    for name, value in params.items():
        v = fmu.var(name)
        status = inst.set(v.type, [v.vr], [value])
        assert status == OK, f"setting {name} returned {STATUS_NAMES[status]}"


def start(fmu: UnpackedFmu, inst: Instance, params: dict) -> None:
    assert inst, f"fmi2Instantiate failed: {inst.logger.messages()}"
    apply_parameters(fmu, inst, params)
    inst.initialize(0.0)


def steps(
    fmu: UnpackedFmu,
    inst: Instance,
    first: int,
    last: int,
    h_s: float,
    outputs: list[str] | None = None,
) -> list[list[float]]:
    """Steps number first..last-1 (communication point k*h); the outputs after each (by default
    SpanActuator's three)."""
    vrs = [fmu.var(n).vr for n in (outputs or OUTPUTS)]
    rows = []
    for k in range(first, last):
        status = inst.do_step(k * h_s, h_s)
        assert status == OK, f"fmi2DoStep at step {k} returned {STATUS_NAMES[status]}"
        status, values = inst.get_real(vrs)
        assert status == OK
        rows.append(values)
    return rows
