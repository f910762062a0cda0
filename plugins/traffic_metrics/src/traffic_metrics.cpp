// traffic_metrics: what a ring-road paper reports, measured on the run itself.
#include <catsim/files.hpp>
#include <catsim/msg/gazebo_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/plot/plot.hpp>
#include <catsim/plugin.hpp>
#include <catsim/road/road.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

namespace msg = catsim::msg;
using Clock = std::chrono::steady_clock;

namespace {

class TrafficMetrics {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    file_ = p.get<std::string>("file");
    figure_ = p.get<std::string>("figure");
    warmup_ = p.get<double>("warmup");
    dt_ = 1 / p.get<double>("sample_rate");
    hard_ = p.get<double>("hard_brake");
    title_ = p.get<std::string>("title");
    mass_ = p.get<double>("mass"), cda_ = p.get<double>("cda"), crr_ = p.get<double>("crr");
    // measures of nothing are refused before the run, not found empty after it
    if (auto end = ctx.endNs(); end && warmup_ >= static_cast<double>(*end) * 1e-9)
      throw catsim::Error("warmup: " + catsim::msg::formatDouble(warmup_) + " s is not shorter than the run (" +
                          catsim::msg::formatDouble(static_cast<double>(*end) * 1e-9) +
                          " s): nothing would be measured");
    if (ctx.vehicles().empty()) throw catsim::Error("the scenario has no vehicles to measure");
    state_ = ctx.subscribe<msg::gazebo_msgs::ModelStates>("/world/state");
    desc_ = ctx.subscribe<msg::catsim_msgs::WorldDescription>("/world/description");
    for (auto& v : ctx.vehicles())
      if (v.topics()) collision_subs_.push_back(ctx.subscribe<msg::std_msgs::String>("/" + v.robot() + "/collisions"));
    ctx_ = &ctx;
    started_ = Clock::now();
  }

  void postStep(const catsim::sdk::StepInfo& info) {
    ticked_ = true;
    for (auto& c : collision_subs_)
      while (auto m = c.take()) {
        ++collisions_all_;
        if (info.simTime() >= warmup_) ++collisions_;
      }
    if (auto d = desc_.takeLatest()) layout_ = catsim::road::readLayout(*d), described_ = true;
    auto st = state_.takeLatest();
    if (!st || !described_) return;
    double t = info.simTime();
    t_end_ = t;
    catsim::road::roadCars(layout_, *st, cars_);
    catsim::road::leaders(layout_, cars_, 2.5, leads_, order_);
    const auto& cars = cars_;
    const auto& leads = leads_;
    if (prev_v_.size() != cars.size()) prev_v_.assign(cars.size(), NAN), braking_.assign(cars.size(), false);
    bool measured = t >= warmup_;
    double slowest = 1e300, slowest_s = 0;
    for (size_t i = 0; i < cars.size(); ++i) {
      const auto& c = cars[i];
      if (layout_.hasRing()) {
        if (!figure_.empty()) st_.t.push_back(t), st_.s.push_back(c.s), st_.v.push_back(c.v);  // drawn at the end
        if (c.v < slowest) slowest = c.v, slowest_s = c.s;
      }
      double a = std::isnan(prev_v_[i]) ? 0.0 : (c.v - prev_v_[i]) / dt_;
      prev_v_[i] = c.v;
      if (!measured) continue;
      // the speeds' mean and spread as they come (Welford's): a thousand cars over an hour are
      // 36 million samples, not to be kept
      ++samples_;
      const double d = c.v - mean_;
      mean_ += d / static_cast<double>(samples_);
      m2_ += d * (c.v - mean_);
      bool hard = a < -hard_;
      if (hard && !braking_[i]) ++hard_events_;
      braking_[i] = hard;
      if (leads[i].index >= 0) min_gap_ = std::min(min_gap_, leads[i].gap);
      // the fuel proxy: positive tractive work (inertia, rolling, air) over distance
      double v = std::max(c.v, 0.0);
      double power = mass_ * a * v + mass_ * 9.81 * crr_ * v + 0.5 * 1.2 * cda_ * v * v * v;
      work_j_ += std::max(power, 0.0) * dt_;
      distance_m_ += v * dt_;
    }
    // where the jam is: the slowest car's place, unwrapped round the ring
    if (measured && layout_.hasRing() && slowest < 1e299) {
      double C = layout_.circumference();
      if (!jam_s_.empty()) {
        double prev = jam_s_.back(), now = slowest_s + std::round((prev - slowest_s) / C) * C;
        slowest_s = now;
      }
      jam_t_.push_back(t), jam_s_.push_back(slowest_s);
    }
  }

  void shutdown() {
    if (!ticked_) return;  // the run never started: nothing measured, nothing written
    double wall = std::chrono::duration<double>(Clock::now() - started_).count();
    const double mean = samples_ > 0 ? mean_ : 0;
    const double sd = samples_ > 1 ? std::sqrt(m2_ / static_cast<double>(samples_ - 1)) : 0;
    // the jam's speed: a line fitted through its place over time (m/s; < 0: backwards)
    double jam = 0;
    if (jam_t_.size() > 2) {
      double mt = 0, ms = 0, stt = 0, sts = 0, k = static_cast<double>(jam_t_.size());
      for (size_t i = 0; i < jam_t_.size(); ++i) mt += jam_t_[i], ms += jam_s_[i];
      mt /= k, ms /= k;
      for (size_t i = 0; i < jam_t_.size(); ++i)
        stt += (jam_t_[i] - mt) * (jam_t_[i] - mt), sts += (jam_t_[i] - mt) * (jam_s_[i] - ms);
      jam = stt > 0 ? sts / stt : 0;
    }
    double sim = t_end_;
    nlohmann::ordered_json j;
    j["cars"] = layout_.vehicles.size();
    if (layout_.hasRing()) j["circumference_m"] = layout_.circumference();
    j["warmup_s"] = warmup_;
    j["sim_time_s"] = sim;
    j["measured_s"] = std::max(0.0, sim - warmup_);
    j["speed_mean_mps"] = mean;
    j["speed_std_mps"] = sd;
    j["hard_braking_events"] = hard_events_;
    j["hard_brake_mps2"] = hard_;
    j["min_gap_m"] = min_gap_ < 1e299 ? min_gap_ : -1.0;
    j["collisions"] = collisions_;
    j["collisions_whole_run"] = collisions_all_;
    j["fuel_proxy_kj_per_km"] = distance_m_ > 0 ? (work_j_ / 1000) / (distance_m_ / 1000) : 0.0;
    j["jam_speed_mps"] = jam;
    j["wall_time_s"] = wall;
    j["real_time_factor"] = wall > 0 ? sim / wall : 0.0;
    // the summary on stdout, then the files (each whole or not at all)
    std::printf("traffic summary (after a %.0f s warm-up, %zu cars):\n", warmup_, layout_.vehicles.size());
    std::printf("  speed: mean %.2f m/s, standard deviation %.2f m/s\n", mean, sd);
    std::printf("  hard braking (< -%.1f m/s^2): %d events; minimum gap %.2f m; collisions %d\n", hard_, hard_events_,
                min_gap_ < 1e299 ? min_gap_ : -1.0, collisions_);
    std::printf("  fuel proxy: %.1f kJ/km of tractive work; the slowest car's place moves at %.2f m/s\n",
                j["fuel_proxy_kj_per_km"].get<double>(), jam);
    // whole numbers for fast runs, two figures for slow ones (0.46x, not 0x)
    double rtf = j["real_time_factor"].get<double>();
    std::printf("  %.1f s of sim time in %.2f s of wall time (%.*fx real time)\n", sim, wall, rtf < 10 ? 2 : 0, rtf);
    std::fflush(stdout);
    if (!file_.empty()) {
      std::filesystem::path f(file_);
      std::error_code ec;
      if (f.has_parent_path()) std::filesystem::create_directories(f.parent_path(), ec);
      catsim::writeTextFileAtomically(file_, j.dump(2) + "\n");
      ctx_->logInfo("summary: " + file_);
    }
    if (!figure_.empty() && !st_.t.empty()) {
      st_.length = layout_.circumference();
      st_.dt = dt_;
      if (warmup_ > 0) st_.marks.push_back(warmup_);
      catsim::plot::Options o;
      o.width = 1200, o.height = 700;
      char buf[200];
      std::snprintf(buf, sizeof buf, "%zu cars, %.0f m ring: speed sd %.2f m/s after %.0f s", layout_.vehicles.size(),
                    st_.length, sd, warmup_);
      o.title = title_.empty() ? buf : title_;
      catsim::plot::drawSpaceTime(st_, o, figure_);
      ctx_->logInfo("space-time figure: " + figure_);
    }
  }

 private:
  std::string file_, figure_, title_;
  double warmup_{0}, dt_{0.1}, hard_{2}, mass_{1885}, cda_{0.84}, crr_{0.015};
  double min_gap_{1e300}, work_j_{0}, distance_m_{0}, t_end_{0};
  uint64_t samples_{0};     // speeds measured (every car at every sample after the warm-up)
  double mean_{0}, m2_{0};  // their running mean, and sum of squared deviations
  int hard_events_{0}, collisions_{0}, collisions_all_{0};
  bool described_{false}, ticked_{false};
  std::vector<double> prev_v_, jam_t_, jam_s_;
  std::vector<catsim::road::RoadCar> cars_;  // this tick's (storage kept)
  std::vector<catsim::road::Lead> leads_;
  std::vector<size_t> order_;
  std::vector<bool> braking_;
  catsim::plot::SpaceTime st_;
  catsim::road::WorldLayout layout_;
  Clock::time_point started_;
  catsim::sdk::Context* ctx_{nullptr};
  catsim::sdk::Subscriber<msg::gazebo_msgs::ModelStates> state_;
  catsim::sdk::Subscriber<msg::catsim_msgs::WorldDescription> desc_;
  std::vector<catsim::sdk::Subscriber<msg::std_msgs::String>> collision_subs_;
};

}  // namespace

CATSIM_PLUGIN(TrafficMetrics)
