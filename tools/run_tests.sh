#!/usr/bin/env bash
# Set up (packages + Release build with -Werror), then run the whole default test suite:
#   1. unit tests + quick gating scenarios (CTest labels `unit` and `scenario`), Release build;
#   2. unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
# Usage: tools/run_tests.sh [--no-asan]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
asan=1
[ "${1:-}" = "--no-asan" ] && asan=0
unset DISPLAY  # EGL must use Mesa's surfaceless platform, never an X server
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1

start=$(date +%s)
bash "$here/tools/setup.sh"
ctest --test-dir "$here/build" -L '^(unit|scenario)$' --output-on-failure --timeout 900 -j 2 \
      --output-junit "$here/build/ctest-junit.xml"

if [ "$asan" = 1 ]; then
  bash "$here/tools/setup.sh" --sanitize
  # Under sanitizers only the unit tests (the scenarios are too slow there).
  ctest --test-dir "$here/build-asan" -L '^unit$' --output-on-failure --timeout 900 -j 2
fi
echo "run_tests.sh: all tests passed in $(( $(date +%s) - start )) s"
