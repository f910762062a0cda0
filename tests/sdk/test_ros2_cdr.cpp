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

/// a field only ROS 2 has, empty, by Fast-CDR
void empty(fc::Cdr& c, const ros2::Description& d, const ros2::Field& f) {
  if (f.type_id >= ros2::kUnboundedSequenceOffset) {
    c << uint32_t{0};
    return;
  }
  switch (f.type_id) {
    case ros2::kNested:
      for (auto& r : d.referenced)
        if (r.name == f.nested)
          for (auto& g : r.fields) empty(c, d, g);
      return;
    case ros2::kString:
      c << std::string();
      return;
    case ros2::kInt32:
      c << int32_t{0};
      return;
    case ros2::kUInt32:
      c << uint32_t{0};
      return;
    case ros2::kFloat:
      c << 0.0f;
      return;
    default:
      FAIL("no empty value for type id " << int(f.type_id));
  }
}

/// Fast-CDR driven by catsim::ros2's description: every type's encoding (alignment, strings,
/// sequences, nested types, times) by the other library
void generic(fc::Cdr& c, const ros2::Description& d, const ros2::TypeDescription& td, const char* base) {
  for (const ros2::Field& f : td.fields) {
    if (!f.from) {
      empty(c, d, f);
      continue;
    }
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

TEST_CASE("ros2 cdr: a Marker is ROS 2's, with an empty texture and mesh file, and reads back", "[sdk][ros2]") {
  size_t size = 0;
  auto buf = test::patternMessage(msg::Traits<msg::visualization_msgs::Marker>::info(), &size, {2, false});
  auto* m = reinterpret_cast<const msg::visualization_msgs::Marker*>(buf.data());
  // visualization_msgs/msg/Marker as Humble and later declare it, field by field
  std::string want = fastCdr([&](fc::Cdr& c) {
    header(c, m->header);
    c << std::string(m->ns.view()) << m->id << m->type << m->action;
    c << m->pose.position.x << m->pose.position.y << m->pose.position.z << m->pose.orientation.x
      << m->pose.orientation.y << m->pose.orientation.z << m->pose.orientation.w;
    c << m->scale.x << m->scale.y << m->scale.z << m->color.r << m->color.g << m->color.b << m->color.a;
    c << m->lifetime.sec << static_cast<uint32_t>(m->lifetime.nsec) << m->frame_locked;
    c << m->points.size();
    for (auto& p : m->points) c << p.x << p.y << p.z;
    c << m->colors.size();
    for (auto& k : m->colors) c << k.r << k.g << k.b << k.a;
    c << std::string();                                                               // texture_resource
    c << int32_t{0} << uint32_t{0} << std::string() << std::string() << uint32_t{0};  // texture
    c << uint32_t{0};                                                                 // uv_coordinates
    c << std::string(m->text.view()) << std::string(m->mesh_resource.view());
    c << std::string() << uint32_t{0};  // mesh_file
    c << m->mesh_use_embedded_materials;
  });
  std::string wire = ros2::toCdr(msg::Traits<msg::visualization_msgs::Marker>::info(), buf.data());
  CHECK(wire == want);
  // a ROS 2 node's Marker with a texture and a mesh: catsim keeps the rest
  std::string from_ros2 = fastCdr([&](fc::Cdr& c) {
    header(c, m->header);
    c << std::string("ns") << int32_t{4} << int32_t{1} << int32_t{0};
    for (int i = 0; i < 10; ++i) c << 0.5 * i;
    for (int i = 0; i < 4; ++i) c << 0.25f;
    c << int32_t{0} << uint32_t{0} << false << uint32_t{0} << uint32_t{0};
    c << std::string("package://tex.png");
    c << int32_t{1} << uint32_t{2} << std::string("cam") << std::string("png") << uint32_t{3} << uint8_t{1}
      << uint8_t{2} << uint8_t{3};
    c << uint32_t{2} << 0.1f << 0.2f << 0.3f << 0.4f;
    c << std::string("hello") << std::string("mesh.dae");
    c << std::string("mesh.dae") << uint32_t{2} << uint8_t{7} << uint8_t{8};
    c << true;
  });
  const auto& info = msg::Traits<msg::visualization_msgs::Marker>::info();
  std::string err;
  auto need = ros2::cdrDecodedSize(info, from_ros2.data(), from_ros2.size(), &err);
  INFO(err);
  REQUIRE(need);
  std::vector<uint64_t> out(*need / 8 + 2);
  REQUIRE(ros2::fromCdr(info, from_ros2.data(), from_ros2.size(), out.data(), out.size() * 8, &err));
  auto* got = reinterpret_cast<const msg::visualization_msgs::Marker*>(out.data());
  CHECK(got->id == 4);
  CHECK(got->text.view() == "hello");
  CHECK(got->mesh_resource.view() == "mesh.dae");
  CHECK(got->mesh_use_embedded_materials);
  CHECK(got->scale.z == 4.5);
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
