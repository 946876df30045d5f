#pragma once
// The compiled design model's file layout, for readers other than
// DesignModel::from_compiled (design_model.h), such as the tests that craft
// files: the header's size and the checksum it holds over the payload.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace pam {

// "PAMMODEL", u32 version, u32 byte-order mark, u64 payload bytes, u64 checksum.
inline constexpr std::size_t kCompiledModelHeaderBytes = 32;

// Four interleaved lanes of 64-bit multiply-xorshift mixing: fast enough to
// check on every load (docs/model.md), and any changed or lost byte changes it.
std::uint64_t compiled_model_checksum(std::string_view payload);

// The same checksum over a payload given in pieces, as it is written.
class CompiledModelChecksum {
 public:
  void add(std::string_view bytes);
  std::uint64_t finish() const;

 private:
  void block(const char* at);
  std::uint64_t lane_[4] = {0x9e3779b97f4a7c15ULL, 0xc2b2ae3d27d4eb4fULL, 0x165667b19e3779f9ULL,
                            0x27d4eb2f165667c5ULL};
  char pending_[32] = {};
  std::size_t pending_size_ = 0;
  std::uint64_t total_ = 0;
};

}  // namespace pam
