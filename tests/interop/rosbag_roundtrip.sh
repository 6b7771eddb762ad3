#!/usr/bin/env bash
# Scenario test (#12): a short low-res office3 record exported as a ROS 1 bag
#  - `rosbag info` lists every topic with the right type and count, Python rosbag reads back
#    images/IMU/odometry/ground truth equal to the dataset, stamps monotonic (check_bag.py);
#  - our estimator replayed from the bag gives the same trajectory as from the dataset folder.
# Usage: rosbag_roundtrip.sh GROUNDFUSION SCENARIO WORKDIR
set -euo pipefail
gf="$1"; scenario="$2"; work="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$work"; mkdir -p "$work"
small=(--quick --set duration=8 --set sensors.camera.width=160 --set sensors.camera.height=120)
"$gf" record "$scenario" "${small[@]}" --quiet --out "$work/dataset"
"$gf" export-rosbag "$work/dataset" --out "$work/office3.bag"
rosbag info "$work/office3.bag"
/usr/bin/python3 "$here/check_bag.py" "$work/office3.bag" "$work/dataset"

# The checks' verdict is the scenario tests' business; here identity counts: the bag carries the
# fault timeline and the truth labels, so the bag replay grades what the dataset replay grades
# (office3: wheel-anomaly false alarms on the labels) with the same checks and values.
set +e
"$gf" replay "$work/dataset" --scenario "$scenario" "${small[@]}" --quiet --no-baselines --require-all \
     --out "$work/from_dataset"
rc_ds=$?
"$gf" replay-rosbag "$work/office3.bag" --calibration "$work/dataset/calibration.yaml" --scenario "$scenario" \
     "${small[@]}" --quiet --no-baselines --require-all --out "$work/from_bag"
rc_bag=$?
set -e
[ "$rc_ds" -le 1 ] && [ "$rc_bag" = "$rc_ds" ] || { echo "dataset replay exit $rc_ds, bag replay exit $rc_bag"; exit 1; }
# Same checks, statuses and values (to 1e-9 relative: the bag's truth is PoseStamped, not TUM text).
same_checks() {
  /usr/bin/python3 - "$@" <<'PY'
import json, math, sys
a, b = (json.load(open(f))["checks"] for f in sys.argv[1:])
def same(x, y):
    if isinstance(x, float) and isinstance(y, float):
        return math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-12)
    return x == y
ok = len(a) == len(b) and all(x["name"] == y["name"] and x["status"] == y["status"] and same(x["value"], y["value"])
                              for x, y in zip(a, b))
sys.exit(0 if ok else 1)
PY
}
same_checks "$work/from_dataset/results.json" "$work/from_bag/results.json" \
  || { echo "bag replay checks differ from the dataset replay's"; exit 1; }
grep -q '"status": "passed"\|"status": "failed"' "$work/from_bag/results.json"
cmp "$work/from_dataset/trajectory.tum" "$work/from_bag/trajectory.tum"
strip_clock() { sed -E 's/"ms":[-0-9.e+]+,?//g' "$1"; }
cmp <(strip_clock "$work/from_dataset/events.jsonl") <(strip_clock "$work/from_bag/events.jsonl")
echo "rosbag: trajectory.tum ($(wc -l < "$work/from_bag/trajectory.tum") poses) and events identical to the dataset replay"

# The generated peer config: wdetect off (office3 has no wheel fault), --peer-set overrides a
# key, an unknown key is refused before anything is written.
grep -q "^wdetect: 0" "$work/office3_groundfusion.yaml"
"$gf" export-rosbag "$work/dataset" --out "$work/peer.bag" --peer-set wdetect=1 --peer-set multiple_thread=0 > /dev/null
grep -q "^wdetect: 1" "$work/peer_groundfusion.yaml"
grep -q "^multiple_thread: 0" "$work/peer_groundfusion.yaml"
set +e
"$gf" export-rosbag "$work/dataset" --out "$work/nokey.bag" --peer-set wdetct=1 > "$work/nokey.log" 2>&1
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "no key 'wdetct'" "$work/nokey.log" && [ ! -e "$work/nokey.bag" ] \
  || { echo "expected exit 2 and no bag for an unknown peer key, got $rc"; cat "$work/nokey.log"; exit 1; }
echo "peer config: wdetect per recording, --peer-set overrides, unknown keys refused"

# A real robot's bag (no truth, fault or label topics): the checks that need them are not
# measured (neither pass nor fail); the estimator's own checks (init, coverage) still grade.
/usr/bin/python3 - "$work/office3.bag" "$work/bare.bag" <<'PY'
import sys, rosbag
drop = {"/ground_truth/pose", "/ground_truth/imu_pose", "/groundfusion/faults", "/groundfusion/labels"}
with rosbag.Bag(sys.argv[1]) as src, rosbag.Bag(sys.argv[2], "w") as dst:
    for topic, msg, t in src.read_messages():
        if topic not in drop:
            dst.write(topic, msg, t)
PY
set +e
"$gf" replay-rosbag "$work/bare.bag" --calibration "$work/dataset/calibration.yaml" --scenario "$scenario" \
     "${small[@]}" --quiet --out "$work/from_bare" > "$work/bare.log"
rc=$?
set -e
[ "$rc" -le 1 ] || { echo "bag without truth: exit $rc"; cat "$work/bare.log"; exit 1; }
/usr/bin/python3 -c 'import json,sys
for c in json.load(open(sys.argv[1]))["checks"]:
    needs_truth = c["name"].split(".")[0] in ("accuracy", "detect", "beats")
    sys.exit(1) if needs_truth and c["status"] != "not_measured" else None' "$work/from_bare/results.json" \
  || { echo "a check that needs the truth was graded without it"; cat "$work/bare.log"; exit 1; }
grep -q "checks not measured" "$work/bare.log"
grep -q "n/m \] accuracy.ate_rmse_m .*no ground truth" "$work/bare.log"
cmp "$work/from_dataset/trajectory.tum" "$work/from_bare/trajectory.tum"
echo "bag without truth topics: accuracy, detections and comparisons not measured, same trajectory"

# A bag without the odometry topic is bad input: exit 2, the message names the topic.
set +e
"$gf" replay-rosbag "$work/office3.bag" --calibration "$work/dataset/calibration.yaml" --scenario "$scenario" \
     "${small[@]}" --quiet --odom-topic /wheel/odom --out "$work/bad" > "$work/bad.log" 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || { echo "expected exit 2 for a missing topic, got $rc"; cat "$work/bad.log"; exit 1; }
grep -q "topic '/wheel/odom' (nav_msgs/Odometry) not found" "$work/bad.log"
echo "missing topic: exit 2 naming the topic"
