// YAML access that remembers where every value came from.
#pragma once

#include "error.hpp"

#include <catsim/strings.hpp>

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace catsim::core {

/// A YAML node plus the file and field path it was read from, so any error
/// about it names file:line:col and the field.
struct Node {
  YAML::Node node;
  std::string file;
  std::string path;  // e.g. "plugins[2].params.constVel"
  /// the document's text, on a document's root: a repeat: entry is parsed again from it once
  /// and cloned with its marks for each copy, so every copy keeps the original's lines and columns
  std::shared_ptr<const std::string> source{};

  [[nodiscard]] bool has(const std::string& key) const { return node.IsDefined() && node.IsMap() && node[key]; }
  [[nodiscard]] Node operator[](const std::string& key) const { return {node[key], file, join(key)}; }
  [[nodiscard]] Node at(size_t i) const { return {node[i], file, path + "[" + std::to_string(i) + "]"}; }
  [[nodiscard]] std::string join(const std::string& key) const { return path.empty() ? key : path + "." + key; }

  [[noreturn]] void fail(const std::string& msg) const;
  /// fails unless the node is a map whose keys are all in `allowed`
  void expectMap(const std::set<std::string>& allowed) const;
  void expectList() const;
  [[nodiscard]] std::string str() const;
  [[nodiscard]] double num() const;
  [[nodiscard]] int64_t integer() const;
  [[nodiscard]] bool boolean() const;
  [[nodiscard]] std::string scalarText() const;  // raw text of a scalar, no type check
  [[nodiscard]] int line() const { return node.Mark().line + 1; }
  [[nodiscard]] int column() const { return node.Mark().column + 1; }
};

/// a deep copy of `n` whose every node keeps the original's line and column (YAML::Clone's
/// have none): what a repeat: copy is made of, a tenth of a parse
YAML::Node cloneWithMarks(const YAML::Node& n);

/// the most values a document may expand to (an alias counts each time it is used)
inline constexpr size_t kMaxYamlNodes = 1000000;  // catsim::yaml::kMaxNodes

/// parses `file` (a regular file of at most kMaxTextFileBytes; `what` names it in errors:
/// "scenario", "manifest") and checks it as checkDocument does; every problem is a
/// catsim::Error naming file:line:col
Node loadYamlFile(const std::string& file, const std::string& what);
/// parses text (for tools and tests); `origin` names it in errors
Node loadYamlText(const std::string& text, const std::string& origin);
/// refuses what YAML allows but no catsim file means (catsim::yaml::check): tags, NUL bytes, a
/// key that appears twice, a key that is a map or list, a document that expands (through
/// aliases) past kMaxYamlNodes values
void checkDocument(const YAML::Node& root, const std::string& origin);

}  // namespace catsim::core
