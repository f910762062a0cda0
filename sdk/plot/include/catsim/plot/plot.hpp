// Time-series figures with cairo: PNG, SVG or PDF by the file's extension.
// catsim::plot, shared by catsim-plot and the plotter plugin; installed for third parties.
#pragma once

#include <string>
#include <vector>

namespace catsim::plot {

struct Series {
  std::string label;  // "topic:field [unit]"
  std::vector<double> t, y;
};

struct Options {
  int width{1000}, height{600};
  std::string title;
  std::string xlabel{"sim time [s]"};
  std::string ylabel;  // "": the series' shared unit (or the one series' label)
};

/// draws the series against time into `path` (.png, .svg, .pdf); throws catsim::Error
void draw(const std::vector<Series>& series, const Options& opt, const std::string& path);

/// the unit of a field as CAT Vehicle users read it ("m/s" for /ego/vel:linear.x), or ""
std::string unitOf(const std::string& type, const std::string& topic, const std::string& field);

/// "topic:field" -> {topic, field}; throws catsim::Error naming the spec
std::pair<std::string, std::string> parseSpec(const std::string& spec);

}  // namespace catsim::plot
