// Strict CSV (RFC 4180) for the tables a user gives catsim: speed profiles, sweep tables.
// Every refusal is one line naming file:line:column of the first byte at fault (an
// unterminated quote at the quote), which no CSV library on Debian reports; the text must be
// UTF-8 (a UTF-16 file is named as such), cells are separated by commas, a cell that holds a
// comma, quote or line break is quoted ("a ""b"""), the first row names the columns (each
// once, no spaces around a name), and every row has as many cells as the header.
//
//   auto t = catsim::csv::read(catsim::readTextFile(file, "speed profile"), file);
//   size_t col = t.column("Time");                 // throws at the header's line if absent
//   for (auto& row : t.rows) use(row[col].text, row[col].line, row[col].column);
#pragma once

#include <catsim/error.hpp>
#include <catsim/strings.hpp>

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace catsim::csv {

/// one cell: its text (quotes taken off) and where its first byte is (1-based)
struct Cell {
  std::string text;
  int line{0}, column{0};
};

struct Table {
  std::string file;
  std::vector<Cell> header;
  std::vector<std::vector<Cell>> rows;

  /// "file:line:col: " of a cell
  [[nodiscard]] std::string at(const Cell& c) const {
    return file + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
  }
  /// the index of the column named `name`; throws catsim::Error naming the header's line and
  /// what it has (`param`: which setting asked for it, "time_col")
  [[nodiscard]] size_t column(const std::string& name, const std::string& param) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i].text == name) return i;
    std::vector<std::string> names;
    for (auto& h : header) names.push_back(h.text);
    throw Error(file + ":1:1: no column '" + printable(name) + "' (" + param +
                "); the header has: " + printable(clip(join(names), 300)));
  }
};

namespace detail {

[[noreturn]] inline void fail(const std::string& file, int line, int col, const std::string& msg) {
  throw Error(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + msg, Location{file, line, col});
}

/// refuses text that is not UTF-8, naming UTF-16 and UTF-32 when they show
inline void checkEncoding(std::string_view s, const std::string& file) {
  auto u = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
  if (s.size() >= 2 && ((u(0) == 0xff && u(1) == 0xfe) || (u(0) == 0xfe && u(1) == 0xff)))
    fail(file, 1, 1, "the file is UTF-16 text (it starts with a UTF-16 byte-order mark); save it as UTF-8");
  if (s.size() >= 2 && (s[0] == '\0' || s[1] == '\0'))
    fail(file, 1, 1, "the file is UTF-16 or UTF-32 text (NUL bytes between its characters); save it as UTF-8");
  int line = 1, col = 1;
  for (size_t i = 0; i < s.size();) {
    unsigned char c = u(i);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool ok = n > 0 && i + n <= s.size() && !(n == 2 && c < 0xc2);
    for (size_t k = 1; ok && k < n; ++k) ok = (u(i + k) & 0xc0) == 0x80;
    if (c == 0) fail(file, line, col, "a NUL byte: not text");
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      fail(file, line, col,
           std::string("byte ") + hex +
               " is not UTF-8 (a file in another encoding, such as Latin-1?); save it as UTF-8");
    }
    if (c == '\n')
      ++line, col = 1;
    else
      ++col;
    i += n;
  }
}

}  // namespace detail

/// the table in `text` (the contents of `file`, named in every error)
inline Table read(std::string_view text, const std::string& file) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a spreadsheet's byte-order mark
  detail::checkEncoding(text, file);
  Table t;
  t.file = file;
  if (text.empty()) detail::fail(file, 1, 1, "the file is empty (expected a header row naming the columns)");
  std::vector<std::vector<Cell>> rows;
  std::vector<Cell> row;
  size_t i = 0;
  int line = 1, col = 1;
  auto next = [&] {
    if (text[i] == '\n')
      ++line, col = 1;
    else
      ++col;
    ++i;
  };
  while (i < text.size()) {
    // at the start of a cell
    Cell c;
    c.line = line, c.column = col;
    if (row.empty() && (text[i] == '\n' || text.substr(i, 2) == "\r\n")) {
      // an empty line: allowed only as the file's very end (its last line break came before)
      detail::fail(file, line, col, "an empty line (remove it: every line is a row)");
    }
    if (text[i] == '"') {
      next();
      for (;;) {
        if (i >= text.size())
          detail::fail(file, c.line, c.column, "this quote is never closed (a cell that starts with \" ends with \")");
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            c.text += '"';
            next(), next();
            continue;
          }
          next();
          break;
        }
        c.text += text[i];
        next();
      }
      if (i < text.size() && text[i] != ',' && text[i] != '\n' && text.substr(i, 2) != "\r\n")
        detail::fail(file, line, col, "text after a quoted cell's closing quote (quote the whole cell)");
    } else {
      while (i < text.size() && text[i] != ',' && text[i] != '\n' && text.substr(i, 2) != "\r\n") {
        if (text[i] == '"')
          detail::fail(file, line, col, "a quote inside a cell that is not quoted (write it as \"\" in a quoted cell)");
        if (text[i] == '\r') detail::fail(file, line, col, "a carriage return inside a cell");
        c.text += text[i];
        next();
      }
    }
    row.push_back(std::move(c));
    if (i >= text.size()) break;
    if (text[i] == ',') {
      next();
      if (i >= text.size() || text[i] == '\n' || text.substr(i, 2) == "\r\n") {
        Cell empty;
        empty.line = line, empty.column = col;
        row.push_back(empty);  // a trailing comma: one more, empty cell
      } else {
        continue;
      }
    }
    if (i < text.size() && text[i] == '\r') next();
    if (i < text.size() && text[i] == '\n') next();
    rows.push_back(std::move(row));
    row.clear();
  }
  if (!row.empty()) rows.push_back(std::move(row));

  t.header = std::move(rows[0]);
  for (size_t k = 0; k < t.header.size(); ++k) {
    const Cell& h = t.header[k];
    if (h.text.empty()) detail::fail(file, h.line, h.column, "a column without a name in the header");
    if (trim(h.text) != h.text)
      detail::fail(
          file, h.line, h.column,
          "the column name '" + printable(h.text) + "' has spaces around it (write '" + printable(trim(h.text)) + "')");
    for (size_t j = 0; j < k; ++j)
      if (t.header[j].text == h.text)
        detail::fail(file, h.line, h.column,
                     "the column name '" + printable(h.text) + "' appears twice (first at column " +
                         std::to_string(t.header[j].column) + ")");
  }
  if (t.header.size() == 1)
    for (char sep : {';', '\t', '|'})
      if (t.header[0].text.find(sep) != std::string::npos)
        detail::fail(file, 1, static_cast<int>(t.header[0].text.find(sep)) + 1,
                     std::string("the header is one column holding '") + (sep == '\t' ? "\\t" : std::string(1, sep)) +
                         "': cells are separated by commas (',') here");
  for (size_t r = 1; r < rows.size(); ++r) {
    auto& cells = rows[r];
    if (cells.size() > t.header.size())
      detail::fail(
          file, cells[t.header.size()].line, cells[t.header.size()].column,
          "a row of " + std::to_string(cells.size()) + " cells; the header has " + std::to_string(t.header.size()));
    if (cells.size() < t.header.size()) {
      const Cell& last = cells.back();
      detail::fail(
          file, last.line, last.column + static_cast<int>(last.text.size()),
          "a row of " + std::to_string(cells.size()) + " cells; the header has " + std::to_string(t.header.size()));
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

}  // namespace catsim::csv
