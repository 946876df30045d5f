#pragma once
// What pam's own binary files (a mesh's figures, an original's density
// targets) share: a file begins with an 8-byte magic word and a word that
// reads 0x01020304 only in the byte order that wrote it (the file is in the
// writer's own order, and a reader of the other order refuses it rather
// than misreading it); every field and array starts at a multiple of 8
// bytes, so that a mapped file's values are read in place; and a digest of
// the arrays a file was made from ties it to them.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>

#include "core/error.h"
#include "core/output_set.h"

namespace pam::binary_file {

constexpr std::uint32_t kOrderMark = 0x01020304;

constexpr std::size_t padded(std::size_t n) { return (n + 7) / 8 * 8; }

template <class T>
void put(AtomicFile& file, const T& value) {
  file.write(&value, sizeof value);
}

// Zeros from `written` bytes up to the next multiple of 8.
inline void pad(AtomicFile& file, std::size_t written) {
  static const char zeros[8] = {};
  file.write(zeros, padded(written) - written);
}

// A multiply-xorshift mix of 8-byte words: fast over a million elements
// (one pass over the arrays), and any changed bit changes the digest.
class Digest {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      mix(w);
    }
    if (i < bytes) {
      std::uint64_t tail = 0;
      std::memcpy(&tail, p + i, bytes - i);
      mix(tail);
    }
    mix(bytes);  // the length ends each array: [a][bc] is not [ab][c]
  }
  std::uint64_t value() const { return h_; }

 private:
  void mix(std::uint64_t w) {
    h_ = (h_ ^ w) * 0x9E3779B97F4A7C15ull;
    h_ ^= h_ >> 29;
  }
  std::uint64_t h_ = 0x6A09E667F3BCC909ull;
};

// Reads a file's bytes front to back; every failure is BadInput naming the
// file, as `what` ("bad figures file"), and why.
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& path, std::string what)
      : bytes_(bytes), path_(path), what_(std::move(what)) {}

  template <class T>
  T get(const char* field) {
    T value;
    std::memcpy(&value, take(sizeof value, field), sizeof value);
    return value;
  }
  const char* take(std::size_t n, const char* field) {
    if (n > bytes_.size() - at_) fail(std::string("it ends inside ") + field);
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  // The magic word and the byte-order mark, or a failure saying which is wrong.
  void header(const char (&magic)[8], const char* not_this_file) {
    if (bytes_.size() < sizeof magic || std::memcmp(bytes_.data(), magic, sizeof magic) != 0) fail(not_this_file);
    if (reinterpret_cast<std::uintptr_t>(bytes_.data()) % alignof(double) != 0)
      fail("read into memory not aligned for its values");  // a mapped file always is
    take(sizeof magic, "the header");
    if (get<std::uint32_t>("the header") != kOrderMark) fail("written in the other byte order");
  }
  std::size_t left() const { return bytes_.size() - at_; }
  bool at_end() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& why) const { throw_bad_input(what_, path_, 0, why); }

 private:
  std::string_view bytes_;
  const std::string& path_;
  std::string what_;
  std::size_t at_ = 0;
};

}  // namespace pam::binary_file
