#!/usr/bin/python3
"""Checks an exported bag against its dataset folder with Debian's Python rosbag.

Usage: check_bag.py FILE.bag DATASET_DIR
- `rosbag info --yaml` lists every topic with the right type and message count;
- images (colour bgr8/rgb8, depth 16UC1 mm), IMU, odometry and ground truth read back equal to
  the dataset's (PNG and the CSV numbers are lossless: equality is exact);
- header stamps strictly increase per topic and equal the bag (receive) times.
Exit 0 when all hold; prints what differs otherwise.
"""
import csv
import json
import os
import subprocess
import sys

import numpy as np
import rosbag
import yaml
from PIL import Image

TYPES = {
    "/camera/color/image_raw": "sensor_msgs/Image",
    "/camera/aligned_depth_to_color/image_raw": "sensor_msgs/Image",
    "/camera/imu": "sensor_msgs/Imu",
    "/odom": "nav_msgs/Odometry",
    "/ground_truth/pose": "geometry_msgs/PoseStamped",
    "/ground_truth/imu_pose": "geometry_msgs/PoseStamped",
    "/groundfusion/faults": "std_msgs/String",
    "/groundfusion/labels": "std_msgs/String",
}
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def ns(stamp):
    return stamp.secs * 1000000000 + stamp.nsecs


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def check_info(bag_path, ds):
    info = yaml.safe_load(subprocess.check_output(["rosbag", "info", "--yaml", bag_path]))
    counts = json.load(open(os.path.join(ds, "dataset.json")))["counts"]
    want = {"/camera/color/image_raw": counts["rgbd"], "/camera/aligned_depth_to_color/image_raw": counts["rgbd"],
            "/camera/imu": counts["imu"], "/odom": counts["wheel"], "/ground_truth/pose": counts["truth"],
            "/ground_truth/imu_pose": counts["truth"], "/groundfusion/labels": len(lines(os.path.join(ds, "labels.csv")))}
    if os.path.exists(os.path.join(ds, "faults.jsonl")):  # a header line, then the faults
        want["/groundfusion/faults"] = 1 + len(lines(os.path.join(ds, "faults.jsonl")))
    have = {t["topic"]: (t["type"], t["messages"]) for t in info["topics"]}
    for topic, n in want.items():
        check(have.get(topic) == (TYPES[topic], n), f"rosbag info: {topic} is {have.get(topic)}, want {(TYPES[topic], n)}")


def lines(path):
    return [l.rstrip("\n") for l in open(path) if l.strip()] if os.path.exists(path) else []


def check_order(bag):
    last = {}
    for topic, msg, t in bag.read_messages():
        if not hasattr(msg, "header"):  # the fault and label lines (std_msgs/String)
            continue
        s = ns(msg.header.stamp)
        check(ns(t) == max(s, 1), f"{topic}: bag time {ns(t)} != stamp {s} (min 1 ns)")
        check(topic not in last or s > last[topic], f"{topic}: stamp {s} not after {last.get(topic)}")
        last[topic] = s


def check_imu_odom(bag, ds):
    imu = read_csv(os.path.join(ds, "imu.csv"))
    got = [m for _, m, _ in bag.read_messages(topics=["/camera/imu"])]
    check(len(got) == len(imu), f"imu: {len(got)} messages, dataset {len(imu)}")
    for row, m in zip(imu, got):
        a, w = m.linear_acceleration, m.angular_velocity
        same = ns(m.header.stamp) == int(row["t_ns"]) and [w.x, w.y, w.z, a.x, a.y, a.z] == [
            float(row[k]) for k in ("wx", "wy", "wz", "ax", "ay", "az")]
        check(same, f"imu at {row['t_ns']}: differs")
    wheel = read_csv(os.path.join(ds, "wheel.csv"))
    got = [m for _, m, _ in bag.read_messages(topics=["/odom"])]
    check(len(got) == len(wheel), f"odom: {len(got)} messages, dataset {len(wheel)}")
    for row, m in zip(wheel, got):
        same = ns(m.header.stamp) == int(row["t_ns"]) and m.twist.twist.linear.x == float(row["v_mps"]) \
            and m.twist.twist.angular.z == float(row["omega_radps"])
        check(same, f"odom at {row['t_ns']}: differs")


def image_array(m):
    dtype = np.uint16 if m.encoding == "16UC1" else np.uint8
    ch = 3 if m.encoding in ("rgb8", "bgr8") else 1
    a = np.frombuffer(m.data, dtype=dtype).reshape(m.height, m.step // (np.dtype(dtype).itemsize * ch), ch)
    a = a[:, :m.width, :]
    return a[:, :, ::-1] if m.encoding == "bgr8" else a  # -> RGB order


def check_images(bag, ds):
    frames = read_csv(os.path.join(ds, "rgbd.csv"))
    for topic, key in (("/camera/color/image_raw", "rgb"), ("/camera/aligned_depth_to_color/image_raw", "depth")):
        got = [m for _, m, _ in bag.read_messages(topics=[topic])]
        check(len(got) == len(frames), f"{topic}: {len(got)} images, dataset {len(frames)}")
        for row, m in zip(frames, got):
            png = np.array(Image.open(os.path.join(ds, row[key])))
            png = png.reshape(png.shape[0], png.shape[1], -1).astype(np.uint16 if key == "depth" else np.uint8)
            same = ns(m.header.stamp) == int(row["t_ns"]) and np.array_equal(image_array(m), png)
            check(same, f"{topic} at {row['t_ns']}: differs from {row[key]}")
            if key == "depth":
                check(m.encoding == "16UC1", f"{topic}: encoding {m.encoding}")


def check_truth(bag, ds):
    rows = [l.split() for l in open(os.path.join(ds, "groundtruth.tum")) if l.strip() and not l.startswith("#")]
    got = [m for _, m, _ in bag.read_messages(topics=["/ground_truth/pose"])]
    check(len(got) == len(rows), f"ground truth: {len(got)} poses, dataset {len(rows)}")
    for r, m in zip(rows, got):
        p, q = m.pose.position, m.pose.orientation
        same = abs(ns(m.header.stamp) * 1e-9 - float(r[0])) < 1e-9 and \
            np.allclose([p.x, p.y, p.z, q.x, q.y, q.z, q.w], [float(v) for v in r[1:]], rtol=0, atol=1e-12)
        check(same, f"ground truth at {r[0]}: differs")


def check_truth_files(bag, ds):
    """The label and fault topics carry the dataset files' lines; the IMU truth equals groundtruth_imu.tum."""
    got = [m.data for _, m, _ in bag.read_messages(topics=["/groundfusion/labels"])]
    check(got == lines(os.path.join(ds, "labels.csv")), f"labels: {len(got)} lines differ from labels.csv")
    got = [m.data for _, m, _ in bag.read_messages(topics=["/groundfusion/faults"])]
    faults = lines(os.path.join(ds, "faults.jsonl"))
    check(got[:1] == [json.dumps({"fault_timeline": True, "faults": len(faults)}, separators=(",", ":"))],
          f"faults: header line {got[:1]}")
    check(got[1:] == faults, "faults: lines differ from faults.jsonl")
    rows = [l.split() for l in open(os.path.join(ds, "groundtruth_imu.tum")) if l.strip() and not l.startswith("#")]
    got = [m for _, m, _ in bag.read_messages(topics=["/ground_truth/imu_pose"])]
    check(len(got) == len(rows), f"IMU ground truth: {len(got)} poses, dataset {len(rows)}")
    for r, m in zip(rows, got):
        p = m.pose.position
        check(np.allclose([p.x, p.y, p.z], [float(v) for v in r[1:4]], rtol=0, atol=1e-9),
              f"IMU ground truth at {r[0]}: differs from groundtruth_imu.tum")


def main():
    bag_path, ds = sys.argv[1], sys.argv[2]
    check_info(bag_path, ds)
    with rosbag.Bag(bag_path) as bag:
        check_order(bag)
        check_imu_odom(bag, ds)
        check_images(bag, ds)
        check_truth(bag, ds)
        check_truth_files(bag, ds)
    for f in failures[:20]:
        print("FAIL:", f)
    print(f"check_bag: {'OK' if not failures else str(len(failures)) + ' failures'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
