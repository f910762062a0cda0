// catsim-host --isolated and catsim-sweep: real hosts in private namespaces, real files.
#include "../support/process.hpp"

#include <catsim/bag/bag.hpp>

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <regex>
#include <set>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

void plugins() {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
}

/// a short scenario with args: one car at `speed`, its summary in `out`
fs::path sweepScenario(const fs::path& d) {
  writeFile(d / "s.yaml",
            "args:\n"
            "  speed: 2.0\n"
            "  out: {default: $(cwd)}\n"
            "step: 0.01\nduration: 0.5\n"
            "vehicles:\n  - {robot: car}\n"
            "plugins:\n"
            "  - {plugin: physics_bullet, params: {world: empty}}\n"
            "  - {plugin: stepvel, robot: car, params: {constVel: $(arg speed)}}\n"
            "metrics: {file: $(arg out)/summary.json}\n"
            "record: {file: $(arg out)/run.bag}\n");
  return d / "s.yaml";
}

std::string sweep() {
  return bin("catsim-sweep");
}

std::set<std::string> runDirs(const fs::path& out) {
  std::set<std::string> s;
  if (!fs::exists(out)) return s;
  for (auto& e : fs::directory_iterator(out))
    if (e.is_directory() && e.path().filename().string()[0] != '.' && fs::exists(e.path() / "status.json"))
      s.insert(e.path().filename().string());
  return s;
}

}  // namespace

TEST_CASE(
    "catsim-host --isolated: two at once give the bags of two runs one after the other, and a killed one "
    "leaves nothing",
    "[integration][isolated]") {
  plugins();
  REQUIRE(noSharedMemoryLeft());
  auto d = tempDir("isolated");
  writeFile(d / "s.yaml",
            "step: 0.001\nduration: 2\nvehicles:\n  - {robot: a, laser_sensor: true}\n  - {robot: b, X: 20}\n"
            "plugins:\n  - {plugin: physics_bullet, params: {world: empty}}\n"
            "  - {plugin: stepvel, robot: a, params: {constVel: 3}}\n");
  auto host = [&](const std::string& bag, std::vector<std::string> extra) {
    std::vector<std::string> a{bin("catsim-host"), (d / "s.yaml").string(), "--record", bag, "--quiet"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  // one after the other, plain
  REQUIRE(run(host((d / "plain1.bag").string(), {"--seed", "1"})).code == 0);
  REQUIRE(run(host((d / "plain2.bag").string(), {"--seed", "2"})).code == 0);
  // at once, isolated (and a plain host may run beside them)
  auto d1 = tempDir("iso1"), d2 = tempDir("iso2");
  Child one(host((d / "iso1.bag").string(), {"--seed", "1", "--isolated"}), d1);
  Child two(host((d / "iso2.bag").string(), {"--seed", "2", "--isolated"}), d2);
  Result r1 = one.wait(), r2 = two.wait();
  INFO(r1.err << r2.err);
  REQUIRE(r1.code == 0);
  REQUIRE(r2.code == 0);
  CHECK(readFile(d / "iso1.bag") == readFile(d / "plain1.bag"));
  CHECK(readFile(d / "iso2.bag") == readFile(d / "plain2.bag"));
  CHECK(noSharedMemoryLeft());

  // a long isolated run killed with SIGKILL while another goes on
  writeFile(d / "long.yaml", "step: 0.001\nvehicles:\n  - {robot: a}\nplugins:\n  - {plugin: physics_bullet}\n");
  auto dk = tempDir("killed"), dl = tempDir("living");
  Child killed({bin("catsim-host"), (d / "long.yaml").string(), "--isolated", "--rtf", "1"}, dk);
  Child living({bin("catsim-host"), (d / "long.yaml").string(), "--isolated", "--rtf", "1", "--duration", "3"}, dl);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  // a tool joins the living one by the PID it printed
  REQUIRE(eventually([&] { return readFile(dl / "stderr").find("--host") != std::string::npos; }));
  std::smatch m;
  std::string said = readFile(dl / "stderr");
  REQUIRE(std::regex_search(said, m, std::regex("--host ([0-9]+)")));
  CHECK(std::stoi(m[1]) == living.pid());
  Result echo = run({bin("catsim-topic"), "--host", m[1], "echo", "/a/vel", "-n", "1"});
  INFO(echo.err);
  CHECK(echo.code == 0);
  CHECK_THAT(echo.out, Catch::Contains("linear:"));
  // without --host the tool sees no host (the isolated ones are invisible)
  Result none = run({bin("catsim-topic"), "list"});
  CHECK(none.code == 1);
  CHECK_THAT(none.err, Catch::Contains("no catsim-host is running"));
  killed.signal(SIGKILL);
  CHECK(killed.wait().code == 128 + SIGKILL);
  Result l = living.wait();
  CHECK(l.code == 0);
  CHECK(noSharedMemoryLeft());
  // --host with a PID that is no isolated host
  Result bad = run({bin("catsim-topic"), "--host", std::to_string(::getpid()), "list"});
  CHECK(bad.code == 1);
  CHECK(bad.errLines().size() == 1);
  CHECK_THAT(bad.err, Catch::Contains("not a catsim-host"));
}

TEST_CASE("catsim-sweep: 12 runs two at a time, interrupted and resumed, a failing run recorded", "[tools][sweep]") {
  plugins();
  auto d = tempDir("sweep");
  fs::path sc = sweepScenario(d), out = d / "out";
  // 3 speeds x 4 seeds; speed 'fast' fails (a one-line error of the host)
  std::vector<std::string> cmd{sweep(), sc.string(), "--grid",    "speed=[1.0,2.5,fast]", "--seeds", "1..4", "--jobs",
                               "2",     "--out",     out.string()};
  Child first(cmd, d);
  REQUIRE(eventually([&] { return runDirs(out).size() >= 4; }, std::chrono::seconds(60)));
  first.signal(SIGINT);
  Result r1 = first.wait(std::chrono::seconds(60));
  auto after_first = runDirs(out);
  INFO(r1.err);
  CHECK(after_first.size() < 12);  // it stopped before the end
  std::map<std::string, fs::file_time_type> stamps;
  for (auto& id : after_first) stamps[id] = fs::last_write_time(out / id / "status.json");
  // no half-made run folder is taken for a finished run
  for (auto& e : fs::directory_iterator(out)) CHECK(e.path().extension() != ".part");

  Result r2 = run(cmd, std::chrono::seconds(120));
  INFO(r2.err);
  CHECK(r2.code == 1);  // the 'fast' runs failed
  auto all = runDirs(out);
  CHECK(all.size() == 12);
  // the runs finished before were not run again; failed ones were
  for (auto& [id, t] : stamps)
    if (id.find("fast") == std::string::npos) CHECK(fs::last_write_time(out / id / "status.json") == t);
  CHECK_THAT(r2.err, Catch::Contains("12 runs ("));
  // each run's folder: its args, status, outputs
  fs::path ok = out / "speed=2.5+seed=3";
  REQUIRE(fs::exists(ok / "status.json"));
  CHECK_THAT(readFile(ok / "status.json"), Catch::Contains("\"exit\": 0"));
  CHECK_THAT(readFile(ok / "args.json"), Catch::Contains("\"speed\": \"2.5\"") && Catch::Contains("\"seed\": 3"));
  CHECK(fs::exists(ok / "summary.json"));
  CHECK(fs::exists(ok / "run.bag"));
  CHECK_THAT(readFile(out / "speed=fast+seed=1" / "status.json"),
             Catch::Contains("\"exit\": 1") && Catch::Contains("constVel: expected double"));
  // results.csv: a row per run with its args and summary
  std::string csv = readFile(out / "results.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 13);
  CHECK_THAT(csv, Catch::StartsWith("run,speed,seed,status,exit,run_wall_s,"));
  CHECK_THAT(csv, Catch::Contains("speed_mean_mps") && Catch::Contains("speed=fast+seed=2,fast,2,failed,1,"));
  // a same seed and args gives the same bag as a plain host run
  Result plain =
      run({bin("catsim-host"), sc.string(), "speed:=2.5", "--seed", "3", "out:=" + (d / "plain").string(), "--quiet"});
  REQUIRE(plain.code == 0);
  CHECK(readFile(d / "plain" / "run.bag") == readFile(ok / "run.bag"));
  // a third call has nothing but the failed runs to do
  Result r3 = run(cmd, std::chrono::seconds(60));
  CHECK_THAT(r3.err, Catch::Contains("12 runs (8 done before)"));
  // collect again, with a figure
  Result c = run({sweep(), "collect", out.string(), "--figure", (d / "fig.png").string(), "--metric", "speed_mean_mps",
                  "--by", "speed"});
  INFO(c.err);
  CHECK(c.code == 0);
  CHECK(fs::file_size(d / "fig.png") > 5000);
}

TEST_CASE("catsim-sweep: bad input is one line before anything runs", "[tools][sweep]") {
  plugins();
  auto d = tempDir("sweepbad");
  fs::path sc = sweepScenario(d);
  auto error = [&](std::vector<std::string> extra, const fs::path& out) {
    std::vector<std::string> a{sweep(), sc.string(), "--out", out.string()};
    a.insert(a.end(), extra.begin(), extra.end());
    Result r = run(a);
    CHECK(r.code == 2);
    CHECK(r.errLines().size() == 1);
    CHECK_FALSE(fs::exists(out));
    return r.err;
  };
  CHECK_THAT(error({"--grid", "sped=[1,2]"}, d / "o1"),
             Catch::Contains("--grid: the scenario") && Catch::Contains("declares no arg 'sped' (it has: out, speed)"));
  CHECK_THAT(error({"--grid", ""}, d / "o2"), Catch::Contains("the grid is empty"));
  CHECK_THAT(error({"--grid", "speed=[]"}, d / "o3"), Catch::Contains("speed has no values"));
  CHECK_THAT(error({"--grid", "speed=3..1"}, d / "o4"), Catch::Contains("'3..1' is no range"));
  CHECK_THAT(error({"--grid", "speed=[1", "--seeds", "1"}, d / "o5"), Catch::Contains("no ']'"));
  CHECK_THAT(error({"--grid", "speed=[1]", "--seeds", "1..x"}, d / "o6"), Catch::Contains("'1..x' is no range"));
  CHECK_THAT(error({"--grid", "speed=[1]", "--set", "nope:=1"}, d / "o7"), Catch::Contains("declares no arg 'nope'"));
  // a folder of another sweep
  fs::path other = d / "other";
  Result first = run({sweep(), sc.string(), "--grid", "speed=[1]", "--out", other.string()});
  REQUIRE(first.code == 0);
  Result again = run({sweep(), sc.string(), "--grid", "speed=[2]", "--out", other.string()});
  CHECK(again.code == 2);
  CHECK_THAT(again.err, Catch::Contains("holds another sweep"));
  CHECK_FALSE(fs::exists(other / "speed=2+seed=0"));
}

namespace {

/// a folder with a fake sbatch that writes each argument it gets on a line of argv.txt
/// and then says `err` and exits `code` (a cluster that refuses)
fs::path fakeSbatch(const fs::path& d, int code, const std::string& err) {
  fs::path bin_dir = d / "fakebin";
  writeFile(bin_dir / "sbatch", "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done > \"" +
                                    (d / "argv.txt").string() + "\"\necho '" + err + "' >&2\necho 4242\nexit " +
                                    std::to_string(code) + "\n");
  fs::permissions(bin_dir / "sbatch", fs::perms::owner_all);
  return bin_dir;
}

/// every live process whose command line holds `text`
std::vector<pid_t> processesWith(const std::string& text) {
  std::vector<pid_t> found;
  for (auto& e : fs::directory_iterator("/proc")) {
    auto name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = readFile(e.path() / "cmdline");
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    if (cmd.find(text) != std::string::npos && cmd.find("catsim-host") != std::string::npos)
      found.push_back(std::stoi(name));
  }
  return found;
}

}  // namespace

TEST_CASE("catsim-sweep --slurm: no option reaches a shell, and a refused submission writes nothing",
          "[tools][sweep][slurm]") {
  plugins();
  auto d = tempDir("sweepslurm");
  fs::path sc = sweepScenario(d);
  const std::string path_env = std::string(std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
  // an option with a quote and a ';' is refused before anything runs or is written
  fs::path fake = fakeSbatch(d, 1, "sbatch: error: invalid partition specified: nope");
  ::setenv("PATH", (fake.string() + ":" + path_env).c_str(), 1);
  for (auto& [option, value] :
       std::vector<std::pair<std::string, std::string>>{{"--partition", "x';touch " + (d / "pwned1").string() + ";'"},
                                                        {"--partition", "$(touch " + (d / "pwned2").string() + ")"},
                                                        {"--time", "`touch " + (d / "pwned3").string() + "`"},
                                                        {"--time", "5\ntouch " + (d / "pwned4").string()},
                                                        {"--cpus-per-task", "2;touch " + (d / "pwned5").string()}}) {
    fs::path out = d / "refused";
    Result r = run({sweep(), sc.string(), "--grid", "speed=[1,2]", "--slurm", option, value, "--out", out.string()});
    INFO(option << " " << value << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.errLines().size() == 1);
    CHECK_THAT(r.err, Catch::StartsWith("catsim-sweep: " + option));
    CHECK_FALSE(fs::exists(out));
    CHECK_FALSE(fs::exists(d / "argv.txt"));  // sbatch never ran
  }
  // a folder whose name holds a quote, ';', '$()' and a newline; sbatch refuses the partition
  std::string odd = "o'; touch " + (d / "pwned6").string() + "; echo '$(touch " + (d / "pwned7").string() + ")`x`\nz";
  fs::path out = d / odd;
  Result refused = run({sweep(), sc.string(), "--grid", "speed=[1,2]", "--slurm", "--partition", "nope", "--time",
                        "1-02:03:04", "--out", out.string()});
  INFO(refused.err);
  CHECK(refused.code == 2);
  REQUIRE(refused.errLines().size() == 1);
  CHECK_THAT(
      refused.err,
      Catch::Contains("sbatch refused the array (exit status 1): sbatch: error: invalid partition specified: nope"));
  CHECK_FALSE(fs::exists(out));  // no sweep.json, no slurm/task.sh
  // every option was one argument of its own
  std::string argv = readFile(d / "argv.txt");
  CHECK_THAT(argv, Catch::Contains("\n--partition=nope\n") && Catch::Contains("\n--time=1-02:03:04\n") &&
                       Catch::Contains("\n--array=0-1\n"));
  // accepted: the job script names the folder so that sh reads it back exactly; running it as
  // an array task does the task's runs in that folder
  fs::remove(d / "argv.txt");
  fake = fakeSbatch(d, 0, "");
  Result ok = run({sweep(), sc.string(), "--grid", "speed=[1,2]", "--slurm", "--chunk", "1", "--out", out.string()});
  INFO(ok.err);
  REQUIRE(ok.code == 0);
  CHECK_THAT(ok.err, Catch::Contains("2 runs in 2 array tasks: job 4242"));
  fs::path script = out / "slurm" / "task.sh";
  REQUIRE(fs::exists(script));
  ::setenv("SLURM_ARRAY_TASK_ID", "1", 1);
  Result task = run({"/bin/sh", script.string()}, std::chrono::seconds(60));
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  INFO(task.err);
  CHECK(task.code == 0);
  CHECK(fs::exists(out / "speed=2+seed=0" / "status.json"));
  CHECK_FALSE(fs::exists(out / "speed=1+seed=0"));
  ::setenv("PATH", path_env.c_str(), 1);
  for (int i = 1; i <= 7; ++i) CHECK_FALSE(fs::exists(d / ("pwned" + std::to_string(i))));
}

TEST_CASE("catsim-sweep: a grid or seed range past 1e6 runs, a FIFO as scenario or table: one line, nothing written",
          "[tools][sweep]") {
  plugins();
  auto d = tempDir("sweepbig");
  fs::path sc = sweepScenario(d);
  auto refused = [&](std::vector<std::string> args, const std::string& says) {
    fs::path out = d / "out";
    args.insert(args.begin(), sweep());
    args.insert(args.end(), {"--out", out.string()});
    Result r = run(args, std::chrono::seconds(20));
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(r.errLines().size() == 1);
    CHECK_THAT(r.err, Catch::Contains(says));
    CHECK_FALSE(fs::exists(out));
  };
  const char* past = "would make more than 1000000 runs (the most one sweep may have)";
  refused({sc.string(), "--grid", "speed=1..100000 out=1..100000"}, past);
  refused({sc.string(), "--grid", "speed=1..1000", "--seeds", "0..1000"}, past);
  refused({sc.string(), "--seeds", "0..4000000000000"}, past);
  refused({sc.string(), "--seeds", "1..600000,1..600000"}, past);
  ::mkfifo((d / "fifo").c_str(), 0644);
  refused({(d / "fifo").string()}, "fifo: is not a regular file (a device, pipe or socket), not a scenario");
  refused({sc.string(), "--table", (d / "fifo").string()},
          "is not a regular file (a device, pipe or socket), not a table");
}

TEST_CASE("catsim-sweep: killed with SIGKILL, its hosts die with it, and the next call never shares a folder with one",
          "[tools][sweep]") {
  plugins();
  auto d = tempDir("sweepkill");
  // runs whose hosts take their time to start (wait: s of wall time in configure)
  writeFile(d / "s.yaml",
            "args:\n  speed: 2.0\n  wait: 0\n  out: {default: $(cwd)}\nstep: 0.01\nduration: 1\n"
            "vehicles:\n  - {robot: car}\n"
            "plugins:\n  - {plugin: physics_bullet, params: {world: empty}}\n"
            "  - {plugin: stepvel, robot: car, params: {constVel: $(arg speed)}}\n"
            "  - {plugin: slow, params: {configure_s: $(arg wait)}}\n"
            "record: {file: $(arg out)/run.bag}\n");
  fs::path out = d / "out";
  std::vector<std::string> cmd{sweep(),     (d / "s.yaml").string(), "--grid", "speed=[1,2]", "--jobs", "2", "--out",
                               out.string()};
  {
    auto slow = cmd;
    slow.insert(slow.end(), {"--set", "wait:=60"});
    Child first(slow, tempDir("sweepkill_first"));
    REQUIRE(eventually([&] { return processesWith(out.string()).size() == 2; }, std::chrono::seconds(30)));
    first.signal(SIGKILL);
    first.wait();
  }
  // the hosts got their parent-death signal: gone within a second or two
  CHECK(eventually([&] { return processesWith(out.string()).empty(); }, std::chrono::seconds(5)));
  // the same runs again (but that the hosts do not wait): a new sweep of that folder
  fs::remove_all(out);
  Result again = run(cmd, std::chrono::seconds(120));
  INFO(again.err);
  CHECK(again.code == 0);
  CHECK_THAT(again.err, Catch::Contains("2 runs (0 done before)"));
  CHECK(runDirs(out).size() == 2);
  CHECK_THAT(readFile(out / "speed=1+seed=0" / "status.json"), Catch::Contains("\"exit\": 0"));
}

TEST_CASE("catsim-sweep: a host that outlives a killed sweep is waited for, its folder untouched until it ends",
          "[tools][sweep]") {
  plugins();
  auto d = tempDir("sweeplock");
  fs::path sc = sweepScenario(d), out = d / "out";
  std::vector<std::string> cmd{sweep(), sc.string(), "--grid", "speed=[1]", "--out", out.string()};
  REQUIRE(run(cmd).code == 0);
  // a stand-in for a host left running: a process holding the run's lock
  fs::remove_all(out / "speed=1+seed=0");
  auto holder = tempDir("sweeplock_holder");
  writeFile(
      holder / "hold.py",
      "import fcntl, sys, time\nf = open(sys.argv[1], 'a')\nfcntl.flock(f, fcntl.LOCK_EX)\nprint('held', flush=True)\n"
      "time.sleep(2)\n");
  Child hold({"/usr/bin/python3", (holder / "hold.py").string(), (out / ".locks" / "speed=1+seed=0").string()}, holder);
  REQUIRE(eventually([&] { return readFile(holder / "stdout").find("held") != std::string::npos; }));
  auto t0 = std::chrono::steady_clock::now();
  Result r = run(cmd, std::chrono::seconds(60));
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("a host of an earlier sweep still runs in its folder; waiting for it"));
  CHECK(std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(1000));
  CHECK(fs::exists(out / "speed=1+seed=0" / "status.json"));
}
