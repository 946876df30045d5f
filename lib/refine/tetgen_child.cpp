#include "refine/tetgen_child.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include <tetgen.h>

#include "core/error.h"

namespace pam::refine {

namespace {

// ---- the child's side: everything goes out through one file descriptor ----

void write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);  // the parent is gone; it reports a short message
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

template <class T>
void write_array(int fd, const T* data, std::size_t count) {
  const std::uint64_t n = data ? count : 0;
  write_all(fd, &n, sizeof n);
  if (n > 0) write_all(fd, data, n * sizeof(T));
}

[[noreturn]] void run_child(const std::string& switches, tetgenio& in, int data_fd, int err_fd) {
  ::dup2(err_fd, STDERR_FILENO);
  std::string sw = switches;
  tetgenio out;
  std::int32_t code = 0;
  try {
    tetrahedralize(sw.data(), &in, &out);
  } catch (int c) {
    code = c;
  } catch (...) {
    code = 2;  // TetGen's "internal error"
  }
  write_all(data_fd, &code, sizeof code);
  if (code == 0) {
    const std::int32_t shape[2] = {out.numberofcorners, out.numberoftetrahedronattributes};
    write_all(data_fd, shape, sizeof shape);
    const auto count = [](int n) { return static_cast<std::size_t>(n > 0 ? n : 0); };
    write_array(data_fd, out.pointlist, 3 * count(out.numberofpoints));
    write_array(data_fd, out.tetrahedronlist, count(out.numberofcorners) * count(out.numberoftetrahedra));
    write_array(data_fd, out.tetrahedronattributelist,
                count(out.numberoftetrahedronattributes) * count(out.numberoftetrahedra));
    write_array(data_fd, out.trifacelist, 3 * count(out.numberoftrifaces));
    write_array(data_fd, out.trifacemarkerlist, count(out.numberoftrifaces));
    write_array(data_fd, out.edgelist, 2 * count(out.numberofedges));
    write_array(data_fd, out.edgemarkerlist, count(out.numberofedges));
  }
  // No exit handlers, no stdio flushing: those belong to the parent.
  ::_exit(0);
}

// ---- the parent's side ----

class Cursor {
 public:
  explicit Cursor(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  T pod() {
    T v{};
    take(&v, sizeof v);
    return v;
  }
  template <class T>
  std::vector<T> array() {
    const auto n = pod<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) short_read();
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n > 0) take(v.data(), v.size() * sizeof(T));
    return v;
  }

 private:
  void take(void* to, std::size_t size) {
    if (size > bytes_.size() - at_) short_read();
    std::memcpy(to, bytes_.data() + at_, size);
    at_ += size;
  }
  [[noreturn]] static void short_read() { throw_internal("tetgen's process sent back a truncated result"); }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

// Reads both pipes to their end (either may fill while the other is read).
void drain(int data_fd, int err_fd, std::string& data, std::string& err) {
  pollfd fds[2] = {{data_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  std::string* into[2] = {&data, &err};
  char buf[1 << 16];
  int open = 2;
  while (open > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      throw_internal(std::string("cannot wait for tetgen's process: ") + std::strerror(errno));
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || fds[k].revents == 0) continue;
      const ssize_t n = ::read(fds[k].fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        into[k]->append(buf, static_cast<std::size_t>(n));
        continue;
      }
      ::close(fds[k].fd);
      fds[k].fd = -1;  // poll skips negative descriptors
      --open;
    }
  }
}

// The last non-empty line of what the child wrote on stderr.
std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end + 1 - (begin == std::string::npos ? 0 : begin + 1));
}

}  // namespace

const char* tetgen_failure(int code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "the boundary intersects itself";
    case 4: return "a feature is too small for the given tolerance";
    case 5: return "two boundary segments or faces are too close";
    case 10: return "the input mesh is not valid for -r";
    default: return "failed";
  }
}

std::string tetgen_number(double v) {
  char buf[400];  // DBL_MAX has 309 digits before the point
  for (int decimals = 0; decimals <= 17; ++decimals) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

int tetrahedralize_in_child(const std::string& switches, tetgenio& in, TetgenOutput& out) {
  int data[2], err[2];
  if (::pipe(data) != 0) throw_internal(std::string("cannot start tetgen's process: ") + std::strerror(errno));
  if (::pipe(err) != 0) {
    const int e = errno;
    ::close(data[0]);
    ::close(data[1]);
    throw_internal(std::string("cannot start tetgen's process: ") + std::strerror(e));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    for (int fd : {data[0], data[1], err[0], err[1]}) ::close(fd);
    throw_internal(std::string("cannot start tetgen's process: ") + std::strerror(e));
  }
  if (pid == 0) {
    ::close(data[0]);
    ::close(err[0]);
    run_child(switches, in, data[1], err[1]);
  }
  ::close(data[1]);
  ::close(err[1]);
  std::string bytes, messages;
  drain(data[0], err[0], bytes, messages);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw_internal(std::string("cannot wait for tetgen's process: ") + std::strerror(errno));
  const std::string said = last_line(messages);
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    throw_internal("tetgen died of signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ") on this mesh" +
                   (said.empty() ? "" : ": " + said));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw_internal("tetgen's process failed (exit " + std::to_string(WEXITSTATUS(status)) + ")" +
                   (said.empty() ? "" : ": " + said));

  Cursor c(bytes);
  const auto code = c.pod<std::int32_t>();
  if (code != 0) return code;
  out = TetgenOutput{};
  out.corners = c.pod<std::int32_t>();
  out.tet_attributes = c.pod<std::int32_t>();
  out.points = c.array<double>();
  out.tets = c.array<int>();
  out.attributes = c.array<double>();
  out.trifaces = c.array<int>();
  out.triface_markers = c.array<int>();
  out.edges = c.array<int>();
  out.edge_markers = c.array<int>();
  return 0;
}

}  // namespace pam::refine
