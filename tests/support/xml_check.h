// tests/support/xml_check.h — whether a text is well-formed XML, for the report's SVG charts (no XML library in the
// project: the charts use elements, quoted attributes, text and the five predefined entities only).
#pragma once
#include <algorithm>
#include <string>
#include <vector>

namespace brdf::test {

// Well-formed XML (the subset the charts use): balanced, properly nested tags with quoted attributes, no
// bare '<' or '&' in text; returns the first problem, or "" when there is none.
inline std::string xml_problem(const std::string& s) {
  std::vector<std::string> open;
  size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '&') {
      const size_t semi = s.find(';', i);
      const std::string e = semi == std::string::npos ? "" : s.substr(i, semi - i + 1);
      if (e != "&lt;" && e != "&gt;" && e != "&amp;" && e != "&quot;" && e != "&apos;")
        return "bad entity at " + s.substr(i, 10);
      i = semi + 1;
      continue;
    }
    if (s[i] != '<') {
      ++i;
      continue;
    }
    const size_t end = s.find('>', i);
    if (end == std::string::npos) return "unclosed tag";
    std::string tag = s.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) return "unbalanced quotes in <" + tag + ">";
    if (tag.find('<') != std::string::npos) return "'<' inside <" + tag + ">";
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return "</" + tag.substr(1) + "> closes nothing open";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n")));
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> left open";
}

}  // namespace brdf::test
