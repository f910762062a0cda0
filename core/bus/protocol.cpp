#include "protocol.hpp"

#include <catsim/msg/std_msgs.hpp>
#include <catsim/strings.hpp>

#include <yaml-cpp/yaml.h>

#include <cstring>
#include <new>
#include <sstream>

namespace catsim::core {

bool sendRequest(Bus::Pub& requests, const std::string& op, const std::string& topic, const std::string& type,
                 const std::string& runtime, uint32_t max_hz) {
  std::string text = op + " " + topic + " " + type + " " + runtime;
  if (max_hz) text += " hz=" + std::to_string(max_hz);
  size_t size = sizeof(msg::std_msgs::String) + text.size();
  if (size > kRequestMaxBytes) return false;
  auto loaned = requests.loan(static_cast<uint32_t>(size));
  if (!loaned) return false;
  void* p = *loaned;
  auto* m = new (p) msg::std_msgs::String{};
  char* tail = static_cast<char*>(p) + sizeof(msg::std_msgs::String);
  std::memcpy(tail, text.data(), text.size());
  m->data.bind(tail, static_cast<uint32_t>(text.size()));
  requests.publish(p, static_cast<uint32_t>(size), -1);
  return true;
}

Result<Request> parseRequest(const std::string& text) {
  std::istringstream in(text);
  Request r;
  if (!(in >> r.op >> r.topic >> r.type >> r.runtime)) return refuse("not OP TOPIC TYPE RUNTIME");
  if (r.op != "offer" && r.op != "listen") return refuse("no such request: " + r.op);
  std::string extra;
  if (in >> extra && extra.starts_with("hz=")) {
    auto n = parseInt(extra.substr(3));
    if (n && *n > 0 && *n <= 100000) r.max_hz = static_cast<uint32_t>(*n);
  }
  return r;
}

namespace {
/// a YAML double-quoted scalar: quotes, backslashes and control characters escaped, every
/// other byte as it is (what yaml-cpp's emitter does for names, at a fraction of its cost:
/// a 2000-car graph has 12 000 topics)
void quoted(std::string& out, std::string_view s) {
  static const char* hex = "0123456789abcdef";
  out += '"';
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  out += '"';
}
void quotedList(std::string& out, const std::vector<std::string>& v) {
  out += '[';
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    quoted(out, v[i]);
  }
  out += ']';
}
}  // namespace

std::string writeGraph(const Graph& g, size_t max_bytes) {
  // the head by an emitter (it quotes whatever a path holds), one flow map a topic by hand
  YAML::Emitter head;
  head << YAML::BeginMap << YAML::Key << "host_pid" << YAML::Value << g.host_pid;
  head << YAML::Key << "scenario" << YAML::Value << YAML::DoubleQuoted << g.scenario;
  head << YAML::Key << "step_ns" << YAML::Value << g.step_ns << YAML::EndMap;
  std::string text = head.c_str();
  text += "\ntopics:";
  if (g.topics.empty()) text += " []";
  for (auto& t : g.topics) {
    text += "\n  - {name: ";
    quoted(text, t.name);
    text += ", type: ";
    quoted(text, t.type);
    text += ", max_size: " + std::to_string(t.max_size) + ", publishers: ";
    quotedList(text, t.publishers);
    text += ", subscribers: ";
    quotedList(text, t.subscribers);
    text += '}';
  }
  text += '\n';
  if (text.size() > max_bytes) {
    // whole topic lines only, so what remains still reads
    size_t cut = text.rfind('\n', max_bytes > 32 ? max_bytes - 32 : 0);
    text = text.substr(0, cut == std::string::npos ? 0 : cut) + "\n# (truncated)\n";
  }
  return text;
}

namespace {
/// reads what quoted() wrote at `at` ("..." with \\, \" and \xNN); false when it is not that
bool readQuoted(std::string_view t, size_t& at, std::string& out) {
  if (at >= t.size() || t[at] != '"') return false;
  out.clear();
  for (++at; at < t.size(); ++at) {
    char c = t[at];
    if (c == '"') {
      ++at;
      return true;
    }
    if (c != '\\') {
      out += c;
      continue;
    }
    if (++at >= t.size()) return false;
    if (t[at] == '"' || t[at] == '\\') {
      out += t[at];
    } else if (t[at] == 'x' && at + 2 < t.size()) {
      auto hex = [](char h) { return h >= 'a' ? h - 'a' + 10 : h >= 'A' ? h - 'A' + 10 : h - '0'; };
      out += static_cast<char>(hex(t[at + 1]) * 16 + hex(t[at + 2]));
      at += 2;
    } else {
      return false;  // an escape quoted() does not write: let YAML read it
    }
  }
  return false;
}
bool expect(std::string_view t, size_t& at, std::string_view what) {
  if (t.substr(at, what.size()) != what) return false;
  at += what.size();
  return true;
}
bool readList(std::string_view t, size_t& at, std::vector<std::string>& out) {
  if (!expect(t, at, "[")) return false;
  std::string s;
  while (at < t.size() && t[at] != ']') {
    if (!out.empty() && !expect(t, at, ", ")) return false;
    if (!readQuoted(t, at, s)) return false;
    out.push_back(s);
  }
  return expect(t, at, "]");
}
/// one topic line as writeGraph writes it; false when it is not exactly that
bool readTopicLine(std::string_view t, GraphTopic& r) {
  size_t at = 0;
  if (!expect(t, at, "  - {name: ") || !readQuoted(t, at, r.name) || !expect(t, at, ", type: ") ||
      !readQuoted(t, at, r.type) || !expect(t, at, ", max_size: "))
    return false;
  size_t digits = at;
  while (at < t.size() && t[at] >= '0' && t[at] <= '9') ++at;
  auto n = parseInt(std::string(t.substr(digits, at - digits)));
  if (!n || *n < 0 || *n > 0xffffffffLL) return false;
  r.max_size = static_cast<uint32_t>(*n);
  return expect(t, at, ", publishers: ") && readList(t, at, r.publishers) && expect(t, at, ", subscribers: ") &&
         readList(t, at, r.subscribers) && expect(t, at, "}") && at == t.size();
}
}  // namespace

std::optional<Graph> readWrittenGraph(const std::string& text) {
  size_t topics = text.find("\ntopics:");
  if (topics == std::string::npos) return std::nullopt;
  Graph g;
  try {
    YAML::Node head = YAML::Load(text.substr(0, topics));
    if (!head.IsMap()) return std::nullopt;
    if (head["host_pid"]) g.host_pid = head["host_pid"].as<int64_t>();
    if (head["scenario"]) g.scenario = head["scenario"].as<std::string>();
    if (head["step_ns"]) g.step_ns = head["step_ns"].as<int64_t>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  std::string_view t(text);
  size_t at = topics + 8;  // past "\ntopics:"
  if (t.substr(at, 4) == " []\n") return at + 4 == t.size() ? std::optional<Graph>(g) : std::nullopt;
  if (!expect(t, at, "\n")) return std::nullopt;
  while (at < t.size()) {
    size_t end = t.find('\n', at);
    if (end == std::string::npos) return std::nullopt;
    std::string_view line = t.substr(at, end - at);
    at = end + 1;
    if (line == "# (truncated)") break;
    GraphTopic r;
    if (!readTopicLine(line, r)) return std::nullopt;
    g.topics.push_back(std::move(r));
  }
  return g;
}

std::optional<Graph> readGraph(const std::string& text) {
  if (auto g = readWrittenGraph(text)) return g;
  try {
    YAML::Node n = YAML::Load(text);
    if (!n.IsMap()) return std::nullopt;
    Graph g;
    if (n["host_pid"]) g.host_pid = n["host_pid"].as<int64_t>();
    if (n["scenario"]) g.scenario = n["scenario"].as<std::string>();
    if (n["step_ns"]) g.step_ns = n["step_ns"].as<int64_t>();
    for (const auto& t : n["topics"]) {
      GraphTopic r;
      r.name = t["name"].as<std::string>();
      r.type = t["type"].as<std::string>();
      r.max_size = t["max_size"].as<uint32_t>();
      for (const auto& x : t["publishers"]) r.publishers.push_back(x.as<std::string>());
      for (const auto& x : t["subscribers"]) r.subscribers.push_back(x.as<std::string>());
      g.topics.push_back(std::move(r));
    }
    return g;
  } catch (const YAML::Exception&) {
    return std::nullopt;  // a graph we cannot read: the caller falls back to discovery alone
  }
}

}  // namespace catsim::core
