// Time-series figures with cairo: PNG, SVG or PDF by the file's extension.
// catsim::plot, shared by catsim-plot and the plotter plugin; installed for third parties.
#pragma once

#include <string>
#include <vector>

namespace catsim::plot {

struct Series {
  std::string label;  // "topic:field [unit]"
  std::vector<double> t, y;
  int panel{0};  // panels stack top to bottom and share the time axis (0 to 15)
};

/// a space-time diagram: where each car was along a closed road and how fast, over time
/// (the picture of a stop-and-go wave: slow bands that move backwards)
struct SpaceTime {
  std::vector<double> t, s, v;  // samples: time (s), position along the road (m), speed (m/s)
  double length{0};             // the road's length (m); positions wrap at it
  double dt{0.1};               // time between a car's samples (s), for the dots' width
  double v_max{0};              // top of the colour scale (0: the fastest sample)
  std::vector<double> marks;    // times drawn as dashed vertical lines (a controller engaging)
};

struct Options {
  int width{1000}, height{600};
  std::string title;
  std::string xlabel{"sim time [s]"};
  std::string ylabel;  // "": the series' shared unit (or the one series' label)
};

/// draws the series against time into `path` (.png, .svg, .pdf), one panel per distinct
/// Series::panel; throws catsim::Error. The file appears whole or not at all.
void draw(const std::vector<Series>& series, const Options& opt, const std::string& path);

/// draws a space-time diagram into `path`: time across, position up, speed as colour
void drawSpaceTime(const SpaceTime& st, const Options& opt, const std::string& path);

/// the figure format of a path: ".png", ".svg" or ".pdf" (its extension, any case), or ""
/// when catsim cannot draw that kind of file; for checking an output before a run
std::string figureExtension(const std::string& path);

/// the unit of a field as CAT Vehicle users read it ("m/s" for /ego/vel:linear.x), or ""
std::string unitOf(const std::string& type, const std::string& topic, const std::string& field);

/// "topic:field" -> {topic, field}; throws catsim::Error naming the spec
std::pair<std::string, std::string> parseSpec(const std::string& spec);

}  // namespace catsim::plot
