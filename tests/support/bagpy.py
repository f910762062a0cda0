"""bagpy 0.5's CSV of a topic (bagreader.message_by_topic), on messages that genpy decoded:
the reference the tests hold catsim's default CSV style to.

bagpy walks each message's __slots__: a value with __slots__ (a message, genpy's Time and
Duration) is flattened with '.', anything else is one value; at the top level a tuple (genpy
decodes every numeric array but uint8[] and bool[] as one) is split into name_0 ... name_N.
The column names are those of the topic's first message; every row holds its own message's
values. Python's csv module writes them (str of each value, CRLF line ends)."""
import csv
import io


def slot_values(obj, slot):
    """(values, names) of one slot, as bagpy's slotvalues gives them"""
    value = getattr(obj, slot)
    inner = getattr(value, '__slots__', None)
    if inner is None:
        return value, slot
    values, names = [], []
    for s in inner:
        v, n = slot_values(value, s)
        if isinstance(n, list):
            names += [slot + '.' + x for x in n]
            values += v[:len(n)]
        else:
            names.append(slot + '.' + n)
            values.append(v)
    return values, names


def columns(msg):
    """(names, values) of one message's row"""
    names, values = [], []
    for s in msg.__slots__:
        v, n = slot_values(msg, s)
        if isinstance(v, tuple):
            n = [f"{n}_{i}" for i in range(len(v))]
        if isinstance(n, list):
            names += n
            values += [v[i] for i in range(len(n))]
        else:
            names.append(n)
            values.append(v)
    return names, values


def cell(value):
    """the text Python's csv module writes for a value"""
    return repr(value) if isinstance(value, float) else str(value)


def topic_csv(messages):
    """the bytes bagpy writes for a topic: messages is a list of (message, rospy.Time)"""
    out = io.StringIO(newline='')
    w = csv.writer(out, delimiter=',')
    w.writerow(['Time'] + columns(messages[0][0])[0])
    for m, t in messages:
        w.writerow([t.secs + t.nsecs * 1e-9] + columns(m)[1])
    return out.getvalue().encode('utf-8')
