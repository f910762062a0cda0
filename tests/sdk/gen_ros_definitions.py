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
out.append("}  // namespace catsim::msg::ros_text")
print("\n".join(out))
