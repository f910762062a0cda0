// bagpy 0.5's CSV columns of any catsim message, driven by its TypeInfo alone.
//
// bagpy (`bagreader.message_by_topic`) reads a bag with rosbag and writes, for each message,
// the values genpy decoded, through Python's csv module:
//  - a message field is flattened with '.' (`pose.pose.position.x`), a time field into
//    `.secs` and `.nsecs`;
//  - a top-level numeric array (a Python tuple) is split into `name_0 ... name_N`;
//  - every other array stays one column holding its Python text: a nested numeric array as a
//    tuple (`pose.covariance` -> "(0.0, 0.0, ...)"), uint8[] as bytes ("b'\x01\x02'"), bool[]
//    and string[] as lists ("[True, False]", "['a', 'b']"), an array of messages as a list
//    of genpy's YAML-like text of each message ("[header: \n  seq: 0\n ...]");
//  - the column names come from a topic's first message; each row has its own values (a
//    later scan with more ranges has a longer row).
//
//   std::vector<std::string> names, cells;
//   catsim::msg::bagpyRow(info, msg, &names, cells);   // names only for the first message
//
// Floats are Python's repr (shortest round trip); strings are genpy's UTF-8 text, escaped as
// Python's repr and PyYAML's double-quoted style do (printable non-ASCII characters are
// taken as printable: Python's Unicode tables are not consulted).
#pragma once

#include <catsim/msg/core.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/walk.hpp>

#include <cctype>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace catsim::msg {

namespace bagpy {

/// the next code point of UTF-8 text at `i` (a byte that starts no valid sequence: itself)
inline uint32_t nextCodePoint(std::string_view s, size_t& i) {
  auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char c = b(i);
  size_t n = c >= 0xf0 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : 0;
  uint32_t cp = c & (0x3fu >> n);
  bool ok = n > 0 && i + n < s.size();
  for (size_t k = 1; ok && k <= n; ++k) {
    ok = (b(i + k) & 0xc0) == 0x80;
    cp = (cp << 6) | (b(i + k) & 0x3fu);
  }
  if (!ok) {
    ++i;
    return c;
  }
  i += n + 1;
  return cp;
}

inline void appendUtf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xc0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xe0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  } else {
    out += static_cast<char>(0xf0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  }
}

inline std::string hexEscape(const char* fmt, uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

/// Python's repr of a str: 'text', or "it's" when only single quotes are inside
inline std::string pyStrRepr(std::string_view s) {
  bool single = s.find('\'') != std::string_view::npos, dbl = s.find('"') != std::string_view::npos;
  char q = single && !dbl ? '"' : '\'';
  std::string out(1, q);
  for (size_t i = 0; i < s.size();) {
    uint32_t cp = nextCodePoint(s, i);
    if (cp == static_cast<uint32_t>(q) || cp == '\\') {
      out += '\\';
      out += static_cast<char>(cp);
    } else if (cp == '\t') {
      out += "\\t";
    } else if (cp == '\n') {
      out += "\\n";
    } else if (cp == '\r') {
      out += "\\r";
    } else if (cp < 0x20 || (cp >= 0x7f && cp <= 0xa0) || cp == 0xad) {
      out += hexEscape("\\x%02x", cp);
    } else if (cp == 0x2028 || cp == 0x2029 || (cp >= 0xd800 && cp <= 0xdfff)) {
      out += hexEscape("\\u%04x", cp);
    } else {
      appendUtf8(out, cp);
    }
  }
  return out + q;
}

/// Python's repr of bytes: b'...'
inline std::string pyBytesRepr(const unsigned char* p, size_t n) {
  bool single = false, dbl = false;
  for (size_t i = 0; i < n; ++i) single |= p[i] == '\'', dbl |= p[i] == '"';
  char q = single && !dbl ? '"' : '\'';
  std::string out = "b";
  out += q;
  for (size_t i = 0; i < n; ++i) {
    unsigned char c = p[i];
    if (c == static_cast<unsigned char>(q) || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c >= 0x7f) {
      static const char* kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + q;
}

/// yaml.dump(text, default_style='"') without its final line break (PyYAML's emitter: escapes,
/// and a line longer than 80 columns folded at a space: a backslash, a line break, two spaces)
inline std::string yamlDoubleQuoted(std::string_view s) {
  std::vector<uint32_t> text;
  for (size_t i = 0; i < s.size();) text.push_back(nextCodePoint(s, i));
  std::string out = "\"";
  size_t column = 1, start = 0, end = 0;
  auto escape = [](uint32_t ch) -> std::string {
    switch (ch) {
      case 0:
        return "\\0";
      case 0x07:
        return "\\a";
      case 0x08:
        return "\\b";
      case 0x09:
        return "\\t";
      case 0x0a:
        return "\\n";
      case 0x0b:
        return "\\v";
      case 0x0c:
        return "\\f";
      case 0x0d:
        return "\\r";
      case 0x1b:
        return "\\e";
      case '"':
        return "\\\"";
      case '\\':
        return "\\\\";
      case 0x85:
        return "\\N";
      case 0xa0:
        return "\\_";
      case 0x2028:
        return "\\L";
      case 0x2029:
        return "\\P";
      default:
        break;
    }
    if (ch <= 0xff) return hexEscape("\\x%02X", ch);
    if (ch <= 0xffff) return hexEscape("\\u%04X", ch);
    return hexEscape("\\U%08X", ch);
  };
  auto flush = [&](size_t a, size_t b) {
    for (size_t k = a; k < b; ++k) appendUtf8(out, text[k]);
    column += b - a;
  };
  const size_t n = text.size();
  while (end <= n) {
    bool has = end < n;
    uint32_t ch = has ? text[end] : 0;
    bool plain = has && ch != '"' && ch != '\\' && ch != 0x85 && ch != 0x2028 && ch != 0x2029 && ch != 0xfeff &&
                 ch >= 0x20 && ch <= 0x7e;
    if (!plain) {
      if (start < end) {
        flush(start, end);
        start = end;
      }
      if (has) {
        std::string e = escape(ch);
        out += e;
        column += e.size();
        start = end + 1;
      }
    }
    if (end > 0 && end + 1 < n && ((has && ch == ' ') || start >= end) && column + (end - start) > 80) {
      flush(start, end);
      out += '\\';
      if (start < end) start = end;
      out += "\n  ";  // write_indent: a line break, then the flow scalar's indent of 2
      column = 2;
      if (text[start] == ' ') {
        out += '\\';
        column += 1;
      }
    }
    ++end;
  }
  return out + "\"";
}

inline std::string pyNumber(const Field& f, const char* p) {
  return detail::scalarText(f, p, false);
}

/// Python's text of a sequence: `open`, each element's text joined by ", ", `close`
template <class Text>
std::string pySequence(const FieldElems& e, const char* open, const char* close, Text&& text) {
  std::string out = open;
  for (uint32_t i = 0; i < e.count; ++i) out += (i ? ", " : "") + text(e.at(i));
  return out + close;
}

inline int64_t nsOf(const Field& f, const char* p) {
  auto [s, ns] = detail::timeParts(f, p);
  return s * 1000000000LL + ns;
}

/// genpy's strify_message(value, indent) of one value of field `f` (its elements when `e.list`)
inline std::string strify(const FieldElems& e, const std::string& indent);

/// genpy's strify_message of a message (a struct element at `base`)
inline std::string strifyStruct(const TypeInfo& t, const char* base, const std::string& indent) {
  std::string vals;
  bool first = true;
  std::string ni = "  " + indent;
  forEachField(t, base, [&](const FieldElems& e) {
    if (!first) vals += '\n';
    first = false;
    vals += indent + e.field->name + ": " + strify(e, ni);
    return true;
  });
  return indent.empty() ? vals : "\n" + vals;
}

inline std::string strifyOne(const Field& f, const char* p, const std::string& indent) {
  switch (f.kind) {
    case Kind::kStruct:
      return strifyStruct(*f.nested(), p, indent);
    case Kind::kTime:
    case Kind::kDuration: {
      auto [s, ns] = detail::timeParts(f, p);
      char nsecs[24];
      std::snprintf(nsecs, sizeof nsecs, "%9lld", static_cast<long long>(ns));  // genpy's '%9d'
      return "\n" + indent + "secs: " + std::to_string(s) + "\n" + indent + "nsecs: " + nsecs;
    }
    case Kind::kString:
    case Kind::kVarString: {
      std::string v = detail::scalarText(f, p, false);
      return v.empty() ? "''" : yamlDoubleQuoted(v);
    }
    default:
      return pyNumber(f, p);
  }
}

/// PyYAML's block list of strings: each item plain when nothing in it needs quotes, else
/// single-quoted (the common cases of PyYAML's scalar analysis)
inline std::string yamlStringItem(std::string_view v) {
  bool plain = !v.empty();
  for (char c : v) plain &= (std::isalnum(static_cast<unsigned char>(c)) != 0) || c == '_' || c == '/' || c == '.';
  static const char* kSpecial[] = {"null", "Null", "NULL", "true", "True", "TRUE", "false", "False", "FALSE",
                                   "yes",  "Yes",  "YES",  "no",   "No",   "NO",   "on",    "On",    "ON",
                                   "off",  "Off",  "OFF",  "y",    "Y",    "n",    "N",     "~"};
  for (const char* k : kSpecial) plain &= v != k;
  if (plain && (std::isdigit(static_cast<unsigned char>(v[0])) != 0 || v[0] == '.')) plain = false;
  if (plain) return std::string(v);
  std::string q = "'";
  for (char c : v) {
    if (c == '\'') q += '\'';
    q += c;
  }
  return q + "'";
}

inline std::string strify(const FieldElems& e, const std::string& indent) {
  const Field& f = *e.field;
  if (!e.list) return strifyOne(f, e.data, indent);
  if (e.count == 0) return "[]";
  std::string out;
  if (f.kind == Kind::kString || f.kind == Kind::kVarString) {
    for (uint32_t i = 0; i < e.count; ++i)
      out += "\n" + indent + "- " + yamlStringItem(detail::scalarText(f, e.at(i), false));
    return out;
  }
  // str(list(val)): uint8[] too (genpy turns its bytes into a list of ints)
  if (f.kind != Kind::kStruct && f.kind != Kind::kTime && f.kind != Kind::kDuration)
    return pySequence(e, "[", "]", [&](const char* p) { return pyNumber(f, p); });
  for (uint32_t i = 0; i < e.count; ++i) out += "\n" + indent + "- " + strifyOne(f, e.at(i), indent + "  ");
  return out;
}

/// the Python text of an array value as genpy decodes it: a tuple of numbers, bytes for
/// uint8[], a list of bools, strings, times or messages
inline std::string pyArrayText(const FieldElems& e) {
  const Field& f = *e.field;
  auto number = [&](const char* p) { return pyNumber(f, p); };
  switch (f.kind) {
    case Kind::kUInt8:
      return pyBytesRepr(reinterpret_cast<const unsigned char*>(e.data), e.count);
    case Kind::kBool:
      return pySequence(e, "[", "]", number);
    case Kind::kString:
    case Kind::kVarString:
      return pySequence(e, "[", "]", [&](const char* p) { return pyStrRepr(detail::scalarText(f, p, false)); });
    case Kind::kTime:
    case Kind::kDuration:
      return pySequence(e, "[", "]", [&](const char* p) {
        return std::string(f.kind == Kind::kTime ? "genpy.Time[" : "genpy.Duration[") + std::to_string(nsOf(f, p)) +
               "]";
      });
    case Kind::kStruct:
      return pySequence(e, "[", "]", [&](const char* p) { return strifyStruct(*f.nested(), p, ""); });
    default:
      return pySequence(e, "(", e.count == 1 ? ",)" : ")", number);
  }
}

/// a top-level array that bagpy splits into name_0 ... name_N: genpy's tuples
inline bool splitsAtTop(const Field& f) {
  return f.kind != Kind::kUInt8 && f.kind != Kind::kBool && f.kind != Kind::kString && f.kind != Kind::kVarString &&
         f.kind != Kind::kTime && f.kind != Kind::kDuration && f.kind != Kind::kStruct;
}

inline void nested(const TypeInfo& t, const char* base, const std::string& prefix, std::vector<std::string>* names,
                   std::vector<std::string>& cells);

/// bagpy's slotvalues of one field under `prefix`: a message flattened with '.', a time as
/// .secs and .nsecs, an array as one column of its Python text, a value as itself
inline void slot(const FieldElems& e, const std::string& prefix, std::vector<std::string>* names,
                 std::vector<std::string>& cells) {
  const Field& f = *e.field;
  if (e.list) {
    if (names) names->push_back(prefix + f.name);
    cells.push_back(pyArrayText(e));
  } else if (f.kind == Kind::kStruct) {
    nested(*f.nested(), e.data, names ? prefix + f.name + "." : std::string(), names, cells);
  } else if (f.kind == Kind::kTime || f.kind == Kind::kDuration) {
    auto [s, ns] = detail::timeParts(f, e.data);
    if (names) {
      names->push_back(prefix + f.name + ".secs");
      names->push_back(prefix + f.name + ".nsecs");
    }
    cells.push_back(std::to_string(s));
    cells.push_back(std::to_string(ns));
  } else {
    if (names) names->push_back(prefix + f.name);
    cells.push_back(detail::scalarText(f, e.data, false));
  }
}

inline void nested(const TypeInfo& t, const char* base, const std::string& prefix, std::vector<std::string>* names,
                   std::vector<std::string>& cells) {
  forEachField(t, base, [&](const FieldElems& e) {
    slot(e, prefix, names, cells);
    return true;
  });
}

}  // namespace bagpy

/// bagpy 0.5's cells of one message, in its column order (`cells` is cleared first); with
/// `names`, also the column names (bagpy takes them from a topic's first message)
inline void bagpyRow(const TypeInfo& t, const void* msg, std::vector<std::string>* names,
                     std::vector<std::string>& cells) {
  cells.clear();
  if (names) names->clear();
  forEachField(t, static_cast<const char*>(msg), [&](const FieldElems& e) {
    const Field& f = *e.field;
    if (e.list && bagpy::splitsAtTop(f)) {
      for (uint32_t i = 0; i < e.count; ++i) {
        if (names) names->push_back(std::string(f.name) + "_" + std::to_string(i));
        cells.push_back(bagpy::pyNumber(f, e.at(i)));
      }
      return true;
    }
    bagpy::slot(e, std::string(), names, cells);
    return true;
  });
}

}  // namespace catsim::msg
