#pragma once
// Whole-file reading and atomic writing. Readers parse from memory (one read
// syscall, no per-line streams); writers go through a temporary file in the
// same folder that is renamed into place only when everything was written,
// so a failed run never leaves a fresh-looking output behind for Make.

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

namespace pam {

// Reads the whole file. Throws pam::Error (Io) for a missing file, a
// directory, or a read failure.
std::string read_file_bytes(const std::string& path);

class AtomicFile {
 public:
  // Opens "<dir>/.<name>.tmp.<pid>" for writing; throws Io when it cannot.
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  void write(const void* data, std::size_t size);
  void write(std::string_view s) { write(s.data(), s.size()); }
  // Flushes, closes and renames into place; throws Io on failure.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string tmp_path_;
  static constexpr std::size_t kBufferSize = 1 << 20;
  std::unique_ptr<char[]> buffer_;  // stdio buffer; must outlive file_
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Writes all of `content` to `path` atomically ("-" writes to stdout).
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace pam
