// MEDIT / INRIA ASCII .mesh: reading (versions 1-4, Dimension 2 or 3) and
// writing (version 2, or 1 when asked). Indices are 1-based in the file and
// 0-based in pam::Mesh; the conversion happens only here.

#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/file_bytes.h"
#include "io/medit_keywords.h"
#include "io/mesh_io.h"
#include "io/text_scanner.h"

namespace pam {
namespace {

constexpr std::int64_t kMaxRef = std::numeric_limits<Ref>::max();
constexpr std::int64_t kMinRef = std::numeric_limits<Ref>::min();
constexpr std::int64_t kMaxCount = std::numeric_limits<Index>::max();

// "Hexaedra" is how some MEDIT writers (Dobrzynski's) spell Hexahedra.
std::optional<ElementType> element_type_of(std::string_view keyword) {
  if (keyword == "Hexaedra") return ElementType::Hexahedron;
  return medit::element_type_from_keyword(keyword);
}

bool is_known_keyword(std::string_view t) {
  return t == "Vertices" || t == "Dimension" || t == "Corners" || t == "RequiredVertices" || t == "Ridges" ||
         t == "End" || t == "MeshVersionFormatted" || element_type_of(t).has_value();
}

class AsciiReader {
 public:
  AsciiReader(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings)
      : s_(bytes, path), path_(path), warnings_(warnings) {
    s_.set_comment_char('#');
  }

  Mesh read() {
    if (s_.at_end()) s_.fail("empty file (no MeshVersionFormatted)");
    std::string_view first = s_.next_token();
    if (first != "MeshVersionFormatted")
      s_.fail("expected 'MeshVersionFormatted' at the start of a .mesh file, found '" + printable(first) + "'");
    s_.next_int_in(1, 4, "MeshVersionFormatted");
    bool ended = false;
    while (!s_.at_end()) {
      std::string_view kw = s_.next_token();
      if (kw == "End") {
        ended = true;
        break;
      }
      if (kw == "Dimension") {
        mesh_.dimension = static_cast<int>(s_.next_int_in(2, 3, "Dimension"));
        have_dimension_ = true;
      } else if (kw == "Vertices") {
        read_vertices();
      } else if (auto type = element_type_of(kw)) {
        read_elements(*type);
      } else if (kw == "Corners") {
        read_index_list(mesh_.corners, "corner", "vertex index", vertex_limit());
      } else if (kw == "RequiredVertices") {
        read_index_list(mesh_.required_vertices, "required vertex", "vertex index", vertex_limit());
      } else if (kw == "Ridges") {
        read_index_list(mesh_.ridges, "ridge", "edge index", edge_limit());
      } else if (kw == "MeshVersionFormatted") {
        s_.fail("MeshVersionFormatted given twice");
      } else {
        skip_unknown(kw);
      }
    }
    if (!ended) warn("no End keyword (the file may be truncated)");
    return std::move(mesh_);
  }

 private:
  void warn(const std::string& msg) {
    if (warnings_) warnings_->push_back(path_ + ":" + std::to_string(s_.line()) + ": " + msg);
  }

  // Limits for 1-based indices; 0 when the referenced block has not been read
  // yet (then check_read_mesh checks them after the whole file is read).
  std::int64_t vertex_limit() const { return vertices_read_ ? static_cast<std::int64_t>(mesh_.node_count()) : 0; }
  std::int64_t edge_limit() const {
    return edges_read_ ? static_cast<std::int64_t>(mesh_.block(ElementType::Edge).size()) : 0;
  }

  std::int64_t read_count(std::size_t min_bytes_each, const char* what) {
    std::int64_t count = s_.next_int(what);
    check_count_fits(count, min_bytes_each, s_.remaining_bytes(), path_, s_.line(), what);
    if (count > kMaxCount)
      s_.fail(std::string(what) + " count " + std::to_string(count) + " exceeds the supported maximum " +
              std::to_string(kMaxCount));
    return count;
  }

  // A 1-based index in [1, limit] (limit 0: not known yet), returned 0-based.
  // item_name/item say whose index it is ("tetrahedron", 0) for the message.
  Index read_index(std::int64_t limit, const char* what, const char* item_name, std::size_t item) {
    std::int64_t v = s_.next_int(what);
    std::int64_t hi = limit > 0 ? limit : kMaxCount;
    if (v < 1 || v > hi) [[unlikely]] {
      std::string range = limit > 0 ? "[1, " + std::to_string(limit) + "]" : "[1, ...]";
      s_.fail(std::string(item_name) + " " + std::to_string(item + 1) + ": " + what + " " + std::to_string(v) +
              " out of range " + range + " (MEDIT indices start at 1)");
    }
    return static_cast<Index>(v - 1);
  }

  Ref read_ref() { return static_cast<Ref>(s_.next_int_in(kMinRef, kMaxRef, "ref")); }

  void read_vertices() {
    if (!have_dimension_) s_.fail("Vertices before Dimension");
    const int dim = mesh_.dimension;
    // "x y r\n" or "x y z r\n": at least two bytes per number.
    std::int64_t count = read_count(static_cast<std::size_t>(2 * (dim + 1)), "vertex");
    std::size_t first = mesh_.node_count();
    if (first + static_cast<std::size_t>(count) > static_cast<std::size_t>(kMaxCount))
      s_.fail("too many vertices");
    mesh_.coords.resize(3 * (first + count));
    mesh_.node_refs.resize(first + count);
    double* c = mesh_.coords.data() + 3 * first;
    Ref* r = mesh_.node_refs.data() + first;
    for (std::int64_t i = 0; i < count; ++i) {
      c[0] = s_.next_double("coordinate");
      c[1] = s_.next_double("coordinate");
      c[2] = dim == 3 ? s_.next_double("coordinate") : 0.0;
      *r++ = read_ref();
      c += 3;
    }
    vertices_read_ = true;
  }

  void read_elements(ElementType type) {
    ElementBlock& b = mesh_.block(type);
    const int stride = b.stride();
    std::int64_t count = read_count(static_cast<std::size_t>(2 * (stride + 1)), element_type_name(type));
    std::size_t first = b.size();
    b.nodes.resize((first + count) * stride);
    b.refs.resize(first + count);
    const std::int64_t limit = vertex_limit();
    Index* n = b.nodes.data() + first * stride;
    const char* const name = element_type_name(type);  // looked up once, not per index
    for (std::int64_t e = 0; e < count; ++e) {
      for (int k = 0; k < stride; ++k) *n++ = read_index(limit, "vertex index", name, first + e);
      b.refs[first + e] = read_ref();
    }
    if (type == ElementType::Edge) edges_read_ = true;
  }

  // what: "corner"; index_name: what its values index ("vertex index").
  void read_index_list(std::vector<Index>& out, const char* what, const char* index_name, std::int64_t limit) {
    std::int64_t count = read_count(2, what);
    std::size_t first = out.size();
    out.resize(first + count);
    for (std::int64_t i = 0; i < count; ++i) out[first + i] = read_index(limit, index_name, what, first + i);
  }

  // Keywords pam does not keep (Normals, Tangents, Prisms, ...): everything up
  // to the next keyword pam knows is skipped.
  void skip_unknown(std::string_view kw) {
    std::int64_t line = s_.line();
    if (warnings_)
      warnings_->push_back(path_ + ":" + std::to_string(line) + ": skipped keyword '" + printable(kw) +
                           "' (not used by pam)");
    while (!s_.at_end() && !is_known_keyword(s_.peek_token())) (void)s_.next_token();
  }

  TextScanner s_;
  const std::string& path_;
  std::vector<std::string>* warnings_;
  Mesh mesh_;
  bool have_dimension_ = false;
  bool vertices_read_ = false;
  bool edges_read_ = false;
};

// Appends text into a fixed buffer that goes to `sink` whenever a line
// might not fit: the writer never reallocates, never goes through a stream,
// and never holds the whole file (a large mesh's text, which a buffer for
// all of it made the kernel zero and fault in first; BENCHMARKS.md).
template <class Sink>
class TextBuffer {
 public:
  explicit TextBuffer(Sink& sink) : sink_(sink), out_(new char[kSize]), p_(out_.get()) {}
  // Room for `bytes` more without a flush; a line of numbers asks first.
  void room(std::size_t bytes) {
    if (static_cast<std::size_t>(out_.get() + kSize - p_) < bytes) flush();
  }
  // A keyword line, with room for the count that follows it.
  void text(std::string_view s) {
    if (s.size() + 64 > kSize) {
      flush();
      sink_(s);
      return;
    }
    room(s.size() + 64);
    std::memcpy(p_, s.data(), s.size());
    p_ += s.size();
  }
  void ch(char c) { *p_++ = c; }
  template <class T>
  void number(T v) {
    auto r = std::to_chars(p_, out_.get() + kSize, v);
    p_ = r.ptr;
  }
  void flush() {
    if (p_ != out_.get()) sink_(std::string_view(out_.get(), static_cast<std::size_t>(p_ - out_.get())));
    p_ = out_.get();
  }

 private:
  static constexpr std::size_t kSize = 1 << 20;
  Sink& sink_;
  std::unique_ptr<char[]> out_;
  char* p_;
};

// Worst-case text widths: "-2.2250738585072014e-308" and "-2147483648".
constexpr std::size_t kDoubleWidth = 24;
constexpr std::size_t kIntWidth = 11;

}  // namespace

Mesh read_medit_ascii(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings) {
  return read_medit_ascii(bytes, path, warnings, ReadOptions{});
}

Mesh read_medit_ascii(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings,
                      const ReadOptions& options) {
  Mesh mesh = AsciiReader(bytes, path, warnings).read();
  check_read_mesh(mesh, path, options);
  return mesh;
}

namespace {

template <class Sink>
void write_medit_ascii_to(const Mesh& mesh, const WriteOptions& options, Sink& sink) {
  const int dim = mesh.dimension == 2 ? 2 : 3;
  const std::size_t n = mesh.node_count();
  // The longest line: an element of 8 nodes and its ref, or a vertex.
  constexpr std::size_t kLine = 9 * (kIntWidth + 1) + 3 * (kDoubleWidth + 1);
  TextBuffer<Sink> out(sink);
  out.text(options.medit_version == 1 ? "MeshVersionFormatted 1\n\nDimension " : "MeshVersionFormatted 2\n\nDimension ");
  out.number(dim);
  out.text("\n\nVertices\n");
  out.number(n);
  out.ch('\n');
  for (std::size_t i = 0; i < n; ++i) {
    out.room(kLine);
    const double* p = mesh.coords.data() + 3 * i;
    for (int k = 0; k < dim; ++k) {
      out.number(p[k]);  // shortest representation that reads back bit-exactly
      out.ch(' ');
    }
    out.number(mesh.node_refs[i]);
    out.ch('\n');
  }
  for (const auto& b : mesh.blocks) {
    if (b.empty()) continue;
    out.text("\n");
    out.text(medit::element_keyword(b.type).name);
    out.ch('\n');
    out.number(b.size());
    out.ch('\n');
    const int stride = b.stride();
    const Index* e = b.nodes.data();
    for (std::size_t i = 0; i < b.size(); ++i) {
      out.room(kLine);
      for (int k = 0; k < stride; ++k) {
        out.number(static_cast<std::int64_t>(*e++) + 1);
        out.ch(' ');
      }
      out.number(b.refs[i]);
      out.ch('\n');
    }
  }
  // One index per line: readers such as meshio skip these lists line by line.
  auto index_list = [&](const char* name, const std::vector<Index>& list) {
    if (list.empty()) return;
    out.text("\n");
    out.text(name);
    out.ch('\n');
    out.number(list.size());
    out.ch('\n');
    for (Index v : list) {
      out.room(kLine);
      out.number(static_cast<std::int64_t>(v) + 1);
      out.ch('\n');
    }
  };
  index_list("Corners", mesh.corners);
  index_list("RequiredVertices", mesh.required_vertices);
  index_list("Ridges", mesh.ridges);
  out.text("\nEnd\n");
  out.flush();
}

}  // namespace

std::string medit_ascii_bytes(const Mesh& mesh, const WriteOptions& options) {
  std::string bytes;
  auto append = [&](std::string_view s) { bytes.append(s); };
  write_medit_ascii_to(mesh, options, append);
  return bytes;
}

void write_medit_ascii(const Mesh& mesh, const WriteOptions& options, AtomicFile& file) {
  auto to_file = [&](std::string_view s) { file.write(s); };
  write_medit_ascii_to(mesh, options, to_file);
}

}  // namespace pam
