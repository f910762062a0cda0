// Small text idioms every part of catsim shares, written once.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace catsim {

/// "a, b, c" from any range of strings (or `empty` when there is nothing to join)
template <class Range>
std::string join(const Range& items, std::string_view sep = ", ", std::string_view empty = "") {
  std::string s;
  bool first = true;
  for (const auto& item : items) {
    if (!first) s += sep;
    s += std::string_view(item);
    first = false;
  }
  return first ? std::string(empty) : s;
}

/// "a, b, c" from the keys of a map
template <class Map>
std::string joinKeys(const Map& m, std::string_view sep = ", ", std::string_view empty = "") {
  std::vector<std::string_view> keys;
  for (const auto& kv : m) keys.push_back(kv.first);
  return join(keys, sep, empty);
}

/// one CSV cell (RFC 4180): quoted when it holds a comma, a quote or a line break; quotes doubled
inline std::string csvCell(std::string_view v) {
  if (v.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(v);
  std::string q = "\"";
  for (char c : v) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

/// text with every byte that is not printable ASCII or valid UTF-8 escaped as \xNN (and
/// control characters too), so an error line stays one valid UTF-8 line whatever it quotes
inline std::string printable(std::string_view s) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < s.size();) {
    auto c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool ok = n > 0 && i + n <= s.size();
    for (size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xc0) == 0x80;
    if (ok && n == 1 && (c < 0x20 || c == 0x7f)) ok = false;
    if (ok && n == 2 && c < 0xc2) ok = false;  // overlong
    if (!ok) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
      ++i;
      continue;
    }
    out.append(s.substr(i, n));
    i += n;
  }
  return out;
}

/// text as a bool the way YAML 1.1 users expect (true/false/yes/no/on/off/1/0)
inline std::optional<bool> parseBool(const std::string& s) {
  if (s == "true" || s == "True" || s == "TRUE" || s == "yes" || s == "on" || s == "1") return true;
  if (s == "false" || s == "False" || s == "FALSE" || s == "no" || s == "off" || s == "0") return false;
  return std::nullopt;
}

/// the whole text as a double ("inf", ".inf" allowed; nan and out-of-range refused)
inline std::optional<double> parseDouble(const std::string& s) {
  if (s.empty()) return std::nullopt;
  if (s == ".inf" || s == "inf" || s == "+.inf" || s == "+inf") return HUGE_VAL;
  if (s == "-.inf" || s == "-inf") return -HUGE_VAL;
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || std::isnan(v) || std::isinf(v)) return std::nullopt;
  return v;
}

/// the whole text as a 64-bit integer (decimal)
inline std::optional<int64_t> parseInt(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return v;
}

}  // namespace catsim
