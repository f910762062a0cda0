// The one walk over a message in chunk layout: where each field's elements
// lie. The wire serialiser, the layout check, the YAML printer and the
// flattener all read a chunk through it.
#pragma once

#include <catsim/msg/core.hpp>

#include <cstddef>
#include <cstdint>

namespace catsim::msg {

/// the elements of one field of a struct in a chunk
struct FieldElems {
  const Field* field;
  const char* data;  ///< the first element (nullptr when there are none)
  uint32_t count;    ///< elements: 1 for a plain value, N for T[N], the size for Array<T>
  bool list;         ///< an array field (fixed or variable) rather than one value

  /// the i-th element
  [[nodiscard]] const char* at(uint32_t i) const { return data + size_t{i} * field->elem_size; }
};

/// where the elements of field `f` of the struct at `base` lie; reads only the
/// struct itself (an Array's count and offset), never the elements
inline FieldElems elementsOf(const Field& f, const char* base) {
  const char* p = base + f.offset;
  if (f.var_array) {
    auto* a = reinterpret_cast<const Array<char>*>(p);
    uint32_t n = a->size();
    return {&f, n ? p + a->offset_ : nullptr, n, true};
  }
  if (f.fixed_count) return {&f, p, f.fixed_count, true};
  return {&f, p, 1, false};
}

/// calls fn(FieldElems) for every field of the struct at `base`, in ROS order;
/// stops early (and returns false) when fn returns false
template <class Fn>
bool forEachField(const TypeInfo& t, const char* base, Fn&& fn) {
  for (const Field& f : t.fields)
    if (!fn(elementsOf(f, base))) return false;
  return true;
}

}  // namespace catsim::msg
