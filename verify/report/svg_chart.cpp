// verify/report/svg_chart.cpp — log-log scatter, Pareto front and legend as SVG (see svg_chart.h).
#include "verify/report/svg_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "verify/report/xml_escape.h"

namespace brdf::verify {
namespace {

// A log10 axis over [10^lo, 10^hi] (whole decades) mapped onto [a, b] pixels.
struct LogAxis {
  int lo, hi;
  double a, b;
  double at(double v) const { return a + (std::log10(v) - lo) / (hi - lo) * (b - a); }
};

LogAxis axis_over(double min, double max, double a, double b) {
  const int lo = static_cast<int>(std::floor(std::log10(min)));
  int hi = static_cast<int>(std::ceil(std::log10(max)));
  if (hi <= lo) hi = lo + 1;
  return {lo, hi, a, b};
}

std::string decade(int e) {
  if (e >= 0 && e <= 3) return fmt::format("{}", static_cast<long long>(std::pow(10, e)));
  if (e < 0 && e >= -3) return fmt::format("{}", std::pow(10, e));
  return fmt::format("1e{}", e);
}

constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                    "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

}  // namespace

std::vector<size_t> pareto_front(const std::vector<ChartPoint>& points) {
  std::vector<size_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return points[a].cost != points[b].cost ? points[a].cost < points[b].cost : points[a].error < points[b].error;
  });
  std::vector<size_t> front;
  for (size_t i : order)
    if (front.empty() || points[i].error < points[front.back()].error) front.push_back(i);
  return front;
}

std::string svg_chart(const std::vector<ChartPoint>& points, const ChartOptions& o) {
  // The bottom margin holds the floor (0), the tick labels and the axis label below them.
  const double left = 70, right = o.width - 230.0, top = 40, bottom = o.height - 66.0;
  double cmin = 1, cmax = 10, emin = 1, emax = 10;
  bool first = true;
  for (const ChartPoint& p : points) {
    cmin = first ? p.cost : std::min(cmin, p.cost), cmax = first ? p.cost : std::max(cmax, p.cost);
    if (p.error > 0) emin = std::min(emin, p.error), emax = std::max(emax, p.error);
    first = false;
  }
  const LogAxis x = axis_over(cmin, cmax, left, right);
  const LogAxis yaxis = axis_over(std::min(emin, 1.0), emax, bottom, top);
  const double floor_y = bottom + 18;  // where an error of 0 is drawn, below the first decade
  auto y_of = [&](double e) { return e > 0 ? yaxis.at(e) : floor_y; };
  std::map<std::string, const char*> colour;
  for (const ChartPoint& p : points)
    if (!colour.count(p.series)) colour[p.series] = kColours[colour.size() % std::size(kColours)];

  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<title>{}</title>\n"
      "<text x=\"{}\" y=\"20\" font-size=\"14\" font-weight=\"bold\">{}</text>\n",
      o.width, o.height, o.width, o.height, xml_escape(o.title), left, xml_escape(o.title));
  // Axes, decades and their grid.
  s += fmt::format(
      "<g stroke=\"#444\"><line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\"/>"
      "<line x1=\"{0}\" y1=\"{3}\" x2=\"{0}\" y2=\"{4}\"/></g>\n",
      left, right, floor_y + 8, top, floor_y + 8);
  for (int e = x.lo; e <= x.hi; ++e)
    s += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
        "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
        x.at(std::pow(10, e)), top, floor_y + 8, floor_y + 22, decade(e));
  for (int e = yaxis.lo; e <= yaxis.hi; ++e)
    s += fmt::format(
        "<line x1=\"{0}\" y1=\"{2:.1f}\" x2=\"{1}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
        "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
        left, right, yaxis.at(std::pow(10, e)), left - 6, yaxis.at(std::pow(10, e)) + 4, decade(e));
  s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">0</text>\n", left - 6, floor_y + 4);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (left + right) / 2, o.height - 8,
                   xml_escape(o.x_label));
  s += fmt::format("<text transform=\"translate(16 {:.1f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                   (top + bottom) / 2, xml_escape(o.y_label));
  // The Pareto front, as steps from one point to the next.
  const std::vector<size_t> front = pareto_front(points);
  if (!front.empty()) {
    std::string path;
    for (size_t k = 0; k < front.size(); ++k) {
      const ChartPoint& p = points[front[k]];
      if (k) path += fmt::format(" {:.1f},{:.1f}", x.at(p.cost), y_of(points[front[k - 1]].error));
      path += fmt::format(" {:.1f},{:.1f}", x.at(p.cost), y_of(p.error));
    }
    s += fmt::format(
        "<polyline class=\"pareto\" points=\"{}\" fill=\"none\" stroke=\"#888\" "
        "stroke-dasharray=\"4 3\"/>\n",
        path.substr(1));
  }
  // The points, each with its numbers on hover, and its label: once for the points of one label that lie
  // within 12 px of each other (a term's backends often coincide), so no label is drawn over itself; and
  // where the label would cover one already drawn, below or left of its point instead (the first of the four
  // places that is free; above right when none is).
  std::vector<std::tuple<std::string, double, double>> labelled;
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> boxes;
  for (const ChartPoint& p : points) {
    const double cx = x.at(p.cost), cy = y_of(p.error);
    const bool drawn = std::any_of(labelled.begin(), labelled.end(), [&](const auto& l) {
      return std::get<0>(l) == p.label && std::hypot(std::get<1>(l) - cx, std::get<2>(l) - cy) < 12;
    });
    std::string text;
    if (!drawn) {
      labelled.emplace_back(p.label, cx, cy);
      const double w = 6.2 * static_cast<double>(p.label.size());  // 11 px sans-serif, about 6.2 px a character
      struct Place {
        double dx, dy;
        bool end;
      };
      const Place places[] = {{6, -5, false}, {6, 14, false}, {-6, -5, true}, {-6, 14, true}};
      auto box = [&](const Place& q) {
        const double x0 = q.end ? cx + q.dx - w : cx + q.dx;
        return Box{x0, cy + q.dy - 10, x0 + w, cy + q.dy + 2};
      };
      auto free = [&](const Box& b) {
        return std::none_of(boxes.begin(), boxes.end(),
                            [&](const Box& o) { return b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1; });
      };
      const Place* at = &places[0];
      for (const Place& q : places)
        if (free(box(q))) {
          at = &q;
          break;
        }
      boxes.push_back(box(*at));
      text = fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\"{}>{}</text>", cx + at->dx, cy + at->dy,
                         at->end ? " text-anchor=\"end\"" : "", xml_escape(p.label));
    }
    s += fmt::format(
        "<g class=\"point\"><circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"><title>{} ({}): cost "
        "{:.4g}, error {:.4g} ULP{}</title></circle>{}</g>\n",
        cx, cy, colour[p.series], xml_escape(p.label), xml_escape(p.series), p.cost, p.error,
        p.detail.empty() ? "" : "; " + xml_escape(p.detail), text);
  }
  // Legend.
  double ly = top;
  for (const auto& [series, c] : colour) {
    s += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/><text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
        right + 20, ly, c, right + 30, ly + 4, xml_escape(series));
    ly += 16;
  }
  s += fmt::format(
      "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#888\" "
      "stroke-dasharray=\"4 3\"/><text x=\"{3:.1f}\" y=\"{4:.1f}\">Pareto front</text>\n",
      right + 14, ly, right + 26, right + 30, ly + 4);
  s += "</svg>\n";
  return s;
}

}  // namespace brdf::verify
