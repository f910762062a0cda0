// catsim::ros2::toCdr against eProsima Fast-CDR (the CDR library of Fast-DDS, ROS 2's default
// middleware): the same values serialised by Fast-CDR, field by field in ROS 2's order, give the
// same bytes.
#include "../support/msg_pattern.hpp"

#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/nav_msgs.hpp>
#include <catsim/msg/sensor_msgs.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/ros2/types.hpp>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <catch2/catch.hpp>

#include <functional>
#include <vector>

using namespace catsim;
namespace fc = eprosima::fastcdr;

namespace {

/// what Fast-CDR writes, as DDS puts it on the wire (CDR_LE encapsulation, then the payload)
std::string fastCdr(const std::function<void(fc::Cdr&)>& body) {
  std::vector<char> buf(1 << 20);
  fc::FastBuffer fb(buf.data(), buf.size());
  fc::Cdr cdr(fb, fc::Cdr::LITTLE_ENDIANNESS, fc::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  body(cdr);
  return std::string(buf.data(), cdr.getSerializedDataLength());
}

void header(fc::Cdr& c, const msg::std_msgs::Header& h) {  // ROS 2: no seq
  c << static_cast<int32_t>(h.stamp.sec) << h.stamp.nsec << std::string(h.frame_id.view());
}

/// Fast-CDR driven by catsim::ros2's description: every type's encoding (alignment, strings,
/// sequences, nested types, times) by the other library
void generic(fc::Cdr& c, const ros2::Description& d, const ros2::TypeDescription& td, const char* base) {
  for (const ros2::Field& f : td.fields) {
    msg::FieldElems e = msg::elementsOf(*f.from, base);
    if (f.from->var_array) c << e.count;
    for (uint32_t i = 0; i < e.count; ++i) {
      const char* p = e.at(i);
      switch (f.from->kind) {
        case msg::Kind::kStruct:
          for (auto& r : d.referenced)
            if (r.name == f.nested) generic(c, d, r, p);
          break;
        case msg::Kind::kTime: {
          auto* t = reinterpret_cast<const msg::Time*>(p);
          c << static_cast<int32_t>(t->sec) << t->nsec;
          break;
        }
        case msg::Kind::kDuration: {
          auto* t = reinterpret_cast<const msg::Duration*>(p);
          c << t->sec << static_cast<uint32_t>(t->nsec);
          break;
        }
        case msg::Kind::kString:
          c << std::string(p, ::strnlen(p, f.from->string_capacity));
          break;
        case msg::Kind::kVarString:
          c << std::string(reinterpret_cast<const msg::VarString*>(p)->view());
          break;
        case msg::Kind::kBool:
          c << *reinterpret_cast<const bool*>(p);
          break;
        case msg::Kind::kInt8:
          c << *reinterpret_cast<const int8_t*>(p);
          break;
        case msg::Kind::kUInt8:
          c << *reinterpret_cast<const uint8_t*>(p);
          break;
        case msg::Kind::kInt16:
          c << *reinterpret_cast<const int16_t*>(p);
          break;
        case msg::Kind::kUInt16:
          c << *reinterpret_cast<const uint16_t*>(p);
          break;
        case msg::Kind::kInt32:
          c << *reinterpret_cast<const int32_t*>(p);
          break;
        case msg::Kind::kUInt32:
          c << *reinterpret_cast<const uint32_t*>(p);
          break;
        case msg::Kind::kInt64:
          c << *reinterpret_cast<const int64_t*>(p);
          break;
        case msg::Kind::kUInt64:
          c << *reinterpret_cast<const uint64_t*>(p);
          break;
        case msg::Kind::kFloat32:
          c << *reinterpret_cast<const float*>(p);
          break;
        case msg::Kind::kFloat64:
          c << *reinterpret_cast<const double*>(p);
          break;
      }
    }
  }
}

}  // namespace

TEST_CASE("ros2 cdr: Odometry and LaserScan are Fast-CDR's bytes in ROS 2's layout", "[sdk][ros2]") {
  msg::nav_msgs::Odometry o;
  o.header.seq = 77;  // ROS 2 has no seq: it must not appear
  o.header.stamp = {12, 345};
  o.header.frame_id.assign("ego/odom");
  o.child_frame_id.assign("ego/base_link");
  o.pose.pose.position.x = 1.5;
  o.pose.pose.orientation.w = 1;
  for (int i = 0; i < 36; ++i) o.pose.covariance[i] = i * 0.25, o.twist.covariance[i] = -i;
  o.twist.twist.linear.x = 4.25;
  std::string want = fastCdr([&](fc::Cdr& c) {
    header(c, o.header);
    c << std::string(o.child_frame_id.view());
    auto& p = o.pose.pose;
    c << p.position.x << p.position.y << p.position.z << p.orientation.x << p.orientation.y << p.orientation.z
      << p.orientation.w;
    for (double v : o.pose.covariance) c << v;
    auto& t = o.twist.twist;
    c << t.linear.x << t.linear.y << t.linear.z << t.angular.x << t.angular.y << t.angular.z;
    for (double v : o.twist.covariance) c << v;
  });
  CHECK(ros2::toCdr(msg::Traits<msg::nav_msgs::Odometry>::info(), &o) == want);

  size_t size = 0;
  auto buf = test::patternMessage(msg::Traits<msg::sensor_msgs::LaserScan>::info(), &size, {3, false});
  auto* s = reinterpret_cast<const msg::sensor_msgs::LaserScan*>(buf.data());
  std::string scan = fastCdr([&](fc::Cdr& c) {
    header(c, s->header);
    c << s->angle_min << s->angle_max << s->angle_increment << s->time_increment << s->scan_time << s->range_min
      << s->range_max;
    c << s->ranges.size();
    for (float v : s->ranges) c << v;
    c << s->intensities.size();
    for (float v : s->intensities) c << v;
  });
  CHECK(ros2::toCdr(msg::Traits<msg::sensor_msgs::LaserScan>::info(), buf.data()) == scan);
}

TEST_CASE("ros2 cdr: every catsim type, pattern-filled, is what Fast-CDR writes for it", "[sdk][ros2]") {
  for (const msg::TypeInfo* t : msg::allTypes())
    for (test::Pattern pt : {test::Pattern{2, false}, test::Pattern{0, false}, test::Pattern{1, true}}) {
      size_t size = 0;
      auto buf = test::patternMessage(*t, &size, pt);
      const auto& d = ros2::describe(*t);
      std::string want = fastCdr([&](fc::Cdr& c) { generic(c, d, d.type, reinterpret_cast<const char*>(buf.data())); });
      INFO(t->name << " with arrays " << pt.array_len << " long");
      CHECK(ros2::toCdr(*t, buf.data()) == want);
    }
}

TEST_CASE("ros2 cdr: ROS 2 bytes decode back into catsim's layout for every type, and bad bytes are one reason",
          "[sdk][ros2]") {
  for (const msg::TypeInfo* t : msg::allTypes())
    for (test::Pattern pt : {test::Pattern{2, false}, test::Pattern{0, false}, test::Pattern{1, true}}) {
      size_t size = 0;
      auto buf = test::patternMessage(*t, &size, pt);
      std::string wire = ros2::toCdr(*t, buf.data());
      INFO(t->name << " with arrays " << pt.array_len << " long");
      std::string err;
      auto need = ros2::cdrDecodedSize(*t, wire.data(), wire.size(), &err);
      INFO(err);
      REQUIRE(need);
      std::vector<uint64_t> out(*need / 8 + 2);
      REQUIRE(ros2::fromCdr(*t, wire.data(), wire.size(), out.data(), out.size() * 8, &err));
      CHECK(ros2::toCdr(*t, out.data()) == wire);
      // every cut short is refused with a reason, never read past
      for (size_t cut : {size_t{0}, size_t{3}, size_t{5}, wire.size() / 2, wire.size() - 5})
        if (cut < wire.size() && wire.size() - cut >= 4) {
          std::string why;
          CHECK_FALSE(ros2::cdrDecodedSize(*t, wire.data(), cut, &why));
          CHECK_FALSE(why.empty());
        }
    }
  // a Twist that Fast-CDR wrote
  std::string twist = fastCdr([](fc::Cdr& c) { c << 1.5 << 0.0 << 0.0 << 0.0 << 0.0 << -0.25; });
  msg::geometry_msgs::Twist tw;
  REQUIRE(ros2::fromCdr(msg::Traits<msg::geometry_msgs::Twist>::info(), twist.data(), twist.size(), &tw, sizeof tw));
  CHECK(tw.linear.x == 1.5);
  CHECK(tw.angular.z == -0.25);
  std::string err;
  std::string be = twist;
  be[1] = 0;
  CHECK_FALSE(ros2::cdrDecodedSize(msg::Traits<msg::geometry_msgs::Twist>::info(), be.data(), be.size(), &err));
  CHECK_THAT(err, Catch::Contains("big-endian"));
  err.clear();
  std::string longer = twist + std::string(8, '\1');
  CHECK_FALSE(ros2::cdrDecodedSize(msg::Traits<msg::geometry_msgs::Twist>::info(), longer.data(), longer.size(), &err));
  CHECK_THAT(err, Catch::Contains("left over"));
  // a frame id without its NUL
  std::string s = fastCdr([](fc::Cdr& c) { c << int32_t{1} << uint32_t{2} << uint32_t{3}; });
  s += "abc";
  err.clear();
  CHECK_FALSE(ros2::cdrDecodedSize(msg::findType("std_msgs/Header") ? *msg::findType("std_msgs/Header")
                                                                    : msg::Traits<msg::geometry_msgs::Twist>::info(),
                                   s.data(), s.size(), &err));
  CHECK_THAT(err, Catch::Contains("NUL"));
}
