#!/usr/bin/env bash
# Run the tests (fast ones by default; pass pytest arguments through, e.g. -m slow).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh all
# readers and a browser driver we did not write (glTF validator, three.js, playwright-core), for the tests
if command -v npm >/dev/null && { [ ! -d tests/js/node_modules/three ] || [ ! -d tests/js/node_modules/playwright-core ]; }; then
    npm ci --prefix tests/js --no-audit --no-fund --silent
fi
exec .venv/bin/python -m pytest -q "$@"
