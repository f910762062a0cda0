// catsim-sweep: many runs of one scenario, each an isolated host, on all cores or as a Slurm
// job array; resumable; collected into one table and a figure.
#include <catsim/client/client.hpp>
#include <catsim/files.hpp>
#include <catsim/plot/plot.hpp>
#include <catsim/strings.hpp>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using catsim::Error;
using Clock = std::chrono::steady_clock;

namespace {

const char* kUsage =
    "usage: catsim-sweep SCENARIO [--grid 'a=[x,y] b=[1,2]'] [--table runs.csv] [--seeds 1..10]\n"
    "                    [--set name:=value ...] [--jobs N] [--threads N] --out DIR\n"
    "                    [--slurm [--partition P] [--time T] [--cpus-per-task C] [--chunk K] [--max-running K]\n"
    "                     [--wait]]\n"
    "       catsim-sweep collect DIR [--figure FILE.png --metric NAME --by ARG]\n"
    "\n"
    "Runs SCENARIO once for each combination of the grid's values (or each row of the table)\n"
    "and each seed, every run an isolated catsim-host (catsim-host --isolated), --jobs at a\n"
    "time (default: the machine's cores / --threads, --threads default 1). Each run's outputs\n"
    "go to DIR/<run-id>/ once it has ended (args.json, status.json, stdout.txt with --stats,\n"
    "stderr.txt, and what the scenario writes: its `out` arg, when it declares one, is the\n"
    "run's folder). A failed run is recorded and the others go on; a second call runs only\n"
    "what is missing or failed. At the end, DIR/results.csv has a row per run: its args and\n"
    "every number of the summary.json it wrote.\n"
    "\n"
    "  --grid 'a=[x,y] b=[1,2]'   values of scenario args, every combination\n"
    "  --table runs.csv           one run per row; the header names the args\n"
    "  --seeds 1..10 | 1,4,7      seeds (default: 0)\n"
    "  --set name:=value          an arg every run gets\n"
    "  --slurm                    submit as a Slurm job array (sbatch --array) instead\n"
    "  collect DIR                writes DIR/results.csv again (and a figure of --metric by --by)\n";

struct Run {
  std::string id;
  std::map<std::string, std::string> args;  // grid/table args (in the order given)
  std::vector<std::string> order;
  int64_t seed{0};
};

struct Sweep {
  std::string scenario;
  std::vector<std::string> set;  // name:=value for every run
  std::vector<Run> runs;
  int threads{1};
};

std::string trim(std::string s) {
  auto b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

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

/// the args a scenario declares (its top-level args: map)
std::set<std::string> declaredArgs(const std::string& scenario) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(scenario);
  } catch (const YAML::BadFile&) {
    throw Error(scenario + ": cannot read the scenario");
  } catch (const YAML::Exception& e) {
    throw Error(scenario + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  std::set<std::string> names;
  if (doc.IsMap() && doc["args"] && doc["args"].IsMap())
    for (auto it = doc["args"].begin(); it != doc["args"].end(); ++it) names.insert(it->first.as<std::string>());
  return names;
}

/// --grid 'a=[x,y] b=[1,2]' (also b=1..3): name -> values, in the order given
std::vector<std::pair<std::string, std::vector<std::string>>> parseGrid(const std::string& text) {
  std::vector<std::pair<std::string, std::vector<std::string>>> grid;
  size_t i = 0;
  auto bad = [&](const std::string& what) { throw Error("--grid: " + what + " in '" + text + "'"); };
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size()) break;
    size_t eq = text.find('=', i);
    if (eq == std::string::npos) bad("expected name=[values] at '" + text.substr(i) + "'");
    std::string name = trim(text.substr(i, eq - i));
    if (name.empty() || name.find_first_of(" [],") != std::string::npos) bad("'" + name + "' is no arg name");
    i = eq + 1;
    std::vector<std::string> values;
    if (i < text.size() && text[i] == '[') {
      size_t close = text.find(']', i);
      if (close == std::string::npos) bad("no ']' after " + name + "=[");
      for (auto& v : split(text.substr(i + 1, close - i - 1), ','))
        if (!v.empty()) values.push_back(v);
      i = close + 1;
    } else {
      size_t end = text.find_first_of(" \t", i);
      std::string word = text.substr(i, end == std::string::npos ? std::string::npos : end - i);
      i = end == std::string::npos ? text.size() : end;
      size_t dots = word.find("..");
      if (dots == std::string::npos) {
        values.push_back(word);
      } else {
        auto a = catsim::parseInt(word.substr(0, dots)), b = catsim::parseInt(word.substr(dots + 2));
        if (!a || !b || *b < *a || *b - *a > 100000) bad("'" + word + "' is no range (as 1..10)");
        for (int64_t k = *a; k <= *b; ++k) values.push_back(std::to_string(k));
      }
    }
    if (values.empty()) bad(name + " has no values");
    for (auto& [n, v] : grid)
      if (n == name) bad(name + " given twice");
    grid.emplace_back(name, values);
  }
  if (grid.empty()) throw Error("--grid: the grid is empty (as 'av_controller=[none,follower_stopper]')");
  return grid;
}

std::vector<int64_t> parseSeeds(const std::string& text) {
  std::vector<int64_t> seeds;
  for (auto& part : split(text, ',')) {
    size_t dots = part.find("..");
    if (dots == std::string::npos) {
      auto s = catsim::parseInt(part);
      if (!s || *s < 0) throw Error("--seeds: '" + part + "' is no seed (as 1..10 or 1,4,7)");
      seeds.push_back(*s);
    } else {
      auto a = catsim::parseInt(part.substr(0, dots)), b = catsim::parseInt(part.substr(dots + 2));
      if (!a || !b || *a < 0 || *b < *a || *b - *a > 100000)
        throw Error("--seeds: '" + part + "' is no range (as 1..10)");
      for (int64_t k = *a; k <= *b; ++k) seeds.push_back(k);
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

void writeAtomically(const fs::path& file, const std::string& text) {
  catsim::writeTextFileAtomically(file.string(), text);
}

std::string readText(const fs::path& p) {
  return catsim::readTextFile(p.string(), "sweep file");
}

/// this program's path
std::string selfProgram() {
  char self[4096];
  ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  return n > 0 ? std::string(self, static_cast<size_t>(n)) : "catsim-sweep";
}

/// the catsim-host next to this program (or on PATH)
std::string hostProgram() {
  fs::path p = fs::path(selfProgram()).parent_path() / "catsim-host";
  return fs::exists(p) ? p.string() : "catsim-host";
}

/// one run: an isolated host, its outputs into DIR/.<id>.part, renamed to DIR/<id> at the end
bool runOne(const Sweep& s, const Run& r, const fs::path& dir, const std::string& host, bool has_out) {
  fs::path part = dir / ("." + r.id + ".part"), done = dir / r.id;
  fs::remove_all(part);
  fs::create_directories(part);
  std::vector<std::string> argv{host, fs::absolute(s.scenario).string()};
  for (auto& k : r.order) argv.push_back(k + ":=" + r.args.at(k));
  for (auto& a : s.set) argv.push_back(a);
  if (has_out) argv.push_back("out:=" + done.string());
  for (const std::string& a :
       {std::string("--seed"), std::to_string(r.seed), std::string("--threads"), std::to_string(s.threads),
        std::string("--isolated"), std::string("--no-broker"), std::string("--quiet"), std::string("--stats")})
    argv.push_back(a);
  json args;
  args["scenario"] = s.scenario;
  for (auto& k : r.order) args["args"][k] = r.args.at(k);
  args["set"] = s.set;
  args["seed"] = r.seed;
  args["command"] = argv;
  writeAtomically(part / "args.json", args.dump(2) + "\n");

  // the scenario writes into the run's final folder (out:=DIR/<id>): point that name at
  // the part folder while it runs
  fs::remove_all(done);
  std::error_code ec;
  fs::create_directory_symlink(part.filename(), done, ec);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, (part / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, (part / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&fa, part.c_str());
  std::vector<char*> a;
  for (auto& x : argv) a.push_back(const_cast<char*>(x.c_str()));
  a.push_back(nullptr);
  // a process group of its own: Ctrl-C at the terminal reaches the sweep, which starts no
  // new run, and the runs under way end as they would (not cut short and taken for whole)
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  auto t0 = Clock::now();
  pid_t pid = -1;
  int status = 0;
  int spawned = posix_spawn(&pid, a[0], &fa, &attr, a.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (spawned == 0)
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  int code = spawned != 0 ? 127 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  // the error, if any: the host's one line
  std::string error;
  if (code != 0) {
    std::istringstream err(readText(part / "stderr.txt"));
    for (std::string line; std::getline(err, line);)
      if (line.find("error:") != std::string::npos) error = line;
    if (error.empty() && spawned != 0) error = host + ": cannot start (" + std::strerror(spawned) + ")";
    if (error.empty()) error = "exit status " + std::to_string(code);
  }
  json st{{"exit", code}, {"wall_time_s", wall}};
  if (!error.empty()) st["error"] = error;
  writeAtomically(part / "status.json", st.dump(2) + "\n");
  fs::remove(done, ec);
  fs::rename(part, done);
  return code == 0;
}

bool finished(const fs::path& dir, const Run& r) {
  fs::path st = dir / r.id / "status.json";
  if (!fs::is_regular_file(st)) return false;
  try {
    return json::parse(readText(st)).at("exit").get<int>() == 0;
  } catch (...) {
    return false;
  }
}

struct Progress {
  size_t total{0}, done{0}, failed{0}, skipped{0};
  Clock::time_point start{Clock::now()};
  bool tty{static_cast<bool>(::isatty(STDERR_FILENO))};
  std::mutex m;
  void report(const Run& r, bool ok) {
    std::lock_guard<std::mutex> lock(m);
    ++done;
    if (!ok) ++failed;
    double el = std::chrono::duration<double>(Clock::now() - start).count();
    double eta = done > 0 ? el / static_cast<double>(done) * static_cast<double>(total - done) : 0;
    if (tty) {
      int width = 30, fill = static_cast<int>(width * static_cast<double>(done) / static_cast<double>(total));
      std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %zu failed, %.0f s, ETA %.0f s  ", std::string(fill, '=').c_str(),
                   std::string(width - fill, ' ').c_str(), done, total, failed, el, eta);
      if (done == total) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "catsim-sweep: %zu/%zu %s %s (ETA %.0f s)\n", done, total, ok ? "done" : "FAILED",
                   r.id.c_str(), eta);
    }
  }
};

/// runs the given runs (indices into s.runs) `jobs` at a time; returns the number that failed
size_t runAll(const Sweep& s, const std::vector<size_t>& which, const fs::path& dir, int jobs) {
  std::string host = hostProgram();
  bool has_out = declaredArgs(s.scenario).count("out") > 0;
  Progress p;
  p.total = which.size();
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j)
    pool.emplace_back([&] {
      for (;;) {
        size_t k = next.fetch_add(1);
        if (k >= which.size() || catsim::client::stopRequested()) return;
        const Run& r = s.runs[which[k]];
        bool ok = runOne(s, r, dir, host, has_out);
        p.report(r, ok);
      }
    });
  for (auto& t : pool) t.join();
  return p.failed;
}

// --- collect -------------------------------------------------------------------------------

/// every number of the first summary.json under the run's folder
std::map<std::string, double> summaryOf(const fs::path& run) {
  std::map<std::string, double> m;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(run, ec); it != fs::recursive_directory_iterator(); ++it) {
    if (it->path().filename() != "summary.json") continue;
    try {
      auto j = json::parse(readText(it->path()));
      for (auto& [k, v] : j.items())
        if (v.is_number()) m[k] = v.get<double>();
    } catch (...) {
    }
    break;
  }
  return m;
}

struct Row {
  Run run;
  int exit{-1};
  double wall{0};
  std::string error;
  std::map<std::string, double> metrics;
};

std::vector<Row> collect(const fs::path& dir) {
  fs::path sj = dir / "sweep.json";
  if (!fs::exists(sj)) throw Error(dir.string() + ": not a sweep's folder (no sweep.json)");
  Sweep s = sweepFromJson(json::parse(readText(sj)));
  std::vector<Row> rows;
  std::vector<std::string> arg_names, metric_names;
  for (auto& r : s.runs) {
    Row row;
    row.run = r;
    for (auto& k : r.order)
      if (std::find(arg_names.begin(), arg_names.end(), k) == arg_names.end()) arg_names.push_back(k);
    fs::path st = dir / r.id / "status.json";
    if (fs::exists(st)) {
      auto j = json::parse(readText(st));
      row.exit = j.at("exit").get<int>();
      row.wall = j.at("wall_time_s").get<double>();
      if (j.contains("error")) row.error = j["error"].get<std::string>();
      row.metrics = summaryOf(dir / r.id);
      for (auto& [k, v] : row.metrics)
        if (std::find(metric_names.begin(), metric_names.end(), k) == metric_names.end()) metric_names.push_back(k);
    }
    rows.push_back(row);
  }
  std::ostringstream csv;
  csv << "run";
  for (auto& a : arg_names) csv << "," << catsim::csvCell(a);
  csv << ",seed,status,exit,run_wall_s";
  for (auto& m : metric_names) csv << "," << catsim::csvCell(m);
  csv << ",error\n";
  for (auto& r : rows) {
    csv << catsim::csvCell(r.run.id);
    for (auto& a : arg_names) csv << "," << catsim::csvCell(r.run.args.count(a) ? r.run.args.at(a) : "");
    csv << "," << r.run.seed << ","
        << (r.exit < 0    ? "missing"
            : r.exit == 0 ? "ok"
                          : "failed")
        << "," << r.exit << "," << r.wall;
    for (auto& m : metric_names) {
      csv << ",";
      if (r.metrics.count(m)) csv << r.metrics.at(m);
    }
    csv << "," << catsim::csvCell(r.error) << "\n";
  }
  writeAtomically(dir / "results.csv", csv.str());
  return rows;
}

void printTable(const std::vector<Row>& rows) {
  const char* keys[] = {"speed_std_mps", "speed_mean_mps", "hard_braking_events",
                        "min_gap_m",     "collisions",     "fuel_proxy_kj_per_km"};
  std::vector<std::string> shown;
  for (auto k : keys)
    for (auto& r : rows)
      if (r.metrics.count(k)) {
        shown.push_back(k);
        break;
      }
  size_t idw = 10;
  for (auto& r : rows) idw = std::max(idw, r.run.id.size());
  std::printf("%-*s %7s %8s", static_cast<int>(idw), "run", "status", "wall s");
  for (auto& k : shown) std::printf(" %*s", static_cast<int>(std::max<size_t>(k.size(), 8)), k.c_str());
  std::printf("\n");
  for (auto& r : rows) {
    std::printf("%-*s %7s %8.2f", static_cast<int>(idw), r.run.id.c_str(),
                r.exit < 0    ? "missing"
                : r.exit == 0 ? "ok"
                              : "failed",
                r.wall);
    for (auto& k : shown) {
      int w = static_cast<int>(std::max<size_t>(k.size(), 8));
      if (r.metrics.count(k))
        std::printf(" %*.3g", w, r.metrics.at(k));
      else
        std::printf(" %*s", w, "-");
    }
    std::printf("\n");
  }
}

void figure(const std::vector<Row>& rows, const std::string& file, const std::string& metric, const std::string& by) {
  // x: the arg's value when numeric, else the value's place in order of appearance
  std::vector<std::string> cats;
  bool numeric = true;
  for (auto& r : rows)
    if (r.run.args.count(by) || by == "seed") {
      std::string v = by == "seed" ? std::to_string(r.run.seed) : r.run.args.at(by);
      if (!catsim::parseDouble(v)) numeric = false;
      if (std::find(cats.begin(), cats.end(), v) == cats.end()) cats.push_back(v);
    }
  if (cats.empty()) throw Error("--by: no run has an arg '" + by + "'");
  catsim::plot::Series s;
  s.label = metric;
  for (auto& r : rows) {
    if (r.exit != 0 || !r.metrics.count(metric)) continue;
    std::string v = by == "seed" ? std::to_string(r.run.seed) : r.run.args.at(by);
    double x =
        numeric ? *catsim::parseDouble(v) : static_cast<double>(std::find(cats.begin(), cats.end(), v) - cats.begin());
    s.t.push_back(x);
    s.y.push_back(r.metrics.at(metric));
  }
  if (s.t.empty()) throw Error("--metric: no finished run has '" + metric + "' in its summary.json");
  // points in order of x
  std::vector<size_t> idx(s.t.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return s.t[a] < s.t[b]; });
  catsim::plot::Series sorted = s;
  for (size_t i = 0; i < idx.size(); ++i) sorted.t[i] = s.t[idx[i]], sorted.y[i] = s.y[idx[i]];
  catsim::plot::Options o;
  o.xlabel = by;
  o.ylabel = metric;
  o.title = metric + " by " + by;
  if (!numeric) {
    o.title += " (";
    for (size_t i = 0; i < cats.size(); ++i) o.title += (i ? ", " : "") + std::to_string(i) + ": " + cats[i];
    o.title += ")";
  }
  catsim::plot::draw({sorted}, o, file);
}

// --- slurm ---------------------------------------------------------------------------------

int submitSlurm(const fs::path& dir, const Sweep& s, const std::vector<std::string>& sbatch_flags, size_t chunk,
                bool wait, const std::string& limit) {
  size_t tasks = (s.runs.size() + chunk - 1) / chunk;
  fs::create_directories(dir / "slurm");
  fs::path script = dir / "slurm" / "task.sh";
  writeAtomically(script, "#!/bin/sh\n# one array task: a chunk of the sweep's runs\nexec '" + selfProgram() +
                              "' run-task '" + fs::absolute(dir).string() + "' \"$SLURM_ARRAY_TASK_ID\" " +
                              std::to_string(chunk) + "\n");
  fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  std::vector<std::string> argv{"sbatch", "--job-name=catsim-sweep",
                                "--array=0-" + std::to_string(tasks - 1) + (limit.empty() ? "" : "%" + limit),
                                "--output=" + (fs::absolute(dir) / "slurm" / "%A_%a.out").string()};
  for (auto& f : sbatch_flags) argv.push_back(f);
  if (wait) argv.push_back("--wait");
  argv.push_back(script.string());
  std::string cmd;
  for (auto& a : argv) cmd += "'" + a + "' ";
  std::fprintf(stderr, "catsim-sweep: %zu runs in %zu array tasks: %s\n", s.runs.size(), tasks, cmd.c_str());
  std::fflush(stderr);
  int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "catsim-sweep: sbatch failed (status %d)\n", WIFEXITED(rc) ? WEXITSTATUS(rc) : rc);
    return 1;
  }
  return 0;
}

Sweep loadSweep(const fs::path& dir) {
  return sweepFromJson(json::parse(readText(dir / "sweep.json")));
}

int runTask(const fs::path& dir, size_t task, size_t chunk) {
  Sweep s = loadSweep(dir);
  std::vector<size_t> which;
  for (size_t i = task * chunk; i < std::min(s.runs.size(), (task + 1) * chunk); ++i)
    if (!finished(dir, s.runs[i])) which.push_back(i);
  // the task's share of its node: the CPUs Slurm gave it, else the node's cores
  unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (const char* c = std::getenv("SLURM_CPUS_PER_TASK"))
    if (auto n = catsim::parseInt(c); n && *n > 0) cores = static_cast<unsigned>(*n);
  int jobs = std::max(1, static_cast<int>(cores) / std::max(1, s.threads));
  size_t failed = runAll(s, which, dir, jobs);
  return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args = catsim::client::startTool(argc, argv, kUsage);
  try {
    if (args[0] == "collect") {
      if (args.size() < 2) throw Error("collect needs the sweep's folder");
      fs::path dir = fs::absolute(args[1]).lexically_normal();
      std::string fig, metric, by;
      for (size_t i = 2; i < args.size(); ++i) {
        auto val = [&]() -> std::string {
          if (i + 1 >= args.size()) throw Error(args[i] + " needs a value");
          return args[++i];
        };
        if (args[i] == "--figure")
          fig = val();
        else if (args[i] == "--metric")
          metric = val();
        else if (args[i] == "--by")
          by = val();
        else
          throw Error("collect: unknown option " + args[i]);
      }
      if (!fig.empty() && (metric.empty() || by.empty())) throw Error("--figure needs --metric NAME and --by ARG");
      auto rows = collect(dir);
      printTable(rows);
      std::fprintf(stderr, "catsim-sweep: %s\n", (dir / "results.csv").c_str());
      if (!fig.empty()) {
        figure(rows, fig, metric, by);
        std::fprintf(stderr, "catsim-sweep: figure: %s\n", fig.c_str());
      }
      return 0;
    }
    if (args[0] == "run-task") {  // one Slurm array task (written by --slurm)
      if (args.size() < 4) throw Error("run-task DIR INDEX CHUNK");
      auto task = catsim::parseInt(args[2]), chunk = catsim::parseInt(args[3]);
      if (!task || !chunk || *task < 0 || *chunk < 1) throw Error("run-task: bad index or chunk");
      return runTask(fs::absolute(args[1]).lexically_normal(), static_cast<size_t>(*task), static_cast<size_t>(*chunk));
    }

    Sweep s;
    std::string grid, table, seeds = "0", out;
    int jobs = 0;
    bool slurm = false, wait = false, grid_given = false;
    std::vector<std::string> sbatch;
    size_t chunk = 0;
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto val = [&]() -> std::string {
        if (i + 1 >= args.size()) throw Error(a + " needs a value");
        return args[++i];
      };
      if (a == "--grid") {
        grid = val();
        grid_given = true;
      } else if (a == "--table") {
        table = val();
      } else if (a == "--seeds") {
        seeds = val();
      } else if (a == "--set") {
        std::string v = val();
        if (v.find(":=") == std::string::npos) throw Error("--set needs name:=value, got '" + v + "'");
        s.set.push_back(v);
      } else if (a == "--jobs") {
        auto j = catsim::parseInt(val());
        if (!j || *j < 1 || *j > 1024) throw Error("--jobs needs 1 to 1024");
        jobs = static_cast<int>(*j);
      } else if (a == "--threads") {
        auto t = catsim::parseInt(val());
        if (!t || *t < 1 || *t > 256) throw Error("--threads needs 1 to 256");
        s.threads = static_cast<int>(*t);
      } else if (a == "--out") {
        out = val();
      } else if (a == "--slurm") {
        slurm = true;
      } else if (a == "--wait") {
        wait = true;
      } else if (a == "--partition" || a == "--time" || a == "--cpus-per-task" || a == "--max-running") {
        std::string v = val();
        if (a == "--max-running")
          sbatch.push_back("--array-limit=" + v);  // folded into --array below
        else
          sbatch.push_back(a + "=" + v);
      } else if (a == "--chunk") {
        auto c = catsim::parseInt(val());
        if (!c || *c < 1) throw Error("--chunk needs a positive number of runs per array task");
        chunk = static_cast<size_t>(*c);
      } else if (a.rfind("--", 0) == 0) {
        throw Error("unknown option " + a);
      } else if (s.scenario.empty()) {
        s.scenario = a;
      } else {
        throw Error("unexpected argument '" + a + "'");
      }
    }
    if (s.scenario.empty()) throw Error("no scenario given");
    if (out.empty()) throw Error("--out DIR is required (where the runs go)");
    if (grid_given && !table.empty()) throw Error("--grid and --table: give one of them");
    std::set<std::string> declared = declaredArgs(s.scenario);
    auto check = [&](const std::string& name, const std::string& where) {
      if (!declared.count(name)) {
        std::string known;
        for (auto& d : declared) known += (known.empty() ? "" : ", ") + d;
        throw Error(where + ": the scenario " + s.scenario + " declares no arg '" + name + "' (it has: " + known + ")");
      }
    };
    for (auto& v : s.set) check(v.substr(0, v.find(":=")), "--set");
    // the runs: every combination of the grid (the last name varying fastest), or the table's rows
    std::vector<std::vector<std::pair<std::string, std::string>>> combos{{}};
    if (grid_given) {
      auto g = parseGrid(grid);
      for (auto& [name, values] : g) {
        check(name, "--grid");
        std::vector<std::vector<std::pair<std::string, std::string>>> next;
        for (auto& c : combos)
          for (auto& v : values) {
            auto x = c;
            x.emplace_back(name, v);
            next.push_back(x);
          }
        combos = next;
      }
    } else if (!table.empty()) {
      std::ifstream f(table);
      if (!f) throw Error(table + ": cannot read the table");
      std::string line;
      std::vector<std::string> header;
      combos.clear();
      for (int n = 1; std::getline(f, line); ++n) {
        if (trim(line).empty()) continue;
        auto cells = split(line, ',');
        if (header.empty()) {
          header = cells;
          for (size_t c = 0; c < header.size(); ++c) check(header[c], table + ":1:" + std::to_string(c + 1));
          continue;
        }
        if (cells.size() != header.size())
          throw Error(table + ":" + std::to_string(n) + ": " + std::to_string(cells.size()) +
                      " cells, the header has " + std::to_string(header.size()));
        std::vector<std::pair<std::string, std::string>> c;
        for (size_t k = 0; k < cells.size(); ++k) c.emplace_back(header[k], cells[k]);
        combos.push_back(c);
      }
      if (combos.empty()) throw Error(table + ": a header and no runs");
    }
    for (auto& c : combos)
      for (int64_t seed : parseSeeds(seeds)) {
        Run r;
        for (auto& [k, v] : c) r.order.push_back(k), r.args[k] = v;
        r.seed = seed;
        r.id = makeId(r);
        s.runs.push_back(r);
      }
    s.scenario = fs::absolute(s.scenario).lexically_normal().string();

    // the folder: new, or this same sweep's (resume); another sweep's is refused
    fs::path dir = fs::absolute(out).lexically_normal();
    json mine = sweepJson(s);
    if (fs::exists(dir / "sweep.json")) {
      json theirs = json::parse(readText(dir / "sweep.json"));
      if (theirs != mine)
        throw Error(out + ": holds another sweep (its sweep.json names other runs or args); use another --out");
    } else if (fs::exists(dir) && !fs::is_empty(dir)) {
      throw Error(out + ": exists and is no sweep's folder; use a new --out");
    }
    fs::create_directories(dir);
    if (!fs::exists(dir / "sweep.json")) writeAtomically(dir / "sweep.json", mine.dump(2) + "\n");

    if (slurm) {
      if (chunk == 0) chunk = std::max<size_t>(1, (s.runs.size() + 63) / 64);
      // --max-running K is sbatch's %K on the array
      std::vector<std::string> flags;
      std::string limit;
      for (auto& f : sbatch)
        if (f.rfind("--array-limit=", 0) == 0)
          limit = f.substr(14);
        else
          flags.push_back(f);
      int rc = submitSlurm(dir, s, flags, chunk, wait, limit);
      if (rc != 0 || !wait) return rc;
      auto rows = collect(dir);
      printTable(rows);
      size_t failed = 0;
      for (auto& r : rows) failed += r.exit != 0;
      return failed ? 1 : 0;
    }

    std::vector<size_t> which;
    for (size_t i = 0; i < s.runs.size(); ++i)
      if (!finished(dir, s.runs[i])) which.push_back(i);
    unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    if (jobs == 0) jobs = std::max(1, static_cast<int>(cores) / s.threads);
    std::fprintf(stderr, "catsim-sweep: %zu runs (%zu done before), %d at a time, %d thread(s) each\n", s.runs.size(),
                 s.runs.size() - which.size(), jobs, s.threads);
    size_t failed = runAll(s, which, dir, jobs);
    auto rows = collect(dir);
    printTable(rows);
    std::fprintf(stderr, "catsim-sweep: %s%s\n", (dir / "results.csv").c_str(),
                 failed ? (" (" + std::to_string(failed) + " runs failed)").c_str() : "");
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "catsim-sweep: %s\n", catsim::printable(e.what()).c_str());
    return 2;
  }
}
