"""Every Python snippet of the README and of `docs/*.md` runs as pasted: from the repository root,
in a fresh interpreter, once `dist/` is packed; it exits 0, prints its result and no more than a
screenful (a snippet that floods the terminal with a master's log is not usable as written)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from harness.paths import DIST_DIR

ROOT = Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^```python\n(.*?)^```", re.S | re.M)
MAX_LINES = 20


def snippets() -> list[tuple[str, str]]:
    out = []
    for doc in DOCS:
        text = doc.read_text()
        for m in FENCE.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            out.append((f"{doc.relative_to(ROOT)}:{line}", m.group(1)))
    return out


def test_the_readme_has_snippets() -> None:
    # The masters' quick starts: fmpy (actuator, vehicle, turbulence), libcosimpy, ecospy.
    assert sum(where.startswith("README.md") for where, _ in snippets()) >= 5


@pytest.mark.parametrize(("where", "code"), snippets(), ids=[w for w, _ in snippets()])
def test_a_snippet_runs_as_pasted(where: str, code: str) -> None:
    if not (DIST_DIR / "SpanMorphClosedLoop.ssp").is_file():
        pytest.skip("dist/ not packed: run `cargo run --release --bin pack`")
    # As the README runs Python: from the root, the runner importable (PYTHONPATH=python).
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    proc = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=600, env=env
    )
    assert proc.returncode == 0, f"{where}: {proc.stderr[-2000:]}"
    assert "Traceback" not in proc.stderr, f"{where}: {proc.stderr[-2000:]}"
    lines = proc.stdout.strip().splitlines() + proc.stderr.strip().splitlines()
    assert proc.stdout.strip(), f"{where} prints nothing"
    assert len(lines) <= MAX_LINES, f"{where}: {len(lines)} lines of output"


def test_docs_fmi_lists_every_packed_file() -> None:
    packed = sorted(p.name for p in DIST_DIR.glob("*.fmu")) + sorted(
        p.name for p in DIST_DIR.glob("*.ssp")
    )
    if not packed:
        pytest.skip("dist/ not packed: run `cargo run --release --bin pack`")
    text = (ROOT / "docs" / "fmi.md").read_text()
    listed = re.findall(r"^\| `dist/([^`]+)` \|", text, re.M)
    # The FMI 3.0 twins are one row: `dist/fmi3/<same name>.fmu`.
    assert sorted(x for x in listed if not x.startswith("fmi3/")) == sorted(packed)
    if any((DIST_DIR / "fmi3").glob("*.fmu")):
        assert "fmi3/<same name>.fmu" in listed
