#include "lineage/lineage_text_scan.h"

namespace pam::lineage {
namespace {

constexpr int kMaxDepth = 64;
constexpr int kMaxIntDigits = 18;  // an int64 with room to spare
constexpr int kMaxNumberChars = 40;

class Scan {
 public:
  explicit Scan(std::string_view text) : text_(text) {}

  bool at_end() {
    space();
    return pos_ == text_.size();
  }
  bool take(char c) {
    space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  std::size_t pos() const { return pos_; }

  // A string of printable ASCII without escapes, its quotes consumed.
  bool plain_string(std::string* out) {
    if (!take('"')) return false;
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      const unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c < 0x20 || c > 0x7e || c == '\\') return false;
      ++pos_;
    }
    if (pos_ == text_.size()) return false;
    if (out) out->assign(text_.substr(begin, pos_ - begin));
    ++pos_;
    return true;
  }

  // A JSON value of the plain subset, checked and passed over.
  bool skip_value(int depth) {
    if (depth > kMaxDepth) return false;
    space();
    if (pos_ == text_.size()) return false;
    const char c = text_[pos_];
    if (c == '"') return plain_string(nullptr);
    if (c == '{') {
      ++pos_;
      if (take('}')) return true;
      do {
        if (!plain_string(nullptr) || !take(':') || !skip_value(depth + 1)) return false;
      } while (take(','));
      return take('}');
    }
    if (c == '[') {
      ++pos_;
      if (take(']')) return true;
      do {
        if (!skip_value(depth + 1)) return false;
      } while (take(','));
      return take(']');
    }
    if (c == 't') return word("true");
    if (c == 'f') return word("false");
    if (c == 'n') return word("null");
    return number();
  }

  // An array of integers (-?(0|[1-9][0-9]*), at most kMaxIntDigits digits).
  bool int_array(std::vector<std::int64_t>* out) {
    if (!take('[')) return false;
    out->clear();
    if (take(']')) return true;
    do {
      std::int64_t v = 0;
      space();
      if (!integer(&v)) return false;
      out->push_back(v);
    } while (take(','));
    return take(']');
  }

 private:
  void space() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return;
      ++pos_;
    }
  }

  bool word(std::string_view w) {
    if (text_.substr(pos_, w.size()) != w) return false;
    pos_ += w.size();
    return true;
  }

  bool digit_at(std::size_t i) const { return i < text_.size() && text_[i] >= '0' && text_[i] <= '9'; }

  // -?(0|[1-9][0-9]*) with at most kMaxIntDigits digits, not followed by
  // a fraction or an exponent.
  bool integer(std::int64_t* out) {
    std::size_t i = pos_;
    const bool negative = i < text_.size() && text_[i] == '-';
    if (negative) ++i;
    if (!digit_at(i)) return false;
    std::int64_t v = 0;
    const std::size_t first = i;
    if (text_[i] == '0') {
      ++i;
    } else {
      while (digit_at(i)) {
        if (i - first >= static_cast<std::size_t>(kMaxIntDigits)) return false;
        v = 10 * v + (text_[i] - '0');
        ++i;
      }
    }
    if (i < text_.size() && (text_[i] == '.' || text_[i] == 'e' || text_[i] == 'E' || digit_at(i))) return false;
    *out = negative ? -v : v;
    pos_ = i;
    return true;
  }

  // A JSON number: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]{1,2})?,
  // at most kMaxNumberChars characters.
  bool number() {
    std::size_t i = pos_;
    if (i < text_.size() && text_[i] == '-') ++i;
    if (!digit_at(i)) return false;
    if (text_[i] == '0') {
      ++i;
    } else {
      while (digit_at(i)) ++i;
    }
    if (i < text_.size() && text_[i] == '.') {
      ++i;
      if (!digit_at(i)) return false;
      while (digit_at(i)) ++i;
    }
    if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
      ++i;
      if (i < text_.size() && (text_[i] == '+' || text_[i] == '-')) ++i;
      const std::size_t exponent = i;
      while (digit_at(i)) ++i;
      if (i == exponent || i - exponent > 2) return false;
    }
    if (i - pos_ > static_cast<std::size_t>(kMaxNumberChars)) return false;
    pos_ = i;
    return true;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<ScannedLineage> scan_lineage_text(std::string_view text, const std::set<std::string>& parsed) {
  Scan s(text);
  ScannedLineage out;
  std::set<std::string> seen;
  if (!s.take('{')) return std::nullopt;
  if (!s.take('}')) {
    do {
      std::string key;
      if (!s.plain_string(&key) || !seen.insert(key).second || !s.take(':')) return std::nullopt;
      std::optional<std::vector<std::int64_t>>* ints = key == "node_fate"        ? &out.node_fate
                                                       : key == "node_source"    ? &out.node_source
                                                       : key == "element_source" ? &out.element_source
                                                                                 : nullptr;
      if (ints) {
        ints->emplace();
        if (!s.int_array(&**ints)) return std::nullopt;
        continue;
      }
      const std::size_t begin = s.pos();
      if (!s.skip_value(1)) return std::nullopt;
      if (parsed.count(key)) {
        try {
          out.members[key] = nlohmann::json::parse(text.substr(begin, s.pos() - begin));
        } catch (const nlohmann::json::exception&) {
          return std::nullopt;
        }
      }
    } while (s.take(','));
    if (!s.take('}')) return std::nullopt;
  }
  if (!s.at_end()) return std::nullopt;
  return out;
}

}  // namespace pam::lineage
