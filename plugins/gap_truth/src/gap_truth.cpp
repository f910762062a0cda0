// gap_truth: what a perfect distance estimator would say, from /world/state.
#include <catsim/msg/gazebo_msgs.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>
#include <catsim/road/road.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

namespace msg = catsim::msg;

namespace {

class GapTruth {
 public:
  void configure(catsim::sdk::Context& ctx) {
    ctx_ = &ctx;
    const auto& p = ctx.params();
    lane_ = p.get<double>("lane_half_width");
    empty_ = p.get<double>("empty_value");
    state_ = ctx.subscribe<msg::gazebo_msgs::ModelStates>("/world/state");
    desc_ = ctx.subscribe<msg::catsim_msgs::WorldDescription>("/world/description");
    for (auto& v : ctx.vehicles()) {
      if (!v.topics()) continue;
      Out o;
      o.dist = ctx.advertise<msg::std_msgs::Float64>("/" + v.robot() + "/lead_dist");
      o.rel = ctx.advertise<msg::geometry_msgs::Twist>("/" + v.robot() + "/rel_vel");
      outs_.emplace(v.robot(), std::move(o));
    }
  }

  void postStep(const catsim::sdk::StepInfo&) {
    if (auto d = desc_.takeLatest()) layout_ = catsim::road::readLayout(*d), described_ = true;
    auto st = state_.takeLatest();
    if (!st || !described_) return;
    catsim::road::roadCars(layout_, *st, cars_);
    catsim::road::leaders(layout_, cars_, lane_, leads_, order_);
    // the publishers in /world/state's order, looked up by name when that order changes; each
    // car's two messages on the host's threads (a car's block on the thread its IDM runs on)
    if (by_index_.size() != cars_.size()) by_index_.assign(cars_.size(), {});
    ctx_->parallelFor(cars_.size(), [&](size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) {
        auto& slot = by_index_[i];
        if (slot.robot != cars_[i].robot) {
          auto it = outs_.find(cars_[i].robot);
          slot = {cars_[i].robot, it == outs_.end() ? nullptr : &it->second};
        }
        if (!slot.out) continue;
        const auto& lead = leads_[i];
        double gap = lead.index >= 0 ? lead.gap : empty_, rel = lead.index >= 0 ? lead.rel : 0.0;
        slot.out->dist.publish(msg::std_msgs::Float64{gap});
        msg::geometry_msgs::Twist tw;
        tw.linear.z = rel;
        slot.out->rel.publish(tw);
      }
    });
  }

 private:
  struct Out {
    catsim::sdk::Publisher<msg::std_msgs::Float64> dist;
    catsim::sdk::Publisher<msg::geometry_msgs::Twist> rel;
  };

  catsim::sdk::Context* ctx_{nullptr};  // the instance's (it lives as long as the instance)
  double lane_{2.5}, empty_{250};
  bool described_{false};
  catsim::road::WorldLayout layout_;
  std::map<std::string, Out> outs_;
  struct Slot {
    std::string robot;
    Out* out{nullptr};
  };
  std::vector<Slot> by_index_;
  std::vector<catsim::road::RoadCar> cars_;
  std::vector<catsim::road::Lead> leads_;
  std::vector<size_t> order_;
  catsim::sdk::Subscriber<msg::gazebo_msgs::ModelStates> state_;
  catsim::sdk::Subscriber<msg::catsim_msgs::WorldDescription> desc_;
};

}  // namespace

CATSIM_PLUGIN(GapTruth)
