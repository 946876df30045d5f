// Times pam's readers and writers on one mesh, in every format:
//   bench_io MESH [REPEATS] [WORKDIR]
// For each of .mesh, .meshb, .vtk (ASCII), .vtk (BINARY): writes MESH in that
// format into WORKDIR, then reads it back REPEATS times and writes it REPEATS
// times, and prints one JSON object per line on stdout:
//   {"format":..., "bytes":..., "read_s":median, "write_s":median,
//    "read_MBps":..., "write_MBps":...}
// Each read checks the mesh as the tools' reads do, on every core (their
// --threads default).
// The comparison with meshio and gmsh is bench/io/run, which calls this.

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "io/mesh_io.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

long long file_size(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? static_cast<long long>(st.st_size) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_io MESH [REPEATS] [WORKDIR]\n");
    return 2;
  }
  const std::string input = argv[1];
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const std::string dir = argc > 3 ? argv[3] : ".";
  try {
    pam::Mesh mesh = pam::read_mesh(input);
    pam::ReadOptions read_options;
    read_options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    struct Case {
      const char* label;
      const char* ext;
      bool vtk_binary;
    };
    const Case cases[] = {{"mesh", "mesh", false}, {"meshb", "meshb", false}, {"vtk-ascii", "vtk", false},
                          {"vtk-binary", "vtk", true}};
    for (const Case& c : cases) {
      pam::WriteOptions wo;
      wo.vtk_binary = c.vtk_binary;
      const std::string path = dir + "/bench_io." + c.label + "." + c.ext;
      pam::write_mesh(mesh, path, wo);
      std::vector<double> reads, writes;
      for (int r = 0; r < repeats; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        pam::Mesh m = pam::read_mesh(path, read_options);
        reads.push_back(seconds_since(t0));
        if (m.node_count() != mesh.node_count()) {
          std::fprintf(stderr, "bench_io: %s: node count changed on read\n", path.c_str());
          return 4;
        }
        t0 = std::chrono::steady_clock::now();
        pam::write_mesh(m, path, wo);
        writes.push_back(seconds_since(t0));
      }
      const double mb = static_cast<double>(file_size(path)) / 1e6;
      const double rs = median(reads), ws = median(writes);
      std::printf(
          "{\"format\":\"%s\",\"bytes\":%lld,\"nodes\":%zu,\"elements\":%zu,\"read_s\":%.4f,\"write_s\":%.4f,"
          "\"read_MBps\":%.1f,\"write_MBps\":%.1f}\n",
          c.label, file_size(path), mesh.node_count(), mesh.element_count(), rs, ws, mb / rs, mb / ws);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_io: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
