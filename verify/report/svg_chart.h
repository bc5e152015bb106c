// verify/report/svg_chart.h — the report's error-against-cost chart (issue 13 item 3) as one self-contained
// SVG: log cost across, log error up, one labelled point per variant × precision × backend, coloured by
// series with a legend, the Pareto front drawn (the points no other point beats on both axes), axes with
// their units, and each point's numbers in a <title> (the browser shows it on hover).
#pragma once
#include <string>
#include <vector>

namespace brdf::verify {

struct ChartPoint {
  std::string label;   // "D_GGX", drawn beside the point
  std::string series;  // "fp32 glsl", one colour per series
  double cost = 0;     // > 0
  double error = 0;    // >= 0; 0 is drawn on the axis floor, labelled "0"
  std::string detail;  // more numbers for the hover text
};

struct ChartOptions {
  std::string title;
  std::string x_label = "cost (ALU operations, log)";
  std::string y_label = "max error (ULP, log)";
  int width = 780, height = 440;  // (the legend takes the 230 px right of the plot)
};

// Indices of the points on the Pareto front (minimal cost and error; ties on both keep the first), by cost.
std::vector<size_t> pareto_front(const std::vector<ChartPoint>& points);

// The chart. Characters special to XML in labels and details are escaped.
std::string svg_chart(const std::vector<ChartPoint>& points, const ChartOptions& options);

}  // namespace brdf::verify
