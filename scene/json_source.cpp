// scene/json_source.cpp — JSON parsing whose errors carry the line and column (json_location finds them),
// and the member filter that builds only the top-level members a reader asks for.
#include "scene/json_source.h"

#include <fmt/format.h>
#include <algorithm>
#include <optional>

#include "scene/scene_error.h"

namespace brdf::scene {

namespace {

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

nlohmann::json JsonSource::parse() const {
  try {
    return nlohmann::json::parse(text_);
  } catch (const nlohmann::json::exception& e) {
    const std::optional<ParseFailure> f = first_parse_error(text_);
    if (!f) throw SceneError(fmt::format("{}: invalid JSON: {}", name_, without_prefix(e.what())));
    const TextPosition p = position_at(text_, f->offset);
    throw SceneError(fmt::format("{}:{}:{}: invalid JSON: {}", name_, p.line, p.column, without_prefix(f->message)));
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
