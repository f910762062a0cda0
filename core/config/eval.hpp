// $(eval EXPR) in scenarios, as roslaunch has it: arithmetic, comparisons, logic, the
// conditional operator, string comparison and the usual functions (muparserx), over the
// scenario's args (numbers, true/false, or strings) and `index` inside a repeat: entry.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace catsim::core {

/// the longest expression, and the longest it may take to evaluate (then it is refused)
inline constexpr size_t kMaxExpressionLength = 4096;
inline constexpr double kMaxExpressionSeconds = 1.0;

/// the value of `expr` as scenario text (numbers in their shortest exact form, true/false,
/// strings as they are); throws catsim::Error with muparserx's reason
std::string evalExpression(const std::string& expr, const std::map<std::string, std::string>& args,
                           std::optional<int64_t> index);

}  // namespace catsim::core
