// A speed profile from a CSV file: a header row naming the columns, then rows of numbers.
#pragma once

#include <string>
#include <vector>

namespace velinjector {

struct Row {
  double t;  // s, as the file gives it
  double v;  // m/s
};

/// the most a profile's time may be (s): what a run may last
inline constexpr double kMaxTime = 1e9;

/// the (time, speed) rows of `file`; throws catsim::Error "FILE:LINE:COL: column: what" for a
/// missing column, an empty cell, a value that is not a number, a time that does not increase,
/// an empty file, a negative first time, or a file that is not strict CSV (catsim/csv.hpp)
std::vector<Row> readProfile(const std::string& file, const std::string& time_col, const std::string& vel_col);

}  // namespace velinjector
