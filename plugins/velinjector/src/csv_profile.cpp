#include "csv_profile.hpp"

#include <catsim/csv.hpp>
#include <catsim/error.hpp>
#include <catsim/files.hpp>
#include <catsim/strings.hpp>

#include <cmath>
#include <cstdio>

namespace velinjector {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

std::vector<Row> readProfile(const std::string& file, const std::string& time_col, const std::string& vel_col) {
  // strict CSV: UTF-8, commas, a header naming each column once, as many cells in every row
  auto t = catsim::csv::read(catsim::readTextFile(file, "speed profile"), file);
  size_t tc = t.column(time_col, "time_col"), vc = t.column(vel_col, "vel_col");
  if (t.rows.empty()) throw catsim::Error(file + ":1:1: a header and no rows");
  std::vector<Row> out;
  for (auto& row : t.rows) {
    auto cell = [&](size_t col, const std::string& name) {
      const catsim::csv::Cell& c = row[col];
      std::string where = t.at(c) + name + ": ";
      if (c.text.empty()) throw catsim::Error(where + "the cell is empty");
      // decimal numbers only: no spaces, hex (0x1p-3), nan or inf
      auto v = catsim::parseDouble(c.text);
      if (!v || !std::isfinite(*v))
        throw catsim::Error(where + "'" + catsim::printable(catsim::clip(c.text, 60)) + "' is not a decimal number");
      return *v;
    };
    Row x{cell(tc, time_col), cell(vc, vel_col)};
    const catsim::csv::Cell &tcell = row[tc], &vcell = row[vc];
    if (std::abs(x.t) > kMaxTime)
      throw catsim::Error(t.at(tcell) + time_col + ": time " + tcell.text + " s is beyond the 1e9 s a run may last");
    if (out.empty() && x.t < 0)
      throw catsim::Error(t.at(tcell) + time_col + ": the first time " + tcell.text + " s is negative");
    if (!out.empty() && !(x.t > out.back().t))
      throw catsim::Error(t.at(tcell) + time_col + ": time " + catsim::printable(tcell.text) +
                          " does not increase (the row before says " + num(out.back().t) + ")");
    if (std::abs(x.v) > 100) throw catsim::Error(t.at(vcell) + vel_col + ": " + num(x.v) + " m/s is beyond 100 m/s");
    out.push_back(x);
  }
  return out;
}

}  // namespace velinjector
