#!/usr/bin/env bash
# The main job: set up, pack the FMUs, run the span-morphing scenario and print its result.
# For now the scenario is the actuator alone (the demo SSP's 60 s retraction, in fmpy).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/setup.sh
cargo run --release --bin pack
PYTHONPATH="$ROOT/python/tests${PYTHONPATH:+:$PYTHONPATH}" \
    .venv/bin/python python/actuator_demo.py --ssp dist/SpanActuatorDemo.ssp --set retract60 \
    --csv results/actuator_retract60.csv
