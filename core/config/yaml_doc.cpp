#include "yaml_doc.hpp"

#include <catsim/files.hpp>
#include <catsim/yaml.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>

namespace catsim::core {
struct MarkSetter;
}

// yaml-cpp keeps a node's mark but offers no way to set one: its as_if template is a friend
// of YAML::Node, and this specialisation of it (for a tag type of catsim's own) sets the mark
template <>
struct YAML::as_if<catsim::core::MarkSetter, void> {
  static void set(const YAML::Node& n, const YAML::Mark& m) {
    if (n.m_pNode) n.m_pNode->set_mark(m);
  }
};

namespace catsim::core {

namespace {
void copyMarks(const YAML::Node& from, const YAML::Node& to) {
  YAML::as_if<MarkSetter, void>::set(to, from.Mark());
  if (from.IsSequence() || from.IsMap()) {
    auto a = from.begin(), b = to.begin();
    for (; a != from.end() && b != to.end(); ++a, ++b) {
      if (from.IsMap()) {
        copyMarks(a->first, b->first);
        copyMarks(a->second, b->second);
      } else {
        copyMarks(*a, *b);
      }
    }
  }
}
}  // namespace

YAML::Node cloneWithMarks(const YAML::Node& n) {
  YAML::Node out = YAML::Clone(n);
  copyMarks(n, out);
  return out;
}

std::string where(const std::string& file, int line, int col, const std::string& field, const std::string& msg) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && col > 0) s += ":" + std::to_string(col);
  if (!s.empty()) s += ": ";
  if (!field.empty()) s += field + ": ";
  return s + msg;
}

void Node::fail(const std::string& msg) const {
  // a missing node has no mark of its own: yaml-cpp reports -1
  int l = node.IsDefined() ? line() : 0, c = node.IsDefined() ? column() : 0;
  throw Error(where(file, l, c, path, msg), Location{file, l, c});
}

void Node::expectMap(const std::set<std::string>& allowed) const {
  if (!node.IsMap()) fail("expected a map");
  for (auto it = node.begin(); it != node.end(); ++it) {
    std::string k = it->first.as<std::string>();
    if (!allowed.count(k)) {
      Node{it->first, file, join(k)}.fail("unknown key '" + k + "' (known: " + catsim::join(allowed) + ")");
    }
  }
}

void Node::expectList() const {
  if (!node.IsSequence()) fail("expected a list");
}

std::string Node::scalarText() const {
  if (!node.IsDefined() || node.IsNull()) fail("missing value");
  if (!node.IsScalar()) fail("expected a single value, got a " + std::string(node.IsMap() ? "map" : "list"));
  return node.Scalar();
}

std::string Node::str() const {
  return scalarText();
}

double Node::num() const {
  auto v = parseDouble(scalarText());
  if (!v) fail("expected a number, got '" + clip(node.Scalar()) + "'");
  return *v;
}

int64_t Node::integer() const {
  auto v = parseInt(scalarText());
  if (!v) fail("expected an integer, got '" + clip(node.Scalar()) + "'");
  return *v;
}

bool Node::boolean() const {
  auto v = parseBool(scalarText());
  if (!v) fail("expected true or false, got '" + clip(node.Scalar()) + "'");
  return *v;
}

void checkDocument(const YAML::Node& root, const std::string& origin) {
  yaml::check(root, origin);
}

static Node parse(const std::string& text, const std::string& origin) {
  YAML::Node root = yaml::load(text, origin);
  return Node{root, origin, "", std::make_shared<const std::string>(text)};
}

Node loadYamlFile(const std::string& file, const std::string& what) {
  return parse(readTextFile(file, what), file);
}

Node loadYamlText(const std::string& text, const std::string& origin) {
  return parse(text, origin);
}

}  // namespace catsim::core
