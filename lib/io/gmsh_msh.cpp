// Placeholder while the reader is being written: replaced by its owner.
#include "core/error.h"
#include "io/mesh_io.h"
namespace pam {
Mesh read_gmsh_msh(const std::string&, const std::string& path, std::vector<std::string>*) { throw_bad_input("cannot read mesh", path, 0, "MSH reader missing"); }
}
