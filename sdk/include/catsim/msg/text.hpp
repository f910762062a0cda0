// Text views of any catsim message, driven by its TypeInfo alone:
// rostopic-echo YAML, flattened columns (every number its own, `ranges_0`, `pose.covariance_35`:
// the flat CSV style; bagpy's own layout is bagpyRow in catsim/msg/bagpy.hpp), and numbers for plots.
#pragma once

#include <catsim/msg/core.hpp>
#include <catsim/msg/walk.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace catsim::msg {

/// shortest text that reads back to the same double, Python-repr style ("1.0", "0.1", "inf")
inline std::string formatDouble(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Python's repr: the shortest digits that round-trip, in positional notation
  // for exponents -4..15 and scientific ("1e+16", "1.5e-05") outside
  char buf[64];
  if (v == 0) return std::signbit(v) ? "-0.0" : "0.0";
  // well inside the positional range (away from its ends, where rounding could move the
  // exponent): the shortest positional digits at once, ".0" after a whole number
  if (double a = std::abs(v); a >= 1.001e-4 && a < 9.99e15) {
    auto fixed = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    std::string out(buf, fixed.ptr);
    if (out.find('.') == std::string::npos) out += ".0";
    return out;
  }
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  std::string sci(buf, res.ptr);
  size_t e = sci.find('e');
  int exp = std::stoi(sci.substr(e + 1));
  if (exp < -4 || exp >= 16) return sci;
  std::string digits;
  bool neg = sci[0] == '-';
  for (size_t i = neg ? 1 : 0; i < e; ++i)
    if (sci[i] != '.') digits += sci[i];
  std::string out;
  if (exp < 0) {
    out = "0." + std::string(static_cast<size_t>(-exp - 1), '0') + digits;
  } else if (static_cast<size_t>(exp) + 1 >= digits.size()) {
    out = digits + std::string(static_cast<size_t>(exp) + 1 - digits.size(), '0') + ".0";
  } else {
    out = digits.substr(0, static_cast<size_t>(exp) + 1) + "." + digits.substr(static_cast<size_t>(exp) + 1);
  }
  return neg ? "-" + out : out;
}

/// a flattened value as a number: "True"/"False" (bools as the flattener writes them) are 1 and 0
inline double toNumber(std::string_view text) {
  if (text == "True") return 1;
  if (text == "False") return 0;
  return std::strtod(std::string(text).c_str(), nullptr);
}

namespace detail {
inline std::string scalarText(const Field& f, const char* p, bool quote_strings) {
  switch (f.kind) {
    case Kind::kBool:
      return *reinterpret_cast<const bool*>(p) ? "True" : "False";
    case Kind::kInt8:
      return std::to_string(*reinterpret_cast<const int8_t*>(p));
    case Kind::kUInt8:
      return std::to_string(*reinterpret_cast<const uint8_t*>(p));
    case Kind::kInt16:
      return std::to_string(*reinterpret_cast<const int16_t*>(p));
    case Kind::kUInt16:
      return std::to_string(*reinterpret_cast<const uint16_t*>(p));
    case Kind::kInt32:
      return std::to_string(*reinterpret_cast<const int32_t*>(p));
    case Kind::kUInt32:
      return std::to_string(*reinterpret_cast<const uint32_t*>(p));
    case Kind::kInt64:
      return std::to_string(*reinterpret_cast<const int64_t*>(p));
    case Kind::kUInt64:
      return std::to_string(*reinterpret_cast<const uint64_t*>(p));
    case Kind::kFloat32:
      return formatDouble(*reinterpret_cast<const float*>(p));
    case Kind::kFloat64:
      return formatDouble(*reinterpret_cast<const double*>(p));
    case Kind::kString:
    case Kind::kVarString: {
      std::string_view sv = f.kind == Kind::kString ? std::string_view(p, ::strnlen(p, f.string_capacity))
                                                    : reinterpret_cast<const VarString*>(p)->view();
      if (!quote_strings) return std::string(sv);
      std::string q = "\"";
      for (char c : sv) {
        if (c == '"' || c == '\\') q += '\\';
        if (c == '\n') {
          q += "\\n";
          continue;
        }
        q += c;
      }
      return q + "\"";
    }
    default:
      return "?";
  }
}

/// (secs, nsecs) of a time or duration field
inline std::pair<int64_t, int64_t> timeParts(const Field& f, const char* p) {
  if (f.kind == Kind::kDuration) {
    auto* d = reinterpret_cast<const Duration*>(p);
    return {d->sec, d->nsec};
  }
  auto* t = reinterpret_cast<const Time*>(p);
  return {t->sec, t->nsec};
}

inline void yamlStruct(const TypeInfo& t, const char* base, std::string& out, int indent);

inline void yamlElement(const Field& f, const char* p, std::string& out, int indent) {
  if (f.kind == Kind::kStruct) {
    yamlStruct(*f.nested(), p, out, indent + 2);
  } else if (f.kind == Kind::kTime || f.kind == Kind::kDuration) {
    std::string pad(indent + 2, ' ');
    auto [s, ns] = timeParts(f, p);
    out += "\n" + pad + "secs: " + std::to_string(s) + "\n" + pad + "nsecs: " + std::to_string(ns);
  } else {
    out += " " + scalarText(f, p, true);
  }
}

inline void yamlStruct(const TypeInfo& t, const char* base, std::string& out, int indent) {
  std::string pad(indent, ' ');
  forEachField(t, base, [&](const FieldElems& e) {
    const Field& f = *e.field;
    out += "\n" + pad + f.name + ":";
    if (!e.list) {
      yamlElement(f, e.data, out, indent);
    } else if (f.kind == Kind::kStruct || f.kind == Kind::kTime || f.kind == Kind::kDuration) {
      if (e.count == 0) out += " []";
      for (uint32_t i = 0; i < e.count; ++i) {
        out += "\n" + pad + "  -";
        std::string item;
        yamlElement(f, e.at(i), item, indent + 2);
        // the first line of a list item sits right after the dash
        if (!item.empty() && item[0] == '\n') item.erase(0, item.find_first_not_of(" \n"));
        out += " " + item;
      }
    } else {
      out += " [";
      for (uint32_t i = 0; i < e.count; ++i) {
        if (i) out += ", ";
        out += scalarText(f, e.at(i), true);
      }
      out += "]";
    }
    return true;
  });
}

inline void flattenStruct(const TypeInfo& t, const char* base, const std::string& prefix,
                          std::vector<std::pair<std::string, std::string>>& out);

inline void flattenValue(const Field& f, const char* p, const std::string& name,
                         std::vector<std::pair<std::string, std::string>>& out) {
  if (f.kind == Kind::kStruct) {
    flattenStruct(*f.nested(), p, name + ".", out);
  } else if (f.kind == Kind::kTime || f.kind == Kind::kDuration) {
    auto [s, ns] = timeParts(f, p);
    out.emplace_back(name + ".secs", std::to_string(s));
    out.emplace_back(name + ".nsecs", std::to_string(ns));
  } else {
    out.emplace_back(name, scalarText(f, p, false));
  }
}

inline void flattenStruct(const TypeInfo& t, const char* base, const std::string& prefix,
                          std::vector<std::pair<std::string, std::string>>& out) {
  forEachField(t, base, [&](const FieldElems& e) {
    std::string name = prefix + e.field->name;
    if (!e.list)
      flattenValue(*e.field, e.data, name, out);
    else
      for (uint32_t i = 0; i < e.count; ++i) flattenValue(*e.field, e.at(i), name + "_" + std::to_string(i), out);
    return true;
  });
}
// the values flattenStruct gives, without their column names (for a type whose layout is
// the same in every message, whose names are known once)
inline void flattenValuesOf(const TypeInfo& t, const char* base, std::vector<std::string>& out);

inline void flattenOneValue(const Field& f, const char* p, std::vector<std::string>& out) {
  if (f.kind == Kind::kStruct) {
    flattenValuesOf(*f.nested(), p, out);
  } else if (f.kind == Kind::kTime || f.kind == Kind::kDuration) {
    auto [s, ns] = timeParts(f, p);
    out.push_back(std::to_string(s));
    out.push_back(std::to_string(ns));
  } else {
    out.push_back(scalarText(f, p, false));
  }
}

inline void flattenValuesOf(const TypeInfo& t, const char* base, std::vector<std::string>& out) {
  forEachField(t, base, [&](const FieldElems& e) {
    if (!e.list)
      flattenOneValue(*e.field, e.data, out);
    else
      for (uint32_t i = 0; i < e.count; ++i) flattenOneValue(*e.field, e.at(i), out);
    return true;
  });
}
}  // namespace detail

/// the values of flatten(t, msg), in its order, without the names (`out` is cleared first)
inline void flattenValues(const TypeInfo& t, const void* msg, std::vector<std::string>& out) {
  out.clear();
  detail::flattenValuesOf(t, static_cast<const char*>(msg), out);
}

/// rostopic-echo style text of a message (no trailing newline, no "---")
inline std::string toYaml(const TypeInfo& t, const void* msg) {
  std::string out;
  detail::yamlStruct(t, static_cast<const char*>(msg), out, 0);
  if (!out.empty() && out[0] == '\n') out.erase(0, 1);
  return out;
}

/// flattened (column, value) pairs, every number its own: `linear.x`, `ranges_0`, `header.stamp.secs`
inline std::vector<std::pair<std::string, std::string>> flatten(const TypeInfo& t, const void* msg) {
  std::vector<std::pair<std::string, std::string>> out;
  detail::flattenStruct(t, static_cast<const char*>(msg), "", out);
  return out;
}

/// the flattened column `field` of a message as a number (bools as 1 and 0); nullopt
/// when the message has no such column
inline std::optional<double> numericField(const TypeInfo& t, const void* msg, std::string_view field) {
  for (auto& [name, v] : flatten(t, msg))
    if (name == field) return toNumber(v);
  return std::nullopt;
}

}  // namespace catsim::msg
