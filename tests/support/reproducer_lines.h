// tests/support/reproducer_lines.h — reading a reproducer line back: its inputs and one named value, as
// the floats their hex spells.
#pragma once
#include <doctest/doctest.h>

#include <bit>
#include <cstdint>
#include <regex>
#include <string>
#include <vector>

namespace brdf::test {

// The hex inputs of a reproducer line (before its first " |"), in stream order.
inline std::vector<float> inputs_of(const std::string& line) {
  std::vector<float> v;
  std::regex re(R"(([A-Za-z0-9_.]+)=0x([0-9a-f]{8}))");
  std::string head = line.substr(0, line.find(" |"));
  for (std::sregex_iterator it(head.begin(), head.end(), re), end; it != end; ++it)
    v.push_back(std::bit_cast<float>(static_cast<uint32_t>(std::stoul((*it)[2], nullptr, 16))));
  return v;
}

// The value " |name|=0x..." of the line (the first one); fails the test when there is none.
inline float field(const std::string& line, const std::string& name) {
  std::smatch m;
  REQUIRE(std::regex_search(line, m, std::regex(" " + name + "=0x([0-9a-f]{8})")));
  return std::bit_cast<float>(static_cast<uint32_t>(std::stoul(m[1], nullptr, 16)));
}

}  // namespace brdf::test
