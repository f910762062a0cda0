#!/usr/bin/env python3
"""A one-chunk bag whose bz2 chunk's header gives one size and whose data expands to another
(a decompression bomb, or a chunk that holds less than it says).
    bag_bomb.py OUT.bag CLAIMED_BYTES REAL_BYTES"""
import bz2, struct, sys
def field(k, v): b = k.encode() + b'=' + v; return struct.pack('<I', len(b)) + b
def record(fields, data):
    h = b''.join(fields); return struct.pack('<I', len(h)) + h + struct.pack('<I', len(data)) + data
claimed = int(sys.argv[2]); real = int(sys.argv[3])
comp = bz2.compress(b'\0' * real, 9)
chunk = record([field('op', b'\x05'), field('compression', b'bz2'), field('size', struct.pack('<I', claimed))], comp)
conn_data = b''.join([field('topic', b'/x'), field('type', b'std_msgs/Bool'), field('md5sum', b'8b94c1b53db61fb6aed406028ad6332a'), field('message_definition', b'bool data')])
conn = record([field('op', b'\x07'), field('topic', b'/x'), field('conn', struct.pack('<I', 0))], conn_data)
start = 13 + 4096
chunk_pos = start
ci_data = struct.pack('<II', 0, 1)
chunk_info = record([field('op', b'\x06'), field('ver', struct.pack('<I', 1)), field('chunk_pos', struct.pack('<Q', chunk_pos)), field('start_time', struct.pack('<II', 0, 0)), field('end_time', struct.pack('<II', 1, 0)), field('count', struct.pack('<I', 1))], ci_data)
index_pos = chunk_pos + len(chunk)
hdr_fields = [field('op', b'\x03'), field('index_pos', struct.pack('<Q', index_pos)), field('conn_count', struct.pack('<I', 1)), field('chunk_count', struct.pack('<I', 1))]
h = b''.join(hdr_fields)
pad = 4096 - len(h) - 8
header = struct.pack('<I', len(h)) + h + struct.pack('<I', pad) + b' ' * pad
out = b'#ROSBAG V2.0\n' + header + chunk + conn + chunk_info
open(sys.argv[1], 'wb').write(out)
