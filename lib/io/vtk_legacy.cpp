// VTK legacy reader: DATASET UNSTRUCTURED_GRID, ASCII and BINARY (big-endian),
// the classic "CELLS n size" layout and the VTK 5.1 OFFSETS/CONNECTIVITY one.
// Cells are regrouped into pam's five blocks (edges, triangles, quads, tets,
// hexes, keeping file order inside a block); VTK_VERTEX cells become corners.
// Cell data is permuted the same way so it stays attached to its element.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/mesh_io.h"
#include "io/text_scanner.h"
#include "io/vtk_msh_cursor.h"
#include "io/vtk_types.h"

namespace pam {

namespace {

constexpr std::int64_t kMaxIndexCount = std::numeric_limits<Index>::max();

// `count` values of one VTK type: text tokens in ASCII files, one raw
// big-endian block in BINARY files (taken whole, so a short block fails
// before anything is decoded).
class VtkValues {
 public:
  VtkValues(MixedCursor& c, bool binary, const VtkValueType& type, std::int64_t count, std::int64_t keyword_line,
            const std::string& what)
      : c_(c), binary_(binary), type_(type), keyword_line_(keyword_line), what_(what) {
    if (binary) {
      check_count_fits(count, type.bytes, c.remaining_bytes(), c.path(), keyword_line, what + " value");
      data_ = c.take_bytes(static_cast<std::size_t>(count) * type.bytes, (what + " data").c_str());
    } else {
      // Each ASCII value is at least one character and one separator.
      check_count_fits(count, 2, c.remaining_bytes() + 1, c.path(), keyword_line, what + " value");
    }
  }

  double next() {
    if (!binary_) return c_.next_number(what_.c_str());
    if (type_.integer) return static_cast<double>(next_int());
    const char* p = data_ + (i_++) * type_.bytes;
    return type_.bytes == 4 ? static_cast<double>(load<float>(p, ByteOrder::Big)) : load<double>(p, ByteOrder::Big);
  }

  // Each branch widens to int64 on its own: a ?: of int32 and uint32 would
  // convert both to uint32 and turn -1 into 4294967295.
  std::int64_t next_int() {
    if (!binary_) return c_.next_int(what_.c_str());
    if (!type_.integer) fail(what_ + " must have an integer type, not " + type_.name);
    const char* p = data_ + (i_++) * type_.bytes;
    switch (type_.bytes) {
      case 1: return type_.is_signed ? std::int64_t{load<std::int8_t>(p, ByteOrder::Big)}
                               : std::int64_t{load<std::uint8_t>(p, ByteOrder::Big)};
      case 2: return type_.is_signed ? std::int64_t{load<std::int16_t>(p, ByteOrder::Big)}
                               : std::int64_t{load<std::uint16_t>(p, ByteOrder::Big)};
      case 4: return type_.is_signed ? std::int64_t{load<std::int32_t>(p, ByteOrder::Big)}
                               : std::int64_t{load<std::uint32_t>(p, ByteOrder::Big)};
      default: {
        if (type_.is_signed) return load<std::int64_t>(p, ByteOrder::Big);
        std::uint64_t u = load<std::uint64_t>(p, ByteOrder::Big);
        if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
          fail(what_ + " value " + std::to_string(u) + " out of range");
        return static_cast<std::int64_t>(u);
      }
    }
  }

  // ASCII errors name the line of the value; BINARY ones the keyword's line.
  std::int64_t line() const { return binary_ ? keyword_line_ : c_.line(); }
  [[noreturn]] void fail(const std::string& why) const { c_.fail_at_line(line(), why); }

 private:
  MixedCursor& c_;
  bool binary_;
  VtkValueType type_;
  std::int64_t keyword_line_;
  std::string what_;
  const char* data_ = nullptr;
  std::size_t i_ = 0;
};

struct RawArray {
  std::string name;
  int components = 1;
  bool integer = false;
  std::vector<double> values;
  std::int64_t line = 0;
};

enum class Section { None, Point, Cell };

struct VtkContent {
  bool have_points = false;
  std::vector<double> coords;
  bool have_cells = false;
  std::int64_t cells_line = 0;
  std::vector<std::int64_t> offsets{0};  // CSR over connectivity, #cells + 1
  std::vector<Index> connectivity;
  bool have_types = false;
  std::vector<int> cell_types;
  std::vector<RawArray> point_arrays, cell_arrays;
  std::size_t point_count() const { return coords.size() / 3; }
  std::size_t cell_count() const { return offsets.size() - 1; }
};

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

bool equals_nocase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

class VtkReader {
 public:
  VtkReader(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings)
      : c_(bytes, path), warnings_(warnings) {}

  Mesh read() {
    read_header();
    while (!c_.at_end()) read_keyword();
    return assemble();
  }

 private:
  // A keyword's arguments are the rest of its line: BINARY data starts right
  // after that line's newline.
  struct KeywordLine {
    std::string_view keyword;
    std::vector<std::string_view> args;
    std::int64_t line;
  };

  KeywordLine next_keyword_line() {
    KeywordLine k;
    k.keyword = c_.next_token();
    k.line = c_.line();
    k.args = split_words(c_.rest_of_line());
    return k;
  }

  std::int64_t arg_int(const KeywordLine& k, std::size_t i, std::int64_t lo, std::int64_t hi, const char* what) {
    if (i >= k.args.size()) c_.fail_at_line(k.line, printable_token(k.keyword) + " needs " + what);
    std::int64_t v = 0;
    std::string_view t = k.args[i];
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size())
      c_.fail_at_line(k.line, std::string("expected ") + what + " after " + printable_token(k.keyword) + ", found '" +
                                  printable_token(t) + "'");
    if (v < lo || v > hi)
      c_.fail_at_line(k.line, std::string(what) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) +
                                  ", " + std::to_string(hi) + "]");
    return v;
  }

  VtkValueType arg_type(const KeywordLine& k, std::size_t i) {
    if (i >= k.args.size()) c_.fail_at_line(k.line, printable_token(k.keyword) + " needs a value type");
    auto t = vtk_value_type(k.args[i]);
    if (!t)
      c_.fail_at_line(k.line, "unsupported value type '" + printable_token(k.args[i]) +
                                  "'; expected float, double, int, long, vtktypeint64, ... (bit is not supported)");
    return *t;
  }

  void read_header() {
    std::string_view first = c_.rest_of_line();
    if (first.substr(0, 22) != "# vtk DataFile Version")
      c_.fail_at_line(1, "not a VTK legacy file: the first line must be '# vtk DataFile Version x.y'");
    c_.rest_of_line();  // the title, free text
    std::int64_t line = c_.line();
    auto words = split_words(c_.rest_of_line());
    if (words.size() == 1 && equals_nocase(words[0], "ASCII")) {
      binary_ = false;
    } else if (words.size() == 1 && equals_nocase(words[0], "BINARY")) {
      binary_ = true;
    } else {
      c_.fail_at_line(line, "expected ASCII or BINARY on line 3");
    }
    KeywordLine k = next_keyword_line();
    if (k.keyword != "DATASET") c_.fail_at_line(k.line, "expected DATASET, found '" + printable_token(k.keyword) + "'");
    if (k.args.size() != 1 || k.args[0] != "UNSTRUCTURED_GRID")
      c_.fail_at_line(k.line, "DATASET " + (k.args.empty() ? std::string() : printable_token(k.args[0])) +
                                  " is not supported; pam reads DATASET UNSTRUCTURED_GRID");
  }

  void read_keyword() {
    KeywordLine k = next_keyword_line();
    const std::string_view w = k.keyword;
    if (w == "POINTS") read_points(k);
    else if (w == "CELLS") read_cells(k);
    else if (w == "CELL_TYPES") read_cell_types(k);
    else if (w == "POINT_DATA" || w == "CELL_DATA") start_section(k);
    else if (w == "SCALARS") read_attribute(k, 0);
    else if (w == "VECTORS" || w == "NORMALS") read_attribute(k, 3);
    else if (w == "TENSORS") read_attribute(k, 9);
    else if (w == "TENSORS6") read_attribute(k, 6);
    else if (w == "TEXTURE_COORDINATES") read_attribute(k, -1);
    else if (w == "FIELD") read_field(k);
    else if (w == "LOOKUP_TABLE") read_lookup_table(k);
    else if (w == "COLOR_SCALARS") read_color_scalars(k);
    else if (w == "METADATA") skip_metadata();
    else
      c_.fail_at_line(k.line, "unexpected '" + printable_token(w) +
                                  "'; expected POINTS, CELLS, CELL_TYPES, POINT_DATA, CELL_DATA, SCALARS, FIELD, ...");
  }

  void read_points(const KeywordLine& k) {
    if (points_line_) c_.fail_at_line(k.line, "a second POINTS section");
    points_line_ = k.line;
    std::int64_t n = arg_int(k, 0, 0, kMaxIndexCount, "a point count");
    VtkValueType type = arg_type(k, 1);
    VtkValues v(c_, binary_, type, 3 * n, k.line, "POINTS");
    content_.coords.resize(static_cast<std::size_t>(3 * n));
    for (std::int64_t i = 0; i < 3 * n; ++i) {
      double x = v.next();
      if (!std::isfinite(x)) v.fail("non-finite coordinate of point " + std::to_string(i / 3) + " (counting from 0)");
      content_.coords[static_cast<std::size_t>(i)] = x;
    }
    content_.have_points = true;
  }

  void check_point_index(std::int64_t p, std::size_t cell, const VtkValues& v) {
    std::int64_t hi = content_.have_points ? static_cast<std::int64_t>(content_.point_count()) - 1 : kMaxIndexCount - 1;
    if (p < 0 || p > hi)
      v.fail("cell " + std::to_string(cell) + " has point index " + std::to_string(p) + " out of range [0, " +
             std::to_string(hi) + "]");
  }

  bool next_bytes_are(std::string_view word) {
    if (!binary_) return c_.peek_token() == word;
    return c_.bytes().substr(c_.offset(), word.size()) == word;
  }

  void read_cells(const KeywordLine& k) {
    if (content_.have_cells) c_.fail_at_line(k.line, "a second CELLS section");
    content_.cells_line = k.line;
    std::int64_t a = arg_int(k, 0, 0, kMaxIndexCount, "a cell count");
    std::int64_t b = arg_int(k, 1, 0, kMaxIndexCount, "a CELLS size");
    if (next_bytes_are("OFFSETS")) read_offsets_and_connectivity(a, b);
    else read_classic_cells(k, a, b);
    content_.have_cells = true;
  }

  // "CELLS n size": per cell its point count, then its point indices.
  void read_classic_cells(const KeywordLine& k, std::int64_t n, std::int64_t size) {
    if (n > size / 2)
      c_.fail_at_line(k.line, "CELLS count " + std::to_string(n) + " cannot fit in its size " + std::to_string(size) +
                                  " (each cell takes at least 2 values)");
    VtkValueType int32 = *vtk_value_type("int");
    VtkValues v(c_, binary_, int32, size, k.line, "CELLS");
    content_.offsets.reserve(static_cast<std::size_t>(n) + 1);
    content_.connectivity.reserve(static_cast<std::size_t>(size - n));
    std::int64_t used = 0;
    for (std::int64_t cell = 0; cell < n; ++cell) {
      if (used >= size)
        v.fail("CELLS size " + std::to_string(size) + " is too small for " + std::to_string(n) + " cells");
      std::int64_t count = v.next_int();
      ++used;
      if (count < 1 || count > size - used)
        v.fail("cell " + std::to_string(cell) + " has " + std::to_string(count) + " points, which does not fit in CELLS size " +
               std::to_string(size));
      for (std::int64_t j = 0; j < count; ++j) {
        std::int64_t p = v.next_int();
        check_point_index(p, static_cast<std::size_t>(cell), v);
        content_.connectivity.push_back(static_cast<Index>(p));
      }
      used += count;
      content_.offsets.push_back(static_cast<std::int64_t>(content_.connectivity.size()));
    }
    if (used != size)
      c_.fail_at_line(k.line, "CELLS size is " + std::to_string(size) + " but its " + std::to_string(n) + " cells use " +
                                  std::to_string(used) + " values");
  }

  // VTK 5.1: "CELLS #offsets #connectivity", then OFFSETS and CONNECTIVITY arrays.
  void read_offsets_and_connectivity(std::int64_t offset_count, std::int64_t connectivity_size) {
    KeywordLine ko = next_keyword_line();
    VtkValueType to = arg_type(ko, 0);
    if (offset_count < 1) c_.fail_at_line(ko.line, "OFFSETS needs at least one value");
    VtkValues vo(c_, binary_, to, offset_count, ko.line, "OFFSETS");
    std::vector<std::int64_t> offsets(static_cast<std::size_t>(offset_count));
    for (std::int64_t i = 0; i < offset_count; ++i) {
      std::int64_t o = vo.next_int();
      std::int64_t prev = i == 0 ? 0 : offsets[static_cast<std::size_t>(i - 1)];
      if ((i == 0 && o != 0) || o < prev || o > connectivity_size)
        vo.fail("offset " + std::to_string(i) + " is " + std::to_string(o) +
                "; offsets must start at 0, never decrease and stay within the connectivity size " +
                std::to_string(connectivity_size));
      offsets[static_cast<std::size_t>(i)] = o;
    }
    if (offsets.back() != connectivity_size)
      vo.fail("the last offset is " + std::to_string(offsets.back()) + " but CONNECTIVITY has " +
              std::to_string(connectivity_size) + " values");
    KeywordLine kc = next_keyword_line();
    if (kc.keyword != "CONNECTIVITY")
      c_.fail_at_line(kc.line, "expected CONNECTIVITY, found '" + printable_token(kc.keyword) + "'");
    VtkValueType tc = arg_type(kc, 0);
    VtkValues vc(c_, binary_, tc, connectivity_size, kc.line, "CONNECTIVITY");
    content_.connectivity.resize(static_cast<std::size_t>(connectivity_size));
    std::size_t cell = 0;
    for (std::int64_t i = 0; i < connectivity_size; ++i) {
      while (offsets[cell + 1] <= i) ++cell;
      std::int64_t p = vc.next_int();
      check_point_index(p, cell, vc);
      content_.connectivity[static_cast<std::size_t>(i)] = static_cast<Index>(p);
    }
    content_.offsets = std::move(offsets);
  }

  void read_cell_types(const KeywordLine& k) {
    if (content_.have_types) c_.fail_at_line(k.line, "a second CELL_TYPES section");
    std::int64_t n = arg_int(k, 0, 0, kMaxIndexCount, "a cell count");
    if (!content_.have_cells) c_.fail_at_line(k.line, "CELL_TYPES before CELLS");
    if (static_cast<std::size_t>(n) != content_.cell_count())
      c_.fail_at_line(k.line, "CELL_TYPES has " + std::to_string(n) + " cells but CELLS has " +
                                  std::to_string(content_.cell_count()));
    VtkValueType int32 = *vtk_value_type("int");
    VtkValues v(c_, binary_, int32, n, k.line, "CELL_TYPES");
    content_.cell_types.resize(static_cast<std::size_t>(n));
    for (std::size_t cell = 0; cell < static_cast<std::size_t>(n); ++cell) {
      std::int64_t t = v.next_int();
      std::size_t points = static_cast<std::size_t>(content_.offsets[cell + 1] - content_.offsets[cell]);
      std::size_t expected = 1;
      if (t != kVtkVertex) {
        auto et = t >= 0 && t < 100 ? element_type_of_vtk_cell(static_cast<int>(t)) : std::nullopt;
        if (!et)
          v.fail("cell " + std::to_string(cell) + " has VTK cell type " + std::to_string(t) + " (" +
                 vtk_cell_type_name(static_cast<int>(std::clamp<std::int64_t>(t, -1, 100))) +
                 "); pam reads vertex (1), line (3), triangle (5), quad (9), tetra (10) and hexahedron (12)");
        expected = static_cast<std::size_t>(nodes_per_element(*et));
      }
      if (points != expected)
        v.fail("cell " + std::to_string(cell) + " is a VTK " + vtk_cell_type_name(static_cast<int>(t)) + " with " +
               std::to_string(points) + " points; it needs " + std::to_string(expected));
      content_.cell_types[cell] = static_cast<int>(t);
    }
    content_.have_types = true;
  }

  void start_section(const KeywordLine& k) {
    std::int64_t n = arg_int(k, 0, 0, kMaxIndexCount, "a count");
    if (k.keyword == "POINT_DATA") {
      if (!content_.have_points) c_.fail_at_line(k.line, "POINT_DATA before POINTS");
      if (static_cast<std::size_t>(n) != content_.point_count())
        c_.fail_at_line(k.line, "POINT_DATA has " + std::to_string(n) + " values but the file has " +
                                    std::to_string(content_.point_count()) + " points");
      section_ = Section::Point;
    } else {
      if (!content_.have_cells) c_.fail_at_line(k.line, "CELL_DATA before CELLS");
      if (static_cast<std::size_t>(n) != content_.cell_count())
        c_.fail_at_line(k.line, "CELL_DATA has " + std::to_string(n) + " values but the file has " +
                                    std::to_string(content_.cell_count()) + " cells");
      section_ = Section::Cell;
    }
    section_count_ = n;
  }

  void require_section(const KeywordLine& k) {
    if (section_ == Section::None)
      c_.fail_at_line(k.line, std::string(k.keyword) + " outside POINT_DATA or CELL_DATA");
  }

  void store(RawArray a) {
    (section_ == Section::Point ? content_.point_arrays : content_.cell_arrays).push_back(std::move(a));
  }

  RawArray read_array(const std::string& name, int components, std::int64_t tuples, const VtkValueType& type,
                      std::int64_t line, const std::string& what) {
    RawArray a;
    a.name = name;
    a.components = components;
    a.integer = type.integer;
    a.line = line;
    std::int64_t count = tuples * components;
    VtkValues v(c_, binary_, type, count, line, what);
    a.values.resize(static_cast<std::size_t>(count));
    for (auto& x : a.values) x = v.next();
    return a;
  }

  // SCALARS name type [components] (+ LOOKUP_TABLE), VECTORS/NORMALS/TENSORS
  // name type, TEXTURE_COORDINATES name dim type. fixed_components 0 means
  // SCALARS, -1 TEXTURE_COORDINATES.
  void read_attribute(const KeywordLine& k, int fixed_components) {
    require_section(k);
    if (k.args.empty()) c_.fail_at_line(k.line, std::string(k.keyword) + " needs a name");
    std::string name = vtk_decode_name(k.args[0]);
    int components = fixed_components;
    VtkValueType type;
    if (fixed_components == -1) {
      components = static_cast<int>(arg_int(k, 1, 1, 3, "a texture dimension"));
      type = arg_type(k, 2);
    } else {
      type = arg_type(k, 1);
      if (fixed_components == 0)
        components = k.args.size() > 2 ? static_cast<int>(arg_int(k, 2, 1, 4, "a component count")) : 1;
    }
    if (fixed_components == 0 && next_bytes_are("LOOKUP_TABLE")) next_keyword_line();
    // The decoded name may hold any byte (%0A is a newline): shown printable.
    store(read_array(name, components, section_count_, type, k.line,
                     std::string(k.keyword) + " " + printable_token(name)));
  }

  void read_field(const KeywordLine& k) {
    std::int64_t arrays = arg_int(k, 1, 0, 1 << 20, "an array count");
    for (std::int64_t i = 0; i < arrays; ++i) {
      std::string_view raw_name = c_.next_token();
      std::int64_t line = c_.line();
      std::string name = vtk_decode_name(raw_name);
      auto words = split_words(c_.rest_of_line());
      KeywordLine a{raw_name, words, line};
      int components = static_cast<int>(arg_int(a, 0, 1, 1 << 20, "a component count"));
      std::int64_t tuples = arg_int(a, 1, 0, kMaxIndexCount, "a tuple count");
      VtkValueType type = arg_type(a, 2);
      if (section_ != Section::None && tuples != section_count_)
        c_.fail_at_line(line, "FIELD array '" + printable_token(name) + "' has " + std::to_string(tuples) + " tuples but " +
                                  (section_ == Section::Point ? "POINT_DATA" : "CELL_DATA") + " has " +
                                  std::to_string(section_count_));
      RawArray arr = read_array(name, components, tuples, type, line, "FIELD array " + printable_token(name));
      if (section_ != Section::None) store(std::move(arr));
      // A dataset-level FIELD (before POINTS: TIME, CYCLE, ...) is not mesh data.
    }
  }

  // A named colour table (4 values per entry): read past, it is not mesh data.
  void read_lookup_table(const KeywordLine& k) {
    std::int64_t n = arg_int(k, 1, 0, kMaxIndexCount / 4, "a table size");
    VtkValueType type = *vtk_value_type(binary_ ? "unsigned_char" : "float");
    VtkValues v(c_, binary_, type, 4 * n, k.line, "LOOKUP_TABLE");
    for (std::int64_t i = 0; i < 4 * n; ++i) v.next();
  }

  void read_color_scalars(const KeywordLine& k) {
    require_section(k);
    if (k.args.empty()) c_.fail_at_line(k.line, "COLOR_SCALARS needs a name");
    int components = static_cast<int>(arg_int(k, 1, 1, 4, "a component count"));
    VtkValueType type = *vtk_value_type(binary_ ? "unsigned_char" : "float");
    store(read_array(vtk_decode_name(k.args[0]), components, section_count_, type, k.line, "COLOR_SCALARS"));
  }

  // VTK 5.1 writes "METADATA" + "INFORMATION n" + key lines, ended by a blank line.
  void skip_metadata() {
    while (c_.remaining_bytes() > 0) {
      std::string_view line = c_.rest_of_line();
      if (split_words(line).empty()) break;
    }
  }

  void warn(const std::string& msg) {
    if (warnings_) warnings_->push_back(msg);
  }

  Ref to_ref(double v, const RawArray& a, std::size_t i, const char* what) {
    if (!(v == std::floor(v)) || v < std::numeric_limits<Ref>::min() || v > std::numeric_limits<Ref>::max())
      c_.fail_at_line(a.line, "medit:ref value " + std::to_string(v) + " of " + what + " " + std::to_string(i) +
                                  " is not a 32-bit integer");
    return static_cast<Ref>(v);
  }

  Mesh assemble() {
    if (!content_.have_points) c_.fail("no POINTS section");
    if (content_.have_cells && !content_.have_types) c_.fail("CELLS without CELL_TYPES");
    Mesh mesh;
    const std::size_t n = content_.point_count();
    mesh.coords = std::move(content_.coords);
    mesh.node_refs.assign(n, 0);

    // cells2elements: a cell's position in the all-elements order, or
    // kNoIndex for VTK_VERTEX cells (corners).
    const std::size_t cells = content_.cell_count();
    std::array<std::size_t, kElementTypeCount> per_type{};
    for (int t : content_.cell_types)
      if (auto et = element_type_of_vtk_cell(t)) ++per_type[static_cast<int>(*et)];
    std::array<std::size_t, kElementTypeCount> next{};
    std::size_t off = 0;
    for (int t = 0; t < kElementTypeCount; ++t) {
      next[t] = off;
      off += per_type[t];
      mesh.blocks[t].nodes.reserve(per_type[t] * nodes_per_element(mesh.blocks[t].type));
      mesh.blocks[t].refs.reserve(per_type[t]);
    }
    const std::size_t elements = off;
    std::vector<std::int64_t> cells2elements(cells, kNoIndex);
    std::vector<std::size_t> vertex_cells;
    for (std::size_t cell = 0; cell < cells; ++cell) {
      const Index* nodes = content_.connectivity.data() + content_.offsets[cell];
      if (auto et = element_type_of_vtk_cell(content_.cell_types[cell])) {
        cells2elements[cell] = static_cast<std::int64_t>(next[static_cast<int>(*et)]++);
        mesh.block(*et).add(nodes, 0);
      } else {
        vertex_cells.push_back(cell);
        mesh.corners.push_back(nodes[0]);
      }
    }

    bool have_point_refs = false;
    for (RawArray& a : content_.point_arrays) {
      if (a.name == "medit:ref" && a.components == 1) {
        for (std::size_t i = 0; i < n; ++i) mesh.node_refs[i] = to_ref(a.values[i], a, i, "point");
        have_point_refs = true;
      } else {
        mesh.set_point_data(DataArray{a.name, a.components, a.integer, std::move(a.values)});
      }
    }

    for (RawArray& a : content_.cell_arrays) {
      const std::size_t k = static_cast<std::size_t>(a.components);
      if (a.name == "medit:ref" && k == 1) {
        for (std::size_t cell = 0; cell < cells; ++cell) {
          Ref r = to_ref(a.values[cell], a, cell, "cell");
          if (cells2elements[cell] == kNoIndex) continue;
          std::size_t e = static_cast<std::size_t>(cells2elements[cell]);
          ElementType et = *element_type_of_vtk_cell(content_.cell_types[cell]);
          mesh.block(et).refs[e - mesh.cell_offset(et)] = r;
        }
        std::size_t disagreeing = 0;
        for (std::size_t c = 0; c < vertex_cells.size(); ++c) {
          Ref r = to_ref(a.values[vertex_cells[c]], a, vertex_cells[c], "cell");
          Index node = mesh.corners[c];
          if (!have_point_refs) mesh.node_refs[node] = r;
          else if (mesh.node_refs[node] != r) ++disagreeing;
        }
        if (disagreeing)
          warn(std::to_string(disagreeing) +
               " VTK_VERTEX cells have a medit:ref that differs from their point's; the point's ref is kept");
        continue;
      }
      DataArray d{a.name, a.components, a.integer, std::vector<double>(elements * k)};
      std::size_t dropped = 0;
      for (std::size_t cell = 0; cell < cells; ++cell) {
        const double* src = a.values.data() + cell * k;
        if (cells2elements[cell] == kNoIndex) {
          for (std::size_t j = 0; j < k; ++j)
            if (src[j] != 0) {
              ++dropped;
              break;
            }
          continue;
        }
        std::copy(src, src + k, d.values.data() + static_cast<std::size_t>(cells2elements[cell]) * k);
      }
      if (dropped)
        warn("cell data '" + printable_token(a.name) + "' is not zero on " + std::to_string(dropped) +
             " VTK_VERTEX cells; corners carry no cell data, so those values are dropped");
      mesh.set_cell_data(std::move(d));
    }

    // meshio drops a MEDIT mesh's Corners when it writes VTK but keeps the
    // node refs as medit:ref, and in pam's files (ARCHITECTURE §2.1) a node
    // ref is nonzero only at a corner, where it is the vertex id: the nodes
    // of edge elements with a nonzero ref are the corners such a file lost.
    if (vertex_cells.empty() && have_point_refs) {
      std::vector<std::uint8_t> on_edge(n, 0);
      for (Index v : mesh.block(ElementType::Edge).nodes) on_edge[static_cast<std::size_t>(v)] = 1;
      for (std::size_t i = 0; i < n; ++i)
        if (on_edge[i] && mesh.node_refs[i] != 0) mesh.corners.push_back(static_cast<Index>(i));
      if (!mesh.corners.empty())
        warn("no VTK_VERTEX cells: " + std::to_string(mesh.corners.size()) +
             " nodes of edge elements with a nonzero medit:ref point value are taken as the model's vertices "
             "(corners), as in a MEDIT mesh meshio converted");
    }

    // VTK always stores x, y, z: a mesh is taken as 2D when every z is 0 and
    // no cell is a tetrahedron or hexahedron (what a planar MEDIT
    // "Dimension 2" mesh becomes when written to VTK).
    bool planar = true;
    for (std::size_t i = 0; i < n && planar; ++i) planar = mesh.coords[3 * i + 2] == 0.0;
    mesh.dimension = planar && mesh.top_dimension() < 3 ? 2 : 3;
    return mesh;
  }

  MixedCursor c_;
  std::vector<std::string>* warnings_;
  bool binary_ = false;
  std::int64_t points_line_ = 0;
  VtkContent content_;
  Section section_ = Section::None;
  std::int64_t section_count_ = 0;
};

}  // namespace

// Reads a VTK legacy unstructured grid (see the top of this file).
Mesh read_vtk_legacy(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings) {
  return read_vtk_legacy(bytes, path, warnings, ReadOptions{});
}

Mesh read_vtk_legacy(std::string_view bytes, const std::string& path, std::vector<std::string>* warnings,
                     const ReadOptions& options) {
  if (bytes.empty()) throw_bad_input("cannot read mesh", path, 0, "empty file");
  Mesh mesh = VtkReader(bytes, path, warnings).read();
  check_read_mesh(mesh, path, options);
  return mesh;
}

}  // namespace pam
