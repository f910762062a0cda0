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

std::optional<Graph> readGraph(const std::string& text) {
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
