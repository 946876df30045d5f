#include "quality/element_figures.h"

#include <cstring>
#include <optional>

#include "core/binary_file.h"
#include "core/error.h"
#include "core/output_set.h"
#include "quality/metric_catalog.h"

namespace pam {

namespace {

// "PAMFIG1" and a newline, then core/binary_file.h's byte-order mark;
// every field and array at a multiple of 8 bytes, the values read in place
// as doubles.
constexpr char kMagic[8] = {'P', 'A', 'M', 'F', 'I', 'G', '1', '\n'};
constexpr std::size_t kNameField = 16;  // a metric's name, NUL-padded

using binary_file::Digest;
using binary_file::pad;
using binary_file::padded;
using binary_file::put;

}  // namespace

MeshSignature mesh_signature(const Mesh& mesh) {
  MeshSignature s;
  s.nodes = mesh.node_count();
  s.dimension = mesh.dimension;
  Digest d;
  d.add(mesh.coords.data(), mesh.coords.size() * sizeof(double));
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& block = mesh.block(t);
    s.elements[static_cast<int>(t)] = block.size();
    d.add(block.nodes.data(), block.nodes.size() * sizeof(Index));
  }
  s.digest = d.value();
  return s;
}

void write_figures(AtomicFile& file, const Mesh& mesh, const MeshQuality& quality) {
  const MeshSignature s = mesh_signature(mesh);
  file.write(kMagic, sizeof kMagic);
  put(file, binary_file::kOrderMark);
  put(file, std::int32_t{s.dimension});
  put(file, std::uint64_t{quality.planar});
  put(file, s.digest);
  put(file, std::uint64_t{s.nodes});
  for (ElementType t : kAllElementTypes) {
    const TypeQuality& tq = quality.of(t);
    // A type the run did not measure (QualityOptions::types) is stored
    // without figures: a later run measures it.
    const bool measured = tq.count > 0 && tq.validity.size() == tq.count;
    std::vector<std::size_t> stored;  // the metrics kept: not the sizing ones
    if (measured)
      for (std::size_t k = 0; k < tq.metrics.size(); ++k)
        if (!metric_info(tq.metrics[k]).needs_size) stored.push_back(k);
    put(file, std::uint64_t{s.elements[static_cast<int>(t)]});
    const std::uint8_t flags[8] = {std::uint8_t{measured}, static_cast<std::uint8_t>(stored.size())};
    file.write(flags, sizeof flags);
    if (!measured) continue;
    for (std::size_t k : stored) {
      char name[kNameField] = {};
      std::strncpy(name, metric_name(tq.metrics[k]), kNameField - 1);
      file.write(name, kNameField);
    }
    static_assert(sizeof(Validity) == 1);
    file.write(tq.validity.data(), tq.count);
    pad(file, tq.count);
    for (std::size_t k : stored) file.write(tq.values[k].data(), tq.count * sizeof(double));
  }
}

EarlierFigures StoredFigures::figures_of(const Mesh& measured_on, const std::string& mesh_name) const {
  if (mesh_signature(measured_on) != signature_)
    throw_bad_input("figures of another mesh", path_, 0, "they were not measured on " + mesh_name);
  EarlierFigures f = figures_;
  f.mesh = &measured_on;
  return f;
}

StoredFigures::StoredFigures(const std::string& path) : path_(path), file_(path) {
  const std::string_view bytes = file_.bytes();
  binary_file::Reader r(bytes, path, "bad figures file");
  r.header(kMagic, "not a pam figures file (no PAMFIG1 header)");
  signature_.dimension = r.get<std::int32_t>("the header");
  if (signature_.dimension != 2 && signature_.dimension != 3) r.fail("dimension must be 2 or 3");
  figures_.planar = r.get<std::uint64_t>("the header") != 0;
  signature_.digest = r.get<std::uint64_t>("the header");
  signature_.nodes = r.get<std::uint64_t>("the header");
  for (ElementType t : kAllElementTypes) {
    EarlierType& et = figures_.types[static_cast<int>(t)];
    const std::string type_name = element_type_plural(t);
    const std::uint64_t count = r.get<std::uint64_t>("the counts");
    signature_.elements[static_cast<int>(t)] = count;
    const char* flags = r.take(8, "the counts");
    if (flags[0] == 0) continue;
    et.measured = true;
    et.count = count;
    const int metrics = static_cast<std::uint8_t>(flags[1]);
    for (int k = 0; k < metrics; ++k) {
      const char* field = r.take(kNameField, "the metric names");
      const std::string name(field, strnlen(field, kNameField));
      const std::optional<Metric> m = metric_from_name(name);
      if (!m || !find_definition(*m, t) || metric_info(*m).needs_size)
        r.fail("'" + printable(name) + "' is not a stored metric of " + type_name);
      et.metrics.push_back(*m);
    }
    // The counts are checked against what is left before they are used
    // (a damaged count cannot reach past the file).
    if (count > r.left() || padded(count) + count * sizeof(double) * et.metrics.size() > r.left())
      r.fail("it ends inside the figures of the " + type_name);
    const char* validity = r.take(padded(count), "the validity");
    for (std::size_t e = 0; e < count; ++e)
      if (static_cast<std::uint8_t>(validity[e]) > static_cast<std::uint8_t>(Validity::Inverted))
        r.fail("bad validity code in the " + type_name);
    et.validity = reinterpret_cast<const Validity*>(validity);
    for (std::size_t k = 0; k < et.metrics.size(); ++k)
      et.values.push_back(reinterpret_cast<const double*>(r.take(count * sizeof(double), "the values")));
  }
  if (!r.at_end()) r.fail("bytes after the last element type");
}

}  // namespace pam
