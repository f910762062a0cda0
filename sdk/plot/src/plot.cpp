#include <catsim/plot/plot.hpp>

#include <catsim/error.hpp>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace catsim::plot {

namespace {

/// "nice" tick spacing for a span (1, 2, 5 x 10^k)
double tickStep(double span, int target) {
  double raw = span / std::max(1, target);
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

std::string label(double v, double step) {
  char b[32];
  int digits = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(b, sizeof b, "%.*f", std::min(digits, 6), std::abs(v) < step * 1e-6 ? 0.0 : v);
  return b;
}

const double kColors[][3] = {{0.12, 0.47, 0.71}, {1.0, 0.50, 0.05},  {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                             {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}};

void render(cairo_t* cr, const std::vector<Series>& series, const Options& o) {
  const double W = o.width, H = o.height;
  const double left = 80, right = 20, top = o.title.empty() ? 20 : 45,
               bottom = 60 + 18.0 * static_cast<double>(series.size());
  const double pw = W - left - right, ph = H - top - bottom;
  if (pw < 50 || ph < 50) throw Error("the figure is too small for its legend");
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0, y0 = t0, y1 = -t0;
  for (auto& s : series)
    for (size_t i = 0; i < s.t.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      t0 = std::min(t0, s.t[i]), t1 = std::max(t1, s.t[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (!std::isfinite(t0)) throw Error("no data to plot");
  if (t1 - t0 < 1e-9) t1 = t0 + 1;
  if (y1 - y0 < 1e-9) y0 -= 0.5, y1 += 0.5;
  double pad = (y1 - y0) * 0.05;
  y0 -= pad, y1 += pad;
  auto X = [&](double t) { return left + (t - t0) / (t1 - t0) * pw; };
  auto Y = [&](double y) { return top + (1 - (y - y0) / (y1 - y0)) * ph; };

  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 12);
  // grid and ticks
  cairo_set_line_width(cr, 1);
  double xs = tickStep(t1 - t0, 8), ys = tickStep(y1 - y0, 6);
  for (double t = std::ceil(t0 / xs) * xs; t <= t1 + 1e-9; t += xs) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, X(t), top);
    cairo_line_to(cr, X(t), top + ph);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    std::string s = label(t, xs);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, X(t) - e.width / 2, top + ph + 16);
    cairo_show_text(cr, s.c_str());
  }
  for (double y = std::ceil(y0 / ys) * ys; y <= y1 + 1e-9; y += ys) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, left, Y(y));
    cairo_line_to(cr, left + pw, Y(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    std::string s = label(y, ys);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, left - 8 - e.width, Y(y) + 4);
    cairo_show_text(cr, s.c_str());
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  // the series, clipped to the plot area
  cairo_save(cr);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_clip(cr);
  cairo_set_line_width(cr, 1.8);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (size_t k = 0; k < series.size(); ++k) {
    const auto& c = kColors[k % 8];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    bool pen = false;
    for (size_t i = 0; i < series[k].t.size(); ++i) {
      if (!std::isfinite(series[k].y[i])) {
        pen = false;
        continue;
      }
      if (pen)
        cairo_line_to(cr, X(series[k].t[i]), Y(series[k].y[i]));
      else
        cairo_move_to(cr, X(series[k].t[i]), Y(series[k].y[i]));
      pen = true;
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  // labels, title, legend
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 13);
  cairo_text_extents_t e;
  cairo_text_extents(cr, o.xlabel.c_str(), &e);
  cairo_move_to(cr, left + pw / 2 - e.width / 2, top + ph + 36);
  cairo_show_text(cr, o.xlabel.c_str());
  // the y axis: the one series' label, or the unit the series share
  std::string ylabel = o.ylabel;
  if (ylabel.empty()) {
    auto unit = [](const std::string& l) {
      auto a = l.rfind(" [");
      return a == std::string::npos ? std::string() : l.substr(a + 1);
    };
    if (series.size() == 1) {
      ylabel = series[0].label;
    } else {
      std::string u = unit(series[0].label);
      for (auto& sr : series)
        if (unit(sr.label) != u) u.clear();
      ylabel = u;
    }
  }
  if (!ylabel.empty()) {
    cairo_save(cr);
    cairo_text_extents(cr, ylabel.c_str(), &e);
    cairo_move_to(cr, 18, top + ph / 2 + e.width / 2);
    cairo_rotate(cr, -M_PI / 2);
    cairo_show_text(cr, ylabel.c_str());
    cairo_restore(cr);
  }
  if (!o.title.empty()) {
    cairo_set_font_size(cr, 16);
    cairo_text_extents(cr, o.title.c_str(), &e);
    cairo_move_to(cr, W / 2 - e.width / 2, 28);
    cairo_show_text(cr, o.title.c_str());
  }
  cairo_set_font_size(cr, 12);
  for (size_t k = 0; k < series.size(); ++k) {
    double y = top + ph + 54 + 18.0 * static_cast<double>(k);
    const auto& c = kColors[k % 8];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, left, y - 4);
    cairo_line_to(cr, left + 24, y - 4);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, left + 32, y);
    cairo_show_text(cr, series[k].label.c_str());
  }
}

}  // namespace

void draw(const std::vector<Series>& series, const Options& o, const std::string& path) {
  if (series.empty()) throw Error("nothing to plot");
  if (o.width < 200 || o.height < 150 || o.width > 10000 || o.height > 10000)
    throw Error("figure size must be between 200x150 and 10000x10000 pixels");
  std::string ext = path.size() > 4 ? path.substr(path.size() - 4) : "";
  std::string tmp = path + ".part";  // renamed when complete
  cairo_surface_t* surf = nullptr;
  if (ext == ".png")
    surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, o.width, o.height);
  else if (ext == ".svg")
    surf = cairo_svg_surface_create(tmp.c_str(), o.width, o.height);
  else if (ext == ".pdf")
    surf = cairo_pdf_surface_create(tmp.c_str(), o.width, o.height);
  else
    throw Error(path + ": give a .png, .svg or .pdf file");
  if (cairo_surface_status(surf) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surf);
    throw Error(path + ": cannot create the figure");
  }
  cairo_t* cr = cairo_create(surf);
  try {
    render(cr, series, o);
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surf);
    std::remove(tmp.c_str());
    throw;
  }
  cairo_destroy(cr);
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (ext == ".png") st = cairo_surface_write_to_png(surf, tmp.c_str());
  cairo_surface_finish(surf);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surf);
  cairo_surface_destroy(surf);
  // no cairo object is alive now: give back the font caches cairo and fontconfig keep
  // for the process's life (they reload on the next figure)
  cairo_debug_reset_static_data();
  FcFini();
  if (st != CAIRO_STATUS_SUCCESS || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot write the figure (" + cairo_status_to_string(st) + ")");
  }
}

std::string unitOf(const std::string& type, const std::string& topic, const std::string& field) {
  auto has = [&](const char* s) { return field.find(s) != std::string::npos; };
  if (type == "geometry_msgs/Twist" || has("twist.")) {
    if (has("linear")) return "m/s";
    if (has("angular")) return topic.ends_with("cmd_vel") ? "rad" : "rad/s";  // cmd_vel's angular.z is a steering angle
  }
  if (has("position")) return "m";
  if (type == "geometry_msgs/Wrench" && has("torque.z")) return "rad";  // the steering angle
  if (type == "std_msgs/Float64") {
    if (topic.find("dist") != std::string::npos) return "m";
    if (topic.find("angle") != std::string::npos) return "rad";
    if (topic.find("vel") != std::string::npos) return "m/s";
  }
  if (type == "sensor_msgs/LaserScan" && has("ranges")) return "m";
  return "";
}

std::pair<std::string, std::string> parseSpec(const std::string& spec) {
  auto c = spec.rfind(':');
  if (c == std::string::npos || c == 0 || c + 1 == spec.size() || spec[0] != '/')
    throw Error("'" + spec + "': a series is /topic:field, e.g. /ego/vel:linear.x");
  return {spec.substr(0, c), spec.substr(c + 1)};
}

}  // namespace catsim::plot
