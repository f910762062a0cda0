// idm: the Intelligent Driver Model (Treiber, Hennecke, Helbing 2000) as a speed command.
#include <catsim/follow.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

class Idm {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    v0_ = p.get<double>("v0"), T_ = p.get<double>("T"), a_ = p.get<double>("a_max"), b_ = p.get<double>("b");
    delta_ = p.get<double>("delta"), s0_ = p.get<double>("s0"), noise_ = p.get<double>("noise");
    rng_.seed(ctx.seed());
    io_.configure(ctx);
  }
  void preStep(const catsim::sdk::StepInfo& info) {
    if (!io_.update(info)) return;
    double v = std::max(io_.speed(), 0.0), s = std::max(io_.gap(), 0.1), dv = io_.relativeSpeed();
    double s_star = s0_ + std::max(0.0, v * T_ - v * dv / (2 * std::sqrt(a_ * b_)));
    double acc = a_ * (1 - freeRoad(v / v0_) - (s_star / s) * (s_star / s));
    if (noise_ > 0) acc += noise_ * gauss_(rng_);
    io_.commandAccel(acc);
  }

 private:
  // (v / v0)^delta: the textbook delta of 4 as two squares (pow costs more than the rest of the law)
  [[nodiscard]] double freeRoad(double r) const {
    if (delta_ == 4) {
      const double r2 = r * r;
      return r2 * r2;
    }
    return std::pow(r, delta_);
  }
  // what every call reads first, together (the generator's 2.5 kB of state last: a thousand
  // drivers' calls would otherwise fetch the ports' line from past it)
  double v0_{30}, T_{1}, a_{1}, b_{1.5}, delta_{4}, s0_{2}, noise_{0};
  catsim::sdk::Follower io_;
  std::normal_distribution<double> gauss_;
  std::mt19937_64 rng_;
};

}  // namespace

CATSIM_PLUGIN(Idm)
