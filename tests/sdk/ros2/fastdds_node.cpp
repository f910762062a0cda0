// The other vendor: a Fast-DDS program with fastddsgen's types for ROS 2's nav_msgs/msg/Odometry
// and geometry_msgs/msg/Twist (odometry.idl), discovery by unicast on loopback, reliable. It
// reads N odometries on rt/ego/odom and prints them, writes N, commands N Twists of
// linear.x 3 m/s on rt/ego/cmd_vel at 20 Hz (a ROS 2 node driving catsim's ego), or listens
// as ROS 2 nodes do (the sensor-data and clock QoS: best effort) until it has N laser scans,
// N /tf messages and N /clock messages, printing the last of each.
// control R: the CAT Vehicle tutorial's law (r = R) as a ROS 2 node runs it with
// use_sim_time:=true: /ego/vel, /ego/rel_vel, /ego/lead_dist in (reliable), /clock (best
// effort) drives a 20 Hz timer on sim time, /ego/cmd_vel out; it runs until /clock stops for 3 s
// of wall time after it started (or for ever with R's sign negative: killed by the test).
// graph N: reads ros_discovery_info until a participant announces a node, prints the node and
// whether every gid it lists is the GUID of an endpoint Fast-DDS matched (N: seconds to wait).
// wrong N: publishes std_msgs/String on rt/ego/cmd_vel for N seconds (another type).
// every N: subscribes to every topic of the bridge test's scenario with ROS 2's QoS for it and
// prints, for each, how many messages it decoded and what the last one says (N: seconds).
//   fastdds_node read|write|drive|listen|control|graph|wrong|every N
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <thread>
#include <typeinfo>
#include <vector>
#include "odometryPubSubTypes.h"
using namespace eprosima::fastdds::dds;

namespace {
// no data sharing: Fast-DDS would put segments in /dev/shm, left behind when a test kills the node
DataReaderQos readerQos() {
  DataReaderQos q = DATAREADER_QOS_DEFAULT;
  q.data_sharing().off();
  return q;
}
DataWriterQos writerQos() {
  DataWriterQos q = DATAWRITER_QOS_DEFAULT;
  q.data_sharing().off();
  return q;
}
// the endpoints this participant matched, as GUIDs (for ros_discovery_info's gids)
std::set<std::array<uint8_t, 16>> matched;
std::array<uint8_t, 16> guidOf(const eprosima::fastrtps::rtps::GUID_t& g) {
  std::array<uint8_t, 16> a{};
  std::memcpy(a.data(), g.guidPrefix.value, 12);
  std::memcpy(a.data() + 12, g.entityId.value, 4);
  return a;
}
struct MatchReader : DataReaderListener {
  void on_subscription_matched(DataReader*, const SubscriptionMatchedStatus& s) override {
    if (s.current_count_change > 0)
      matched.insert(guidOf(eprosima::fastrtps::rtps::iHandle2GUID(s.last_publication_handle)));
  }
};
struct MatchWriter : DataWriterListener {
  void on_publication_matched(DataWriter*, const PublicationMatchedStatus& s) override {
    if (s.current_count_change > 0)
      matched.insert(guidOf(eprosima::fastrtps::rtps::iHandle2GUID(s.last_subscription_handle)));
  }
};
// one reader of `every`: its topic's messages, decoded by Fast-DDS, counted and described
struct Watch {
  std::string topic;
  DataReader* reader{nullptr};
  int count{0};
  std::function<bool(DataReader*, SampleInfo&)> take;
  std::string last;
};
template <class PubSub, class T>
void watch(std::vector<Watch>& out, DomainParticipant* p, Subscriber* s, const std::string& topic, int qos,
           std::function<std::string(const T&)> describe) {
  static std::map<std::string, TypeSupport> types;
  TypeSupport& ts = types[typeid(T).name()];
  if (!ts) {
    ts = TypeSupport(new PubSub());
    ts.register_type(p);
  }
  DataReaderQos q = readerQos();  // 0: rclcpp's default; 1: sensor data; 2: latched
  q.reliability().kind = qos == 1 ? BEST_EFFORT_RELIABILITY_QOS : RELIABLE_RELIABILITY_QOS;
  if (qos == 2) q.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = qos == 1 ? 5 : 10;
  Watch w;
  w.topic = topic;
  w.reader = s->create_datareader(p->create_topic("rt" + topic, ts.get_type_name(), TOPIC_QOS_DEFAULT), q);
  auto sample = std::make_shared<T>();
  auto* self = &out;
  size_t index = out.size();
  w.take = [sample, describe, self, index](DataReader* r, SampleInfo& si) {
    if (r->take_next_sample(sample.get(), &si) != ReturnCode_t::RETCODE_OK) return false;
    if (si.valid_data) {
      ++(*self)[index].count;
      (*self)[index].last = describe(*sample);
    }
    return true;
  };
  out.push_back(std::move(w));
}
std::string fmt(const char* f, ...) {
  char b[512];
  va_list a;
  va_start(a, f);
  std::vsnprintf(b, sizeof b, f, a);
  va_end(a);
  return b;
}
}  // namespace
int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fastdds_node read|write|drive|listen|control|graph|wrong|every N\n");
    return 2;
  }
  std::string mode = argv[1];
  int n = std::abs(std::atoi(argv[2]));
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
  if (mode == "control" || mode == "graph") {
    TypeSupport tw(new geometry_msgs::msg::dds_::Twist_PubSubType()), fl(new std_msgs::msg::dds_::Float64_PubSubType()),
        ck(new rosgraph_msgs::msg::dds_::Clock_PubSubType()),
        pe(new rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_PubSubType());
    tw.register_type(p);
    fl.register_type(p);
    ck.register_type(p);
    pe.register_type(p);
    Subscriber* s = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
    DataReaderQos rel = readerQos(), best = readerQos();
    rel.reliability().kind = RELIABLE_RELIABILITY_QOS;
    rel.history().kind = KEEP_LAST_HISTORY_QOS;
    rel.history().depth = 10;
    best.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
    best.history().depth = 1;
    static MatchReader mr;
    static MatchWriter mw;
    auto reader = [&](const char* topic, TypeSupport& t, const DataReaderQos& q) {
      return s->create_datareader(p->create_topic(topic, t.get_type_name(), TOPIC_QOS_DEFAULT), q, &mr);
    };
    DataReader* vel = reader("rt/ego/vel", tw, rel);
    DataReader* rv = reader("rt/ego/rel_vel", tw, rel);
    DataReader* dist = reader("rt/ego/lead_dist", fl, rel);
    DataReader* clock = reader("rt/clock", ck, best);
    DataWriterQos wq = writerQos();
    wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
    wq.history().kind = KEEP_LAST_HISTORY_QOS;
    wq.history().depth = 10;
    DataWriter* cmd =
        p->create_publisher(PUBLISHER_QOS_DEFAULT)
            ->create_datawriter(p->create_topic("rt/ego/cmd_vel", tw.get_type_name(), TOPIC_QOS_DEFAULT), wq, &mw);
    if (mode == "graph") {
      DataReaderQos dq = readerQos();  // as rmw_dds_common reads it
      dq.reliability().kind = RELIABLE_RELIABILITY_QOS;
      dq.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
      dq.history().kind = KEEP_LAST_HISTORY_QOS;
      dq.history().depth = 1;
      DataReader* info = reader("ros_discovery_info", pe, dq);
      for (int k = 0; k < n * 50; ++k) {
        rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_ m;
        SampleInfo si;
        while (info->take_next_sample(&m, &si) == ReturnCode_t::RETCODE_OK) {
          if (!si.valid_data || m.node_entities_info_seq().empty()) continue;
          std::this_thread::sleep_for(std::chrono::milliseconds(500));  // every match reported
          for (auto& node : m.node_entities_info_seq()) {
            int known = 0, total = 0;
            for (auto* seq : {&node.reader_gid_seq(), &node.writer_gid_seq()})
              for (auto& g : *seq) {
                ++total;
                known += matched.count(g.data());
              }
            std::printf("node %s%s: %zu readers, %zu writers, %d of %d gids matched here\n",
                        node.node_namespace().c_str(), node.node_name().c_str(), node.reader_gid_seq().size(),
                        node.writer_gid_seq().size(), known, total);
          }
          return 0;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      std::printf("no ros_discovery_info\n");
      return 1;
    }
    // the tutorial's law, as the ROS 1 stand-in (tests/plugins/ros1_bridge/velocity_node.cpp)
    double r = std::fabs(std::atof(argv[2])), gain = 0.5, h0 = 30.0, v = 0, rel_v = 0, h = 0;
    bool have_h = false, forever = std::atof(argv[2]) < 0;
    int64_t period = 50000000, next = period, now = -1;
    auto last = std::chrono::steady_clock::now();
    int sent = 0;
    for (;;) {
      SampleInfo si;
      // the clock first, then the inputs: the bridge sends a period's inputs (acknowledged)
      // before its /clock, so whatever time was read, its period's inputs are there now
      rosgraph_msgs::msg::dds_::Clock_ c;
      while (clock->take_next_sample(&c, &si) == ReturnCode_t::RETCODE_OK)
        if (si.valid_data)
          now = int64_t{c.clock().sec()} * 1000000000 + c.clock().nanosec(), last = std::chrono::steady_clock::now();
      geometry_msgs::msg::dds_::Twist_ t;
      while (vel->take_next_sample(&t, &si) == ReturnCode_t::RETCODE_OK)
        if (si.valid_data) v = t.linear().x();
      while (rv->take_next_sample(&t, &si) == ReturnCode_t::RETCODE_OK)
        if (si.valid_data) rel_v = t.linear().z();
      std_msgs::msg::dds_::Float64_ f;
      while (dist->take_next_sample(&f, &si) == ReturnCode_t::RETCODE_OK)
        if (si.valid_data) h = f.data(), have_h = true;
      if (now >= next) {  // the timer: once when sim time passes a period (a jump fires it once)
        next = (now / period + 1) * period;
        geometry_msgs::msg::dds_::Twist_ out;
        if (have_h) {
          double v_lead = v + rel_v;
          double x = h > h0 ? r + gain * v_lead : h < h0 ? r - gain * v_lead : r;
          out.linear().x(std::min(std::max(x, -40.0), 40.0));
        }
        cmd->write(&out);
        ++sent;
      }
      if (!forever && sent > 0 && std::chrono::steady_clock::now() - last > std::chrono::seconds(3)) break;
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    std::printf("commands %d\n", sent);
    return 0;
  }
  if (mode == "every") {
    using namespace geometry_msgs::msg::dds_;
    Subscriber* s = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
    std::vector<Watch> ws;
    ws.reserve(32);
    auto twist = [](const Twist_& t) { return fmt("linear.x %.3f angular.z %.3f", t.linear().x(), t.angular().z()); };
    auto odom = [](const nav_msgs::msg::dds_::Odometry_& o) {
      return fmt("frame %s child %s x %.3f covariance[0] %g [35] %g", o.header().frame_id().c_str(),
                 o.child_frame_id().c_str(), o.pose().pose().position().x(), o.pose().covariance()[0],
                 o.pose().covariance()[35]);
    };
    auto path = [](const nav_msgs::msg::dds_::Path_& m) {
      return fmt("frame %s, %zu poses", m.header().frame_id().c_str(), m.poses().size());
    };
    auto wrench = [](const Wrench_& m) { return fmt("torque.z %.4f", m.torque().z()); };
    auto text = [](const std_msgs::msg::dds_::String_& m) { return "'" + m.data() + "'"; };
    auto number = [](const std_msgs::msg::dds_::Float64_& m) { return fmt("%.3f", m.data()); };
    auto tf = [](const tf2_msgs::msg::dds_::TFMessage_& m) {
      std::string o;
      for (auto& t : m.transforms()) o += t.header().frame_id() + "->" + t.child_frame_id() + " ";
      return o;
    };
    for (const char* car : {"/ego", "/leader"}) {
      std::string c = car;
      watch<Twist_PubSubType, Twist_>(ws, p, s, c + "/vel", 0, twist);
      watch<Twist_PubSubType, Twist_>(ws, p, s, c + "/cmd_vel", 0, twist);
      watch<nav_msgs::msg::dds_::Odometry_PubSubType, nav_msgs::msg::dds_::Odometry_>(ws, p, s, c + "/odom", 0, odom);
      watch<nav_msgs::msg::dds_::Path_PubSubType, nav_msgs::msg::dds_::Path_>(ws, p, s, c + "/path", 0, path);
      watch<Wrench_PubSubType, Wrench_>(ws, p, s, c + "/steering", 0, wrench);
      watch<std_msgs::msg::dds_::String_PubSubType, std_msgs::msg::dds_::String_>(ws, p, s, c + "/collisions", 0, text);
    }
    watch<sensor_msgs::msg::dds_::LaserScan_PubSubType, sensor_msgs::msg::dds_::LaserScan_>(
        ws, p, s, "/ego/front_laser_points", 1, [](const sensor_msgs::msg::dds_::LaserScan_& m) {
          return fmt("frame %s, %zu ranges, range_max %g", m.header().frame_id().c_str(), m.ranges().size(),
                     m.range_max());
        });
    watch<std_msgs::msg::dds_::Float64_PubSubType, std_msgs::msg::dds_::Float64_>(ws, p, s, "/ego/lead_dist", 0,
                                                                                  number);
    watch<std_msgs::msg::dds_::Float64_PubSubType, std_msgs::msg::dds_::Float64_>(ws, p, s, "/ego/lead_angle", 0,
                                                                                  number);
    watch<Twist_PubSubType, Twist_>(ws, p, s, "/ego/rel_vel", 0, twist);
    watch<tf2_msgs::msg::dds_::TFMessage_PubSubType, tf2_msgs::msg::dds_::TFMessage_>(ws, p, s, "/tf", 0, tf);
    watch<tf2_msgs::msg::dds_::TFMessage_PubSubType, tf2_msgs::msg::dds_::TFMessage_>(ws, p, s, "/tf_static", 2, tf);
    watch<rosgraph_msgs::msg::dds_::Clock_PubSubType, rosgraph_msgs::msg::dds_::Clock_>(
        ws, p, s, "/clock", 1, [](const rosgraph_msgs::msg::dds_::Clock_& m) {
          return fmt("%d s %u ns", m.clock().sec(), m.clock().nanosec());
        });
    watch<gazebo_msgs::msg::dds_::ModelStates_PubSubType, gazebo_msgs::msg::dds_::ModelStates_>(
        ws, p, s, "/world/state", 0, [](const gazebo_msgs::msg::dds_::ModelStates_& m) {
          std::string o;
          for (size_t i = 0; i < m.name().size() && i < m.pose().size(); ++i)
            o += fmt("%s at x %.2f ", m.name()[i].c_str(), m.pose()[i].position().x());
          return o;
        });
    watch<visualization_msgs::msg::dds_::MarkerArray_PubSubType, visualization_msgs::msg::dds_::MarkerArray_>(
        ws, p, s, "/world/markers", 2, [](const visualization_msgs::msg::dds_::MarkerArray_& m) {
          if (m.markers().empty()) return std::string("no markers");
          auto& k = m.markers()[0];
          return fmt("%zu markers, the first ns '%s' type %d frame %s scale.x %g, mesh_use_embedded_materials %d",
                     m.markers().size(), k.ns().c_str(), k.type(), k.header().frame_id().c_str(), k.scale().x(),
                     int(m.markers().back().mesh_use_embedded_materials()));
        });
    watch<catsim_msgs::msg::dds_::WorldDescription_PubSubType, catsim_msgs::msg::dds_::WorldDescription_>(
        ws, p, s, "/world/description", 2, [](const catsim_msgs::msg::dds_::WorldDescription_& m) {
          std::string o = fmt("world '%s', %zu models, vehicles", m.world().c_str(), m.models().size());
          for (auto& v : m.vehicles()) o += " " + v.robot();
          if (!m.models().empty())
            o += fmt(", wheelbase %.3f, %zu mounts", m.models()[0].wheelbase(), m.models()[0].mounts().size());
          return o;
        });
    auto end = std::chrono::steady_clock::now() + std::chrono::seconds(n);
    while (std::chrono::steady_clock::now() < end) {
      for (auto& w : ws) {
        SampleInfo si;
        while (w.take(w.reader, si)) {
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    int missing = 0;
    for (auto& w : ws) {
      std::printf("%s: %d messages; %s\n", w.topic.c_str(), w.count, w.last.c_str());
      missing += w.count == 0;
    }
    return missing ? 1 : 0;
  }
  if (mode == "wrong") {
    TypeSupport st(new std_msgs::msg::dds_::String_PubSubType());
    st.register_type(p);
    DataWriter* w =
        p->create_publisher(PUBLISHER_QOS_DEFAULT)
            ->create_datawriter(p->create_topic("rt/ego/cmd_vel", st.get_type_name(), TOPIC_QOS_DEFAULT), writerQos());
    for (int i = 0; i < n * 20; ++i) {
      std_msgs::msg::dds_::String_ m;
      m.data("not a Twist");
      w->write(&m);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return 0;
  }
  if (mode == "drive") {
    TypeSupport tt(new geometry_msgs::msg::dds_::Twist_PubSubType());
    tt.register_type(p);
    Topic* cmd = p->create_topic("rt/ego/cmd_vel", tt.get_type_name(), TOPIC_QOS_DEFAULT);
    DataWriterQos wq = writerQos();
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
    DataReaderQos best = readerQos(), reliable = readerQos();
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
    DataReaderQos rq = readerQos();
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
  DataWriterQos wq = writerQos();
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
