// Prints, for every SDK message type, its name, MD5, definition, the ROS 1
// bytes of pattern-filled messages (variable arrays 2, 0 and 1 long, the last with awkward
// strings), their flattened fields and their bagpy columns, as JSON lines for
// check_ros_msgs.py to compare against Debian's ROS message classes and bagpy's algorithm.
#include "../support/msg_pattern.hpp"

#include <catsim/msg/bagpy.hpp>

#include <catsim/msg/types.hpp>

#include <cstdio>
#include <string>

static std::string json(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\')
      o += '\\', o += static_cast<char>(c);
    else if (c == '\n')
      o += "\\n";
    else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else
      o += static_cast<char>(c);
  }
  return o + "\"";
}

int main() {
  const catsim::test::Pattern patterns[] = {{2, false}, {0, false}, {1, true}};
  for (const catsim::msg::TypeInfo* t : catsim::msg::allTypes())
    for (const auto& pattern : patterns) {
      size_t size = 0;
      auto buf = catsim::test::patternMessage(*t, &size, pattern);
      std::string wire;
      catsim::msg::serialize(*t, buf.data(), wire);
      std::string hex;
      for (unsigned char c : wire) {
        char b[3];
        std::snprintf(b, sizeof b, "%02x", c);
        hex += b;
      }
      std::string fields = "[";
      bool first = true;
      for (auto& [k, v] : catsim::msg::flatten(*t, buf.data())) {
        fields += (first ? "" : ",") + std::string("[") + json(k) + "," + json(v) + "]";
        first = false;
      }
      fields += "]";
      std::vector<std::string> names, cells;
      catsim::msg::bagpyRow(*t, buf.data(), &names, cells);
      std::string bagpy = "[";
      for (size_t i = 0; i < names.size(); ++i)
        bagpy += (i ? "," : "") + std::string("[") + json(names[i]) + "," + json(cells[i]) + "]";
      bagpy += "]";
      std::printf("{\"type\":%s,\"md5\":%s,\"definition\":%s,\"bytes\":\"%s\",\"fields\":%s,\"bagpy\":%s}\n",
                  json(t->name).c_str(), json(t->md5).c_str(), json(t->definition).c_str(), hex.c_str(), fields.c_str(),
                  bagpy.c_str());
    }
  return 0;
}
