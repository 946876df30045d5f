#include "io/medit_sol_fields.h"

#include <charconv>

#include "core/error.h"
#include "core/file_bytes.h"
#include "io/text_scanner.h"
#include "io/vtk_msh_cursor.h"

namespace pam {

namespace {

constexpr const char* kWhat = "cannot read solution";

bool is_solution_keyword(std::string_view kw) { return kw.starts_with("SolAt") || kw.starts_with("HOSolAt"); }

}  // namespace

int sol_components(SolFieldType type, int dimension) {
  switch (type) {
    case SolFieldType::Scalar: return 1;
    case SolFieldType::Vector: return dimension;
    case SolFieldType::SymmetricTensor: return dimension * (dimension + 1) / 2;
  }
  return 0;
}

SolFields read_medit_sol_fields(const std::string& path, std::int64_t expected_vertices) {
  if (path.ends_with(".solb"))
    throw_bad_input(kWhat, path, 0, "binary .solb files are not read; give the ASCII .sol (MMG and medit write both)");
  const FileView file(path);
  return parse_medit_sol_fields(file.bytes(), path, expected_vertices);
}

SolFields parse_medit_sol_fields(std::string_view bytes, const std::string& path, std::int64_t expected_vertices) {
  TextScanner s(bytes, path, kWhat);
  s.set_comment_char('#');
  if (s.at_end()) s.fail("empty file (no MeshVersionFormatted)");
  const std::string_view first = s.next_token();
  if (first != "MeshVersionFormatted")
    s.fail("expected 'MeshVersionFormatted' at the start of a .sol file, found '" + printable_token(first) + "'");
  s.next_int_in(1, 4, "MeshVersionFormatted");
  SolFields out;
  bool have_dimension = false, have_values = false, ended = false;
  while (!s.at_end()) {
    const std::string_view kw = s.next_token();
    if (kw == "End") {
      ended = true;
      break;
    }
    if (kw == "Dimension") {
      out.dimension = static_cast<int>(s.next_int_in(2, 3, "Dimension"));
      have_dimension = true;
    } else if (kw == "SolAtVertices") {
      if (!have_dimension) s.fail("SolAtVertices before Dimension");
      if (have_values) s.fail("SolAtVertices given twice");
      const std::int64_t count = s.next_int("the number of vertices");
      const std::int64_t count_line = s.line();
      if (count < 0) s.fail("negative vertex count " + std::to_string(count));
      if (expected_vertices >= 0 && count != expected_vertices)
        throw_bad_input(kWhat, path, count_line,
                        "SolAtVertices has " + std::to_string(count) + " vertices; the mesh has " +
                            std::to_string(expected_vertices) + " nodes");
      const std::int64_t nfields = s.next_int_in(1, 1000, "the number of solution fields");
      int per_vertex = 0;
      for (std::int64_t f = 0; f < nfields; ++f) {
        const std::int64_t type = s.next_int("a solution type");
        if (type < 1 || type > 3)
          s.fail("solution type " + std::to_string(type) +
                 (type == 4 ? " (a full tensor)" : "") + "; scalars (1), vectors (2) and symmetric tensors (3) are read");
        const auto t = static_cast<SolFieldType>(type);
        out.types.push_back(t);
        DataArray a;
        a.name = "sol:" + std::to_string(f + 1);
        a.components = sol_components(t, out.dimension);
        per_vertex += a.components;
        out.fields.push_back(std::move(a));
      }
      check_count_fits(count, 2 * static_cast<std::size_t>(per_vertex), s.remaining_bytes(), path, count_line,
                       "vertex", kWhat);
      for (DataArray& a : out.fields) a.values.resize(static_cast<std::size_t>(count) * static_cast<std::size_t>(a.components));
      for (std::int64_t v = 0; v < count; ++v)
        for (DataArray& a : out.fields)
          for (int c = 0; c < a.components; ++c)
            a.values[static_cast<std::size_t>(v) * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(c)] =
                s.next_double("a vertex value");
      out.vertices = count;
      have_values = true;
    } else if (is_solution_keyword(kw)) {
      s.fail("'" + printable_token(kw) + "': only SolAtVertices (values per vertex) is read");
    } else {
      s.fail("unknown keyword '" + printable_token(kw) + "' in a .sol file");
    }
  }
  if (!have_values) s.fail(ended ? "no SolAtVertices before End" : "no SolAtVertices (truncated file?)");
  return out;
}

SolFieldType sol_type_for(const DataArray& a, int dimension) {
  if (a.components == 1) return SolFieldType::Scalar;
  if (a.components == dimension) return SolFieldType::Vector;
  if (a.components == dimension * (dimension + 1) / 2) return SolFieldType::SymmetricTensor;
  throw_bad_input("cannot write solution", "", 0,
                  "point array '" + printable_token(a.name) + "' has " + std::to_string(a.components) +
                      " components: a .sol field is a scalar, a vector (" + std::to_string(dimension) +
                      ") or a symmetric tensor (" + std::to_string(dimension * (dimension + 1) / 2) + ")");
}

std::string medit_sol_fields_text(int dimension, std::int64_t vertices, std::span<const DataArray> fields) {
  std::string text = "MeshVersionFormatted 2\n\nDimension " + std::to_string(dimension) + "\n\nSolAtVertices\n" +
                     std::to_string(vertices) + "\n" + std::to_string(fields.size());
  int per_vertex = 0;
  for (const DataArray& a : fields) {
    text += ' ';
    text += std::to_string(static_cast<int>(sol_type_for(a, dimension)));
    per_vertex += a.components;
  }
  text += '\n';
  text.reserve(text.size() + static_cast<std::size_t>(vertices) * static_cast<std::size_t>(per_vertex) * 24 + 8);
  char buf[32];
  for (std::int64_t v = 0; v < vertices; ++v) {
    bool first = true;
    for (const DataArray& a : fields)
      for (int c = 0; c < a.components; ++c) {
        if (!first) text += ' ';
        first = false;
        const auto r = std::to_chars(
            buf, buf + sizeof buf,
            a.values[static_cast<std::size_t>(v) * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(c)]);
        text.append(buf, r.ptr);
      }
    text += '\n';
  }
  text += "\nEnd\n";
  return text;
}

}  // namespace pam
