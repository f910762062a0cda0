#include <catsim/bag/recorder.hpp>

#include <catsim/topics.hpp>

#include <catsim/msg/types.hpp>
#include <catsim/msg/wire.hpp>

#include <algorithm>
#include <map>

namespace catsim::bag {

// --- TopicSelection ----------------------------------------------------------

TopicSelection TopicSelection::parse(std::string_view text) {
  std::vector<std::string> names;
  std::string cur;
  auto push = [&] {
    if (!cur.empty()) names.push_back(cur);
    cur.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == ',' || c == '\t' || c == '\n')
      push();
    else
      cur += c;
  }
  push();
  if (std::find(names.begin(), names.end(), "all") != names.end()) names.clear();
  return of(std::move(names));
}

TopicSelection TopicSelection::of(std::vector<std::string> topics) {
  TopicSelection s;
  for (auto& t : topics)
    if (std::find(s.names_.begin(), s.names_.end(), t) == s.names_.end()) s.names_.push_back(t);
  return s;
}

bool TopicSelection::wants(const std::string& topic) const {
  return all() || std::find(names_.begin(), names_.end(), topic) != names_.end();
}

void TopicSelection::requireIn(const std::set<std::string>& available, const std::string& where) const {
  for (auto& n : names_)
    if (!available.count(n)) throw Error("topics: " + n + " is not " + where);
}

// --- Recorder ----------------------------------------------------------------

Recorder::Recorder(RecorderOptions options) : opt_(std::move(options)) {
  if (opt_.file.empty()) throw Error("file: give the bag to write");
  open();
}

Recorder::~Recorder() {
  try {
    close();
  } catch (...) {
  }
}

std::string Recorder::file() const {
  if (opt_.split_bytes == 0 && opt_.split_ns == 0) return opt_.file;
  // rosbag's split naming: run.bag -> run_0.bag, run_1.bag, ...
  const std::string& f = opt_.file;
  std::string stem = f.size() > 4 && f.ends_with(".bag") ? f.substr(0, f.size() - 4) : f;
  return stem + "_" + std::to_string(part_) + ".bag";
}

void Recorder::open() {
  writer_ = std::make_unique<Writer>(file(), opt_.writer);
}

void Recorder::rotate(int64_t now_ns) {
  writer_->close();
  ++part_;
  started_ns_ = now_ns;
  for (auto& t : topics_) t.connected = false;
  open();
}

size_t Recorder::topic(const std::string& name, const msg::TypeInfo& type) {
  topics_.push_back({name, &type});
  return topics_.size() - 1;
}

void Recorder::add(size_t topic, int64_t time_ns, const void* chunk) {
  if (used_ == batch_.size()) batch_.emplace_back();
  Item& it = batch_[used_++];
  it.time = time_ns;
  it.topic = topic;
  it.wire.clear();
  msg::serialize(*topics_[topic].type, chunk, it.wire);
}

void Recorder::flush(int64_t now_ns) {
  if (!writer_) return;
  if (opt_.split_ns > 0 && now_ns - started_ns_ >= opt_.split_ns) rotate(now_ns);
  order_.resize(used_);
  for (size_t i = 0; i < used_; ++i) order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return batch_[a].time < batch_[b].time; });
  for (size_t i : order_) {
    const Item& it = batch_[i];
    Topic& t = topics_[it.topic];
    if (!t.connected) {
      t.conn = writer_->addConnection(t.name, t.type->name, t.type->md5, t.type->definition, opt_.callerid);
      t.connected = true;
    }
    writer_->write(t.conn, it.time, it.wire.data(), it.wire.size());
    if (opt_.on_write) opt_.on_write(it.topic, it.time, it.wire);
  }
  messages_ += used_;
  used_ = 0;
  writer_->finishChunkOlderThan(now_ns);
  if (opt_.split_bytes > 0 && writer_->bytesWritten() >= opt_.split_bytes) rotate(now_ns);
}

void Recorder::discard() {
  if (!writer_) return;
  used_ = 0;
  auto w = std::move(writer_);
  w->abandon();
}

void Recorder::close() {
  if (!writer_) return;
  if (used_) {
    int64_t last = 0;
    for (size_t i = 0; i < used_; ++i) last = std::max(last, batch_[i].time);
    flush(last);
  }
  auto w = std::move(writer_);
  w->close();
}

// --- Player ------------------------------------------------------------------

Player::Player(const std::string& file, const TopicSelection& topics, int64_t offset_ns) : file_(file) {
  Reader reader(file);
  std::set<std::string> present;
  std::map<std::string, size_t> index;
  for (auto& c : reader.info().connections) {
    present.insert(c.topic);
    // the host's own topics (a catsim bag keeps /clock) are never played: "all" leaves them
    // out, naming one is refused
    if (isReservedTopic(c.topic) || c.topic == kControlTopic) {
      if (!topics.all() && topics.wants(c.topic))
        throw Error(file + ": topics: " + c.topic + " is the host's own topic; a bag cannot play it onto a run");
      if (std::find(left_out_.begin(), left_out_.end(), c.topic) == left_out_.end()) left_out_.push_back(c.topic);
      continue;
    }
    if (!topics.wants(c.topic) || index.count(c.topic)) continue;
    const msg::TypeInfo* t = msg::findType(c.type);
    if (!t) throw Error(file + ": " + c.topic + " has type " + c.type + ", which catsim cannot decode");
    if (c.md5 != t->md5)
      throw Error(file + ": " + c.topic + " has " + c.type + " with MD5 " + c.md5 + ", not catsim's " + t->md5);
    index[c.topic] = topics_.size();
    topics_.push_back({c.topic, t});
  }
  topics.requireIn(present, "in " + file);
  reader.forEach([&](const Message& m) {
    auto it = index.find(m.conn->topic);
    if (it == index.end()) return;
    const msg::TypeInfo& t = *topics_[it->second].type;
    std::string err;
    auto need = msg::decodedSize(t, m.data.data(), m.data.size(), &err);
    if (!need) throw Error(file + ": a " + t.name + " message on " + m.conn->topic + " is malformed: " + err);
    items_.push_back({it->second, m.time_ns + offset_ns, m.data, *need});
  });
  skipped_ = reader.skipped();
}

void Player::decode(const Item& item, void* out) const {
  std::string err;
  if (!msg::deserialize(*topics_[item.topic].type, item.wire.data(), item.wire.size(), out, item.size, &err))
    throw Error(file_ + ": a message on " + topics_[item.topic].name + " is malformed: " + err);
}

}  // namespace catsim::bag
