// plotter: collects the requested fields during a run and draws them at its end.
#include <catsim/msg/number_at.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/plot/plot.hpp>
#include <catsim/plugin.hpp>

#include <map>
#include <optional>
#include <sstream>

namespace {

class Plotter {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    file_ = p.get<std::string>("file");
    opt_.title = p.get<std::string>("title");
    opt_.width = p.get<int>("width");
    opt_.height = p.get<int>("height");
    std::map<std::string, std::string> types;
    for (auto& s : ctx.subscriptions()) types[s.topic] = s.type;
    std::stringstream ss(p.get<std::string>("series"));
    int panel = 0;
    for (std::string spec; ss >> spec;) {
      if (spec == "|") {  // the next series go in a panel below
        if (!series_.empty() && series_.back().panel == panel) ++panel;
        continue;
      }
      std::pair<std::string, std::string> tf;
      try {
        tf = catsim::plot::parseSpec(spec);
      } catch (const std::exception& e) {
        throw catsim::Error(std::string("series: ") + e.what());
      }
      auto it = types.find(tf.first);
      if (it == types.end()) throw catsim::Error("series: " + tf.first + " is not a channel of this scenario");
      const catsim::msg::TypeInfo* type = catsim::msg::findType(it->second);
      if (!type) throw catsim::Error("series: " + tf.first + " has type " + it->second + ", unknown to this plugin");
      if (!subs_.count(tf.first)) subs_.emplace(tf.first, ctx.subscribeRaw(tf.first, *type));
      std::string unit = catsim::plot::unitOf(it->second, tf.first, tf.second);
      series_.push_back({tf.first + ":" + tf.second + (unit.empty() ? "" : " [" + unit + "]"), {}, {}, panel});
      fields_.push_back(tf);
      // a field of struct fields alone is read at its offset; one inside an array
      // (ranges_3) is looked up by its flattened column name in each message
      at_.push_back(catsim::msg::numberAt(*type, tf.second));
    }
    if (series_.empty()) throw catsim::Error("series: name at least one /topic:field");
    ctx_ = &ctx;
  }

  void postStep(const catsim::sdk::StepInfo& info) {
    ticked_ = true;
    for (auto& [topic, sub] : subs_) {
      while (auto m = sub.take()) {
        double t = m.info().hasSimTime() ? m.info().simTime() : info.simTime();
        for (size_t k = 0; k < fields_.size(); ++k) {
          if (fields_[k].first != topic) continue;
          auto y = at_[k] ? std::optional<double>(at_[k]->get(m.data()))
                          : catsim::msg::numericField(sub.type(), m.data(), fields_[k].second);
          if (y) {
            series_[k].t.push_back(t);
            series_[k].y.push_back(*y);
          } else if (series_[k].t.empty()) {
            throw catsim::Error("series: " + std::string(sub.type().name) + " on " + topic + " has no field '" +
                                fields_[k].second + "'");
          }
        }
      }
    }
  }

  void shutdown() {
    if (!ticked_) return;  // the run never started: no figure, no complaint
    catsim::plot::draw(series_, opt_, file_);
    ctx_->logInfo("figure: " + file_);
  }

 private:
  bool ticked_{false};
  std::string file_;
  catsim::sdk::Context* ctx_{nullptr};
  catsim::plot::Options opt_;
  std::map<std::string, catsim::sdk::RawSubscriber> subs_;
  std::vector<catsim::plot::Series> series_;
  std::vector<std::pair<std::string, std::string>> fields_;
  std::vector<std::optional<catsim::msg::NumberAt>> at_;  // by series
};

}  // namespace

CATSIM_PLUGIN(Plotter)
