// Where one number lies in a message of a type, found once from its field path
// ("linear.x", "pose.pose.position.x"), then read or written at that offset in every chunk:
// what a plot, a Python field reader or writer needs per message without decoding it.
//
//   std::string why;
//   auto at = catsim::msg::numberAt(info, "linear.x", &why);  // nullopt, with why, if not one number
//   double v = at->get(chunk);
#pragma once

#include <catsim/msg/core.hpp>

#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace catsim::msg {

/// one numeric (or bool) field of a message in chunk layout
struct NumberAt {
  uint32_t offset{0};
  Kind kind{Kind::kFloat64};

  /// the value in the chunk at `chunk` (bools as 1 and 0)
  [[nodiscard]] double get(const void* chunk) const {
    const char* p = static_cast<const char*>(chunk) + offset;
    switch (kind) {
      case Kind::kBool:
        return *p ? 1.0 : 0.0;
      case Kind::kInt8:
        return as<int8_t>(p);
      case Kind::kUInt8:
        return as<uint8_t>(p);
      case Kind::kInt16:
        return as<int16_t>(p);
      case Kind::kUInt16:
        return as<uint16_t>(p);
      case Kind::kInt32:
        return as<int32_t>(p);
      case Kind::kUInt32:
        return as<uint32_t>(p);
      case Kind::kInt64:
        return static_cast<double>(as<int64_t>(p));
      case Kind::kUInt64:
        return static_cast<double>(as<uint64_t>(p));
      case Kind::kFloat32:
        return as<float>(p);
      default:
        return as<double>(p);
    }
  }
  /// stores `v` in a floating-point field (numberAt with `floating` only gives those)
  void put(void* chunk, double v) const {
    char* p = static_cast<char*>(chunk) + offset;
    if (kind == Kind::kFloat32) {
      auto f = static_cast<float>(v);
      std::memcpy(p, &f, sizeof f);
    } else {
      std::memcpy(p, &v, sizeof v);
    }
  }

 private:
  template <class T>
  static T as(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
};

/// the number at `field` (struct fields joined by '.', no arrays) of type `t`; nullopt with
/// the reason in `why` when there is no such field, it crosses an array, or it is not a
/// number (`floating`: not a float32 or float64)
inline std::optional<NumberAt> numberAt(const TypeInfo& t, std::string_view field, std::string* why = nullptr,
                                        bool floating = false) {
  auto no = [&](const std::string& reason) -> std::optional<NumberAt> {
    if (why) *why = reason;
    return std::nullopt;
  };
  NumberAt at;
  const TypeInfo* type = &t;
  size_t start = 0;
  for (;;) {
    size_t dot = field.find('.', start);
    std::string_view name = field.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    const Field* f = nullptr;
    for (const Field& c : type->fields)
      if (name == c.name) f = &c;
    if (!f)
      return no(std::string(type->name) + " has no field '" + std::string(name) + "' (in " + std::string(field) + ")");
    if (f->var_array || f->fixed_count) return no(std::string(field) + " is an array, not one number");
    at.offset += f->offset;
    if (dot == std::string_view::npos) {
      if (f->kind > Kind::kFloat64) return no(std::string(field) + " is not a number");
      if (floating && f->kind != Kind::kFloat32 && f->kind != Kind::kFloat64)
        return no(std::string(field) + " is not a floating-point field");
      at.kind = f->kind;
      return at;
    }
    if (f->kind != Kind::kStruct) return no(std::string(name) + " in " + std::string(field) + " has no fields");
    type = f->nested();
    start = dot + 1;
  }
}

}  // namespace catsim::msg
