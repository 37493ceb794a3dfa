"""One FMU instance through raw ctypes, by variable name: started with its start values, read."""

from __future__ import annotations

from harness.fmi2 import OK, STATUS_NAMES, Fmi2Library, Instance, UnpackedFmu


def started(
    fmu: UnpackedFmu,
    name: str,
    *,
    reals: dict[str, float] | None = None,
    integers: dict[str, int] | None = None,
    booleans: dict[str, bool] | None = None,
    lib: Fmi2Library | None = None,
) -> Instance:
    """A new instance of `fmu` (in `lib`, else the library loaded afresh) with the values given
    set before initialisation, initialised at t = 0; every call OK."""
    inst = Instance(lib or Fmi2Library(fmu.so_path), fmu.guid, fmu.resource_uri, name=name)
    assert inst, inst.logger.messages()
    for n, v in (reals or {}).items():
        assert inst.set_real([fmu.var(n).vr], [v]) == OK, n
    for n, v in (integers or {}).items():
        assert inst.set("Integer", [fmu.var(n).vr], [v]) == OK, n
    for n, v in (booleans or {}).items():
        assert inst.set("Boolean", [fmu.var(n).vr], [int(v)]) == OK, n
    inst.initialize(0.0)
    return inst


def reals(fmu: UnpackedFmu, inst: Instance, names: list[str]) -> list[float]:
    """The Real values of `names`, read with one fmi2GetReal that must be OK."""
    status, values = inst.get_real([fmu.var(n).vr for n in names])
    assert status == OK, STATUS_NAMES[status]
    return values
