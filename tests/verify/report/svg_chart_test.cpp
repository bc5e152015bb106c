// tests/verify/report/svg_chart_test.cpp — verify/report/svg_chart.h: the Pareto front of a hand-made set,
// one circle and hover text per point, decade ticks on both log axes, 0 on the floor, XML escaping, one label
// for coinciding points.
#include "verify/report/svg_chart.h"

#include <doctest/doctest.h>

#include <string>

using namespace brdf;

namespace {
size_t count(const std::string& s, const std::string& part) {
  size_t n = 0;
  for (size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1)) ++n;
  return n;
}
const std::vector<verify::ChartPoint> kPoints = {{"A", "fp32", 1, 100, ""},
                                                 {"B", "fp32", 10, 10, ""},
                                                 {"C", "fp16", 100, 1, ""},
                                                 {"D", "fp16", 10, 1000, ""},
                                                 {"E", "fp32", 1000, 0, "exact"}};
}  // namespace

TEST_CASE("svg_chart_test: the Pareto front keeps the points nothing beats on both cost and error") {
  // D (10, 1000) is beaten by B (10, 10); C (100, 1) by nothing; E (1000, 0) has the least error.
  CHECK(verify::pareto_front(kPoints) == std::vector<size_t>{0, 1, 2, 4});
  CHECK(verify::pareto_front({}).empty());
  // Equal cost: the smaller error; equal on both: the first.
  CHECK(verify::pareto_front({{"x", "s", 5, 2, ""}, {"y", "s", 5, 1, ""}, {"z", "s", 5, 1, ""}}) ==
        std::vector<size_t>{1});
}

TEST_CASE("svg_chart_test: points, hover text, log axes, legend and escaping") {
  std::vector<verify::ChartPoint> points = kPoints;
  points[0].label = "a<b&c";
  const std::string svg = verify::svg_chart(points, {.title = "D: error against cost"});
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  CHECK(count(svg, "<g class=\"point\">") == 5);
  CHECK(count(svg, "<circle") == 5 + 2);  // the points and one per series in the legend
  CHECK(svg.find("<title>a&lt;b&amp;c (fp32): cost 1, error 100 ULP</title>") != std::string::npos);
  CHECK(svg.find("<title>E (fp32): cost 1000, error 0 ULP; exact</title>") != std::string::npos);
  for (const char* tick : {">1</text>", ">10</text>", ">100</text>", ">1000</text>", ">0</text>"})
    CHECK_MESSAGE(svg.find(tick) != std::string::npos, tick);
  CHECK(count(svg, "<polyline class=\"pareto\"") == 1);
  CHECK(svg.find(">Pareto front</text>") != std::string::npos);
  CHECK(svg.find("cost (ALU operations, log)") != std::string::npos);
  CHECK(svg.find("max error (ULP, log)") != std::string::npos);
  CHECK(svg.find("a<b") == std::string::npos);
  CHECK(svg.substr(svg.size() - 7) == "</svg>\n");
}

TEST_CASE("svg_chart_test: a label is drawn once for its coinciding points, ticks past 1000 as 1eN") {
  const std::string svg = verify::svg_chart(
      {{"T", "glsl", 10, 1e6, ""}, {"T", "hlsl", 10, 1e6, ""}, {"T", "cpp", 100, 1, ""}, {"U", "cpp", 10, 1e6, ""}},
      {.title = "t"});
  CHECK(count(svg, "<g class=\"point\">") == 4);
  CHECK(count(svg, ">T</text>") == 2);  // once at (10, 1e6), once at (100, 1)
  CHECK(count(svg, ">U</text>") == 1);
  CHECK(svg.find(">1e6</text>") != std::string::npos);
  CHECK(svg.find(">1000000</text>") == std::string::npos);
}

TEST_CASE("svg_chart_test: a label that would cover another goes below its point") {
  // Two points at the same place with different labels: the second label moves 19 px down, below its point.
  const std::string svg =
      verify::svg_chart({{"First", "s", 10, 100, ""}, {"Second", "s", 10, 100, ""}}, {.title = "t"});
  const size_t first = svg.find(">First</text>"), second = svg.find(">Second</text>");
  REQUIRE(first != std::string::npos);
  REQUIRE(second != std::string::npos);
  auto y_of = [&](size_t at) { return std::stod(svg.substr(svg.rfind(" y=\"", at) + 4)); };
  CHECK(y_of(second) - y_of(first) == doctest::Approx(19));
}
