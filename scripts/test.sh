#!/usr/bin/env bash
# Builds everything (installing what is missing) and runs the test suite.
# Extra arguments go to meson test, e.g. --suite lib.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
meson test -C build --print-errorlogs "$@"
