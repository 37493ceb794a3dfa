#!/usr/bin/env bash
# The main job: set up, pack the FMUs and the closed-loop SSP, fly the 40 kt retraction
# (26.8 -> 22.8 ft over 60 s, PII heave) and print its summary and where the figures are.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/setup.sh
cargo run --release --bin pack
# The runner draws the rotor-disk figures with the engineers' command line (`spanmorph disk`).
cargo build --release -p spanmorph-cli
PYTHONPATH="$ROOT/python${PYTHONPATH:+:$PYTHONPATH}" \
    .venv/bin/python -m spanmorph_runner --ssp dist/SpanMorphClosedLoop.ssp --out results \
    run cruise40-retract
echo "figures: $ROOT/results/cruise40-retract/*.png (CSV: signals.csv, summary: summary.json)"
