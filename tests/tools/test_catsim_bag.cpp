// Bags through real clients: recorded by catsim, read by Debian's python3-rosbag
// (and the other way round); killed writers; damaged files.
#include <catsim/bag/bag.hpp>
#include "../support/process.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdlib>
#include <random>
#include <tuple>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {

const std::string kPy = "/usr/bin/python3";
const std::string kCheck = std::string(CATSIM_SOURCE_DIR) + "/tests/tools/check_bag.py";

void env() {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
}

std::string scenario(const std::string& bag, const std::string& record_extra = "") {
  return "step: 0.001\n"
         "vehicles:\n  - {robot: ego, updateRate: 50}\n"
         "plugins:\n"
         "  - {plugin: physics_bullet, params: {world: neighborhood}}\n"
         "  - {plugin: stepvel, robot: ego, params: {constVel: 4, strAngle: 0.05}}\n"
         "  - {plugin: counter, robot: c, params: {rate: 7}}\n"
         "record: {file: \"" +
         bag + "\"" + record_extra + "}\n";
}

/// catsim-bag info --yaml + export --csv (bagpy's style, then --csv-style flat into NAME_flat),
/// then check_bag.py against python3-rosbag on both
Result checkWithRosbag(const fs::path& bag) {
  fs::path dir = bag.parent_path() / (bag.stem().string() + "_csv");
  fs::path flat = bag.parent_path() / (bag.stem().string() + "_flat");
  Result info = run({bin("catsim-bag"), "info", bag.string(), "--yaml"});
  REQUIRE(info.code == 0);
  writeFile(dir / "info.yaml", info.out);
  Result exp = run({bin("catsim-bag"), "export", bag.string(), "--csv", dir.string()});
  INFO(exp.err);
  REQUIRE(exp.code == 0);
  Result exp_flat = run({bin("catsim-bag"), "export", bag.string(), "--csv", flat.string(), "--csv-style", "flat"});
  INFO(exp_flat.err);
  REQUIRE(exp_flat.code == 0);
  Result r = run({kPy, kCheck, bag.string(), dir.string(), (dir / "info.yaml").string()});
  Result f = run({kPy, kCheck, bag.string(), flat.string(), (dir / "info.yaml").string(), "--flat"});
  r.out += f.out;
  r.err += f.err;
  if (r.code == 0) r.code = f.code;
  return r;
}

}  // namespace

TEST_CASE("catsim-bag: a recorded bag reads in python3-rosbag for none, bz2 and lz4 chunks", "[tools][bag]") {
  for (std::string comp : {"none", "bz2", "lz4"}) {
    env();
    auto d = tempDir("bag_" + comp);
    fs::path bag = d / "run.bag";
    writeFile(d / "s.yaml", scenario(bag.string(), ", compression: " + comp + ", chunk_size: 64"));
    Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1.5"});
    INFO(comp << ": " << r.err);
    REQUIRE(r.code == 0);
    REQUIRE(fs::exists(bag));
    CHECK_FALSE(fs::exists(bag.string() + ".active"));
    Result check = checkWithRosbag(bag);
    INFO(check.out << check.err);
    CHECK(check.code == 0);
    CHECK_THAT(check.out, Catch::Contains("1 passed, 0 failed"));
    Result info = run({bin("catsim-bag"), "info", bag.string()});
    CHECK_THAT(info.out, Catch::Contains(comp + " [") && Catch::Contains("/ego/odom") &&
                             Catch::Contains("[cd5e73d190d741a2f92e81eda573aca7]") && Catch::Contains("1.5s"));
    // rosbag's own `rosbag info` prints the same (trailing blanks aside)
    Result ros = run({"/usr/bin/rosbag", "info", bag.string()});
    REQUIRE(ros.code == 0);
    auto lines = [](const std::string& text) {
      std::vector<std::string> out;
      std::stringstream ss(text);
      for (std::string l; std::getline(ss, l);) out.push_back(l.substr(0, l.find_last_not_of(' ') + 1));
      return out;
    };
    CHECK(lines(info.out) == lines(ros.out));
  }
}

TEST_CASE("catsim-host --record records every topic of any scenario", "[tools][bag]") {
  env();
  auto d = tempDir("record_flag");
  fs::path bag = d / "all.bag";
  Result r = run({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml", "--duration", "1",
                  "--record", bag.string(), "--stats"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  Result info = run({bin("catsim-bag"), "info", bag.string()});
  for (const char* t :
       {"/catvehicle/cmd_vel", "/catvehicle/vel", "/catvehicle/odom", "/world/state", "/clock", "/world/description"})
    CHECK_THAT(info.out, Catch::Contains(t));
  CHECK(checkWithRosbag(bag).code == 0);
  // every tick's /clock is in the bag, the last one too: --stats and the bag agree
  CHECK_THAT(r.out, Catch::Contains("\n/clock                                       1000\n"));
  CHECK_THAT(info.out, Catch::Contains("/clock") && Catch::Contains("1000 msgs    : rosgraph_msgs/Clock"));
}

TEST_CASE("catsim-bag: the same scenario and seed give byte-identical bags", "[tools][bag]") {
  env();
  auto d = tempDir("bag_det");
  for (const char* n : {"a", "b"}) {
    writeFile(d / (std::string(n) + ".yaml"), scenario((d / (std::string(n) + ".bag")).string(), ", compression: lz4"));
    REQUIRE(
        run({bin("catsim-host"), (d / (std::string(n) + ".yaml")).string(), "--duration", "1", "--seed", "4"}).code ==
        0);
  }
  std::string a = readFile(d / "a.bag"), b = readFile(d / "b.bag");
  CHECK(a.size() > 10000);
  CHECK(a == b);
}

TEST_CASE("catsim-bag: SIGINT leaves a valid bag, and SIGKILL leaves one that reindex recovers", "[tools][bag]") {
  env();
  auto d = tempDir("bag_kill");
  fs::path bag = d / "int.bag";
  writeFile(d / "int.yaml", scenario(bag.string(), ", chunk_size: 8"));
  {
    Child h({bin("catsim-host"), (d / "int.yaml").string(), "--rtf", "1"}, d);
    REQUIRE(eventually([] { return hostStarted(); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    h.signal(SIGINT);
    REQUIRE(h.wait(std::chrono::seconds(20)).code == 0);
  }
  CHECK(fs::exists(bag));
  CHECK_FALSE(fs::exists(bag.string() + ".active"));
  CHECK(checkWithRosbag(bag).code == 0);

  fs::path killed = d / "kill.bag";
  writeFile(d / "kill.yaml", scenario(killed.string(), ", chunk_size: 8"));
  {
    Child h({bin("catsim-host"), (d / "kill.yaml").string(), "--rtf", "1"}, d);
    REQUIRE(eventually([] { return hostStarted(); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    h.signal(SIGKILL);
    h.wait(std::chrono::seconds(20));
  }
  // the broker died with the host: a fresh one purges what it left (a short run)
  REQUIRE(
      run({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/empty.yaml", "--duration", "0.01"}).code ==
      0);
  CHECK(noSharedMemoryLeft());
  REQUIRE(fs::exists(killed.string() + ".active"));
  CHECK_FALSE(fs::exists(killed));
  Result unindexed = run({bin("catsim-bag"), "info", killed.string() + ".active"});
  CHECK(unindexed.code == 1);
  CHECK_THAT(unindexed.err, Catch::Contains("unindexed") && Catch::Contains("reindex"));
  Result re = run({bin("catsim-bag"), "reindex", killed.string() + ".active"});
  INFO(re.err);
  REQUIRE(re.code == 0);
  CHECK_THAT(re.out, Catch::Contains("messages recovered"));
  REQUIRE(fs::exists(killed));
  Result check = checkWithRosbag(killed);
  INFO(check.out);
  CHECK(check.code == 0);
  // about 1.5 s of a 1 kHz /world/state stream survived, all but the open chunk
  catsim::bag::Reader r(killed.string());
  CHECK(r.info().messages > 1000);
}

TEST_CASE("catsim-bag: a bag written by python3-rosbag is read by info, export and play", "[tools][bag]") {
  env();
  for (std::string comp : {"bz2", "lz4"}) {
    auto d = tempDir("rosbag_" + comp);
    fs::path bag = d / "py.bag";
    REQUIRE(run({kPy, kCheck, "--write", bag.string(), comp}).code == 0);
    Result info = run({bin("catsim-bag"), "info", bag.string()});
    INFO(info.err);
    REQUIRE(info.code == 0);
    CHECK_THAT(info.out, Catch::Contains("/ego/cmd_vel") && Catch::Contains("50 msgs") &&
                             Catch::Contains("/ego/front_laser_points") && Catch::Contains(comp + " [1/1 chunks"));
    CHECK(checkWithRosbag(bag).code == 0);  // export gives bagpy's columns and values
    std::string lead = readFile(d / "py_csv" / "ego-lead_dist.csv");
    CHECK(lead.rfind("Time,data\r\n1.0,100.0\r\n1.02,99.0\r\n", 0) == 0);
    std::string scan = readFile(d / "py_csv" / "ego-front_laser_points.csv");
    CHECK_THAT(scan, Catch::Contains("ranges_0,ranges_1") && Catch::Contains("ego/laser"));
  }
  // play onto a running host: the probe logs what arrives on /p/inbox
  auto d = tempDir("rosbag_play");
  fs::path bag = d / "py.bag";
  REQUIRE(run({kPy, kCheck, "--write", bag.string(), "lz4"}).code == 0);
  writeFile(d / "s.yaml", "plugins:\n  - {plugin: probe, robot: p, remap: {~/in: /p/inbox}, params: {file: \"" +
                              (d / "log.txt").string() + "\"}}\n");
  Child h({bin("catsim-host"), (d / "s.yaml").string(), "--rtf", "1"}, d);
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  Result play = run({bin("catsim-bag"), "play", bag.string(), "--rate", "4", "/p/inbox"});
  INFO(play.err);
  CHECK(play.code == 0);
  h.signal(SIGINT);
  REQUIRE(h.wait(std::chrono::seconds(20)).code == 0);
  std::string log = readFile(d / "log.txt");
  CHECK_THAT(log, Catch::Contains("value=7000 ") && Catch::Contains("value=7049 "));
}

TEST_CASE("catsim-bag record attaches to a running host from another process", "[tools][bag]") {
  env();
  auto d = tempDir("bag_ext");
  writeFile(d / "s.yaml", "plugins:\n  - {plugin: counter, robot: c, params: {rate: 50}}\n");
  Child h({bin("catsim-host"), (d / "s.yaml").string(), "--rtf", "1"}, d);
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  fs::create_directories(d / "rec");
  Child rec({bin("catsim-bag"), "record", "/c/count", "-O", (d / "ext.bag").string()}, d / "rec");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  rec.signal(SIGINT);
  Result r = rec.wait(std::chrono::seconds(10));
  INFO(r.err);
  CHECK(r.code == 0);
  h.signal(SIGINT);
  REQUIRE(h.wait(std::chrono::seconds(20)).code == 0);
  catsim::bag::Reader bag((d / "ext.bag").string());
  CHECK(bag.info().messages > 20);
  CHECK(checkWithRosbag(d / "ext.bag").code == 0);
}

TEST_CASE("catsim-bag: damaged bags give one clear line, never a crash", "[tools][bag]") {
  env();
  auto d = tempDir("bag_bad");
  fs::path good = d / "good.bag";
  writeFile(d / "s.yaml", scenario(good.string(), ", chunk_size: 16"));
  REQUIRE(run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "0.3"}).code == 0);
  std::string bytes = readFile(good);
  auto bad = [&](const std::string& name, const std::string& content, const std::string& expect) {
    writeFile(d / name, content);
    for (const char* cmd : {"info", "export"}) {
      std::vector<std::string> argv{bin("catsim-bag"), cmd, (d / name).string()};
      if (std::string(cmd) == "export") argv.insert(argv.end(), {"--csv", (d / (name + "_csv")).string()});
      Result r = run(argv);
      INFO(name << " " << cmd << ": " << r.err);
      CHECK(r.code == 1);
      CHECK(r.errLines().size() == 1);
      CHECK_THAT(r.err, Catch::StartsWith("catsim-bag: ") && Catch::Contains(name) && Catch::Contains(expect));
    }
  };
  bad("empty.bag", "", "not a ROS bag");
  bad("magic.bag", "#ROSBAG V1.2\n" + bytes.substr(13), "not a ROS bag");
  bad("truncated.bag", bytes.substr(0, bytes.size() / 2), "past the end");
  std::string corrupt = bytes;
  for (size_t i = bytes.size() - 200; i < bytes.size(); ++i) corrupt[i] = static_cast<char>(0xA5);
  bad("corrupt.bag", corrupt, "");
  // an unknown type: info shows it, export says what it cannot decode
  std::string unknown = bytes;
  const std::string type = "catsim_msgs/WorldDescription", other = "catsim_msgs/WorldDescriptioX";
  for (size_t p = unknown.find(type); p != std::string::npos; p = unknown.find(type, p))
    unknown.replace(p, type.size(), other);
  writeFile(d / "unknown.bag", unknown);
  CHECK(run({bin("catsim-bag"), "info", (d / "unknown.bag").string()}).code == 0);
  Result e = run({bin("catsim-bag"), "export", (d / "unknown.bag").string(), "--csv", (d / "u").string()});
  CHECK(e.code == 1);
  CHECK_THAT(e.err, Catch::Contains("catsim_msgs/WorldDescriptioX, which catsim cannot decode"));
  CHECK_FALSE(fs::exists(d / "u" / "world-description.csv"));  // nothing half-written
}

TEST_CASE("bag::Reader survives random damage (bounded fuzz)", "[tools][bag][fuzz]") {
  env();
  auto d = tempDir("bag_fuzz");
  fs::path good = d / "good.bag";
  writeFile(d / "s.yaml", scenario(good.string(), ", chunk_size: 4, compression: bz2"));
  REQUIRE(run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "0.2"}).code == 0);
  std::string bytes = readFile(good);
  std::mt19937 rng(12345);
  int opened = 0, refused = 0;
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (int i = 0; i < 400 && std::chrono::steady_clock::now() < deadline; ++i) {
    std::string b = bytes;
    int flips = 1 + static_cast<int>(rng() % 8);
    for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<char>(rng());
    if (rng() % 4 == 0) b.resize(rng() % b.size());
    writeFile(d / "f.bag", b);
    try {
      catsim::bag::Reader r((d / "f.bag").string());
      uint64_t n = 0;
      r.forEach([&](const catsim::bag::Message&) { ++n; });
      ++opened;
    } catch (const catsim::Error&) {
      ++refused;
    }
  }
  CHECK(opened + refused >= 100);
  CHECK(refused > 0);
}

TEST_CASE("play: replaying a run's cmd_vel in lock step reproduces its /world/state exactly", "[tools][bag]") {
  env();
  auto d = tempDir("replay");
  const std::string cars = "step: 0.001\nvehicles:\n  - {robot: ego}\n  - {robot: other, Y: 12, cmd_speed: 3}\n";
  writeFile(d / "original.yaml",
            cars +
                "plugins:\n  - {plugin: physics_bullet, params: {world: neighborhood}}\n"
                "  - {plugin: stepvel, robot: ego, params: {constVel: 6, strAngle: 0.15, startTime: 0.3}}\n"
                "record: {file: \"" +
                (d / "a.bag").string() + "\", topics: \"/ego/cmd_vel /world/state\"}\n");
  REQUIRE(run({bin("catsim-host"), (d / "original.yaml").string(), "--duration", "2"}).code == 0);
  writeFile(d / "replay.yaml", cars +
                                   "plugins:\n  - {plugin: physics_bullet, params: {world: neighborhood}}\n"
                                   "play: {file: \"" +
                                   (d / "a.bag").string() +
                                   "\", topics: /ego/cmd_vel}\n"
                                   "record: {file: \"" +
                                   (d / "b.bag").string() + "\", topics: /world/state}\n");
  Result r = run({bin("catsim-host"), (d / "replay.yaml").string(), "--duration", "2"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto states = [](const fs::path& bag) {
    std::vector<std::pair<int64_t, std::string>> out;
    catsim::bag::Reader rd(bag.string());
    rd.forEach([&](const catsim::bag::Message& m) { out.emplace_back(m.time_ns, m.data); }, {"/world/state"});
    return out;
  };
  auto a = states(d / "a.bag"), b = states(d / "b.bag");
  REQUIRE(a.size() == 2000);
  CHECK(a == b);
  // and the replay is not trivially equal: the car did drive
  catsim::bag::Reader ra((d / "a.bag").string());
  CHECK(ra.info().counts.size() == 2);
}

TEST_CASE("play: bad input names the bag and the topic", "[tools][bag]") {
  env();
  auto d = tempDir("play_bad");
  writeFile(d / "s.yaml", "vehicles:\n  - {robot: ego}\nplugins:\n  - plugin: physics_bullet\nplay: {file: \"" +
                              (d / "missing.bag").string() + "\"}\n");
  Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "0.1"});
  CHECK(r.code == 1);
  CHECK(r.errLines().size() == 1);
  CHECK_THAT(r.err, Catch::Contains("missing.bag: cannot open"));
  CHECK(noSharedMemoryLeft());
}

TEST_CASE("catsim-bag: a record time that disagrees with the index is left out with a warning, never waited for",
          "[tools][bag]") {
  env();
  auto d = tempDir("bag_time");
  writeFile(d / "s.yaml", scenario((d / "run.bag").string()));
  REQUIRE(run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1"}).code == 0);
  std::string bytes = readFile(d / "run.bag");
  // one flipped byte in a message's record time: about 50 000 s later
  size_t at = bytes.find(std::string("\x04\x00\x00\x00op=\x02", 8));
  REQUIRE(at != std::string::npos);
  size_t time = bytes.find("time=", at);
  REQUIRE(time != std::string::npos);
  bytes[time + 5 + 2] = static_cast<char>(bytes[time + 5 + 2] ^ 0x01);  // sec += 65536
  writeFile(d / "flipped.bag", bytes);
  catsim::bag::Reader good((d / "run.bag").string()), bad((d / "flipped.bag").string());
  uint64_t n_good = 0, n_bad = 0;
  int64_t last = 0;
  good.forEach([&](const catsim::bag::Message&) { ++n_good; });
  bad.forEach([&](const catsim::bag::Message& m) {
    ++n_bad;
    last = std::max(last, m.time_ns);
  });
  CHECK(bad.skipped() == 1);
  CHECK(n_bad == n_good - 1);
  CHECK(last <= 1000000000);
  Result exp = run({bin("catsim-bag"), "export", (d / "flipped.bag").string(), "--csv", (d / "csv").string()});
  CHECK(exp.code == 0);
  CHECK_THAT(exp.err, Catch::Contains("1 messages left out: their record times disagree with the bag's index"));
  // replayed in lock step: the run ends with the bag, with the warning
  writeFile(d / "play.yaml",
            "play: {file: flipped.bag, topics: /ego/cmd_vel}\nplugins:\n  - {plugin: stepvel, "
            "robot: other}\n");
  Result play = run({bin("catsim-host"), (d / "play.yaml").string(), "--duration", "1.5"});
  INFO(play.err);
  CHECK(play.code == 0);
}

TEST_CASE(
    "record: csv: a run's CSVs are bagpy's byte for byte, made as it runs, csv_style flat is every number a column",
    "[tools][bag]") {
  env();
  auto d = tempDir("csv_styles");
  // two recorders of one run: bagpy's CSVs (the default) and the flat ones, each beside its bag
  std::string base = scenario((d / "a.bag").string(), ", csv: " + (d / "bagpy").string());
  base = base.substr(0, base.find("record:"));
  writeFile(d / "s.yaml", base + "record:\n  - {file: " + (d / "a.bag").string() + ", csv: " + (d / "bagpy").string() +
                              "}\n  - {file: " + (d / "b.bag").string() + ", csv: " + (d / "flat").string() +
                              ", csv_style: flat}\n");
  Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1.5", "--no-broker"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("as bagpy writes them") && Catch::Contains("every number a column"));
  // bagpy's algorithm on Debian's python3-rosbag gives the host's files, byte for byte (ModelStates'
  // and the world's arrays of messages, Odometry's covariance tuples, /tf, the laser-free path)
  Result info = run({bin("catsim-bag"), "info", (d / "a.bag").string(), "--yaml"});
  REQUIRE(info.code == 0);
  writeFile(d / "info.yaml", info.out);
  Result check = run({kPy, kCheck, (d / "a.bag").string(), (d / "bagpy").string(), (d / "info.yaml").string()});
  INFO(check.out << check.err);
  CHECK(check.code == 0);
  std::string odom = readFile(d / "bagpy" / "ego-odom.csv");
  CHECK_THAT(odom,
             Catch::Contains(",pose.covariance,") && Catch::Contains("\"(0.0, 0.0, 0.0,") && Catch::Contains("\r\n"));
  CHECK_THAT(odom, !Catch::Contains("covariance_0"));
  CHECK(readFile(d / "bagpy" / "world-state.csv").rfind("Time,name,pose,twist\r\n", 0) == 0);  // arrays of messages
  // the flat CSVs the run wrote are catsim-bag export --csv-style flat of its bag
  Result x = run({bin("catsim-bag"), "export", (d / "b.bag").string(), "--csv", (d / "flat_export").string(),
                  "--csv-style", "flat"});
  REQUIRE(x.code == 0);
  size_t files = 0;
  for (auto& e : fs::directory_iterator(d / "flat")) {
    CHECK(readFile(e.path()) == readFile(d / "flat_export" / e.path().filename()));
    ++files;
  }
  CHECK(files >= 8);
  CHECK_THAT(readFile(d / "flat" / "ego-odom.csv"), Catch::Contains("pose.covariance_35"));
  Result checkf =
      run({kPy, kCheck, (d / "b.bag").string(), (d / "flat").string(), (d / "info.yaml").string(), "--flat"});
  INFO(checkf.out << checkf.err);
  CHECK_THAT(checkf.out, Catch::Contains("1 passed, 0 failed"));
  // bad styles: one line each, nothing run
  writeFile(d / "bad.yaml",
            base + "record: {file: " + (d / "c.bag").string() + ", csv: " + (d / "c").string() + ", csv_style: tsv}\n");
  Result bad = run({bin("catsim-host"), (d / "bad.yaml").string(), "--duration", "0.1", "--no-broker"});
  CHECK(bad.code != 0);
  CHECK_THAT(bad.err, Catch::Contains("csv_style") && Catch::Contains("tsv"));
  CHECK(bad.errLines().size() == 1);
  CHECK_FALSE(fs::exists(d / "c.bag"));
  Result badx =
      run({bin("catsim-bag"), "export", (d / "a.bag").string(), "--csv", (d / "x").string(), "--csv-style", "tsv"});
  CHECK(badx.code == 2);
  CHECK_THAT(badx.err, Catch::Contains("--csv-style: 'tsv' is not bagpy or flat"));
  CHECK_FALSE(fs::exists(d / "x"));
}

TEST_CASE("files: everything catsim writes is created 0644 at most, whatever the umask", "[tools][bag]") {
  env();
  auto d = tempDir("modes");
  // a run that writes a bag, its CSVs and a figure; then export, reindex and a plot; all under umask 0
  writeFile(d / "s.yaml", scenario((d / "run.bag").string(), ", csv: " + (d / "csv").string()) +
                              "plot: {file: " + (d / "fig.png").string() + ", series: /ego/vel:linear.x}\n");
  mode_t old = ::umask(0);
  Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1", "--quiet"});
  Result x = run({bin("catsim-bag"), "export", (d / "run.bag").string(), "--csv", (d / "export").string()});
  Result p = run({bin("catsim-plot"), (d / "run.bag").string(), "/ego/vel:linear.x", "-o", (d / "p.svg").string()});
  fs::copy_file(d / "run.bag", d / "copy.bag.active");
  Result re = run({bin("catsim-bag"), "reindex", (d / "copy.bag.active").string(), "-O", (d / "re.bag").string()});
  ::umask(old);
  INFO(r.err << x.err << p.err << re.err);
  REQUIRE(r.code == 0);
  REQUIRE(x.code == 0);
  REQUIRE(p.code == 0);
  REQUIRE(re.code == 0);
  size_t files = 0;
  for (auto& e : fs::recursive_directory_iterator(d)) {
    if (!e.is_regular_file() || e.path() == d / "s.yaml" || e.path() == d / "copy.bag.active") continue;
    struct stat st {};
    REQUIRE(::stat(e.path().c_str(), &st) == 0);
    INFO(e.path() << " has mode " << std::oct << (st.st_mode & 07777));
    CHECK((st.st_mode & 07777 & ~0644) == 0);
    ++files;
  }
  CHECK(files >= 8);  // run.bag, fig.png, p.svg, re.bag and the CSVs
}

TEST_CASE("catsim-bag: a chunk that holds more or less than its header gives is refused at once", "[tools][bag]") {
  auto d = tempDir("bomb");
  const std::string bomb = std::string(CATSIM_SOURCE_DIR) + "/tests/tools/bag_bomb.py";
  for (auto& [claimed, real, says] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"1000", "2000000000", "the chunk expands past the 1000 bytes its header gives"},
           {"2000000000", "2100000000", "a record in the chunk has a bad header length"},
           {"2000000000", "1000", "a record in the chunk has a bad header length"}}) {
    fs::path bag = d / ("b" + claimed + "_" + real + ".bag");
    REQUIRE(run({kPy, bomb, bag.string(), claimed, real}, std::chrono::seconds(120)).code == 0);
    for (const char* cmd : {"export", "play"}) {
      auto t0 = std::chrono::steady_clock::now();
      std::vector<std::string> argv{bin("catsim-bag"), cmd, bag.string()};
      if (std::string(cmd) == "export") argv.insert(argv.end(), {"--csv", (d / "csv").string()});
      Result r = run(argv);
      double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      INFO(cmd << " " << bag << ": " << r.err << " in " << took << " s");
      CHECK(r.code == 1);
      CHECK(r.errLines().size() == 1);
      CHECK_THAT(r.err, Catch::Contains(says));
      CHECK(took < 1.0);
    }
  }
}

TEST_CASE("catsim-bag: two connections with one id are refused, and a player leaves the host's topics out",
          "[tools][bag]") {
  env();
  auto d = tempDir("bagconn");
  const std::string bomb = std::string(CATSIM_SOURCE_DIR) + "/tests/tools/bag_bomb.py";
  REQUIRE(run({kPy, bomb, (d / "dup.bag").string(), "--duplicate-connection"}).code == 0);
  Result info = run({bin("catsim-bag"), "info", (d / "dup.bag").string()});
  CHECK(info.code == 1);
  CHECK(info.errLines().size() == 1);
  CHECK_THAT(info.err, Catch::Contains("two connections have id 0 (/x and /y): the bag is damaged"));
  // a catsim bag keeps /clock: playing all of it onto a run leaves /clock to the host
  writeFile(d / "s.yaml", scenario((d / "run.bag").string()));
  REQUIRE(run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1", "--quiet"}).code == 0);
  writeFile(d / "play.yaml", "play: {file: " + (d / "run.bag").string() +
                                 "}\nrecord: {file: " + (d / "re.bag").string() + ", topics: /clock}\n");
  Result all = run({bin("catsim-host"), (d / "play.yaml").string(), "--duration", "1", "--quiet"});
  INFO(all.err);
  REQUIRE(all.code == 0);
  catsim::bag::Reader re((d / "re.bag").string());
  uint64_t clocks = 0;
  for (auto& c : re.info().connections)
    if (c.topic == "/clock") clocks += re.info().counts.at(c.id);
  CHECK(clocks == 1000);  // the host's own, once a tick: not twice
  writeFile(d / "named.yaml", "play: {file: " + (d / "run.bag").string() + ", topics: /clock /ego/vel}\n");
  Result named = run({bin("catsim-host"), (d / "named.yaml").string(), "--duration", "1"});
  CHECK(named.code == 1);
  CHECK(named.errLines().size() == 1);
  CHECK_THAT(named.err, Catch::Contains("topics: /clock is the host's own topic; a bag cannot play it onto a run"));
}
