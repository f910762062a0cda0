// ovm: the Optimal Velocity Model (Bando et al. 1995) with a relative-speed term, as a
// speed command.
#include <catsim/follow.hpp>

#include <cmath>
#include <random>

namespace {

class Ovm {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    alpha_ = p.get<double>("alpha"), beta_ = p.get<double>("beta"), h_st_ = p.get<double>("h_st");
    h_go_ = p.get<double>("h_go"), v_max_ = p.get<double>("v_max"), noise_ = p.get<double>("noise");
    if (h_go_ <= h_st_) throw catsim::Error("h_go: must be above h_st");
    rng_.seed(ctx.seed());
    io_.configure(ctx);
  }
  void preStep(const catsim::sdk::StepInfo& info) {
    if (!io_.update(info)) return;
    double s = io_.gap();
    double V = s <= h_st_   ? 0.0
               : s >= h_go_ ? v_max_
                            : v_max_ / 2 * (1 - std::cos(M_PI * (s - h_st_) / (h_go_ - h_st_)));
    double acc = alpha_ * (V - io_.speed()) + beta_ * io_.relativeSpeed();
    if (noise_ > 0) acc += noise_ * gauss_(rng_);
    io_.commandAccel(acc);
  }

 private:
  // what every call reads first, together; the generator's 2.5 kB of state last (as idm's)
  double alpha_{1}, beta_{1}, h_st_{2}, h_go_{15}, v_max_{30}, noise_{0};
  catsim::sdk::Follower io_;
  std::normal_distribution<double> gauss_;
  std::mt19937_64 rng_;
};

}  // namespace

CATSIM_PLUGIN(Ovm)
