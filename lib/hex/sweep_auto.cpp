#include "hex/sweep_auto.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hex/figure_tolerance.h"
#include "hex/sheet_aspect_ratio.h"

namespace pam::hex {
namespace {

std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

double thickness_of(const SweepPart& part, const LayerThickness& thickness) {
  const double t = thickness ? thickness(part) : 0.0;
  return t > 0 ? t : part.source_edge_length;
}

}  // namespace

int layers_at_old_thickness(const SweepPart& part, double old_length) {
  if (!(old_length > 0) || part.layers <= 0) return 0;
  const double q = part.layers * part.length / old_length;
  int n = static_cast<int>(std::floor(q));
  if (at_least(q - n, 0.5)) ++n;  // a half rounds up, within the tolerance
  return std::max(1, n);
}

double layer_aspect_ratio(const HexMesh& h, const SweepPart& part) {
  if (!part.sweep || part.hexes.empty()) return 0;
  double sum = 0;
  for (Index e : part.hexes) sum += hex_aspect_ratio(h, e, part.hex_direction[e]);
  return sum / static_cast<double>(part.hexes.size());
}

PartResweep resweep_volume(HexMesh& h, Ref volume, int layers, const LayerThickness& thickness, const MeshModel* model,
                           const std::vector<double>* unsmoothed) {
  PartResweep p;
  p.criterion = "requested";
  p.part = find_sweep(h, volume);
  p.tried = true;
  p.layer_aspect_ratio = layer_aspect_ratio(h, p.part);
  if (p.part.sweep) {
    p.layer_thickness = thickness_of(p.part, thickness);
    if (layers <= 0) layers = resweep_layers(p.part.length, p.layer_thickness);
  }
  p.result = resweep(h, p.part, layers, model, unsmoothed);
  return p;
}

std::vector<PartResweep> auto_resweeps(HexMesh& h, double min_ar, double max_ar, const LayerThickness& thickness,
                                       const MeshModel* model, const std::vector<double>* unsmoothed,
                                       std::size_t max_hexes, const OldLength& old_length,
                                       const std::vector<Ref>& resweep_anyway) {
  std::vector<PartResweep> out;
  for (Ref volume : hex_volumes(h)) {
    PartResweep p;
    p.criterion = "layer_aspect_ratio";
    p.part = find_sweep(h, volume);
    p.result.volume = volume;
    if (!p.part.sweep) {
      p.result.reason = "volume " + std::to_string(volume) + " is " + p.part.reason + "; left to the sheet edits";
      out.push_back(std::move(p));
      continue;
    }
    p.layer_aspect_ratio = layer_aspect_ratio(h, p.part);
    p.layer_thickness = thickness_of(p.part, thickness);
    p.result.layers_before = p.part.layers;
    p.result.length = p.part.length;
    const int layers = resweep_layers(p.part.length, p.layer_thickness);
    p.result.layers_after = layers;
    p.old_length = old_length ? old_length(p.part) : 0.0;
    const bool out_of_bounds = p.layer_aspect_ratio < min_ar || p.layer_aspect_ratio > max_ar;
    const bool anyway = std::find(resweep_anyway.begin(), resweep_anyway.end(), volume) != resweep_anyway.end();
    const bool length_holds = layers_at_old_thickness(p.part, p.old_length) == p.part.layers;
    const auto length_holds_reason = [&](const std::string& what) {
      return "its layers are out of bounds as a whole (mean AR along the sweep " + short_number(p.layer_aspect_ratio) +
             ") but its length along the sweep (" + short_number(p.part.length) + ", " + short_number(p.old_length) +
             " in the old mesh) holds its " + std::to_string(p.part.layers) + " layers at the old thickness: " + what;
    };
    if (p.layer_aspect_ratio > max_ar && !anyway && length_holds) {
      // The cross-section grew (the layers wide for their thickness) where
      // the length did not: splits across the sweep are for that, and a
      // re-sweep would only make the layers thicker still (lshape's leg
      // made 4x longer in the local copy: one layer across it 37 long).
      p.result.reason = length_holds_reason(
          "its cross-section grew, not its length; left to the sheet edits (splits across the sweep)");
    } else if (out_of_bounds && !anyway && length_holds) {
      p.narrowed = true;
      p.result.reason = length_holds_reason(
          "its cross-section changed, not its length; left to the sheet edits (removals across the sweep)");
    } else if (p.layer_aspect_ratio >= min_ar && p.layer_aspect_ratio <= max_ar) {
      p.result.reason = "its layers are within bounds as a whole (mean AR along the sweep " +
                        short_number(p.layer_aspect_ratio) + ")";
    } else if (const std::size_t after = h.hexes.size() - p.part.hexes.size() +
                                         p.part.hexes.size() / static_cast<std::size_t>(p.part.layers) *
                                             static_cast<std::size_t>(layers);
               max_hexes > 0 && after > max_hexes) {
      p.result.reason = "re-swept with " + std::to_string(layers) + " layers the mesh would have " +
                        std::to_string(after) + " hexes, past " + std::to_string(max_hexes) + "; left to the sheet edits";
    } else if (layers == p.part.layers) {
      p.result.reason = "its length and old layer thickness give the layer count it has (" + std::to_string(layers) + ")";
    } else {
      p.tried = true;
      p.result = resweep(h, p.part, layers, model, unsmoothed);
      if (!p.result.applied) p.result.reason += "; left to the sheet edits";
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace pam::hex
