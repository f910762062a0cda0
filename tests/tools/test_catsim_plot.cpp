// Figures: valid files of the requested size with something drawn in the plot area.
#include "../support/process.hpp"

#include <cairo.h>
#include <catch2/catch.hpp>

#include <cstdlib>

using namespace catsim::test;
namespace fs = std::filesystem;

namespace {
fs::path recordRun(const fs::path& d) {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
  fs::path bag = d / "run.bag";
  REQUIRE(run({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml", "--duration", "3",
               "--record", bag.string()})
              .code == 0);
  return bag;
}

/// pixels in the plot area that are neither white nor grid grey
int inkedPixels(const fs::path& png, int w, int h) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
  CHECK(cairo_image_surface_get_width(s) == w);
  CHECK(cairo_image_surface_get_height(s) == h);
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  int stride = cairo_image_surface_get_stride(s), colored = 0;
  for (int y = 30; y < h - 100; ++y)
    for (int x = 85; x < w - 25; ++x) {
      const unsigned char* p = data + y * stride + x * 4;  // B G R (A/x), native endian
      int b = p[0], g = p[1], r = p[2];
      if (std::max({r, g, b}) - std::min({r, g, b}) > 60) ++colored;  // a series colour, not grey
    }
  cairo_surface_destroy(s);
  return colored;
}
}  // namespace

TEST_CASE("catsim-plot draws a PNG of the requested size, and SVG and PDF", "[tools][plot]") {
  auto d = tempDir("plot");
  fs::path bag = recordRun(d);
  Result r = run({bin("catsim-plot"), bag.string(), "/catvehicle/vel:linear.x", "/catvehicle/cmd_vel:linear.x", "-o",
                  (d / "speed.png").string(), "-W", "800", "-H", "500", "--title", "speed"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::string png = readFile(d / "speed.png");
  REQUIRE(png.size() > 1000);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  CHECK(inkedPixels(d / "speed.png", 800, 500) > 500);
  for (std::string ext : {"svg", "pdf"}) {
    fs::path f = d / ("speed." + ext);
    REQUIRE(run({bin("catsim-plot"), bag.string(), "/catvehicle/odom:pose.pose.position.x", "-o", f.string()}).code ==
            0);
    std::string s = readFile(f);
    CHECK_THAT(s.substr(0, 64), Catch::Contains(ext == "svg" ? "<?xml" : "%PDF"));
  }
}

TEST_CASE("catsim-plot refuses unknown topics, fields and formats in one line", "[tools][plot]") {
  auto d = tempDir("plot_bad");
  fs::path bag = recordRun(d);
  auto refused = [&](std::vector<std::string> args, const std::string& expect) {
    args.insert(args.begin(), bin("catsim-plot"));
    Result r = run(args);
    INFO(r.err);
    CHECK(r.code == 1);
    CHECK(r.errLines().size() == 1);
    CHECK_THAT(r.err, Catch::Contains(expect));
  };
  refused({bag.string(), "/nope:data", "-o", (d / "a.png").string()}, "no topic /nope");
  refused({bag.string(), "/catvehicle/vel:linear.w", "-o", (d / "a.png").string()}, "has no field 'linear.w'");
  refused({bag.string(), "/catvehicle/vel:linear.x", "-o", (d / "a.gif").string()}, "give a .png, .svg or .pdf");
  CHECK_FALSE(fs::exists(d / "a.png"));
  CHECK_FALSE(fs::exists(d / "a.png.part"));
}

TEST_CASE("plot: a scenario draws its figure when the run ends", "[tools][plot]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("plot_entry");
  writeFile(d / "s.yaml",
            "duration: 2\nvehicles:\n  - {robot: ego}\n"
            "plugins:\n  - plugin: physics_bullet\n  - {plugin: stepvel, robot: ego, params: {constVel: 5}}\n"
            "plot: {file: \"" +
                (d / "fig.png").string() +
                "\", series: \"/ego/vel:linear.x /ego/odom:pose.pose.position.x\", width: 640, height: 400}\n");
  Result r = run({bin("catsim-host"), (d / "s.yaml").string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(inkedPixels(d / "fig.png", 640, 400) > 300);
}

TEST_CASE("plot and record: shutdowns side by side still tell their lines in order and fail the run", "[tools][plot]") {
  // the recorder's and the plotters' shutdowns run on threads of their own (parallel_shutdown);
  // a figure with no data (no contact, so nothing on /ego/collisions) fails the run in one line
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("plot_parallel");
  writeFile(d / "s.yaml",
            "step: 0.01\nvehicles:\n  - {robot: ego}\nplugins:\n"
            "  - {plugin: physics_kinematic, params: {world: empty}}\n"
            "  - {plugin: stepvel, robot: ego, params: {constVel: 2}}\n"
            "record: {file: run.bag, csv: ./csv}\n"
            "plot:\n  - {file: a.png, series: /ego/vel:linear.x}\n"
            "  - {file: b.png, series: /ego/collisions:data}\n");
  Result r = run({bin("catsim-host"), (d / "s.yaml").string(), "--duration", "1", "--no-broker"});
  CHECK(r.code == 1);
  auto lines = r.errLines();
  REQUIRE(lines.size() == 4);
  CHECK_THAT(lines[0], Catch::StartsWith("[info] record: bag: "));
  CHECK_THAT(lines[1], Catch::StartsWith("[info] record: CSVs: "));
  CHECK_THAT(lines[2], Catch::StartsWith("[info] plot0: figure: "));
  CHECK(lines[3] == "catsim-host: error: plugin plot1 failed to shut down: no data to plot");
  CHECK(inkedPixels(d / "a.png", 1000, 600) > 300);
  CHECK(fs::exists(d / "csv" / "ego-vel.csv"));
  CHECK_FALSE(fs::exists(d / "b.png"));
}

TEST_CASE("catsim-plot --live draws from a running host", "[tools][plot]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("plot_live");
  Child h({bin("catsim-host"), std::string(CATSIM_SOURCE_DIR) + "/configs/neighborhood.yaml", "--rtf", "2"}, d);
  REQUIRE(eventually([] { return hostStarted(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  Result r = run({bin("catsim-plot"), "--live", "1.5", "/catvehicle/vel:linear.x", "-o", (d / "live.png").string(),
                  "-W", "700", "-H", "450"});
  INFO(r.err);
  CHECK(r.code == 0);
  h.signal(SIGINT);
  REQUIRE(h.wait(std::chrono::seconds(20)).code == 0);
  CHECK(inkedPixels(d / "live.png", 700, 450) > 200);
}
