// World files (a world: ground, ring road, objects) and the front wheels' geometry: what both
// physics plugins read, with no Bullet in it (the kinematic car's library does not load Bullet)
#include "sim.hpp"

#include <catsim/error.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/strings.hpp>
#include <catsim/yaml.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace catsim::physics {

namespace {

using msg::formatDouble;

// --- world files -----------------------------------------------------------

[[noreturn]] void fail(const std::string& file, const YAML::Node& n, const std::string& field, const std::string& why) {
  std::string at = file;
  if (n.IsDefined() && n.Mark().line >= 0)
    at += ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1);
  throw Error(at + ": " + field + ": " + why);
}

double number(const std::string& file, const YAML::Node& n, const std::string& field) {
  if (!n.IsScalar()) fail(file, n, field, "expected a number");
  auto v = parseDouble(n.Scalar());
  if (!v) fail(file, n, field, "expected a finite number, got '" + n.Scalar() + "'");
  return *v;
}

/// a number within [lo, hi] (every number of a world has a range: no zero friction, no 1e-300 m ring)
double ranged(const std::string& file, const YAML::Node& n, const std::string& field, double lo, double hi) {
  double v = number(file, n, field);
  if (v < lo || v > hi)
    fail(file, n, field,
         "value " + n.Scalar() + " is out of range [" + formatDouble(lo) + ", " + formatDouble(hi) + "]");
  return v;
}

std::vector<double> numbers(const std::string& file, const YAML::Node& n, const std::string& field, size_t count) {
  if (!n.IsSequence() || n.size() != count)
    fail(file, n, field, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> v;
  for (size_t i = 0; i < count; ++i) v.push_back(number(file, n[i], field + "[" + std::to_string(i) + "]"));
  return v;
}

void checkKeys(const std::string& file, const YAML::Node& n, const std::string& field,
               const std::set<std::string>& ok) {
  if (!n.IsMap()) fail(file, n, field, "expected a map");
  for (auto it = n.begin(); it != n.end(); ++it) {
    std::string k = it->first.as<std::string>();
    if (!ok.count(k)) {
      fail(file, it->first, field.empty() ? k : field + "." + k, "unknown key '" + k + "' (known: " + join(ok) + ")");
    }
  }
}

/// a name: text, not null, empty or a list
std::string text(const std::string& file, const YAML::Node& n, const std::string& field) {
  if (!n.IsScalar() || n.IsNull() || n.Scalar().empty() || n.Scalar() == "~" || n.Scalar() == "null")
    fail(file, n, field,
         "expected a name (text), got " + std::string(n.IsScalar() ? "'" + n.Scalar() + "'" : "no text"));
  for (unsigned char c : n.Scalar())
    if (c < 0x20) fail(file, n, field, "a name holds a control character");
  return n.Scalar();
}

/// no point of a world lies farther from its origin (the ground is at most 1e6 m across)
constexpr double kMaxWorldExtent = 1e6;

}  // namespace

WorldDesc loadWorld(const std::string& file) {
  YAML::Node root = yaml::loadFile(file, "world file");  // plain data: no tags, one document
  WorldDesc w;
  w.file = file;
  checkKeys(file, root, "", {"name", "doc", "ground", "ring", "objects"});
  if (!root["name"]) fail(file, root, "name", "a world needs a name");
  w.name = text(file, root["name"], "name");
  if (auto g = root["ground"]) {
    checkKeys(file, g, "ground", {"size", "friction"});
    if (g["size"]) w.ground_size = ranged(file, g["size"], "ground.size", 10, 1e6);
    if (g["friction"]) w.ground_friction = ranged(file, g["friction"], "ground.friction", 0.05, 5);
  }
  if (auto r = root["ring"]) {
    checkKeys(file, r, "ring", {"circumference", "width"});
    w.ring_circumference = ranged(file, r["circumference"], "ring.circumference", kMinRing, 1e5);
    w.ring_width = r["width"] ? ranged(file, r["width"], "ring.width", 2, 100) : 6.0;
  }
  if (auto objs = root["objects"]) {
    if (!objs.IsSequence()) fail(file, objs, "objects", "expected a list");
    std::set<std::string> names;
    for (size_t i = 0; i < objs.size(); ++i) {
      YAML::Node o = objs[i];
      std::string f = "objects[" + std::to_string(i) + "]";
      checkKeys(file, o, f,
                {"name", "box", "cylinder", "mesh", "patch", "at", "roll", "pitch", "yaw", "friction", "color"});
      WorldObject ob;
      ob.line = o.Mark().line + 1;
      if (!o["name"]) fail(file, o, f + ".name", "every object needs a name");
      ob.name = text(file, o["name"], f + ".name");
      if (!names.insert(ob.name).second) fail(file, o["name"], f + ".name", "duplicate object name '" + ob.name + "'");
      int shapes = 0;
      for (const char* s : {"box", "cylinder", "mesh", "patch"}) shapes += o[s] ? 1 : 0;
      if (shapes != 1) fail(file, o, f, "give exactly one of box, cylinder, mesh, patch");
      if (o["box"]) {
        ob.shape = "box";
        auto v = numbers(file, o["box"], f + ".box", 3);
        ob.size = {v[0], v[1], v[2]};
      } else if (o["cylinder"]) {
        ob.shape = "cylinder";
        auto v = numbers(file, o["cylinder"], f + ".cylinder", 2);
        ob.size = {v[0], v[0], v[1]};
      } else if (o["patch"]) {
        ob.shape = "patch";
        auto v = numbers(file, o["patch"], f + ".patch", 2);
        ob.size = {v[0], v[1], 0};
      } else {
        ob.shape = "mesh";
        YAML::Node m = o["mesh"];
        checkKeys(file, m, f + ".mesh", {"vertices", "triangles"});
        if (!m["vertices"].IsSequence() || !m["triangles"].IsSequence() || m["triangles"].size() == 0)
          fail(file, m, f + ".mesh", "needs vertices: [[x, y, z], ...] and triangles: [[i, j, k], ...]");
        for (size_t k = 0; k < m["vertices"].size(); ++k) {
          std::string vf = f + ".mesh.vertices[" + std::to_string(k) + "]";
          auto v = numbers(file, m["vertices"][k], vf, 3);
          for (double c : v)
            if (std::abs(c) > kMaxWorldExtent)
              fail(file, m["vertices"][k], vf, "a vertex lies more than 1e6 m from the world's origin");
          ob.vertices.push_back({v[0], v[1], v[2]});
        }
        for (size_t k = 0; k < m["triangles"].size(); ++k) {
          std::string tf = f + ".mesh.triangles[" + std::to_string(k) + "]";
          auto v = numbers(file, m["triangles"][k], tf, 3);
          std::array<int, 3> t{};
          for (int j = 0; j < 3; ++j) {
            if (v[j] < 0 || v[j] >= static_cast<double>(ob.vertices.size()) || v[j] != std::floor(v[j]))
              fail(file, m["triangles"][k], tf, "vertex index out of range");
            t[j] = static_cast<int>(v[j]);
          }
          // a triangle with no area: two corners the same, or all three on one line
          const auto &a = ob.vertices[t[0]], &b = ob.vertices[t[1]], &c = ob.vertices[t[2]];
          double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
          double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
          double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
          double area2 = std::sqrt(cx * cx + cy * cy + cz * cz);
          double scale = std::max({ux * ux + uy * uy + uz * uz, vx * vx + vy * vy + vz * vz, 1e-300});
          if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || area2 <= 1e-9 * scale)
            fail(file, m["triangles"][k], tf, "the triangle has no area (two corners the same, or all on one line)");
          ob.triangles.push_back(t);
        }
      }
      if (ob.shape != "mesh")
        for (double s : ob.size)
          if (s < 0 || s > 1e4 || (s == 0 && ob.shape != "patch"))
            fail(file, o, f, "sizes must be positive, at most 1e4 m");
      if (o["at"]) {
        auto v = numbers(file, o["at"], f + ".at", 3);
        for (double c : v)
          if (std::abs(c) > kMaxWorldExtent)
            fail(file, o["at"], f + ".at", "places the object more than 1e6 m from the world's origin");
        ob.pose.x = v[0], ob.pose.y = v[1], ob.pose.z = v[2];
      }
      if (o["roll"]) ob.pose.roll = ranged(file, o["roll"], f + ".roll", -7, 7);
      if (o["pitch"]) ob.pose.pitch = ranged(file, o["pitch"], f + ".pitch", -7, 7);
      if (o["yaw"]) ob.pose.yaw = ranged(file, o["yaw"], f + ".yaw", -7, 7);
      if (o["friction"]) ob.friction = ranged(file, o["friction"], f + ".friction", 0.05, 5);
      if (o["color"]) {
        auto c = numbers(file, o["color"], f + ".color", 3);
        for (int k = 0; k < 3; ++k) {
          if (c[k] < 0 || c[k] > 1) fail(file, o["color"], f + ".color", "RGB values are from 0 to 1");
          ob.color[k] = c[k];
        }
      }
      w.objects.push_back(std::move(ob));
    }
  }
  return w;
}

std::array<double, 2> ackermann(double centre, double wheelbase, double track) {
  if (std::abs(centre) < 1e-9) return {0, 0};
  double r = wheelbase / std::tan(std::abs(centre));
  double inner = std::atan(wheelbase / (r - track / 2));
  double outer = std::atan(wheelbase / (r + track / 2));
  double s = centre > 0 ? 1 : -1;
  return {s * inner, s * outer};
}

}  // namespace catsim::physics
