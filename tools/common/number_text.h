#pragma once
// A number in a message, with the precision every tool prints it with: one
// function, so that the same figure reads the same in every tool's log.

#include <string>

namespace pam::cli {

// `value` as printf's "%.<significant_digits>g": 4 digits in the tools'
// summaries ("worst 0.1234 -> 0.5678"); 6 (printf's %g, and what a C++
// stream prints) where a bound or a size is restated as given.
std::string number_text(double value, int significant_digits = 4);

}  // namespace pam::cli
