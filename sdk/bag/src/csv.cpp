#include <catsim/bag/bag.hpp>

#include <catsim/files.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace catsim::bag {

std::string csvName(const std::string& topic) {
  std::string s = topic;
  for (char& c : s)
    if (c == '/') c = '-';
  while (!s.empty() && s[0] == '-') s.erase(0, 1);
  return s + ".csv";
}

CsvExport exportCsv(const std::string& path, const std::string& dir, const std::vector<std::string>& topics) {
  Reader r(path);
  std::map<std::string, const msg::TypeInfo*> types;
  for (auto& c : r.info().connections) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), c.topic) == topics.end()) continue;
    const msg::TypeInfo* t = msg::findType(c.type);
    if (!t) throw Error(path + ": topic " + c.topic + " has type " + c.type + ", which catsim cannot decode");
    if (c.md5 != t->md5)
      throw Error(path + ": topic " + c.topic + " has " + c.type + " with MD5 " + c.md5 + ", not " + t->md5);
    types[c.topic] = t;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder for the CSVs (" + ec.message() + ")");
  // bagpy builds a table from every row: its columns are the union over all messages, in the
  // order they first appear (arrays grow: Path.poses), empty where a message has no such field.
  // A type of fixed layout has the same columns in every message: named once, then only
  // values; another's rows are matched to the columns of the message before when they agree
  struct Table {
    std::vector<std::string> columns;
    std::map<std::string, size_t> index;
    std::vector<std::string> last_names;  // the layout of the last message with names
    std::vector<size_t> last_pos;         // ... and where its values go
    size_t last_width{0};                 // the row those positions fill
    bool fixed{false}, named{false};
    std::vector<double> times;
    std::vector<std::vector<std::string>> rows;  // values by column position (shorter: empty after)
  };
  std::map<std::string, Table> tables;
  std::vector<uint64_t> buf;
  r.forEach(
      [&](const Message& m) {
        auto it = types.find(m.conn->topic);
        if (it == types.end()) return;
        const msg::TypeInfo* t = it->second;
        const void* data = decode(*t, m, buf, path);
        Table& tb = tables[m.conn->topic];
        std::vector<std::string> row;
        if (tb.named && tb.fixed) {
          row.reserve(tb.columns.size());
          msg::flattenValues(*t, data, row);
        } else {
          auto cols = msg::flatten(*t, data);
          bool same = tb.named && cols.size() == tb.last_names.size();
          for (size_t i = 0; same && i < cols.size(); ++i) same = cols[i].first == tb.last_names[i];
          if (!same) {
            tb.last_names.clear();
            tb.last_pos.clear();
            for (auto& [k, v] : cols) {
              auto [at, added] = tb.index.emplace(k, tb.columns.size());
              if (added) tb.columns.push_back(k);
              tb.last_names.push_back(k);
              tb.last_pos.push_back(at->second);
            }
            tb.last_width = 0;
            for (size_t pos : tb.last_pos) tb.last_width = std::max(tb.last_width, pos + 1);
            tb.named = true;
            tb.fixed = !t->isVariable();
          }
          row.resize(tb.last_width);
          for (size_t i = 0; i < cols.size(); ++i) row[tb.last_pos[i]] = std::move(cols[i].second);
        }
        // Time as bagpy writes it: rospy's Time.to_sec()
        tb.times.push_back(static_cast<double>(m.time_ns / 1000000000) +
                           static_cast<double>(m.time_ns % 1000000000) / 1e9);
        tb.rows.push_back(std::move(row));
      },
      topics);
  CsvExport out;
  out.skipped = r.skipped();
  // each CSV is written beside its final name and renamed when complete: no half-written output
  for (auto& [topic, tb] : tables) {
    fs::path file = fs::path(dir) / csvName(topic);
    std::string f = "Time";
    for (auto& c : tb.columns) f += "," + csvCell(c);
    f += "\n";
    for (size_t r_i = 0; r_i < tb.rows.size(); ++r_i) {
      f += msg::formatDouble(tb.times[r_i]);
      const auto& row = tb.rows[r_i];
      for (size_t c = 0; c < tb.columns.size(); ++c) {
        f += ',';
        if (c < row.size()) f += csvCell(row[c]);
      }
      f += '\n';
    }
    writeTextFileAtomically(file.string(), f);
    out.files.push_back((fs::path(dir) / csvName(topic)).string());
  }
  return out;
}

}  // namespace catsim::bag
