"""Memory and call-sequence safety under valgrind memcheck: each packed FMU driven through whole
lives by a small C harness, through FMI 2.0 (`harness/c/fmi2_lives.c`) and through FMI 3.0
(`harness/c/fmi3_lives.c`, the `dist/fmi3/` archive of the same binary): instantiate, logging
on, initialisation, steps reading every Real output, FMU state got / serialized / deserialized /
set / freed, a refused call, reset, initialisation again, steps, terminate, free. It shows no
memory error and no byte definitely lost. The vehicle lives once (it trims at every
initialisation, the slowest part under memcheck): its second initialisation after the reset
starts untrimmed (`trim.enabled` false), so the trim, the reset and the untrimmed start are each
checked once.

`scripts/setup.sh` installs valgrind (Debian package) where it is missing."""

from __future__ import annotations

import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from harness.fmi2 import unpack_fmu
from harness.paths import dist_fmus

HARNESS_DIR = Path(__file__).resolve().parent / "harness" / "c"
VERSIONS = ("fmi2", "fmi3")
LIVES = 5
STEPS, STEP_S = 20, 0.01
# The vehicle: one life, the re-initialisation untrimmed (see the module's docstring).
VEHICLE = "SpanMorphUH60"
VALGRIND = ["valgrind", "--error-exitcode=99", "--leak-check=full"]
VALGRIND += ["--errors-for-leak-kinds=definite", "--show-leak-kinds=definite"]


@pytest.fixture(scope="module")
def lives_binaries(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    for tool in ("valgrind", "cc"):
        if shutil.which(tool) is None:
            pytest.fail(f"{tool} missing: `bash scripts/setup.sh` installs valgrind", pytrace=False)
    built = {}
    for version in VERSIONS:
        out = tmp_path_factory.mktemp("memcheck") / f"{version}_lives"
        cmd = ["cc", "-std=c11", "-Wall", "-Wextra", "-Werror", "-O0", "-g", "-o", str(out)]
        source = HARNESS_DIR / f"{version}_lives.c"
        proc = subprocess.run([*cmd, str(source), "-ldl"], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr
        built[version] = out
    return built


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("fmu", dist_fmus(), ids=lambda p: p.stem)
def test_an_fmu_lives_and_dies_clean_under_memcheck(
    fmu: Path, version: str, lives_binaries: dict[str, Path], tmp_path: Path
) -> None:
    u = unpack_fmu(fmu, tmp_path / fmu.stem)
    lives_binary = lives_binaries[version]
    outputs = [v.vr for v in u.variables.values() if v.type == "Real" and v.causality == "output"]
    lives, settings = LIVES, []
    if u.model_identifier == VEHICLE:
        lives, settings = 1, [f"b{u.var('trim.enabled').vr}=0"]
    if version == "fmi3":
        # The FMI 3.0 archive carries the same binary under binaries/x86_64-linux/; FMI 3.0
        # passes the resources as a folder path, not a URI.
        three = tmp_path / f"{fmu.stem}3"
        with zipfile.ZipFile(fmu.parent / "fmi3" / fmu.name) as z:
            z.extractall(three)
        so = three / "binaries" / "x86_64-linux" / f"{u.model_identifier}.so"
        location = f"{three / 'resources'}/"
    else:
        so, location = u.so_path, u.resource_uri
    args = [str(so), u.guid, location, str(lives), str(STEPS), repr(STEP_S)]
    args += settings + [str(vr) for vr in outputs]
    proc = subprocess.run(
        [*VALGRIND, str(lives_binary), *args], capture_output=True, text=True, timeout=1800
    )
    report = proc.stderr[-3000:]
    assert proc.returncode == 0, report  # 99: a memcheck error; 1: a call answered wrongly
    assert f"{version}_lives: {lives} lives, 0 failures" in proc.stdout
    assert "ERROR SUMMARY: 0 errors from 0 contexts" in proc.stderr, report
    assert (
        "definitely lost: 0 bytes in 0 blocks" in proc.stderr
        or "All heap blocks were freed -- no leaks are possible" in proc.stderr
    ), report
