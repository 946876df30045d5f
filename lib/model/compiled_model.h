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

// Four interleaved lanes of 64-bit multiply-xorshift mixing: a few
// milliseconds for a 100 MB model, and any changed or lost byte changes it.
std::uint64_t compiled_model_checksum(std::string_view payload);

}  // namespace pam
