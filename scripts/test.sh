#!/usr/bin/env bash
# Run the tests (fast ones by default; pass pytest arguments through, e.g. -m slow).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/python -m pytest -q "$@"
