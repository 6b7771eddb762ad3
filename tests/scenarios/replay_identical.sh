#!/usr/bin/env bash
# Scenario test: a live run recorded to disk and replayed gives a bit-identical estimate, and the
# CLI's exit codes follow the contract (0 pass, 1 failed check, 2 bad input with file:line).
# Usage: replay_identical.sh GROUNDFUSION SCENARIO WORKDIR
set -euo pipefail
gf="$1"; scenario="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
# The checks' verdict (exit 0 or 1) is the scenario test's business; here only identity counts.
set +e
"$gf" run "$scenario" --quick --quiet --out "$work/live" --record "$work/dataset"
rc_live=$?
"$gf" replay "$work/dataset" --scenario "$scenario" --quick --quiet --out "$work/replay"
rc_replay=$?
set -e
[ "$rc_live" -le 1 ] && [ "$rc_replay" = "$rc_live" ] || { echo "live exit $rc_live, replay exit $rc_replay"; exit 1; }
cmp "$work/live/trajectory.tum" "$work/replay/trajectory.tum"
# Events are identical except the wall-clock fields (solver "ms"), which measure this machine.
strip_clock() { sed -E 's/"ms":[-0-9.e+]+,?//g' "$1"; }
cmp <(strip_clock "$work/live/events.jsonl") <(strip_clock "$work/replay/events.jsonl")
echo "replay: trajectory.tum and events.jsonl (less wall-clock fields) identical to the live run"

# A dataset without labels.csv, faults.jsonl and ground truth (as a real robot's recording):
# the checks that need them are not measured (exit 0, counted), and fail under --require-all.
bare="$work/bare"
cp -r "$work/dataset" "$bare"
rm -f "$bare/labels.csv" "$bare/faults.jsonl" "$bare/groundtruth.tum"
set +e
"$gf" replay "$bare" --scenario "$scenario" --quick --quiet --no-baselines --out "$work/bare_run" > "$work/bare.log" 2>&1
rc=$?
"$gf" replay "$bare" --scenario "$scenario" --quick --quiet --no-baselines --require-all --out "$work/bare_strict" \
     > "$work/bare_strict.log" 2>&1
rc_strict=$?
set -e
[ "$rc" = 0 ] || { echo "expected exit 0 without truth, got $rc"; cat "$work/bare.log"; exit 1; }
grep -q "checks not measured" "$work/bare.log"
grep -q "n/m \] accuracy.ate_rmse_m .*not measured: no ground truth" "$work/bare.log"
grep -q "n/m \] detect.wheel_invalid->wheel_anomaly\.[a-z_]* .*needs labels.csv" "$work/bare.log"
[ "$rc_strict" = 1 ] || { echo "expected exit 1 under --require-all, got $rc_strict"; cat "$work/bare_strict.log"; exit 1; }
cmp "$work/bare_run/trajectory.tum" "$work/replay/trajectory.tum"
echo "no truth, labels or faults: exit 0 with the checks not measured, exit 1 under --require-all"

# An impossible bound must fail with exit 1 and name the check.
set +e
"$gf" replay "$work/dataset" --scenario "$scenario" --quick --quiet --out "$work/impossible" \
     --set checks.accuracy.ate_rmse_max=0.0001 > "$work/impossible.log" 2>&1
rc=$?
set -e
[ "$rc" = 1 ] || { echo "expected exit 1 for an impossible bound, got $rc"; cat "$work/impossible.log"; exit 1; }
grep -q "FAIL\] accuracy.ate_rmse_m" "$work/impossible.log"

# A broken scenario must be rejected with exit 2 and file:line before anything runs.
sed 's/^duration: .*/duration: soon/' "$scenario" > "$work/broken.yaml"
set +e
"$gf" run "$work/broken.yaml" --quiet --out "$work/broken" > "$work/broken.log" 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || { echo "expected exit 2 for a broken scenario, got $rc"; cat "$work/broken.log"; exit 1; }
grep -q "broken.yaml:[0-9]*: key 'duration': expected a number" "$work/broken.log"
[ ! -e "$work/broken/results.json" ]
echo "exit codes: 1 for a failed check, 2 for bad input (with file:line)"
