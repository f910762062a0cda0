// A sweep as a Slurm job array: sbatch started from an argv array (no shell reads any
// option), the job script's words quoted by shellQuote, and every option checked the way
// Slurm takes it before anything is written.
#include "sweep.hpp"

#include <catsim/client/process.hpp>
#include <catsim/files.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <cstdio>
#include <cctype>
#include <string_view>
#include <thread>

namespace catsim::sweep {

namespace {

bool digits(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

/// sbatch's time formats: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, or unlimited
bool slurmTime(const std::string& t) {
  if (t == "UNLIMITED" || t == "unlimited" || t == "INFINITE" || t == "infinite") return true;
  std::string_view rest = t;
  if (size_t dash = rest.find('-'); dash != std::string_view::npos) {
    if (!digits(rest.substr(0, dash))) return false;
    rest = rest.substr(dash + 1);
  }
  int parts = 0;
  for (size_t b = 0;; ++parts) {
    size_t e = rest.find(':', b);
    if (!digits(rest.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b))) return false;
    if (e == std::string_view::npos) break;
    b = e + 1;
  }
  return parts <= 2;
}

/// partition names as Slurm writes them (a comma-separated list is a choice of partitions)
bool slurmPartition(const std::string& p) {
  if (p.empty() || p.front() == ',' || p.back() == ',' || p.find(",,") != std::string::npos) return false;
  for (char c : p)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == ',')) return false;
  return true;
}

}  // namespace

void checkSlurmOptions(const SlurmOptions& o) {
  if (!o.partition.empty() && !slurmPartition(o.partition))
    throw Error("--partition: '" + printable(clip(o.partition, 60)) +
                "' is no partition name (letters, digits, _ . - and commas)");
  if (!o.time.empty() && !slurmTime(o.time))
    throw Error("--time: '" + printable(clip(o.time, 60)) +
                "' is no Slurm time limit (minutes, M:S, H:M:S, D-H, D-H:M, D-H:M:S or UNLIMITED)");
  if (o.cpus_per_task < 0 || o.cpus_per_task > 4096) throw Error("--cpus-per-task needs 1 to 4096");
  if (o.max_running < 0 || o.max_running > 1000000) throw Error("--max-running needs 1 to 1000000");
}

void submitSlurm(const fs::path& dir, const Sweep& s, const SlurmOptions& o) {
  size_t chunk = o.chunk ? o.chunk : std::max<size_t>(1, (s.runs.size() + 63) / 64);
  size_t tasks = (s.runs.size() + chunk - 1) / chunk;
  fs::path slurm_dir = fs::absolute(dir) / "slurm";
  bool made = !fs::exists(slurm_dir);
  fs::create_directories(slurm_dir);
  fs::path script = slurm_dir / "task.sh";
  writeTextFileAtomically(script.string(), "#!/bin/sh\n# one array task: a chunk of the sweep's runs\nexec " +
                                               shellQuote(client::selfProgram()) + " run-task " +
                                               shellQuote(fs::absolute(dir).string()) + " \"$SLURM_ARRAY_TASK_ID\" " +
                                               std::to_string(chunk) + "\n");
  fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  std::vector<std::string> argv{
      "sbatch", "--parsable", "--job-name=catsim-sweep",
      "--array=0-" + std::to_string(tasks - 1) + (o.max_running ? "%" + std::to_string(o.max_running) : ""),
      "--output=" + (slurm_dir / "%A_%a.out").string()};
  if (!o.partition.empty()) argv.push_back("--partition=" + o.partition);
  if (!o.time.empty()) argv.push_back("--time=" + o.time);
  if (o.cpus_per_task) argv.push_back("--cpus-per-task=" + std::to_string(o.cpus_per_task));
  if (o.wait) argv.push_back("--wait");
  argv.push_back(script.string());
  // --wait: sbatch returns when the array is done (at most the sweep's whole time)
  auto timeout = o.wait ? std::chrono::milliseconds(std::chrono::hours(24 * 365)) : std::chrono::milliseconds(120000);
  client::Output r;
  try {
    r = client::runCaptured(argv, timeout);
  } catch (const Error&) {
    fs::remove(script);
    if (made) fs::remove_all(slurm_dir);
    throw;
  }
  if (r.code != 0 && !(o.wait && !trim(r.out).empty())) {
    // what sbatch said is its last line ("sbatch: error: invalid partition specified: x")
    std::string said = trim(r.err);
    if (auto nl = said.rfind('\n'); nl != std::string::npos) said = said.substr(nl + 1);
    fs::remove(script);
    if (made) fs::remove_all(slurm_dir);
    throw Error("sbatch refused the array (exit status " + std::to_string(r.code) + ")" +
                (said.empty() ? "" : ": " + printable(clip(said, 300))));
  }
  std::fprintf(stderr, "catsim-sweep: %zu runs in %zu array tasks: job %s (%s)\n", s.runs.size(), tasks,
               printable(trim(r.out)).c_str(), printable(join(argv, " ")).c_str());
}

int runTask(const fs::path& dir, size_t task, size_t chunk) {
  Sweep s = loadSweep(dir);
  std::vector<size_t> which;
  for (size_t i = task * chunk; i < std::min(s.runs.size(), (task + 1) * chunk); ++i)
    if (!finished(dir, s.runs[i])) which.push_back(i);
  // the task's share of its node: the CPUs Slurm gave it, else the node's cores
  unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (const char* c = std::getenv("SLURM_CPUS_PER_TASK"))
    if (auto n = parseInt(c); n && *n > 0) cores = static_cast<unsigned>(*n);
  int jobs = std::max(1, static_cast<int>(cores) / std::max(1, s.threads));
  size_t failed = runAll(s, which, dir, jobs);
  return failed ? 1 : 0;
}

}  // namespace catsim::sweep
