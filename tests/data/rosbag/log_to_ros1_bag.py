#!/usr/bin/env python3
"""Writes a floorcue sensor log (log v1) as a ROS 1 bag, with Debian's python3-rosbag.

The tests import the bag back with `floorcue import rosbag` and compare it with the log.
Written independently of floorcue's reader: message classes are genpy's (python3-sensor-msgs,
python3-nav-msgs, ...); nmcl_msgs (../shared/data/hsmcl-ros-msgs) is generated at run time.

usage: log_to_ros1_bag.py LOG.jsonl[.gz] OUT.bag --classes a,b,c [--epoch S] [--shuffle SEED]
  --epoch S      added to every time stamp (ROS stamps of 0 mean "unset")
  --shuffle SEED the bag's receive times are shuffled (the header stamps stay right), so the
                 bag is stored out of time order
"""
import argparse
import gzip
import json
import math
import random

import genpy
import genpy.dynamic
import rosbag
from geometry_msgs.msg import PoseStamped, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, LaserScan
from tf2_msgs.msg import TFMessage

HEADER_DEF = "uint32 seq\ntime stamp\nstring frame_id\n"
SEP = "=" * 80 + "\n"
YOLO_DEF = (
    "Header header\nYoloArray[] views\n" + SEP + "MSG: std_msgs/Header\n" + HEADER_DEF + SEP +
    "MSG: nmcl_msgs/YoloArray\nHeader header\nint16 camID\nYolo[] detections\n" + SEP +
    "MSG: nmcl_msgs/Yolo\nint16 semclass\nint64 xmin\nint64 ymin\nint64 xmax\nint64 ymax\nfloat64 confidence\n")
NMCL = genpy.dynamic.generate_dynamic("nmcl_msgs/YoloCombinedArray", YOLO_DEF)
YoloCombinedArray, YoloArray, Yolo = (NMCL["nmcl_msgs/" + n] for n in ("YoloCombinedArray", "YoloArray", "Yolo"))


def read_log(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        lines = [json.loads(line) for line in f if line.strip()]
    return lines[0], lines[1:]


def stamp(t):
    return genpy.Time.from_sec(t)


def set_yaw(q, yaw):
    q.x, q.y, q.z, q.w = 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)


def mount(frame, pose, t):
    m = TransformStamped()
    m.header.stamp = stamp(t)
    m.header.frame_id = "base_link"
    m.child_frame_id = frame
    m.transform.translation.x, m.transform.translation.y = pose[0], pose[1]
    set_yaw(m.transform.rotation, pose[2])
    return m


def scan_msg(rec, lidar, t):
    m = LaserScan()
    m.header.stamp = stamp(t)
    m.header.frame_id = lidar["id"]
    m.angle_min, m.angle_max = lidar["angle_min"], lidar["angle_max"]
    m.angle_increment = (lidar["angle_max"] - lidar["angle_min"]) / (lidar["count"] - 1)
    m.range_min, m.range_max = lidar["range_min"], lidar["range_max"]
    m.ranges = [float("nan") if r is None else r for r in rec["ranges"]]
    return m


def pose_msg(msg, rec, t, frame):
    msg.header.stamp = stamp(t)
    msg.header.frame_id = frame
    p = msg.pose.pose if isinstance(msg, Odometry) else msg.pose
    p.position.x, p.position.y = rec["pose"][0], rec["pose"][1]
    set_yaw(p.orientation, rec["pose"][2])
    return msg


def detections_msg(rec, t, classes):
    m = YoloCombinedArray()
    m.header.stamp = stamp(t)
    view = YoloArray()
    view.header.stamp = stamp(t)
    view.header.frame_id = rec["camera"]
    view.camID = int(rec["camera"][len("cam"):])
    for o in rec["objects"]:
        box = Yolo()
        box.semclass = classes.index(o["class"])
        box.xmin, box.ymin, box.xmax, box.ymax = (int(round(c)) for c in o["bbox"])
        box.confidence = o["confidence"]
        view.detections.append(box)
    m.views = [view]
    return m


def camera_info(cam, t):
    m = CameraInfo()
    m.header.stamp = stamp(t)
    m.header.frame_id = cam["id"]
    m.width, m.height = cam["width"], cam["height"]
    m.distortion_model = "plumb_bob"
    m.D = [0.0] * 5
    m.K = [cam["fx"], 0.0, cam["cx"], 0.0, cam["fy"], cam["cy"], 0.0, 0.0, 1.0]
    return m


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("log")
    ap.add_argument("bag")
    ap.add_argument("--classes", required=True)
    ap.add_argument("--epoch", type=float, default=1000.0)
    ap.add_argument("--shuffle", type=int)
    a = ap.parse_args()
    header, records = read_log(a.log)
    classes = a.classes.split(",")
    lidars = {l["id"]: l for l in header["lidars"]}
    t0 = a.epoch
    msgs = [("/tf_static", TFMessage([mount(l["id"], l["pose"], t0) for l in header["lidars"]] +
                                     [mount(c["id"], c["pose"], t0) for c in header["cameras"]]), t0)]
    msgs += [("/%s/camera_info" % c["id"], camera_info(c, t0), t0) for c in header["cameras"]]
    for rec in records:
        t = t0 + rec["t"]
        kind = rec["type"]
        if kind == "scan":
            msgs.append(("/scan_" + rec["lidar"], scan_msg(rec, lidars[rec["lidar"]], t), t))
        elif kind == "odom":
            msgs.append(("/odom", pose_msg(Odometry(), rec, t, "odom"), t))
        elif kind == "ground_truth":
            msgs.append(("/ground_truth", pose_msg(PoseStamped(), rec, t, "map"), t))
        elif kind == "detections":
            msgs.append(("/yolo", detections_msg(rec, t, classes), t))
    receive = [t for _, _, t in msgs]
    if a.shuffle is not None:
        random.Random(a.shuffle).shuffle(receive)
    with rosbag.Bag(a.bag, "w") as bag:
        for (topic, msg, _), t in zip(msgs, receive):
            bag.write(topic, msg, stamp(t))


if __name__ == "__main__":
    main()
