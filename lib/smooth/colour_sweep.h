#pragma once
// One sweep over a node colouring, colour by colour, that the smoothing
// sweeps (optimization_sweep.h, untangling_sweep.h) share. No element holds
// two nodes of a colour: each node's objective and move depend on nodes of
// other colours only, which stand still, so a colour's active nodes are all
// settled first, then moved in any order, on any thread, and the nodes they
// moved wake their patches once the colour is done. The result does not
// depend on the thread count.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/parallel_chunks.h"
#include "mesh/mesh.h"
#include "smooth/active_nodes.h"
#include "smooth/node_colouring.h"
#include "smooth/node_patch.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth {

// Worker: what one thread keeps (default-constructible), with members
// `std::vector<Index> moved` (the nodes its steps moved) and `SweepResult
// result`. step(node, worker) moves one node, touching only the node's
// coordinates, what is private to the node's patch, and the worker.
template <class Worker, class Step>
SweepResult colour_sweep(Mesh& mesh, const SmoothingDomain& domain, ActiveNodes& active,
                         const NodeColouring& colouring, int threads, Step step) {
  // Fewer active nodes than this per thread are not worth starting a thread for.
  constexpr std::size_t kMinNodesPerThread = 64;
  std::vector<Worker> workers(static_cast<std::size_t>(std::max(threads, 1)));
  std::vector<Index> nodes;
  for (const std::vector<Index>& colour : colouring.classes) {
    nodes.clear();
    for (Index n : colour)
      if (active.is_active(n)) {
        active.settle(n);
        nodes.push_back(n);
      }
    parallel_chunks(nodes.size(), static_cast<int>(workers.size()), kMinNodesPerThread,
                    [&](std::size_t begin, std::size_t end, int w) {
                      for (std::size_t i = begin; i < end; ++i) step(nodes[i], workers[static_cast<std::size_t>(w)]);
                    });
    for (Worker& w : workers) {
      for (Index n : w.moved) active.wake_patch(mesh, domain, n);
      w.moved.clear();
    }
  }
  SweepResult result;
  for (const Worker& w : workers) {
    result.nodes_moved += w.result.nodes_moved;
    result.max_displacement = std::max(result.max_displacement, w.result.max_displacement);
  }
  return result;
}

}  // namespace pam::smooth
