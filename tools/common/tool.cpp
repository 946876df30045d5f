#include "common/tool.h"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <new>
#include <thread>

#include "common/number_text.h"
#include "core/error.h"

#ifndef PAM_VERSION
#define PAM_VERSION "0.1.0"
#endif

namespace pam::cli {

namespace {

// The value of an option as a finite double, or an error message.
std::string finite_number(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return "must be a number, got '" + text + "'";
  if (!std::isfinite(value)) return "must be a finite number, got " + text;
  return "";
}

// A check named `name` that takes finite numbers for which `ok` holds;
// `bound` completes "must be ..." for the others.
CLI::Validator finite_number_that(std::function<bool(double)> ok, const std::string& bound, const std::string& name) {
  return CLI::Validator(
      [ok = std::move(ok), bound](std::string& text) {
        double v = 0;
        const std::string bad = finite_number(text, v);
        if (!bad.empty()) return bad;
        return ok(v) ? std::string() : "must be " + bound + ", got " + text;
      },
      name);
}

}  // namespace

CLI::Validator positive_number() {
  return finite_number_that([](double v) { return v > 0; }, "a positive number", "POSITIVE");
}

CLI::Validator non_negative_number() {
  return finite_number_that([](double v) { return v >= 0; }, "zero or more", "NONNEGATIVE");
}

CLI::Validator number_in(double lo, double hi) {
  return finite_number_that([lo, hi](double v) { return v >= lo && v <= hi; },
                            "in [" + number_text(lo, 6) + ", " + number_text(hi, 6) + "]",
                            "[" + number_text(lo, 6) + " - " + number_text(hi, 6) + "]");
}

CLI::Validator number_above(double lo) {
  return finite_number_that([lo](double v) { return v > lo; }, "above " + number_text(lo, 6),
                            "> " + number_text(lo, 6));
}

void add_threads_flag(CLI::App& app, int& threads, const std::string& what) {
  threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  app.add_option("--threads", threads,
                 "threads for " + what + " (default: the machine's cores); the result is the same for any count")
      ->capture_default_str()
      ->check(positive_number());
}

void add_common_flags(CLI::App& app, CommonOptions& o, CommonFlags which) {
  auto* in = app.add_option("-i,--input", o.inputs, which.many_inputs ? "input mesh (repeat to compare)" : "input mesh");
  if (!which.many_inputs) in->expected(1);
  if (which.input_required) in->required();
  if (which.output) app.add_option("-o,--output", o.output, "output file; its extension picks the format");
  if (which.output)
    app.add_flag("--vtk-binary", o.vtk_binary, "write a .vtk output as VTK legacy BINARY (big-endian) instead of ASCII");
  app.add_option("-f,--format", o.format, "output format: mesh, meshb, vtk (default: by extension)");
  app.add_option("--input-format", o.input_format, "input format: mesh, meshb, vtk, msh (default: by extension)");
  if (which.model) app.add_option("--model", o.model, "design model (geometry mesh)");
  app.add_option("--json", o.json, "write the JSON report to FILE ('-' for stdout)");
  app.add_flag("-q,--quiet", o.quiet, "print only errors");
  app.add_flag("-v,--verbose", o.verbose, "print more");
  app.add_flag("--progress", o.progress, "show progress on stderr");
  app.add_flag("--print-options", o.print_options, "print the options in effect (with defaults) and exit");
  app.set_version_flag("--version", std::string("pam ") + PAM_VERSION);
}

bool missing_output(const Log& log, const CommonOptions& options, const std::string& message) {
  if (!options.output.empty()) return false;
  log.error(message + " (run '" + log.tool() + " --help' for usage)");
  return true;
}

void Log::info(const std::string& msg) const {
  if (!options_.quiet) std::fprintf(stderr, "%s: %s\n", tool_.c_str(), msg.c_str());
}
void Log::verbose(const std::string& msg) const {
  if (options_.verbose && !options_.quiet) std::fprintf(stderr, "%s: %s\n", tool_.c_str(), msg.c_str());
}
void Log::warn(const std::string& msg) const {
  if (!options_.quiet) std::fprintf(stderr, "%s: warning: %s\n", tool_.c_str(), msg.c_str());
}
void Log::progress(const std::string& msg) const {
  if (options_.progress) std::fprintf(stderr, "%s: %s\n", tool_.c_str(), msg.c_str());
}
void Log::error(const std::string& msg) const { std::fprintf(stderr, "%s: error: %s\n", tool_.c_str(), msg.c_str()); }

namespace {

// A tool builds and drops arrays of a few to a few hundred MB (meshes, trees,
// per-element metrics). glibc gives any block over its mmap threshold (128 kB
// at first) fresh pages from the kernel and returns them on free, so every
// such array, and every growth of a vector, is paid again in page faults and
// zeroing, a large share of a big run (docs/pipeline.md). With the threshold
// at its ceiling (32 MB) and no trimming, freed memory stays in the heap for
// the next array. The heap also grows 64 MB at a time instead of by what each
// request needs: under transparent huge pages (glibc.malloc.hugetlb=1, as
// scripts/adapt.mk runs the tools) the kernel backs only a 2 MB range lying
// wholly inside the heap with a huge page, so a heap grown in small steps
// had its every new edge on 4 kB pages. Set here, once main runs, it cuts
// the pipeline's page faults; the heap the C++ runtime made before main
// stays on small pages, which adapt.mk's tunable also covers, cutting them
// further (docs/pipeline.md). Untouched padding costs address space only.
// The tool's results do not depend on any of it. Settings the caller made
// through GLIBC_TUNABLES are left as they are.
void keep_freed_memory() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const auto set_by_caller = [&](const char* name) { return tunables && std::strstr(tunables, name); };
  if (!set_by_caller("glibc.malloc.mmap_threshold")) mallopt(M_MMAP_THRESHOLD, 32 << 20);
  if (!set_by_caller("glibc.malloc.trim_threshold")) mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  if (!set_by_caller("glibc.malloc.top_pad")) mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace

int run(const std::string& tool, CLI::App& app, int argc, char** argv, const CommonOptions& options,
        const std::function<int()>& body) {
  keep_freed_memory();
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool.c_str(), e.what());
    std::fprintf(stderr, "%s: run '%s --help' for usage\n", tool.c_str(), tool.c_str());
    return kUsage;
  }
  if (options.print_options) {
    std::cout << app.config_to_str(true, true);
    return kDone;
  }
  try {
    return body();
  } catch (const pam::Error& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool.c_str(), e.what());
    return e.kind() == ErrorKind::Internal ? kInternal : kBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory\n", tool.c_str());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: internal error: %s (please report this)\n", tool.c_str(), e.what());
    return kInternal;
  }
}

WriteOptions lineage_write_options(const CommonOptions& options) {
  WriteOptions w;
  w.vtk_binary = options.vtk_binary;
  return w;
}

}  // namespace pam::cli
