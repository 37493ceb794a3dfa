"""The acceptance grid (spanmorph_runner.acceptance): the shipped SSP with only the vehicle's start
values, the actuator's profile and the heave compensator changed flies 180 s within the bounds
(altitude loss <= 20 ft, ground speeds within 2 kt, heading within 2 deg, rotor speed within 2 %).

Default run: a representative part (a cruise retraction in all three masters, the heaviest hover
retraction and the heaviest cruise extension in fmpy). SPANMORPH_LONG=1: every case of the grid in
fmpy, libcosim and ecos (the table of docs/results.md: `python -m spanmorph_runner acceptance`)."""

from __future__ import annotations

import json
import os
import tempfile
import zipfile
from pathlib import Path

import pytest

from spanmorph_runner import acceptance, cli
from spanmorph_runner.acceptance import Case
from spanmorph_runner.ssp import read_ssp

LONG = os.environ.get("SPANMORPH_LONG") == "1"


def test_a_case_changes_only_its_own_values(ssp: Path, tmp_path: Path) -> None:
    case = Case(120.0, 16000.0, 22.8, 30.0)
    path = acceptance.case_ssp(ssp, case, tmp_path / "case.ssp")
    shipped, edited = read_ssp(ssp), read_ssp(path)
    base = acceptance.BASE_SET
    for comp, values in case.values().items():
        want = dict(shipped.parameter_sets[base].get(comp, {})) | values
        assert edited.parameter_sets[base][comp] == pytest.approx(want), comp
    # In SI: 120 kt, 16,000 lb, 200 ft, 26.8 -> 22.8 ft (exact conversion factors).
    v = edited.parameter_sets[base]
    assert v["vehicle"]["trim.airspeed"] == pytest.approx(120 * 1852 / 3600, rel=1e-15)
    assert v["vehicle"]["mass.grossWeight"] == pytest.approx(16000 * 0.45359237, rel=1e-15)
    assert v["actuator"]["profile.targetRadius"] == pytest.approx(22.8 * 0.3048, rel=1e-15)
    assert v["controller"]["heave.compensator"] == 2
    # Every other set and every other file byte for byte the shipped SSP's.
    with zipfile.ZipFile(ssp) as a, zipfile.ZipFile(path) as b:
        assert a.namelist() == b.namelist()
        for name in a.namelist():
            if not name.startswith(f"resources/{base}."):
                assert a.read(name) == b.read(name), name


def test_judge_reads_the_bounds() -> None:
    # Made-up rows: 21 ft of altitude lost fails, 19 ft passes; a 2.5 kt lateral drift fails.
    n = 18001
    t = [i * 0.01 for i in range(1, n + 1)]

    def rows(loss_ft: float, lateral_kt: float) -> dict:
        ramp = [i / (n - 1) for i in range(n)]
        return {
            "time": t,
            "vehicle.altitude": [60.96 - loss_ft * 0.3048 * r for r in ramp],
            "vehicle.groundSpeed.longitudinal": [20.0] * n,
            "vehicle.groundSpeed.lateral": [lateral_kt * 1852 / 3600 * r for r in ramp],
            "vehicle.euler.psi": [0.0] * n,
            "vehicle.rotor.omega": [27.0] * n,
            "actuator.rotor.radius": [8.0] * n,
        }

    assert acceptance.judge("fmpy", rows(19.0, 0.0)).passed
    bad = acceptance.judge("fmpy", rows(21.0, 0.0))
    assert not bad.passed and bad.altitude_loss_ft == pytest.approx(21.0)
    drift = acceptance.judge("fmpy", rows(0.0, 2.5))
    assert not drift.passed and drift.ground_speed_lateral_kt == pytest.approx(2.5)
    short = rows(0.0, 0.0)
    short = {k: v[:9000] for k, v in short.items()}
    assert not acceptance.judge("fmpy", short).passed  # stopped at 90 s: not a 180 s flight


def assert_holds(result: acceptance.CaseResult) -> None:
    assert result.flown, f"{result.case.name}: {result.trims}"
    for o in result.outcomes:
        assert o.passed, f"{result.case.name} in {o.master}: {acceptance._cell(o)}"
    agree = result.masters_agree()
    # Same FMUs, same step, same exchange order: the masters differ by round-off only.
    assert agree is None or agree < 1e-6, f"{result.case.name}: masters differ by {agree} ft"


# A 30 s retraction at 60 kt, 18,300 lb (12.9 ft lost), in all three masters.
def test_60_kt_retraction_in_three_masters(ssp: Path) -> None:
    assert_holds(acceptance.fly_case(ssp, Case(60.0, 18300.0, 22.8, 30.0)))


@pytest.mark.parametrize(
    "case",
    [
        Case(0.0, 20000.0, 22.8, 30.0),  # heaviest hover, the fastest retraction
        Case(80.0, 20000.0, 31.5, 30.0),  # heaviest extension in cruise
    ],
    ids=lambda c: c.name,
)
def test_representative_cases_in_fmpy(ssp: Path, case: Case) -> None:
    assert_holds(acceptance.fly_case(ssp, case, masters=("fmpy",)))


@pytest.mark.skipif(not LONG, reason="long: the whole grid in three masters (SPANMORPH_LONG=1)")
@pytest.mark.parametrize("case", acceptance.grid(), ids=lambda c: c.name)
def test_whole_grid_in_three_masters(ssp: Path, case: Case) -> None:
    result = acceptance.fly_case(ssp, case)
    if not result.flown:
        pytest.skip(f"{case.name}: {result.trims}")
    assert_holds(result)


def test_untrimmable_case_is_not_flown(ssp: Path) -> None:
    # 140 kt at 31.5 ft: more power than full throttle gives (the vehicle FMU refuses the trim).
    with tempfile.TemporaryDirectory() as tmp:
        path = acceptance.case_ssp(ssp, Case(140.0, 16000.0, 31.5, 30.0), Path(tmp) / "c.ssp")
        why = acceptance.trims_at_both_radii(path, Path(tmp))
    assert why is not None and "31.5 ft" in why, why


def test_table_from_written_results() -> None:
    # What `acceptance --table-only` reads back: a flown case and one the vehicle cannot trim.
    flown = acceptance.CaseResult(Case(40.0, 18300.0, 22.8, 60.0))
    flown.outcomes = [
        acceptance.Outcome("fmpy", 180.0, None, 7.7, 0.05, 0.02, 0.04, 0.36, True),
        acceptance.Outcome("ecos", 180.0, None, 21.0, 0.05, 0.02, 0.04, 0.36, False),
    ]
    refused = acceptance.CaseResult(Case(140.0, 16000.0, 31.5, 30.0), trims="no trim at 31.5 ft")
    back = [acceptance.from_json(r.to_json()) for r in (flown, refused)]
    assert [r.passed for r in back] == [False, False]
    text = acceptance.table(back, ("fmpy", "ecos"))
    assert (
        "| 40 | 18,300 | 26.8 -> 22.8 ft, 60 s | 7.7 / 0.05 / 0.02 / 0.04 / 0.36 | PASS | FAIL |"
        in text
    )
    assert "not flown: no trim at 31.5 ft" in text
    assert acceptance.summary(back) == "0 of 1 flown cases pass (1 not trimmable)"


def test_a_refusal_cell_keeps_the_named_limits_only() -> None:
    # The vehicle FMU's message as `trims_at_both_radii` passes it on (from a 120 kt case).
    fmu = (
        "no trim at 22.8 ft: vehicle: fmi2ExitInitializationMode: no trim at 120.0 kt, 20,000 lb,"
        " 200 ft, ISA +0 K, R 22.8 ft: power: the drive train needs 3289 kW (4411 hp), the engines"
        " at full throttle give 2703 kW (3624 hp) (last iterate: sticks lat 50.564 lon 16.602 coll"
        " 95.000 ped 26.427 % throttle 100.000 %, phi -4.860 deg, theta 0.672 deg, residual"
        " 1.706e3 (tolerance 1), 78 iterations) (the instance is now in the Error state)"
    )
    text = acceptance.table([acceptance.CaseResult(Case(120.0, 20000.0, 22.8, 30.0), trims=fmu)])
    cell = text.splitlines()[2].split(" | ")[3]
    assert cell == (
        "not flown: no trim at 22.8 ft: power: the drive train needs 3289 kW (4411 hp), the"
        " engines at full throttle give 2703 kW (3624 hp)"
    )
    # A reason of another form is kept whole.
    other = acceptance.CaseResult(Case(120.0, 20000.0, 22.8, 30.0), trims="no trim at 22.8 ft")
    assert "not flown: no trim at 22.8 ft |" in acceptance.table([other])


def test_table_only_keeps_the_masters_the_grid_was_flown_in(tmp_path: Path) -> None:
    # A grid flown in fmpy alone: its rewritten table has the fmpy column only, not three.
    flown = acceptance.CaseResult(Case(40.0, 18300.0, 22.8, 60.0))
    flown.outcomes = [acceptance.Outcome("fmpy", 180.0, None, 7.7, 0.05, 0.02, 0.04, 0.36, True)]
    (tmp_path / "acceptance.json").write_text(json.dumps([flown.to_json()]))
    assert cli.main(["--out", str(tmp_path), "acceptance", "--table-only"]) == 0
    head = (tmp_path / "acceptance.md").read_text().splitlines()[2]
    assert head.endswith("| fmpy | masters agree (ft) |"), head
