// YAML as catsim reads it: plain data only. Every YAML file catsim reads (scenarios,
// manifests, worlds) goes through load(), which refuses, with one line naming
// file:line:col, what YAML allows but no catsim file means: tags (!!binary, !custom,
// !!python/object), more than one document, NUL bytes, a key that is not a plain name or
// appears twice, flow collections nested past 256 levels, and alias bombs (a document that
// expands past 1e6 values or 16 MiB of text). Numbers are read by catsim::parseDouble and
// parseInt, which take decimal text only (no 0x1p-3). Needs yaml-cpp (link yaml-cpp).
#pragma once

#include <catsim/error.hpp>
#include <catsim/files.hpp>
#include <catsim/strings.hpp>

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

namespace catsim::yaml {

/// the most values a document may expand to (an alias counts each time it is used)
inline constexpr size_t kMaxNodes = 1000000;
/// the deepest nesting of flow collections ([..], {..}): yaml-cpp's parser recurses once a
/// level, and a few MiB of "[[[[" would overflow the stack
inline constexpr int kMaxFlowDepth = 256;

/// "file:line:col: msg" at a yaml-cpp mark (1-based in the text)
[[noreturn]] inline void fail(const std::string& origin, const YAML::Mark& m, const std::string& msg) {
  int l = m.line >= 0 ? m.line + 1 : 0, c = m.column >= 0 ? m.column + 1 : 0;
  std::string at = origin;
  if (l > 0) at += ":" + std::to_string(l) + (c > 0 ? ":" + std::to_string(c) : "");
  throw Error(at + ": " + msg, Location{origin, l, c});
}

namespace detail {

inline void checkFlowDepth(const std::string& text, const std::string& origin) {
  int depth = 0, line = 0, col = -1;
  char quote = 0;
  bool comment = false;
  for (char c : text) {
    ++col;
    if (c == '\n') {
      ++line, col = -1;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    if (c == '#') comment = true;
    if ((c == '[' || c == '{') && ++depth > kMaxFlowDepth) {
      YAML::Mark m;
      m.line = line, m.column = col;
      fail(origin, m, "nested more than " + std::to_string(kMaxFlowDepth) + " levels deep");
    }
    if ((c == ']' || c == '}') && depth > 0) --depth;
  }
}

/// the tag a plain or quoted node carries: "?" (plain), "!" (quoted) or "" are no tag
inline bool tagged(const YAML::Node& n) {
  const std::string& t = n.Tag();
  return !(t.empty() || t == "?" || t == "!");
}

struct Walk {
  const std::string& origin;
  size_t nodes{0}, bytes{0};

  void visit(const YAML::Node& n, int depth) {
    // aliases count every time they are used: this is the size the document expands to
    if (++nodes > kMaxNodes || depth > 512)
      fail(origin, n.Mark(),
           "the document expands to more than " + std::to_string(kMaxNodes) +
               " values or 512 levels (YAML aliases repeated?)");
    if (tagged(n))
      fail(origin, n.Mark(),
           "the tag " + printable(clip(n.Tag(), 60)) + " is not plain data (catsim reads no YAML tags)");
    if (n.IsScalar()) {
      const std::string& s = n.Scalar();
      if (s.find('\0') != std::string::npos) fail(origin, n.Mark(), "a value holds a NUL byte (\\0)");
      bytes += s.size();
      if (bytes > kMaxTextFileBytes)
        fail(origin, n.Mark(),
             "the document expands to more than " + std::to_string(kMaxTextFileBytes >> 20) +
                 " MiB of text (YAML aliases repeated?)");
    } else if (n.IsSequence()) {
      for (const auto& e : n) visit(e, depth + 1);
    } else if (n.IsMap()) {
      std::map<std::string, int> seen;
      for (auto it = n.begin(); it != n.end(); ++it) {
        YAML::Node k = it->first;
        if (!k.IsScalar())
          fail(origin, k.Mark(), std::string("a key must be a plain name, not a ") + (k.IsMap() ? "map" : "list"));
        if (tagged(k)) fail(origin, k.Mark(), "the tag " + printable(clip(k.Tag(), 60)) + " is not plain data");
        if (k.Scalar().find('\0') != std::string::npos) fail(origin, k.Mark(), "a key holds a NUL byte (\\0)");
        auto [at, fresh] = seen.emplace(k.Scalar(), k.Mark().line + 1);
        if (!fresh)
          fail(origin, k.Mark(),
               "key '" + printable(clip(k.Scalar(), 100)) + "' appears twice (first at line " +
                   std::to_string(at->second) + ")");
        ++nodes;
        visit(it->second, depth + 1);
      }
    }
  }
};

}  // namespace detail

/// refuses what load() refuses in a document already parsed
inline void check(const YAML::Node& root, const std::string& origin) {
  detail::Walk{origin}.visit(root, 0);
}

/// parses `text` (its name `origin` in every error) as one document of plain data
inline YAML::Node load(const std::string& text, const std::string& origin) {
  detail::checkFlowDepth(text, origin);
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    fail(origin, e.mark, "YAML syntax error: " + e.msg);
  }
  if (docs.size() > 1) fail(origin, docs[1].Mark(), "a second document (after ---): a file holds one document");
  YAML::Node root = docs.empty() ? YAML::Node() : docs[0];
  check(root, origin);
  return root;
}

/// load() of a regular file of at most kMaxTextFileBytes (`what` names it: "world file")
inline YAML::Node loadFile(const std::string& file, const std::string& what) {
  return load(readTextFile(file, what), file);
}

}  // namespace catsim::yaml
