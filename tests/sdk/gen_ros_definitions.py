import importlib
types = ["std_msgs/Header","std_msgs/Float64","std_msgs/Float32","std_msgs/Bool","std_msgs/Int32","std_msgs/UInt32","std_msgs/String","geometry_msgs/Vector3","geometry_msgs/Point","geometry_msgs/Point32","geometry_msgs/Quaternion","geometry_msgs/Pose","geometry_msgs/PoseStamped","geometry_msgs/Twist","geometry_msgs/Wrench","geometry_msgs/PoseWithCovariance","geometry_msgs/TwistWithCovariance","nav_msgs/Odometry","nav_msgs/Path","sensor_msgs/LaserScan","sensor_msgs/PointField","sensor_msgs/PointCloud2","sensor_msgs/ChannelFloat32","sensor_msgs/PointCloud","sensor_msgs/Image","sensor_msgs/RegionOfInterest","sensor_msgs/CameraInfo","rosgraph_msgs/Clock","geometry_msgs/Transform","geometry_msgs/TransformStamped","tf2_msgs/TFMessage","std_msgs/ColorRGBA","visualization_msgs/Marker","visualization_msgs/MarkerArray"]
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
# catsim's own types (catsim_msgs) and types Debian does not package: their own text
# and the types they use, the full text and MD5 computed by genmsg as rosbag would
extra = {
    "gazebo_msgs/ModelStates": (
        "# every body's pose and velocity in the world frame (as Gazebo's /gazebo/model_states)\n"
        "string[] name\ngeometry_msgs/Pose[] pose\ngeometry_msgs/Twist[] twist\n",
        ["geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion", "geometry_msgs/Twist",
         "geometry_msgs/Vector3"]),
    "catsim_msgs/Control": (
        "# A request to catsim-host on /catsim/control: pause, resume, step (run steps ticks, then\n"
        "# pause), or rtf (pace at this real-time factor from now on; 0: as fast as possible).\n"
        "uint8 PAUSE=1\nuint8 RESUME=2\nuint8 STEP=3\nuint8 RTF=4\nuint8 command\nuint32 steps\nfloat64 rtf\n",
        []),
    "catsim_msgs/Road": (
        "# A road of the world. RING: a circle centred on the origin, driven counter-clockwise.\n"
        "uint8 RING=1\n"
        "string name\n"
        "uint8 kind\n"
        "float64 length   # along its centre line (m): a ring's circumference\n"
        "float64 radius   # RING: its centre line's radius (m)\n"
        "float64 width    # m\n"
        "uint32 lanes\n",
        []),
    "catsim_msgs/WorldObject": (
        "# A static object of the world, as the world file states it.\n"
        "string name\n"
        "string shape                   # box, cylinder, patch (drawn on the ground), mesh\n"
        "geometry_msgs/Vector3 size     # box: x y z; cylinder: radius, 0, height; patch: x y 0 (m)\n"
        "geometry_msgs/Pose pose        # its centre (a mesh: its origin) in the world frame\n"
        "bool collides                  # false: drawn only\n"
        "float32[3] color               # RGB 0..1; color[0] < 0: the renderer's default for the shape\n"
        "geometry_msgs/Point[] vertices # mesh: in the object's frame (m)\n"
        "uint32[] triangles             # mesh: three vertex indices a triangle\n",
        ["geometry_msgs/Vector3", "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion"]),
    "catsim_msgs/Mount": (
        "# A frame fixed on base_link: a wheel's or a sensor's (frame id <robot>/<name>).\n"
        "string name\n"
        "geometry_msgs/Pose pose   # on base_link\n",
        ["geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion"]),
    "catsim_msgs/VehicleModel": (
        "# The shape of a kind of vehicle, in its base_link frame (x forward, z up, m).\n"
        "string name                      # catvehicle: the CAT Vehicle's Ford Escape\n"
        "geometry_msgs/Vector3 body_min   # the body's box\n"
        "geometry_msgs/Vector3 body_max\n"
        "float64 wheelbase\n"
        "float64 track\n"
        "float64 wheel_radius\n"
        "float64 wheel_width\n"
        "catsim_msgs/Mount[] mounts       # its wheels' and sensors' frames\n",
        ["geometry_msgs/Vector3", "catsim_msgs/Mount", "geometry_msgs/Pose", "geometry_msgs/Point",
         "geometry_msgs/Quaternion"]),
    "catsim_msgs/VehicleDescription": (
        "# One vehicle of the world.\n"
        "string robot    # its namespace, as in /world/state\n"
        "uint32 model    # its shape: an index into WorldDescription's models\n",
        []),
    "catsim_msgs/WorldDescription": (
        "# The world as physics built it, published once before the first tick and kept for late\n"
        "# joiners: the ground, the roads, the static objects and every vehicle's shape.\n"
        "std_msgs/Header header\n"
        "string world                                # its name (empty, ring, neighborhood)\n"
        "string file                                 # the world file it was read from\n"
        "float64 ground_size                         # the ground: a square of this side (m) on the origin\n"
        "float64 ground_friction\n"
        "catsim_msgs/Road[] roads\n"
        "catsim_msgs/WorldObject[] objects\n"
        "catsim_msgs/VehicleModel[] models\n"
        "catsim_msgs/VehicleDescription[] vehicles   # in /world/state's order\n",
        ["std_msgs/Header", "catsim_msgs/Road", "catsim_msgs/WorldObject", "geometry_msgs/Vector3",
         "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion", "catsim_msgs/VehicleModel",
         "catsim_msgs/Mount", "catsim_msgs/VehicleDescription"]),
}
for t, (text, deps) in extra.items():
    full = text
    for d in deps:
        dp, dn = d.split("/")
        dt = extra[d][0] if d in extra else own(getattr(importlib.import_module(dp + ".msg"), dn))
        full += "\n" + "=" * 80 + "\nMSG: " + d + "\n" + dt
    cls = genpy.dynamic.generate_dynamic(t, full)[t]
    # genmsg's own order of the dependencies: what rosbag writes and checks
    full, md5 = (cls._full_text if deps else text), cls._md5sum
    assert ")catsim\"" not in full
    p, n = t.split("/")
    out.append(f'inline constexpr const char* k{p}_{n}Md5 = "{md5}";')
    out.append(f'inline constexpr const char* k{p}_{n}Def = R"catsim({full})catsim";')
    out.append("")
out.append("}  // namespace catsim::msg::ros_text")
print("\n".join(out))
