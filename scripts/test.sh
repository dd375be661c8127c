#!/usr/bin/env bash
# Run the tests (fast ones by default; pass pytest arguments through, e.g. -m slow).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# readers of our exports that we did not write (glTF validator, three.js), for tests/test_export.py
if command -v npm >/dev/null && [ ! -d tests/js/node_modules/three ]; then
    npm ci --prefix tests/js --no-audit --no-fund --silent
fi
exec .venv/bin/python -m pytest -q "$@"
