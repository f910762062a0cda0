// Recording and replay, shared by the bag_recorder / bag_player plugins (lock
// step, inside the host) and catsim-bag record / play (another process).
#pragma once

#include <catsim/bag/bag.hpp>
#include <catsim/msg/core.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace catsim::bag {

/// Which topics to record or play: "all", or a list (the `topics` parameter of
/// record: and play:, the topic arguments of catsim-bag).
class TopicSelection {
 public:
  /// "all", or topics separated by spaces or commas
  static TopicSelection parse(std::string_view text);
  /// these topics; none means all
  static TopicSelection of(std::vector<std::string> topics);

  [[nodiscard]] bool all() const { return names_.empty(); }
  [[nodiscard]] bool wants(const std::string& topic) const;
  /// the named topics, in the order given (empty for all)
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  /// throws catsim::Error ("topics: /x is not <where>") for a named topic missing from `available`
  void requireIn(const std::set<std::string>& available, const std::string& where) const;

 private:
  std::vector<std::string> names_;
};

struct RecorderOptions {
  std::string file;         ///< the bag (FILE.active while recording)
  WriterOptions writer;     ///< compression, chunk size
  uint64_t split_bytes{0};  ///< start a new bag past this size (0: never); run.bag -> run_0.bag, run_1.bag
  int64_t split_ns{0};      ///< start a new bag after this much time (0: never)
  std::string callerid;     ///< the connections' callerid
  /// called for every message as it goes into the bag, in the bag's order (a recorder's CSVs
  /// are made from these bytes as the run goes): the topic's handle, its record time, its bytes
  std::function<void(size_t topic, int64_t time_ns, std::string_view wire)> on_write;
};

/// Writes messages into a bag (or a series of split bags): each batch of
/// messages in time order, a topic's connection where its first message is.
class Recorder {
 public:
  explicit Recorder(RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// a topic to record; returns the handle add() takes
  size_t topic(const std::string& name, const msg::TypeInfo& type);
  /// one message in chunk layout, published at `time_ns`
  void add(size_t topic, int64_t time_ns, const void* chunk);
  /// writes what add() collected since the last flush, in time order (a late joiner's
  /// history, stamped earlier, goes first); `now_ns` is the time splits are judged by
  void flush(int64_t now_ns);
  /// flushes and closes the bag; idempotent
  void close();
  /// abandons the bag being written (a run that never started): removes FILE.active and
  /// leaves FILE, if an earlier run wrote one, as it was
  void discard();
  [[nodiscard]] uint64_t messages() const { return messages_; }
  /// the bag being written now
  [[nodiscard]] std::string file() const;

 private:
  struct Topic {
    std::string name;
    const msg::TypeInfo* type;
    uint32_t conn{0};
    bool connected{false};
  };
  struct Item {
    int64_t time;
    size_t topic;
    std::string wire;
  };
  void open();
  void rotate(int64_t now_ns);
  RecorderOptions opt_;
  std::vector<Topic> topics_;
  std::unique_ptr<Writer> writer_;
  std::vector<Item> batch_;  // strings keep their capacity from earlier batches
  std::vector<size_t> order_;
  size_t used_{0};
  int part_{0};
  int64_t started_ns_{0};
  uint64_t messages_{0};
};

/// Reads a bag for replay: every selected message decoded up front (a damaged
/// bag is refused before anything is published), then handed out in time order.
class Player {
 public:
  struct Topic {
    std::string name;
    const msg::TypeInfo* type;
  };
  struct Item {
    size_t topic;      ///< index into topics()
    int64_t time_ns;   ///< record time plus the offset
    std::string wire;  ///< ROS 1 bytes
    size_t size;       ///< bytes of its chunk once decoded
  };
  /// throws catsim::Error for a named topic the bag lacks, a type catsim cannot decode, a malformed message
  Player(const std::string& file, const TopicSelection& topics, int64_t offset_ns = 0);

  [[nodiscard]] const std::vector<Topic>& topics() const { return topics_; }
  [[nodiscard]] size_t size() const { return items_.size(); }
  /// the next message, or nullptr at the end
  [[nodiscard]] const Item* peek() const { return next_ < items_.size() ? &items_[next_] : nullptr; }
  /// moves past the next message
  void pop() { ++next_; }
  /// decodes an item into `out` (item.size bytes, chunk layout)
  void decode(const Item& item, void* out) const;
  /// messages left out because their record time disagreed with the bag's index
  [[nodiscard]] uint64_t skipped() const { return skipped_; }
  /// the host's own topics the bag holds, which "all" leaves out (/clock)
  [[nodiscard]] const std::vector<std::string>& leftOut() const { return left_out_; }

 private:
  std::string file_;
  std::vector<Topic> topics_;
  std::vector<Item> items_;
  std::vector<std::string> left_out_;
  size_t next_{0};
  uint64_t skipped_{0};
};

}  // namespace catsim::bag
