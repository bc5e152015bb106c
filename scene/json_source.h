// scene/json_source.h — a JSON text and the name of the file it came from: parsing whose errors carry the
// line and column, and errors about a value that name its path and the line and column where it is written.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "scene/json_location.h"

namespace brdf::scene {

class JsonSource {
 public:
  // |text| must outlive this object.
  JsonSource(std::string name, std::string_view text) : name_(std::move(name)), text_(text) {}

  const std::string& name() const { return name_; }

  // The document; malformed JSON throws SceneError("NAME:LINE:COLUMN: invalid JSON: ...").
  nlohmann::json parse() const;

  // The same, keeping only the top-level members named in |keep|: the others are read (and checked) but
  // never built, which halves the time of a large glTF whose bulk is nodes and accessors. A document that is
  // not an object gives null.
  nlohmann::json parse_members(const std::vector<std::string_view>& keep) const;

  // Throws SceneError("NAME:LINE:COLUMN: PATH: WHAT"), the position that of |path| (NAME: PATH: WHAT
  // when it cannot be found).
  [[noreturn]] void fail(const JsonPath& path, const std::string& what) const;

 private:
  std::string name_;
  std::string_view text_;
};

}  // namespace brdf::scene
