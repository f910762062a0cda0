// The SDK's text idioms where a mistake is a security hole or a wrong line number: shell
// quoting, decimal numbers, strict CSV.
#include <catsim/csv.hpp>
#include <catsim/strings.hpp>

#include "../support/process.hpp"

#include <catch2/catch.hpp>

using namespace catsim::test;

TEST_CASE("strings: shellQuote gives the shell back exactly the text, whatever it holds", "[sdk][strings]") {
  auto d = tempDir("quote");
  for (std::string s : {"plain", "", "a b", "it's", "'", "''", "x';touch pwned;'", "$(touch pwned)", "`touch pwned`",
                        "a\nb\n", "semi;colon", "back\\slash", "\"double\"", "$HOME ${PATH} $((1+1))", "-n", "*",
                        "\xc3\xbc tab\there"}) {
    // the script prints its one argument back, between markers
    writeFile(d / "s.sh", "printf '[%s]' " + catsim::shellQuote(s) + "\n");
    Result r = run({"/bin/sh", (d / "s.sh").string()}, std::chrono::seconds(10), d);
    INFO("text: " << s);
    CHECK(r.code == 0);
    CHECK(r.out == "[" + s + "]");
  }
  CHECK_FALSE(std::filesystem::exists(d / "pwned"));
  CHECK_THROWS_WITH(catsim::shellQuote(std::string("a\0b", 3)), Catch::Contains("a NUL byte cannot be passed"));
}

TEST_CASE("strings: numbers are decimal text only", "[sdk][strings]") {
  for (const char* ok : {"1", "-2.5", "+3", ".5", "5.", "1e3", "1E-3", "-0.0"})
    CHECK(catsim::parseDouble(ok).has_value());
  for (const char* bad : {"0x1p-3", "0x10", "nan", "infinity", " 1", "1 ", "1_000", "1e", "--1", "1.2.3", ""})
    CHECK_FALSE(catsim::parseDouble(bad).has_value());
  CHECK(catsim::parseDouble(".inf") == HUGE_VAL);
  CHECK(catsim::parseInt("-42") == -42);
  for (const char* bad : {"0x10", " 1", "1.0", "+", "9223372036854775808"}) CHECK_FALSE(catsim::parseInt(bad).has_value());
}

TEST_CASE("strings: csv::read gives every cell its line and column", "[sdk][strings]") {
  auto t = catsim::csv::read("a,\"b,c\",d\r\n1,\"2\n3\",\"x\"\"y\"\n", "t.csv");
  REQUIRE(t.header.size() == 3);
  CHECK(t.header[1].text == "b,c");
  REQUIRE(t.rows.size() == 1);
  CHECK(t.rows[0][1].text == "2\n3");
  CHECK(t.rows[0][2].text == "x\"y");
  CHECK(t.rows[0][2].line == 3);
  CHECK(t.rows[0][2].column == 4);  // after 3", on the quoted line
  CHECK(t.column("d", "col") == 2);
  CHECK_THROWS_WITH(t.column("e", "col"), Catch::Contains("t.csv:1:1: no column 'e' (col); the header has: a, b,c, d"));
}
