#!/usr/bin/env python3
"""Writes a floorcue sensor log (log v1) as a ROS 2 bag folder: metadata.yaml and one sqlite3
.db3 file with CDR-encoded messages, as rosbag2's sqlite3 storage writes them (humble).

Only the standard library (sqlite3, struct): the tests run it with any python3 and import the
bag back with `floorcue import rosbag`. The CDR encoder here is written from the message
definitions, independently of floorcue's decoder.

usage: log_to_ros2_bag.py LOG.jsonl[.gz] OUT_DIR [--epoch S] [--shuffle SEED]
  --epoch S      added to every time stamp
  --shuffle SEED the storage timestamps are shuffled (header stamps stay right)
"""
import argparse
import gzip
import json
import math
import os
import random
import sqlite3
import struct


class Cdr:
    """Little-endian CDR; alignment is relative to the end of the 4-byte encapsulation header."""

    def __init__(self):
        self.b = bytearray(b"\x00\x01\x00\x00")

    def _prim(self, fmt, v):
        n = struct.calcsize("<" + fmt)
        self.b += b"\x00" * ((-(len(self.b) - 4)) % n)
        self.b += struct.pack("<" + fmt, v)

    def u8(self, v): self._prim("B", v)
    def i32(self, v): self._prim("i", v)
    def u32(self, v): self._prim("I", v)
    def f32(self, v): self._prim("f", v)
    def f64(self, v): self._prim("d", v)

    def string(self, s):
        data = s.encode() + b"\x00"
        self.u32(len(data))
        self.b += data

    def header(self, t, frame):
        sec = int(math.floor(t))
        self.i32(sec)
        self.u32(int(round((t - sec) * 1e9)))
        self.string(frame)

    def pose(self, x, y, yaw):  # geometry_msgs/Pose (and Transform: the same bytes)
        for v in (x, y, 0.0, 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)):
            self.f64(v)


def laser_scan(rec, lidar, t):
    c = Cdr()
    c.header(t, lidar["id"])
    inc = (lidar["angle_max"] - lidar["angle_min"]) / (lidar["count"] - 1)
    for v in (lidar["angle_min"], lidar["angle_max"], inc, 0.0, 0.1, lidar["range_min"], lidar["range_max"]):
        c.f32(v)
    c.u32(len(rec["ranges"]))
    for r in rec["ranges"]:
        c.f32(float("inf") if r is None else r)
    c.u32(0)  # intensities
    return c.b


def odometry(rec, t):
    c = Cdr()
    c.header(t, "odom")
    c.string("base_link")
    c.pose(*rec["pose"])
    for _ in range(36 + 6 + 36):  # pose covariance, twist, twist covariance
        c.f64(0.0)
    return c.b


def pose_stamped(rec, t):
    c = Cdr()
    c.header(t, "map")
    c.pose(*rec["pose"])
    return c.b


def tf_static(sensors, t):
    c = Cdr()
    c.u32(len(sensors))
    for s in sensors:
        c.header(t, "base_link")
        c.string(s["id"])
        c.pose(*s["pose"])
    return c.b


def camera_info(cam, t):
    c = Cdr()
    c.header(t, cam["id"])
    c.u32(cam["height"])
    c.u32(cam["width"])
    c.string("plumb_bob")
    c.u32(5)
    for _ in range(5):
        c.f64(0.0)
    for v in (cam["fx"], 0.0, cam["cx"], 0.0, cam["fy"], cam["cy"], 0.0, 0.0, 1.0):  # k
        c.f64(v)
    for v in [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0] + [0.0] * 12:  # r, p
        c.f64(v)
    for _ in range(6):  # binning x, y; roi x_offset, y_offset, height, width
        c.u32(0)
    c.u8(0)  # roi.do_rectify
    return c.b


def detection2d_array(rec, t):
    """vision_msgs/Detection2DArray (humble): a string class_id per hypothesis."""
    c = Cdr()
    c.header(t, rec["camera"])
    c.u32(len(rec["objects"]))
    for i, o in enumerate(rec["objects"]):
        c.header(t, rec["camera"])
        c.u32(1)  # results
        c.string(o["class"])
        c.f64(o["confidence"])
        c.pose(0.0, 0.0, 0.0)
        for _ in range(36):
            c.f64(0.0)
        u0, v0, u1, v1 = o["bbox"]
        for v in ((u0 + u1) / 2.0, (v0 + v1) / 2.0, 0.0, u1 - u0, v1 - v0):  # center x, y, theta; size
            c.f64(v)
        c.string("det%d" % i)
    return c.b


def read_log(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        lines = [json.loads(line) for line in f if line.strip()]
    return lines[0], lines[1:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("log")
    ap.add_argument("out")
    ap.add_argument("--epoch", type=float, default=1000.0)
    ap.add_argument("--shuffle", type=int)
    a = ap.parse_args()
    header, records = read_log(a.log)
    lidars = {l["id"]: l for l in header["lidars"]}
    t0 = a.epoch
    msgs = [("/tf_static", "tf2_msgs/msg/TFMessage", tf_static(header["lidars"] + header["cameras"], t0), t0)]
    msgs += [("/%s/camera_info" % c["id"], "sensor_msgs/msg/CameraInfo", camera_info(c, t0), t0)
             for c in header["cameras"]]
    for rec in records:
        t = t0 + rec["t"]
        kind = rec["type"]
        if kind == "scan":
            msgs.append(("/scan_" + rec["lidar"], "sensor_msgs/msg/LaserScan",
                         laser_scan(rec, lidars[rec["lidar"]], t), t))
        elif kind == "odom":
            msgs.append(("/odom", "nav_msgs/msg/Odometry", odometry(rec, t), t))
        elif kind == "ground_truth":
            msgs.append(("/ground_truth", "geometry_msgs/msg/PoseStamped", pose_stamped(rec, t), t))
        elif kind == "detections":
            msgs.append(("/%s/detections" % rec["camera"], "vision_msgs/msg/Detection2DArray",
                         detection2d_array(rec, t), t))
    stamps = [int(round(t * 1e9)) for _, _, _, t in msgs]
    if a.shuffle is not None:
        random.Random(a.shuffle).shuffle(stamps)
    os.makedirs(a.out, exist_ok=True)
    name = os.path.basename(os.path.normpath(a.out)) + "_0.db3"
    db = sqlite3.connect(os.path.join(a.out, name))
    db.execute("CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
               "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL)")
    db.execute("CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
               "timestamp INTEGER NOT NULL, data BLOB NOT NULL)")
    topic_ids = {}
    for topic, type_name, _, _ in msgs:
        if topic not in topic_ids:
            topic_ids[topic] = (len(topic_ids) + 1, type_name, 0)
            db.execute("INSERT INTO topics VALUES (?, ?, ?, 'cdr', '')", (topic_ids[topic][0], topic, type_name))
    for (topic, _, data, _), stamp in zip(msgs, stamps):
        db.execute("INSERT INTO messages(topic_id, timestamp, data) VALUES (?, ?, ?)",
                   (topic_ids[topic][0], stamp, bytes(data)))
    db.commit()
    db.close()
    counts = {}
    for topic, _, _, _ in msgs:
        counts[topic] = counts.get(topic, 0) + 1
    with open(os.path.join(a.out, "metadata.yaml"), "w") as f:
        f.write("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n")
        f.write("  duration:\n    nanoseconds: %d\n" % (max(stamps) - min(stamps)))
        f.write("  starting_time:\n    nanoseconds_since_epoch: %d\n" % min(stamps))
        f.write("  message_count: %d\n  topics_with_message_count:\n" % len(msgs))
        for topic, (tid, type_name, _) in topic_ids.items():
            f.write("    - topic_metadata:\n        name: %s\n        type: %s\n"
                    "        serialization_format: cdr\n        offered_qos_profiles: \"\"\n"
                    "      message_count: %d\n" % (topic, type_name, counts[topic]))
        f.write("  compression_format: \"\"\n  compression_mode: \"\"\n  relative_file_paths:\n    - %s\n" % name)


if __name__ == "__main__":
    main()
