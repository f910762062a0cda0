// A stand-in for a node generated from a Simulink model: the CAT Vehicle tutorial's law on
// the /ego/* topics, on ROS time (sim time when /use_sim_time is set), in plain roscpp.
//   velocity_node [r 2.5]
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>

#include <cstdlib>

int main(int argc, char** argv) {
  ros::init(argc, argv, "velocity_node");
  ros::NodeHandle nh;
  double r = argc > 1 ? std::atof(argv[1]) : 2.5, gain = 0.5, h0 = 30.0;
  double v = 0, rel = 0, h = 0;
  bool have_h = false;
  auto vel = nh.subscribe<geometry_msgs::Twist>("/ego/vel", 8,
                                                [&](const geometry_msgs::Twist::ConstPtr& m) { v = m->linear.x; });
  auto rv = nh.subscribe<geometry_msgs::Twist>("/ego/rel_vel", 8,
                                               [&](const geometry_msgs::Twist::ConstPtr& m) { rel = m->linear.z; });
  auto dist = nh.subscribe<std_msgs::Float64>("/ego/lead_dist", 8, [&](const std_msgs::Float64::ConstPtr& m) {
    h = m->data;
    have_h = true;
  });
  auto cmd = nh.advertise<geometry_msgs::Twist>("/ego/cmd_vel", 8);
  auto timer = nh.createTimer(ros::Duration(0.05), [&](const ros::TimerEvent&) {
    geometry_msgs::Twist out;
    if (have_h) {
      double v_lead = v + rel;
      out.linear.x = h > h0 ? r + gain * v_lead : h < h0 ? r - gain * v_lead : r;
    }
    cmd.publish(out);
  });
  ros::spin();
  return 0;
}
