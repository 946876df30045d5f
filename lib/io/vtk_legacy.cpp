// Placeholder while the reader is being written: replaced by its owner.
#include "core/error.h"
#include "io/mesh_io.h"
namespace pam {
Mesh read_vtk_legacy(const std::string&, const std::string& path, std::vector<std::string>*) { throw_bad_input("cannot read mesh", path, 0, "VTK reader missing"); }
std::string vtk_legacy_bytes(const Mesh&, const WriteOptions&) { throw_internal("VTK writer missing"); }
}
