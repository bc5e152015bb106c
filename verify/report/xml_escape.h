// verify/report/xml_escape.h — text made safe inside XML and HTML (JUnit, SVG, the report page): & < > " escaped.
#pragma once
#include <string>

namespace brdf::verify {

inline std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace brdf::verify
