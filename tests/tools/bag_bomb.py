#!/usr/bin/env python3
"""Hand-made one-chunk bags that a reader must refuse, byte by byte as the ROS bag 2.0 format
lays them out:
    bag_bomb.py OUT.bag CLAIMED_BYTES REAL_BYTES   a bz2 chunk whose header gives CLAIMED bytes
                                                   and whose data expands to REAL (a bomb, or a
                                                   chunk that holds less than it says)
    bag_bomb.py OUT.bag --duplicate-connection     two connections with one id (/x and /y)"""
import bz2
import struct
import sys


def field(k, v):
    b = k.encode() + b"=" + v
    return struct.pack("<I", len(b)) + b


def record(fields, data):
    h = b"".join(fields)
    return struct.pack("<I", len(h)) + h + struct.pack("<I", len(data)) + data


def connection(topic, conn_id):
    data = b"".join([field("topic", topic), field("type", b"std_msgs/Bool"),
                     field("md5sum", b"8b94c1b53db61fb6aed406028ad6332a"), field("message_definition", b"bool data")])
    return record([field("op", b"\x07"), field("topic", topic), field("conn", struct.pack("<I", conn_id))], data)


def message(conn_id, value):
    return record([field("op", b"\x02"), field("conn", struct.pack("<I", conn_id)),
                   field("time", struct.pack("<II", 0, 0))], bytes([value]))


if sys.argv[2] == "--duplicate-connection":
    conns = [connection(b"/x", 0), connection(b"/y", 0)]
    inner = conns[0] + message(0, 1)
    chunk = record([field("op", b"\x05"), field("compression", b"none"), field("size", struct.pack("<I", len(inner)))],
                   inner)
else:
    claimed, real = int(sys.argv[2]), int(sys.argv[3])
    conns = [connection(b"/x", 0)]
    chunk = record([field("op", b"\x05"), field("compression", b"bz2"), field("size", struct.pack("<I", claimed))],
                   bz2.compress(b"\0" * real, 9))
chunk_pos = 13 + 4096  # after the magic line and the header record (padded to 4096 bytes)
chunk_info = record([field("op", b"\x06"), field("ver", struct.pack("<I", 1)), field("chunk_pos", struct.pack("<Q", chunk_pos)),
                     field("start_time", struct.pack("<II", 0, 0)), field("end_time", struct.pack("<II", 1, 0)),
                     field("count", struct.pack("<I", 1))], struct.pack("<II", 0, 1))
index_pos = chunk_pos + len(chunk)
h = b"".join([field("op", b"\x03"), field("index_pos", struct.pack("<Q", index_pos)),
              field("conn_count", struct.pack("<I", len(conns))), field("chunk_count", struct.pack("<I", 1))])
pad = 4096 - len(h) - 8
header = struct.pack("<I", len(h)) + h + struct.pack("<I", pad) + b" " * pad
with open(sys.argv[1], "wb") as f:
    f.write(b"#ROSBAG V2.0\n" + header + chunk + b"".join(conns) + chunk_info)
