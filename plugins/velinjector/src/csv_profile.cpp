#include "csv_profile.hpp"

#include <catsim/error.hpp>
#include <catsim/files.hpp>
#include <catsim/strings.hpp>

#include <csv.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <tuple>

namespace velinjector {

namespace {

struct Cell {
  std::optional<std::string> text;  // nullopt: an empty cell
  int line;
};

/// what libcsv's callbacks fill: the rows, each with the line its first cell ended on
struct Sink {
  std::vector<std::vector<Cell>> rows;
  std::vector<Cell> row;
  int line{1};
};

void onField(void* s, size_t len, void* data) {
  auto* k = static_cast<Sink*>(data);
  k->row.push_back(
      {s ? std::optional<std::string>(std::string(static_cast<const char*>(s), len)) : std::nullopt, k->line});
}
void onRow(int, void* data) {
  auto* k = static_cast<Sink*>(data);
  k->rows.push_back(std::move(k->row));
  k->row.clear();
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string trim(std::string s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

std::vector<Row> readProfile(const std::string& file, const std::string& time_col, const std::string& vel_col) {
  std::string text = catsim::readTextFile(file, "speed profile");
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a spreadsheet's byte-order mark
  Sink sink;
  csv_parser p{};
  if (csv_init(&p, CSV_STRICT | CSV_STRICT_FINI | CSV_EMPTY_IS_NULL) != 0)
    throw catsim::Error(file + ": the CSV parser could not start");
  // one physical line at a time, so every cell knows its line
  size_t at = 0;
  bool ok = true;
  while (at < text.size() && ok) {
    size_t nl = text.find('\n', at);
    size_t end = nl == std::string::npos ? text.size() : nl + 1;
    ok = csv_parse(&p, text.data() + at, end - at, onField, onRow, &sink) == end - at;
    if (ok) ++sink.line;
    at = end;
  }
  if (ok) ok = csv_fini(&p, onField, onRow, &sink) == 0;
  int err = csv_error(&p);
  csv_free(&p);
  if (!ok)
    throw catsim::Error(file + ":" + std::to_string(sink.line) + ": not CSV (" + csv_strerror(err) +
                        "; quote a cell that holds a comma or a quote)");
  if (sink.rows.empty())
    throw catsim::Error(file + ": the file is empty (expected a header row: " + time_col + "," + vel_col + ")");

  // the header: find both columns by name
  const auto& head = sink.rows[0];
  int tc = -1, vc = -1;
  std::vector<std::string> names;
  for (size_t i = 0; i < head.size(); ++i) {
    std::string n = trim(head[i].text.value_or(""));
    names.push_back(n);
    if (n == time_col) tc = static_cast<int>(i);
    if (n == vel_col) vc = static_cast<int>(i);
  }
  int hl = head.empty() ? 1 : head[0].line;
  for (auto [want, idx, param] : {std::tuple{time_col, tc, "time_col"}, std::tuple{vel_col, vc, "vel_col"}})
    if (idx < 0)
      throw catsim::Error(file + ":" + std::to_string(hl) + ": no column '" + want + "' (" + param +
                          "); the header has: " + catsim::join(names));
  if (sink.rows.size() < 2) throw catsim::Error(file + ":" + std::to_string(hl) + ": a header and no rows");

  std::vector<Row> out;
  for (size_t r = 1; r < sink.rows.size(); ++r) {
    const auto& row = sink.rows[r];
    int line = row.empty() ? 0 : row[0].line;
    auto cell = [&](int col, const std::string& name) {
      std::string where = file + ":" + std::to_string(line) + ":" + std::to_string(col + 1) + ": " + name + ": ";
      if (static_cast<size_t>(col) >= row.size() || !row[static_cast<size_t>(col)].text ||
          trim(*row[static_cast<size_t>(col)].text).empty())
        throw catsim::Error(where + "the cell is empty");
      std::string s = trim(*row[static_cast<size_t>(col)].text);
      auto v = catsim::parseDouble(s);
      if (!v || !std::isfinite(*v)) throw catsim::Error(where + "'" + catsim::printable(s) + "' is not a number");
      return *v;
    };
    Row x{cell(tc, time_col), cell(vc, vel_col)};
    if (!out.empty() && !(x.t > out.back().t))
      throw catsim::Error(file + ":" + std::to_string(line) + ":" + std::to_string(tc + 1) + ": " + time_col +
                          ": time " + catsim::printable(trim(*row[static_cast<size_t>(tc)].text)) +
                          " does not increase (the row before says " + num(out.back().t) + ")");
    if (std::abs(x.v) > 100)
      throw catsim::Error(file + ":" + std::to_string(line) + ":" + std::to_string(vc + 1) + ": " + vel_col + ": " +
                          num(x.v) + " m/s is beyond 100 m/s");
    out.push_back(x);
  }
  return out;
}

}  // namespace velinjector
