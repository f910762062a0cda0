"""catsim.msg: every SDK type as a class; numpy arrays; the chunk codec both ways."""
import numpy as np
import pytest

import catsim
from catsim import _catsim
from catsim.msg import geometry_msgs, nav_msgs, sensor_msgs, std_msgs, catsim_msgs, gazebo_msgs


def test_every_sdk_type_has_a_class_with_its_ros_name_md5_and_fields():
    names = catsim.msg.types()
    assert len(names) == len(_catsim._types())
    for name, md5, text, fields in _catsim._types():
        cls = catsim.msg.by_name(name)
        assert cls._type == name and cls._md5sum == md5 and cls._full_text == text
        assert cls._fields == tuple(f[0] for f in fields)
        pkg, short = name.split("/")
        assert getattr(getattr(catsim.msg, pkg), short) is cls
        m = cls()  # every type constructs with defaults
        assert _catsim._decode(name, _catsim._encode(m)) == m


def test_defaults_keywords_and_positional_fields():
    t = geometry_msgs.Twist(linear=geometry_msgs.Vector3(x=2.0))
    assert (t.linear.x, t.linear.y, t.angular.z) == (2.0, 0.0, 0.0)
    assert geometry_msgs.Vector3(1.0, 2.0, 3.0).z == 3.0
    with pytest.raises(TypeError, match="has no field 'lineer'"):
        geometry_msgs.Twist(lineer=1)
    odom = nav_msgs.Odometry()
    assert odom.pose.covariance.dtype == np.float64 and odom.pose.covariance.shape == (36,)
    assert odom.header.frame_id == "" and odom.header.stamp.to_sec() == 0.0


def test_a_laser_scan_round_trips_with_its_ranges_a_float32_array_viewing_the_message():
    s = sensor_msgs.LaserScan(angle_min=-1.57, ranges=np.linspace(1, 180, 180))
    s.header.frame_id = "front_laser_link"
    s.header.stamp = catsim.msg.Time(12, 500)
    chunk = _catsim._encode(s)
    back = _catsim._decode("sensor_msgs/LaserScan", chunk)
    assert back.ranges.dtype == np.float32 and back.ranges.shape == (180,)
    np.testing.assert_array_equal(back.ranges, np.linspace(1, 180, 180).astype(np.float32))
    assert back.header.frame_id == "front_laser_link" and back.header.stamp == catsim.msg.Time(12, 500)
    assert abs(back.angle_min - -1.57) < 1e-6 and back.intensities.shape == (0,)
    # a view into the message's own copy of its chunk: no second copy
    assert back.ranges.base is not None and back.ranges.flags.writeable
    assert isinstance(back.ranges.base, bytearray)


def test_nested_arrays_of_messages_and_strings():
    w = gazebo_msgs.ModelStates(name=["ego", "leader"], pose=[geometry_msgs.Pose(), geometry_msgs.Pose()],
                                twist=[geometry_msgs.Twist(), geometry_msgs.Twist()])
    w.pose[1].position.x = 30.0
    w.twist[0].linear.x = 2.5
    back = _catsim._decode("gazebo_msgs/ModelStates", _catsim._encode(w))
    assert back.name == ["ego", "leader"] and back.pose[1].position.x == 30.0 and back.twist[0].linear.x == 2.5
    d = catsim_msgs.WorldDescription()
    d.objects = [catsim_msgs.WorldObject(name="house", color=[0.5, 0.5, 0.5], triangles=[0, 1, 2],
                                         vertices=[geometry_msgs.Point(x=1.0)] * 3)]
    back = _catsim._decode("catsim_msgs/WorldDescription", _catsim._encode(d))
    assert back.objects[0].name == "house" and list(back.objects[0].triangles) == [0, 1, 2]
    assert back.objects[0].vertices[2].x == 1.0 and back.objects[0].color.dtype == np.float32


def test_values_that_do_not_fit_name_the_field():
    with pytest.raises(TypeError, match=r"geometry_msgs/Twist.linear.x: expected a number, got str"):
        _catsim._encode(geometry_msgs.Twist(linear=geometry_msgs.Vector3(x="fast")))
    with pytest.raises(ValueError, match=r"std_msgs/UInt32.data: -1 does not fit"):
        _catsim._encode(std_msgs.UInt32(data=-1))
    with pytest.raises(ValueError, match=r"covariance: expected 36 values, got 3"):
        _catsim._encode(nav_msgs.Odometry(pose=geometry_msgs.PoseWithCovariance(covariance=[1, 2, 3])))
    with pytest.raises(TypeError, match=r"header: expected a std_msgs/Header, got Twist"):
        _catsim._encode(sensor_msgs.LaserScan(header=geometry_msgs.Twist()))
    with pytest.raises(ValueError, match="exceed the field's"):
        m = std_msgs.Header(frame_id="x" * 1000)
        _catsim._encode(m)


def test_arrays_take_numbers_of_the_fields_kind_only():
    from catsim.msg import sensor_msgs as sm
    img = sm.Image(height=1, width=3, encoding="rgb8", step=9, data=np.arange(9, dtype=np.int64))
    back = _catsim._decode("sensor_msgs/Image", _catsim._encode(img))
    assert back.data.dtype == np.uint8 and list(back.data) == list(range(9))
    with pytest.raises(ValueError, match=r"Image.data: values from -1 to 300 do not fit uint8"):
        _catsim._encode(sm.Image(data=[-1, 300]))
    with pytest.raises(TypeError, match=r"Image.data: expected an array of integers, got dtype float64"):
        _catsim._encode(sm.Image(data=[0.5]))
    with pytest.raises(TypeError, match=r"LaserScan.ranges: expected an array of numbers, got dtype <U1"):
        _catsim._encode(sm.LaserScan(ranges=["a"]))
    with pytest.raises(ValueError, match=r"ranges: expected a 1-D array, got 2-D"):
        _catsim._encode(sm.LaserScan(ranges=np.zeros((2, 2))))
