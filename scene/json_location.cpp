// scene/json_location.cpp — where a JSON value sits: nlohmann's SAX interface re-reads the text through an
// iterator that counts what the parser has read, following the path of the value being read.
#include "scene/json_location.h"

#include <fmt/format.h>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>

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

}  // namespace

size_t locate(std::string_view text, const JsonPath& path) { return read_with_locator(text, path).found(); }

std::optional<ParseFailure> first_parse_error(std::string_view text) {
  const Locator l = read_with_locator(text, std::nullopt);
  if (l.error().empty()) return std::nullopt;
  return ParseFailure{l.error_position() ? l.error_position() - 1 : 0, l.error()};
}

}  // namespace brdf::scene
