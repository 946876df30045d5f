// Times loading and querying a design model, phase by phase:
//   bench_model MODEL [PROJECTIONS=100000] [REPEAT=3]
// A compiled MODEL (.pamodel) is timed as a tool loads it: the first load
// in the process (load_compiled_first), then best of REPEAT (load_compiled),
// then the first projection onto every edge and face.
// Prints one JSON object per line on stdout:
//   {"phase":"read_mesh", "wall_s":..., "cpu_s":..., ...}
// Phases: read_mesh (MSH reader), from_mesh (hierarchy, polylines, face
// triangles), first_projection (the first query onto every edge and face,
// which builds their AABB trees), projections (PROJECTIONS queries onto
// entities picked in turn, at points scattered around the geometry), and the
// sizes vtcopy measures (edge length, face area, face width), then the
// compiled form: its bytes (compiled) and a model from them (from_compiled).
// read_mesh, from_mesh, load and from_compiled are best of REPEAT runs; the query phases run once on a fresh
// model, because their first run is the one a tool pays for.
// The command that produced the figures is in bench/model/README.md.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "model/design_model.h"

namespace {

struct Timing {
  double wall = 1e300, cpu = 1e300;
};

Timing best_of(int repeat, const std::function<void()>& run) {
  Timing best;
  for (int r = 0; r < repeat; ++r) {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    run();
    const std::clock_t c1 = std::clock();
    const auto w1 = std::chrono::steady_clock::now();
    best.wall = std::min(best.wall, std::chrono::duration<double>(w1 - w0).count());
    best.cpu = std::min(best.cpu, static_cast<double>(c1 - c0) / CLOCKS_PER_SEC);
  }
  return best;
}

void print(const char* phase, Timing t, const std::string& extra) {
  std::printf("{\"phase\":\"%s\",\"wall_s\":%.6f,\"cpu_s\":%.6f%s%s}\n", phase, t.wall, t.cpu,
              extra.empty() ? "" : ",", extra.c_str());
}

// A fixed-seed linear congruential sequence in [0,1): the same points on
// every run and every platform.
struct Lcg {
  std::uint64_t s = 12345;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_model MODEL [PROJECTIONS=100000] [REPEAT=3]\n");
    return 2;
  }
  const std::string path = argv[1];
  const long projections = argc > 2 ? std::atol(argv[2]) : 100000;
  const int repeat = argc > 3 ? std::atoi(argv[3]) : 3;
  if (projections < 0 || repeat < 1) {
    std::fprintf(stderr, "usage: bench_model MODEL [PROJECTIONS>=0] [REPEAT>=1]\n");
    return 2;
  }
  try {
    if (pam::is_compiled_model_path(path)) {
      // A compiled model: its load as a tool pays it (the first in a fresh
      // process: fresh pages, the file's pages mapped), then warm, and the
      // first projection onto every entity (its trees come built).
      Timing cold = best_of(1, [&] { pam::DesignModel m = pam::DesignModel::load(path); });
      print("load_compiled_first", cold, "");
      Timing warm = best_of(repeat, [&] { pam::DesignModel m = pam::DesignModel::load(path); });
      print("load_compiled", warm, "");
      const pam::DesignModel model = pam::DesignModel::load(path);
      double checksum = 0;
      Timing first = best_of(1, [&] {
        for (int d = 1; d <= 2; ++d)
          for (int id : model.ids(d)) checksum += model.project({d, id}, model.bounding_box().min).distance;
      });
      print("first_projection", first, "\"checksum\":" + std::to_string(checksum));
      return 0;
    }
    pam::Mesh mesh;
    Timing read = best_of(repeat, [&] { mesh = pam::read_mesh(path); });
    print("read_mesh", read,
          "\"nodes\":" + std::to_string(mesh.node_count()) + ",\"elements\":" + std::to_string(mesh.element_count()));

    Timing build = best_of(repeat, [&] { pam::DesignModel m = pam::DesignModel::from_mesh(mesh, path); });
    pam::DesignModel model = pam::DesignModel::from_mesh(mesh, path);
    std::string counts;
    for (int d = 0; d <= 3; ++d) counts += (d ? "," : "") + std::string("\"dim") + std::to_string(d) + "\":" +
                                           std::to_string(model.ids(d).size());
    print("from_mesh", build, counts);

    std::vector<pam::EntityKey> entities;
    for (int d = 1; d <= 2; ++d)
      for (int id : model.ids(d)) entities.push_back({d, id});
    const pam::BoundingBox& box = model.bounding_box();
    auto scattered = [&](Lcg& rng) {
      pam::Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = box.min[k] + (box.max[k] - box.min[k]) * (1.2 * rng.next() - 0.1);
      return p;
    };
    double checksum = 0;
    Lcg rng;
    Timing first = best_of(1, [&] {
      for (const auto& e : entities) checksum += model.project(e, scattered(rng)).distance;
    });
    print("first_projection", first, "\"entities\":" + std::to_string(entities.size()));

    Timing many = best_of(1, [&] {
      for (long i = 0; i < projections && !entities.empty(); ++i)
        checksum += model.project(entities[static_cast<std::size_t>(i) % entities.size()], scattered(rng)).distance;
    });
    print("projections", many, "\"count\":" + std::to_string(projections));

    Timing sizes = best_of(1, [&] {
      for (int id : model.ids(1)) checksum += model.edge_length(id);
      for (int id : model.ids(2)) checksum += model.face_area(id) + model.face_width(id);
    });
    print("sizes", sizes, "\"checksum\":" + std::to_string(checksum));

    Timing load = best_of(repeat, [&] { pam::DesignModel m = pam::DesignModel::load(path); });
    print("load", load, "");

    // The compiled form (compile-model): writing its bytes (the trees are
    // built by now, the walk adjacency is not), and a model from them.
    std::string bytes;
    Timing compile = best_of(1, [&] { bytes = model.compiled(); });
    print("compiled", compile, "\"bytes\":" + std::to_string(bytes.size()));
    Timing from_compiled = best_of(repeat, [&] { pam::DesignModel m = pam::DesignModel::from_compiled(bytes, path); });
    print("from_compiled", from_compiled, "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_model: %s\n", e.what());
    return 3;
  }
  return 0;
}
