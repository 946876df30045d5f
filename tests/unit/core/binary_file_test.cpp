#include "core/binary_file.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "core/error.h"

namespace pam::binary_file {
namespace {

constexpr char kMagic[8] = {'P', 'A', 'M', 'T', 'S', 'T', '1', '\n'};

// The magic word, the byte-order mark in this machine's order, then `rest`,
// in 8-byte-aligned memory as a mapped file is.
struct Bytes {
  alignas(8) char data[64] = {};
  std::size_t size = 0;
  std::string_view view() const { return {data, size}; }
};

Bytes header_then(const std::string& rest) {
  Bytes b;
  std::memcpy(b.data, kMagic, 8);
  std::memcpy(b.data + 8, &kOrderMark, 4);
  std::memcpy(b.data + 12, rest.data(), rest.size());
  b.size = 12 + rest.size();
  return b;
}

std::string failure(std::string_view bytes, void (*read)(Reader&)) {
  const std::string path = "t.bin";
  Reader r(bytes, path, "bad test file");
  try {
    read(r);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  return "";
}

TEST(BinaryFile, DigestSeesEveryBitAndWhereArraysEnd) {
  const auto digest = [](std::initializer_list<std::string> arrays) {
    Digest d;
    for (const std::string& a : arrays) d.add(a.data(), a.size());
    return d.value();
  };
  EXPECT_EQ(digest({"abcdefghij"}), digest({"abcdefghij"}));
  EXPECT_NE(digest({"abcdefghij"}), digest({"abcdefghik"}));
  // The same bytes split otherwise are other arrays.
  EXPECT_NE(digest({"a", "bc"}), digest({"ab", "c"}));
  // A tail shorter than a word counts its length, not only its bytes.
  EXPECT_NE(digest({std::string("ab\0", 3)}), digest({"ab"}));
}

TEST(BinaryFile, ReaderTakesTheHeaderAndRefusesWhatIsNotThere) {
  const Bytes good = header_then(std::string("\x07\0\0\0", 4));
  EXPECT_EQ(failure(good.view(), [](Reader& r) {
              r.header(kMagic, "not a test file");
              EXPECT_EQ(r.get<std::uint32_t>("the value"), 7u);
              EXPECT_TRUE(r.at_end());
            }),
            "");
  EXPECT_NE(failure(good.view().substr(0, 14),
                    [](Reader& r) {
                      r.header(kMagic, "not a test file");
                      r.get<std::uint32_t>("the value");
                    })
                .find("it ends inside the value"),
            std::string::npos);
  Bytes other = good;
  other.data[0] = 'X';
  const std::string not_ours = failure(other.view(), [](Reader& r) { r.header(kMagic, "not a test file"); });
  EXPECT_NE(not_ours.find("bad test file"), std::string::npos) << not_ours;
  EXPECT_NE(not_ours.find("t.bin"), std::string::npos) << not_ours;
  EXPECT_NE(not_ours.find("not a test file"), std::string::npos) << not_ours;
  Bytes swapped = good;
  std::swap(swapped.data[8], swapped.data[11]);
  std::swap(swapped.data[9], swapped.data[10]);
  EXPECT_NE(failure(swapped.view(), [](Reader& r) { r.header(kMagic, "not a test file"); }).find("other byte order"),
            std::string::npos);
}

TEST(BinaryFile, PaddingReachesTheNextWord) {
  EXPECT_EQ(padded(0), 0u);
  EXPECT_EQ(padded(1), 8u);
  EXPECT_EQ(padded(8), 8u);
  EXPECT_EQ(padded(9), 16u);
}

}  // namespace
}  // namespace pam::binary_file
