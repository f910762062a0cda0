// catsim-sweep: many runs of one scenario, each an isolated host, on all cores or as a Slurm
// job array; resumable; collected into one table and a figure.
#include "sweep.hpp"

#include <catsim/client/client.hpp>
#include <catsim/files.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <cstdio>
#include <thread>

using namespace catsim;
using namespace catsim::sweep;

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
    "every number of the summary.json it wrote. A sweep has at most 1000000 runs.\n"
    "\n"
    "  --grid 'a=[x,y] b=[1,2]'   values of scenario args, every combination\n"
    "  --table runs.csv           one run per row; the header names the args\n"
    "  --seeds 1..10 | 1,4,7      seeds (default: 0)\n"
    "  --set name:=value          an arg every run gets\n"
    "  --slurm                    submit as a Slurm job array (sbatch --array) instead\n"
    "  collect DIR                writes DIR/results.csv again (and a figure of --metric by --by)\n";

int collectCommand(const std::vector<std::string>& args) {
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

int64_t number(const std::string& option, const std::string& v, int64_t lo, int64_t hi) {
  auto n = parseInt(v);
  if (!n || *n < lo || *n > hi)
    throw Error(option + " needs a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
                printable(clip(v, 60)) + "'");
  return *n;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args = client::startTool(argc, argv, kUsage);
  try {
    if (args[0] == "collect") return collectCommand(args);
    if (args[0] == "run-task") {  // one Slurm array task (written by --slurm)
      if (args.size() < 4) throw Error("run-task DIR INDEX CHUNK");
      auto task = parseInt(args[2]), chunk = parseInt(args[3]);
      if (!task || !chunk || *task < 0 || *chunk < 1) throw Error("run-task: bad index or chunk");
      return runTask(fs::absolute(args[1]).lexically_normal(), static_cast<size_t>(*task), static_cast<size_t>(*chunk));
    }

    Sweep s;
    RunSpec spec;
    SlurmOptions so;
    std::string out;
    int jobs = 0;
    bool slurm = false, slurm_option = false;
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto val = [&]() -> std::string {
        if (i + 1 >= args.size()) throw Error(a + " needs a value");
        return args[++i];
      };
      if (a == "--grid") {
        spec.grid = val();
        spec.grid_given = true;
      } else if (a == "--table") {
        spec.table = val();
      } else if (a == "--seeds") {
        spec.seeds = val();
      } else if (a == "--set") {
        std::string v = val();
        if (v.find(":=") == std::string::npos) throw Error("--set needs name:=value, got '" + printable(clip(v)) + "'");
        s.set.push_back(v);
      } else if (a == "--jobs") {
        jobs = static_cast<int>(number(a, val(), 1, 1024));
      } else if (a == "--threads") {
        s.threads = static_cast<int>(number(a, val(), 1, 256));
      } else if (a == "--out") {
        out = val();
      } else if (a == "--slurm") {
        slurm = true;
      } else if (a == "--wait") {
        so.wait = slurm_option = true;
      } else if (a == "--partition") {
        so.partition = val(), slurm_option = true;
      } else if (a == "--time") {
        so.time = val(), slurm_option = true;
      } else if (a == "--cpus-per-task") {
        so.cpus_per_task = number(a, val(), 1, 4096), slurm_option = true;
      } else if (a == "--max-running") {
        so.max_running = number(a, val(), 1, 1000000), slurm_option = true;
      } else if (a == "--chunk") {
        so.chunk = static_cast<size_t>(number(a, val(), 1, 1000000)), slurm_option = true;
      } else if (a.rfind("--", 0) == 0) {
        throw Error("unknown option " + printable(clip(a, 60)));
      } else if (s.scenario.empty()) {
        s.scenario = a;
      } else {
        throw Error("unexpected argument '" + printable(clip(a, 60)) + "'");
      }
    }
    // everything is checked before anything is written
    if (s.scenario.empty()) throw Error("no scenario given");
    if (out.empty()) throw Error("--out DIR is required (where the runs go)");
    if (spec.grid_given && !spec.table.empty()) throw Error("--grid and --table: give one of them");
    if (slurm_option && !slurm)
      throw Error("--partition, --time, --cpus-per-task, --chunk, --max-running and --wait need --slurm");
    if (slurm) checkSlurmOptions(so);
    auto declared = declaredArgs(s.scenario);
    for (auto& v : s.set) {
      std::string name = v.substr(0, v.find(":="));
      if (!std::binary_search(declared.begin(), declared.end(), name))
        throw Error("--set: the scenario " + s.scenario + " declares no arg '" + printable(clip(name, 100)) +
                    "' (it has: " + join(declared) + ")");
    }
    s.runs = expandRuns(spec, declared, s.scenario);
    s.scenario = fs::absolute(s.scenario).lexically_normal().string();

    // the folder: new, or this same sweep's (resume); another sweep's is refused
    fs::path dir = fs::absolute(out).lexically_normal();
    json mine = sweepJson(s);
    bool resumed = fs::exists(dir / "sweep.json");
    if (resumed) {
      if (sweepJson(loadSweep(dir)) != mine)
        throw Error(out + ": holds another sweep (its sweep.json names other runs or args); use another --out");
    } else if (fs::exists(dir) && !fs::is_empty(dir)) {
      throw Error(out + ": exists and is no sweep's folder; use a new --out");
    }
    bool made_dir = !fs::exists(dir);
    fs::create_directories(dir);
    lockFolder(dir);
    if (!resumed) writeTextFileAtomically((dir / "sweep.json").string(), mine.dump(2) + "\n");

    if (slurm) {
      try {
        submitSlurm(dir, s, so);
      } catch (...) {
        // a refused submission leaves nothing it made
        if (!resumed) {
          std::error_code ec;
          fs::remove(dir / "sweep.json", ec);
          fs::remove(dir / ".lock", ec);
          if (made_dir) fs::remove_all(dir, ec);
        }
        throw;
      }
      if (!so.wait) return 0;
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
    std::fprintf(stderr, "catsim-sweep: %s\n", printable(e.what()).c_str());
    return 2;
  }
}
