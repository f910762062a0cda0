#include <catsim/world/world.hpp>

#include <catsim/error.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/strings.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstring>
#include <optional>

namespace catsim::world {

namespace cm = msg::catsim_msgs;

Pose Pose::fromRpy(const Vec3& at, double roll, double pitch, double yaw) {
  double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2), sp = std::sin(pitch / 2),
         cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  Pose p;
  p.p = at;
  p.qw = cr * cp * cy + sr * sp * sy;
  p.qx = sr * cp * cy - cr * sp * sy;
  p.qy = cr * sp * cy + sr * cp * sy;
  p.qz = cr * cp * sy - sr * sp * cy;
  return p;
}

const Mount* Model::mount(std::string_view frame) const {
  for (const auto& m : mounts)
    if (m.name == frame) return &m;
  return nullptr;
}

const Road* Description::ring() const {
  for (const auto& r : roads)
    if (r.kind == cm::Road::kRing && r.radius > 0) return &r;
  return nullptr;
}

int Description::vehicle(std::string_view robot) const {
  for (size_t i = 0; i < vehicles.size(); ++i)
    if (vehicles[i].robot == robot) return static_cast<int>(i);
  return -1;
}

const Model& catVehicle() {
  // reference: the CAT Vehicle's model (catvehicle.md): body 4.43 m long; the box sensors and
  // collisions see spans 0.40-1.50 m above the ground; wheelbase 2.60 m, tracks 1.49/1.53 m
  static const Model kModel = [] {
    Model m;
    m.name = "catvehicle";
    m.body_min = {-4.43 / 2, -1.84 / 2, 0.40};
    m.body_max = {4.43 / 2, 1.84 / 2, 1.50};
    m.wheelbase = 2.60;
    m.track = 1.49;
    m.wheel_radius = 0.367;
    m.wheel_width = 0.234;
    const double half = m.wheelbase / 2, r = m.wheel_radius;
    m.mounts = {
        {"front_left_wheel_link", Pose{{half, 1.49 / 2, r}}},
        {"front_right_wheel_link", Pose{{half, -1.49 / 2, r}}},
        {"back_left_wheel_link", Pose{{-half, 1.53 / 2, r}}},
        {"back_right_wheel_link", Pose{{-half, -1.53 / 2, r}}},
        {"front_laser_link", Pose{{2.466, 0, 0.927}}},
        {"velodyne", Pose{{-0.75, 0, 2.185}}},
        {"camera_left_link", Pose::fromRpy({-0.75, 0.645, 2.025}, 0, 0, M_PI / 2)},
        {"camera_right_link", Pose::fromRpy({-0.75, -0.645, 2.025}, 0, 0, -M_PI / 2)},
        {"triclops_link", Pose{{-0.25, 0, 2.05}}},
    };
    return m;
  }();
  return kModel;
}

// --- reading the message ---------------------------------------------------------------------

namespace {
/// a vehicle's model must be one of the description's
void checkModel(std::string_view robot, uint32_t model, size_t models) {
  if (model >= models)
    throw Error("/world/description: vehicle '" + std::string(robot) + "' names model " + std::to_string(model) +
                " of " + std::to_string(models));
}

Vec3 vec(const msg::geometry_msgs::Vector3& v) {
  return {v.x, v.y, v.z};
}
Pose pose(const msg::geometry_msgs::Pose& p) {
  return {
      {p.position.x, p.position.y, p.position.z}, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
}
}  // namespace

Description read(const cm::WorldDescription& m) {
  Description d;
  d.world = std::string(m.world.view());
  d.file = std::string(m.file.view());
  d.ground_size = m.ground_size;
  d.ground_friction = m.ground_friction;
  for (const auto& r : m.roads)
    d.roads.push_back({std::string(r.name.view()), r.kind, r.length, r.radius, r.width, r.lanes});
  d.objects.reserve(m.objects.size());
  for (const auto& o : m.objects) {
    Object ob;
    ob.name = std::string(o.name.view());
    ob.shape = std::string(o.shape.view());
    ob.size = vec(o.size);
    ob.pose = pose(o.pose);
    ob.collides = o.collides;
    ob.color = {o.color[0], o.color[1], o.color[2]};
    for (const auto& v : o.vertices) ob.vertices.push_back({v.x, v.y, v.z});
    for (uint32_t k = 0; k + 2 < o.triangles.size(); k += 3)
      ob.triangles.push_back({o.triangles[k], o.triangles[k + 1], o.triangles[k + 2]});
    d.objects.push_back(std::move(ob));
  }
  for (const auto& mo : m.models) {
    Model md;
    md.name = std::string(mo.name.view());
    md.body_min = vec(mo.body_min);
    md.body_max = vec(mo.body_max);
    md.wheelbase = mo.wheelbase;
    md.track = mo.track;
    md.wheel_radius = mo.wheel_radius;
    md.wheel_width = mo.wheel_width;
    for (const auto& mt : mo.mounts) md.mounts.push_back({std::string(mt.name.view()), pose(mt.pose)});
    d.models.push_back(std::move(md));
  }
  d.vehicles.reserve(m.vehicles.size());
  for (const auto& v : m.vehicles) {
    checkModel(v.robot.view(), v.model, d.models.size());
    d.vehicles.push_back({std::string(v.robot.view()), v.model});
  }
  return d;
}

// --- the text form of older bags ---------------------------------------------------------------

namespace {
double num(const YAML::Node& n, double fallback) {
  if (!n || !n.IsScalar()) return fallback;
  auto v = parseDouble(n.Scalar());
  return v ? *v : fallback;
}

Vec3 triple(const YAML::Node& n, Vec3 fallback) {
  if (!n || !n.IsSequence() || n.size() != 3) return fallback;
  return {num(n[0], fallback.x), num(n[1], fallback.y), num(n[2], fallback.z)};
}

std::string text(const YAML::Node& n, const std::string& fallback) {
  return n && n.IsScalar() ? n.Scalar() : fallback;
}
}  // namespace

Description fromText(std::string_view yaml) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw Error("/world/description: the text is not readable YAML (" + e.msg + ")");
  }
  if (!root.IsMap()) throw Error("/world/description: the text is not a map of the world");
  Description d;
  d.world = text(root["world"], "");
  d.file = text(root["file"], "");
  d.ground_size = num(root["ground"]["size"], 2000);
  d.ground_friction = num(root["ground"]["friction"], 1);
  if (auto r = root["ring"]) {
    double c = num(r["circumference"], 0), radius = num(r["radius"], c / (2 * M_PI));
    d.roads.push_back({"ring", cm::Road::kRing, c > 0 ? c : 2 * M_PI * radius, radius, num(r["width"], 6), 1});
  }
  for (const auto& o : root["objects"]) {
    Object ob;
    ob.name = text(o["name"], "");
    ob.shape = text(o["shape"], "box");
    ob.collides = text(o["collides"], "true") != "false";
    ob.size = triple(o["size"], {1, 1, 1});
    Vec3 rpy = triple(o["rpy"], {0, 0, 0});
    ob.pose = Pose::fromRpy(triple(o["at"], {0, 0, 0}), rpy.x, rpy.y, rpy.z);
    Vec3 col = triple(o["color"], {-1, -1, -1});
    ob.color = {static_cast<float>(col.x), static_cast<float>(col.y), static_cast<float>(col.z)};
    for (const auto& v : o["vertices"]) ob.vertices.push_back(triple(v, {0, 0, 0}));
    for (const auto& t : o["triangles"]) {
      if (!t.IsSequence() || t.size() != 3) continue;
      std::array<uint32_t, 3> tri{};
      bool ok = true;
      for (size_t k = 0; k < 3; ++k) {
        auto v = parseDouble(text(t[k], "x"));
        ok = ok && v && *v >= 0 && *v < static_cast<double>(ob.vertices.size());
        if (ok) tri[k] = static_cast<uint32_t>(*v);
      }
      if (ok) ob.triangles.push_back(tri);
    }
    d.objects.push_back(std::move(ob));
  }
  // every car of such a text was the CAT Vehicle, its dimensions written out: the same
  // dimensions share a model
  for (const auto& v : root["vehicles"]) {
    Model m = catVehicle();
    double len = num(v["length"], m.front() + m.rear()), wid = num(v["width"], m.body_max.y - m.body_min.y);
    m.body_min = triple(v["body_min"], {-len / 2, -wid / 2, m.body_min.z});
    m.body_max = triple(v["body_max"], {len / 2, wid / 2, m.body_max.z});
    m.wheel_radius = num(v["wheel_radius"], m.wheel_radius);
    m.wheelbase = num(v["wheelbase"], m.wheelbase);
    m.name = text(v["model"], m.name);
    if (m.name != catVehicle().name) m.mounts.clear();
    uint32_t k = 0;
    while (k < d.models.size() && !(d.models[k] == m)) ++k;
    if (k == d.models.size()) d.models.push_back(m);
    d.vehicles.push_back({text(v["robot"], ""), k});
  }
  return d;
}

Description fromTextMessage(std::string_view ros_bytes) {
  // a ROS string: its length, then its bytes
  uint32_t n = 0;
  if (ros_bytes.size() >= 4) std::memcpy(&n, ros_bytes.data(), 4);
  if (ros_bytes.size() < 4 || n > ros_bytes.size() - 4)
    throw Error("/world/description: the message is not a whole std_msgs/String");
  return fromText(ros_bytes.substr(4, n));
}

// --- writing the message ---------------------------------------------------------------------

namespace {
/// lays a message out in a buffer (or, with a null base, only counts its bytes): every
/// array's elements after the fixed part, in one order for counting and writing
class Layout {
 public:
  explicit Layout(char* base) : base_(base) {}
  template <class E>
  E* array(msg::Array<E>& arr, size_t n) {
    size_t start = (used_ + alignof(E) - 1) / alignof(E) * alignof(E);
    used_ = start + n * sizeof(E);
    if (!base_) return nullptr;
    E* where = reinterpret_cast<E*>(base_ + start);
    for (size_t i = 0; i < n; ++i) new (where + i) E{};
    arr.bind(n ? static_cast<void*>(where) : static_cast<void*>(&arr), static_cast<uint32_t>(n));
    return where;
  }
  void string(msg::VarString& s, std::string_view v) {
    size_t start = used_;
    used_ += v.size();
    if (!base_) return;
    std::memcpy(base_ + start, v.data(), v.size());
    s.bind(v.empty() ? static_cast<void*>(&s) : static_cast<void*>(base_ + start), static_cast<uint32_t>(v.size()));
  }
  [[nodiscard]] size_t used() const { return used_; }
  [[nodiscard]] bool writing() const { return base_ != nullptr; }

 private:
  char* base_;
  size_t used_{sizeof(cm::WorldDescription)};
};

template <size_t N>
void put(msg::String<N>& s, const std::string& v, const char* what) {
  if (!s.assign(v))
    throw Error(std::string("/world/description: ") + what + " '" + v + "' is longer than " + std::to_string(N - 1) +
                " bytes");
}

msg::geometry_msgs::Vector3 vec(const Vec3& v) {
  return {v.x, v.y, v.z};
}
msg::geometry_msgs::Pose rosPose(const Pose& p) {
  msg::geometry_msgs::Pose o;
  o.position = {p.p.x, p.p.y, p.p.z};
  o.orientation = {p.qx, p.qy, p.qz, p.qw};
  return o;
}

void lay(const Description& d, int64_t stamp_ns, cm::WorldDescription* m, Layout& l) {
  cm::WorldDescription scratch;
  cm::WorldDescription& w = m ? *m : scratch;
  if (l.writing()) {
    w.header.stamp = msg::Time::fromNs(stamp_ns);
    w.header.frame_id.assign("world");
    put(w.world, d.world, "world");
    w.ground_size = d.ground_size;
    w.ground_friction = d.ground_friction;
  }
  l.string(w.file, d.file);
  auto* roads = l.array(w.roads, d.roads.size());
  auto* objects = l.array(w.objects, d.objects.size());
  for (size_t i = 0; i < d.objects.size(); ++i) {
    const Object& o = d.objects[i];
    cm::WorldObject s;
    cm::WorldObject& t = objects ? objects[i] : s;
    auto* verts = l.array(t.vertices, o.vertices.size());
    auto* tris = l.array(t.triangles, 3 * o.triangles.size());
    if (!l.writing()) continue;
    put(t.name, o.name, "object");
    put(t.shape, o.shape, "shape");
    t.size = vec(o.size);
    t.pose = rosPose(o.pose);
    t.collides = o.collides;
    for (int k = 0; k < 3; ++k) t.color[k] = o.color[static_cast<size_t>(k)];
    for (size_t k = 0; k < o.vertices.size(); ++k) verts[k] = {o.vertices[k].x, o.vertices[k].y, o.vertices[k].z};
    for (size_t k = 0; k < o.triangles.size(); ++k)
      for (size_t j = 0; j < 3; ++j) tris[3 * k + j] = o.triangles[k][j];
  }
  auto* models = l.array(w.models, d.models.size());
  for (size_t i = 0; i < d.models.size(); ++i) {
    const Model& md = d.models[i];
    cm::VehicleModel s;
    cm::VehicleModel& t = models ? models[i] : s;
    auto* mounts = l.array(t.mounts, md.mounts.size());
    if (!l.writing()) continue;
    put(t.name, md.name, "model");
    t.body_min = vec(md.body_min);
    t.body_max = vec(md.body_max);
    t.wheelbase = md.wheelbase;
    t.track = md.track;
    t.wheel_radius = md.wheel_radius;
    t.wheel_width = md.wheel_width;
    for (size_t k = 0; k < md.mounts.size(); ++k) {
      put(mounts[k].name, md.mounts[k].name, "mount");
      mounts[k].pose = rosPose(md.mounts[k].pose);
    }
  }
  auto* vehicles = l.array(w.vehicles, d.vehicles.size());
  if (!l.writing()) return;
  for (size_t i = 0; i < d.roads.size(); ++i) {
    const Road& r = d.roads[i];
    put(roads[i].name, r.name, "road");
    roads[i].kind = r.kind;
    roads[i].length = r.length;
    roads[i].radius = r.radius;
    roads[i].width = r.width;
    roads[i].lanes = r.lanes;
  }
  for (size_t i = 0; i < d.vehicles.size(); ++i) {
    const Vehicle& v = d.vehicles[i];
    checkModel(v.robot, v.model, d.models.size());
    put(vehicles[i].robot, v.robot, "robot");
    vehicles[i].model = v.model;
  }
}
}  // namespace

Image encode(const Description& d, int64_t stamp_ns) {
  Layout count(nullptr);
  lay(d, stamp_ns, nullptr, count);
  Image img;
  img.size_ = count.used();
  size_t words = (img.size_ + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
  img.bytes_ = std::make_unique<std::max_align_t[]>(words);
  std::memset(img.bytes_.get(), 0, words * sizeof(std::max_align_t));
  char* base = reinterpret_cast<char*>(img.bytes_.get());
  auto* m = new (base) cm::WorldDescription{};
  Layout write(base);
  lay(d, stamp_ns, m, write);
  return img;
}

std::string serialize(const Description& d, int64_t stamp_ns) {
  Image img = encode(d, stamp_ns);
  std::string out;
  msg::serialize(msg::Traits<cm::WorldDescription>::info(), img.data(), out);
  return out;
}

}  // namespace catsim::world
