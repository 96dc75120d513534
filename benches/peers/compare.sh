#!/usr/bin/env bash
# The whole peer comparison: SymPy on the exact work, SciPy on the integration.
# Installs SymPy, NumPy and SciPy with pip when they are missing. Run from anywhere.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --quiet --release --example peer_problems --example ivp_timing
python3 benches/peers/sympy_compare.py "$@"
echo
python3 benches/peers/scipy_ivp.py
