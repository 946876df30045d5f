// MEDIT binary .meshb in the libMeshb layout. A file is a 32-bit code word
// (1 in the writer's byte order, which is how the reader detects a swapped
// file), a 32-bit version, then keywords: a 32-bit keyword code, the absolute
// byte offset of the next keyword, a line count for table keywords, and the
// lines. Versions differ only in field widths:
//   version  real     integer  next-keyword offset  line count
//   1        float32  int32    int32                int32
//   2        float64  int32    int32                int32
//   3        float64  int32    int64                int32
//   4        float64  int64    int64                int64
// Dimension's value is always 32 bits. End carries an offset of 0.

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "core/error.h"
#include "io/medit_keywords.h"
#include "io/mesh_io.h"

namespace pam {
namespace {

template <class T>
T swapped(T v) {
  if constexpr (sizeof(T) == 4) {
    return std::bit_cast<T>(__builtin_bswap32(std::bit_cast<std::uint32_t>(v)));
  } else {
    static_assert(sizeof(T) == 8);
    return std::bit_cast<T>(__builtin_bswap64(std::bit_cast<std::uint64_t>(v)));
  }
}

template <class T, bool Swap>
T load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if constexpr (Swap) v = swapped(v);
  return v;
}

// Field types of one .meshb version in one byte order.
template <class RealT, class IntT, class PosT, class CountT, bool SwapV>
struct Layout {
  using Real = RealT;
  using Int = IntT;
  using Pos = PosT;
  using Count = CountT;
  static constexpr bool Swap = SwapV;
};

constexpr std::int64_t kMaxCount = std::numeric_limits<Index>::max();

[[noreturn]] void fail_at(const std::string& path, std::size_t byte, const std::string& why) {
  throw_bad_input("cannot read mesh", path, 0, "byte " + std::to_string(byte) + ": " + why);
}

template <class L>
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings)
      : data_(bytes.data()), size_(bytes.size()), path_(path), warnings_(warnings) {}

  Mesh read() {
    pos_ = 8;  // code word and version, checked by the caller
    bool ended = false;
    while (pos_ < size_) {
      const std::size_t keyword_at = pos_;
      const std::int32_t code = take<std::int32_t>("keyword code");
      if (code == medit::kEnd) {
        ended = true;
        break;
      }
      const std::size_t offset_at = pos_;
      const std::int64_t next = static_cast<std::int64_t>(take<typename L::Pos>("next-keyword offset"));
      if (next != 0) {
        if (next < 0 || static_cast<std::uint64_t>(next) > size_)
          fail_at(path_, offset_at,
                  "next-keyword offset " + std::to_string(next) + " is past the end of the file (" +
                      std::to_string(size_) + " bytes; truncated file or corrupt offset)");
        if (static_cast<std::size_t>(next) <= keyword_at)
          fail_at(path_, offset_at,
                  "next-keyword offset " + std::to_string(next) + " points backward (keyword starts at byte " +
                      std::to_string(keyword_at) + ")");
      }
      if (!read_keyword(code, keyword_at)) {  // not a keyword pam keeps
        if (warnings_)
          warnings_->push_back(path_ + ": byte " + std::to_string(keyword_at) + ": skipped keyword code " +
                               std::to_string(code) + " (not used by pam)");
        if (next == 0) {
          if (warnings_)
            warnings_->push_back(path_ + ": byte " + std::to_string(keyword_at) +
                                 ": the skipped keyword gives no next-keyword offset; stopped reading there");
          return std::move(mesh_);
        }
        pos_ = static_cast<std::size_t>(next);
        continue;
      }
      if (next != 0) {
        if (static_cast<std::size_t>(next) < pos_)
          fail_at(path_, offset_at,
                  "next-keyword offset " + std::to_string(next) + " points inside the keyword's data (which ends at byte " +
                      std::to_string(pos_) + ")");
        pos_ = static_cast<std::size_t>(next);
      }
    }
    if (!ended && warnings_)
      warnings_->push_back(path_ + ": no End keyword (the file may be truncated)");
    return std::move(mesh_);
  }

 private:
  template <class T>
  T take(const char* what) {
    if (size_ - pos_ < sizeof(T))
      fail_at(path_, pos_, std::string("unexpected end of file reading the ") + what);
    T v = load<T, L::Swap>(data_ + pos_);
    pos_ += sizeof(T);
    return v;
  }

  // A line count, checked against the bytes left before anything is allocated.
  std::size_t take_count(std::size_t bytes_per_line, const char* what) {
    const std::size_t count_at = pos_;
    const std::int64_t count = static_cast<std::int64_t>(take<typename L::Count>("line count"));
    if (count < 0) fail_at(path_, count_at, "negative " + std::string(what) + " count " + std::to_string(count));
    const std::size_t left = size_ - pos_;
    if (static_cast<std::uint64_t>(count) > left / bytes_per_line)
      fail_at(path_, count_at,
              std::string(what) + " count " + std::to_string(count) + " needs " + std::to_string(bytes_per_line) +
                  " bytes each, more than the " + std::to_string(left) +
                  " bytes left in the file (truncated or wrong count)");
    if (count > kMaxCount)
      fail_at(path_, count_at,
              std::string(what) + " count " + std::to_string(count) + " exceeds the supported maximum " +
                  std::to_string(kMaxCount));
    return static_cast<std::size_t>(count);
  }

  // Returns false for a keyword pam does not keep (left unread).
  bool read_keyword(std::int32_t code, std::size_t keyword_at) {
    if (code == medit::kDimension) {
      const std::size_t at = pos_;
      const std::int32_t dim = take<std::int32_t>("dimension");
      if (dim != 2 && dim != 3) fail_at(path_, at, "dimension " + std::to_string(dim) + " is not 2 or 3");
      mesh_.dimension = dim;
      have_dimension_ = true;
      return true;
    }
    if (code == medit::kVertices) {
      if (!have_dimension_) fail_at(path_, keyword_at, "Vertices before Dimension");
      read_vertices();
      return true;
    }
    if (auto type = medit::element_type_from_code(code)) {
      read_elements(*type);
      return true;
    }
    if (code == medit::kCorners) {
      read_index_list(mesh_.corners, "corner", "vertex index", vertex_limit());
      return true;
    }
    if (code == medit::kRequiredVertices) {
      read_index_list(mesh_.required_vertices, "required vertex", "vertex index", vertex_limit());
      return true;
    }
    if (code == medit::kRidges) {
      read_index_list(mesh_.ridges, "ridge", "edge index", edges_read_ ? mesh_.block(ElementType::Edge).size() : 0);
      return true;
    }
    if (code == medit::kVersionFormatted) fail_at(path_, keyword_at, "MeshVersionFormatted inside a binary file");
    return false;
  }

  std::size_t vertex_limit() const { return vertices_read_ ? mesh_.node_count() : 0; }

  // A 1-based index at p in [1, limit] (limit 0: not known yet, checked by
  // check_read_mesh after the whole file), returned 0-based.
  Index index_at(const char* p, std::size_t limit, const char* what, const char* item_name, std::size_t item) {
    const std::int64_t v = static_cast<std::int64_t>(load<typename L::Int, L::Swap>(p));
    const std::int64_t hi = limit ? static_cast<std::int64_t>(limit) : kMaxCount;
    if (v < 1 || v > hi) [[unlikely]]
      fail_at(path_, static_cast<std::size_t>(p - data_),
              std::string(item_name) + " " + std::to_string(item + 1) + ": " + what + " " + std::to_string(v) +
                  " out of range [1, " +
                  (limit ? std::to_string(limit) : std::string("...")) + "] (MEDIT indices start at 1)");
    return static_cast<Index>(v - 1);
  }

  Ref ref_at(const char* p) {
    const std::int64_t v = static_cast<std::int64_t>(load<typename L::Int, L::Swap>(p));
    if (v < std::numeric_limits<Ref>::min() || v > std::numeric_limits<Ref>::max()) [[unlikely]]
      fail_at(path_, static_cast<std::size_t>(p - data_), "ref " + std::to_string(v) + " does not fit in 32 bits");
    return static_cast<Ref>(v);
  }

  void read_vertices() {
    using Real = typename L::Real;
    const int dim = mesh_.dimension;
    const std::size_t line = dim * sizeof(Real) + sizeof(typename L::Int);
    const std::size_t count = take_count(line, "vertex");
    const std::size_t first = mesh_.node_count();
    if (first + count > static_cast<std::size_t>(kMaxCount)) fail_at(path_, pos_, "too many vertices");
    mesh_.coords.resize(3 * (first + count));
    mesh_.node_refs.resize(first + count);
    double* c = mesh_.coords.data() + 3 * first;
    Ref* r = mesh_.node_refs.data() + first;
    const char* p = data_ + pos_;
    for (std::size_t i = 0; i < count; ++i, p += line, c += 3) {
      if constexpr (std::is_same_v<Real, double> && !L::Swap) {
        std::memcpy(c, p, dim * sizeof(double));
      } else {
        for (int k = 0; k < dim; ++k) c[k] = static_cast<double>(load<Real, L::Swap>(p + k * sizeof(Real)));
      }
      if (dim == 2) c[2] = 0.0;
      r[i] = ref_at(p + dim * sizeof(Real));
    }
    pos_ += count * line;
    vertices_read_ = true;
  }

  void read_elements(ElementType type) {
    using Int = typename L::Int;
    ElementBlock& b = mesh_.block(type);
    const int stride = b.stride();
    const std::size_t line = (stride + 1) * sizeof(Int);
    const std::size_t count = take_count(line, element_type_name(type));
    const std::size_t first = b.size();
    b.nodes.resize((first + count) * stride);
    b.refs.resize(first + count);
    const std::size_t limit = vertex_limit();
    Index* n = b.nodes.data() + first * stride;
    Ref* r = b.refs.data() + first;
    const char* p = data_ + pos_;
    const char* const name = element_type_name(type);  // looked up once, not per index
    for (std::size_t e = 0; e < count; ++e) {
      for (int k = 0; k < stride; ++k, p += sizeof(Int)) *n++ = index_at(p, limit, "vertex index", name, first + e);
      r[e] = ref_at(p);
      p += sizeof(Int);
    }
    pos_ += count * line;
    if (type == ElementType::Edge) edges_read_ = true;
  }

  // what: "corner"; index_name: what its values index ("vertex index").
  void read_index_list(std::vector<Index>& out, const char* what, const char* index_name, std::size_t limit) {
    using Int = typename L::Int;
    const std::size_t count = take_count(sizeof(Int), what);
    const std::size_t first = out.size();
    out.resize(first + count);
    const char* p = data_ + pos_;
    for (std::size_t i = 0; i < count; ++i, p += sizeof(Int))
      out[first + i] = index_at(p, limit, index_name, what, first + i);
    pos_ += count * sizeof(Int);
  }

  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const std::string& path_;
  std::vector<std::string>* warnings_;
  Mesh mesh_;
  bool have_dimension_ = false;
  bool vertices_read_ = false;
  bool edges_read_ = false;
};

template <bool Swap>
Mesh read_version(int version, std::string_view bytes, const std::string& path, std::vector<std::string>* w) {
  switch (version) {
    case 1: return BinaryReader<Layout<float, std::int32_t, std::int32_t, std::int32_t, Swap>>(bytes, path, w).read();
    case 2: return BinaryReader<Layout<double, std::int32_t, std::int32_t, std::int32_t, Swap>>(bytes, path, w).read();
    case 3: return BinaryReader<Layout<double, std::int32_t, std::int64_t, std::int32_t, Swap>>(bytes, path, w).read();
    default: return BinaryReader<Layout<double, std::int64_t, std::int64_t, std::int64_t, Swap>>(bytes, path, w).read();
  }
}

// Writes native-order fields into a buffer sized exactly beforehand.
class BinaryBuffer {
 public:
  explicit BinaryBuffer(std::size_t size) { out_.resize(size); }
  template <class T>
  void put(T v) {
    std::memcpy(out_.data() + pos_, &v, sizeof(T));
    pos_ += sizeof(T);
  }
  std::size_t pos() const { return pos_; }
  std::string finish() {
    if (pos_ != out_.size()) throw_internal(".meshb writer size mismatch");
    return std::move(out_);
  }

 private:
  std::string out_;
  std::size_t pos_ = 0;
};

template <class Real, class Int, class Pos, class Count>
std::string write_version(const Mesh& mesh, int version, std::size_t total) {
  const int dim = mesh.dimension == 2 ? 2 : 3;
  BinaryBuffer out(total);
  out.put<std::int32_t>(1);
  out.put<std::int32_t>(version);
  // Each keyword states where the next one starts: its start plus its size.
  auto keyword = [&](std::int32_t code, std::size_t body) {
    out.put<std::int32_t>(code);
    out.put<Pos>(static_cast<Pos>(out.pos() + sizeof(Pos) + body));
  };
  keyword(medit::kDimension, sizeof(std::int32_t));
  out.put<std::int32_t>(dim);

  const std::size_t n = mesh.node_count();
  keyword(medit::kVertices, sizeof(Count) + n * (dim * sizeof(Real) + sizeof(Int)));
  out.put<Count>(static_cast<Count>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = mesh.coords.data() + 3 * i;
    for (int k = 0; k < dim; ++k) out.put<Real>(static_cast<Real>(p[k]));
    out.put<Int>(static_cast<Int>(mesh.node_refs[i]));
  }
  for (const auto& b : mesh.blocks) {
    if (b.empty()) continue;
    const int stride = b.stride();
    keyword(medit::element_keyword(b.type).code, sizeof(Count) + b.size() * (stride + 1) * sizeof(Int));
    out.put<Count>(static_cast<Count>(b.size()));
    const Index* e = b.nodes.data();
    for (std::size_t i = 0; i < b.size(); ++i) {
      for (int k = 0; k < stride; ++k) out.put<Int>(static_cast<Int>(*e++) + 1);
      out.put<Int>(static_cast<Int>(b.refs[i]));
    }
  }
  auto index_list = [&](std::int32_t code, const std::vector<Index>& list) {
    if (list.empty()) return;
    keyword(code, sizeof(Count) + list.size() * sizeof(Int));
    out.put<Count>(static_cast<Count>(list.size()));
    for (Index v : list) out.put<Int>(static_cast<Int>(v) + 1);
  };
  index_list(medit::kCorners, mesh.corners);
  index_list(medit::kRequiredVertices, mesh.required_vertices);
  index_list(medit::kRidges, mesh.ridges);
  out.put<std::int32_t>(medit::kEnd);
  out.put<Pos>(0);
  return out.finish();
}

std::size_t binary_size(const Mesh& mesh, int version) {
  const std::size_t dim = mesh.dimension == 2 ? 2 : 3;
  const std::size_t real = version == 1 ? 4 : 8;
  const std::size_t integer = version == 4 ? 8 : 4;
  const std::size_t pos = version >= 3 ? 8 : 4;
  const std::size_t count = version == 4 ? 8 : 4;
  const std::size_t head = 4 + pos;
  std::size_t total = 8 + head + 4;                                       // header, Dimension
  total += head + count + mesh.node_count() * (dim * real + integer);    // Vertices
  for (const auto& b : mesh.blocks)
    if (!b.empty()) total += head + count + b.size() * (b.stride() + 1) * integer;
  for (const auto* list : {&mesh.corners, &mesh.required_vertices, &mesh.ridges})
    if (!list->empty()) total += head + count + list->size() * integer;
  return total + head;  // End
}

}  // namespace

Mesh read_medit_binary(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings) {
  return read_medit_binary(bytes, path, warnings, ReadOptions{});
}

Mesh read_medit_binary(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings,
                       const ReadOptions& options) {
  if (bytes.size() < 8) fail_at(path, 0, "file too short for a .meshb header (" + std::to_string(bytes.size()) + " bytes)");
  const std::int32_t code = load<std::int32_t, false>(bytes.data());
  bool swap = false;
  if (code == 1) {
    swap = false;
  } else if (swapped(code) == 1) {
    swap = true;
  } else {
    fail_at(path, 0, "bad code word " + std::to_string(code) + " (a .meshb file starts with 1 in its byte order)");
  }
  const std::int32_t version = swap ? load<std::int32_t, true>(bytes.data() + 4) : load<std::int32_t, false>(bytes.data() + 4);
  if (version < 1 || version > 4) fail_at(path, 4, "unsupported .meshb version " + std::to_string(version) + " (1 to 4 are known)");
  Mesh mesh = swap ? read_version<true>(version, bytes, path, warnings) : read_version<false>(version, bytes, path, warnings);
  check_read_mesh(mesh, path, options);
  return mesh;
}

std::string medit_binary_bytes(const Mesh& mesh, const WriteOptions& options) {
  int version = options.medit_version;
  if (version < 1 || version > 4)
    throw_bad_input("cannot write mesh", "", 0,
                    "unknown .meshb version " + std::to_string(version) + "; expected 1, 2, 3 or 4");
  constexpr std::size_t kMax32 = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  // 32-bit next-keyword offsets cannot address past 2 GiB.
  if (version == 2 && binary_size(mesh, 2) > kMax32) version = 3;
  if (version == 1 && binary_size(mesh, 1) > kMax32)
    throw_bad_input("cannot write mesh", "", 0, "mesh too large for .meshb version 1 (over 2 GiB); use version 3");
  const std::size_t total = binary_size(mesh, version);
  switch (version) {
    case 1: return write_version<float, std::int32_t, std::int32_t, std::int32_t>(mesh, 1, total);
    case 2: return write_version<double, std::int32_t, std::int32_t, std::int32_t>(mesh, 2, total);
    case 3: return write_version<double, std::int32_t, std::int64_t, std::int32_t>(mesh, 3, total);
    default: return write_version<double, std::int64_t, std::int64_t, std::int64_t>(mesh, 4, total);
  }
}

}  // namespace pam
