#include "Bench/AccuracyPlot.h"

#include "Slicing/BitmapFont.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

namespace tv::bench {

namespace {

using Colour = std::array<std::uint8_t, 3>;

const Colour kPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},  {148, 103, 189},
                           {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
constexpr int kMarkers = 4;

class Canvas {
public:
  Canvas(int w, int h) : image{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 3, 255)} {}
  void put(int x, int y, const Colour& c) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::copy(c.begin(), c.end(), image.rgb.begin() + std::ptrdiff_t((std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3));
  }
  void line(int x0, int y0, int x1, int y1, const Colour& c) {
    const int steps = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1});
    for (int i = 0; i <= steps; ++i) put(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, c);
  }
  /// Filled square, hollow square, cross, plus.
  void marker(int x, int y, int shape, const Colour& c) {
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) {
        const bool edge = std::abs(dx) == 3 || std::abs(dy) == 3;
        const bool on = shape == 0 ? true : shape == 1 ? edge : shape == 2 ? std::abs(dx) == std::abs(dy) : (dx == 0 || dy == 0);
        if (on) put(x + dx, y + dy, c);
      }
  }
  void text(int x, int y, const std::string& s, const Colour& c = {0, 0, 0}) { drawPlainText(image, x, y, s, 1, c); }
  /// Text turned a quarter to the left (for a vertical axis label), its bottom-left at (x, y).
  void verticalText(int x, int y, const std::string& s) {
    RgbImage strip{textWidth(s), kGlyphHeight, std::vector<std::uint8_t>(std::size_t(textWidth(s)) * kGlyphHeight * 3, 255)};
    drawPlainText(strip, 0, 0, s, 1, {0, 0, 0});
    for (int sy = 0; sy < strip.height; ++sy)
      for (int sx = 0; sx < strip.width; ++sx)
        if (strip.rgb[(std::size_t(sy) * std::size_t(strip.width) + std::size_t(sx)) * 3] == 0) put(x + sy, y - sx, {0, 0, 0});
  }
  RgbImage image;
};

std::string decadeLabel(int exponent) {
  if (exponent >= 0 && exponent <= 5) return std::to_string(int(std::lround(std::pow(10.0, exponent))));
  if (exponent < 0 && exponent >= -3) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%.*f", -exponent, std::pow(10.0, exponent));
    return buffer;
  }
  return "1e" + std::to_string(exponent);
}

struct Panel {
  int left, top, right, bottom; // the plot area
  std::string xLabel, yLabel;
  std::function<double(const AccuracyRow&)> x, y;
};

void drawPanel(Canvas& c, const Panel& p, const std::vector<AccuracyRow>& rows, const std::map<std::string, int>& modelColour,
               const std::map<std::string, std::map<std::string, int>>& knobMarker) {
  double xLo = 1e300, xHi = -1e300, yLo = 1e300, yHi = -1e300;
  for (const AccuracyRow& r : rows) {
    const double x = p.x(r), y = p.y(r);
    if (!(x > 0) || !(y > 0) || !std::isfinite(x) || !std::isfinite(y)) continue;
    xLo = std::min(xLo, std::log10(x)), xHi = std::max(xHi, std::log10(x));
    yLo = std::min(yLo, std::log10(y)), yHi = std::max(yHi, std::log10(y));
  }
  const Colour black{0, 0, 0}, grid{215, 215, 215};
  c.line(p.left, p.bottom, p.right, p.bottom, black);
  c.line(p.left, p.top, p.left, p.bottom, black);
  c.text((p.left + p.right - textWidth(p.xLabel)) / 2, p.bottom + 22, p.xLabel);
  c.verticalText(p.left - 44, (p.top + p.bottom + textWidth(p.yLabel)) / 2, p.yLabel);
  if (xLo > xHi) {
    c.text(p.left + 10, p.top + 10, "no rows with values here");
    return;
  }
  xLo = std::floor(xLo), xHi = std::max(xLo + 1, std::ceil(xHi - 1e-9));
  yLo = std::floor(yLo), yHi = std::max(yLo + 1, std::ceil(yHi - 1e-9));
  auto px = [&](double v) { return int(std::lround(p.left + (std::log10(v) - xLo) / (xHi - xLo) * (p.right - p.left))); };
  auto py = [&](double v) { return int(std::lround(p.bottom - (std::log10(v) - yLo) / (yHi - yLo) * (p.bottom - p.top))); };
  for (int d = int(xLo); d <= int(xHi); ++d) {
    const int x = px(std::pow(10.0, d));
    if (d > int(xLo)) c.line(x, p.top, x, p.bottom - 1, grid);
    c.line(x, p.bottom, x, p.bottom + 4, black);
    const std::string label = decadeLabel(d);
    c.text(x - textWidth(label) / 2, p.bottom + 8, label);
    for (int m = 2; m <= 9 && d < int(xHi); ++m) c.line(px(m * std::pow(10.0, d)), p.bottom, px(m * std::pow(10.0, d)), p.bottom + 2, black);
  }
  for (int d = int(yLo); d <= int(yHi); ++d) {
    const int y = py(std::pow(10.0, d));
    if (d > int(yLo)) c.line(p.left + 1, y, p.right, y, grid);
    c.line(p.left - 4, y, p.left, y, black);
    const std::string label = decadeLabel(d);
    c.text(p.left - 7 - textWidth(label), y - kGlyphHeight / 2, label);
    for (int m = 2; m <= 9 && d < int(yHi); ++m) c.line(p.left - 2, py(m * std::pow(10.0, d)), p.left, py(m * std::pow(10.0, d)), black);
  }
  // Curves: one per model and knob, joined in sweep order.
  std::map<std::string, std::pair<int, int>> previous;
  for (const AccuracyRow& r : rows) {
    const double x = p.x(r), y = p.y(r);
    if (!(x > 0) || !(y > 0) || !std::isfinite(x) || !std::isfinite(y)) continue;
    const Colour& colour = kPalette[std::size_t(modelColour.at(r.model)) % std::size(kPalette)];
    const int shape = knobMarker.at(r.model).at(r.knob) % kMarkers;
    const int X = px(x), Y = py(y);
    const std::string key = r.model + "/" + r.knob;
    if (auto it = previous.find(key); it != previous.end()) c.line(it->second.first, it->second.second, X, Y, colour);
    c.marker(X, Y, shape, colour);
    previous[key] = {X, Y};
  }
}

} // namespace

RgbImage accuracyPlot(const std::vector<AccuracyRow>& rows, const PlotCaption& caption) {
  bool truth = false;
  for (const AccuracyRow& r : rows) truth = truth || (r.truthRmse > 0 && std::isfinite(r.truthRmse));
  std::map<std::string, int> modelColour;
  std::map<std::string, std::map<std::string, int>> knobMarker;
  std::vector<std::string> modelOrder;
  std::map<std::string, std::vector<std::string>> knobOrder;
  for (const AccuracyRow& r : rows) {
    if (modelColour.emplace(r.model, int(modelColour.size())).second) modelOrder.push_back(r.model);
    if (knobMarker[r.model].emplace(r.knob, int(knobMarker[r.model].size())).second) knobOrder[r.model].push_back(r.knob);
  }
  const int panelW = 420, panelH = 300, marginL = 80, gapX = 90, marginT = 50, gapY = 80, legendW = 330;
  const int panelRows = truth ? 2 : 1;
  const int width = marginL + 2 * panelW + gapX + 40 + legendW, height = marginT + panelRows * panelH + (panelRows - 1) * gapY + 60;
  Canvas c(width, std::max(height, marginT + 30 + 14 * int(rows.size() > 0 ? modelOrder.size() * 2 + 4 : 4)));
  char title[256];
  std::snprintf(title, sizeof title, "Accuracy against time: %s, %dx%d pixels, step %.3g mm (median of repeated frames)",
                caption.volume.c_str(), caption.width, caption.height, caption.stepMm);
  drawPlainText(c.image, marginL, 14, title, 1, {0, 0, 0});
  for (int row = 0; row < panelRows; ++row) {
    const bool againstTruth = row == 1;
    const std::string yLabel = againstTruth ? "RMSE against the truth (reference renderer)" : "RMSE against the converged setting";
    auto y = [againstTruth](const AccuracyRow& r) { return againstTruth ? r.truthRmse : r.rmse; };
    const int top = marginT + row * (panelH + gapY);
    drawPanel(c, {marginL, top, marginL + panelW, top + panelH, "frame time (ms)", yLabel, [](const AccuracyRow& r) { return r.timeMs; }, y},
              rows, modelColour, knobMarker);
    drawPanel(c, {marginL + panelW + gapX, top, marginL + 2 * panelW + gapX, top + panelH, "build time of the first frame (ms)", yLabel,
                  [](const AccuracyRow& r) { return r.buildMs; }, y},
              rows, modelColour, knobMarker);
  }
  // Legend: each model in its colour, then its knobs with their markers.
  int x = marginL + 2 * panelW + gapX + 40, ly = marginT;
  c.text(x, ly, "model (colour), knob (marker):");
  ly += 16;
  for (const std::string& model : modelOrder) {
    const Colour& colour = kPalette[std::size_t(modelColour[model]) % std::size(kPalette)];
    for (int t = 0; t < 3; ++t) c.line(x, ly + 2 + t, x + 14, ly + 2 + t, colour);
    c.text(x + 20, ly, model, colour);
    ly += 11;
    int kx = x + 20;
    for (const std::string& knob : knobOrder[model]) {
      if (kx + 12 + textWidth(knob) > width - 4) kx = x + 20, ly += 11;
      c.marker(kx + 3, ly + 3, knobMarker[model][knob] % kMarkers, colour);
      c.text(kx + 10, ly, knob);
      kx += 10 + textWidth(knob) + 10;
    }
    ly += 15;
  }
  c.text(x, ly + 4, "rows with no build (0 ms) are not in the build panels");
  return c.image;
}

} // namespace tv::bench
