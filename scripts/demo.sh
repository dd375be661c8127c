#!/usr/bin/env bash
# The main job on a fresh machine: set up, then run `gesticulate demo` (arguments pass through).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/gesticulate demo "$@"
