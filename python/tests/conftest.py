"""Shared fixtures: the packed artefacts in dist/ (built by `cargo run --release --bin pack`)."""

from __future__ import annotations

from pathlib import Path

import pytest

from harness.fmi2 import UnpackedFmu, unpack_fmu
from harness.paths import DIST_DIR, dist_fmus
from harness.runner import require_ssp

PACK_HINT = (
    "run `cargo run --release --bin pack` from the repository root (scripts/test-all.sh does)"
)


def require(path: Path) -> Path:
    if not path.is_file():
        pytest.fail(f"{path} is missing: {PACK_HINT}", pytrace=False)
    return path


@pytest.fixture(scope="session")
def dist_fmu_paths() -> list[Path]:
    fmus = dist_fmus()
    if not fmus:
        pytest.fail(f"no FMU in {DIST_DIR}: {PACK_HINT}", pytrace=False)
    return fmus


@pytest.fixture(scope="session")
def actuator_fmu() -> Path:
    return require(DIST_DIR / "SpanActuator.fmu")


@pytest.fixture(scope="session")
def demo_ssp() -> Path:
    return require(DIST_DIR / "SpanActuatorDemo.ssp")


@pytest.fixture(scope="session")
def ssp() -> Path:
    """The closed-loop system the scenario runner flies (SpanMorphClosedLoop.ssp)."""
    return require_ssp()


@pytest.fixture(scope="session")
def actuator(actuator_fmu: Path, tmp_path_factory: pytest.TempPathFactory) -> UnpackedFmu:
    """The actuator FMU unzipped once per session (for the raw ctypes tests)."""
    return unpack_fmu(actuator_fmu, tmp_path_factory.mktemp("SpanActuator"))


@pytest.fixture(scope="module")
def uh60(tmp_path_factory: pytest.TempPathFactory) -> UnpackedFmu:
    """The vehicle FMU unzipped once per test module (for the raw ctypes tests: each module
    loads its own copy of the library)."""
    return unpack_fmu(require(DIST_DIR / "SpanMorphUH60.fmu"), tmp_path_factory.mktemp("uh60"))


@pytest.fixture(scope="module")
def fcs(tmp_path_factory: pytest.TempPathFactory) -> UnpackedFmu:
    """The controller FMU unzipped once per test module (for the raw ctypes tests)."""
    fmu = require(DIST_DIR / "DynamicInversionFCS.fmu")
    return unpack_fmu(fmu, tmp_path_factory.mktemp("DynamicInversionFCS"))


@pytest.fixture(scope="module")
def vehicle(tmp_path_factory):
    """The packed vehicle FMU, unzipped once per test module: (model description, folder)."""
    from fmpy import extract, read_model_description

    fmu = require(DIST_DIR / "SpanMorphUH60.fmu")
    md = read_model_description(str(fmu))
    unzipped = extract(str(fmu), unzipdir=str(tmp_path_factory.mktemp("SpanMorphUH60")))
    return md, unzipped
