#!/usr/bin/python3
"""Checks a bag's transform tree as RViz and Foxglove use it: /tf_static (latched) and /tf
(tf2_msgs/TFMessage) make one tree, and every frame_id and child_frame_id of every other
message in the bag resolves in it to the one fixed frame `world`; prints the names of the
static world's markers (/world/markers, visualization_msgs/MarkerArray).

    check_tf.py BAG"""
import sys

import rosbag


def main():
    bag = rosbag.Bag(sys.argv[1])
    parent = {}
    tf_count = {"/tf": 0, "/tf_static": 0}
    for topic, m, _ in bag.read_messages(topics=["/tf", "/tf_static"]):
        tf_count[topic] += 1
        for t in m.transforms:
            child, up = t.child_frame_id, t.header.frame_id
            if parent.get(child, up) != up:
                sys.exit(f"check_tf: {child} has two parents: {parent[child]} and {up}")
            parent[child] = up
    if tf_count["/tf_static"] != 1 or tf_count["/tf"] == 0:
        sys.exit(f"check_tf: {tf_count['/tf_static']} /tf_static and {tf_count['/tf']} /tf messages")

    def root(frame):
        seen = set()
        while frame in parent:
            if frame in seen:
                sys.exit(f"check_tf: a loop through {frame}")
            seen.add(frame)
            frame = parent[frame]
        return frame

    frames = {}
    for topic, m, _ in bag.read_messages():
        if topic in ("/tf", "/tf_static"):
            continue
        for f in (getattr(getattr(m, "header", None), "frame_id", None), getattr(m, "child_frame_id", None)):
            if f:
                frames.setdefault(f, topic)
    bad = {f: t for f, t in frames.items() if root(f) != "world"}
    if bad:
        sys.exit("check_tf: frames that do not resolve to world: " +
                 ", ".join(f"{f} (on {t}, root {root(f)})" for f, t in sorted(bad.items())))
    markers = [m for _, m, _ in bag.read_messages(topics=["/world/markers"])]
    if len(markers) != 1:
        sys.exit(f"check_tf: {len(markers)} /world/markers messages (one, latched, expected)")
    print("check_tf: markers: " + " ".join(f"{k.text}:{k.type}:{len(k.points)}" for k in markers[0].markers))
    print(f"check_tf: {len(parent)} frames in one tree under world; the {len(frames)} frames the bag's "
          f"messages name all resolve to it")


if __name__ == "__main__":
    main()
