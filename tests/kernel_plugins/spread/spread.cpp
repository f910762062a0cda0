// spread: Context::parallelFor from a plugin, through the host's threads.
#include <catsim/plugin.hpp>

#include <atomic>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

class Spread {
 public:
  void configure(catsim::sdk::Context& ctx) {
    ctx_ = &ctx;
    const auto& p = ctx.params();
    file_ = p.get<std::string>("file");
    n_ = static_cast<size_t>(p.get<int64_t>("n"));
    work_ = p.get<int64_t>("work");
    nested_ = p.get<bool>("nested");
    throw_at_ = p.get<int64_t>("throw_at");
    calls_ = std::vector<uint32_t>(n_, 0);
    inner_ = std::vector<uint32_t>(n_, 0);
  }
  void preStep(const catsim::sdk::StepInfo& info) {
    ++ticks_;
    ctx_->parallelFor(
        n_,
        [&](size_t b, size_t e) {
          {
            std::lock_guard<std::mutex> lock(m_);
            threads_.insert(std::this_thread::get_id());
          }
          for (size_t i = b; i < e; ++i) {
            if (ticks_ == 3 && static_cast<int64_t>(i) == throw_at_)
              throw catsim::Error("spread: index " + std::to_string(i) +
                                  " failed at t=" + std::to_string(info.sim_time_ns));
            volatile int64_t sink = 0;
            for (int64_t k = 0; k < work_; ++k) sink = sink + k;
            ++calls_[i];
            if (nested_) {
              const auto outer = std::this_thread::get_id();
              ctx_->parallelFor(
                  4,
                  [&](size_t b2, size_t e2) {
                    if (std::this_thread::get_id() != outer) nested_elsewhere_ = true;
                    inner_[i] += static_cast<uint32_t>(e2 - b2);
                  },
                  1);
            }
          }
        },
        1);
  }
  void shutdown() {
    size_t wrong = 0, inner_wrong = 0;
    for (size_t i = 0; i < n_; ++i) {
      wrong += calls_[i] != ticks_;
      inner_wrong += nested_ && inner_[i] != 4 * ticks_;
    }
    std::ofstream(file_) << "ticks=" << ticks_ << " wrong=" << wrong << " inner_wrong=" << inner_wrong
                         << " threads=" << threads_.size() << " nested_elsewhere=" << nested_elsewhere_ << "\n";
  }

 private:
  catsim::sdk::Context* ctx_{nullptr};
  std::string file_;
  size_t n_{0};
  int64_t work_{0}, throw_at_{-1};
  bool nested_{false};
  uint32_t ticks_{0};
  std::vector<uint32_t> calls_, inner_;
  std::mutex m_;
  std::set<std::thread::id> threads_;
  std::atomic<bool> nested_elsewhere_{false};
};

CATSIM_PLUGIN(Spread)
