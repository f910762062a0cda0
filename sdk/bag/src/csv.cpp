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
  // order they first appear (arrays grow: Path.poses), empty where a message has no such field
  struct Table {
    std::vector<std::string> columns;
    std::map<std::string, size_t> index;
    std::vector<std::pair<double, std::vector<std::pair<std::string, std::string>>>> rows;
  };
  std::map<std::string, Table> tables;
  std::vector<uint64_t> buf;
  r.forEach(
      [&](const Message& m) {
        auto it = types.find(m.conn->topic);
        if (it == types.end()) return;
        const msg::TypeInfo* t = it->second;
        auto cols = msg::flatten(*t, decode(*t, m, buf, path));
        Table& tb = tables[m.conn->topic];
        for (auto& [k, v] : cols)
          if (tb.index.emplace(k, tb.columns.size()).second) tb.columns.push_back(k);
        // Time as bagpy writes it: rospy's Time.to_sec()
        double t_s = static_cast<double>(m.time_ns / 1000000000) + static_cast<double>(m.time_ns % 1000000000) / 1e9;
        tb.rows.emplace_back(t_s, std::move(cols));
      },
      topics);
  CsvExport out;
  out.skipped = r.skipped();
  // each CSV is written beside its final name and renamed when complete: no half-written output
  for (auto& [topic, tb] : tables) {
    fs::path file = fs::path(dir) / csvName(topic);
    std::ostringstream f;
    f << "Time";
    for (auto& c : tb.columns) f << "," << csvCell(c);
    f << "\n";
    std::vector<std::string> cells(tb.columns.size());
    for (auto& [t_s, cols] : tb.rows) {
      std::fill(cells.begin(), cells.end(), std::string());
      for (auto& [k, v] : cols) cells[tb.index[k]] = v;
      f << msg::formatDouble(t_s);
      for (auto& c : cells) f << "," << csvCell(c);
      f << "\n";
    }
    writeTextFileAtomically(file.string(), f.str());
    out.files.push_back((fs::path(dir) / csvName(topic)).string());
  }
  return out;
}

}  // namespace catsim::bag
