// gmsh MSH 4.1 reader, ASCII and binary (and MSH 2.2 ASCII, see msh_v2.h): $Entities (the model's entity
// hierarchy), $Nodes (with each node's entity and, with
// Mesh.SaveParametric=1, its u or u v on that entity) and $Elements, whose
// refs are the tags of the entities they lie on (ARCHITECTURE §2.2). Point
// elements become corners. Other sections are skipped with a warning.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/decimal_digits.h"
#include "io/mesh_io.h"
#include "io/msh_node_tags.h"
#include "io/msh_v2.h"
#include "io/text_scanner.h"
#include "io/vtk_msh_cursor.h"

namespace pam {

namespace {

// std::nan("") parses its argument on every call; this is a constant.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr int kMshPoint = 15;

// pam's element type for an MSH element type; nullopt for points (15) and
// for the types pam does not carry.
std::optional<ElementType> element_type_of_msh(int t) {
  switch (t) {
    case 1: return ElementType::Edge;
    case 2: return ElementType::Triangle;
    case 3: return ElementType::Quadrilateral;
    case 4: return ElementType::Tetrahedron;
    case 5: return ElementType::Hexahedron;
    default: return std::nullopt;
  }
}

std::string msh_element_type_name(int t) {
  switch (t) {
    case 6: return "6-node prism";
    case 7: return "5-node pyramid";
    case 8: return "3-node second-order line";
    case 9: return "6-node second-order triangle";
    case 10: return "9-node second-order quadrangle";
    case 11: return "10-node second-order tetrahedron";
    case 12: return "27-node second-order hexahedron";
    case 13: return "18-node second-order prism";
    case 14: return "14-node second-order pyramid";
    case 16: return "8-node second-order quadrangle";
    case 17: return "20-node second-order hexahedron";
    default: return "unknown";
  }
}

class MshReader {
 public:
  // Why a file with Physical groups may hold no nodes at all.
  static constexpr const char* kOnlyPhysicalSaved =
      ": the file defines Physical groups, and gmsh saves only the elements of Physical groups (none here) "
      "unless told to save all; save it with -save_all (Mesh.SaveAll = 1)";

  MshReader(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings)
      : c_(bytes, path), warnings_(warnings) {}

  Mesh read() {
    if (read_format() == 2) return read_msh2_ascii_sections(c_, warnings_);
    while (!c_.at_end()) {
      std::int64_t line = c_.line();
      std::string_view name = c_.next_token();
      if (name.empty() || name[0] != '$')
        c_.fail("expected a section such as $Nodes, found '" + printable_token(name) + "'");
      std::string section(name.substr(1));
      if (section == "PhysicalNames") read_physical_names();
      else if (section == "Entities") read_entities();
      else if (section == "Nodes") read_nodes();
      else if (section == "Elements") read_elements(line);
      else {
        skip_section(section, line);
        continue;
      }
      expect_end(section, line);
    }
    if (!have_nodes_) c_.fail(std::string("no $Nodes section") + (has_physical_groups() ? kOnlyPhysicalSaved : ""));
    return finish();
  }

 private:
  void warn(const std::string& msg) {
    if (warnings_) warnings_->push_back(msg);
  }

  bool has_physical_groups() const {
    if (physical_names_ > 0) return true;
    for (const MshEntity& e : model_.entities)
      if (!e.physical_tags.empty()) return true;
    return false;
  }

  // Returns the major version: 4 (MSH 4.1) or 2 (MSH 2.2 ASCII).
  int read_format() {
    std::string_view first = c_.next_token();
    if (first != "$MeshFormat") c_.fail_at_line(1, "not a gmsh MSH file: it must start with $MeshFormat");
    std::string_view version = c_.next_token();
    const bool v22 = version == "2.2";
    if (!v22 && (version.substr(0, 2) == "2." || version.substr(0, 2) == "1." || version == "4" || version == "4.0" ||
                 version.substr(0, 2) == "3."))
      c_.fail("MSH " + printable_token(version) + " is not supported; re-save with gmsh -format msh41");
    if (!v22 && version != "4.1")
      c_.fail("unknown MSH version '" + printable_token(version) + "'; pam reads MSH 4.1 and MSH 2.2 ASCII");
    std::int64_t file_type = c_.next_int_in(0, 1, "a file type (0 ASCII, 1 binary)");
    c_.next_int_in(8, 8, "a data size (8)");
    if (v22) {
      if (file_type == 1) c_.fail("binary MSH 2.2 is not supported; re-save with gmsh -format msh41");
      expect_end("MeshFormat", 1);
      return 2;
    }
    binary_ = file_type == 1;
    if (binary_) {
      c_.rest_of_line();
      const char* one = c_.take_bytes(4, "byte-order mark");
      if (load<std::int32_t>(one, ByteOrder::Little) == 1) order_ = ByteOrder::Little;
      else if (load<std::int32_t>(one, ByteOrder::Big) == 1) order_ = ByteOrder::Big;
      else c_.fail("binary MSH byte-order mark is not the integer 1");
    }
    expect_end("MeshFormat", 1);
    return 4;
  }

  void expect_end(const std::string& section, std::int64_t start_line) {
    if (c_.at_end()) c_.fail_at_line(start_line, "$" + section + " has no $End" + section + " (truncated file?)");
    std::string_view t = c_.next_token();
    if (t != "$End" + section)
      c_.fail("expected $End" + section + ", found '" + printable_token(t) + "' (wrong count in $" + section + "?)");
  }

  void skip_section(const std::string& section, std::int64_t start_line) {
    std::string end = "\n$End" + section;
    std::size_t at = c_.bytes().find(end, c_.offset());
    // The name is the file's: shown printable.
    const std::string shown = printable_token(section);
    if (at == std::string_view::npos) c_.fail_at_line(start_line, "$" + shown + " has no $End" + shown);
    c_.skip_to(at + end.size());
    warn("skipped section $" + shown + " (line " + std::to_string(start_line) + ")");
  }

  // Numbers in the file's encoding. After a section name a binary block
  // starts on the next line.
  void start_block() {
    if (binary_) c_.skip_line_ending();
  }
  // ASCII numbers inside the node and element loops (most of a file) are
  // parsed straight from the buffer at run_pos_, ahead of the cursor, which
  // catches up once per loop (end_run) instead of once per token. Anything
  // unusual (a '+', a malformed or out-of-range token, the end of the file)
  // goes to the cursor, which parses the same token the same way or reports
  // it at the right line.
  void begin_run() {
    if (!binary_) {
      in_run_ = true;
      run_pos_ = c_.offset();
    }
  }
  void end_run() {
    if (in_run_) c_.skip_to(run_pos_);
    in_run_ = false;
  }
  [[noreturn]] void fail_in_run(const std::string& why) {
    end_run();
    c_.fail(why);
  }
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  // Start of the next token in the run, or nullptr at the end of the buffer.
  const char* run_token() {
    std::string_view b = c_.bytes();
    while (run_pos_ < b.size() && is_space(b[run_pos_])) ++run_pos_;
    return run_pos_ < b.size() ? b.data() + run_pos_ : nullptr;
  }
  bool ends_token(const char* p) const { return p == c_.bytes().data() + c_.bytes().size() || is_space(*p); }
  // A run integer of at most 18 digits, optionally negative.
  bool run_int(std::int64_t& v) {
    const char* p = run_token();
    if (!p) return false;
    const char* end = c_.bytes().data() + c_.bytes().size();
    bool negative = *p == '-';
    const char* d = p + negative;
    std::uint64_t x = 0;
    int digits = 0;
    const char* q = d;
    if (!append_digit_run(&q, end, &x, &digits, 18) || digits == 0 || !ends_token(q)) return false;
    v = negative ? -static_cast<std::int64_t>(x) : static_cast<std::int64_t>(x);
    run_pos_ = static_cast<std::size_t>(q - c_.bytes().data());
    return true;
  }
  // A run double on the exact fast path: an integer mantissa below 2^53
  // times a power of ten up to 10^22 is one correctly rounded multiply or
  // divide of two exact doubles, the value from_chars gives too. Longer
  // mantissas and larger exponents are left to the cursor.
  bool run_double(double& v) {
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char* p = run_token();
    if (!p) return false;
    const char* end = c_.bytes().data() + c_.bytes().size();
    bool negative = *p == '-';
    const char* q = p + negative;
    // At most 19 digits, leading zeros included, so the mantissa fits in 64
    // bits; a longer one (rare: a long run of leading zeros) goes to the
    // cursor like any other number off this path.
    std::uint64_t mantissa = 0;
    int digits = 0, exponent = 0;
    if (!append_digit_run(&q, end, &mantissa, &digits, 19)) return false;
    if (q < end && *q == '.') {
      ++q;
      const int integer_digits = digits;
      if (!append_digit_run(&q, end, &mantissa, &digits, 19)) return false;
      exponent = integer_digits - digits;
    }
    if (digits == 0) return false;
    if (q < end && (*q == 'e' || *q == 'E')) {
      ++q;
      bool negative_exponent = q < end && *q == '-';
      if (q < end && (*q == '-' || *q == '+')) ++q;
      int e = 0;
      const char* digits_start = q;
      while (q < end && *q >= '0' && *q <= '9' && q - digits_start < 4) e = 10 * e + (*q++ - '0');
      if (q == digits_start) return false;
      exponent += negative_exponent ? -e : e;
    }
    if (!ends_token(q) || mantissa > (std::uint64_t{1} << 53) || exponent < -22 || exponent > 22) return false;
    double x = static_cast<double>(mantissa);
    x = exponent < 0 ? x / kPow10[-exponent] : x * kPow10[exponent];
    v = negative ? -x : x;
    run_pos_ = static_cast<std::size_t>(q - c_.bytes().data());
    return true;
  }
  // The cursor takes over for one token: it parses it or throws.
  template <class Parse>
  auto through_cursor(Parse parse) {
    const bool was_in_run = in_run_;
    end_run();
    auto v = parse();
    if (was_in_run) begin_run();
    return v;
  }

  std::uint64_t size_value(const char* what) {
    if (!binary_) {
      std::int64_t v;
      const std::size_t at = run_pos_;
      if (in_run_ && run_int(v)) {
        if (v >= 0) return static_cast<std::uint64_t>(v);
        run_pos_ = at;
      }
      return static_cast<std::uint64_t>(
          through_cursor([&] { return c_.next_int_in(0, std::numeric_limits<std::int64_t>::max(), what); }));
    }
    return load<std::uint64_t>(c_.take_bytes(8, what), order_);
  }
  int int_value(const char* what) {
    if (!binary_) {
      std::int64_t v;
      const std::size_t at = run_pos_;
      if (in_run_ && run_int(v)) {
        if (v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) return static_cast<int>(v);
        run_pos_ = at;
      }
      return static_cast<int>(through_cursor(
          [&] { return c_.next_int_in(std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), what); }));
    }
    return load<std::int32_t>(c_.take_bytes(4, what), order_);
  }
  double double_value(const char* what) {
    if (!binary_) {
      double v;
      if (in_run_ && run_double(v)) return v;
      return through_cursor([&] { return c_.next_finite(what); });
    }
    double v = load<double>(c_.take_bytes(8, what), order_);
    if (!std::isfinite(v)) c_.fail(std::string("non-finite ") + what + " at byte offset " + std::to_string(c_.offset() - 8));
    return v;
  }
  // `count` items of at least `ascii_bytes`/`binary_bytes` each must fit in the rest of the file.
  void check_fits(std::uint64_t count, std::size_t ascii_bytes, std::size_t binary_bytes, const std::string& what) {
    std::int64_t n = count > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())
                         ? std::numeric_limits<std::int64_t>::max()
                         : static_cast<std::int64_t>(count);
    check_count_fits(n, binary_ ? binary_bytes : ascii_bytes, c_.remaining_bytes() + 1, c_.path(), c_.line(), what);
  }

  // $PhysicalNames is text even in binary files: count, then "dim tag "name"" lines.
  void read_physical_names() {
    std::int64_t n = c_.next_int("a physical name count");
    check_count_fits(n, 6, c_.remaining_bytes(), c_.path(), c_.line(), "physical name");
    physical_names_ = n;
    for (std::int64_t i = 0; i < n; ++i) {
      c_.next_int_in(0, 3, "a physical group dimension");
      c_.next_int("a physical tag");
      std::string_view name = c_.rest_of_line();
      if (name.find('"') == std::string_view::npos) c_.fail_at_line(c_.line() - 1, "physical name must be quoted");
    }
  }

  void read_entities() {
    start_block();
    std::uint64_t counts[4];
    for (auto& n : counts) n = size_value("an entity count");
    MshModel& model = model_;
    for (int dim = 0; dim < 4; ++dim) {
      check_fits(counts[dim], 10, dim == 0 ? 36 : 68, "entity");
      for (std::uint64_t i = 0; i < counts[dim]; ++i) {
        MshEntity e;
        e.dim = dim;
        e.tag = int_value("an entity tag");
        if (dim == 0) {
          for (int j = 0; j < 3; ++j) e.bbox[j] = e.bbox[j + 3] = double_value("a point coordinate");
        } else {
          for (double& b : e.bbox) b = double_value("a bounding box coordinate");
        }
        std::uint64_t physicals = size_value("a physical tag count");
        check_fits(physicals, 2, 4, "physical tag");
        for (std::uint64_t k = 0; k < physicals; ++k) e.physical_tags.push_back(int_value("a physical tag"));
        if (dim > 0) {
          std::uint64_t bounding = size_value("a bounding entity count");
          check_fits(bounding, 2, 4, "bounding entity");
          for (std::uint64_t k = 0; k < bounding; ++k) e.bounding.push_back(int_value("a bounding entity tag"));
        }
        model.entities.push_back(std::move(e));
      }
    }
  }

  void read_nodes() {
    if (have_nodes_) c_.fail("a second $Nodes section");
    start_block();
    std::uint64_t blocks = size_value("an entity block count");
    std::uint64_t total = size_value("a node count");
    size_value("the smallest node tag");
    size_value("the largest node tag");
    check_fits(blocks, 8, 20, "node entity block");
    // Each node takes at least its tag and three coordinates.
    check_fits(total, 8, 32, "node");
    if (total > static_cast<std::uint64_t>(std::numeric_limits<Index>::max()))
      c_.fail("node count " + std::to_string(total) + " exceeds pam's 32-bit indices");
    const std::size_t n = static_cast<std::size_t>(total);
    tags_ = MshNodeTags(n);
    mesh_.coords.reserve(3 * n);
    mesh_.node_refs.reserve(n);
    model_.node_entity_dim.reserve(n);
    model_.node_entity_tag.reserve(n);
    model_.node_param.reserve(2 * n);
    for (std::uint64_t b = 0; b < blocks; ++b) {
      int dim = int_value("an entity dimension");
      if (dim < 0 || dim > 3) c_.fail("node block entity dimension " + std::to_string(dim) + " is not 0..3");
      int entity = int_value("an entity tag");
      int parametric = int_value("a parametric flag");
      if (parametric != 0 && parametric != 1) c_.fail("parametric flag " + std::to_string(parametric) + " is not 0 or 1");
      std::uint64_t count = size_value("a node count");
      if (count > total - mesh_.node_refs.size())
        c_.fail("node entity blocks hold more nodes than the " + std::to_string(total) + " announced");
      const int params = parametric ? dim : 0;
      check_fits(count, 2 * (4 + params), 8 * (4 + params), "node");
      begin_run();
      for (std::size_t i = 0; i < count; ++i) {
        std::uint64_t t = size_value("a node tag");
        if (t == 0) fail_in_run("node tag 0; tags start at 1");
        if (!tags_.insert(t, static_cast<Index>(mesh_.node_refs.size() + i)))
          fail_in_run("node tag " + std::to_string(t) + " is defined twice");
      }
      for (std::uint64_t i = 0; i < count; ++i) {
        double xyz[3];
        for (double& x : xyz) x = double_value("a node coordinate");
        double uv[3] = {kNaN, kNaN, kNaN};
        for (int j = 0; j < params; ++j) uv[j] = double_value("a parametric coordinate");
        mesh_.add_node(xyz[0], xyz[1], xyz[2], dim == 0 ? entity : 0);
        model_.node_entity_dim.push_back(static_cast<std::int8_t>(dim));
        model_.node_entity_tag.push_back(entity);
        // Volume nodes' u v w are not kept: a volume has no parameterization to project on.
        bool on_curve_or_surface = dim == 1 || dim == 2;
        model_.node_param.push_back(on_curve_or_surface ? uv[0] : kNaN);
        model_.node_param.push_back(dim == 2 ? uv[1] : kNaN);
        if (params && on_curve_or_surface) model_.has_parametric = true;
      }
      end_run();
    }
    if (mesh_.node_refs.size() != n)
      c_.fail("$Nodes announces " + std::to_string(total) + " nodes but its blocks hold " +
              std::to_string(mesh_.node_refs.size()));
    have_nodes_ = true;
  }

  void read_elements(std::int64_t start_line) {
    if (!have_nodes_) c_.fail("$Elements before $Nodes");
    start_block();
    std::uint64_t blocks = size_value("an entity block count");
    std::uint64_t total = size_value("an element count");
    size_value("the smallest element tag");
    size_value("the largest element tag");
    check_fits(blocks, 8, 20, "element entity block");
    check_fits(total, 4, 16, "element");
    std::uint64_t seen = 0;
    std::vector<Index> nodes;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      int dim = int_value("an entity dimension");
      int entity = int_value("an entity tag");
      std::int64_t type_line = c_.line();
      int type = int_value("an element type");
      std::uint64_t count = size_value("an element count");
      if (count > total - seen) c_.fail("element entity blocks hold more elements than the " + std::to_string(total) + " announced");
      seen += count;
      auto et = element_type_of_msh(type);
      if (!et && type != kMshPoint)
        c_.fail_at_line(type_line, "element type " + std::to_string(type) + " (" + msh_element_type_name(type) +
                                       ") is not supported; pam reads 1 (line), 2 (triangle), 3 (quadrangle), "
                                       "4 (tetrahedron), 5 (hexahedron) and 15 (point)");
      const int per = et ? nodes_per_element(*et) : 1;
      if (dim != (et ? element_dimension(*et) : 0))
        c_.fail_at_line(type_line, "element type " + std::to_string(type) + " on an entity of dimension " + std::to_string(dim));
      check_fits(count, 2 * (per + 1), 8 * (per + 1), "element");
      nodes.resize(static_cast<std::size_t>(per));
      if (et) {
        // Room for the block, growing at least twofold: a model has a block
        // per entity (one per face for its triangles), and an exact reserve
        // per block copied the whole array again for each one.
        const auto grow = [](auto& v, std::size_t more) {
          if (v.size() + more > v.capacity()) v.reserve(std::max(v.size() + more, 2 * v.capacity()));
        };
        grow(mesh_.block(*et).nodes, static_cast<std::size_t>(count) * static_cast<std::size_t>(per));
        grow(mesh_.block(*et).refs, static_cast<std::size_t>(count));
      }
      begin_run();
      for (std::uint64_t e = 0; e < count; ++e) {
        std::uint64_t element_tag = size_value("an element tag");
        for (Index& node : nodes) {
          std::uint64_t t = size_value("a node tag");
          node = tags_.find(t);
          if (node == kNoIndex)
            fail_in_run("element " + std::to_string(element_tag) + " refers to node tag " + std::to_string(t) +
                    ", which $Nodes does not define");
        }
        if (et) {
          mesh_.block(*et).add(nodes.data(), entity);
        } else {
          mesh_.corners.push_back(nodes[0]);
          mesh_.node_refs[nodes[0]] = entity;
        }
      }
      end_run();
    }
    if (seen != total)
      c_.fail_at_line(start_line, "$Elements announces " + std::to_string(total) + " elements but its blocks hold " +
                                      std::to_string(seen));
  }

  Mesh finish() {
    // Same rule as for VTK: planar (every z is 0) and no volume elements means 2D.
    bool planar = true;
    for (std::size_t i = 0; i < mesh_.node_count() && planar; ++i) planar = mesh_.coords[3 * i + 2] == 0.0;
    mesh_.dimension = planar && mesh_.top_dimension() < 3 ? 2 : 3;
    mesh_.msh = std::move(model_);
    return std::move(mesh_);
  }

  MixedCursor c_;
  std::vector<std::string>* warnings_;
  bool binary_ = false;
  ByteOrder order_ = ByteOrder::Little;
  Mesh mesh_;
  MshModel model_;
  MshNodeTags tags_{0};
  bool have_nodes_ = false;
  std::int64_t physical_names_ = 0;  // entries of $PhysicalNames
  bool in_run_ = false;
  std::size_t run_pos_ = 0;
};

}  // namespace

Mesh read_gmsh_msh(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings) {
  return read_gmsh_msh(bytes, path, warnings, ReadOptions{});
}

Mesh read_gmsh_msh(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings,
                   const ReadOptions& options) {
  if (bytes.empty()) throw_bad_input("cannot read mesh", path, 0, "empty file");
  Mesh mesh = MshReader(bytes, path, warnings).read();
  check_read_mesh(mesh, path, options);
  return mesh;
}

}  // namespace pam
