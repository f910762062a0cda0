#!/usr/bin/python3
"""Checks catsim's message types against Debian's ROS 1 message packages.

Reads msg_samples' JSON lines; for each sample of each type: the MD5 and full
definition must equal genpy's, the bytes must deserialize with the ROS class and
serialize back to the same bytes, every flattened field must have the value
catsim wrote, and bagpy's algorithm on the decoded message must give catsim's
bagpy columns and cell texts. Run with /usr/bin/python3 (the Debian ROS packages)."""
import importlib
import io
import json
import subprocess
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rosflat import flatten  # noqa: E402
import bagpy  # noqa: E402


def main():
    samples = subprocess.run([sys.argv[1]], check=True, capture_output=True, text=True).stdout.splitlines()
    failures = 0
    checked = 0
    for line in samples:
        s = json.loads(line)
        pkg, name = s['type'].split('/')
        try:
            cls = getattr(importlib.import_module(pkg + '.msg'), name)
        except ImportError:
            # not packaged by Debian (gazebo_msgs): rosbag builds the class from the
            # definition text, and genmsg computes its MD5 from it: so do we
            import genpy.dynamic
            cls = genpy.dynamic.generate_dynamic(s['type'], s['definition'])[s['type']]
        problems = []
        if cls._md5sum != s['md5']:
            problems.append(f"md5 {s['md5']} != ROS {cls._md5sum}")
        if cls._full_text != s['definition']:
            problems.append("definition text differs from ROS")
        data = bytes.fromhex(s['bytes'])
        m = cls()
        try:
            m.deserialize(data)
            buf = io.BytesIO()
            m.serialize(buf)
            if buf.getvalue() != data:
                problems.append("ROS re-serialises to different bytes")
            fields = []
            flatten(m, '', fields)
            if fields != [tuple(f) for f in s['fields']]:
                for a, b in zip(fields, [tuple(f) for f in s['fields']]):
                    if a != b:
                        problems.append(f"field ROS {a} != catsim {b}")
                        break
                else:
                    problems.append(f"{len(fields)} ROS fields, {len(s['fields'])} catsim fields")
            names, values = bagpy.columns(m)
            want = [(n, bagpy.cell(v)) for n, v in zip(names, values)]
            got = [tuple(f) for f in s['bagpy']]
            if want != got:
                for a, b in zip(want, got):
                    if a != b:
                        problems.append(f"bagpy column {a!r} != catsim {b!r}")
                        break
                else:
                    problems.append(f"{len(want)} bagpy columns, {len(got)} catsim columns")
        except Exception as e:  # noqa: BLE001 - report any decode failure
            problems.append(f"ROS cannot deserialize: {e}")
        checked += 1
        if problems:
            failures += 1
            print(f"FAIL {s['type']}: " + "; ".join(problems))
        else:
            print(f"ok   {s['type']}")
    print(f"{checked - failures} passed, {failures} failed")
    return 1 if failures or checked == 0 else 0


if __name__ == '__main__':
    sys.exit(main())
