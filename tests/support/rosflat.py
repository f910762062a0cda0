"""Flattens a ROS 1 message (a genpy class instance) into bagpy-style columns:
`linear.x`, `header.stamp.secs`, arrays as `ranges_0`, values as bagpy writes them."""


def flatten(msg, prefix, out):
    for slot, typ in zip(msg.__slots__, msg._slot_types):
        add(getattr(msg, slot), typ, prefix + slot, out)


def add(value, typ, name, out):
    base = typ.split('[')[0]
    if '[' in typ:
        if base in ('uint8', 'char') and isinstance(value, (bytes, bytearray)):
            value = list(value)
        for i, v in enumerate(value):
            add(v, base, f"{name}_{i}", out)
    elif typ in ('time', 'duration'):
        out.append((name + '.secs', str(value.secs)))
        out.append((name + '.nsecs', str(value.nsecs)))
    elif hasattr(value, '__slots__'):
        flatten(value, name + '.', out)
    elif isinstance(value, bool):
        out.append((name, 'True' if value else 'False'))
    elif isinstance(value, float):
        out.append((name, repr(value)))
    elif isinstance(value, bytes):
        out.append((name, value.decode()))
    else:
        out.append((name, str(value)))
