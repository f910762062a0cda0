#include <catsim/plot/plot.hpp>

#include <catsim/error.hpp>
#include <catsim/files.hpp>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <vector>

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

void text(cairo_t* cr, double x, double y, const std::string& s, double align = 0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.width, y);
  cairo_show_text(cr, s.c_str());
}

void verticalText(cairo_t* cr, double x, double ycentre, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_move_to(cr, x, ycentre + e.width / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

/// a plot area: its place on the page and the data range it shows
struct Frame {
  double left, top, w, h, x0, x1, y0, y1;
  [[nodiscard]] double X(double x) const { return left + (x - x0) / (x1 - x0) * w; }
  [[nodiscard]] double Y(double y) const { return top + (1 - (y - y0) / (y1 - y0)) * h; }
};

/// grid, tick labels (x ones only when `xlabels`) and the frame's border
void axes(cairo_t* cr, const Frame& f, bool xlabels) {
  cairo_set_font_size(cr, 12);
  cairo_set_line_width(cr, 1);
  double xs = tickStep(f.x1 - f.x0, 8), ys = tickStep(f.y1 - f.y0, std::max(2, static_cast<int>(f.h / 70)));
  for (double t = std::ceil(f.x0 / xs) * xs; t <= f.x1 + 1e-9; t += xs) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, f.X(t), f.top);
    cairo_line_to(cr, f.X(t), f.top + f.h);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    if (xlabels) text(cr, f.X(t), f.top + f.h + 16, label(t, xs), 0.5);
  }
  for (double y = std::ceil(f.y0 / ys) * ys; y <= f.y1 + 1e-9; y += ys) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, f.left, f.Y(y));
    cairo_line_to(cr, f.left + f.w, f.Y(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, f.left - 8, f.Y(y) + 4, label(y, ys), 1);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, f.left, f.top, f.w, f.h);
  cairo_stroke(cr);
}

std::string unitOfLabel(const std::string& l) {
  auto a = l.rfind(" [");
  return a == std::string::npos ? std::string() : l.substr(a + 1);
}

/// a series as a path, pen up across non-finite values. A pixel column of many points (a
/// 300 s run at 100 Hz on 1000 pixels has 30 a column) of a PNG is drawn through its first,
/// lowest, highest and last point, in time order: the same ink for a tenth of the points
void polyline(cairo_t* cr, const Frame& f, const Series& s) {
  const size_t n = std::min(s.t.size(), s.y.size());
  // a vector figure (SVG, PDF) keeps every point: it may be zoomed
  const bool raster = cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_IMAGE;
  bool pen = false;
  size_t first = 0, lo = 0, hi = 0, last = 0;
  bool open = false;
  double column = 0;
  auto put = [&](size_t i) {
    if (pen)
      cairo_line_to(cr, f.X(s.t[i]), f.Y(s.y[i]));
    else
      cairo_move_to(cr, f.X(s.t[i]), f.Y(s.y[i]));
    pen = true;
  };
  auto flush = [&] {
    if (!open) return;
    size_t idx[4] = {first, lo, hi, last};
    std::sort(idx, idx + 4);
    for (int j = 0; j < 4; ++j)
      if (j == 0 || idx[j] != idx[j - 1]) put(idx[j]);
    open = false;
  };
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.y[i])) {
      flush();
      pen = false;
      continue;
    }
    double c = raster ? std::floor(f.X(s.t[i])) : static_cast<double>(i);
    if (open && c == column) {
      if (s.y[i] < s.y[lo]) lo = i;
      if (s.y[i] > s.y[hi]) hi = i;
      last = i;
      continue;
    }
    flush();
    column = c;
    first = lo = hi = last = i;
    open = true;
  }
  flush();
}

void render(cairo_t* cr, const std::vector<Series>& series, const Options& o) {
  const double W = o.width, H = o.height;
  int panels = 1;
  for (auto& s : series) {
    if (s.panel < 0 || s.panel > 15) throw Error("a figure has panels 0 to 15");
    panels = std::max(panels, s.panel + 1);
  }
  const double left = 80, right = 20, top = o.title.empty() ? 20 : 45, gap = 14,
               bottom = 60 + 18.0 * static_cast<double>(series.size());
  const double pw = W - left - right, total = H - top - bottom;
  const double ph = (total - gap * (panels - 1)) / panels;
  if (pw < 50 || ph < 40) throw Error("the figure is too small for its panels and legend");
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (auto& s : series)
    for (size_t i = 0; i < s.t.size(); ++i)
      if (std::isfinite(s.y[i])) t0 = std::min(t0, s.t[i]), t1 = std::max(t1, s.t[i]);
  if (!std::isfinite(t0)) throw Error("no data to plot");
  if (t1 - t0 < 1e-9) t1 = t0 + 1;
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  for (int p = 0; p < panels; ++p) {
    double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
    std::vector<size_t> mine;
    for (size_t k = 0; k < series.size(); ++k) {
      if (series[k].panel != p) continue;
      mine.push_back(k);
      for (size_t i = 0; i < series[k].t.size(); ++i)
        if (std::isfinite(series[k].y[i])) y0 = std::min(y0, series[k].y[i]), y1 = std::max(y1, series[k].y[i]);
    }
    if (!std::isfinite(y0)) y0 = 0, y1 = 1;
    if (y1 - y0 < 1e-9) y0 -= 0.5, y1 += 0.5;
    double pad = (y1 - y0) * 0.05;
    Frame f{left, top + p * (ph + gap), pw, ph, t0, t1, y0 - pad, y1 + pad};
    axes(cr, f, p == panels - 1);
    // the series, clipped to the panel
    cairo_save(cr);
    cairo_rectangle(cr, f.left, f.top, f.w, f.h);
    cairo_clip(cr);
    cairo_set_line_width(cr, 1.8);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (size_t k : mine) {
      const auto& c = kColors[k % 8];
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      polyline(cr, f, series[k]);
      cairo_stroke(cr);
    }
    cairo_restore(cr);
    // the panel's y axis: its one series' label, or the unit its series share
    std::string ylabel = panels == 1 ? o.ylabel : "";
    if (ylabel.empty() && !mine.empty()) {
      if (mine.size() == 1) {
        ylabel = panels == 1 ? series[mine[0]].label : unitOfLabel(series[mine[0]].label);
        if (ylabel.empty()) ylabel = series[mine[0]].label;
      } else {
        std::string u = unitOfLabel(series[mine[0]].label);
        for (size_t k : mine)
          if (unitOfLabel(series[k].label) != u) u.clear();
        ylabel = u;
      }
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 13);
    if (!ylabel.empty()) verticalText(cr, 18, f.top + f.h / 2, ylabel);
  }
  // x label, title, legend
  const double bottom_edge = top + total;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 13);
  text(cr, left + pw / 2, bottom_edge + 36, o.xlabel, 0.5);
  if (!o.title.empty()) {
    cairo_set_font_size(cr, 16);
    text(cr, W / 2, 28, o.title, 0.5);
  }
  cairo_set_font_size(cr, 12);
  for (size_t k = 0; k < series.size(); ++k) {
    double y = bottom_edge + 54 + 18.0 * static_cast<double>(k);
    const auto& c = kColors[k % 8];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, left, y - 4);
    cairo_line_to(cr, left + 24, y - 4);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, left + 32, y, series[k].label);
  }
}

/// speed to colour: red (slow) through yellow to green (fast), as traffic maps colour speed
void speedColour(double f, double& r, double& g, double& b) {
  f = std::clamp(f, 0.0, 1.0);
  if (f < 0.5)
    r = 0.85, g = 0.15 + 1.4 * f, b = 0.10;
  else
    r = 0.85 - 1.5 * (f - 0.5), g = 0.85 - 0.2 * (f - 0.5), b = 0.10 + 0.2 * (f - 0.5);
}

void renderSpaceTime(cairo_t* cr, const SpaceTime& st, const Options& o) {
  const double W = o.width, H = o.height;
  const double left = 80, right = 100, top = o.title.empty() ? 20 : 45, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  if (pw < 50 || ph < 50) throw Error("the figure is too small");
  if (st.t.empty()) throw Error("no data to plot");
  if (st.t.size() != st.s.size() || st.t.size() != st.v.size()) throw Error("space-time: t, s and v differ in length");
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  double t0 = *std::min_element(st.t.begin(), st.t.end()), t1 = *std::max_element(st.t.begin(), st.t.end());
  if (t1 - t0 < 1e-9) t1 = t0 + 1;
  double vmax = st.v_max > 0 ? st.v_max : std::max(1e-3, *std::max_element(st.v.begin(), st.v.end()));
  Frame f{left, top, pw, ph, t0, t1, 0, st.length};
  // one dot per sample, its size about one sample's share of the area
  double dot = std::max(1.5, std::min(4.0, pw / std::max(1.0, (t1 - t0) / std::max(st.dt, 1e-3))));
  for (size_t i = 0; i < st.t.size(); ++i) {
    double r, g, b;
    speedColour(st.v[i] / vmax, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_rectangle(cr, f.X(st.t[i]) - dot / 2,
                    f.Y(std::fmod(std::fmod(st.s[i], st.length) + st.length, st.length)) - 1.5, dot, 3);
    cairo_fill(cr);
  }
  axes(cr, f, true);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 1.5);
  const double dash[] = {6, 4};
  cairo_set_dash(cr, dash, 2, 0);
  for (double m : st.marks) {
    if (m < t0 || m > t1) continue;
    cairo_move_to(cr, f.X(m), top);
    cairo_line_to(cr, f.X(m), top + ph);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 13);
  text(cr, left + pw / 2, top + ph + 36, o.xlabel, 0.5);
  verticalText(cr, 18, top + ph / 2, o.ylabel.empty() ? "position on the ring [m]" : o.ylabel);
  if (!o.title.empty()) {
    cairo_set_font_size(cr, 16);
    text(cr, W / 2, 28, o.title, 0.5);
  }
  // the colour bar
  double bx = left + pw + 30, bw = 16;
  for (int i = 0; i < 100; ++i) {
    double r, g, b;
    speedColour(i / 99.0, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_rectangle(cr, bx, top + ph * (1 - (i + 1) / 100.0), bw, ph / 100.0 + 0.5);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, bx, top, bw, ph);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 12);
  double vs = tickStep(vmax, 5);
  for (double v = 0; v <= vmax + 1e-9; v += vs) text(cr, bx + bw + 4, top + ph * (1 - v / vmax) + 4, label(v, vs));
  verticalText(cr, bx + bw + 44, top + ph / 2, "speed [m/s]");
}

/// an RGB24 image surface as a PNG through libpng at zlib level 3 with the Sub filter: a figure
/// of flat colours and lines compresses about as well as cairo's default (level 6, every filter
/// tried per row), in a fraction of the time. False when libpng or the sink fails
bool writePng(cairo_surface_t* surf, AtomicFile& out) {
  cairo_surface_flush(surf);
  const int w = cairo_image_surface_get_width(surf), h = cairo_image_surface_get_height(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  const unsigned char* data = cairo_image_surface_get_data(surf);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  std::vector<unsigned char> row(static_cast<size_t>(w) * 3);
  struct Sink {
    AtomicFile* out;
    bool ok{true};
  } sink{&out};
  if (setjmp(png_jmpbuf(png))) {  // libpng's errors come back here
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(
      png, &sink,
      [](png_structp p, png_bytep bytes, png_size_t n) {
        auto* k = static_cast<Sink*>(png_get_io_ptr(p));
        try {
          k->out->write(bytes, n);
        } catch (const Error&) {
          k->ok = false;
        }
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  for (int y = 0; y < h; ++y) {
    // RGB24: one native-endian 32-bit word a pixel, 0x00RRGGBB
    const auto* px = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * static_cast<size_t>(stride));
    for (int x = 0; x < w; ++x) {
      uint32_t v = px[x];
      row[static_cast<size_t>(x) * 3] = static_cast<unsigned char>(v >> 16);
      row[static_cast<size_t>(x) * 3 + 1] = static_cast<unsigned char>(v >> 8);
      row[static_cast<size_t>(x) * 3 + 2] = static_cast<unsigned char>(v);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return sink.ok;
}

cairo_status_t toFile(void* closure, const unsigned char* data, unsigned int length) {
  try {
    static_cast<AtomicFile*>(closure)->write(data, length);
    return CAIRO_STATUS_SUCCESS;
  } catch (const Error&) {
    return CAIRO_STATUS_WRITE_ERROR;
  }
}

void write(const Options& o, const std::string& path, const std::function<void(cairo_t*)>& paint) {
  if (o.width < 200 || o.height < 150 || o.width > 10000 || o.height > 10000)
    throw Error("figure size must be between 200x150 and 10000x10000 pixels");
  std::string ext = figureExtension(path);
  if (ext.empty()) throw Error(path + ": give a .png, .svg or .pdf file");
  // a folder that does not exist yet is made (runs/paper/figure.png)
  std::error_code ec;
  auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::exists(dir, ec)) std::filesystem::create_directories(dir, ec);
  AtomicFile out(path);  // PATH.part, renamed when complete; mode 0644 at most
  // one figure at a time in a process: cairo's toy text (its font caches) is not safe for two
  // threads at once, and several hosts of one process may end together (catsim.Host, a VectorEnv)
  static std::mutex one_at_a_time;
  std::lock_guard<std::mutex> lock(one_at_a_time);
  cairo_surface_t* surf = nullptr;
  if (ext == ".png")
    surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, o.width, o.height);
  else if (ext == ".svg")
    surf = cairo_svg_surface_create_for_stream(toFile, &out, o.width, o.height);
  else
    surf = cairo_pdf_surface_create_for_stream(toFile, &out, o.width, o.height);
  if (cairo_surface_status(surf) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surf);
    throw Error(path + ": cannot create the figure");
  }
  cairo_t* cr = cairo_create(surf);
  try {
    paint(cr);

  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surf);
    throw;
  }
  cairo_destroy(cr);
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (ext == ".png" && !writePng(surf, out)) st = CAIRO_STATUS_WRITE_ERROR;
  cairo_surface_finish(surf);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surf);
  cairo_surface_destroy(surf);
  // no cairo object is alive now: give back the font caches cairo and fontconfig keep
  // for the process's life (they reload on the next figure)
  cairo_debug_reset_static_data();
  FcFini();
  if (st != CAIRO_STATUS_SUCCESS) throw Error(path + ": cannot write the figure (" + cairo_status_to_string(st) + ")");
  out.commit();
}

}  // namespace

std::string figureExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" || ext == ".svg" || ext == ".pdf" ? ext : "";
}

void draw(const std::vector<Series>& series, const Options& o, const std::string& path) {
  if (series.empty()) throw Error("nothing to plot");
  write(o, path, [&](cairo_t* cr) { render(cr, series, o); });
}

void drawSpaceTime(const SpaceTime& st, const Options& o, const std::string& path) {
  if (!(st.length > 0)) throw Error("space-time: the road's length must be positive");
  write(o, path, [&](cairo_t* cr) { renderSpaceTime(cr, st, o); });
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
