#include "core/json_number.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace pam {

void append_json_number(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  // nlohmann's own conversion, the one its serializer calls for a double.
  // It is in its detail namespace, but it is the way to the same bytes:
  // std::to_chars, for one, writes 1.0 as "1" where dump() writes "1.0".
  // The unit test holds the two against each other.
  char buf[64];
  const char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, static_cast<std::size_t>(end - buf));
}

}  // namespace pam
