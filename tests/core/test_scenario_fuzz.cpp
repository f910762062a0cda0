// Scenario fuzzing: the real scenarios of configs/, mutated at random (bytes
// flipped, YAML tokens and aliases spliced in, lines repeated, dropped, cut),
// must load or be refused with one catsim::Error line, quickly, never anything else.
#include "config/scenario.hpp"

#include "../support/process.hpp"

#include <catsim/strings.hpp>

#include <catch2/catch.hpp>

#include <chrono>
#include <random>

using namespace catsim::test;
namespace fs = std::filesystem;

TEST_CASE("Scenario fuzz: mutated scenarios load or give one error line, in bounded time", "[core][scenario][fuzz]") {
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_TEST_PLUGIN_DIR ":" CATSIM_PLUGIN_DIR, 1);
  auto d = tempDir("scenario_fuzz");
  std::vector<std::string> seeds;
  for (auto& e : fs::directory_iterator(fs::path(CATSIM_SOURCE_DIR) / "configs")) {
    fs::copy_file(e.path(), d / e.path().filename());  // includes resolve beside the mutant
    seeds.push_back(readFile(e.path()));
  }
  seeds.push_back(
      "args: {n: 2, on: true}\nstep: 0.001\nduration: 0.5\nvehicles:\n  - {robot: a, X: 0}\n  - {robot: b, X: 20, "
      "if: $(arg on)}\nplugins:\n  - {plugin: counter, robot: a, params: {rate: $(arg n)}}\n  - {plugin: probe, "
      "robot: p, remap: {~/in: /a/count}, params: {file: /dev/null}}\nrecord: {file: out.bag}\n");
  const std::vector<std::string> tokens{
      "&a ",     "*a",       "<<: *a",     "{",  "}",   "[", "]",  ": ",    "\n- ", "$(arg x)", "$(env HOME)",
      "\t",      "\xff\xfe", "!!binary ",  "? ", "|\n", "'", "\"", "1e999", "-",    "~",        "&b [*a, *a, *a, *a]",
      "\n---\n", "#",        "%YAML 1.2\n"};
  std::mt19937 rng(20261214);
  int loaded = 0, refused = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int it = 0; it < 600; ++it) {
    std::string s = seeds[rng() % seeds.size()];
    int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      size_t at = rng() % s.size();
      switch (rng() % 6) {
        case 0:  // flip a byte
          s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
          break;
        case 1:  // splice in a YAML token
          s.insert(at, tokens[rng() % tokens.size()]);
          break;
        case 2: {  // repeat a line
          size_t b = s.rfind('\n', at), end = s.find('\n', at);
          b = b == std::string::npos ? 0 : b + 1;
          if (end != std::string::npos) s.insert(end + 1, s.substr(b, end - b + 1));
          break;
        }
        case 3: {  // drop a line
          size_t end = s.find('\n', at);
          s.erase(at, end == std::string::npos ? std::string::npos : end - at);
          break;
        }
        case 4:  // cut the document
          s.resize(at);
          break;
        default:  // an alias bomb at the top
          s = "bomb: &a [x, x, x, x, x, x, x, x]\nb2: &b [*a, *a, *a, *a, *a, *a, *a, *a]\nb3: &c [*b, *b, *b, *b, "
              "*b, *b, *b, *b]\nb4: [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n" +
              s;
      }
    }
    writeFile(d / "mutant.yaml", s);
    auto start = std::chrono::steady_clock::now();
    try {
      catsim::core::loadScenario((d / "mutant.yaml").string(), {});
      ++loaded;
    } catch (const catsim::Error& err) {
      ++refused;
      std::string line = catsim::printable(err.what());
      INFO("mutant " << it << ":\n" << s);
      CHECK(line.find('\n') == std::string::npos);
      CHECK(!line.empty());
    } catch (const std::exception& other) {
      INFO("mutant " << it << ":\n" << s);
      FAIL("not a catsim::Error: " << other.what());
    }
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(3));
  }
  WARN(loaded << " mutants loaded, " << refused << " refused");
  CHECK(refused > 100);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120));
}
