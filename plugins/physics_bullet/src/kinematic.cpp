// The kinematic car: the CAT Vehicle's drive on a point mass (the Bullet car's speed loop, its
// limits, resistance and power) and kinematic bicycle steering (the same wheelbase, lock and
// Ackermann split), on the flat ground plane; contacts by body overlap, reported and not
// resolved. Integrated in sub-steps of at most 10 ms, so a 0.1 s tick moves a car as ten
// 10 ms ticks do.
#include "sim.hpp"

#include <catsim/error.hpp>
#include <catsim/msg/text.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace catsim::physics {

namespace {

constexpr double kGravity = 9.8;   // as the Bullet world's
constexpr double kSubStep = 0.01;  // s: the longest integration step
constexpr size_t kPairwiseCars =
    8;  // up to this many cars the overlap test takes every pair (the 22-car ring: the sweep is 2 % faster)

struct Car {
  std::string name;
  double x = 0, y = 0;  // base_link on the ground, world frame
  double v = 0;         // forward speed of base_link, m/s
  double steer = 0, set_speed = 0, set_steer = 0;
  double yaw_rate = 0;  // of the last sub-step
  // the trigonometry of the steering, for `trig_steer` (it changes only when the steering does):
  // its tangent, the slip angle beta's cosine and sine
  double trig_steer = 0, tan_steer = 0, cos_beta = 1, sin_beta = 0;
  // the heading as the cosine and sine of yaw and of half of it (the quaternion's; cos_half >= 0,
  // yaw in [-pi, pi]): turned by a small angle's rotation each step, no angle kept
  double cos_yaw = 1, sin_yaw = 0, cos_half = 1, sin_half = 0;
  /// sets the heading to yaw
  void setYaw(double y) {
    y = std::remainder(y, 2 * M_PI);
    sin_half = std::sin(y / 2);
    cos_half = std::cos(y / 2);
    fromHalf();
  }
  /// turns the heading by 2 phi, given phi's cosine and sine
  void turn(double cos_phi, double sin_phi) {
    const double c = cos_half * cos_phi - sin_half * sin_phi, s = sin_half * cos_phi + cos_half * sin_phi;
    // back to unit length (rounding would otherwise add up over a long run), and to the
    // quaternion of yaw in [-pi, pi] (cos_half >= 0), as the angle's remainder gave
    const double k = (c < 0 ? -1.0 : 1.0) / std::sqrt(c * c + s * s);
    cos_half = c * k;
    sin_half = s * k;
    fromHalf();
  }

 private:
  void fromHalf() {
    cos_yaw = cos_half * cos_half - sin_half * sin_half;
    sin_yaw = 2 * sin_half * cos_half;
  }
};

/// a footprint on the ground: a rectangle (centre, yaw, half sizes) or a circle, over a height
struct Shape {
  double cx = 0, cy = 0, hx = 0, hy = 0;
  double co = 1, si = 0;  // the cosine and sine of its yaw
  bool circle = false;
  double r = 0;  // a circle's radius; a rectangle's half diagonal
  double z_min = 0, z_max = 0;

  /// a rectangle of half sizes hx, hy at yaw
  void rect(double yaw, double half_x, double half_y) { rect(std::cos(yaw), std::sin(yaw), half_x, half_y); }
  /// the same from the yaw's cosine and sine (and the half diagonal, when known)
  void rect(double cos_yaw, double sin_yaw, double half_x, double half_y, double half_diagonal = -1) {
    co = cos_yaw;
    si = sin_yaw;
    hx = half_x;
    hy = half_y;
    r = half_diagonal >= 0 ? half_diagonal : std::hypot(hx, hy);
  }
};

/// a world object's footprint, with its name (a car's is a bare Shape: made every step)
struct Footprint : Shape {
  std::string name;
};

/// do two rectangles overlap (separating axes: the four edge normals)?
bool rectsOverlap(const Shape& a, const Shape& b) {
  const double dx = b.cx - a.cx, dy = b.cy - a.cy;
  if (dx * dx + dy * dy > (a.r + b.r) * (a.r + b.r)) return false;  // their circles apart
  const double ax[2][2] = {{a.co, a.si}, {-a.si, a.co}}, bx[2][2] = {{b.co, b.si}, {-b.si, b.co}};
  auto separated = [&](const double* n) {
    double ra = a.hx * std::abs(n[0] * ax[0][0] + n[1] * ax[0][1]) + a.hy * std::abs(n[0] * ax[1][0] + n[1] * ax[1][1]);
    double rb = b.hx * std::abs(n[0] * bx[0][0] + n[1] * bx[0][1]) + b.hy * std::abs(n[0] * bx[1][0] + n[1] * bx[1][1]);
    return std::abs(dx * n[0] + dy * n[1]) > ra + rb;
  };
  return !(separated(ax[0]) || separated(ax[1]) || separated(bx[0]) || separated(bx[1]));
}

bool circleOverlaps(const Shape& box, const Shape& c) {
  const double dx = c.cx - box.cx, dy = c.cy - box.cy;
  const double lx = dx * box.co + dy * box.si, ly = -dx * box.si + dy * box.co;
  const double px = std::clamp(lx, -box.hx, box.hx), py = std::clamp(ly, -box.hy, box.hy);
  return (lx - px) * (lx - px) + (ly - py) * (ly - py) < c.r * c.r;
}

bool overlaps(const Shape& car, const Shape& other) {
  if (other.z_max < car.z_min || other.z_min > car.z_max) return false;
  return other.circle ? circleOverlaps(car, other) : rectsOverlap(car, other);
}

/// the rotation of a world object's roll, pitch, yaw applied to a point
std::array<double, 3> rotate(const Pose& p, const std::array<double, 3>& v) {
  const double cr = std::cos(p.roll), sr = std::sin(p.roll), cp = std::cos(p.pitch), sp = std::sin(p.pitch),
               cy = std::cos(p.yaw), sy = std::sin(p.yaw);
  // R = Rz(yaw) Ry(pitch) Rx(roll)
  return {cy * cp * v[0] + (cy * sp * sr - sy * cr) * v[1] + (cy * sp * cr + sy * sr) * v[2],
          sy * cp * v[0] + (sy * sp * sr + cy * cr) * v[1] + (sy * sp * cr - cy * sr) * v[2],
          -sp * v[0] + cp * sr * v[1] + cp * cr * v[2]};
}

class KinematicSim final : public Sim {
 public:
  KinematicSim(const WorldDesc& w, CarSpec car, DriveSpec drive)
      : Sim(std::move(car), drive), half_diagonal_(std::hypot(car_.length / 2, car_.width / 2)) {
    for (auto& o : w.objects) {
      if (o.shape == "patch") continue;  // drawn only
      Footprint f;
      f.name = o.name;
      // a world of flat ground: objects that stand on it, upright (a tilted box is its box's
      // footprint, a tilted cylinder is refused below)
      std::vector<std::array<double, 3>> corners;
      if (o.shape == "box") {
        for (int i = 0; i < 8; ++i)
          corners.push_back(
              {(i & 1 ? 0.5 : -0.5) * o.size[0], (i & 2 ? 0.5 : -0.5) * o.size[1], (i & 4 ? 0.5 : -0.5) * o.size[2]});
      } else if (o.shape == "cylinder") {
        if (std::abs(o.pose.roll) > 1e-6 || std::abs(o.pose.pitch) > 1e-6)
          throw Error("world " + w.name + ": cylinder '" + o.name +
                      "' is tilted; the kinematic model knows upright cylinders only (vehicle_model:=bullet)");
        f.circle = true;
        f.r = o.size[0];
        f.cx = o.pose.x;
        f.cy = o.pose.y;
        f.z_min = o.pose.z - o.size[2] / 2;
        f.z_max = o.pose.z + o.size[2] / 2;
        obstacles_.push_back(f);
        continue;
      } else {
        corners = o.vertices;
      }
      // the rectangle around the corners in the object's own yaw
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      Pose tilt = o.pose;
      tilt.yaw = 0;
      for (auto& c : corners) {
        auto p = rotate(tilt, c);
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
      }
      f.z_min = o.pose.z + lo[2];
      f.z_max = o.pose.z + hi[2];
      if (o.shape == "mesh" && f.z_max < 0.3)
        throw Error("world " + w.name + ": mesh '" + o.name + "' is terrain (its top at " + msg::formatDouble(f.z_max) +
                    " m): the kinematic model drives on the flat ground only (vehicle_model:=bullet)");
      const double cy = std::cos(o.pose.yaw), sy = std::sin(o.pose.yaw);
      const double mx = (lo[0] + hi[0]) / 2, my = (lo[1] + hi[1]) / 2;
      f.cx = o.pose.x + cy * mx - sy * my;
      f.cy = o.pose.y + sy * mx + cy * my;
      f.rect(o.pose.yaw, (hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2);
      obstacles_.push_back(f);
    }
  }

  int addCar(const std::string& name, const Pose& pose, double speed) override {
    Car c;
    c.name = name;
    c.x = pose.x;
    c.y = pose.y;
    c.setYaw(pose.yaw);
    c.v = speed;
    cars_.push_back(c);
    return static_cast<int>(cars_.size() - 1);
  }

  std::string overlap(int car) const override {
    Shape me = footprint(cars_[static_cast<size_t>(car)]);
    for (size_t i = 0; i < cars_.size(); ++i)
      if (static_cast<int>(i) != car && overlaps(me, footprint(cars_[i]))) return cars_[i].name;
    for (auto& o : obstacles_)
      if (overlaps(me, o)) return o.name;
    return "";
  }

  void command(int car, double speed, double steer) override {
    auto& c = cars_[static_cast<size_t>(car)];
    c.set_speed = speed;
    c.set_steer = std::clamp(steer, -car_.max_steer, car_.max_steer);
  }

  void step(double dt) override {
    beginStep(dt);
    for (size_t i = 0; i < cars_.size(); ++i) moveCar(static_cast<int>(i));
    endStep();
  }

  [[nodiscard]] bool movesCarsApart() const override { return true; }

  void beginStep(double dt) override {
    if (dt == sub_.dt) return;  // the host's tick, the same tick after tick
    sub_.n = std::max(1, static_cast<int>(std::ceil(dt / kSubStep - 1e-9)));
    sub_.h = dt / sub_.n;
    sub_.qn = std::pow(1 - sub_.h / drive_.tau, sub_.n);
    sub_.dt = dt;
  }

  void moveCar(int car) override {
    Car& c = cars_[static_cast<size_t>(car)];
    const SubSteps& s = sub_;
    const double dt = s.dt;
    if (drive_.steer_rate > 0) {
      for (int k = 0; k < s.n; ++k) advance(c, s.h);  // the steering moves within the tick
      return;
    }
    // the steering is set at once: the drive in sub-steps, the bicycle once over the tick at
    // the sub-steps' mean speed (the trigonometry once a car a tick)
    c.steer = c.set_steer;
    double distance = 0;
    if (!driveClosed(c, s.h, s.n, s.qn, distance))
      for (int k = 0; k < s.n; ++k) distance += drive(c, s.h) * s.h;
    bicycle(c, distance / dt, dt);
  }

  void endStep() override { contacts(); }

  [[nodiscard]] CarState state(int car) const override {
    const Car& c = cars_[static_cast<size_t>(car)];
    CarState s;
    s.position = {c.x, c.y, 0};
    s.orientation = {0, 0, c.sin_half, c.cos_half};
    // cos and sin of yaw + beta from those of each
    s.linear = {c.v * (c.cos_yaw * c.cos_beta - c.sin_yaw * c.sin_beta),
                c.v * (c.sin_yaw * c.cos_beta + c.cos_yaw * c.sin_beta), 0};
    s.angular = {0, 0, c.yaw_rate};
    s.body_linear = {c.v * c.cos_beta, c.v * c.sin_beta, 0};
    s.body_angular = {0, 0, c.yaw_rate};
    return s;
  }

  [[nodiscard]] double steerAngle(int car) const override {
    const Car& c = cars_[static_cast<size_t>(car)];
    return ackermannMean(c.steer == c.trig_steer ? c.tan_steer : std::tan(c.steer));
  }

  [[nodiscard]] size_t cars() const override { return cars_.size(); }
  [[nodiscard]] const std::string& carName(int car) const override { return cars_[static_cast<size_t>(car)].name; }
  [[nodiscard]] const std::vector<Contact>& newContacts() const override { return fresh_; }

 private:
  /// the step's dt in n sub-steps of h, and the speed error the n leave, (1 - h / tau)^n
  struct SubSteps {
    double dt = -1, h = 0, qn = 0;
    int n = 0;
  };

  /// one sub-step of h seconds with the steering rate-limited: the drive, then the bicycle
  void advance(Car& c, double h) const {
    c.steer += std::clamp(c.set_steer - c.steer, -drive_.steer_rate * h, drive_.steer_rate * h);
    const double before = c.v;
    drive(c, h);
    bicycle(c, (before + c.v) / 2, h);
  }

  /// the n sub-steps of drive() at once where no limit can act in them (the speed loop alone:
  /// the error to the set-point shrinks by 1 - h / tau a sub-step): the speed after them, and in
  /// `distance` how far they go; false (nothing changed) where a limit or the brakes' hold might
  bool driveClosed(Car& c, double h, int n, double qn, double& distance) const {
    const double target = c.set_speed * drive_.speed_gain;
    const double q = 1 - h / drive_.tau;
    if (std::abs(target) < 0.01 || !(q > 0 && q < 1)) return false;
    const double a0 = (target - c.v) / drive_.tau;  // the largest of the sub-steps' accelerations
    if (a0 > drive_.max_accel || a0 < -drive_.max_decel) return false;
    const double vn = target + (c.v - target) * qn;
    // the traction within the power in every sub-step: checked with the largest acceleration
    // and the largest speed together
    const double vmax = std::max(std::abs(c.v), std::abs(vn));
    const double limit = drive_.max_power / std::max(vmax, 1.0);
    if (car_.mass * std::abs(a0) + car_.rolling_resistance * car_.mass * kGravity +
            0.5 * 1.2 * car_.drag_area * vmax * vmax >
        limit)
      return false;
    // sum over the sub-steps of the mean of each one's speeds, times h
    distance = h * (n * target + (c.v - target) * (1 + q) * (1 - qn) / (2 * (1 - q)));
    c.v = vn;
    return true;
  }

  /// the drive over h seconds, as the Bullet car's speed loop; the speed's mean over them
  double drive(Car& c, double h) const {
    const double before = c.v;
    const double target = c.set_speed * drive_.speed_gain;
    if (std::abs(target) < 0.01 && std::abs(c.v) < 0.3) {
      c.v = 0;  // the brakes hold a car that is told to stand
      return before / 2;
    }
    double a = std::clamp((target - c.v) / drive_.tau, -drive_.max_decel, drive_.max_accel);
    // the speed loop knows the car's resistance, so it matters only where the traction it asks
    // for could pass the power's limit (most sub-steps it cannot: the resistance is bounded)
    const double limit = drive_.max_power / std::max(std::abs(c.v), 1.0);  // traction within the power
    const double drag = 0.5 * 1.2 * car_.drag_area * c.v * std::abs(c.v);
    if (std::abs(car_.mass * a) + car_.rolling_resistance * car_.mass * kGravity + std::abs(drag) > limit) {
      // rolling resistance turns with the speed's sign (tanh(v / 0.1): 1 from 2 m/s on, to 1e-17)
      const double sign = std::abs(c.v) > 2.0 ? (c.v > 0 ? 1.0 : -1.0) : std::tanh(c.v / 0.1);
      const double resist = car_.rolling_resistance * car_.mass * kGravity * sign + drag;
      double force = car_.mass * a + resist;
      if (force * c.v >= 0 || std::abs(c.v) < 0.1) force = std::clamp(force, -limit, limit);
      a = (force - resist) / car_.mass;
    }
    c.v += a * h;
    if ((before - target) * (c.v - target) < 0) c.v = target;  // reaches its set-point, never passes it
    return (before + c.v) / 2;
  }

  /// the kinematic bicycle about base_link, midway between the axles, at speed v for h seconds:
  /// it moves along the heading at the step's middle (yaw + beta + yaw_rate h / 2) and turns by
  /// yaw_rate h, both from one rotation of half that angle (one sine and cosine a step)
  void bicycle(Car& c, double v, double h) const {
    steering(c);
    c.yaw_rate = v * c.cos_beta * c.tan_steer / car_.wheelbase;
    const double phi = 0.5 * c.yaw_rate * h;
    const double cp = std::cos(phi), sp = std::sin(phi);
    // the middle heading without beta, then with it
    const double cm = c.cos_yaw * cp - c.sin_yaw * sp, sm = c.sin_yaw * cp + c.cos_yaw * sp;
    c.x += v * (cm * c.cos_beta - sm * c.sin_beta) * h;
    c.y += v * (sm * c.cos_beta + cm * c.sin_beta) * h;
    if (phi != 0) c.turn(cp, sp);
  }

  /// the steering's slip angle (tan beta = tan(steer) / 2) and the front wheels' mean (Ackermann)
  /// angle, when it changed: from the steering's tangent, with no other angle
  void steering(Car& c) const {
    if (c.steer == c.trig_steer) return;
    c.trig_steer = c.steer;
    c.tan_steer = std::tan(c.steer);
    const double tb = 0.5 * c.tan_steer;
    c.cos_beta = 1 / std::sqrt(1 + tb * tb);
    c.sin_beta = tb * c.cos_beta;
  }

  /// the mean of the Ackermann wheels' angles (ackermann() of sim.hpp) from the tangent of the
  /// centre angle: atan(a) + atan(b) = atan2(a + b, 1 - a b) for a, b > 0
  [[nodiscard]] double ackermannMean(double tan_centre) const {
    const double t = std::abs(tan_centre);
    if (t < 1e-9) return 0;
    const double r = car_.wheelbase / t, a = car_.wheelbase / (r - car_.front_track / 2),
                 b = car_.wheelbase / (r + car_.front_track / 2);
    // (beyond any real lock, r < track / 2 makes a < 0: the two angles as ackermann() has them)
    const double sum = a > 0 ? std::atan2(a + b, 1 - a * b) : std::atan(a) + std::atan(b);
    return (tan_centre > 0 ? 0.5 : -0.5) * sum;
  }

  [[nodiscard]] Shape footprint(const Car& c) const {
    Shape f;
    f.cx = c.x;
    f.cy = c.y;
    f.rect(c.cos_yaw, c.sin_yaw, car_.length / 2, car_.width / 2, half_diagonal_);
    f.z_min = car_.model.body_min.z;
    f.z_max = car_.model.body_max.z;
    return f;
  }

  /// overlaps that began this step: every pair of cars whose circles meet along the axis the
  /// cars spread most on (sweep and prune: the cars in the order of their circles' lower edge,
  /// the last step's order sorted again, which is linear as cars move little in a step), and
  /// every car against the world's objects. No allocation a step
  void contacts() {
    fresh_.clear();
    auto& fp = footprints_;
    fp.clear();
    for (auto& c : cars_) fp.push_back(footprint(c));
    auto& now = now_;  // car, car (a < b) or car, -1 - obstacle
    now.clear();
    const size_t n = fp.size();
    // a few cars: every pair (the circles' test rejects most at once); more: the sweep
    if (n <= kPairwiseCars) {
      for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
          if (overlaps(fp[i], fp[j])) now.emplace_back(static_cast<int>(i), static_cast<int>(j));
    } else {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (auto& f : fp) {
        lo[0] = std::min(lo[0], f.cx), hi[0] = std::max(hi[0], f.cx);
        lo[1] = std::min(lo[1], f.cy), hi[1] = std::max(hi[1], f.cy);
      }
      // the axis changes only when the other spreads clearly more (a ring spreads on both alike)
      const double ext[2] = {hi[0] - lo[0], hi[1] - lo[1]};
      const int axis = ext[1 - sweep_axis_] > 1.5 * ext[sweep_axis_] ? 1 - sweep_axis_ : sweep_axis_;
      edge_.resize(n);
      for (size_t i = 0; i < n; ++i) edge_[i] = (axis == 0 ? fp[i].cx : fp[i].cy) - fp[i].r;
      auto before = [&](int a, int b) { return edge_[static_cast<size_t>(a)] < edge_[static_cast<size_t>(b)]; };
      if (sweep_order_.size() != n || axis != sweep_axis_) {
        sweep_order_.resize(n);
        for (size_t i = 0; i < n; ++i) sweep_order_[i] = static_cast<int>(i);
        std::sort(sweep_order_.begin(), sweep_order_.end(), before);
        sweep_axis_ = axis;
      } else {
        for (size_t k = 1; k < n; ++k) {  // insertion sort: linear on an order that is nearly right
          const int i = sweep_order_[k];
          size_t m = k;
          for (; m > 0 && before(i, sweep_order_[m - 1]); --m) sweep_order_[m] = sweep_order_[m - 1];
          sweep_order_[m] = i;
        }
      }
      for (size_t k = 0; k < n; ++k) {
        const auto i = static_cast<size_t>(sweep_order_[k]);
        const Shape& a = fp[i];
        const double top = edge_[i] + 2 * a.r;  // the circle's upper edge on the axis
        for (size_t m = k + 1; m < n; ++m) {
          const auto j = static_cast<size_t>(sweep_order_[m]);
          if (edge_[j] > top) break;  // this and every later circle start past this one's end
          const Shape& b = fp[j];
          const double d = axis == 0 ? a.cy - b.cy : a.cx - b.cx;  // the other axis
          if (std::abs(d) > a.r + b.r || !overlaps(a, b)) continue;
          now.emplace_back(static_cast<int>(std::min(i, j)), static_cast<int>(std::max(i, j)));
        }
      }
    }
    for (size_t i = 0; i < n; ++i)
      for (size_t k = 0; k < obstacles_.size(); ++k)
        if (overlaps(fp[i], obstacles_[k])) now.emplace_back(static_cast<int>(i), -1 - static_cast<int>(k));
    std::sort(now.begin(), now.end());
    for (auto& [a, b] : now) {
      if (std::binary_search(touching_.begin(), touching_.end(), std::pair<int, int>{a, b})) continue;
      const Car& ca = cars_[static_cast<size_t>(a)];
      if (b >= 0) {
        // the impulse that would stop the two relative to each other
        const Car& cb = cars_[static_cast<size_t>(b)];
        double dvx = ca.v * ca.cos_yaw - cb.v * cb.cos_yaw;
        double dvy = ca.v * ca.sin_yaw - cb.v * cb.sin_yaw;
        double impulse = car_.mass / 2 * std::hypot(dvx, dvy);
        fresh_.push_back({a, cb.name, impulse});
        fresh_.push_back({b, ca.name, impulse});
      } else {
        fresh_.push_back({a, obstacles_[static_cast<size_t>(-1 - b)].name, car_.mass * std::abs(ca.v)});
      }
    }
    touching_.swap(now);
  }

  SubSteps sub_;          // beginStep's
  double half_diagonal_;  // of a car's footprint
  std::vector<Car> cars_;
  std::vector<Footprint> obstacles_;
  int sweep_axis_ = 0;                               // 0: x, 1: y
  std::vector<int> sweep_order_;                     // the cars by their circles' lower edge on the axis, as last step
  std::vector<double> edge_;                         // each car's lower edge this step
  std::vector<std::pair<int, int>> touching_, now_;  // sorted
  std::vector<Shape> footprints_;
  std::vector<Contact> fresh_;
};

}  // namespace

std::unique_ptr<Sim> makeKinematicSim(const WorldDesc& world, CarSpec car, DriveSpec drive) {
  return std::make_unique<KinematicSim>(world, std::move(car), drive);
}

}  // namespace catsim::physics
