#!/usr/bin/env bash
# Builds everything (installing what is missing) and runs the test suite.
# Extra arguments go to meson test, e.g. --suite lib.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
status=0
meson test -C build --print-errorlogs "$@" || status=$?
# A closing line any CI reads: counts from meson's own log.
/usr/bin/python3 - build/meson-logs/testlog.json <<'PY' || true
import json, sys
counts = {}
for line in open(sys.argv[1]):
    r = json.loads(line).get("result", "")
    counts[r] = counts.get(r, 0) + 1
passed = counts.get("OK", 0) + counts.get("EXPECTEDFAIL", 0)
failed = sum(v for k, v in counts.items() if k not in ("OK", "EXPECTEDFAIL", "SKIP"))
print(f"meson: {passed} passed, {failed} failed, {counts.get('SKIP', 0)} skipped")
PY
exit $status
