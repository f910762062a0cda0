// catsim-sweep's parts: the runs a command line asks for (grid.cpp), running them locally
// (run.cpp) or as a Slurm job array (slurm.cpp), and the table and figure of their results
// (collect.cpp); main.cpp reads the command line.
#pragma once

#include <catsim/error.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace catsim::sweep {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

/// the most runs one sweep may have: a grid or seed range past it is refused before any
/// run is made (1e6 runs of even 0.06 s each are 17 hours of one core)
inline constexpr uint64_t kMaxRuns = 1000000;

struct Run {
  std::string id;
  std::map<std::string, std::string> args;  // grid/table args
  std::vector<std::string> order;           // their names, in the order given
  int64_t seed{0};
};

struct Sweep {
  std::string scenario;
  std::vector<std::string> set;  // name:=value for every run
  std::vector<Run> runs;
  int threads{1};
};

// --- grid.cpp: which runs ----------------------------------------------------------------

/// what the command line gives for the runs
struct RunSpec {
  std::string grid;  ///< --grid text ("" when not given)
  bool grid_given{false};
  std::string table;  ///< --table file ("" when not given)
  std::string seeds{"0"};
};

/// the args a scenario declares (its top-level args: map); the scenario must be a regular file
std::vector<std::string> declaredArgs(const std::string& scenario);
/// every run of the spec, each with its id; throws catsim::Error (one line) for a bad grid,
/// table or seed list, an arg the scenario does not declare, or more than kMaxRuns runs
std::vector<Run> expandRuns(const RunSpec& spec, const std::vector<std::string>& declared, const std::string& scenario);
/// the sweep as sweep.json keeps it, and back
json sweepJson(const Sweep& s);
Sweep sweepFromJson(const json& j);
/// DIR/sweep.json, read; throws catsim::Error when DIR is no sweep's folder
Sweep loadSweep(const fs::path& dir);

// --- run.cpp: runs on this machine -------------------------------------------------------

/// runs the given runs (indices into s.runs) `jobs` at a time, each an isolated catsim-host
/// in DIR/.<id>.part renamed to DIR/<id> when it ended; returns the number that failed.
/// A run whose folder a live host still holds (a sweep killed before) is waited for.
size_t runAll(const Sweep& s, const std::vector<size_t>& which, const fs::path& dir, int jobs);
/// true when DIR/<id> holds a finished run with exit status 0
bool finished(const fs::path& dir, const Run& r);
/// holds DIR/.lock for this process's life: one sweep at a time in a folder; throws
/// catsim::Error naming the process that has it
void lockFolder(const fs::path& dir);

// --- slurm.cpp: runs as a Slurm job array ------------------------------------------------

struct SlurmOptions {
  std::string partition, time;
  int64_t cpus_per_task{0}, max_running{0};  // 0: not given
  size_t chunk{0};                           // runs per array task (0: about 64 tasks)
  bool wait{false};
};
/// checks every option as Slurm would take it, before anything is written; throws
/// catsim::Error naming the option
void checkSlurmOptions(const SlurmOptions& o);
/// writes DIR/slurm/task.sh and submits the array with sbatch (argv only); throws
/// catsim::Error with sbatch's own line when it refuses (and then removes the script)
void submitSlurm(const fs::path& dir, const Sweep& s, const SlurmOptions& o);
/// one array task: its chunk of the runs
int runTask(const fs::path& dir, size_t task, size_t chunk);

// --- collect.cpp: the results ------------------------------------------------------------

struct Row {
  Run run;
  int exit{-1};  // -1: not run yet
  double wall{0};
  std::string error;
  std::vector<std::pair<std::string, double>> metrics;  // in summary.json's order
};
/// every run's row, and DIR/results.csv written again
std::vector<Row> collect(const fs::path& dir);
/// the table on stdout: every run with its status and the numbers of its summary.json
void printTable(const std::vector<Row>& rows);
/// `metric` of every finished run by the values of arg `by`, as a figure
void figure(const std::vector<Row>& rows, const std::string& file, const std::string& metric, const std::string& by);

}  // namespace catsim::sweep
