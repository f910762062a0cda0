// Small text idioms every part of catsim shares, written once.
#pragma once

#include <catsim/error.hpp>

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

/// true when `s` is a decimal number as people write one: an optional sign, digits with
/// at most one point, an optional exponent ("1", "-2.5", ".5", "3e-2"); hex floats
/// ("0x1p-3"), "nan", "infinity", leading or trailing spaces and digit separators are not
inline bool isDecimalNumber(std::string_view s) {
  size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  size_t digits = 0;
  while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    size_t exp = 0;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++exp;
    if (exp == 0) return false;
  }
  return i == n;
}

/// the whole text as a double: a decimal number (isDecimalNumber), or YAML's ".inf" / "inf"
/// with an optional sign; nan, hex floats and values out of double's range are refused
inline std::optional<double> parseDouble(const std::string& s) {
  if (s.empty()) return std::nullopt;
  if (s == ".inf" || s == "inf" || s == "+.inf" || s == "+inf") return HUGE_VAL;
  if (s == "-.inf" || s == "-inf") return -HUGE_VAL;
  if (!isDecimalNumber(s)) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || std::isnan(v) || std::isinf(v)) return std::nullopt;
  return v;
}

/// the whole text as a 64-bit integer: decimal digits with an optional sign, nothing else
inline std::optional<int64_t> parseInt(const std::string& s) {
  size_t start = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (s.size() == start) return std::nullopt;
  for (size_t i = start; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return v;
}

/// `s` without the spaces, tabs and line ends around it
inline std::string trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string_view::npos ? std::string() : std::string(s.substr(b, e - b + 1));
}

/// `s` cut at `max` bytes (never inside a UTF-8 sequence), with "... (N bytes)" when cut: for
/// quoting user text in an error line that must stay short
inline std::string clip(std::string_view s, size_t max = 200) {
  if (s.size() <= max) return std::string(s);
  size_t n = max;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xc0) == 0x80) --n;
  return std::string(s.substr(0, n)) + "... (" + std::to_string(s.size()) + " bytes)";
}

/// one word for a POSIX shell, in single quotes (a quote inside becomes '\''), so that the
/// shell reads it back as exactly `s` whatever it holds ($, `, ;, newlines, quotes). Only for
/// the one script catsim writes for a scheduler (a Slurm job script); programs are started
/// from argv arrays, never through a shell. Throws catsim::Error for text with a NUL byte,
/// which no shell word can hold.
inline std::string shellQuote(std::string_view s) {
  if (s.find('\0') != std::string_view::npos)
    throw Error("a NUL byte cannot be passed to a shell (in '" + printable(clip(s, 60)) + "')");
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

}  // namespace catsim
