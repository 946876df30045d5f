#pragma once
// Reading and writing meshes in the formats users already have; the format
// follows the file's extension unless overridden (-f).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_bytes.h"
#include "core/output_set.h"
#include "mesh/mesh.h"

namespace pam {

enum class MeshFormat { MeditAscii, MeditBinary, Vtk, Msh };

// "mesh", "meshb", "vtk", "msh"
const char* format_name(MeshFormat f);
// Accepts the names above; nullopt otherwise.
std::optional<MeshFormat> format_from_name(const std::string& name);
// From the extension of `path`, or from `override_name` when it is not empty.
// Throws BadInput: "unknown format 'stl'; expected one of: mesh, meshb, vtk, msh".
MeshFormat format_for_path(const std::string& path, const std::string& override_name = "");

struct ReadOptions {
  std::string format;  // empty: by extension
  // Whether to look for an element listed twice (two elements with the same
  // nodes), which no later check would see. A mesh read only to be compared
  // with (the old mesh a smoothing's region starts from, the mesh a figures
  // file describes, a lineage's two ends) can skip it: there an element
  // listed twice changes no answer, and the search is a pass over every
  // element, a large share of reading a big mesh (docs/pipeline.md, "Meshes
  // read to compare with"; a size source is not one of them). Every other
  // check is made either way.
  bool check_repeated_elements = true;
  // Threads the checks may use (the search for an element listed twice);
  // the same answers for any count.
  int threads = 1;
};

struct WriteOptions {
  std::string format;       // empty: by extension
  bool vtk_binary = false;  // VTK legacy BINARY instead of ASCII
  // MEDIT: 1 (float32 coordinates in .meshb), 2 (float64, 32-bit offsets),
  // 3 (64-bit offsets), 4 (64-bit integers). ASCII .mesh writes "MeshVersionFormatted 2"
  // unless 1 is asked for.
  int medit_version = 2;
};

// Throws pam::Error (BadInput or Io) naming the file and line or byte offset.
// Warnings (skipped keywords, ...) are appended to *warnings when given.
Mesh read_mesh(const std::string& path, const ReadOptions& options = {},
               std::vector<std::string>* warnings = nullptr);

// Writes atomically (temporary file + rename).
void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options = {});
// Writes the mesh into its temporary file in `outputs`, renamed into place
// with the tool's other outputs by outputs.commit() ("-": standard output).
void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options, OutputSet& outputs);

// Writes the mesh in format f into `file`, leaving the commit to the caller
// (write_mesh is this and commit()), so a caller can write while it
// computes what decides whether the file is kept. Throws BadInput for MSH.
void write_mesh_to(const Mesh& mesh, MeshFormat f, const WriteOptions& options, AtomicFile& file);

// Whether the format stores per-element data arrays (VTK's CELL_DATA, MSH's
// $ElementData): MEDIT does not, so what is written there does not depend
// on them.
bool stores_cell_data(MeshFormat f);

// Per-format entry points (used by read_mesh/write_mesh and by tests); the
// three-argument ones check for repeated elements on one thread, the others
// as `options` say.
Mesh read_medit_ascii(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings);
Mesh read_medit_ascii(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings,
                      const ReadOptions& options);
Mesh read_medit_binary(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings);
Mesh read_medit_binary(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings,
                       const ReadOptions& options);
Mesh read_vtk_legacy(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings);
Mesh read_vtk_legacy(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings,
                     const ReadOptions& options);
Mesh read_gmsh_msh(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings);
Mesh read_gmsh_msh(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings,
                   const ReadOptions& options);

// Each returns the file's content; write_mesh writes it atomically.
std::string medit_ascii_bytes(const Mesh& mesh, const WriteOptions& options);
// The same text, written to `file` a megabyte at a time.
void write_medit_ascii(const Mesh& mesh, const WriteOptions& options, AtomicFile& file);
std::string medit_binary_bytes(const Mesh& mesh, const WriteOptions& options);
std::string vtk_legacy_bytes(const Mesh& mesh, const WriteOptions& options);

// Checks a mesh a reader produced: node indices in range, refs arrays of the
// right length, finite coordinates, data arrays of the right length. Throws
// BadInput naming `path` (line 0) otherwise. Every reader calls it last.
// With options.check_repeated_elements, also no two elements of a type with
// the same nodes (on options.threads threads).
void check_read_mesh(const Mesh& mesh, const std::string& path, const ReadOptions& options = {});

}  // namespace pam
