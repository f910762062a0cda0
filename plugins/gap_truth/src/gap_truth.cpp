// gap_truth: what a perfect distance estimator would say, from /world/state.
#include <catsim/msg/gazebo_msgs.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>
#include <catsim/scene/scene.hpp>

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
    if (auto d = desc_.takeLatest()) layout_ = catsim::scene::readLayout(*d), described_ = true;
    auto st = state_.takeLatest();
    if (!st || !described_) return;
    auto cars = catsim::scene::roadCars(layout_, *st);
    auto leads = catsim::scene::leaders(layout_, cars, lane_);
    for (size_t i = 0; i < cars.size(); ++i) {
      auto it = outs_.find(cars[i].robot);
      if (it == outs_.end()) continue;
      double gap = leads[i].index >= 0 ? leads[i].gap : empty_, rel = leads[i].index >= 0 ? leads[i].rel : 0.0;
      it->second.dist.publish(msg::std_msgs::Float64{gap});
      msg::geometry_msgs::Twist tw;
      tw.linear.z = rel;
      it->second.rel.publish(tw);
    }
  }

 private:
  struct Out {
    catsim::sdk::Publisher<msg::std_msgs::Float64> dist;
    catsim::sdk::Publisher<msg::geometry_msgs::Twist> rel;
  };

  double lane_{2.5}, empty_{250};
  bool described_{false};
  catsim::scene::WorldLayout layout_;
  std::map<std::string, Out> outs_;
  catsim::sdk::Subscriber<msg::gazebo_msgs::ModelStates> state_;
  catsim::sdk::Subscriber<msg::catsim_msgs::WorldDescription> desc_;
};

}  // namespace

CATSIM_PLUGIN(GapTruth)
