#include "core/file_bytes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "core/error.h"
#include "io/mesh_io.h"

namespace pam {
namespace {

namespace fs = std::filesystem;

class FileViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("pam_file_view_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& content) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  fs::path dir_;
};

TEST_F(FileViewTest, SameBytesAsReadingTheFile) {
  std::string content;
  for (int i = 0; i < 100000; ++i) content += static_cast<char>('a' + i % 26);
  content += '\0';  // binary data is kept as it is
  content += "end";
  const std::string path = write("f.bin", content);
  const FileView view(path);
  EXPECT_EQ(view.bytes(), content);
  EXPECT_EQ(view.bytes(), read_file_bytes(path));
}

TEST_F(FileViewTest, EmptyFileGivesNoBytes) {
  const FileView view(write("empty", ""));
  EXPECT_TRUE(view.bytes().empty());
}

TEST_F(FileViewTest, MissingFileAndDirectoryAreErrors) {
  EXPECT_THROW(FileView((dir_ / "missing").string()), Error);
  EXPECT_THROW(FileView(dir_.string()), Error);
}

TEST_F(FileViewTest, AFileEndingAtAPageBoundaryMidNumberIsBadInputNotACrash) {
  // A mapped file has no terminating NUL after its last byte; when it ends
  // exactly at a page boundary nothing readable follows, so a reader that
  // looked past the end would fault. Each reader must stop at the end and
  // report the truncation.
  const long page = ::sysconf(_SC_PAGESIZE);
  ASSERT_GT(page, 256);
  const auto padded = [&](std::string head, const std::string& tail) {
    head += '\n';
    while (head.size() + tail.size() < static_cast<std::size_t>(page)) head += ' ';
    return head + tail;
  };
  const std::string medit = padded("MeshVersionFormatted 2\nDimension 3\nVertices\n2", "0 0 0 1\n1 1 1.2345");
  ASSERT_EQ(medit.size(), static_cast<std::size_t>(page));
  EXPECT_THROW(read_mesh(write("cut.mesh", medit)), Error);
  const std::string msh = padded("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n0 1 0 2\n1\n2",
                                 "0 0 0\n1 1 1.2345");
  ASSERT_EQ(msh.size(), static_cast<std::size_t>(page));
  EXPECT_THROW(read_mesh(write("cut.msh", msh)), Error);
  const std::string vtk = padded("# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 double",
                                 "0 0 0 1 1 1.2345");
  ASSERT_EQ(vtk.size(), static_cast<std::size_t>(page));
  EXPECT_THROW(read_mesh(write("cut.vtk", vtk)), Error);
  const std::string medit_binary = padded(std::string("\x01\x00\x00\x00\x02\x00\x00\x00\x03", 9), "\x04");
  EXPECT_THROW(read_mesh(write("cut.meshb", medit_binary)), Error);
}

// /dev/zero never ends: it was read until memory ran out.
TEST_F(FileViewTest, ADeviceIsBadInput) {
  for (const char* device : {"/dev/zero", "/dev/null"}) {
    if (!fs::exists(device)) continue;
    for (int view = 0; view < 2; ++view) {
      try {
        if (view) FileView v(device);
        else (void)read_file_bytes(device);
        ADD_FAILURE() << device << " was read";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::BadInput);
        EXPECT_EQ(std::string(e.what()), "cannot read '" + std::string(device) +
                                             "': is a device, not a file (give a regular file or a pipe)");
      }
    }
  }
}

// A pipe's bytes are read to its end, up to the limit; past it, refused.
TEST_F(FileViewTest, APipeIsReadUpToTheLimit) {
  // The reader stops early when it refuses: the writer's next write fails
  // (EPIPE) instead of ending the test.
  struct IgnoreSigpipe {
    void (*before)(int) = std::signal(SIGPIPE, SIG_IGN);
    ~IgnoreSigpipe() { std::signal(SIGPIPE, before); }
  } ignore;
  auto read_pipe = [](std::size_t bytes, std::size_t limit) {
    int fds[2];
    EXPECT_EQ(::pipe(fds), 0);
    std::thread writer([&] {
      const std::string chunk(4096, 'x');
      for (std::size_t sent = 0; sent < bytes;) {
        const ssize_t n = ::write(fds[1], chunk.data(), std::min(chunk.size(), bytes - sent));
        if (n <= 0) break;
        sent += static_cast<std::size_t>(n);
      }
      ::close(fds[1]);
    });
    std::string got;
    std::string error;
    try {
      got = read_file_bytes("/proc/self/fd/" + std::to_string(fds[0]), limit);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      error = e.why();
    }
    ::close(fds[0]);
    writer.join();
    return error.empty() ? std::to_string(got.size()) + " bytes" : error;
  };
  ASSERT_TRUE(fs::exists("/proc/self/fd")) << "the pipe is opened by its /proc/self/fd path, as a shell names it";
  EXPECT_EQ(read_pipe(300000, 1 << 20), "300000 bytes");
  EXPECT_EQ(read_pipe(1 << 20, 1 << 20), "1048576 bytes");
  EXPECT_EQ(read_pipe((1 << 20) + 1, 1 << 20),
            "a pipe or stream of more than 1 MiB is not read; save it to a regular file");
  EXPECT_EQ(read_pipe(std::size_t{8} << 20, 1 << 20),
            "a pipe or stream of more than 1 MiB is not read; save it to a regular file");
}

}  // namespace
}  // namespace pam
