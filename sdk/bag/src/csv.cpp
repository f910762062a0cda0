#include <catsim/bag/bag.hpp>

#include <catsim/files.hpp>
#include <catsim/msg/bagpy.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <thread>

namespace fs = std::filesystem;

namespace catsim::bag {

std::string csvName(const std::string& topic) {
  std::string s = topic;
  for (char& c : s)
    if (c == '/') c = '-';
  while (!s.empty() && s[0] == '-') s.erase(0, 1);
  return s + ".csv";
}

std::optional<CsvStyle> csvStyleFromName(std::string_view name) {
  if (name == "bagpy") return CsvStyle::kBagpy;
  if (name == "flat") return CsvStyle::kFlat;
  return std::nullopt;
}

namespace {

void appendCell(std::string& out, const std::string& c) {
  if (c.find_first_of(",\"\r\n") == std::string::npos)
    out += c;
  else
    out += csvCell(c);
}

/// bagpy's table: the first message names the columns, every message writes its own cells
struct BagpyTable {
  std::string text;  // the file so far
  std::vector<std::string> cells;

  void add(const msg::TypeInfo& t, const void* data, int64_t time_ns) {
    if (text.empty()) {
      std::vector<std::string> names;
      msg::bagpyRow(t, data, &names, cells);
      text = "Time";
      for (auto& n : names) text += "," + csvCell(n);
      text += "\r\n";
    } else {
      msg::bagpyRow(t, data, nullptr, cells);
    }
    // bagpy's time: t.secs + t.nsecs*1e-9 (not rospy's to_sec(), which divides)
    text +=
        msg::formatDouble(static_cast<double>(time_ns / 1000000000) + static_cast<double>(time_ns % 1000000000) * 1e-9);
    for (auto& c : cells) {
      text += ',';
      appendCell(text, c);
    }
    text += "\r\n";
  }
};

/// the flat table: the union of every message's columns, in the order they first appear
/// (arrays grow: Path.poses), empty where a message has no such field. A type of fixed layout
/// has the same columns in every message: named once, then only values; another's rows are
/// matched to the columns of the message before when they agree
struct FlatTable {
  std::vector<std::string> columns;
  std::map<std::string, size_t> index;
  std::vector<std::string> last_names;  // the layout of the last message with names
  std::vector<size_t> last_pos;         // ... and where its values go
  size_t last_width{0};                 // the row those positions fill
  bool fixed{false}, named{false};
  std::vector<double> times;
  std::vector<std::vector<std::string>> rows;  // values by column position (shorter: empty after)

  void add(const msg::TypeInfo& t, const void* data, int64_t time_ns) {
    std::vector<std::string> row;
    if (named && fixed) {
      row.reserve(columns.size());
      msg::flattenValues(t, data, row);
    } else {
      auto cols = msg::flatten(t, data);
      bool same = named && cols.size() == last_names.size();
      for (size_t i = 0; same && i < cols.size(); ++i) same = cols[i].first == last_names[i];
      if (!same) {
        last_names.clear();
        last_pos.clear();
        for (auto& [k, v] : cols) {
          auto [at, added] = index.emplace(k, columns.size());
          if (added) columns.push_back(k);
          last_names.push_back(k);
          last_pos.push_back(at->second);
        }
        last_width = 0;
        for (size_t pos : last_pos) last_width = std::max(last_width, pos + 1);
        named = true;
        fixed = !t.isVariable();
      }
      row.resize(last_width);
      for (size_t i = 0; i < cols.size(); ++i) row[last_pos[i]] = std::move(cols[i].second);
    }
    // rospy's Time.to_sec()
    times.push_back(static_cast<double>(time_ns / 1000000000) + static_cast<double>(time_ns % 1000000000) / 1e9);
    rows.push_back(std::move(row));
  }

  [[nodiscard]] std::string file() const {
    std::string f = "Time";
    for (auto& c : columns) f += "," + csvCell(c);
    f += "\n";
    for (size_t r = 0; r < rows.size(); ++r) {
      f += msg::formatDouble(times[r]);
      const auto& row = rows[r];
      for (size_t c = 0; c < columns.size(); ++c) {
        f += ',';
        if (c < row.size()) appendCell(f, row[c]);
      }
      f += '\n';
    }
    return f;
  }
};

}  // namespace

struct CsvTables::Impl {
  CsvStyle style;
  struct Topic {
    std::string name;
    const msg::TypeInfo* type;
    BagpyTable bagpy;
    FlatTable flat;
    bool any{false};
  };
  std::vector<Topic> topics;
};

CsvTables::CsvTables(CsvStyle style) : impl_(std::make_unique<Impl>()) {
  impl_->style = style;
}
CsvTables::~CsvTables() = default;

size_t CsvTables::topic(const std::string& name, const msg::TypeInfo& type) {
  for (size_t i = 0; i < impl_->topics.size(); ++i)
    if (impl_->topics[i].name == name) return i;
  impl_->topics.push_back({name, &type, {}, {}, false});
  return impl_->topics.size() - 1;
}

void CsvTables::add(size_t topic, int64_t time_ns, const void* msg) {
  Impl::Topic& t = impl_->topics.at(topic);
  t.any = true;
  if (impl_->style == CsvStyle::kBagpy)
    t.bagpy.add(*t.type, msg, time_ns);
  else
    t.flat.add(*t.type, msg, time_ns);
}

std::vector<std::string> CsvTables::write(const std::string& dir) const {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder for the CSVs (" + ec.message() + ")");
  std::vector<const Impl::Topic*> order;
  for (auto& t : impl_->topics)
    if (t.any) order.push_back(&t);
  std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->name < b->name; });
  std::vector<std::string> files;
  for (auto* t : order) {
    std::string file = (fs::path(dir) / csvName(t->name)).string();
    if (impl_->style == CsvStyle::kBagpy)
      writeTextFileAtomically(file, t->bagpy.text);
    else
      writeTextFileAtomically(file, t->flat.file());
    files.push_back(file);
  }
  return files;
}

// --- CsvBuilder: the tables on a thread of their own ---------------------------------------

struct CsvBuilder::Impl {
  explicit Impl(CsvStyle style) : tables(style) {}
  /// messages handed over together: one allocation for all their bytes
  struct Batch {
    struct Entry {
      size_t topic;
      int64_t time_ns;
      size_t offset, size;
    };
    std::vector<Entry> entries;
    std::string bytes;
    void clear() {
      entries.clear();
      bytes.clear();
    }
  };
  static constexpr size_t kHandOver = 512;  // messages a batch collects before the thread gets it

  CsvTables tables;
  std::vector<std::pair<std::string, const msg::TypeInfo*>> topics;
  Batch filling;  // the caller's, not shared
  std::mutex m;
  std::condition_variable cv;
  std::vector<Batch> queue;  // guarded by m
  std::vector<Batch> spare;  // guarded by m: batches done with, their capacity kept
  bool stop{false};          // guarded by m
  bool busy{false};          // guarded by m: the thread holds a batch
  std::string error;         // guarded by m: the first malformed message
  bool started{false};       // a message came (the topics are fixed from then on)
  std::thread thread;

  void handOver() {
    if (filling.entries.empty()) return;
    {
      std::lock_guard lk(m);
      queue.push_back(std::move(filling));
      filling = Batch{};
      if (!spare.empty()) {
        filling = std::move(spare.back());
        spare.pop_back();
      }
    }
    cv.notify_one();
  }

  void run() {
    std::vector<Batch> work;
    std::vector<uint64_t> buf;
    for (;;) {
      {
        std::unique_lock lk(m);
        for (auto& b : work) {
          b.clear();
          spare.push_back(std::move(b));
        }
        work.clear();
        busy = false;
        cv.notify_all();
        cv.wait(lk, [&] { return stop || !queue.empty(); });
        if (queue.empty()) return;
        work.swap(queue);
        busy = true;
      }
      for (Batch& b : work)
        for (auto& e : b.entries) decodeInto(e.topic, e.time_ns, b.bytes.data() + e.offset, e.size, buf);
    }
  }

  void decodeInto(size_t topic, int64_t time_ns, const char* wire, size_t n, std::vector<uint64_t>& buf) {
    const msg::TypeInfo& t = *topics[topic].second;
    std::string err;
    auto need = msg::decodedSize(t, wire, n, &err);
    if (need) {
      size_t words = *need / 8 + 2;
      if (buf.size() < words) buf.resize(words);
      std::fill_n(buf.begin(), words, 0);
      if (!msg::deserialize(t, wire, n, buf.data(), buf.size() * 8, &err)) need.reset();
    }
    if (!need) {
      std::lock_guard lk(m);
      if (error.empty())
        error = "a " + std::string(t.name) + " message on " + topics[topic].first + " is malformed: " + err;
      return;
    }
    tables.add(topic, time_ns, buf.data());
  }
};

CsvBuilder::CsvBuilder(CsvStyle style) : impl_(std::make_unique<Impl>(style)) {
  impl_->thread = std::thread([this] { impl_->run(); });
}

CsvBuilder::~CsvBuilder() {
  {
    std::lock_guard lk(impl_->m);
    impl_->stop = true;
    impl_->queue.clear();
  }
  impl_->cv.notify_all();
  impl_->thread.join();
}

size_t CsvBuilder::topic(const std::string& name, const msg::TypeInfo& type) {
  std::lock_guard lk(impl_->m);
  if (impl_->started) throw Error("CsvBuilder: topic " + name + " added after the first message");
  impl_->topics.emplace_back(name, &type);
  return impl_->tables.topic(name, type);
}

void CsvBuilder::add(size_t topic, int64_t time_ns, std::string_view wire) {
  if (!impl_->started) {
    std::lock_guard lk(impl_->m);
    impl_->started = true;
  }
  auto& b = impl_->filling;
  b.entries.push_back({topic, time_ns, b.bytes.size(), wire.size()});
  b.bytes.append(wire);
  if (b.entries.size() >= Impl::kHandOver) impl_->handOver();
}

std::vector<std::string> CsvBuilder::finish(const std::string& dir, const std::string& source) {
  impl_->handOver();
  {
    std::unique_lock lk(impl_->m);
    impl_->cv.wait(lk, [&] { return impl_->queue.empty() && !impl_->busy; });
    if (!impl_->error.empty()) throw Error(source + ": " + impl_->error);
  }
  return impl_->tables.write(dir);
}

// --- exportCsv: the tables of a bag ----------------------------------------------------------

CsvExport exportCsv(const std::string& path, const std::string& dir, const std::vector<std::string>& topics,
                    CsvStyle style) {
  Reader r(path);
  CsvTables tables(style);
  std::map<std::string, std::pair<const msg::TypeInfo*, size_t>> types;
  for (auto& c : r.info().connections) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), c.topic) == topics.end()) continue;
    const msg::TypeInfo* t = msg::findType(c.type);
    if (!t) throw Error(path + ": topic " + c.topic + " has type " + c.type + ", which catsim cannot decode");
    if (c.md5 != t->md5)
      throw Error(path + ": topic " + c.topic + " has " + c.type + " with MD5 " + c.md5 + ", not " + t->md5);
    if (!types.count(c.topic)) types[c.topic] = {t, tables.topic(c.topic, *t)};
  }
  std::vector<uint64_t> buf;
  r.forEach(
      [&](const Message& m) {
        auto it = types.find(m.conn->topic);
        if (it == types.end()) return;
        tables.add(it->second.second, m.time_ns, decode(*it->second.first, m, buf, path));
      },
      topics);
  CsvExport out;
  out.skipped = r.skipped();
  out.files = tables.write(dir);
  return out;
}

}  // namespace catsim::bag
