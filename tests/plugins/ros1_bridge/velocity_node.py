#!/usr/bin/python3
"""The CAT Vehicle tutorial's law as a rospy node, in the two ways rospy users write a
controller: a rospy.Timer callback, or a loop over rospy.Rate.sleep(). On ROS time (sim
time when /use_sim_time is set).

    velocity_node.py timer|rate [r 2.5]
"""
import sys

import rospy
from geometry_msgs.msg import Twist
from std_msgs.msg import Float64


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else "timer"
    r = float(sys.argv[2]) if len(sys.argv) > 2 and not sys.argv[2].startswith("__") else 2.5
    gain, h0 = 0.5, 30.0
    state = {"v": 0.0, "rel": 0.0, "h": None}
    rospy.init_node("velocity_node_py")
    rospy.Subscriber("/ego/vel", Twist, lambda m: state.__setitem__("v", m.linear.x), queue_size=8)
    rospy.Subscriber("/ego/rel_vel", Twist, lambda m: state.__setitem__("rel", m.linear.z), queue_size=8)
    rospy.Subscriber("/ego/lead_dist", Float64, lambda m: state.__setitem__("h", m.data), queue_size=8)
    cmd = rospy.Publisher("/ego/cmd_vel", Twist, queue_size=8)

    def command():
        out = Twist()
        h = state["h"]
        if h is not None:
            v_lead = state["v"] + state["rel"]
            out.linear.x = r + gain * v_lead if h > h0 else r - gain * v_lead if h < h0 else r
        cmd.publish(out)

    if mode == "timer":
        rospy.Timer(rospy.Duration(0.05), lambda _: command())
        rospy.spin()
    else:
        rate = rospy.Rate(20)
        while not rospy.is_shutdown():
            command()
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                break


if __name__ == "__main__":
    main()
