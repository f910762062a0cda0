// The other vendor: a Fast-DDS program with fastddsgen's types for ROS 2's nav_msgs/msg/Odometry
// and geometry_msgs/msg/Twist (odometry.idl), discovery by unicast on loopback, reliable. It
// reads N odometries on rt/ego/odom and prints them, writes N, commands N Twists of
// linear.x 3 m/s on rt/ego/cmd_vel at 20 Hz (a ROS 2 node driving catsim's ego), or listens
// as ROS 2 nodes do (the sensor-data and clock QoS: best effort) until it has N laser scans,
// N /tf messages and N /clock messages, printing the last of each.
//   fastdds_node read|write|drive|listen N
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <chrono>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <thread>
#include "odometryPubSubTypes.h"
using namespace eprosima::fastdds::dds;
int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fastdds_node read|write|drive|listen N\n");
    return 2;
  }
  std::string mode = argv[1];
  int n = std::atoi(argv[2]);
  DomainParticipantQos pq;
  pq.name("fnode");
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  pq.wire_protocol().builtin.initialPeersList.push_back(peer);
  pq.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  pq.transport().user_transports.push_back(udp);
  auto* p = DomainParticipantFactory::get_instance()->create_participant(0, pq);
  if (mode == "drive") {
    TypeSupport tt(new geometry_msgs::msg::dds_::Twist_PubSubType());
    tt.register_type(p);
    Topic* cmd = p->create_topic("rt/ego/cmd_vel", tt.get_type_name(), TOPIC_QOS_DEFAULT);
    DataWriterQos wq = DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
    DataWriter* w = p->create_publisher(PUBLISHER_QOS_DEFAULT)->create_datawriter(cmd, wq);
    for (int i = 0; i < n; ++i) {
      geometry_msgs::msg::dds_::Twist_ t;
      t.linear().x(3.0);
      w->write(&t);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return 0;
  }
  if (mode == "listen") {
    TypeSupport ls(new sensor_msgs::msg::dds_::LaserScan_PubSubType()),
        tf(new tf2_msgs::msg::dds_::TFMessage_PubSubType()), ck(new rosgraph_msgs::msg::dds_::Clock_PubSubType());
    ls.register_type(p);
    tf.register_type(p);
    ck.register_type(p);
    Subscriber* s = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
    DataReaderQos best = DATAREADER_QOS_DEFAULT, reliable = DATAREADER_QOS_DEFAULT;
    best.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
    reliable.reliability().kind = RELIABLE_RELIABILITY_QOS;
    DataReader* rs =
        s->create_datareader(p->create_topic("rt/ego/front_laser_points", ls.get_type_name(), TOPIC_QOS_DEFAULT), best);
    DataReader* rt = s->create_datareader(p->create_topic("rt/tf", tf.get_type_name(), TOPIC_QOS_DEFAULT), reliable);
    DataReader* rc = s->create_datareader(p->create_topic("rt/clock", ck.get_type_name(), TOPIC_QOS_DEFAULT), best);
    int scans = 0, tfs = 0, clocks = 0;
    sensor_msgs::msg::dds_::LaserScan_ scan;
    tf2_msgs::msg::dds_::TFMessage_ tfm;
    rosgraph_msgs::msg::dds_::Clock_ clock;
    for (int k = 0; k < 1500 && (scans < n || tfs < n || clocks < n); ++k) {
      SampleInfo info;
      while (rs->take_next_sample(&scan, &info) == ReturnCode_t::RETCODE_OK) scans += info.valid_data;
      while (rt->take_next_sample(&tfm, &info) == ReturnCode_t::RETCODE_OK) tfs += info.valid_data;
      while (rc->take_next_sample(&clock, &info) == ReturnCode_t::RETCODE_OK) clocks += info.valid_data;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::printf("scans %d: %zu ranges, frame %s, range_max %g\n", scans, scan.ranges().size(),
                scan.header().frame_id().c_str(), scan.range_max());
    if (!tfm.transforms().empty())
      std::printf("tf %d: %s -> %s\n", tfs, tfm.transforms()[0].header().frame_id().c_str(),
                  tfm.transforms()[0].child_frame_id().c_str());
    std::printf("clock %d: %d s %u ns\n", clocks, clock.clock().sec(), clock.clock().nanosec());
    return scans >= n && tfs >= n && clocks >= n ? 0 : 1;
  }
  TypeSupport ts(new nav_msgs::msg::dds_::Odometry_PubSubType());
  ts.register_type(p);
  Topic* topic = p->create_topic("rt/ego/odom", ts.get_type_name(), TOPIC_QOS_DEFAULT);
  if (mode == "read") {
    Subscriber* s = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
    DataReaderQos rq = DATAREADER_QOS_DEFAULT;
    rq.reliability().kind = RELIABLE_RELIABILITY_QOS;
    DataReader* r = s->create_datareader(topic, rq);
    int got = 0;
    for (int k = 0; k < 1500 && got < n; ++k) {  // up to 30 s
      nav_msgs::msg::dds_::Odometry_ o;
      SampleInfo info;
      while (r->take_next_sample(&o, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        std::printf("x=%g sec=%d nsec=%u frame=%s child=%s cov35=%g\n", o.pose().pose().position().x(),
                    o.header().stamp().sec(), o.header().stamp().nanosec(), o.header().frame_id().c_str(),
                    o.child_frame_id().c_str(), o.pose().covariance()[35]);
        ++got;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::printf("got %d\n", got);
    return got == n ? 0 : 1;
  }
  Publisher* pub = p->create_publisher(PUBLISHER_QOS_DEFAULT);
  DataWriterQos wq = DATAWRITER_QOS_DEFAULT;
  wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  DataWriter* w = pub->create_datawriter(topic, wq);
  PublicationMatchedStatus st;
  for (int i = 0; i < 200; ++i) {
    w->get_publication_matched_status(st);
    if (st.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("matched %d\n", st.current_count);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // as catsim's writer: the reader's side too
  for (int i = 0; i < n; ++i) {
    nav_msgs::msg::dds_::Odometry_ o;
    o.header().stamp().sec(i);
    o.header().stamp().nanosec(700);
    o.header().frame_id("ego/odom");
    o.child_frame_id("ego/base_link");
    o.pose().pose().position().x(i * 2.5);
    o.pose().covariance()[35] = 0.5;
    w->write(&o);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return 0;
}
