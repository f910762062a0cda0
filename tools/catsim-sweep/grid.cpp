// Which runs a sweep makes: a grid of arg values (every combination) or a table's rows,
// times the seeds. Every count is known before a run is made, so a grid that would expand
// past kMaxRuns is refused at once.
#include "sweep.hpp"

#include <catsim/csv.hpp>
#include <catsim/files.hpp>
#include <catsim/strings.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace catsim::sweep {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

/// an integer range "a..b" (both ends in), counted before it is made
struct Range {
  int64_t a{0}, b{0};
  [[nodiscard]] uint64_t count() const { return static_cast<uint64_t>(b - a) + 1; }
};

std::optional<Range> parseRange(const std::string& word) {
  size_t dots = word.find("..");
  if (dots == std::string::npos) return std::nullopt;
  auto a = parseInt(word.substr(0, dots)), b = parseInt(word.substr(dots + 2));
  if (!a || !b || *b < *a || *a < -(int64_t{1} << 52) || *b > (int64_t{1} << 52)) return Range{1, 0};
  return Range{*a, *b};
}

/// a grid axis: its name and either its values or a range of integers
struct Axis {
  std::string name;
  std::vector<std::string> values;
  std::optional<Range> range;
  [[nodiscard]] uint64_t count() const { return range ? range->count() : values.size(); }
  [[nodiscard]] std::string at(uint64_t i) const {
    return range ? std::to_string(range->a + static_cast<int64_t>(i)) : values[i];
  }
};

/// --grid 'a=[x,y] b=[1,2]' (also b=1..3): the axes, in the order given
std::vector<Axis> parseGrid(const std::string& text) {
  std::vector<Axis> grid;
  size_t i = 0;
  auto bad = [&](const std::string& what) { throw Error("--grid: " + what + " in '" + clip(text) + "'"); };
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size()) break;
    size_t eq = text.find('=', i);
    if (eq == std::string::npos) bad("expected name=[values] at '" + clip(text.substr(i), 60) + "'");
    Axis ax;
    ax.name = trim(text.substr(i, eq - i));
    if (ax.name.empty() || ax.name.find_first_of(" [],") != std::string::npos) bad("'" + ax.name + "' is no arg name");
    i = eq + 1;
    if (i < text.size() && text[i] == '[') {
      size_t close = text.find(']', i);
      if (close == std::string::npos) bad("no ']' after " + ax.name + "=[");
      for (auto& v : split(text.substr(i + 1, close - i - 1), ','))
        if (!v.empty()) ax.values.push_back(v);
      i = close + 1;
    } else {
      size_t end = text.find_first_of(" \t", i);
      std::string word = text.substr(i, end == std::string::npos ? std::string::npos : end - i);
      i = end == std::string::npos ? text.size() : end;
      ax.range = parseRange(word);
      if (!ax.range)
        ax.values.push_back(word);
      else if (ax.range->b < ax.range->a)
        bad("'" + clip(word, 60) + "' is no range (as 1..10)");
    }
    if (ax.count() == 0) bad(ax.name + " has no values");
    for (auto& g : grid)
      if (g.name == ax.name) bad(ax.name + " given twice");
    grid.push_back(std::move(ax));
  }
  if (grid.empty()) throw Error("--grid: the grid is empty (as 'av_controller=[none,follower_stopper]')");
  return grid;
}

/// --seeds 1..10 or 1,4,7: the parts, counted before they are made
std::vector<Range> parseSeeds(const std::string& text) {
  std::vector<Range> seeds;
  for (auto& part : split(text, ',')) {
    if (auto r = parseRange(part)) {
      if (r->b < r->a || r->a < 0) throw Error("--seeds: '" + clip(part, 60) + "' is no range (as 1..10)");
      seeds.push_back(*r);
    } else {
      auto s = parseInt(part);
      if (!s || *s < 0) throw Error("--seeds: '" + clip(part, 60) + "' is no seed (as 1..10 or 1,4,7)");
      seeds.push_back({*s, *s});
    }
  }
  return seeds;
}

std::string safe(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  return out.empty() ? "_" : out;
}

std::string makeId(const Run& r) {
  std::string id;
  for (auto& k : r.order) id += (id.empty() ? "" : "+") + safe(k) + "=" + safe(r.args.at(k));
  return id + (id.empty() ? "" : "+") + "seed=" + std::to_string(r.seed);
}

/// n * m, or kMaxRuns + 1 once it passes kMaxRuns
uint64_t times(uint64_t n, uint64_t m) {
  if (n == 0 || m == 0) return 0;
  return n > kMaxRuns / m ? kMaxRuns + 1 : n * m;
}

void checkCount(uint64_t n, const std::string& what) {
  if (n > kMaxRuns)
    throw Error(what + " would make more than " + std::to_string(kMaxRuns) +
                " runs (the most one sweep may have); split it into several sweeps");
}

}  // namespace

std::vector<std::string> declaredArgs(const std::string& scenario) {
  std::string text = readTextFile(scenario, "scenario");
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(scenario + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " +
                e.msg);
  }
  std::vector<std::string> names;
  if (doc.IsMap() && doc["args"] && doc["args"].IsMap())
    for (auto it = doc["args"].begin(); it != doc["args"].end(); ++it)
      if (it->first.IsScalar()) names.push_back(it->first.Scalar());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<Run> expandRuns(const RunSpec& spec, const std::vector<std::string>& declared,
                            const std::string& scenario) {
  auto check = [&](const std::string& name, const std::string& where) {
    if (!std::binary_search(declared.begin(), declared.end(), name))
      throw Error(where + ": the scenario " + scenario + " declares no arg '" + printable(clip(name, 100)) +
                  "' (it has: " + join(declared) + ")");
  };
  std::vector<Range> seeds = parseSeeds(spec.seeds);
  uint64_t n_seeds = 0;
  for (auto& r : seeds) n_seeds = std::min(kMaxRuns + 1, n_seeds + r.count());
  checkCount(n_seeds, "--seeds " + clip(spec.seeds, 60));

  // the combinations: a grid's (counted first, the last axis varying fastest) or a table's rows
  std::vector<std::vector<std::pair<std::string, std::string>>> combos;
  if (spec.grid_given) {
    auto grid = parseGrid(spec.grid);
    uint64_t n = 1;
    for (auto& ax : grid) {
      check(ax.name, "--grid");
      n = times(n, ax.count());
    }
    checkCount(times(n, n_seeds), "--grid with --seeds");
    combos.reserve(n);
    for (uint64_t k = 0; k < n; ++k) {
      std::vector<std::pair<std::string, std::string>> c(grid.size());
      uint64_t rest = k;
      for (size_t a = grid.size(); a-- > 0;) {
        c[a] = {grid[a].name, grid[a].at(rest % grid[a].count())};
        rest /= grid[a].count();
      }
      combos.push_back(std::move(c));
    }
  } else if (!spec.table.empty()) {
    // strict CSV: every error at its line and column
    auto t = csv::read(readTextFile(spec.table, "table"), spec.table);
    for (auto& h : t.header) check(h.text, t.at(h).substr(0, t.at(h).size() - 2));
    for (auto& row : t.rows) {
      std::vector<std::pair<std::string, std::string>> c;
      for (size_t k = 0; k < row.size(); ++k) c.emplace_back(t.header[k].text, row[k].text);
      combos.push_back(std::move(c));
      checkCount(times(combos.size(), n_seeds), spec.table + " with --seeds");
    }
    if (combos.empty()) throw Error(spec.table + ": a header and no runs");
  } else {
    combos.emplace_back();
  }
  std::vector<Run> runs;
  runs.reserve(combos.size() * n_seeds);
  for (auto& c : combos)
    for (auto& range : seeds)
      for (int64_t seed = range.a; seed <= range.b; ++seed) {
        Run r;
        for (auto& [k, v] : c) r.order.push_back(k), r.args[k] = v;
        r.seed = seed;
        r.id = makeId(r);
        runs.push_back(std::move(r));
      }
  return runs;
}

json sweepJson(const Sweep& s) {
  json j;
  j["scenario"] = s.scenario;
  j["set"] = s.set;
  j["threads"] = s.threads;
  json runs = json::array();
  for (auto& r : s.runs) {
    json a = json::object();
    for (auto& k : r.order) a[k] = r.args.at(k);
    runs.push_back({{"id", r.id}, {"args", a}, {"seed", r.seed}});
  }
  j["runs"] = runs;
  return j;
}

Sweep sweepFromJson(const json& j) {
  Sweep s;
  s.scenario = j.at("scenario").get<std::string>();
  s.set = j.at("set").get<std::vector<std::string>>();
  s.threads = j.at("threads").get<int>();
  for (auto& r : j.at("runs")) {
    Run run;
    run.id = r.at("id").get<std::string>();
    run.seed = r.at("seed").get<int64_t>();
    for (auto& [k, v] : r.at("args").items()) run.order.push_back(k), run.args[k] = v.get<std::string>();
    s.runs.push_back(run);
  }
  return s;
}

Sweep loadSweep(const fs::path& dir) {
  fs::path sj = dir / "sweep.json";
  if (!fs::exists(sj)) throw Error(dir.string() + ": not a sweep's folder (no sweep.json)");
  try {
    return sweepFromJson(json::parse(readTextFile(sj.string(), "sweep file")));
  } catch (const json::exception& e) {
    throw Error(sj.string() + ": damaged (" + e.what() + ")");
  }
}

}  // namespace catsim::sweep
