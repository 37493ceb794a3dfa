"""The FMI 3.0 FMUs (`dist/fmi3/`) beside the FMI 2.0 ones: valid for fmpy, the same interface
from the same table, the same outputs, the same refusals.

One binary serves both versions (it exports the fmi2 and the fmi3 functions), so the two versions
of a run must agree to round-off. Tolerance: 1e-12 relative to max(|value|, 1), the issue's bound;
the harness calls both versions with the same step sizes in the same order, so the measured
difference is 0 and anything above round-off would mean an FMI 3.0 call reaches the model
differently (a parameter dropped, a step size or start time passed otherwise)."""

from __future__ import annotations

import ctypes
import os
from pathlib import Path

import numpy as np
import pytest
from conftest import require
from fmpy import extract, read_model_description
from fmpy.validation import validate_fmu

from harness.fmi_versions import fly_one, fly_system, fmu_path
from harness.paths import DIST_DIR
from spanmorph_runner.ssp import read_ssp
from spanmorph_runner.units import MPS_PER_KT as KT

REL_TOL = 1e-12
LONG = os.environ.get("SPANMORPH_LONG") == "1"
NAMES = sorted(p.name for p in DIST_DIR.glob("*.fmu"))


def fmi3(name: str):
    return require(fmu_path(name, "3.0"))


def agree(a: np.ndarray, b: np.ndarray) -> float:
    """Largest difference relative to max(|value|, 1)."""
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(a), 1.0)))


def test_every_fmi2_fmu_has_an_fmi3_twin():
    assert NAMES, "no packed FMUs"
    assert sorted(p.name for p in (DIST_DIR / "fmi3").glob("*.fmu")) == NAMES


@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validate_is_clean(name):
    assert validate_fmu(str(fmi3(name))) == []


@pytest.mark.parametrize("name", NAMES)
def test_same_interface_as_fmi2(name):
    two = read_model_description(str(require(fmu_path(name, "2.0"))))
    three = read_model_description(str(fmi3(name)))
    assert three.fmiVersion == "3.0"
    assert three.instantiationToken == two.guid
    types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}
    fields = ("name", "valueReference", "causality", "variability", "initial", "unit", "start")

    def rows(md, rename):
        return [
            tuple(getattr(v, f) for f in fields) + (rename.get(v.type, v.type),)
            for v in md.modelVariables
            if v.causality != "independent"
        ]

    assert rows(three, {}) == rows(two, types)
    time = [v for v in three.modelVariables if v.causality == "independent"]
    assert [(v.name, v.valueReference, v.type) for v in time] == [("time", 0, "Float64")]
    assert [u.variable.name for u in three.outputs] == [u.variable.name for u in two.outputs]
    assert three.coSimulation.canGetAndSetFMUstate == two.coSimulation.canGetAndSetFMUstate
    assert three.coSimulation.canSerializeFMUstate == two.coSimulation.canSerializeFMUstate


VEHICLE_OUTPUTS = ["body.u", "body.w", "body.p", "body.q", "body.r", "euler.phi", "euler.theta",
                   "altitude", "rotor.omega", "rotor.thrust", "rotor.torque", "rotor.beta1c",
                   "rotor.lambda0", "trim.stick.collective"]  # fmt: skip


def test_vehicle_trimmed_flight_matches_fmi2():
    """30 s at 40 kt, self-trimmed at initialisation, open loop at the trim sticks."""
    require(fmu_path("SpanMorphUH60.fmu", "2.0"))
    fmi3("SpanMorphUH60.fmu")
    params = {"trim.airspeed": 40.0 * KT}
    runs = [
        fly_one("SpanMorphUH60.fmu", v, params, VEHICLE_OUTPUTS, 0.01, 30.0) for v in ("2.0", "3.0")
    ]
    assert runs[0].shape == (3001, len(VEHICLE_OUTPUTS))
    assert np.all(np.isfinite(runs[0]))
    # The flight moves (an FMU that ignored its steps would also "agree").
    assert np.ptp(runs[0][:, VEHICLE_OUTPUTS.index("rotor.thrust")]) > 0.0
    assert agree(runs[0], runs[1]) <= REL_TOL


def test_closed_loop_default_scenario_matches_fmi2():
    """The closed-loop SSP's components at its default parameter set (`cruise40-retract`), the
    first 60 s (the whole 180 s with SPANMORPH_LONG=1): every Real output of every component."""
    system = read_ssp(require(DIST_DIR / "SpanMorphClosedLoop.ssp"))
    for source in system.components.values():
        fmi3(os.path.basename(source))
    stop = 180.0 if LONG else 60.0
    two, three = (fly_system(system, v, 0.01, stop) for v in ("2.0", "3.0"))
    assert two.keys() == three.keys()
    altitude = next(k for k in two if k.endswith(".altitude"))
    assert np.ptp(two[altitude]) > 0.1, "the morph moves the altitude (m)"
    worst = max(agree(two[k], three[k]) for k in two)
    print(f"{len(two)} outputs, worst relative difference {worst:.3g}")
    assert worst <= REL_TOL


# ------------------------------------------------------------------ refusals, through the C API


class Log:
    def __init__(self):
        self.lines: list[tuple[int, str]] = []

        def cb(env, status, category, message):
            self.lines.append((status, message.decode()))

        self.cb = LOG_TYPE(cb)


LOG_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)
OK, ERROR = 0, 3


def library(name: str, tmp_path):
    """The FMU's model description and its FMI 3.0 binary, loaded on its own (fmpy unloads the
    library when its instance is freed)."""
    path = fmi3(name)
    md = read_model_description(str(path))
    root = extract(str(path), str(tmp_path / "unzipped"))
    so = Path(root) / "binaries" / "x86_64-linux" / f"{md.coSimulation.modelIdentifier}.so"
    return md, ctypes.CDLL(str(so))


def instantiate(lib, token: bytes, log: Log, event_mode: bool = False):
    f = lib.fmi3InstantiateCoSimulation
    f.restype = ctypes.c_void_p
    f.argtypes = [ctypes.c_char_p] * 3 + [ctypes.c_bool] * 4 + [
        ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p, LOG_TYPE, ctypes.c_void_p]  # fmt: skip
    return f(b"probe", token, None, False, False, event_mode, False, None, 0, None, log.cb, None)


def call(lib, name, *args, argtypes=None):
    f = getattr(lib, name)
    f.restype = ctypes.c_int
    if argtypes:
        f.argtypes = argtypes
    return f(*args)


def test_refusals_are_errors_with_a_reason(tmp_path):
    md, lib = library("SpanActuator.fmu", tmp_path)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    token = md.instantiationToken.encode()
    log = Log()
    assert instantiate(lib, b"{not-the-token}", log) is None
    assert "wrong instantiationToken" in log.lines[-1][1]
    assert instantiate(lib, token, log, event_mode=True) is None
    assert "no event mode" in log.lines[-1][1]

    inst = ctypes.c_void_p(instantiate(lib, token, log))
    assert inst.value
    vr = ctypes.c_uint32 * 1
    out = (ctypes.c_double * 1)()
    get = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint32), ctypes.c_size_t,
           ctypes.POINTER(ctypes.c_double), ctypes.c_size_t]  # fmt: skip
    # A step before initialisation: illegal in Instantiated, state unchanged.
    step = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_bool] + [
        ctypes.c_void_p
    ] * 4
    nulls = [None] * 4
    assert call(lib, "fmi3DoStep", inst, 0.0, 0.01, True, *nulls, argtypes=step) == ERROR
    assert "fmi3DoStep" in log.lines[-1][1] and "Instantiated" in log.lines[-1][1]
    # Setting the independent variable, a Float32 that does not exist, a count mismatch.
    rate = vrs["limits.rate"]
    assert call(lib, "fmi3SetFloat64", inst, vr(0), 1, (ctypes.c_double * 1)(1.0), 1,
                argtypes=get) == ERROR  # fmt: skip
    assert "'time'" in log.lines[-1][1]
    assert call(lib, "fmi3GetFloat32", inst, vr(rate), 1, (ctypes.c_float * 1)(), 1,
                argtypes=get[:3] + [ctypes.c_void_p, ctypes.c_size_t]) == ERROR  # fmt: skip
    assert "no Float32 variable" in log.lines[-1][1]
    two = (ctypes.c_double * 2)(0.1, 0.1)
    assert call(lib, "fmi3SetFloat64", inst, vr(rate), 1, two, 2, argtypes=get) == ERROR
    assert "nValues = 2" in log.lines[-1][1]
    # Reads before initialisation follow FMI 2.0's stricter table.
    assert call(lib, "fmi3GetFloat64", inst, vr(rate), 1, out, 1, argtypes=get) == ERROR
    assert "not allowed in state Instantiated" in log.lines[-1][1]
    # Writing an output is refused by the FMI 2.0 rules, named by its FMI 3.0 function.
    radius = vrs["rotor.radius"]
    assert call(lib, "fmi3SetFloat64", inst, vr(radius), 1, (ctypes.c_double * 1)(8.0), 1,
                argtypes=get) == ERROR  # fmt: skip
    assert log.lines[-1][1].startswith("fmi3SetFloat64: 'rotor.radius'")
    # Model Exchange and event mode are not offered.
    assert call(lib, "fmi3EnterEventMode", inst, argtypes=[ctypes.c_void_p]) == ERROR
    # Still usable: initialise, read time and the radius, step.
    init = [ctypes.c_void_p, ctypes.c_bool, ctypes.c_double, ctypes.c_double, ctypes.c_bool,
            ctypes.c_double]  # fmt: skip
    assert call(lib, "fmi3EnterInitializationMode", inst, False, 0.0, 2.0, False, 0.0,
                argtypes=init) == OK  # fmt: skip
    assert call(lib, "fmi3ExitInitializationMode", inst, argtypes=[ctypes.c_void_p]) == OK
    flags = [ctypes.c_bool() for _ in range(3)]
    last = ctypes.c_double()
    refs = [ctypes.byref(x) for x in flags] + [ctypes.byref(last)]
    assert call(lib, "fmi3DoStep", inst, 2.0, 0.5, True, *refs, argtypes=step) == OK
    assert [x.value for x in flags] == [False, False, False] and last.value == 2.5
    assert call(lib, "fmi3GetFloat64", inst, vr(0), 1, out, 1, argtypes=get) == OK
    assert out[0] == 2.5
    # A state round trip through serialisation restores the time.
    state = ctypes.c_void_p()
    assert call(lib, "fmi3GetFMUState", inst, ctypes.byref(state),
                argtypes=[ctypes.c_void_p, ctypes.c_void_p]) == OK  # fmt: skip
    size = ctypes.c_size_t()
    assert call(lib, "fmi3SerializedFMUStateSize", inst, state, ctypes.byref(size),
                argtypes=[ctypes.c_void_p] * 3) == OK  # fmt: skip
    buf = (ctypes.c_uint8 * size.value)()
    assert call(lib, "fmi3SerializeFMUState", inst, state, buf, size.value,
                argtypes=[ctypes.c_void_p] * 3 + [ctypes.c_size_t]) == OK  # fmt: skip
    assert call(lib, "fmi3DoStep", inst, 2.5, 0.5, True, *refs, argtypes=step) == OK
    buf[20] ^= 0xFF  # corrupt: refused by the checksum
    other = ctypes.c_void_p()
    des = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
    assert call(lib, "fmi3DeserializeFMUState", inst, buf, size.value, ctypes.byref(other),
                argtypes=des) == ERROR  # fmt: skip
    assert "fmi3DeserializeFMUState" in log.lines[-1][1]
    buf[20] ^= 0xFF
    assert call(lib, "fmi3DeserializeFMUState", inst, buf, size.value, ctypes.byref(other),
                argtypes=des) == OK  # fmt: skip
    assert call(lib, "fmi3SetFMUState", inst, other, argtypes=[ctypes.c_void_p] * 2) == OK
    assert call(lib, "fmi3GetFloat64", inst, vr(0), 1, out, 1, argtypes=get) == OK
    assert out[0] == 2.5
    for st in (state, other):
        call(lib, "fmi3FreeFMUState", inst, ctypes.byref(st), argtypes=[ctypes.c_void_p] * 2)
    assert call(lib, "fmi3Terminate", inst, argtypes=[ctypes.c_void_p]) == OK
    lib.fmi3FreeInstance.argtypes = [ctypes.c_void_p]
    lib.fmi3FreeInstance(inst)
