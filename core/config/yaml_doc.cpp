#include "yaml_doc.hpp"

#include <catsim/files.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>

namespace catsim::core {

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
  if (!v) fail("expected a number, got '" + node.Scalar() + "'");
  return *v;
}

int64_t Node::integer() const {
  auto v = parseInt(scalarText());
  if (!v) fail("expected an integer, got '" + node.Scalar() + "'");
  return *v;
}

bool Node::boolean() const {
  auto v = parseBool(scalarText());
  if (!v) fail("expected true or false, got '" + node.Scalar() + "'");
  return *v;
}

namespace {

// the deepest nesting of flow collections ([..], {..}) a document may have: yaml-cpp's
// parser recurses once a level, and a few MiB of "[[[[" would overflow the stack
constexpr int kMaxFlowDepth = 256;

void checkFlowDepth(const std::string& text, const std::string& origin) {
  int depth = 0, line = 1, col = 0;
  char quote = 0;
  bool comment = false;
  for (char c : text) {
    ++col;
    if (c == '\n') {
      ++line, col = 0;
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
    if (c == '[' || c == '{') {
      if (++depth > kMaxFlowDepth)
        throw Error(where(origin, line, col, "", "nested more than " + std::to_string(kMaxFlowDepth) + " levels deep"),
                    Location{origin, line, col});
    }
    if ((c == ']' || c == '}') && depth > 0) --depth;
  }
}

struct Walk {
  const std::string& origin;
  size_t nodes{0}, bytes{0};

  [[noreturn]] void fail(const YAML::Mark& m, const std::string& msg) const {
    int l = m.line >= 0 ? m.line + 1 : 0, c = m.column >= 0 ? m.column + 1 : 0;
    throw Error(where(origin, l, c, "", msg), Location{origin, l, c});
  }
  void visit(const YAML::Node& n, int depth) {
    // aliases count every time they are used: this is the size the document expands to
    if (++nodes > kMaxYamlNodes || depth > 512)
      fail(n.Mark(), "the document expands to more than " + std::to_string(kMaxYamlNodes) +
                         " values or 512 levels (YAML aliases repeated?)");
    if (n.IsScalar()) {
      bytes += n.Scalar().size();
      if (bytes > kMaxTextFileBytes)
        fail(n.Mark(), "the document expands to more than " + std::to_string(kMaxTextFileBytes >> 20) +
                           " MiB of text (YAML aliases repeated?)");
    } else if (n.IsSequence()) {
      for (const auto& e : n) visit(e, depth + 1);
    } else if (n.IsMap()) {
      std::map<std::string, int> seen;
      for (auto it = n.begin(); it != n.end(); ++it) {
        YAML::Node k = it->first;
        if (!k.IsScalar())
          fail(k.Mark(), std::string("a key must be a plain name, not a ") + (k.IsMap() ? "map" : "list"));
        auto [at, fresh] = seen.emplace(k.Scalar(), k.Mark().line + 1);
        if (!fresh)
          fail(k.Mark(), "key '" + k.Scalar() + "' appears twice (first at line " + std::to_string(at->second) + ")");
        ++nodes;
        visit(it->second, depth + 1);
      }
    }
  }
};

}  // namespace

void checkDocument(const YAML::Node& root, const std::string& origin) {
  Walk{origin}.visit(root, 0);
}

static Node parse(const std::string& text, const std::string& origin) {
  checkFlowDepth(text, origin);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(where(origin, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg),
                Location{origin, e.mark.line + 1, e.mark.column + 1});
  }
  checkDocument(root, origin);
  return Node{root, origin, "", std::make_shared<const std::string>(text)};
}

Node loadYamlFile(const std::string& file, const std::string& what) {
  return parse(readTextFile(file, what), file);
}

Node loadYamlText(const std::string& text, const std::string& origin) {
  return parse(text, origin);
}

}  // namespace catsim::core
