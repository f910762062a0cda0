#!/usr/bin/python3
"""Reads a bag with Debian's python3-rosbag (the reader bagpy uses) and checks
it against catsim-bag's view of the same file.

  check_bag.py BAG CSV_DIR INFO_YAML [--flat]
                                       every message decodes with its ROS class;
                                       counts, types, MD5s, times match catsim-bag
                                       info; every CSV catsim-bag export wrote is
                                       byte for byte the file bagpy 0.5 writes (with
                                       --flat: has the rows of every number a column)
  check_bag.py --write BAG COMPRESSION writes a bag with rosbag (for catsim-bag to read)
"""
import csv
import io
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rosflat import flatten  # noqa: E402
import bagpy  # noqa: E402

import rosbag
import yaml


def csv_name(topic):
    return topic.replace('/', '-').lstrip('-') + '.csv'


def check(bag_path, csv_dir, info_yaml, flat):
    failures = []
    bag = rosbag.Bag(bag_path)
    info = yaml.safe_load(open(info_yaml))
    ti = bag.get_type_and_topic_info()
    ours = {t['topic']: t for t in info['topics']}
    if set(ours) != set(ti.topics):
        failures.append(f"topics differ: rosbag {sorted(ti.topics)} catsim {sorted(ours)}")
    for topic, v in ti.topics.items():
        o = ours.get(topic, {})
        if o.get('type') != v.msg_type or o.get('messages') != v.message_count:
            failures.append(f"{topic}: rosbag {v.msg_type} x{v.message_count}, catsim {o}")
    md5s = {t['type']: t['md5'] for t in info['types']}
    for typ, md5 in ti.msg_types.items():
        if md5s.get(typ) != md5:
            failures.append(f"{typ}: rosbag md5 {md5}, catsim {md5s.get(typ)}")
    if bag.get_message_count() != info['messages']:
        failures.append(f"messages: rosbag {bag.get_message_count()} catsim {info['messages']}")
    for key, ros in (('start', bag.get_start_time()), ('end', bag.get_end_time())):
        if abs(ros - info[key]) > 1e-9:
            failures.append(f"{key}: rosbag {ros} catsim {info[key]}")
    # every message, decoded by its ROS class, flattened as bagpy does
    rows, columns, messages = {}, {}, {}
    for topic, msg, t in bag.read_messages():
        if msg._md5sum != ti.msg_types[msg._type]:
            failures.append(f"{topic}: class md5 {msg._md5sum}")
        if not flat:
            messages.setdefault(topic, []).append((msg, t))
            continue
        cols = []
        flatten(msg, '', cols)
        order = columns.setdefault(topic, {})
        for k, _ in cols:
            order.setdefault(k, len(order))
        rows.setdefault(topic, []).append((repr(t.to_sec()), dict(cols)))
    checked = 0
    for topic in ti.topics if not flat else ():
        with open(f"{csv_dir}/{csv_name(topic)}", 'rb') as f:
            got = f.read()
        want = bagpy.topic_csv(messages[topic])
        if got != want:
            g, w = got.split(b'\r\n'), want.split(b'\r\n')
            for i, (a, b) in enumerate(zip(g, w)):
                if a != b:
                    k = next(j for j in range(min(len(a), len(b)) + 1) if j >= min(len(a), len(b)) or a[j] != b[j])
                    failures.append(f"{csv_name(topic)} line {i + 1} byte {k}: catsim {a[max(0, k - 30):k + 40]!r} "
                                    f"bagpy {b[max(0, k - 30):k + 40]!r}")
                    break
            else:
                failures.append(f"{csv_name(topic)}: {len(g)} lines, bagpy {len(w)}")
        checked += len(messages[topic])
    for topic in ti.topics if flat else ():
        with open(f"{csv_dir}/{csv_name(topic)}", newline='') as f:
            got = list(csv.reader(f))
        # a pandas frame of the rows: the union of columns, empty where a row has none
        names = sorted(columns[topic], key=columns[topic].get)
        want = [['Time'] + names] + [[t] + [d.get(n, '') for n in names] for t, d in rows[topic]]
        if got != want:
            for i, (a, b) in enumerate(zip(got, want)):
                if a != b:
                    failures.append(f"{csv_name(topic)} row {i}: catsim {a[:6]}... bagpy {b[:6]}...")
                    break
            else:
                failures.append(f"{csv_name(topic)}: {len(got)} rows, bagpy {len(want)}")
        checked += len(want) - 1
    for f in failures:
        print("FAIL", f)
    print(f"{checked} messages compared; {1 if not failures else 0} passed, {1 if failures else 0} failed")
    return 1 if failures else 0


def write(bag_path, compression):
    from geometry_msgs.msg import Twist
    from sensor_msgs.msg import LaserScan
    from std_msgs.msg import Float64, UInt32
    import rospy
    with rosbag.Bag(bag_path, 'w', compression=compression) as b:
        for i in range(50):
            t = rospy.Time(1, i * 20000000)
            tw = Twist()
            tw.linear.x = i * 0.5
            tw.angular.z = -0.01 * i
            b.write('/ego/cmd_vel', tw, t)
            b.write('/ego/lead_dist', Float64(100.0 - i), t)
            b.write('/p/inbox', UInt32(7000 + i), t)
            if i % 10 == 0:
                s = LaserScan()
                s.header.frame_id = 'ego/laser'
                s.header.stamp = t
                s.angle_min, s.angle_max = -1.57, 1.57
                s.ranges = [1.5 + k * 0.25 for k in range(8)]
                b.write('/ego/front_laser_points', s, t)
    return 0


if __name__ == '__main__':
    if sys.argv[1] == '--write':
        sys.exit(write(sys.argv[2], sys.argv[3]))
    sys.exit(check(sys.argv[1], sys.argv[2], sys.argv[3], '--flat' in sys.argv[4:]))
