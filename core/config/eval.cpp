#include "eval.hpp"

#include <catsim/error.hpp>
#include <catsim/strings.hpp>

#include <muparserx/mpParser.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

namespace catsim::core {

namespace {

/// a one-argument function muparserx lacks (floor, ceil, round)
class Fn1 : public mup::ICallback {
 public:
  Fn1(const char* name, double (*f)(double)) : mup::ICallback(mup::cmFUNC, name, 1), f_(f) {}
  void Eval(mup::ptr_val_type& ret, const mup::ptr_val_type* a, int) override { *ret = f_(a[0]->GetFloat()); }
  const mup::char_type* GetDesc() const override { return "f(x)"; }
  mup::IToken* Clone() const override { return new Fn1(*this); }

 private:
  double (*f_)(double);
};

/// mod(a, b): the remainder with the sign of b (as Python's %, which roslaunch's eval is)
class Mod : public mup::ICallback {
 public:
  Mod() : mup::ICallback(mup::cmFUNC, "mod", 2) {}
  void Eval(mup::ptr_val_type& ret, const mup::ptr_val_type* a, int) override {
    double x = a[0]->GetFloat(), y = a[1]->GetFloat();
    if (y == 0) throw mup::ParserError("mod(x, 0)");
    double r = std::fmod(x, y);
    if (r != 0 && (r < 0) != (y < 0)) r += y;
    *ret = r;
  }
  const mup::char_type* GetDesc() const override { return "mod(x, y)"; }
  mup::IToken* Clone() const override { return new Mod(*this); }
};

bool identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

/// the args an expression can name: each identifier its text holds, in name order (a superset:
/// one inside a string literal counts too, and each name after a digit, as in 2pi)
std::vector<std::map<std::string, std::string>::const_iterator> namedArgs(
    const std::string& expr, const std::map<std::string, std::string>& args) {
  std::vector<std::map<std::string, std::string>::const_iterator> out;
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t i = 0; i < expr.size();) {
    if (!word(expr[i])) {
      ++i;
      continue;
    }
    size_t e = i;
    while (e < expr.size() && word(expr[e])) ++e;
    for (size_t j = i; j < e; ++j) {
      const bool starts = !std::isdigit(static_cast<unsigned char>(expr[j])) &&
                          (j == i || std::isdigit(static_cast<unsigned char>(expr[j - 1])));
      if (!starts) continue;
      if (auto it = args.find(expr.substr(j, e - j)); it != args.end()) out.push_back(it);
    }
    i = e;
  }
  std::sort(out.begin(), out.end(), [](auto a, auto b) { return a->first < b->first; });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string shortest(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string evalExpression(const std::string& expr, const std::map<std::string, std::string>& args,
                           std::optional<int64_t> index) {
  if (expr.size() > kMaxExpressionLength)
    throw Error("the expression has " + std::to_string(expr.size()) + " characters; an expression may have at most " +
                std::to_string(kMaxExpressionLength));
  auto started = std::chrono::steady_clock::now();
  // the parser of an expression and the args it names, made once: a scenario of 1000 vehicles
  // evaluates the same $(eval 12 * index) a thousand times, and a parser's making (its
  // operators, functions and constants) took 0.2 ms of each; `index` is its one variable.
  // Only the args the text names are in its key and its constants (a scenario has dozens)
  const auto named = namedArgs(expr, args);
  std::string key = expr;
  key += '\0';
  key += index ? '1' : '0';
  for (auto it : named) {
    key += '\0';
    key += it->first;
    key += '=';
    key += it->second;
  }
  struct Compiled {
    std::unique_ptr<mup::ParserX> parser;
    std::unique_ptr<mup::Value> index;
  };
  thread_local std::map<std::string, Compiled> cache;
  try {
    auto found = cache.find(key);
    if (found == cache.end()) {
      if (cache.size() >= 64) cache.clear();
      Compiled c;
      // not pckUNIT: its postfix units (n, m, k, ...) would take names args need
      c.parser = std::make_unique<mup::ParserX>(mup::pckCOMMON | mup::pckNON_COMPLEX | mup::pckSTRING);
      mup::ParserX& p = *c.parser;
      p.DefineFun(new Fn1("floor", [](double x) { return std::floor(x); }));
      p.DefineFun(new Fn1("ceil", [](double x) { return std::ceil(x); }));
      p.DefineFun(new Fn1("round", [](double x) { return std::round(x); }));
      p.DefineFun(new Mod());
      // args become constants: true/false, numbers, else strings (names muparserx already
      // knows, such as pi, keep their meaning)
      auto define = [&](const std::string& name, const mup::Value& v) {
        if (!identifier(name) || p.IsConstDefined(name) || p.IsVarDefined(name)) return;
        try {
          p.DefineConst(name, v);
        } catch (const mup::ParserError&) {
          // a name the parser keeps for itself (an operator): the arg is not visible in eval
        }
      };
      if (index) {
        c.index = std::make_unique<mup::Value>(static_cast<double>(*index));
        p.DefineVar("index", mup::Variable(c.index.get()));
      }
      for (auto it : named) {
        const std::string &k = it->first, &v = it->second;
        if (v == "true" || v == "false")
          define(k, mup::Value(v == "true"));
        else if (auto d = parseDouble(v))
          define(k, mup::Value(*d));
        else
          define(k, mup::Value(mup::string_type(v)));
      }
      p.SetExpr(expr);
      found = cache.emplace(key, std::move(c)).first;
    }
    Compiled& c = found->second;
    if (c.index) *c.index = static_cast<double>(*index);
    mup::Value v;
    try {
      v = c.parser->Eval();
    } catch (...) {
      cache.erase(found);
      throw;
    }
    double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (took > kMaxExpressionSeconds)
      throw Error("the expression took " + std::to_string(took) + " s to evaluate; at most 1 s is allowed");
    switch (v.GetType()) {
      case 'b':
        return v.GetBool() ? "true" : "false";
      case 's':
        return v.GetString();
      case 'i':
      case 'f':
        return shortest(v.GetFloat());
      default:
        throw Error("its value is not a number, a bool or a string");
    }
  } catch (const mup::ParserError& e) {
    std::string msg = e.GetMsg();
    while (!msg.empty() && (msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
    throw Error(printable(clip(msg, 200)));
  }
}

}  // namespace catsim::core
