// Times the derived topology of a structured tet grid of about a million
// tets (55^3 cubes, six Kuhn tets each): node-to-element CSR, unique edges,
// unique faces with boundary faces. Prints one line per phase, best of
// --repeat runs, so the figure is the build cost and not the first-touch
// page faults of a cold allocator.
//
//   bench_topology [cubes_per_side=55] [repeat=3] [shuffled]
//
// "shuffled" renumbers the nodes and reorders the tets at random first: the
// worst case for memory locality (a mesher's output lies in between).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>

#include "../../tests/unit/mesh/generated_meshes_test_support.h"
#include "mesh/topology.h"

namespace {

// Best wall-clock and best process-CPU seconds over `repeat` runs. CPU time
// is reported too because the machine may be shared: it is the better
// figure when other jobs compete for the cores.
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

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 55;
  const int repeat = argc > 2 ? std::atoi(argv[2]) : 3;
  const bool shuffle = argc > 3 && std::string(argv[3]) == "shuffled";
  if (n < 1 || repeat < 1 || (argc > 3 && !shuffle)) {
    std::fprintf(stderr, "usage: bench_topology [cubes_per_side>=1] [repeat>=1] [shuffled]\n");
    return 2;
  }
  pam::Mesh mesh = pam::test::tet_grid(n, n, n, {.boundary = false, .edges = false, .corners = false});
  if (shuffle) mesh = pam::test::shuffled(mesh);
  const pam::Index nodes = static_cast<pam::Index>(mesh.node_count());
  const pam::ElementSet tets = pam::volume_elements(mesh);

  pam::Index n2e_size = 0, edge_count = 0, face_count = 0, boundary_count = 0;
  const Timing t_n2e = best_of(repeat, [&] { n2e_size = static_cast<pam::Index>(pam::nodes2elements(tets, nodes).values.size()); });
  const Timing t_edges = best_of(repeat, [&] { edge_count = pam::unique_edges(tets, nodes).size(); });
  pam::Index edge_node_pairs = 0;
  const Timing t_edge_nodes =
      best_of(repeat, [&] { edge_node_pairs = static_cast<pam::Index>(pam::unique_edge_nodes(tets, nodes).size() / 2); });
  const Timing t_faces = best_of(repeat, [&] {
    const pam::Faces f = pam::unique_faces(tets, nodes);
    face_count = f.size();
    boundary_count = static_cast<pam::Index>(f.boundary_faces().size());
  });
  std::printf("tets %d nodes %d%s (wall / cpu seconds, best of %d)\n", tets.size(), nodes,
              shuffle ? " shuffled" : "", repeat);
  std::printf("nodes2elements  %6.3f / %6.3f  (%d entries)\n", t_n2e.wall, t_n2e.cpu, n2e_size);
  std::printf("unique_edges    %6.3f / %6.3f  (%d edges)\n", t_edges.wall, t_edges.cpu, edge_count);
  std::printf("unique_edge_nodes %4.3f / %6.3f  (%d edges; the pairs alone, for the density gate and coarsen)\n",
              t_edge_nodes.wall, t_edge_nodes.cpu, edge_node_pairs);
  std::printf("unique_faces    %6.3f / %6.3f  (%d faces, %d on the boundary)\n", t_faces.wall, t_faces.cpu,
              face_count, boundary_count);
  std::printf("total           %6.3f / %6.3f\n", t_n2e.wall + t_edges.wall + t_faces.wall,
              t_n2e.cpu + t_edges.cpu + t_faces.cpu);
  return 0;
}
