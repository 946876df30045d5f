#include "common/number_text.h"

#include <cstdio>

namespace pam::cli {

std::string number_text(double value, int significant_digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, value);
  return buf;
}

}  // namespace pam::cli
