// The results of a sweep: DIR/results.csv with a row per run (its args, seed, status and
// every number of the summary.json it wrote, whatever wrote it), the table on stdout, and a
// figure of one metric by one arg.
#include "sweep.hpp"

#include <catsim/files.hpp>
#include <catsim/plot/plot.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace catsim::sweep {

namespace {

/// every number of the first summary.json under the run's folder, in its order
std::vector<std::pair<std::string, double>> summaryOf(const fs::path& run) {
  std::vector<std::pair<std::string, double>> m;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(run, ec); it != fs::recursive_directory_iterator(); ++it) {
    if (it->path().filename() != "summary.json") continue;
    try {
      auto j = json::parse(readTextFile(it->path().string(), "summary"));
      for (auto& [k, v] : j.items())
        if (v.is_number()) m.emplace_back(k, v.get<double>());
    } catch (...) {
    }
    break;
  }
  return m;
}

const double* metricOf(const Row& r, const std::string& name) {
  for (auto& [k, v] : r.metrics)
    if (k == name) return &v;
  return nullptr;
}

const char* statusOf(const Row& r) {
  return r.exit < 0 ? "missing" : r.exit == 0 ? "ok" : "failed";
}

}  // namespace

std::vector<Row> collect(const fs::path& dir) {
  Sweep s = loadSweep(dir);
  std::vector<Row> rows;
  std::vector<std::string> arg_names, metric_names;
  for (auto& r : s.runs) {
    Row row;
    row.run = r;
    for (auto& k : r.order)
      if (std::find(arg_names.begin(), arg_names.end(), k) == arg_names.end()) arg_names.push_back(k);
    fs::path st = dir / r.id / "status.json";
    if (fs::exists(st)) {
      try {
        auto j = json::parse(readTextFile(st.string(), "status file"));
        row.exit = j.at("exit").get<int>();
        row.wall = j.at("wall_time_s").get<double>();
        if (j.contains("error")) row.error = j["error"].get<std::string>();
      } catch (const json::exception& e) {
        row.exit = 1;
        row.error = st.string() + ": damaged (" + e.what() + ")";
      }
      row.metrics = summaryOf(dir / r.id);
      for (auto& [k, v] : row.metrics)
        if (std::find(metric_names.begin(), metric_names.end(), k) == metric_names.end()) metric_names.push_back(k);
    }
    rows.push_back(row);
  }
  std::ostringstream csv;
  csv << "run";
  for (auto& a : arg_names) csv << "," << csvCell(a);
  csv << ",seed,status,exit,run_wall_s";
  for (auto& m : metric_names) csv << "," << csvCell(m);
  csv << ",error\n";
  for (auto& r : rows) {
    csv << csvCell(r.run.id);
    for (auto& a : arg_names) csv << "," << csvCell(r.run.args.count(a) ? r.run.args.at(a) : "");
    csv << "," << r.run.seed << "," << statusOf(r) << "," << r.exit << "," << r.wall;
    for (auto& m : metric_names) {
      csv << ",";
      if (auto* v = metricOf(r, m)) csv << *v;
    }
    csv << "," << csvCell(r.error) << "\n";
  }
  writeTextFileAtomically((dir / "results.csv").string(), csv.str());
  return rows;
}

void printTable(const std::vector<Row>& rows) {
  // every metric some run has, in the order the summaries give them
  std::vector<std::string> shown;
  for (auto& r : rows)
    for (auto& [k, v] : r.metrics)
      if (std::find(shown.begin(), shown.end(), k) == shown.end()) shown.push_back(k);
  size_t idw = 10;
  for (auto& r : rows) idw = std::max(idw, r.run.id.size());
  std::printf("%-*s %7s %8s", static_cast<int>(idw), "run", "status", "wall s");
  for (auto& k : shown) std::printf(" %*s", static_cast<int>(std::max<size_t>(k.size(), 8)), k.c_str());
  std::printf("\n");
  for (auto& r : rows) {
    std::printf("%-*s %7s %8.2f", static_cast<int>(idw), r.run.id.c_str(), statusOf(r), r.wall);
    for (auto& k : shown) {
      int w = static_cast<int>(std::max<size_t>(k.size(), 8));
      if (auto* v = metricOf(r, k))
        std::printf(" %*.3g", w, *v);
      else
        std::printf(" %*s", w, "-");
    }
    std::printf("\n");
  }
}

void figure(const std::vector<Row>& rows, const std::string& file, const std::string& metric, const std::string& by) {
  // x: the arg's value when numeric, else the value's place in order of appearance
  auto valueOf = [&](const Row& r) { return by == "seed" ? std::to_string(r.run.seed) : r.run.args.at(by); };
  std::vector<std::string> cats;
  bool numeric = true;
  for (auto& r : rows)
    if (r.run.args.count(by) || by == "seed") {
      std::string v = valueOf(r);
      if (!parseDouble(v)) numeric = false;
      if (std::find(cats.begin(), cats.end(), v) == cats.end()) cats.push_back(v);
    }
  if (cats.empty()) throw Error("--by: no run has an arg '" + by + "'");
  std::vector<std::pair<double, double>> points;
  for (auto& r : rows) {
    const double* m = metricOf(r, metric);
    if (r.exit != 0 || !m) continue;
    std::string v = valueOf(r);
    double x = numeric ? *parseDouble(v) : static_cast<double>(std::find(cats.begin(), cats.end(), v) - cats.begin());
    points.emplace_back(x, *m);
  }
  if (points.empty()) throw Error("--metric: no finished run has '" + metric + "' in its summary.json");
  std::stable_sort(points.begin(), points.end(), [](auto& a, auto& b) { return a.first < b.first; });
  plot::Series s;
  s.label = metric;
  for (auto& [x, y] : points) s.t.push_back(x), s.y.push_back(y);
  plot::Options o;
  o.xlabel = by;
  o.ylabel = metric;
  o.title = metric + " by " + by;
  if (!numeric) {
    o.title += " (";
    for (size_t i = 0; i < cats.size(); ++i) o.title += (i ? ", " : "") + std::to_string(i) + ": " + cats[i];
    o.title += ")";
  }
  plot::draw({s}, o, file);
}

}  // namespace catsim::sweep
