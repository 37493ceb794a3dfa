"""examples/fly_custom_case.py keeps working: flown for 2 s, it writes its scenario, the run's CSV
(at the case's 3,000 ft and 70 kt) and its figure."""

from __future__ import annotations

import importlib.util
import json
import subprocess
from pathlib import Path

import pytest

from harness.paths import PYTHON, REPO_ROOT
from harness.runner import ENV, require_ssp
from spanmorph_runner.units import FT_PER_M

EXAMPLE = REPO_ROOT / "examples" / "fly_custom_case.py"


def test_the_worked_example_flies_reads_and_plots(tmp_path: Path) -> None:
    ssp = require_ssp()
    proc = subprocess.run(
        [PYTHON, str(EXAMPLE), "--stop", "2", "--out", str(tmp_path), "--ssp", str(ssp)],
        capture_output=True,
        text=True,
        timeout=600,
        env=ENV,
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stderr
    folder = tmp_path / "cruise70-retract24-light"
    assert (tmp_path / "cruise70-retract24-light.toml").is_file()
    s = json.loads((folder / "summary.json").read_text())
    assert s["airspeed_kt"] == 70.0 and s["stop_s"] == pytest.approx(2.0)
    # The example's own reader: columns by name, SI; the flight starts at the case's altitude.
    spec = importlib.util.spec_from_file_location("fly_custom_case", EXAMPLE)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    sig = example.read_signals(folder / "signals.csv")
    assert len(sig["time"]) == 201 and sig["time"][-1] == pytest.approx(2.0, abs=1e-12)
    assert sig["vehicle.altitude"][0] * FT_PER_M == pytest.approx(3000.0, abs=1e-6)
    assert sig["actuator.rotor.radius"][0] * FT_PER_M == pytest.approx(26.8, abs=1e-9)
    png = (folder / "custom_case.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000  # a drawn figure, not blank
    assert f"wrote {folder / 'custom_case.png'}" in proc.stdout
