"""The runner's figures: per-revolution means against closed forms, the commanded traces put on
the absolute basis with the trim of the controller's own inversion model (read from the packed
FMU, not from the runner), and every figure of a short flight written."""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

import numpy as np
import pytest

from harness.runner import system
from spanmorph_runner import cosim, figures

STEP_S = 0.01
STOP_S = 2.0
NO_MORPH = {"actuator": {"profile.startTime": 1000.0}}


def test_per_revolution_mean_removes_every_rotor_harmonic() -> None:
    # Rotor speed ramping 25 -> 28 rad/s, sampled at 0.01 s (about 23 samples a revolution):
    # y = c(t) + A sin(psi) + B cos(4 psi) with c linear in time. Over one revolution of azimuth
    # the harmonics average to zero, so the mean is c at the revolution's centre, up to the
    # trapezoid / interpolation error of the sampled integral: at most
    # 2 (dpsi^2 / 8) max|dy/dpsi| / (2 pi) = 2 (0.28^2 / 8) (1 + 4 x 0.5) / (2 pi) = 0.0094.
    t = np.arange(0.0, 20.0, 0.01)
    omega = 25.0 + 3.0 * t / 20.0
    psi = np.cumsum(omega) * 0.01
    c = 100.0 + 2.0 * t
    y = c + 1.0 * np.sin(psi) + 0.5 * np.cos(4.0 * psi)
    mean, ymin, ymax = figures.per_revolution(np.mod(psi, 2.0 * np.pi), y)
    inside = np.isfinite(mean)
    # NaN only within half a revolution (< 0.13 s) of the ends.
    assert inside[(t > 0.13) & (t < 19.87)].all()
    # c(t) is linear in t but the window is centred in azimuth; with omega changing by 0.15
    # rad/s^2 the window's time centre moves by < 1e-4 s, 2e-4 in c: inside the bound above.
    assert np.max(np.abs(mean[inside] - c[inside])) < 0.0094
    # The envelope of a pure once-per-revolution ripple A sin(psi) about a constant spans 2 A,
    # less the sampling: an extreme inside the window has a sample within dpsi / 2 of it, one at
    # the window's edge a sample within dpsi (only one extreme can be at an edge), so the spread
    # is at least A (cos(dpsi / 2) + cos(dpsi)) = 1.9513 for dpsi = 0.28 rad.
    mean, ymin, ymax = figures.per_revolution(np.mod(psi, 2.0 * np.pi), 5.0 + np.sin(psi))
    spread = (ymax - ymin)[np.isfinite(mean)]
    assert spread.max() <= 2.0 + 1e-12
    assert spread.min() >= np.cos(0.14) + np.cos(0.28)


@functools.cache
def short_flight() -> cosim.RunResult:
    with tempfile.TemporaryDirectory() as tmp:
        return cosim.fly(
            system(), "cruise40-retract", Path(tmp), STOP_S, STEP_S, overrides=NO_MORPH
        )


def controller_trim(run: cosim.RunResult) -> dict[str, float]:
    """The trim state the scenario's (scheduled) controller flies about: the vehicle's trim
    outputs, connected to the controller's trim inputs in the SSP, at t = 0."""
    names = {"u": "trim.body.u", "v": "trim.body.v", "w": "trim.body.w", "r": "trim.body.r"}
    names |= {"phi": "trim.phi", "theta": "trim.theta"}
    return {k: float(run.get(f"vehicle.{v}")[0]) for k, v in names.items()}


def test_commanded_is_the_reference_plus_the_controllers_trim() -> None:
    run = short_flight()
    x = controller_trim(run)
    # The recovered trim is the controller's to rounding (measured + error - reference at t = 0).
    for actual, ref, key in [
        ("vehicle.euler.phi", "controller.reference.phi", "phi"),
        ("vehicle.euler.theta", "controller.reference.theta", "theta"),
        ("vehicle.body.r", "controller.reference.yawRate", "r"),
    ]:
        offset = figures.commanded(run, actual) - run.get(ref)
        assert offset == pytest.approx(np.full_like(offset, x[key]), abs=1e-12), actual
    # Ground-speed trim: the trim body velocity in the heading frame (closed form, Euler
    # 3-2-1 with psi = 0; vertical positive up).
    u, v, w, phi, theta = (x[k] for k in ("u", "v", "w", "phi", "theta"))
    vx = np.cos(theta) * u + np.sin(theta) * np.sin(phi) * v + np.sin(theta) * np.cos(phi) * w
    vz_up = np.sin(theta) * u - np.cos(theta) * np.sin(phi) * v - np.cos(theta) * np.cos(phi) * w
    for actual, ref, value in [
        ("vehicle.groundSpeed.longitudinal", "controller.reference.groundSpeed.longitudinal", vx),
        ("vehicle.groundSpeed.vertical", "controller.reference.verticalSpeed", vz_up),
    ]:
        offset = figures.commanded(run, actual) - run.get(ref)
        assert offset == pytest.approx(np.full_like(offset, value), abs=1e-9), actual
    # On that basis the commanded and actual ground speed are the same quantity: 40 kt of
    # trim (20.58 m/s) on both, not 0 against 40.
    cmd = figures.commanded(run, "vehicle.groundSpeed.longitudinal")
    assert cmd[0] == pytest.approx(40.0 * 1852.0 / 3600.0, abs=0.2)


def test_every_run_figure_is_written() -> None:
    run = short_flight()
    with tempfile.TemporaryDirectory() as tmp:
        files = figures.run_figures(run, Path(tmp), "test")
        names = sorted(p.name for p in files)
        assert names == sorted(
            [
                "radius_thrust_torque.png",
                "controls.png",
                "attitudes.png",
                "flapping.png",
                "ground_speeds.png",
                "heading.png",
                "rpm.png",
            ]
        )
        assert all(p.stat().st_size > 10_000 for p in files)


SWEEP_SI = """airspeed_m_per_s,radius_m,lateral_pct,longitudinal_pct,collective_pct,pedal_pct,\
throttle_pct,theta0_rad,theta1s_rad,theta1c_rad,theta0_tr_rad,phi_rad,theta_rad,sideslip_rad,\
thrust_n,power_induced_w,power_profile_w,power_total_w,tail_power_w,\
residual_linear_max_m_per_s2,residual_angular_max_rad_per_s2,iterations,converged,message
20.5778,6.94944,50,40,60,55,70,0.3,-0.05,0.03,0.24,-0.02,0.04,0,81000,700000,200000,900000,60000,\
1e-4,1e-4,5,true,
20.5778,8.16864,50,41,58,54,68,0.27,-0.06,0.03,0.23,-0.02,0.04,0,81000,500000,250000,750000,\
50000,1e-4,1e-4,5,true,
20.5778,9.6012,50,42,0,54,68,0,0,0,0,0,0,0,0,0,0,0,0,1,1,30,false,MaxIterations
"""


def test_a_sweep_csv_reads_in_paper_units_and_plots_with_its_failures_marked() -> None:
    from spanmorph_runner import sweep

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "s.csv"
        path.write_text(SWEEP_SI)
        s = sweep.read(path)
        # The radius is what varies; SI converted exactly: 6.94944 m = 22.8 ft, 0.3 rad =
        # 17.189 deg, 900 kW = 1206.9 hp (745.6999 W/hp).
        assert s.swept() == "radius_ft"
        assert s.values["radius_ft"] == pytest.approx([22.8, 26.8, 31.5], abs=1e-9)
        assert s.values["theta0_deg"][0] == pytest.approx(17.1887, abs=1e-4)
        assert s.values["power_total_hp"][0] == pytest.approx(1206.92, abs=0.01)
        assert list(s.converged) == [True, True, False]
        assert sweep.summary(s) == "22.8 to 31.5 ft, 3 points, 2 trimmed (the others are marked)"
        png = sweep.plot(s, Path(tmp) / "s.png", "test")
        assert png.stat().st_size > 10_000
        (Path(tmp) / "bad.csv").write_text("a,b\n1,2\n")
        with pytest.raises(sweep.SweepError, match="not a `spanmorph sweep` CSV"):
            sweep.read(Path(tmp) / "bad.csv")
