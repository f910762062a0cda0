// The kernel's one failure convention. A routine refusal at a boundary (a name a user
// wrote, a tool's request, a channel the broker has no room for, a pool that is dry) is
// a value: Result<T> holds either what was asked for or the reason, one line, that the
// caller words into its own error or warning. Everything else that fails throws
// catsim::Error (its what() is the one line a user sees). The C ABI keeps its status codes
// (abi.h: a null handle or non-zero, and the line in `err`), made from these at that edge.
#pragma once

#include <catsim/error.hpp>

#include <optional>
#include <string>
#include <utility>

namespace catsim::core {

/// the reason a Result holds instead of a value
struct Refusal {
  std::string why;
};
/// `return refuse("has an empty segment ('//')");`
inline Refusal refuse(std::string why) {
  return Refusal{std::move(why)};
}

/// a value, or the reason there is none (an expected-style result: C++20 has no std::expected)
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit, as std::expected's
  Result(Refusal r) : why_(std::move(r.why)) {}  // NOLINT
  [[nodiscard]] bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  /// the value; a Result that holds a reason throws it as catsim::Error
  T& operator*() { return value(); }
  T* operator->() { return &value(); }
  T& value() {
    if (!value_) throw Error(why_);
    return *value_;
  }
  /// the reason ("" when it holds a value)
  [[nodiscard]] const std::string& why() const { return why_; }

 private:
  std::optional<T> value_;
  std::string why_;
};

/// success or the reason
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Refusal r) : why_(std::move(r.why)), ok_(false) {}  // NOLINT
  [[nodiscard]] bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  [[nodiscard]] const std::string& why() const { return why_; }
  /// throws the reason, `prefix` before it, as catsim::Error when it holds one
  void orThrow(const std::string& prefix = "") const {
    if (!ok_) throw Error(prefix + why_);
  }

 private:
  std::string why_;
  bool ok_{true};
};

}  // namespace catsim::core
