#!/usr/bin/env bash
# Scenario test: a world that does not do what the file declares makes the run invalid (exit 2,
# with the fault or the contact named), both in `check` (physics only) and in `run`; the same
# scenario corrected is valid.
# Usage: invalid_runs.sh GROUNDFUSION WORKDIR
set -euo pipefail
gf="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"

# A carpet pulled 1.5 m ahead of a robot that stands still at the origin.
cat > "$work/carpet_elsewhere.yaml" <<'YAML'
name: carpet_elsewhere
world: office
duration: 12
seed: 12
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  commands: [{start: 0, end: 12, v: 0.0, omega: 0.0}]
faults:
  - {type: carpet_pull, start: 3, end: 10, speed: 0.15, x: 2.5, y: 0, dir_deg: 60}
sensors: {camera: {width: 160, height: 120}}
estimator:
  baselines: [wheel_odometry]
checks:
  detections:
    - {truth: carpet_pull, event: wheel_anomaly, recall_min: 0.9}
YAML
# A route 1.25 m left of the x axis: straight through the column at (1.75, 1.25).
cat > "$work/into_column.yaml" <<'YAML'
name: into_column
world: office
duration: 12
seed: 3
robot: {x: 0, y: 1.25, yaw_deg: 0}
route:
  waypoints: [{x: 3.5, y: 1.25, speed: 0.4}]
sensors: {camera: {width: 160, height: 120}}
checks:
  accuracy: {ate_rmse_max: 0.5}
YAML

expect_invalid() {  # file, pattern
  set +e
  "$gf" check "$1" > "$work/check.log" 2>&1
  local rc=$?
  set -e
  [ "$rc" = 2 ] || { echo "check $1: expected exit 2, got $rc"; cat "$work/check.log"; exit 1; }
  grep -q "$2" "$work/check.log" || { echo "check $1: no '$2' in"; cat "$work/check.log"; exit 1; }
}
expect_invalid "$work/carpet_elsewhere.yaml" "fault 0 (carpet_pull, 3-10 s) had no physical effect: body 0.000 m/s, wheels 0.000 m/s"
grep -q "the robot is not on the carpet" "$work/check.log"
expect_invalid "$work/into_column.yaml" "unplanned contact: robot geom 'chassis' touched '.*column_ne"
grep -q "stuck: commanded 0.40 m/s" "$work/check.log"

# The full run of an invalid scenario says so too (exit 2, INVALID in results.json).
set +e
"$gf" run "$work/carpet_elsewhere.yaml" --quiet --no-baselines --out "$work/run_carpet" > "$work/run.log" 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || { echo "run: expected exit 2, got $rc"; cat "$work/run.log"; exit 1; }
grep -q "INVALID" "$work/run.log"
grep -q '"valid": false' "$work/run_carpet/results.json"

# Corrected (the carpet under the robot, the route along the free aisle): valid.
sed 's/x: 2.5, y: 0, dir_deg: 60/x: 0, y: 0, dir_deg: 60/' "$work/carpet_elsewhere.yaml" > "$work/carpet_under.yaml"
"$gf" check "$work/carpet_under.yaml" | grep -q -- "-> valid"
sed 's/y: 1.25/y: 2.5/g' "$work/into_column.yaml" > "$work/aisle.yaml"
"$gf" check "$work/aisle.yaml" | grep -q -- "-> valid"
echo "invalid runs: carpet elsewhere and a route into a column exit 2 with the cause; corrected, both valid"
