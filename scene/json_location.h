// scene/json_location.h — where a value sits in a JSON text: its path (keys and indices), the line and
// column of a byte offset, the offset of the value at a path, and where a malformed text first fails.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace brdf::scene {

// Where a value sits in the document: object keys and array indices, outermost first.
class JsonPath {
 public:
  JsonPath operator/(std::string key) const;
  JsonPath operator[](size_t index) const;
  const std::vector<std::variant<std::string, size_t>>& parts() const { return parts_; }
  std::string str() const;  // "materials[0].pbrMetallicRoughness.roughnessFactor"; "(top level)" when empty

 private:
  std::vector<std::variant<std::string, size_t>> parts_;
};

// 1-based line and column (in bytes) of byte |offset| of |text|.
struct TextPosition {
  size_t line = 1, column = 1;
};
TextPosition position_at(std::string_view text, size_t offset);

// The byte offset where the value at |path| begins (for an object member: its key), or npos when the
// text has no such value. Re-reads the text: meant for error messages, not for every value.
size_t locate(std::string_view text, const JsonPath& path);

struct ParseFailure {
  size_t offset;        // of the last character the parser read
  std::string message;  // nlohmann's
};
// Where |text| stops being JSON; none when it is JSON.
std::optional<ParseFailure> first_parse_error(std::string_view text);

}  // namespace brdf::scene
