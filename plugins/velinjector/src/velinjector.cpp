// velinjector: a speed profile onto ~/cmd_vel on simulation time. The CAT Vehicle's
// injector slept on the wall clock between rows, never sent the last row and dropped rows
// with empty cells; this one sends every row at its sim time (zero-order hold between
// rows, the held command re-sent at updateRate) and refuses a bad file before the run.
#include "csv_profile.hpp"

#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/plugin.hpp>

#include <cmath>
#include <vector>

namespace msg = catsim::msg;
using catsim::Error;

namespace {

class VelInjector {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    kind_ = p.get<std::string>("profile");
    steer_ = p.get<double>("str_angle");
    at_end_ = p.get<std::string>("at_end");
    finish_ = p.get<bool>("finish_run");
    wait_ = p.get<bool>("wait_for_execute");
    start_ns_ = static_cast<int64_t>(std::llround(p.get<double>("start_time") * 1e9));
    period_ns_ = static_cast<int64_t>(std::llround(1e9 / p.get<double>("updateRate")));
    if (kind_ == "csv") {
      std::string file = p.get<std::string>("csvfile");
      if (file.empty()) throw Error("csvfile: profile csv needs a file (or profile: sine | chirp)");
      auto rows = velinjector::readProfile(file, p.get<std::string>("time_col"), p.get<std::string>("vel_col"));
      if (p.get<std::string>("time_base") == "absolute") {
        // the file's times are sim times: the first row is sent at its own time
        double first = rows.front().t, start = p.get<double>("start_time");
        if (first < start)
          throw Error(file + ": time_base absolute: the first time " + catsim::msg::formatDouble(first) +
                      " s is below start_time (" + catsim::msg::formatDouble(start) + " s)");
        start_ns_ = static_cast<int64_t>(std::llround(first * 1e9));
        if (auto end = ctx.endNs(); end && start_ns_ > *end)
          throw Error(file + ": time_base absolute: the profile starts at " + catsim::msg::formatDouble(first) +
                      " s, after the run ends (" + catsim::msg::formatDouble(static_cast<double>(*end) * 1e-9) + " s)");
      }
      for (auto& r : rows) {
        rows_ns_.push_back(static_cast<int64_t>(std::llround((r.t - rows.front().t) * 1e9)));
        speed_.push_back(r.v);
      }
      // a loop starts again one row interval after the last row
      int64_t last_gap = rows_ns_.size() > 1 ? rows_ns_.back() - rows_ns_[rows_ns_.size() - 2] : period_ns_;
      length_ns_ = rows_ns_.back() + last_gap;
    } else {
      mean_ = p.get<double>("mean");
      amp_ = p.get<double>("amplitude");
      f0_ = p.get<double>("frequency");
      f1_ = kind_ == "chirp" ? p.get<double>("frequency_end") : f0_;
      length_ns_ = static_cast<int64_t>(std::llround(p.get<double>("length") * 1e9));
    }
    pub_ = ctx.advertise<msg::geometry_msgs::Twist>("~/cmd_vel");
    if (wait_) execute_ = ctx.subscribe<msg::std_msgs::Bool>("/execute");
    ctx_ = &ctx;
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    const int64_t now = info.sim_time_ns;
    if (wait_)
      while (auto m = execute_.take()) executing_ = m->data != 0;
    bool playing = now >= start_ns_ && (!wait_ || executing_) && !ended_;
    // the profile's own clock runs only while it plays
    if (playing) {
      // on sim time from start_time (the first tick may come after it), or from the tick
      // /execute said true; paused, it stands
      tau_ns_ = started_ ? tau_ns_ + info.dt_ns : wait_ ? 0 : now - start_ns_;
      started_ = true;
    }
    bool sent = false;
    if (playing && kind_ == "csv") {
      // every row whose time has come, in order (several in one tick when rows are dense)
      for (;;) {
        int64_t due = rows_ns_[next_] + cycle_ * length_ns_;
        if (tau_ns_ < due) break;
        held_ = speed_[next_];
        send(held_);
        sent = true;
        if (++next_ == rows_ns_.size()) {
          if (at_end_ == "loop") {
            next_ = 0;
            ++cycle_;
          } else {
            endProfile();
            break;
          }
        }
      }
    } else if (playing) {
      if (tau_ns_ >= length_ns_ && at_end_ != "loop") {
        held_ = wave(length_ns_);
        endProfile();
      } else if (now >= next_send_ns_) {
        held_ = wave(tau_ns_ % length_ns_);
        send(held_);
        sent = true;
      }
    }
    if (!sent && now >= next_send_ns_) {
      // between rows the held command; before the start and while paused 0 m/s; after the
      // end what at_end says
      double v = !started_ || (wait_ && !executing_) ? 0.0 : (ended_ && at_end_ == "stop") ? 0.0 : held_;
      send(v);
      sent = true;
    }
    if (sent) next_send_ns_ = now + period_ns_;
  }

 private:
  double wave(int64_t t_ns) const {
    double t = static_cast<double>(t_ns) * 1e-9, T = static_cast<double>(length_ns_) * 1e-9;
    // a linear sweep from f0 to f1 over the profile's length (a sine when they are equal)
    double phase = 2 * M_PI * (f0_ * t + (f1_ - f0_) * t * t / (2 * T));
    return mean_ + amp_ * std::sin(phase);
  }
  void send(double v) {
    msg::geometry_msgs::Twist cmd;
    cmd.linear.x = v;
    cmd.angular.z = steer_;
    pub_.publish(cmd);
  }
  void endProfile() {
    ended_ = true;
    if (finish_) ctx_->requestStop("the speed profile ended");
  }

  std::string kind_, at_end_;
  double steer_{0}, held_{0}, mean_{0}, amp_{0}, f0_{0}, f1_{0};
  bool finish_{false}, wait_{false}, executing_{false}, started_{false}, ended_{false};
  int64_t start_ns_{0}, period_ns_{50000000}, length_ns_{0}, tau_ns_{0}, next_send_ns_{0}, cycle_{0};
  size_t next_{0};
  std::vector<int64_t> rows_ns_;
  std::vector<double> speed_;
  catsim::sdk::Context* ctx_{nullptr};
  catsim::sdk::Publisher<msg::geometry_msgs::Twist> pub_;
  catsim::sdk::Subscriber<msg::std_msgs::Bool> execute_;
};

}  // namespace

CATSIM_PLUGIN(VelInjector)
