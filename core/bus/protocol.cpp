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
  std::string err;
  void* p = requests.loan(static_cast<uint32_t>(size), err);
  if (!p) return false;
  auto* m = new (p) msg::std_msgs::String{};
  char* tail = static_cast<char*>(p) + sizeof(msg::std_msgs::String);
  std::memcpy(tail, text.data(), text.size());
  m->data.bind(tail, static_cast<uint32_t>(text.size()));
  requests.publish(p, static_cast<uint32_t>(size), -1);
  return true;
}

bool parseRequest(const std::string& text, std::string& op, std::string& topic, std::string& type, std::string& runtime,
                  uint32_t* max_hz) {
  std::istringstream in(text);
  if (!(in >> op >> topic >> type >> runtime)) return false;
  if (max_hz) {
    *max_hz = 0;
    std::string extra;
    if (in >> extra && extra.starts_with("hz=")) {
      auto n = parseInt(extra.substr(3));
      if (n && *n > 0 && *n <= 100000) *max_hz = static_cast<uint32_t>(*n);
    }
  }
  return op == "offer" || op == "listen";
}

std::string writeGraph(const Graph& g, size_t max_bytes) {
  // an emitter quotes whatever a name holds, so a reader always gets the names back
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "host_pid" << YAML::Value << g.host_pid;
  out << YAML::Key << "scenario" << YAML::Value << YAML::DoubleQuoted << g.scenario;
  out << YAML::Key << "step_ns" << YAML::Value << g.step_ns;
  out << YAML::Key << "topics" << YAML::Value << YAML::BeginSeq;
  for (auto& t : g.topics) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << t.name << YAML::Key << "type" << YAML::Value << t.type;
    out << YAML::Key << "max_size" << YAML::Value << t.max_size;
    out << YAML::Key << "publishers" << YAML::Value << YAML::Flow << t.publishers;
    out << YAML::Key << "subscribers" << YAML::Value << YAML::Flow << t.subscribers;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  std::string text = out.c_str();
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
