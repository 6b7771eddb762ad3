#!/usr/bin/env bash
# Set up (packages + Release build with -Werror), then run the whole default test suite:
#   1. unit tests, quick gating scenarios and the one-node Slurm sweep (CTest labels `unit`,
#      `scenario` and `cluster`), Release build;
#   2. clang-tidy (.clang-tidy) on the .cpp files changed in HEAD~1..HEAD (tools/clang_tidy.sh);
#   3. unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/), and
#      one short office3 run (6 s, 160x120) there: a sanitizer report aborts it (exit code > 1).
# Usage: tools/run_tests.sh [--no-asan]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
asan=1
[ "${1:-}" = "--no-asan" ] && asan=0
unset DISPLAY  # EGL must use Mesa's surfaceless platform, never an X server
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1

start=$(date +%s)
bash "$here/tools/setup.sh"
ctest --test-dir "$here/build" -L '^(unit|scenario|cluster)$' --output-on-failure --timeout 900 -j 2 \
      --output-junit "$here/build/ctest-junit.xml"
t0=$(date +%s)
bash "$here/tools/clang_tidy.sh" --since HEAD~1
echo "run_tests.sh: clang-tidy step $(( $(date +%s) - t0 )) s"

if [ "$asan" = 1 ]; then
  bash "$here/tools/setup.sh" --sanitize
  # Under sanitizers only the unit tests (the scenarios are too slow there).
  ctest --test-dir "$here/build-asan" -L '^unit$' --output-on-failure --timeout 900 -j 2
  t0=$(date +%s)
  rc=0
  "$here/build-asan/bin/groundfusion" run "$here/scenarios/office3.yaml" --quick --quiet \
      --no-baselines --set duration=6 --set sensors.camera.width=160 \
      --set sensors.camera.height=120 --out "$here/build-asan/office3_asan" || rc=$?
  # 0/1 = checks passed/failed (the shortened run is not graded); anything else = crash/report.
  if [ "$rc" -gt 1 ]; then echo "run_tests.sh: office3 under ASan/UBSan failed (exit $rc)" >&2; exit 1; fi
  echo "run_tests.sh: ASan scenario step $(( $(date +%s) - t0 )) s"
fi
echo "run_tests.sh: all tests passed in $(( $(date +%s) - start )) s"
