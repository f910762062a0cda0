// The Bullet car: a btRaycastVehicle per scenario car on the world's static bodies.
#include "sim.hpp"

#include <catsim/error.hpp>

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace catsim::physics {

namespace {

constexpr double kGravity = 9.8;

btQuaternion rpy(const Pose& p) {
  btQuaternion q;
  q.setEulerZYX(p.yaw, p.pitch, p.roll);
  return q;
}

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
