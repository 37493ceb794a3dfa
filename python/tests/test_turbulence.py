"""Turbulence FMU: the spectrum of a long series against the Dryden closed form (Welch over two
decades), its variance, the same seed giving the same series in fmpy, libcosim and ecos, other
seeds other series, zero intensity exactly zero, the 1-cosine gust against its formula, the
standard's parameters, and misuse refused with a logged reason. The generic FMU tests (validate,
fmutool, misuse, FMU state, logging) run over it with every other FMU in dist/.

The long series is driven through raw ctypes (harness.fmi2): 2^18 steps of 0.05 s, 3.6 hours of
flight at 40 m/s, in a few seconds."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import require

from harness.fmi2 import ERROR, OK, Fmi2Library, Instance, unpack_fmu
from harness.paths import DIST_DIR
from harness.runs import fmu_run, step_rows, worst_relative_difference
from spanmorph_runner.units import M_PER_FT as FT

WIND = ["wind.north", "wind.east", "wind.down"]
TRACK = ["turbulence.u", "turbulence.v", "turbulence.w"]
H_S = 0.05
V_M_PER_S = 40.0
N_STEPS = 1 << 18
SIGMA = [1.2, 0.9, 0.6]
# Short lengths, so that the run covers 26,000 correlation times L_u / V of u.
LENGTH = [20.0, 15.0, 10.0]
CUSTOM = {
    "turbulence.sigma.u": SIGMA[0],
    "turbulence.sigma.v": SIGMA[1],
    "turbulence.sigma.w": SIGMA[2],
    "turbulence.length.u": LENGTH[0],
    "turbulence.length.v": LENGTH[1],
    "turbulence.length.w": LENGTH[2],
    "turbulence.seed": 1234,
    "turbulence.rampTime": 0.0,  # the stationary field's statistics (the ramp-in: Rust tests)
}
MASTERS = ["fmpy", "libcosim", "ecos"]


@pytest.fixture(scope="module")
def fmu_path():
    return require(DIST_DIR / "Turbulence.fmu")


@pytest.fixture(scope="module")
def fmu(fmu_path, tmp_path_factory):
    return unpack_fmu(fmu_path, tmp_path_factory.mktemp("Turbulence"))


@pytest.fixture(scope="module")
def lib(fmu):
    return Fmi2Library(fmu.so_path)


def new(fmu, lib, params: dict) -> Instance:
    inst = Instance(lib, fmu.guid, fmu.resource_uri, name="turbulence")
    assert inst, inst.logger.messages()
    for name, value in params.items():
        v = fmu.var(name)
        assert inst.set(v.type, [v.vr], [value]) == OK, (name, inst.logger.messages())
    return inst


def fly(fmu, lib, params: dict, n: int, heading: float = 0.0) -> np.ndarray:
    """n steps of H_S at V_M_PER_S: the three turbulence components (along track, right, down)."""
    inst = new(fmu, lib, params)
    inst.set_real([fmu.var("airspeed").vr, fmu.var("heading").vr], [V_M_PER_S, heading])
    inst.initialize(0.0)
    vrs = [fmu.var(name).vr for name in TRACK]
    out = np.empty((n, 3))
    for k in range(n):
        assert inst.do_step(k * H_S, H_S) == OK
        out[k] = inst.get_real(vrs)[1]
    inst.free()
    return out


@pytest.fixture(scope="module")
def long_series(fmu, lib) -> np.ndarray:
    return fly(fmu, lib, CUSTOM, N_STEPS)


# --- the Dryden closed form (MIL-F-8785C), one-sided per rad/s, and the sampled (folded) form ---


def dryden_psd(axis: int, omega, sigma: float, length: float, v: float):
    x = length * np.asarray(omega) / v
    if axis == 0:
        return sigma**2 * 2.0 * length / (math.pi * v) / (1.0 + x**2)
    return sigma**2 * length / (math.pi * v) * (1.0 + 3.0 * x**2) / (1.0 + x**2) ** 2


def sampled_psd(axis: int, omega, sigma: float, length: float, v: float, h: float, folds=200):
    """The spectrum of the series sampled every h: the closed form folded at 2 pi / h (the
    FMU's discretisation is exact, so its samples have exactly this spectrum); 200 folds leave
    out ~1/800 of the value at the Nyquist frequency, far less inside the bands."""
    ws = 2.0 * math.pi / h
    total = dryden_psd(axis, omega, sigma, length, v)
    for k in range(1, folds + 1):
        total = total + dryden_psd(axis, np.abs(omega + k * ws), sigma, length, v)
        total = total + dryden_psd(axis, np.abs(omega - k * ws), sigma, length, v)
    return total


def welch(x: np.ndarray, m: int, h: float) -> tuple[np.ndarray, np.ndarray, int]:
    """Welch's averaged periodogram, Hann window, 50 % overlap: (omega, one-sided PSD per rad/s,
    number of segments)."""
    w = 0.5 - 0.5 * np.cos(2.0 * math.pi * np.arange(m) / m)
    starts = range(0, len(x) - m + 1, m // 2)
    acc = np.zeros(m // 2 + 1)
    for s in starts:
        acc += np.abs(np.fft.rfft(x[s : s + m] * w)) ** 2
    k = len(starts)
    psd = 2.0 * acc / (k * (1.0 / h) * np.sum(w**2)) / (2.0 * math.pi)
    omega = 2.0 * math.pi * np.arange(m // 2 + 1) / (m * h)
    return omega[1:-1], psd[1:-1], k


def test_spectrum_matches_dryden_over_two_decades(long_series) -> None:
    for axis in range(3):
        omega, psd, segments = welch(long_series[:, axis], 4096, H_S)
        corner = V_M_PER_S / LENGTH[axis]
        edges = corner * 10.0 ** np.linspace(-1.0, 1.0, 11)  # two decades, five bands each
        for lo, hi in zip(edges[:-1], edges[1:], strict=True):
            inside = (omega >= lo) & (omega < hi)
            bins = int(inside.sum())
            assert bins >= 2, f"band {lo:.3f}..{hi:.3f} rad/s holds {bins} bins"
            model = sampled_psd(axis, omega[inside], SIGMA[axis], LENGTH[axis], V_M_PER_S, H_S)
            ratio = psd[inside].mean() / model.mean()
            # Five standard errors of the band mean: Welch with Hann windows at 50 % overlap
            # has a relative variance of 1.06 / segments per bin, adjacent Hann bins correlate
            # (a mean over B bins keeps 1.94 / B of one bin's variance).
            tol = 5.0 * math.sqrt(1.06 * 1.94 / (segments * bins))
            assert abs(ratio - 1.0) < tol, (
                f"axis {axis}, {lo:.2f}..{hi:.2f} rad/s: estimate/model {ratio:.4f} (tol {tol:.3f})"
            )


def test_variance_within_five_percent(long_series) -> None:
    # Standard error of the variance over T_run = 13,107 s: sqrt(2 T / T_run) = 0.9 % for u
    # (T = L_u / V = 0.5 s), less for v, w: 5 % is more than 5 standard errors.
    var = np.mean(long_series**2, axis=0)
    for axis in range(3):
        assert abs(var[axis] / SIGMA[axis] ** 2 - 1.0) < 0.05, (axis, var[axis], SIGMA[axis] ** 2)


def test_same_seed_same_series_bit_for_bit_other_seed_another(fmu, lib) -> None:
    a = fly(fmu, lib, CUSTOM, 500, heading=0.4)
    b = fly(fmu, lib, CUSTOM, 500, heading=0.4)
    assert np.array_equal(a.view(np.uint64), b.view(np.uint64))
    c = fly(fmu, lib, {**CUSTOM, "turbulence.seed": 1235}, 500, heading=0.4)
    assert np.all(a != c)


MASTER_PARAMS = {"turbulence.intensity": 2, "turbulence.seed": 7, "gust.amplitude": 2.5,
                 "gust.startTime": 1.0, "gust.length": 30.0, "gust.axis": 1}  # fmt: skip


@pytest.fixture(scope="module")
def master_runs(fmu_path) -> dict:
    return {
        m: step_rows(fmu_run(m, fmu_path, MASTER_PARAMS, 0.01, 3.0, WIND + TRACK + ["gust.speed"]))
        for m in MASTERS
    }


@pytest.mark.parametrize("master", ["libcosim", "ecos"])
def test_same_seed_same_series_in_every_master(master_runs, master) -> None:
    # The masters pass step sizes that differ from 0.01 s by an ulp (fmpy: differences of k h;
    # libcosim: integer nanoseconds), which moves each step's distance and so the filters'
    # coefficients by as much: 1e-12 relative is round-off. A different random sequence, or a
    # parameter not applied, would differ by order 1.
    ref, other = master_runs["fmpy"], master_runs[master]
    assert len(ref["time"]) == len(other["time"]) == 300
    for name in WIND + TRACK + ["gust.speed"]:
        worst = worst_relative_difference(ref[name], other[name])
        assert worst <= 1e-12, f"{name}: fmpy and {master} differ by {worst:.2e}"
    # Moderate turbulence is there (not a comparison of zeros), and so is the gust.
    assert np.std(ref["turbulence.u"]) > 0.05
    assert np.max(ref["gust.speed"]) > 2.0


def test_zero_intensity_gives_exactly_zero(fmu_path) -> None:
    rows = fmu_run("fmpy", fmu_path, {}, 0.01, 2.0, WIND + TRACK + ["gust.speed"])
    for name in WIND + TRACK + ["gust.speed"]:
        assert np.all(rows[name] == 0.0), name


def test_gust_against_its_formula(fmu_path) -> None:
    # Upward 3 m/s gust (down axis, negative), 50 m long, from t = 1 s, flown at the airspeed
    # input's start value (20.5778 m/s, unconnected): (A/2)(1 - cos(2 pi V (t - 1) / L)).
    params = {"gust.amplitude": -3.0, "gust.length": 50.0, "gust.startTime": 1.0, "gust.axis": 3}
    rows = fmu_run("fmpy", fmu_path, params, 0.01, 5.0, WIND + ["gust.speed"])
    t = rows["time"]
    v = 40.0 * 1852.0 / 3600.0
    x = v * (t - 1.0)
    want = np.where((x > 0.0) & (x < 50.0), -1.5 * (1.0 - np.cos(2.0 * math.pi * x / 50.0)), 0.0)
    # 1e-9 m/s: the distance is a sum of V h over the steps (rounding).
    assert np.max(np.abs(rows["wind.down"] - want)) < 1e-9
    assert np.all(rows["wind.north"] == 0.0) and np.all(rows["wind.east"] == 0.0)
    assert np.min(rows["wind.down"]) < -2.99  # the peak is reached at x = L / 2 = 25 m


def test_standard_parameters_in_use(fmu, lib) -> None:
    """Moderate at 200 ft, by hand from MIL-F-8785C: k = 0.177 + 0.000823 * 200 = 0.3416,
    L_u = L_v = 200 / k^1.2 ft = 221.2196 m, L_w = 200 ft, sigma_w = 0.1 * 30 kt,
    sigma_u = sigma_v = sigma_w / k^0.4 (1e-9 relative: ten significant digits)."""
    inst = new(fmu, lib, {"turbulence.intensity": 2})
    inst.setup(0.0)
    assert inst.enter_init() == OK
    names = [f"turbulence.applied.{q}.{a}" for q in ("sigma", "length") for a in "uvw"]
    status, got = inst.get_real([fmu.var(n).vr for n in names])
    assert status == OK
    k = 0.177 + 0.000823 * 200.0
    sigma_w = 0.1 * 30.0 * 1852.0 / 3600.0
    sigma_u = sigma_w / k**0.4
    length_u = 200.0 / k**1.2 * FT
    want = [sigma_u, sigma_u, sigma_w, length_u, length_u, 200.0 * FT]
    for n, g, w in zip(names, got, want, strict=True):
        assert abs(g - w) < 1e-9 * w, (n, g, w)
    inst.free()


@pytest.mark.parametrize(
    "name,value",
    [
        ("turbulence.sigma.v", -0.5),
        ("turbulence.length.w", 0.0),
        ("turbulence.length.u", -10.0),
        ("turbulence.altitude", math.inf),
        ("gust.length", 0.0),
        ("airspeed", math.nan),
        ("airspeed", -1.0),
        ("heading", math.inf),
    ],
)
def test_misuse_refused_with_the_reason(fmu, lib, name, value) -> None:
    """fmi2Error, an error line naming the variable, the value not stored (read back in the
    Error state, where fmi2GetReal is allowed). Inputs are set while running, parameters
    before initialisation."""
    var = fmu.var(name)
    inst = new(fmu, lib, {})
    if var.causality == "input":
        inst.initialize(0.0)
    assert inst.set_real([var.vr], [value]) == ERROR
    errors = inst.logger.messages(ERROR)
    assert any(name in m for m in errors), errors
    status, (stored,) = inst.get_real([var.vr])
    assert status == OK and stored == float(var.start)
    inst.free()
