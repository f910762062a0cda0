import importlib
types = ["std_msgs/Header","std_msgs/Float64","std_msgs/Float32","std_msgs/Bool","std_msgs/Int32","std_msgs/UInt32","std_msgs/String","geometry_msgs/Vector3","geometry_msgs/Point","geometry_msgs/Point32","geometry_msgs/Quaternion","geometry_msgs/Pose","geometry_msgs/PoseStamped","geometry_msgs/Twist","geometry_msgs/Wrench","geometry_msgs/PoseWithCovariance","geometry_msgs/TwistWithCovariance","nav_msgs/Odometry","nav_msgs/Path","sensor_msgs/LaserScan","sensor_msgs/PointField","sensor_msgs/PointCloud2","sensor_msgs/ChannelFloat32","sensor_msgs/PointCloud","sensor_msgs/Image","sensor_msgs/RegionOfInterest","sensor_msgs/CameraInfo","rosgraph_msgs/Clock"]
out = ["// generated from the ROS 1 message packages Debian ships (python3-*-msgs):",
"// each type's MD5 and full definition text, exactly as ROS 1 tools expect them.",
"// regenerate with tests/sdk/gen_ros_definitions.py; tests/sdk/check_ros_msgs.py checks them.",
"#pragma once", "", "namespace catsim::msg::ros_text {", ""]
for t in types:
    p,n = t.split("/")
    m = getattr(importlib.import_module(p+".msg"), n)
    ident = p + "_" + n
    assert ")catsim\"" not in m._full_text
    out.append(f'inline constexpr const char* k{ident}Md5 = "{m._md5sum}";')
    out.append(f'inline constexpr const char* k{ident}Def = R"catsim({m._full_text})catsim";')
    out.append("")
# types Debian does not package: built from their definition text and the
# packaged dependencies, the MD5 computed by genmsg exactly as rosbag would
import genpy.dynamic
def own(t):
    return t._full_text.split('\n' + '=' * 80)[0]
extra = {
    "gazebo_msgs/ModelStates": (
        "# every body's pose and velocity in the world frame (as Gazebo's /gazebo/model_states)\n"
        "string[] name\ngeometry_msgs/Pose[] pose\ngeometry_msgs/Twist[] twist\n",
        ["geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion", "geometry_msgs/Twist",
         "geometry_msgs/Vector3"]),
}
for t, (text, deps) in extra.items():
    full = text
    for d in deps:
        dp, dn = d.split("/")
        full += "\n" + "=" * 80 + "\nMSG: " + d + "\n" + own(getattr(importlib.import_module(dp + ".msg"), dn))
    md5 = genpy.dynamic.generate_dynamic(t, full)[t]._md5sum
    p, n = t.split("/")
    out.append(f'inline constexpr const char* k{p}_{n}Md5 = "{md5}";')
    out.append(f'inline constexpr const char* k{p}_{n}Def = R"catsim({full})catsim";')
    out.append("")
out.append("}  // namespace catsim::msg::ros_text")
print("\n".join(out))
