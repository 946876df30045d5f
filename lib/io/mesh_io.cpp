#include "io/mesh_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/bucket_sort.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "core/parallel_chunks.h"

namespace pam {

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::MeditAscii: return "mesh";
    case MeshFormat::MeditBinary: return "meshb";
    case MeshFormat::Vtk: return "vtk";
    case MeshFormat::Msh: return "msh";
  }
  return "?";
}

std::optional<MeshFormat> format_from_name(const std::string& name) {
  if (name == "mesh") return MeshFormat::MeditAscii;
  if (name == "meshb") return MeshFormat::MeditBinary;
  if (name == "vtk") return MeshFormat::Vtk;
  if (name == "msh") return MeshFormat::Msh;
  return std::nullopt;
}

MeshFormat format_for_path(const std::string& path, const std::string& override_name) {
  std::string name = override_name;
  if (name.empty()) {
    auto slash = path.rfind('/');
    auto dot = path.rfind('.');
    if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) name = path.substr(dot + 1);
  }
  if (auto f = format_from_name(name)) return *f;
  throw_bad_input("unknown format", path, 0,
                  "'" + name + "'; expected one of: mesh, meshb, vtk, msh (or give -f FORMAT)");
}

Mesh read_mesh(const std::string& path, const ReadOptions& options, std::vector<std::string>* warnings) {
  MeshFormat f = format_for_path(path, options.format);
  const FileView file(path);
  const std::string_view bytes = file.bytes();
  if (bytes.empty()) throw_bad_input("cannot read mesh", path, 0, "empty file");
  Mesh m;
  switch (f) {
    case MeshFormat::MeditAscii: m = read_medit_ascii(bytes, path, warnings, options); break;
    case MeshFormat::MeditBinary: m = read_medit_binary(bytes, path, warnings, options); break;
    case MeshFormat::Vtk: m = read_vtk_legacy(bytes, path, warnings, options); break;
    case MeshFormat::Msh: m = read_gmsh_msh(bytes, path, warnings, options); break;
  }
  return m;  // each reader checked it (check_read_mesh)
}

namespace {

void check_writable(MeshFormat f, const std::string& path) {
  if (f == MeshFormat::Msh)
    throw_bad_input("cannot write mesh", path, 0, "writing MSH is not supported; write .mesh, .meshb or .vtk");
}

// The whole file in memory, for the formats written in one piece and for
// standard output; `path` names the file in the error for MSH.
std::string mesh_bytes(const Mesh& mesh, MeshFormat f, const WriteOptions& options, const std::string& path) {
  check_writable(f, path);
  if (f == MeshFormat::MeditBinary) return medit_binary_bytes(mesh, options);
  if (f == MeshFormat::Vtk) return vtk_legacy_bytes(mesh, options);
  return medit_ascii_bytes(mesh, options);
}

}  // namespace

void write_mesh_to(const Mesh& mesh, MeshFormat f, const WriteOptions& options, AtomicFile& file) {
  if (f == MeshFormat::MeditAscii)
    write_medit_ascii(mesh, options, file);  // streamed: no copy of the whole text
  else
    file.write(mesh_bytes(mesh, f, options, file.path()));
}

bool stores_cell_data(MeshFormat f) { return f == MeshFormat::Vtk || f == MeshFormat::Msh; }

void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options) {
  const MeshFormat f = format_for_path(path, options.format);
  check_writable(f, path);  // before any temporary file is made
  if (path == "-") {
    write_file_atomically(path, mesh_bytes(mesh, f, options, path));
    return;
  }
  AtomicFile file(path);
  write_mesh_to(mesh, f, options, file);
  file.commit();
}

void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options, OutputSet& outputs) {
  const MeshFormat f = format_for_path(path, options.format);
  check_writable(f, path);
  if (path == "-")
    outputs.add(path, mesh_bytes(mesh, f, options, path));
  else
    write_mesh_to(mesh, f, options, outputs.open(path));
}

namespace {

// The first element of `b` (in file order) whose nodes, in any order, are
// those of an earlier one: that earlier one and it, 0-based; nullopt when
// no two elements have the same nodes. Node indices are in [0, node_count).
// Two such elements have the same smallest node, so the elements are
// bucketed by it (a counting sort, in file order within a bucket) and only
// the few in a bucket are compared: linear, and cache-friendly where node
// numbers follow the elements, as a hash table or a sort of all the keys is not.
// A bucket holds each element's id and a signature of its node multiset
// (the same for any node order): 8 bytes an element rather than its sorted
// nodes, and two elements' nodes are compared, sorted, only when their
// signatures agree, which for a valid mesh is almost never (BENCHMARKS.md,
// bench/scaling's bracket, has the figures).
// On `threads` threads: the counting sort is core/bucket_sort.h's (the
// buckets hold what one pass would put there, in the same order), and the
// buckets are searched in runs of nodes, each
// worker keeping its own first repeat; the one with the earliest later
// element is the answer, as in one pass (an element lies in one bucket).
template <int N>
std::optional<std::pair<std::size_t, std::size_t>> first_repeated_element(const ElementBlock& b,
                                                                          std::size_t node_count, int threads) {
  using Nodes = std::array<Index, N>;
  struct Keyed {
    Nodes nodes;  // sorted
    Index element;
  };
  struct Entry {
    std::uint32_t signature;
    Index element;
  };
  const auto lowest = [](const Index* v) {
    Index lo = v[0];
    for (int i = 1; i < N; ++i) lo = std::min(lo, v[i]);
    return lo;
  };
  // A sum of mixed node ids: equal node multisets give equal signatures.
  const auto signature = [](const Index* v) {
    std::uint32_t sum = 0;
    for (int i = 0; i < N; ++i) {
      const std::uint32_t x = static_cast<std::uint32_t>(v[i]) * 0x9E3779B1u;
      sum += x ^ (x >> 15);
    }
    return sum;
  };
  const auto sorted = [&](Index e) {
    Nodes k;
    std::copy(b.element(static_cast<std::size_t>(e)), b.element(static_cast<std::size_t>(e)) + N, k.begin());
    for (int i = 1; i < N; ++i)
      for (int j = i; j > 0 && k[j - 1] > k[j]; --j) std::swap(k[j - 1], k[j]);
    return k;
  };
  // std::array's ==, node by node: the same answer without its call to memcmp.
  const auto same_nodes = [](const Nodes& x, const Nodes& y) {
    for (int i = 0; i < N; ++i)
      if (x[i] != y[i]) return false;
    return true;
  };
  const std::size_t n = b.size();
  constexpr std::size_t kMinPerWorker = 1 << 16;
  const std::size_t workers =
      std::max<std::size_t>(1, std::min(static_cast<std::size_t>(std::max(threads, 1)), n / kMinPerWorker));
  const Buckets<Entry> buckets = bucket_sort<Entry>(
      n, node_count, static_cast<int>(workers), kMinPerWorker, [&](std::size_t begin, std::size_t end, auto&& emit) {
        for (std::size_t e = begin; e < end; ++e) {
          const Index* v = b.element(e);
          emit(lowest(v), [&] { return Entry{signature(v), static_cast<Index>(e)}; });
        }
      });
  // end_of[v]: the end of v's bucket, and the start of v + 1's.
  const auto end_of = buckets.start.begin() + 1;

  using Repeat = std::optional<std::pair<std::size_t, std::size_t>>;
  std::vector<Repeat> firsts(workers);
  // Runs of nodes holding about as many elements each: the buckets of the
  // low node numbers are the full ones (an element's lowest node), so equal
  // runs of nodes would leave the first worker most of the search.
  std::vector<std::size_t> run_start(workers + 1, node_count);
  run_start[0] = 0;
  for (std::size_t w = 1; w < workers; ++w)
    run_start[w] = static_cast<std::size_t>(
        std::lower_bound(end_of, end_of + static_cast<std::ptrdiff_t>(node_count), n * w / workers) - end_of);
  parallel_chunks(workers, static_cast<int>(workers), 1, [&](std::size_t part, std::size_t, int w) {
    const std::size_t v_begin = run_start[part], v_end = std::max(v_begin, run_start[part + 1]);
    Repeat& first = firsts[static_cast<std::size_t>(w)];
    auto found = [&](Index earlier, Index later) {
      if (!first || static_cast<std::size_t>(later) < first->second)
        first = std::pair<std::size_t, std::size_t>(static_cast<std::size_t>(earlier), static_cast<std::size_t>(later));
    };
    std::vector<Keyed> fan;
    for (std::size_t v = v_begin; v < v_end; ++v) {
      Entry* const bucket_begin = buckets.begin(v);
      Entry* const bucket_end = buckets.end(v);
      if (bucket_end - bucket_begin < 2) continue;
      if (bucket_end - bucket_begin <= 16) {  // the usual few: each against those before it
        bool repeat = false;  // the rest of the bucket comes later in the file
        for (auto later = bucket_begin + 1; later != bucket_end && !repeat; ++later)
          for (auto earlier = bucket_begin; earlier != later && !repeat; ++earlier)
            if (earlier->signature == later->signature && same_nodes(sorted(earlier->element), sorted(later->element))) {
              found(earlier->element, later->element);
              repeat = true;
            }
        continue;
      }
      // A node in many elements (a fan's centre): sorted by signature, and
      // only the runs of one signature compared; a long run (signatures that
      // collide) by its sorted nodes, then neighbours.
      std::sort(bucket_begin, bucket_end, [](const Entry& x, const Entry& y) {
        return x.signature != y.signature ? x.signature < y.signature : x.element < y.element;
      });
      for (Entry* run = bucket_begin; run != bucket_end;) {
        Entry* run_end = run + 1;
        while (run_end != bucket_end && run_end->signature == run->signature) ++run_end;
        if (run_end - run <= 16) {
          for (auto later = run + 1; later != run_end; ++later)
            for (auto earlier = run; earlier != later; ++earlier)
              if (same_nodes(sorted(earlier->element), sorted(later->element))) {
                found(earlier->element, later->element);
                break;
              }
        } else {
          fan.clear();
          for (auto k = run; k != run_end; ++k) fan.push_back({sorted(k->element), k->element});
          std::sort(fan.begin(), fan.end(), [](const Keyed& x, const Keyed& y) {
            return x.nodes != y.nodes ? x.nodes < y.nodes : x.element < y.element;
          });
          for (std::size_t k = 1; k < fan.size(); ++k)
            if (same_nodes(fan[k].nodes, fan[k - 1].nodes)) found(fan[k - 1].element, fan[k].element);
        }
        run = run_end;
      }
    }
  });
  Repeat first;
  for (const Repeat& r : firsts)
    if (r && (!first || r->second < first->second)) first = r;
  return first;
}

std::optional<std::pair<std::size_t, std::size_t>> first_repeated_element(const ElementBlock& b,
                                                                          std::size_t node_count, int threads) {
  if (b.size() < 2) return std::nullopt;
  switch (b.stride()) {
    case 2: return first_repeated_element<2>(b, node_count, threads);
    case 3: return first_repeated_element<3>(b, node_count, threads);
    case 4: return first_repeated_element<4>(b, node_count, threads);
    case 8: return first_repeated_element<8>(b, node_count, threads);
  }
  throw_internal("no duplicate check for elements of " + std::to_string(b.stride()) + " nodes");
}

}  // namespace

void check_read_mesh(const Mesh& mesh, const std::string& path, const ReadOptions& options) {
  const std::size_t n = mesh.node_count();
  if (mesh.coords.size() != 3 * n) throw_internal("coordinate array does not match the node count");
  for (std::size_t i = 0; i < mesh.coords.size(); ++i)
    if (!std::isfinite(mesh.coords[i]))
      throw_bad_input("cannot read mesh", path, 0,
                      "non-finite coordinate of node " + std::to_string(i / 3 + 1));
  for (const auto& b : mesh.blocks) {
    if (b.nodes.size() != b.size() * static_cast<std::size_t>(b.stride()))
      throw_internal(std::string("connectivity of ") + element_type_plural(b.type) + " does not match its refs");
    for (std::size_t k = 0; k < b.nodes.size(); ++k)
      if (b.nodes[k] < 0 || static_cast<std::size_t>(b.nodes[k]) >= n)
        throw_bad_input("cannot read mesh", path, 0,
                        std::string(element_type_name(b.type)) + " " + std::to_string(k / b.stride() + 1) +
                            " has node index " + std::to_string(static_cast<long long>(b.nodes[k]) + 1) +
                            " out of range [1, " + std::to_string(n) + "]");
  }
  // An element listed twice (a section repeated) shares each of its faces
  // with its copy, so no conformity check would see it.
  for (const auto& b : mesh.blocks)
    if (const auto twice = options.check_repeated_elements ? first_repeated_element(b, n, options.threads) : std::nullopt)
      throw_bad_input("cannot read mesh", path, 0,
                      std::string(element_type_plural(b.type)) + " " + std::to_string(twice->first + 1) + " and " +
                          std::to_string(twice->second + 1) + " have the same nodes (an element listed twice)");
  for (Index c : mesh.corners)
    if (c < 0 || static_cast<std::size_t>(c) >= n)
      throw_bad_input("cannot read mesh", path, 0, "corner index out of range");
  for (Index c : mesh.required_vertices)
    if (c < 0 || static_cast<std::size_t>(c) >= n)
      throw_bad_input("cannot read mesh", path, 0, "required vertex index out of range");
  for (Index r : mesh.ridges)
    if (r < 0 || static_cast<std::size_t>(r) >= mesh.block(ElementType::Edge).size())
      throw_bad_input("cannot read mesh", path, 0, "ridge index out of range");
  for (const auto& a : mesh.point_data)
    if (a.values.size() != n * static_cast<std::size_t>(a.components))
      throw_bad_input("cannot read mesh", path, 0, "point data '" + printable(a.name) + "' has the wrong length");
  for (const auto& a : mesh.cell_data)
    if (a.values.size() != mesh.element_count() * static_cast<std::size_t>(a.components))
      throw_bad_input("cannot read mesh", path, 0, "cell data '" + printable(a.name) + "' has the wrong length");
}

}  // namespace pam
