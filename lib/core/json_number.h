#pragma once
// A double as JSON text, the bytes nlohmann's dump() gives it (the
// shortest text that reads back as the same double; "null" where it is not
// finite), for the long arrays the tools write by hand: a JSON tree of a
// few hundred thousand numbers costs more to build than to print.

#include <string>

namespace pam {

void append_json_number(std::string& out, double value);

}  // namespace pam
