#pragma once
// Command-line plumbing shared by every pam tool: the common flags of
// ARCHITECTURE §3, the one-line error format and the exit codes of §4.
// The library never prints; this is the only place that does.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/mesh_io.h"

namespace pam::cli {

enum ExitCode : int { kDone = 0, kCheckFailed = 1, kUsage = 2, kBadInput = 3, kInternal = 4 };

struct CommonOptions {
  std::vector<std::string> inputs;  // -i/--input (repeatable where the tool allows) or positional
  std::string output;               // -o/--output
  std::string format;               // -f/--format: output format override
  std::string input_format;         // --input-format
  std::string model;                // --model
  std::string json;                 // --json FILE|-
  bool quiet = false;
  bool verbose = false;
  bool progress = false;
  bool print_options = false;
  bool vtk_binary = false;          // --vtk-binary: .vtk output as VTK legacy BINARY (WriteOptions::vtk_binary)

  const std::string& input() const { return inputs.front(); }
};

struct CommonFlags {
  bool output = true;       // tool takes -o
  bool model = true;        // tool takes --model
  bool many_inputs = false; // -i may repeat
  bool input_required = true; // false: the tool checks itself (e.g. quality --list-metrics needs no input)
};

void add_common_flags(CLI::App& app, CommonOptions& options, CommonFlags which = {});

// Checks for numeric options that refuse NaN and infinity: CLI11's
// PositiveNumber and Range let NaN through (every comparison with it is
// false), so `--size nan` ran as if no size was given. Their messages name
// the bound ("must be a positive number, got nan") instead of CLI11's
// "not in range 0.000000 to 1797693...".
CLI::Validator positive_number();
CLI::Validator non_negative_number();
CLI::Validator number_in(double lo, double hi);
CLI::Validator number_above(double lo);

// --threads N (default: the machine's cores) for a tool whose result does
// not depend on N; `what` says which part runs on them.
void add_threads_flag(CLI::App& app, int& threads, const std::string& what);

// Messages on stderr, prefixed with the tool's name.
class Log {
 public:
  Log(std::string tool, const CommonOptions& options) : tool_(std::move(tool)), options_(options) {}
  void info(const std::string& msg) const;     // hidden by -q
  void verbose(const std::string& msg) const;  // shown with -v
  void warn(const std::string& msg) const;     // hidden by -q
  void progress(const std::string& msg) const; // shown with --progress
  void error(const std::string& msg) const;    // always
  const std::string& tool() const { return tool_; }

 private:
  std::string tool_;
  const CommonOptions& options_;
};

// True, with "MESSAGE (run 'TOOL --help' for usage)" logged, when no -o was
// given: the usage error (exit 2) of every tool that writes an output.
bool missing_output(const Log& log, const CommonOptions& options, const std::string& message);

// What the stage's library says is bad input without naming a file (a
// size map of the wrong length, a mesh the stage cannot edit) names the
// input mesh: runs f() and rethrows such an error as "WHAT 'INPUT': why".
template <class F>
auto naming_input(const std::string& what, const std::string& input, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error& e) {
    if (e.path().empty() && e.kind() == ErrorKind::BadInput) throw Error(e.kind(), what, input, 0, e.why());
    throw;
  }
}

// How a --lineage FILE is written: a .vtk one as the output mesh is
// (--vtk-binary), JSON otherwise.
WriteOptions lineage_write_options(const CommonOptions& options);

// Parses argv into `app`, then runs `body`. CLI11 errors give exit 2 (help
// and --version give 0); pam::Error gives "tool: error: ..." and 3 (bad input,
// I/O) or 4 (internal); any other exception is an internal error (4).
int run(const std::string& tool, CLI::App& app, int argc, char** argv, const CommonOptions& options,
        const std::function<int()>& body);

}  // namespace pam::cli
