"""Four instances with different parameters: four sequential runs, then the same four on four
threads at once. `python -m harness.threads <unpacked-fmu-dir> --out result.json`."""

from __future__ import annotations

import argparse
import json
import sys
import threading
from pathlib import Path

from harness import drive
from harness.fmi2 import Fmi2Library, Instance, read_unpacked

H_S = 0.05
N_STEPS = 3600  # 180 s

PARAMETER_SETS = [
    {},  # the start values: 60 s smooth retraction from 30 s
    {"profile.targetRadius": 9.6012, "profile.duration": 30.0, "profile.shape": 1},
    {"profile.startTime": 5.0, "profile.duration": 20.0, "limits.rate": 0.02},  # rate-limited
    {"profile.initialRadius": 7.5, "profile.targetRadius": 9.0, "profile.startTime": 50.0},
]


def run_one(lib: Fmi2Library, fmu, params: dict, name: str, out: list, barrier=None) -> None:
    inst = Instance(lib, fmu.guid, fmu.resource_uri, name=name)
    drive.start(fmu, inst, params)
    if barrier is not None:
        barrier.wait()
    out.extend(drive.steps(fmu, inst, 0, N_STEPS, H_S))
    inst.free()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser()
    p.add_argument("root", type=Path)
    p.add_argument("--out", type=Path, required=True)
    a = p.parse_args(argv)
    fmu = read_unpacked(a.root)
    lib = Fmi2Library(fmu.so_path)

    sequential = []
    for i, params in enumerate(PARAMETER_SETS):
        rows: list = []
        run_one(lib, fmu, params, f"seq{i}", rows)
        sequential.append(rows)

    threaded = [[] for _ in PARAMETER_SETS]
    errors: list[str] = []
    barrier = threading.Barrier(len(PARAMETER_SETS))

    def worker(i: int) -> None:
        try:
            run_one(lib, fmu, PARAMETER_SETS[i], f"thr{i}", threaded[i], barrier)
        except Exception as e:  # reported to the parent, which fails the test with it
            errors.append(f"thread {i}: {e!r}")

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(len(PARAMETER_SETS))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    a.out.write_text(json.dumps({"sequential": sequential, "threaded": threaded, "errors": errors}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
