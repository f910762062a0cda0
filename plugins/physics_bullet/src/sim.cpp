#include "sim.hpp"

#include <catsim/error.hpp>
#include <catsim/files.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/strings.hpp>
#include <catsim/yaml.hpp>

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>
#include <btBulletDynamicsCommon.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace catsim::physics {

namespace {

constexpr double kGravity = 9.8;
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

btQuaternion rpy(const Pose& p) {
  btQuaternion q;
  q.setEulerZYX(p.yaw, p.pitch, p.roll);
  return q;
}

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

namespace {

/// wheel rays that skip the car's own chassis (the stock caster starts inside it)
class SkipSelfRaycaster : public btVehicleRaycaster {
 public:
  SkipSelfRaycaster(btDynamicsWorld* w, const btCollisionObject* self) : world_(w), self_(self) {}
  void* castRay(const btVector3& from, const btVector3& to, btVehicleRaycasterResult& result) override {
    struct Cb : btCollisionWorld::ClosestRayResultCallback {
      const btCollisionObject* self;
      Cb(const btVector3& a, const btVector3& b, const btCollisionObject* s)
          : ClosestRayResultCallback(a, b), self(s) {}
      bool needsCollision(btBroadphaseProxy* proxy) const override {
        return proxy->m_clientObject != self && ClosestRayResultCallback::needsCollision(proxy);
      }
    } cb(from, to, self_);
    world_->rayTest(from, to, cb);
    if (!cb.hasHit()) return nullptr;
    const btRigidBody* body = btRigidBody::upcast(cb.m_collisionObject);
    if (!body || !body->hasContactResponse()) return nullptr;
    result.m_hitPointInWorld = cb.m_hitPointWorld;
    result.m_hitNormalInWorld = cb.m_hitNormalWorld.normalized();
    result.m_distFraction = cb.m_closestHitFraction;
    return const_cast<btRigidBody*>(body);
  }

 private:
  btDynamicsWorld* world_;
  const btCollisionObject* self_;
};

struct Car {
  std::string name;
  std::unique_ptr<btConvexHullShape> shape;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<SkipSelfRaycaster> caster;
  std::unique_ptr<btRaycastVehicle> vehicle;
  double set_speed = 0, set_steer = 0, steer = 0;
};

struct BulletWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btRaycastVehicle::btVehicleTuning tuning;
  std::unique_ptr<btBoxShape> chassis_box;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<std::unique_ptr<btDefaultMotionState>> static_motions;
  std::vector<std::string> static_names;  // user index -1 - i
  std::vector<std::unique_ptr<Car>> cars;
  std::set<std::pair<const void*, const void*>> touching;
  std::vector<Contact> fresh;

  std::string nameOf(const btCollisionObject* o) const {
    int idx = o->getUserIndex();
    if (idx >= 0) return cars[static_cast<size_t>(idx)]->name;
    return static_names[static_cast<size_t>(-1 - idx)];
  }

  void addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& t, const std::string& name,
                 double friction) {
    auto ms = std::make_unique<btDefaultMotionState>(t);
    btRigidBody::btRigidBodyConstructionInfo info(0, ms.get(), shape.get());
    info.m_friction = friction;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(-1 - static_cast<int>(static_names.size()));
    static_names.push_back(name);
    world.addRigidBody(body.get());
    shapes.push_back(std::move(shape));
    static_motions.push_back(std::move(ms));
    statics.push_back(std::move(body));
  }
};

class BulletSim final : public Sim {
 public:
  BulletSim(const WorldDesc& w, CarSpec car, DriveSpec drive);
  ~BulletSim() override;
  int addCar(const std::string& name, const Pose& pose, double speed) override;
  [[nodiscard]] std::string overlap(int car) const override;
  void command(int car, double speed, double steer) override;
  void step(double dt) override;
  [[nodiscard]] CarState state(int car) const override;
  [[nodiscard]] double steerAngle(int car) const override;
  [[nodiscard]] size_t cars() const override { return impl_->cars.size(); }
  [[nodiscard]] const std::string& carName(int car) const override {
    return impl_->cars[static_cast<size_t>(car)]->name;
  }
  [[nodiscard]] const std::vector<Contact>& newContacts() const override { return impl_->fresh; }

 private:
  using Impl = BulletWorld;
  std::unique_ptr<Impl> impl_;
};

BulletSim::BulletSim(const WorldDesc& w, CarSpec car, DriveSpec drive)
    : Sim(std::move(car), drive), impl_(std::make_unique<Impl>()) {
  auto& s = *impl_;
  s.world.setGravity(btVector3(0, 0, -kGravity));
  btTransform id;
  id.setIdentity();
  s.addStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), id, "ground", w.ground_friction);
  for (auto& o : w.objects) {
    if (o.shape == "patch") continue;  // drawn only: flat asphalt on the ground plane
    btTransform t(rpy(o.pose), btVector3(o.pose.x, o.pose.y, o.pose.z));
    std::unique_ptr<btCollisionShape> shape;
    if (o.shape == "box") {
      shape = std::make_unique<btBoxShape>(btVector3(o.size[0] / 2, o.size[1] / 2, o.size[2] / 2));
    } else if (o.shape == "cylinder") {
      shape = std::make_unique<btCylinderShapeZ>(btVector3(o.size[0], o.size[0], o.size[2] / 2));
    } else {
      auto mesh = std::make_unique<btTriangleMesh>();
      for (auto& tri : o.triangles) {
        auto v = [&](int i) {
          auto& p = o.vertices[static_cast<size_t>(i)];
          return btVector3(p[0], p[1], p[2]);
        };
        mesh->addTriangle(v(tri[0]), v(tri[1]), v(tri[2]));
      }
      shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
      s.meshes.push_back(std::move(mesh));
    }
    s.addStatic(std::move(shape), t, o.name, o.friction);
  }
  s.chassis_box = std::make_unique<btBoxShape>(btVector3(car_.length / 2, car_.width / 2, 0.55));
  s.tuning.m_suspensionStiffness = car_.suspension_stiffness;
  s.tuning.m_suspensionCompression = car_.suspension_compression;
  s.tuning.m_suspensionDamping = car_.suspension_relaxation;
  s.tuning.m_maxSuspensionTravelCm = 30;
  s.tuning.m_frictionSlip = car_.tyre_friction;
  s.tuning.m_maxSuspensionForce = car_.max_suspension_force;
}

BulletSim::~BulletSim() {
  auto& s = *impl_;
  for (auto& c : s.cars) {
    s.world.removeAction(c->vehicle.get());
    s.world.removeRigidBody(c->body.get());
  }
  for (auto& b : s.statics) s.world.removeRigidBody(b.get());
}

int BulletSim::addCar(const std::string& name, const Pose& pose, double speed) {
  auto& s = *impl_;
  auto c = std::make_unique<Car>();
  c->name = name;
  // the body box, from 0.40 m to 1.50 m above the ground, around a centre of mass at
  // cog_height: a convex hull of its corners (a compound shape costs more per contact)
  c->shape = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < 8; ++i)
    c->shape->addPoint(btVector3((i & 1 ? 0.5 : -0.5) * car_.length, (i & 2 ? 0.5 : -0.5) * car_.width,
                                 (i & 4 ? car_.model.body_max.z : car_.model.body_min.z) - car_.cog_height),
                       i == 7);
  c->shape->setMargin(0.02);
  btQuaternion q = rpy(pose);
  btTransform start(q, btVector3(pose.x, pose.y, pose.z) + quatRotate(q, btVector3(0, 0, car_.cog_height)));
  c->motion = std::make_unique<btDefaultMotionState>(start);
  btVector3 inertia(car_.inertia[0], car_.inertia[1], car_.inertia[2]);
  btRigidBody::btRigidBodyConstructionInfo info(car_.mass, c->motion.get(), c->shape.get(), inertia);
  c->body = std::make_unique<btRigidBody>(info);
  c->body->setActivationState(DISABLE_DEACTIVATION);
  c->body->setUserIndex(static_cast<int>(s.cars.size()));
  c->body->setLinearVelocity(quatRotate(q, btVector3(speed, 0, 0)));
  s.world.addRigidBody(c->body.get());
  c->caster = std::make_unique<SkipSelfRaycaster>(&s.world, c->body.get());
  c->vehicle = std::make_unique<btRaycastVehicle>(s.tuning, c->body.get(), c->caster.get());
  c->vehicle->setCoordinateSystem(1, 2, 0);  // right = y, up = z, forward = x
  // wheel centres at the wheel radius above ground when the springs carry the car
  double sag = kGravity / (4 * car_.suspension_stiffness);
  double connect_z = (car_.wheel_radius - car_.cog_height) + (car_.suspension_rest - sag);
  const btVector3 down(0, 0, -1), axle(0, -1, 0);
  for (int i = 0; i < 4; ++i) {
    bool front = i < 2;
    double half_track = (front ? car_.front_track : car_.rear_track) / 2;
    btVector3 at((front ? 1 : -1) * car_.wheelbase / 2, (i % 2 == 0 ? 1 : -1) * half_track, connect_z);
    auto& wi = c->vehicle->addWheel(at, down, axle, car_.suspension_rest, car_.wheel_radius, s.tuning, front);
    wi.m_rollInfluence = car_.roll_influence;
    wi.m_wheelsDampingRelaxation = car_.suspension_relaxation;
    wi.m_wheelsDampingCompression = car_.suspension_compression;
  }
  for (int i = 0; i < 4; ++i) c->vehicle->updateWheelTransform(i, true);
  s.world.addAction(c->vehicle.get());
  s.cars.push_back(std::move(c));
  return static_cast<int>(s.cars.size() - 1);
}

std::string BulletSim::overlap(int car) const {
  auto& s = *impl_;
  struct Cb : btCollisionWorld::ContactResultCallback {
    const Impl* impl;
    std::string hit;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      if (cp.getDistance() < -0.01 && hit.empty()) {
        const btCollisionObject* other =
            a->getCollisionObject()->getUserIndex() == car_index ? b->getCollisionObject() : a->getCollisionObject();
        hit = impl->nameOf(other);
      }
      return 0;
    }
    int car_index = 0;
  } cb;
  cb.impl = impl_.get();
  cb.car_index = car;
  s.world.contactTest(s.cars[static_cast<size_t>(car)]->body.get(), cb);
  return cb.hit;
}

void BulletSim::command(int car, double speed, double steer) {
  auto& c = *impl_->cars[static_cast<size_t>(car)];
  c.set_speed = speed;
  c.set_steer = std::clamp(steer, -car_.max_steer, car_.max_steer);
}

void BulletSim::step(double dt) {
  auto& s = *impl_;
  for (auto& cp : s.cars) {
    Car& c = *cp;
    btRaycastVehicle& v = *c.vehicle;
    // steering: at once, or at most steer_rate rad/s; Ackermann split between the front wheels
    if (drive_.steer_rate > 0) {
      double d = std::clamp(c.set_steer - c.steer, -drive_.steer_rate * dt, drive_.steer_rate * dt);
      c.steer += d;
    } else {
      c.steer = c.set_steer;
    }
    auto lr = ackermann(c.steer, car_.wheelbase, car_.front_track);
    // left wheel is the inner one in a left (positive) turn
    v.setSteeringValue(c.steer >= 0 ? lr[0] : lr[1], 0);
    v.setSteeringValue(c.steer >= 0 ? lr[1] : lr[0], 1);

    // speed loop: first order toward the set-point within the acceleration and braking limits
    const btTransform& tf = c.body->getCenterOfMassTransform();
    btVector3 fwd = tf.getBasis().getColumn(0);
    double speed = c.body->getLinearVelocity().dot(fwd);
    double target = c.set_speed * drive_.speed_gain;
    double a = std::clamp((target - speed) / drive_.tau, -drive_.max_decel, drive_.max_accel);
    double resist = car_.rolling_resistance * car_.mass * kGravity * std::tanh(speed / 0.1) +
                    0.5 * 1.2 * car_.drag_area * speed * std::abs(speed);
    c.body->applyCentralForce(-fwd * resist);
    double force = car_.mass * a + resist;  // the controller knows the car's resistance
    for (int i = 0; i < 4; ++i) {
      v.applyEngineForce(0, i);
      v.setBrake(0, i);
    }
    bool holding = std::abs(target) < 0.01 && std::abs(speed) < 0.3;
    if (holding) {
      for (int i = 0; i < 4; ++i) v.setBrake(5000 * dt, i);  // Bullet's brake is an impulse per step
    } else if (force * speed >= 0 || std::abs(speed) < 0.1) {
      // traction: the rear wheels drive, within the engine's power
      double limit = drive_.max_power / std::max(std::abs(speed), 1.0);
      force = std::clamp(force, -limit, limit);
      v.applyEngineForce(force / 2, 2);
      v.applyEngineForce(force / 2, 3);
    } else {
      // braking: all four wheels
      for (int i = 0; i < 4; ++i) v.applyEngineForce(force / 4, i);
    }
  }
  s.world.stepSimulation(dt, 0);

  // contacts that began this step
  s.fresh.clear();
  std::set<std::pair<const void*, const void*>> now;
  int n = s.dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    btPersistentManifold* m = s.dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    if (a->getUserIndex() < 0 && b->getUserIndex() < 0) continue;
    double impulse = 0;
    bool touch = false;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      if (p.getDistance() < 0.01) {
        touch = true;
        impulse += p.getAppliedImpulse();
      }
    }
    if (!touch) continue;
    auto key = std::make_pair(static_cast<const void*>(std::min(a, b)), static_cast<const void*>(std::max(a, b)));
    now.insert(key);
    if (s.touching.count(key)) continue;
    for (auto [self, other] : {std::pair{a, b}, std::pair{b, a}})
      if (self->getUserIndex() >= 0) s.fresh.push_back({self->getUserIndex(), s.nameOf(other), impulse});
  }
  s.touching.swap(now);
}

CarState BulletSim::state(int car) const {
  const Car& c = *impl_->cars[static_cast<size_t>(car)];
  const btTransform& tf = c.body->getCenterOfMassTransform();
  btVector3 down = tf.getBasis() * btVector3(0, 0, -car_.cog_height);
  btVector3 p = tf.getOrigin() + down;
  btVector3 w = c.body->getAngularVelocity();
  btVector3 v = c.body->getLinearVelocity() + w.cross(down);
  btQuaternion q = tf.getRotation();
  btMatrix3x3 rt = tf.getBasis().transpose();
  btVector3 bv = rt * v, bw = rt * w;
  CarState st;
  st.position = {p.x(), p.y(), p.z()};
  st.orientation = {q.x(), q.y(), q.z(), q.w()};
  st.linear = {v.x(), v.y(), v.z()};
  st.angular = {w.x(), w.y(), w.z()};
  st.body_linear = {bv.x(), bv.y(), bv.z()};
  st.body_angular = {bw.x(), bw.y(), bw.z()};
  return st;
}

double BulletSim::steerAngle(int car) const {
  const Car& c = *impl_->cars[static_cast<size_t>(car)];
  return (c.vehicle->getSteeringValue(0) + c.vehicle->getSteeringValue(1)) / 2;
}

}  // namespace

std::unique_ptr<Sim> makeBulletSim(const WorldDesc& world, CarSpec car, DriveSpec drive) {
  return std::make_unique<BulletSim>(world, std::move(car), drive);
}

}  // namespace catsim::physics
