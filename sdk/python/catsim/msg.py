"""catsim's message types, one Python class per SDK type: ``catsim.msg.geometry_msgs.Twist``.

Fields have their ROS names; nested messages are attributes (``odom.pose.pose.position.x``);
arrays of numbers are numpy arrays (``LaserScan.ranges`` is float32), arrays of messages and of
strings are lists. A message is built with defaults and keywords: ``Twist(linear=Vector3(x=2.0))``.

A received message holds one copy of its chunk; its numeric arrays are numpy views into that
copy (no second copy, writable, valid after the host is gone). Publishing copies the values into
shared memory; any sequence numpy converts to the field's dtype will do for an array.
"""
import sys
import types as _types

import numpy as _np

from . import _catsim

# catsim::msg::Kind, in order
_KINDS = ["bool", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32", "float64",
          "string", "string", "time", "duration", "struct"]
_DTYPES = {k: _np.dtype(k if k != "bool" else "bool") for k in _KINDS[:11]}


class Time:
    """ROS ``time``: secs and nsecs (sim time)."""

    __slots__ = ("secs", "nsecs")

    def __init__(self, secs=0, nsecs=0):
        self.secs = secs
        self.nsecs = nsecs

    def to_sec(self):
        return self.secs + self.nsecs * 1e-9

    def to_nsec(self):
        return self.secs * 1000000000 + self.nsecs

    def __eq__(self, other):
        return type(other) is type(self) and (self.secs, self.nsecs) == (other.secs, other.nsecs)

    def __repr__(self):
        return f"{type(self).__name__}(secs={self.secs}, nsecs={self.nsecs})"


class Duration(Time):
    """ROS ``duration``: signed secs and nsecs."""

    __slots__ = ()


def _default(kind, fixed, var, nested):
    if kind == "struct":
        if fixed:
            return lambda: [_classes[nested]() for _ in range(fixed)]
        return list if var else (lambda: _classes[nested]())
    if kind in _DTYPES:
        if fixed or var:
            return lambda: _np.zeros(fixed, _DTYPES[kind])
        return {"bool": False, "float32": 0.0, "float64": 0.0}.get(kind, 0)
    if kind == "string":
        if fixed:
            return lambda: [""] * fixed
        return list if var else ""
    cls = Time if kind == "time" else Duration
    if fixed:
        return lambda: [cls() for _ in range(fixed)]
    return list if var else cls


def _equal(a, b):
    if isinstance(a, _np.ndarray) or isinstance(b, _np.ndarray):
        return _np.array_equal(_np.asarray(a), _np.asarray(b))
    return a == b


class Message:
    """Base of every message class."""

    __slots__ = ()
    _type = ""
    _md5sum = ""
    _full_text = ""
    _fields = ()

    def __init__(self, *args, **kwargs):
        if len(args) > len(self._fields):
            raise TypeError(f"{self._type}: {len(self._fields)} fields, {len(args)} values given")
        for name, value in zip(self._fields, args):
            kwargs.setdefault(name, value)
        for name, make in self._defaults:
            if name in kwargs:
                setattr(self, name, kwargs.pop(name))
            else:
                setattr(self, name, make() if callable(make) else make)
        if kwargs:
            raise TypeError(f"{self._type} has no field {sorted(kwargs)[0]!r} (fields: {', '.join(self._fields)})")

    def __eq__(self, other):
        return type(other) is type(self) and all(_equal(getattr(self, f), getattr(other, f)) for f in self._fields)

    def __repr__(self):
        inner = ", ".join(f"{f}={getattr(self, f)!r}" for f in self._fields)
        return f"{self._type.split('/')[1]}({inner})"

    def copy(self):
        """a deep copy (arrays copied too)"""
        return _catsim._decode(self._type, _catsim._encode(self))


_classes = {}


def _build():
    table = _catsim._types()
    for name, md5, text, fields in table:
        package, short = name.split("/")
        defaults = []
        for fname, kind, fixed, var, _cap, nested in fields:
            defaults.append((fname, _default(_KINDS[kind], fixed, var, nested)))
        cls = type(short, (Message,), {
            "__slots__": tuple(f[0] for f in fields),
            "__module__": f"catsim.msg.{package}",
            "__doc__": f"{name}\n\n{text.split('=' * 80)[0].strip()}",
            "_type": name,
            "_md5sum": md5,
            "_full_text": text,
            "_fields": tuple(f[0] for f in fields),
            "_defaults": tuple(defaults),
        })
        _classes[name] = cls
        mod = sys.modules.get(f"catsim.msg.{package}")
        if mod is None:
            mod = _types.ModuleType(f"catsim.msg.{package}", f"catsim's {package} messages")
            sys.modules[mod.__name__] = mod
            globals()[package] = mod
        setattr(mod, short, cls)
        _catsim._register_class(name, cls)
    _catsim._register_time_classes(Time, Duration)


_build()


def types():
    """every message type's ROS name"""
    return sorted(_classes)


def by_name(type_name):
    """the class of a ROS type name (``"geometry_msgs/Twist"``)"""
    try:
        return _classes[type_name]
    except KeyError:
        raise ValueError(f"unknown message type {type_name} (catsim.msg.types() lists them)") from None
