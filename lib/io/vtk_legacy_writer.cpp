// VTK legacy writer: "# vtk DataFile Version 3.0", the classic CELLS layout
// (meshio, gmsh and ParaView all read it), double points. The five element
// blocks go first in block order, then one VTK_VERTEX cell per corner, so
// cell i < element_count() is element i of pam's all-elements order and the
// reader maps the vertices back to corners.
#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/mesh_io.h"
#include "io/vtk_types.h"

namespace pam {

namespace {

class VtkWriter {
 public:
  VtkWriter(const Mesh& mesh, bool binary) : mesh_(mesh), binary_(binary) {}

  std::string bytes() {
    out_.reserve(size_estimate());
    out_ += "# vtk DataFile Version 3.0\npam\n";
    out_ += binary_ ? "BINARY\n" : "ASCII\n";
    out_ += "DATASET UNSTRUCTURED_GRID\n";
    write_points();
    write_cells();
    write_cell_data();
    write_point_data();
    return std::move(out_);
  }

 private:
  void text(std::int64_t v) {
    char buf[24];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
  }
  // Shortest representation that reads back to the same double.
  void text(double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
  }
  void int32(std::int64_t v, char sep) {
    if (binary_) {
      append_bytes<std::int32_t>(out_, static_cast<std::int32_t>(v), ByteOrder::Big);
    } else {
      text(v);
      out_ += sep;
    }
  }
  void float64(double v, char sep) {
    if (binary_) {
      append_bytes<double>(out_, v, ByteOrder::Big);
    } else {
      text(v);
      out_ += sep;
    }
  }
  // A BINARY block ends with a newline before the next keyword.
  void end_block() {
    if (binary_) out_ += '\n';
  }

  void write_points() {
    const std::size_t n = mesh_.node_count();
    out_ += "POINTS ";
    text(static_cast<std::int64_t>(n));
    out_ += " double\n";
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = mesh_.point(static_cast<Index>(i));
      float64(p[0], ' ');
      float64(p[1], ' ');
      float64(p[2], '\n');
    }
    end_block();
  }

  // Enough for the usual file in one allocation: growing a string of tens of
  // MB by doubling copies it and touches fresh pages several times over.
  std::size_t size_estimate() const {
    const std::size_t value = binary_ ? 8 : 20;  // a double; ASCII: ~17 digits + separator
    const std::size_t index = binary_ ? 4 : 8;
    std::size_t connectivity = 2 * mesh_.corners.size();
    for (const auto& b : mesh_.blocks) connectivity += b.size() * (b.stride() + 1);
    std::size_t size = 1024 + 3 * mesh_.node_count() * value + connectivity * index + 2 * cell_count() * index +
                       mesh_.node_count() * index;
    for (const auto& a : mesh_.cell_data) size += (cell_count() * a.components) * value + 64;
    for (const auto& a : mesh_.point_data) size += a.values.size() * value + 64;
    return size;
  }

  std::size_t cell_count() const { return mesh_.element_count() + mesh_.corners.size(); }

  void write_cells() {
    std::size_t size = 2 * mesh_.corners.size();
    for (const auto& b : mesh_.blocks) size += b.size() * (b.stride() + 1);
    out_ += "CELLS ";
    text(static_cast<std::int64_t>(cell_count()));
    out_ += ' ';
    text(static_cast<std::int64_t>(size));
    out_ += '\n';
    for (const auto& b : mesh_.blocks)
      for (std::size_t e = 0; e < b.size(); ++e) {
        const Index* nodes = b.element(e);
        int32(b.stride(), ' ');
        for (int j = 0; j < b.stride(); ++j) int32(nodes[j], j + 1 == b.stride() ? '\n' : ' ');
      }
    for (Index c : mesh_.corners) {
      int32(1, ' ');
      int32(c, '\n');
    }
    end_block();
    out_ += "CELL_TYPES ";
    text(static_cast<std::int64_t>(cell_count()));
    out_ += '\n';
    for (const auto& b : mesh_.blocks)
      for (std::size_t e = 0; e < b.size(); ++e) int32(vtk_cell_type(b.type), '\n');
    for (std::size_t c = 0; c < mesh_.corners.size(); ++c) int32(kVtkVertex, '\n');
    end_block();
  }

  static bool fits_int32(const DataArray& a) {
    if (!a.integer) return false;
    for (double v : a.values)
      if (!(v == std::floor(v)) || v < std::numeric_limits<std::int32_t>::min() ||
          v > std::numeric_limits<std::int32_t>::max())
        return false;
    return true;
  }

  void write_ref_scalars(const std::vector<Ref>& refs) {
    out_ += "SCALARS medit:ref int 1\nLOOKUP_TABLE default\n";
    for (Ref r : refs) int32(r, '\n');
    end_block();
  }

  // `padding` tuples of zeros follow the array's own (the corners' cells).
  void write_field(const std::vector<DataArray>& arrays, std::size_t tuples, std::size_t padding) {
    std::size_t count = 0;
    for (const auto& a : arrays)
      if (a.name != "medit:ref") ++count;
    if (count == 0) return;
    out_ += "FIELD FieldData ";
    text(static_cast<std::int64_t>(count));
    out_ += '\n';
    for (const auto& a : arrays) {
      if (a.name == "medit:ref") continue;
      const std::size_t k = static_cast<std::size_t>(a.components);
      if (a.values.size() != tuples * k) throw_internal("data array '" + a.name + "' has the wrong length");
      const bool as_int = fits_int32(a);
      out_ += vtk_encode_name(a.name);
      out_ += ' ';
      text(static_cast<std::int64_t>(k));
      out_ += ' ';
      text(static_cast<std::int64_t>(tuples + padding));
      out_ += as_int ? " int\n" : " double\n";
      for (std::size_t i = 0; i < (tuples + padding) * k; ++i) {
        double v = i < a.values.size() ? a.values[i] : 0.0;
        char sep = (i + 1) % k == 0 ? '\n' : ' ';
        if (as_int) int32(static_cast<std::int64_t>(v), sep);
        else float64(v, sep);
      }
      end_block();
    }
  }

  void write_cell_data() {
    if (cell_count() == 0) return;
    out_ += "CELL_DATA ";
    text(static_cast<std::int64_t>(cell_count()));
    out_ += '\n';
    std::vector<Ref> refs;
    refs.reserve(cell_count());
    for (const auto& b : mesh_.blocks) refs.insert(refs.end(), b.refs.begin(), b.refs.end());
    // A corner's VTK_VERTEX cell carries its model vertex id, the node's ref.
    for (Index c : mesh_.corners) refs.push_back(mesh_.node_refs[c]);
    write_ref_scalars(refs);
    write_field(mesh_.cell_data, mesh_.element_count(), mesh_.corners.size());
  }

  void write_point_data() {
    if (mesh_.node_count() == 0) return;
    out_ += "POINT_DATA ";
    text(static_cast<std::int64_t>(mesh_.node_count()));
    out_ += '\n';
    write_ref_scalars(mesh_.node_refs);
    write_field(mesh_.point_data, mesh_.node_count(), 0);
  }

  const Mesh& mesh_;
  bool binary_;
  std::string out_;
};

}  // namespace

std::string vtk_legacy_bytes(const Mesh& mesh, const WriteOptions& options) {
  return VtkWriter(mesh, options.vtk_binary).bytes();
}

}  // namespace pam
