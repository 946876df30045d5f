#pragma once
// Loading and storing fixed-size numbers from raw bytes in a stated byte
// order. VTK legacy BINARY is big-endian whatever the machine; MSH binary is
// the writer's native order, which the file's "one" integer reveals.

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace pam {

enum class ByteOrder { Little, Big };

constexpr ByteOrder native_byte_order() {
  return std::endian::native == std::endian::little ? ByteOrder::Little : ByteOrder::Big;
}

template <class T>
T reverse_bytes(T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T) / 2; ++i) {
    unsigned char t = b[i];
    b[i] = b[sizeof(T) - 1 - i];
    b[sizeof(T) - 1 - i] = t;
  }
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// Reads a T stored at `p` in `order` (p need not be aligned).
template <class T>
T load(const char* p, ByteOrder order) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return order == native_byte_order() ? v : reverse_bytes(v);
}

// Appends `v` to `out` in `order`.
template <class T>
void append_bytes(std::string& out, T v, ByteOrder order) {
  if (order != native_byte_order()) v = reverse_bytes(v);
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

}  // namespace pam
