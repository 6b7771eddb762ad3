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

# The checks' verdict is the scenario tests' business; here only identity counts. A bag has no
# labels.csv, so the scenario's label-based detection checks (office3: wheel-anomaly false
# alarms) would be an input error (exit 2): both replays drop them.
nolabels=(--set 'checks.detections=[]')
set +e
"$gf" replay "$work/dataset" --scenario "$scenario" "${small[@]}" "${nolabels[@]}" --quiet --no-baselines \
     --out "$work/from_dataset"
rc_ds=$?
"$gf" replay-rosbag "$work/office3.bag" --calibration "$work/dataset/calibration.yaml" --scenario "$scenario" \
     "${small[@]}" "${nolabels[@]}" --quiet --no-baselines --out "$work/from_bag"
rc_bag=$?
set -e
[ "$rc_ds" -le 1 ] && [ "$rc_bag" = "$rc_ds" ] || { echo "dataset replay exit $rc_ds, bag replay exit $rc_bag"; exit 1; }
cmp "$work/from_dataset/trajectory.tum" "$work/from_bag/trajectory.tum"
strip_clock() { sed -E 's/"ms":[-0-9.e+]+,?//g' "$1"; }
cmp <(strip_clock "$work/from_dataset/events.jsonl") <(strip_clock "$work/from_bag/events.jsonl")
echo "rosbag: trajectory.tum ($(wc -l < "$work/from_bag/trajectory.tum") poses) and events identical to the dataset replay"

# A bag without the odometry topic is bad input: exit 2, the message names the topic.
set +e
"$gf" replay-rosbag "$work/office3.bag" --calibration "$work/dataset/calibration.yaml" --scenario "$scenario" \
     "${small[@]}" --quiet --odom-topic /wheel/odom --out "$work/bad" > "$work/bad.log" 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || { echo "expected exit 2 for a missing topic, got $rc"; cat "$work/bad.log"; exit 1; }
grep -q "topic '/wheel/odom' (nav_msgs/Odometry) not found" "$work/bad.log"
echo "missing topic: exit 2 naming the topic"
