#include "config/msg_yaml.hpp"

#include "../support/msg_pattern.hpp"

#include <catsim/msg/bagpy.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/msg/wire.hpp>

#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <random>

using namespace catsim;
namespace gm = catsim::msg::geometry_msgs;

TEST_CASE("serialize writes ROS 1 bytes for a Twist", "[sdk][msg]") {
  gm::Twist t;
  t.linear.x = 1.5;
  t.angular.z = -0.25;
  std::string out;
  msg::serialize(msg::Traits<gm::Twist>::info(), &t, out);
  REQUIRE(out.size() == 48);
  double v[6];
  std::memcpy(v, out.data(), 48);
  CHECK(v[0] == 1.5);
  CHECK(v[5] == -0.25);
}

TEST_CASE("every SDK type survives serialize -> deserialize -> serialize", "[sdk][msg]") {
  for (const msg::TypeInfo* t : msg::allTypes()) {
    INFO(t->name);
    size_t size = 0;
    auto buf = test::patternMessage(*t, &size);
    REQUIRE(msg::validateLayout(*t, buf.data(), size));
    std::string wire;
    msg::serialize(*t, buf.data(), wire);
    std::string err;
    auto need = msg::decodedSize(*t, wire.data(), wire.size(), &err);
    REQUIRE(need.has_value());
    std::vector<uint64_t> back(*need / 8 + 2);
    REQUIRE(msg::deserialize(*t, wire.data(), wire.size(), back.data(), back.size() * 8, &err));
    std::string again;
    msg::serialize(*t, back.data(), again);
    CHECK(again == wire);
    CHECK(msg::flatten(*t, back.data()) == msg::flatten(*t, buf.data()));
  }
}

TEST_CASE("deserialize refuses truncated and oversized input with a reason", "[sdk][msg]") {
  const auto& ti = msg::Traits<msg::sensor_msgs::LaserScan>::info();
  size_t size = 0;
  auto buf = test::patternMessage(ti, &size);
  std::string wire;
  msg::serialize(ti, buf.data(), wire);
  for (size_t cut : {size_t{0}, size_t{3}, wire.size() / 2, wire.size() - 1}) {
    std::string err;
    CHECK_FALSE(msg::decodedSize(ti, wire.data(), cut, &err).has_value());
    CHECK_FALSE(err.empty());
  }
  std::string err;
  std::string longer = wire + "xx";
  CHECK_FALSE(msg::decodedSize(ti, longer.data(), longer.size(), &err));
  CHECK_THAT(err, Catch::Contains("left over"));
  // an absurd array count is caught before any allocation
  std::string bogus = wire;
  uint32_t huge = 0x7fffffff;
  std::memcpy(&bogus[4 + 8 + 4 + 2 + 28], &huge, 4);  // header(seq,stamp,frame "s3") + 7 floats -> ranges count
  CHECK_FALSE(msg::decodedSize(ti, bogus.data(), bogus.size(), &err));
}

TEST_CASE("validateLayout refuses arrays that point outside the chunk", "[sdk][msg]") {
  const auto& ti = msg::Traits<msg::sensor_msgs::LaserScan>::info();
  size_t size = 0;
  auto buf = test::patternMessage(ti, &size);
  auto* scan = reinterpret_cast<msg::sensor_msgs::LaserScan*>(buf.data());
  CHECK(msg::validateLayout(ti, scan, size));
  scan->ranges.offset_ = 1 << 20;
  CHECK_FALSE(msg::validateLayout(ti, scan, size));
  scan->ranges.offset_ = -1000;
  CHECK_FALSE(msg::validateLayout(ti, scan, size));
}

TEST_CASE("toYaml prints rostopic-echo style text", "[sdk][msg]") {
  gm::Twist t;
  t.linear.x = 3;
  std::string y = msg::toYaml(msg::Traits<gm::Twist>::info(), &t);
  CHECK(y.rfind("linear:\n  x: 3.0\n  y: 0.0\n  z: 0.0\nangular:\n  x: 0.0", 0) == 0);
  msg::rosgraph_msgs::Clock c{msg::Time::fromNs(1500000000)};
  CHECK(msg::toYaml(msg::Traits<msg::rosgraph_msgs::Clock>::info(), &c) == "clock:\n  secs: 1\n  nsecs: 500000000");
}

TEST_CASE("flatten names columns as bagpy does", "[sdk][msg]") {
  msg::nav_msgs::Odometry o;
  auto cols = msg::flatten(msg::Traits<msg::nav_msgs::Odometry>::info(), &o);
  CHECK(cols.at(0).first == "header.seq");
  CHECK(cols.at(1).first == "header.stamp.secs");
  CHECK(cols.at(3).first == "header.frame_id");
  CHECK(cols.at(4).first == "child_frame_id");
  CHECK(cols.at(5).first == "pose.pose.position.x");
  bool cov = false;
  for (auto& [k, v] : cols) cov |= k == "pose.covariance_35";
  CHECK(cov);
}

// the expected texts are what Debian's Python 3.11 and PyYAML 6 print for the same strings
TEST_CASE("bagpy cells: strings as Python's repr and PyYAML's double quotes write them", "[sdk][msg]") {
  using namespace catsim::msg::bagpy;
  std::string long_name =
      "a name long enough that a YAML emitter folds it at a space, past eighty columns, 3 and again at the next "
      "space after a hundred and sixty columns, \\ escaped";
  CHECK(yamlDoubleQuoted(long_name) ==
        "\"a name long enough that a YAML emitter folds it at a space, past eighty columns,\\\n  \\ 3 and again at "
        "the next space after a hundred and sixty columns, \\\\ escaped\"");
  CHECK(yamlDoubleQuoted("caf\xc3\xa9 \"q\" \t\x01 \xe2\x80\xa8") == "\"caf\\xE9 \\\"q\\\" \\t\\x01 \\L\"");
  CHECK(yamlDoubleQuoted(std::string(100, 'x')) == "\"" + std::string(100, 'x') + "\"");
  CHECK(pyStrRepr("caf\xc3\xa9 it's \x7f\xc2\xa0\xc2\xad\xe2\x80\xa8") ==
        "\"caf\xc3\xa9 it's \\x7f\\xa0\\xad\\u2028\"");
  CHECK(pyStrRepr("a'b\"c\n") == "'a\\'b\"c\\n'");
  const unsigned char bytes[] = {0, 'a', '\'', 0x7f, 0xff, '\\'};
  CHECK(pyBytesRepr(bytes, sizeof bytes) == "b\"\\x00a'\\x7f\\xff\\\\\"");
}

TEST_CASE("messageFromYaml builds messages and names bad fields", "[sdk][msg]") {
  using catsim::core::loadYamlText;
  size_t size = 0;
  auto b = core::messageFromYaml(msg::Traits<gm::Twist>::info(),
                                 loadYamlText("{linear: {x: 2.5}, angular: {z: -0.1}}", "m"), &size);
  auto* t = reinterpret_cast<gm::Twist*>(b.data());
  CHECK(t->linear.x == 2.5);
  CHECK(t->angular.z == -0.1);
  CHECK(size == sizeof(gm::Twist));
  auto s = core::messageFromYaml(msg::Traits<msg::sensor_msgs::LaserScan>::info(),
                                 loadYamlText("{header: {frame_id: laser}, ranges: [1, 2, 3]}", "m"), &size);
  auto* scan = reinterpret_cast<msg::sensor_msgs::LaserScan*>(s.data());
  REQUIRE(scan->ranges.size() == 3);
  CHECK(scan->ranges[2] == 3.0f);
  CHECK(scan->header.frame_id.view() == "laser");
  CHECK(msg::validateLayout(msg::Traits<msg::sensor_msgs::LaserScan>::info(), scan, size));
  CHECK_THROWS_WITH(core::messageFromYaml(msg::Traits<gm::Twist>::info(), loadYamlText("{linear: {w: 1}}", "m"), &size),
                    Catch::Contains("linear") && Catch::Contains("unknown key 'w'"));
  CHECK_THROWS_WITH(
      core::messageFromYaml(msg::Traits<msg::std_msgs::UInt32>::info(), loadYamlText("{data: -1}", "m"), &size),
      Catch::Contains("does not fit"));
}

namespace {
// Python's repr of a float by its definition: the shortest round-trip digits (to_chars'
// scientific form), positional for decimal exponents -4..15
std::string pythonRepr(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  std::string sci(buf, res.ptr);
  size_t e = sci.find('e');
  int exp = std::stoi(sci.substr(e + 1));
  if (exp < -4 || exp >= 16) return sci;
  bool neg = sci[0] == '-';
  std::string digits;
  for (size_t i = neg ? 1 : 0; i < e; ++i)
    if (sci[i] != '.') digits += sci[i];
  std::string out;
  if (exp < 0)
    out = "0." + std::string(static_cast<size_t>(-exp - 1), '0') + digits;
  else if (static_cast<size_t>(exp) + 1 >= digits.size())
    out = digits + std::string(static_cast<size_t>(exp) + 1 - digits.size(), '0') + ".0";
  else
    out = digits.substr(0, static_cast<size_t>(exp) + 1) + "." + digits.substr(static_cast<size_t>(exp) + 1);
  return neg ? "-" + out : out;
}
}  // namespace

TEST_CASE("formatDouble is Python's repr of a float: 200 000 values across magnitudes, the range's ends, zeros",
          "[sdk][msg]") {
  std::mt19937_64 g(7);
  size_t bad = 0;
  for (int i = 0; i < 200000; ++i) {
    double m = std::ldexp(static_cast<double>(g() >> 11) / 9007199254740992.0, static_cast<int>(g() % 140) - 70);
    double v = (g() & 1) ? -m : m;
    if (i % 7 == 0) v = std::round(v * 1000) / 1000;
    if (catsim::msg::formatDouble(v) != pythonRepr(v) && ++bad < 5)
      FAIL_CHECK(v << ": " << catsim::msg::formatDouble(v));
  }
  CHECK(bad == 0);
  for (double v : {1e-4, 9.999999999999999e-05, 1.0001e-4, 1e16, 9999999999999998.0, 1e15, 0.1, 5.0, 123456.0})
    CHECK(catsim::msg::formatDouble(v) == pythonRepr(v));
  CHECK(catsim::msg::formatDouble(0.0) == "0.0");
  CHECK(catsim::msg::formatDouble(-0.0) == "-0.0");
  CHECK(catsim::msg::formatDouble(2.5) == "2.5");
  CHECK(catsim::msg::formatDouble(1e-5) == "1e-05");
}
