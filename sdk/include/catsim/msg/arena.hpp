// A bump allocator over the trailing part of a chunk, for building messages
// with variable arrays in place.
#pragma once

#include <cstddef>

namespace catsim::msg {

/// Bump allocator over the trailing part of a chunk. With a null base it only
/// counts, which sizes a chunk before it is loaned.
class Arena {
 public:
  Arena(void* base, size_t capacity, size_t used) : base_(static_cast<char*>(base)), cap_(capacity), used_(used) {}
  /// room for n elements of `size` bytes aligned to `align`; nullptr when full or counting
  void* alloc(size_t n, size_t size, size_t align) {
    size_t start = (used_ + align - 1) / align * align;
    size_t end = start + n * size;
    if (base_ && end > cap_) {
      overflow_ = true;
      return nullptr;
    }
    used_ = end;
    return base_ ? base_ + start : nullptr;
  }
  [[nodiscard]] size_t used() const { return used_; }
  [[nodiscard]] bool overflowed() const { return overflow_; }
  [[nodiscard]] bool counting() const { return base_ == nullptr; }

 private:
  char* base_;
  size_t cap_;
  size_t used_;
  bool overflow_{false};
};

}  // namespace catsim::msg
