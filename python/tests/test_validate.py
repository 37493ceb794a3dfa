"""Every packed FMU, FMI 2.0 and FMI 3.0 (`dist/fmi3/`), passes the two independent checkers
without a single message."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from harness.paths import DIST_DIR, PYTHON, dist_fmus

BIN = Path(PYTHON).parent
# Collected at import: an empty dist/ yields one failing case instead of silently none.
FMUS = (dist_fmus() + sorted((DIST_DIR / "fmi3").glob("*.fmu"))) or [None]


def _id(p: Path | None) -> str:
    return str(p.relative_to(DIST_DIR)) if p else "no-fmu-in-dist"


def _require(fmu: Path | None) -> Path:
    if fmu is None:
        pytest.fail(f"no FMU in {DIST_DIR}: run `cargo run --release --bin pack`", pytrace=False)
    return fmu


@pytest.mark.parametrize("fmu", FMUS, ids=_id)
def test_fmpy_validate_is_silent(fmu: Path | None) -> None:
    proc = subprocess.run(
        [BIN / "fmpy", "validate", _require(fmu)], capture_output=True, text=True, timeout=60
    )
    # fmpy exits with the number of problems and prints exactly this line when there are none.
    assert proc.returncode == 0, f"fmpy validate failed:\n{proc.stdout}{proc.stderr}"
    assert proc.stdout.strip() == "No problems found." and proc.stderr.strip() == "", (
        f"fmpy validate printed:\n{proc.stdout}{proc.stderr}"
    )


@pytest.mark.parametrize("fmu", FMUS, ids=_id)
def test_fmutool_check_passes(fmu: Path | None) -> None:
    proc = subprocess.run(
        [BIN / "fmutool", "-input", _require(fmu), "-check"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, (
        f"fmutool -check exit {proc.returncode}:\n{proc.stdout}{proc.stderr}"
    )
