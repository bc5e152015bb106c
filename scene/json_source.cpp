// scene/json_source.cpp — JSON parsing with line and column in its errors, and the position of a value
// found by re-reading the text with nlohmann's SAX interface through an iterator that counts what the
// parser has read.
#include "scene/json_source.h"

#include <fmt/format.h>
#include <algorithm>
#include <iterator>
#include <optional>

#include "scene/scene_error.h"

namespace brdf::scene {

JsonPath JsonPath::operator/(std::string key) const {
  JsonPath p = *this;
  p.parts_.emplace_back(std::move(key));
  return p;
}

JsonPath JsonPath::operator[](size_t index) const {
  JsonPath p = *this;
  p.parts_.emplace_back(index);
  return p;
}

std::string JsonPath::str() const {
  std::string s;
  for (const auto& part : parts_) {
    if (const std::string* key = std::get_if<std::string>(&part))
      s += (s.empty() ? "" : ".") + *key;
    else
      s += fmt::format("[{}]", std::get<size_t>(part));
  }
  return s.empty() ? "(top level)" : s;
}

TextPosition position_at(std::string_view text, size_t offset) {
  TextPosition p;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

namespace {

// A forward iterator over the text that records how far the parser has read (nlohmann's lexer reads one
// character ahead after a number, never more).
struct CountingIterator {
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* p;
  const char* base;
  size_t* consumed;

  reference operator*() const { return *p; }
  CountingIterator& operator++() {
    ++p;
    *consumed = static_cast<size_t>(p - base);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator t = *this;
    ++*this;
    return t;
  }
  bool operator==(const CountingIterator& o) const { return p == o.p; }
};

using Part = std::variant<std::string, size_t>;
constexpr size_t kBeforeFirst = static_cast<size_t>(-1);  // an array's index before its first element

// SAX handler: follows the path of the value being read, stops where it equals |target| (recording
// where that key or element begins) or at a parse error (recording its position).
class Locator {
 public:
  Locator(std::string_view text, const size_t& consumed, std::optional<JsonPath> target)
      : text_(text), consumed_(consumed), target_(std::move(target)) {}

  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(nlohmann::json::number_integer_t) { return value(); }
  bool number_unsigned(nlohmann::json::number_unsigned_t) { return value(); }
  bool number_float(nlohmann::json::number_float_t, const std::string&) { return value(); }
  bool string(std::string&) { return value(); }
  bool binary(nlohmann::json::binary_t&) { return value(); }
  bool start_object(size_t) { return open(Part(std::string())); }
  bool start_array(size_t) { return open(Part(kBeforeFirst)); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& k) {
    path_.back() = k;
    return check();
  }
  bool parse_error(size_t position, const std::string&, const nlohmann::detail::exception& e) {
    error_position_ = position;
    error_ = e.what();
    return false;
  }

  size_t found() const { return found_; }
  size_t error_position() const { return error_position_; }
  const std::string& error() const { return error_; }

 private:
  bool value() {
    if (!path_.empty() && std::holds_alternative<size_t>(path_.back())) ++std::get<size_t>(path_.back());
    return check();
  }
  bool open(Part first) {
    if (!value()) return false;
    path_.push_back(std::move(first));
    return true;
  }
  bool close() {
    path_.pop_back();
    mark_ = consumed_;
    return true;
  }
  // Stops the parse where the path is the target; else notes where the next token's search begins.
  bool check() {
    if (target_ && path_ == target_->parts()) {
      size_t at = mark_;
      while (at < text_.size() && std::string_view(" \t\r\n,:").find(text_[at]) != std::string_view::npos) ++at;
      found_ = at;
      return false;
    }
    mark_ = consumed_;
    return true;
  }

  std::string_view text_;
  const size_t& consumed_;
  std::optional<JsonPath> target_;
  std::vector<Part> path_;
  size_t mark_ = 0;
  size_t found_ = std::string_view::npos;
  size_t error_position_ = 0;
  std::string error_;
};

Locator read_with_locator(std::string_view text, std::optional<JsonPath> target) {
  size_t consumed = 0;
  Locator locator(text, consumed, std::move(target));
  CountingIterator first{text.data(), text.data(), &consumed}, last{text.data() + text.size(), text.data(), &consumed};
  nlohmann::json::sax_parse(first, last, &locator);
  return locator;
}

// nlohmann's message without its "[json.exception.parse_error.101] " prefix and its own "parse error at
// line 3, column 14: " (the position is given from the text instead), e.g. "syntax error while parsing
// value - invalid literal; last read: 'N'" or "number overflow parsing '1e999'".
std::string without_prefix(std::string what) {
  if (what.rfind("[json.exception.", 0) == 0 && what.find("] ") != std::string::npos)
    what = what.substr(what.find("] ") + 2);
  if (what.rfind("parse error", 0) == 0 && what.find(": ") != std::string::npos)
    what = what.substr(what.find(": ") + 2);
  return what;
}

// SAX handler: builds the top-level members in |keep| with nlohmann's own DOM builder and passes over the
// rest, following only the nesting depth.
class MemberFilter {
 public:
  using DomBuilder = nlohmann::detail::json_sax_dom_parser<nlohmann::json>;
  MemberFilter(nlohmann::json& root, const std::vector<std::string_view>& keep) : root_(root), keep_(keep) {}

  bool null() {
    return scalar([](DomBuilder& b) { return b.null(); });
  }
  bool boolean(bool v) {
    return scalar([&](DomBuilder& b) { return b.boolean(v); });
  }
  bool number_integer(nlohmann::json::number_integer_t v) {
    return scalar([&](DomBuilder& b) { return b.number_integer(v); });
  }
  bool number_unsigned(nlohmann::json::number_unsigned_t v) {
    return scalar([&](DomBuilder& b) { return b.number_unsigned(v); });
  }
  bool number_float(nlohmann::json::number_float_t v, const std::string& s) {
    return scalar([&](DomBuilder& b) { return b.number_float(v, s); });
  }
  bool string(std::string& v) {
    return scalar([&](DomBuilder& b) { return b.string(v); });
  }
  bool binary(nlohmann::json::binary_t& v) {
    return scalar([&](DomBuilder& b) { return b.binary(v); });
  }
  bool start_object(size_t n) {
    if (depth_ == 0) {
      root_ = nlohmann::json::object();
      return ++depth_ > 0;
    }
    ++depth_;
    return !builder_ || builder_->start_object(n);
  }
  bool start_array(size_t n) {
    if (depth_ == 0) return not_object();
    ++depth_;
    return !builder_ || builder_->start_array(n);
  }
  bool end_object() {
    return close([](DomBuilder& b) { return b.end_object(); });
  }
  bool end_array() {
    return close([](DomBuilder& b) { return b.end_array(); });
  }
  bool key(std::string& k) {
    if (depth_ == 1) {
      if (std::find(keep_.begin(), keep_.end(), k) != keep_.end()) builder_.emplace(root_[k]);
      return true;
    }
    return !builder_ || builder_->key(k);
  }
  bool parse_error(size_t, const std::string&, const nlohmann::detail::exception&) { return false; }
  bool stopped_at_non_object() const { return not_object_; }

 private:
  bool not_object() {  // the document is not an object: root stays null, the rest is not read
    not_object_ = true;
    return false;
  }
  template <class F>
  bool scalar(F f) {
    if (depth_ == 0) return not_object();
    if (!builder_) return true;
    const bool ok = f(*builder_);
    if (depth_ == 1) builder_.reset();  // a scalar member is complete
    return ok;
  }
  template <class F>
  bool close(F f) {
    --depth_;
    if (depth_ == 0 || !builder_) return true;
    const bool ok = f(*builder_);
    if (depth_ == 1) builder_.reset();  // the member's object or array is complete
    return ok;
  }

  nlohmann::json& root_;
  const std::vector<std::string_view>& keep_;
  std::optional<DomBuilder> builder_;
  int depth_ = 0;
  bool not_object_ = false;
};

}  // namespace

size_t locate(std::string_view text, const JsonPath& path) { return read_with_locator(text, path).found(); }

nlohmann::json JsonSource::parse() const {
  try {
    return nlohmann::json::parse(text_);
  } catch (const nlohmann::json::exception& e) {
    const Locator l = read_with_locator(text_, std::nullopt);
    if (l.error().empty()) throw SceneError(fmt::format("{}: invalid JSON: {}", name_, without_prefix(e.what())));
    const TextPosition p = position_at(text_, l.error_position() ? l.error_position() - 1 : 0);
    throw SceneError(fmt::format("{}:{}:{}: invalid JSON: {}", name_, p.line, p.column, without_prefix(l.error())));
  }
}

nlohmann::json JsonSource::parse_members(const std::vector<std::string_view>& keep) const {
  nlohmann::json root;
  MemberFilter filter(root, keep);
  if (nlohmann::json::sax_parse(text_, &filter) || filter.stopped_at_non_object()) return root;
  return parse();  // malformed: parse() throws with the line and column
}

void JsonSource::fail(const JsonPath& path, const std::string& what) const {
  const size_t at = locate(text_, path);
  if (at == std::string_view::npos) throw SceneError(fmt::format("{}: {}: {}", name_, path.str(), what));
  const TextPosition p = position_at(text_, at);
  throw SceneError(fmt::format("{}:{}:{}: {}: {}", name_, p.line, p.column, path.str(), what));
}

}  // namespace brdf::scene
