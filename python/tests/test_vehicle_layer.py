"""SpanMorphUH60 through the raw FMI 2.0 functions (ctypes, harness.fmi2): refused inputs leave
the state untouched, fixed trim parameters cannot change after initialisation, a failing step is
fmi2Discard with a truthful last successful time, FMU state replays bit-identically, and
instances on threads agree with sequential runs."""

from __future__ import annotations

import ctypes
import math
import threading

import pytest

from harness.fmi2 import (
    DISCARD,
    ERROR,
    LAST_SUCCESSFUL_TIME,
    OK,
    STATUS_NAMES,
    TERMINATED,
    Fmi2Library,  # fmt: skip
    Instance,
)
from harness.raw import reals, started
from spanmorph_runner.units import MPS_PER_KT as KT

H = 0.01
WATCH = ["body.u", "body.w", "body.q", "euler.theta", "altitude", "rotor.omega", "rotor.thrust",
         "rotor.beta1c", "rotor.lambda0", "stick.collective", "rotor.radius"]  # fmt: skip


@pytest.fixture(scope="module")
def lib(uh60):
    return Fmi2Library(uh60.so_path)


def new(uh60, lib, reals: dict | None = None, booleans: dict | None = None, name="v") -> Instance:
    return started(uh60, name, reals=reals, booleans=booleans, lib=lib)


def watch(uh60, inst) -> list[float]:
    return reals(uh60, inst, WATCH)


def fly(uh60, inst, t0: float, n: int) -> list[list[float]]:
    rows = []
    for k in range(n):
        status = inst.do_step(t0 + k * H, H)
        assert status == OK, f"{STATUS_NAMES[status]}: {inst.logger.messages()}"
        rows.append(watch(uh60, inst))
    return rows


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("name", ["stick.collective", "rotor.radius"])
def test_non_finite_input_refused_state_untouched(uh60, lib, name: str, value: float) -> None:
    inst = new(uh60, lib, booleans={"trim.enabled": False})  # untrimmed: cheaper, same layer
    fly(uh60, inst, 0.0, 5)
    before = watch(uh60, inst)
    inst.logger.clear()
    assert inst.set_real([uh60.var(name).vr], [value]) == ERROR
    assert watch(uh60, inst) == before  # Get is allowed after an error
    errors = inst.logger.messages(ERROR)
    assert any(name in m and "finite" in m for m in errors), inst.logger.messages()
    inst.free()


def test_fixed_trim_parameter_refused_after_initialisation(uh60, lib) -> None:
    inst = new(uh60, lib, booleans={"trim.enabled": False})
    vr = uh60.var("trim.airspeed").vr
    assert inst.set_real([vr], [30.0]) == ERROR
    status, (value,) = inst.get_real([vr])
    assert status == OK and value == pytest.approx(40.0 * KT)
    assert any("trim.airspeed" in m for m in inst.logger.messages(ERROR)), inst.logger.messages()
    inst.free()


def test_trim_result_is_logged_as_an_event(uh60, lib) -> None:
    inst = new(uh60, lib)
    assert any(m.startswith("trim at") and "residual" in m for m in inst.logger.messages())
    inst.free()


def test_rotor_collapse_is_a_discard_with_truthful_time(uh60, lib) -> None:
    # Untrimmed, rotor just above the collapse limit (50 % of nominal), throttle closed.
    inst = new(uh60, lib, {"initial.omega": 13.6, "throttle": 0.0, "stick.collective": 100.0},
               {"trim.enabled": False})  # fmt: skip
    status = inst.do_step(0.0, 2.0)
    assert status == DISCARD, STATUS_NAMES[status]
    t_last = ctypes.c_double()
    status = inst.lib.lib.fmi2GetRealStatus(inst.handle, LAST_SUCCESSFUL_TIME, ctypes.byref(t_last))
    assert status == OK
    assert 0.0 < t_last.value < 2.0
    term = ctypes.c_int()
    assert inst.lib.lib.fmi2GetBooleanStatus(inst.handle, TERMINATED, ctypes.byref(term)) == OK
    assert term.value == 1
    (omega,) = inst.get_real([uh60.var("rotor.omega").vr])[1]
    assert omega >= 0.5 * 27.0  # the state at the last good time, not beyond it
    assert any("collapsed" in m for m in inst.logger.messages()), inst.logger.messages()
    inst.free()


def test_fmu_state_replays_bit_identically(uh60, lib) -> None:
    inst = new(uh60, lib)
    fly(uh60, inst, 0.0, 30)
    status, state = inst.get_state()
    assert status == OK
    radius = uh60.var("rotor.radius").vr
    inst.set_real([radius], [7.5])  # a morph after the snapshot: the state must carry the radius
    first = fly(uh60, inst, 0.3, 40)
    assert inst.set_state(state) == OK
    inst.set_real([radius], [7.5])
    assert fly(uh60, inst, 0.3, 40) == first
    # Serialised and restored in a fresh instance.
    status, data = inst.serialize(state)
    assert status == OK
    other = Instance(lib, uh60.guid, uh60.resource_uri, name="restored")
    status, restored = other.deserialize(data)
    assert status == OK
    assert other.set_state(restored) == OK
    other.set_real([radius], [7.5])
    assert fly(uh60, other, 0.3, 40) == first
    inst.free_state(state)
    other.free_state(restored)
    inst.free()
    other.free()


# Two trimmed instances (their trims run concurrently) and one untrimmed (a cheap third).
CASES = [({"trim.airspeed": 0.0}, {}), ({"trim.airspeed": 40.0 * KT}, {}),
         ({"initial.u": 30.0}, {"trim.enabled": False})]  # fmt: skip


def test_instances_on_threads_agree_with_sequential_runs(uh60, lib) -> None:
    n = 60
    sequential = []
    for i, (p, b) in enumerate(CASES):
        inst = new(uh60, lib, p, b, name=f"s{i}")
        sequential.append(fly(uh60, inst, 0.0, n))
        inst.free()
    threaded: list = [None] * len(CASES)
    errors: list = []
    barrier = threading.Barrier(len(CASES))

    def work(i: int) -> None:
        try:
            inst = Instance(lib, uh60.guid, uh60.resource_uri, name=f"t{i}")
            reals, booleans = CASES[i]
            for k, v in reals.items():
                inst.set_real([uh60.var(k).vr], [v])
            for k, v in booleans.items():
                inst.set("Boolean", [uh60.var(k).vr], [int(v)])
            barrier.wait()
            inst.initialize(0.0)  # the trims run concurrently
            threaded[i] = fly(uh60, inst, 0.0, n)
            inst.free()
        except Exception as e:  # reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(CASES))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    for i in range(len(CASES)):
        assert threaded[i] == sequential[i], f"thread {i} differs from its sequential run"
    # The runs differ from each other, so a mix-up between instances would show.
    assert len({tuple(r[-1]) for r in sequential}) == len(CASES)


def test_radius_out_of_range_is_clamped_with_one_warning_per_episode(uh60, lib) -> None:
    inst = new(uh60, lib, booleans={"trim.enabled": False})
    radius = uh60.var("rotor.radius").vr
    actual = uh60.var("rotor.radiusActual").vr
    t = 0.0
    for value, n in [(5.0, 5), (8.0, 3), (12.0, 4)]:  # below, inside, above the span range
        assert inst.set_real([radius], [value]) == OK
        for _ in range(n):
            assert inst.do_step(t, H) == OK  # clamping is not an error
            t += H
        if value == 5.0:
            assert inst.get_real([actual])[1][0] == pytest.approx(22.8 * 0.3048, abs=1e-12)
    assert inst.get_real([actual])[1][0] == pytest.approx(31.5 * 0.3048, abs=1e-12)
    warnings = [m for m in inst.logger.messages() if "outside the span range" in m]
    assert len(warnings) == 2, warnings  # one per excursion, not one per step
    assert any("back inside the span range" in m for m in inst.logger.messages())
    inst.free()
