#include <catsim/scene/scene.hpp>

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <thread>

namespace catsim::scene {

// --- poses ---------------------------------------------------------------------

Vec3 Pose::rotate(const Vec3& v) const {
  // v' = q v q*, expanded
  double tx = 2 * (qy * v.z - qz * v.y), ty = 2 * (qz * v.x - qx * v.z), tz = 2 * (qx * v.y - qy * v.x);
  return {v.x + qw * tx + (qy * tz - qz * ty), v.y + qw * ty + (qz * tx - qx * tz),
          v.z + qw * tz + (qx * ty - qy * tx)};
}

Pose Pose::compose(const Pose& in) const {
  Pose o;
  o.p = apply(in.p);
  o.qw = qw * in.qw - qx * in.qx - qy * in.qy - qz * in.qz;
  o.qx = qw * in.qx + qx * in.qw + qy * in.qz - qz * in.qy;
  o.qy = qw * in.qy - qx * in.qz + qy * in.qw + qz * in.qx;
  o.qz = qw * in.qz + qx * in.qy - qy * in.qx + qz * in.qw;
  return o;
}

Pose Pose::fromRpy(const Vec3& at, double roll, double pitch, double yaw) {
  return of(world::Pose::fromRpy({at.x, at.y, at.z}, roll, pitch, yaw));
}

Pose Pose::of(const world::Pose& w) {
  return {{w.p.x, w.p.y, w.p.z}, w.qx, w.qy, w.qz, w.qw};
}

namespace {

using Tri = std::array<uint32_t, 3>;
using V3 = std::array<float, 3>;

std::array<float, 3> defaultColor(const std::string& shape, const std::string& name) {
  if (shape == "ground") return {0.42f, 0.55f, 0.35f};                    // grass
  if (shape == "patch" || shape == "ring") return {0.22f, 0.22f, 0.24f};  // asphalt
  if (shape == "box" && name.find("house") != std::string::npos) return {0.86f, 0.78f, 0.62f};
  if (shape == "mesh" || name.find("barrier") != std::string::npos) return {0.72f, 0.72f, 0.70f};  // concrete
  if (shape == "cylinder") return {0.60f, 0.62f, 0.66f};
  return {0.80f, 0.74f, 0.64f};
}

/// the 12 triangles of a box [lo, hi], outward faces
void boxTriangles(const V3& lo, const V3& hi, std::vector<V3>& v, std::vector<Tri>& t) {
  uint32_t b = static_cast<uint32_t>(v.size());
  for (int i = 0; i < 8; ++i) v.push_back({i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]});
  const uint32_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (auto& tri : f) t.push_back({b + tri[0], b + tri[1], b + tri[2]});
}

}  // namespace

// --- the scene -----------------------------------------------------------------

struct Scene::Impl {
  RTCDevice device{nullptr};
  RTCScene top{nullptr};       // the static world's instance and one instance per car
  RTCScene world{nullptr};     // the static world, built once (a commit of top leaves it alone)
  std::vector<RTCScene> cars;  // one body per vehicle model, instanced per vehicle
  std::vector<Object> objects;
  std::vector<VehicleShape> shapes;
  std::vector<unsigned> instance_geom;  // vehicle index -> its instance's geomID
  std::vector<int32_t> geom_vehicle;    // geomID -> vehicle index (-1: static)
  std::vector<Pose> poses;
  std::vector<std::array<float, 12>> transforms;  // what each instance was last given
  world::Description built;                       // the description it was built from
  int64_t state_ns{-1};
  int builds{0};
  uint64_t generation{0};          // the process's number of the last build (0: none)
  mutable std::shared_mutex lock;  // casts share it; describe and update hold it alone

  Impl() {
    device = rtcNewDevice("threads=1,set_affinity=0");
    if (!device) throw Error("scene: Embree could not start (rtcNewDevice failed)");
  }
  ~Impl() {
    clear();
    rtcReleaseDevice(device);
  }
  void clear() {
    if (top) rtcReleaseScene(top);
    if (world) rtcReleaseScene(world);
    for (RTCScene c : cars) rtcReleaseScene(c);
    cars.clear();
    top = world = nullptr;
    objects.clear();
    shapes.clear();
    instance_geom.clear();
    geom_vehicle.clear();
    poses.clear();
    transforms.clear();
    state_ns = -1;
  }

  unsigned addMesh(RTCScene scene, const std::vector<V3>& v, const std::vector<Tri>& t) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), v.size()));
    for (size_t i = 0; i < v.size(); ++i)
      for (int k = 0; k < 3; ++k) vb[3 * i + k] = v[i][k];
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), t.size()));
    for (size_t i = 0; i < t.size(); ++i)
      for (int k = 0; k < 3; ++k) ib[3 * i + k] = t[i][k];
    rtcCommitGeometry(g);
    unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    return id;
  }

  /// sets instance i to poses[i]; false when Embree's (float) transform stays the same
  bool placeInstance(size_t i) {
    const Pose& p = poses[i];
    // column-major 3x4: rotation columns, then translation
    double xx = p.qx * p.qx, yy = p.qy * p.qy, zz = p.qz * p.qz, xy = p.qx * p.qy, xz = p.qx * p.qz, yz = p.qy * p.qz,
           wx = p.qw * p.qx, wy = p.qw * p.qy, wz = p.qw * p.qz;
    std::array<float, 12> m = {static_cast<float>(1 - 2 * (yy + zz)),
                               static_cast<float>(2 * (xy + wz)),
                               static_cast<float>(2 * (xz - wy)),
                               static_cast<float>(2 * (xy - wz)),
                               static_cast<float>(1 - 2 * (xx + zz)),
                               static_cast<float>(2 * (yz + wx)),
                               static_cast<float>(2 * (xz + wy)),
                               static_cast<float>(2 * (yz - wx)),
                               static_cast<float>(1 - 2 * (xx + yy)),
                               static_cast<float>(p.p.x),
                               static_cast<float>(p.p.y),
                               static_cast<float>(p.p.z)};
    if (transforms.size() <= i)
      transforms.resize(i + 1, {});
    else if (transforms[i] == m)
      return false;
    transforms[i] = m;
    RTCGeometry g = rtcGetGeometry(top, instance_geom[i]);
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m.data());
    rtcCommitGeometry(g);
    return true;
  }
};

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::~Scene() = default;

std::shared_ptr<Scene> Scene::of(uint64_t host) {
  // the hosts' scenes while a sensor of theirs holds them (never destroyed itself: sensors of
  // plugin libraries that stay mapped may ask until exit)
  static auto* m = new std::mutex;
  static auto* scenes = new std::map<uint64_t, std::weak_ptr<Scene>>;
  std::lock_guard<std::mutex> l(*m);
  for (auto it = scenes->begin(); it != scenes->end();)  // the scenes of hosts gone
    it = it->second.expired() ? scenes->erase(it) : std::next(it);
  if (auto s = (*scenes)[host].lock()) return s;
  auto s = std::make_shared<Scene>();
  (*scenes)[host] = s;
  return s;
}

void Scene::describe(const world::Description& d) {
  auto& m = *impl_;
  std::unique_lock lock(m.lock);
  if (m.top && m.built == d) return;
  m.clear();
  m.built = d;
  ++m.builds;
  static std::atomic<uint64_t> generations{0};
  m.generation = ++generations;
  m.top = rtcNewScene(m.device);
  rtcSetSceneFlags(m.top, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  // medium: for a top scene of a few instances it builds in half the time low takes (measured)
  rtcSetSceneBuildQuality(m.top, RTC_BUILD_QUALITY_MEDIUM);

  // the ground: a square of the drawn size
  float g = static_cast<float>(d.ground_size) / 2;
  Object ground{"ground",
                "ground",
                defaultColor("ground", ""),
                true,
                {{-g, -g, 0}, {g, -g, 0}, {g, g, 0}, {-g, g, 0}},
                {{0, 1, 2}, {0, 2, 3}}};
  m.objects.push_back(ground);
  if (const world::Road* r = d.ring()) {
    // the ring road's paint: an annulus of its width around the centre line
    double radius = r->radius, w = r->width;
    Object ring{"ring", "ring", defaultColor("ring", ""), false, {}, {}};
    const int n = 128;
    for (int i = 0; i <= n; ++i) {
      double a = 2 * M_PI * i / n;
      for (double rr : {radius - w / 2, radius + w / 2})
        ring.vertices.push_back({static_cast<float>(rr * std::cos(a)), static_cast<float>(rr * std::sin(a)), 0.01f});
    }
    for (uint32_t i = 0; i < n; ++i)
      ring.triangles.push_back({2 * i, 2 * i + 1, 2 * i + 3}), ring.triangles.push_back({2 * i, 2 * i + 3, 2 * i + 2});
    m.objects.push_back(std::move(ring));
  }
  for (const world::Object& o : d.objects) {
    Object ob;
    ob.name = o.name;
    ob.shape = o.shape;
    ob.collides = o.collides;
    ob.color = o.color[0] >= 0 ? o.color : defaultColor(ob.shape, ob.name);
    const auto& size = o.size;
    Pose pose = Pose::of(o.pose);
    std::vector<V3> local;
    if (ob.shape == "box") {
      boxTriangles({static_cast<float>(-size.x / 2), static_cast<float>(-size.y / 2), static_cast<float>(-size.z / 2)},
                   {static_cast<float>(size.x / 2), static_cast<float>(size.y / 2), static_cast<float>(size.z / 2)},
                   local, ob.triangles);
    } else if (ob.shape == "patch") {
      float hx = static_cast<float>(size.x / 2), hy = static_cast<float>(size.y / 2);
      local = {{-hx, -hy, 0.02f}, {hx, -hy, 0.02f}, {hx, hy, 0.02f}, {-hx, hy, 0.02f}};
      ob.triangles = {{0, 1, 2}, {0, 2, 3}};
    } else if (ob.shape == "cylinder") {
      // 32 segments: within r(1 - cos(pi/32)) of the true surface
      const int n = 32;
      float r = static_cast<float>(size.x), h = static_cast<float>(size.z / 2);
      for (int i = 0; i < n; ++i) {
        float a = static_cast<float>(2 * M_PI * i / n);
        local.push_back({r * std::cos(a), r * std::sin(a), -h});
        local.push_back({r * std::cos(a), r * std::sin(a), h});
      }
      local.push_back({0, 0, -h});
      local.push_back({0, 0, h});
      for (uint32_t i = 0; i < n; ++i) {
        uint32_t a = 2 * i, b = 2 * ((i + 1) % n), lo = 2 * n, hi = 2 * n + 1;
        ob.triangles.push_back({a, b, a + 1});
        ob.triangles.push_back({b, b + 1, a + 1});
        ob.triangles.push_back({lo, b, a});
        ob.triangles.push_back({hi, a + 1, b + 1});
      }
    } else if (ob.shape == "mesh") {
      for (const auto& v : o.vertices)
        local.push_back({static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
      for (const auto& t : o.triangles)
        if (t[0] < local.size() && t[1] < local.size() && t[2] < local.size()) ob.triangles.push_back(t);
    } else {
      continue;  // a shape this scene does not know
    }
    for (auto& v : local) {
      Vec3 w = pose.apply({v[0], v[1], v[2]});
      ob.vertices.push_back({static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(w.z)});
    }
    m.objects.push_back(std::move(ob));
  }
  // the static world in a scene of its own, committed once and instanced in the top scene:
  // moving the cars rebuilds a tree of a few instances, not of every triangle of the world
  m.world = rtcNewScene(m.device);
  rtcSetSceneFlags(m.world, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  for (auto& ob : m.objects) {
    if (!ob.collides || ob.triangles.empty()) continue;
    m.addMesh(m.world, ob.vertices, ob.triangles);
  }
  rtcCommitScene(m.world);
  {
    RTCGeometry inst = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, m.world);
    rtcSetGeometryTimeStepCount(inst, 1);
    const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
    rtcCommitGeometry(inst);
    unsigned id = rtcAttachGeometry(m.top, inst);
    rtcReleaseGeometry(inst);
    if (m.geom_vehicle.size() <= id) m.geom_vehicle.resize(id + 1, -1);
  }
  // the cars: one body scene per model, instanced once per vehicle
  static const std::array<float, 3> kCarColors[] = {{0.80f, 0.10f, 0.10f}, {0.10f, 0.30f, 0.80f},
                                                    {0.95f, 0.75f, 0.10f}, {0.15f, 0.60f, 0.20f},
                                                    {0.55f, 0.20f, 0.65f}, {0.95f, 0.45f, 0.10f}};
  for (VehicleShape& s : road::layoutOf(d).vehicles) {
    s.color = kCarColors[m.shapes.size() % 6];
    m.shapes.push_back(std::move(s));
  }
  for (size_t k = 0; k < d.models.size(); ++k) {
    RTCScene car = rtcNewScene(m.device);
    // the own-car filter runs on hits inside the instanced scene: it needs the flag too
    rtcSetSceneFlags(car, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    const world::Model& md = d.models[k];
    std::vector<V3> v;
    std::vector<Tri> t;
    boxTriangles(
        {static_cast<float>(md.body_min.x), static_cast<float>(md.body_min.y), static_cast<float>(md.body_min.z)},
        {static_cast<float>(md.body_max.x), static_cast<float>(md.body_max.y), static_cast<float>(md.body_max.z)}, v,
        t);
    m.addMesh(car, v, t);
    rtcCommitScene(car);
    m.cars.push_back(car);
  }
  for (size_t i = 0; i < m.shapes.size(); ++i) {
    RTCGeometry inst = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, m.cars[m.shapes[i].model]);
    rtcSetGeometryTimeStepCount(inst, 1);
    unsigned id = rtcAttachGeometry(m.top, inst);
    rtcReleaseGeometry(inst);
    m.instance_geom.push_back(id);
    if (m.geom_vehicle.size() <= id) m.geom_vehicle.resize(id + 1, -1);
    m.geom_vehicle[id] = static_cast<int32_t>(i);
    // parked far below the ground until a state places it
    m.poses.push_back(Pose{{0, 0, -1.0e4}});
    m.placeInstance(i);
  }
  rtcCommitScene(m.top);
}

bool Scene::described() const {
  std::shared_lock lock(impl_->lock);
  return impl_->top != nullptr;
}

void Scene::update(const msg::gazebo_msgs::ModelStates& state, int64_t sim_ns) {
  auto& m = *impl_;
  // the same stamp again is this tick's state, placed already; an older one (a bag played again
  // from its start, a host of plugins before API 1.4 sharing scene 0 with another) is placed
  {
    std::shared_lock lock(m.lock);
    if (!m.top || sim_ns == m.state_ns) return;
  }
  std::unique_lock lock(m.lock);
  if (!m.top || sim_ns == m.state_ns) return;
  size_t n = std::min<size_t>({state.name.size(), state.pose.size()});
  bool moved = false;
  for (size_t k = 0; k < n; ++k) {
    // /world/state lists the vehicles in the description's order; match by name all the same
    size_t i = k < m.shapes.size() && state.name[k].view() == m.shapes[k].robot ? k : m.shapes.size();
    if (i == m.shapes.size())
      for (size_t j = 0; j < m.shapes.size(); ++j)
        if (state.name[k].view() == m.shapes[j].robot) i = j;
    if (i == m.shapes.size()) continue;
    const auto& p = state.pose[k];
    Pose now{
        {p.position.x, p.position.y, p.position.z}, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
    m.poses[i] = now;
    moved |= m.placeInstance(i);  // a car at rest (to float precision) keeps its instance
  }
  // a commit rebuilds the tree of instances (some 15 us): only when a car moved
  if (moved) rtcCommitScene(m.top);
  m.state_ns = sim_ns;
}

int64_t Scene::stateTime() const {
  std::shared_lock lock(impl_->lock);
  return impl_->state_ns;
}

int Scene::vehicle(std::string_view robot) const {
  std::shared_lock lock(impl_->lock);
  for (size_t i = 0; i < impl_->shapes.size(); ++i)
    if (impl_->shapes[i].robot == robot) return static_cast<int>(i);
  return -1;
}

size_t Scene::vehicles() const {
  std::shared_lock lock(impl_->lock);
  return impl_->shapes.size();
}

Pose Scene::vehiclePose(int index) const {
  std::shared_lock lock(impl_->lock);
  if (index < 0 || static_cast<size_t>(index) >= impl_->poses.size()) return {};
  return impl_->poses[static_cast<size_t>(index)];
}

const std::vector<Object>& Scene::objects() const {
  return impl_->objects;
}
const std::vector<VehicleShape>& Scene::vehicleShapes() const {
  return impl_->shapes;
}
int Scene::builds() const {
  return impl_->builds;
}
uint64_t Scene::generation() const {
  return impl_->generation;
}

namespace {
/// an intersect context that knows which instance to pass through
struct SkipContext {
  RTCIntersectContext base;
  unsigned skip_geom;
};

void skipOwn(const RTCFilterFunctionNArguments* a) {
  const auto* ctx = reinterpret_cast<const SkipContext*>(a->context);
  for (unsigned i = 0; i < a->N; ++i)
    if (a->valid[i] != 0 && RTCHitN_instID(a->hit, a->N, i, 0) == ctx->skip_geom) a->valid[i] = 0;
}
}  // namespace

namespace {
/// one packet of up to 16 rays, each with its own origin (`same_origin`: all from origins[0..2])
void castPacket(RTCScene top, RTCIntersectContext* ctx, const std::vector<int32_t>& geom_vehicle, const float* origins,
                bool same_origin, const float* dirs, size_t cnt, float tmin, float tmax, float* t, int32_t* what) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  for (size_t k = 0; k < 16; ++k) {
    size_t i = std::min(k, cnt - 1);  // lanes past the end repeat the last ray, masked off
    size_t o = same_origin ? 0 : 3 * i;
    valid[k] = k < cnt ? -1 : 0;
    rh.ray.org_x[k] = origins[o];
    rh.ray.org_y[k] = origins[o + 1];
    rh.ray.org_z[k] = origins[o + 2];
    rh.ray.dir_x[k] = dirs[3 * i];
    rh.ray.dir_y[k] = dirs[3 * i + 1];
    rh.ray.dir_z[k] = dirs[3 * i + 2];
    rh.ray.tnear[k] = tmin;
    rh.ray.tfar[k] = tmax;
    rh.ray.time[k] = 0;
    rh.ray.mask[k] = 0xFFFFFFFFu;
    rh.ray.id[k] = static_cast<unsigned>(k);
    rh.ray.flags[k] = 0;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, top, ctx, &rh);
  for (size_t k = 0; k < cnt; ++k) {
    bool hit = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    t[k] = hit ? rh.ray.tfar[k] : kInf;
    if (what) {
      unsigned inst = rh.hit.instID[0][k];
      if (!hit)
        what[k] = static_cast<int32_t>(HitKind::kNothing);
      else if (inst != RTC_INVALID_GEOMETRY_ID && inst < geom_vehicle.size())
        what[k] = geom_vehicle[inst];
      else
        what[k] = static_cast<int32_t>(HitKind::kStatic);
    }
  }
}
}  // namespace

void Scene::cast(const Vec3& origin, const float* dirs, size_t n, float tmin, float tmax, int skip, float* t,
                 int32_t* what) const {
  const float o[3] = {static_cast<float>(origin.x), static_cast<float>(origin.y), static_cast<float>(origin.z)};
  castAll(o, true, dirs, n, tmin, tmax, skip, t, what);
}

void Scene::cast(const float* origins, const float* dirs, size_t n, float tmin, float tmax, int skip, float* t,
                 int32_t* what) const {
  castAll(origins, false, dirs, n, tmin, tmax, skip, t, what);
}

void Scene::castAll(const float* origins, bool same_origin, const float* dirs, size_t n, float tmin, float tmax,
                    int skip, float* t, int32_t* what) const {
  auto& m = *impl_;
  // one lock and one context for every packet of the call
  std::shared_lock lock(m.lock);
  if (!m.top) {
    for (size_t i = 0; i < n; ++i) {
      t[i] = std::numeric_limits<float>::infinity();
      if (what) what[i] = static_cast<int32_t>(HitKind::kNothing);
    }
    return;
  }
  // Embree wants denormals flushed in the casting thread, for the cast only: the thread's
  // mode as it was afterwards (left set, the physics and controllers that ran on the thread
  // after a cast ran with denormals flushed, so a run's numbers could hang on which thread
  // had cast before)
  struct FlushDenormals {
    unsigned saved = _mm_getcsr();
    FlushDenormals() { _mm_setcsr(saved | _MM_FLUSH_ZERO_ON | _MM_DENORMALS_ZERO_ON); }
    ~FlushDenormals() { _mm_setcsr(saved); }
  } flush;
  SkipContext ctx{};
  rtcInitIntersectContext(&ctx.base);
  ctx.skip_geom = skip >= 0 && static_cast<size_t>(skip) < m.instance_geom.size()
                      ? m.instance_geom[static_cast<size_t>(skip)]
                      : RTC_INVALID_GEOMETRY_ID;
  if (ctx.skip_geom != RTC_INVALID_GEOMETRY_ID) ctx.base.filter = &skipOwn;
  for (size_t b = 0; b < n; b += 16) {
    size_t cnt = std::min<size_t>(16, n - b);
    castPacket(m.top, &ctx.base, m.geom_vehicle, same_origin ? origins : origins + 3 * b, same_origin, dirs + 3 * b,
               cnt, tmin, tmax, t + b, what ? what + b : nullptr);
  }
}

// --- the feed ------------------------------------------------------------------

namespace {
/// a lock held for microseconds: waiters spin (yielding now and then) instead of sleeping
class SpinLock {
 public:
  void lock() {
    for (unsigned polls = 1; flag_.exchange(true, std::memory_order_acquire); ++polls) {
      while (flag_.load(std::memory_order_relaxed)) {
        _mm_pause();
        if ((++polls & 1023) == 0) std::this_thread::yield();
      }
    }
  }
  void unlock() { flag_.store(false, std::memory_order_release); }

 private:
  std::atomic<bool> flag_{false};
};
}  // namespace

Feed::Feed(sdk::Context& ctx)
    : description_(ctx.subscribe<msg::catsim_msgs::WorldDescription>("/world/description")),
      state_(ctx.subscribe<msg::gazebo_msgs::ModelStates>("/world/state")),
      scene_(Scene::of(ctx.hostId())) {}

bool Feed::sync() {
  Scene& s = *scene_;
  // sensors of one host share their subscriptions (shared: true in their manifests): the
  // first to sync in a tick takes the news, and the others, maybe on other threads, wait for it
  // for it (an update takes some 20 us: they spin rather than sleep and pay a wake-up)
  static SpinLock taking;
  std::lock_guard<SpinLock> hold(taking);
  if (auto d = description_.takeLatest()) s.describe(world::read(*d));
  if (!s.described()) return false;
  if (auto st = state_.takeLatest()) {
    s.update(*st, st.info().hasSimTime() ? st.info().sim_time_ns : s.stateTime() + 1);
    have_state_ = true;
  }
  return have_state_ || s.stateTime() >= 0;
}

}  // namespace catsim::scene
