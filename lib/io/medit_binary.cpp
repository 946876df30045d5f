// Placeholder while the reader is being written: replaced by its owner.
#include "core/error.h"
#include "io/mesh_io.h"
namespace pam {
Mesh read_medit_binary(const std::string&, const std::string& path, std::vector<std::string>*) { throw_bad_input("cannot read mesh", path, 0, "meshb reader missing"); }
std::string medit_binary_bytes(const Mesh&, const WriteOptions&) { throw_internal("meshb writer missing"); }
}
