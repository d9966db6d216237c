#include "render/style.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace gs::render {

namespace {

uint8_t channel(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

// Piecewise-linear interpolation through evenly spaced stops.
template <size_t N>
Colour through(const std::array<Colour, N>& stops, double f) {
  f = std::clamp(std::isfinite(f) ? f : 0.0, 0.0, 1.0) * (N - 1);
  size_t i = std::min(static_cast<size_t>(f), N - 2);
  return mix(stops[i], stops[i + 1], f - static_cast<double>(i));
}

}  // namespace

Colour mix(Colour a, Colour b, double t) {
  Colour out;
  for (int k = 0; k < 3; ++k) out[k] = channel(a[k] * (1 - t) + b[k] * t);
  return out;
}

Colour shade(Colour c, double factor) {
  Colour out;
  for (int k = 0; k < 3; ++k) out[k] = channel(c[k] * factor);
  return out;
}

Colour muted(Colour c, double fade) {
  const double y = 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
  const uint8_t v = channel(y * (1 - fade) + 255 * fade);
  return Colour(v, v, v);
}

namespace {

// CIELAB (D65) of an sRGB colour.
struct Lab {
  double l, a, b;
};
Lab lab_of(Colour c) {
  auto linear = [](double v) {
    v /= 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double r = linear(c[2]), g = linear(c[1]), b = linear(c[0]);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) { return t > 216.0 / 24389 ? std::cbrt(t) : (24389.0 / 27 * t + 16) / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

// CIE94 colour difference (graphic-arts weights), made symmetric with the mean chroma: close to
// what a viewer judges as "different colours", unlike RGB distance.
double delta_e94(const Lab& p, const Lab& q) {
  const double c1 = std::hypot(p.a, p.b), c2 = std::hypot(q.a, q.b), c = std::sqrt(c1 * c2);
  const double dl = p.l - q.l, dc = c1 - c2;
  const double dh2 = std::max(0.0, (p.a - q.a) * (p.a - q.a) + (p.b - q.b) * (p.b - q.b) - dc * dc);
  const double sc = 1 + 0.045 * c, sh = 1 + 0.015 * c;
  return std::sqrt(dl * dl + dc * dc / (sc * sc) + dh2 / (sh * sh));
}

constexpr int kGenerated = 64;

// The UAV palette: the ten fixed colours, then, one at a time, the candidate farthest (CIE94) from
// every colour already chosen. Greedy farthest-point order keeps every prefix well spread, so
// palette(i) need not depend on the team size and a UAV keeps its colour in every picture.
// Candidates are an sRGB grid restricted to mid lightness and some chroma: dark colours vanish in
// walls and outlines, pale or grey ones in the faded map.
std::vector<Colour> make_palette() {
  std::vector<Colour> chosen = {
      rgb(31, 119, 180), rgb(255, 127, 14), rgb(44, 160, 44),  rgb(214, 39, 40),  rgb(148, 103, 189),
      rgb(140, 86, 75),  rgb(227, 119, 194), rgb(23, 190, 207), rgb(188, 189, 34), rgb(90, 90, 90)};
  std::vector<Colour> candidates;
  std::vector<Lab> labs;
  for (int r = 0; r < 256; r += 17)
    for (int g = 0; g < 256; g += 17)
      for (int b = 0; b < 256; b += 17) {
        const Colour c = rgb(r, g, b);
        const Lab l = lab_of(c);
        if (l.l < 28 || l.l > 72 || std::hypot(l.a, l.b) < 35) continue;
        candidates.push_back(c);
        labs.push_back(l);
      }
  std::vector<double> nearest(candidates.size(), 1e300);
  auto account = [&](Colour c) {
    const Lab l = lab_of(c);
    for (size_t k = 0; k < labs.size(); ++k) nearest[k] = std::min(nearest[k], delta_e94(labs[k], l));
  };
  for (const Colour& c : chosen) account(c);
  while (chosen.size() < static_cast<size_t>(kGenerated)) {
    size_t best = 0;  // ties go to the first candidate, so the order is reproducible
    for (size_t k = 1; k < candidates.size(); ++k)
      if (nearest[k] > nearest[best]) best = k;
    chosen.push_back(candidates[best]);
    account(candidates[best]);
  }
  return chosen;
}

}  // namespace

Colour palette(int i) {
  static const std::vector<Colour> colours = make_palette();
  if (i >= 0 && i < kGenerated) return colours[static_cast<size_t>(i)];
  // Beyond that no palette keeps colours apart; golden-angle hues at least vary.
  const double hue = std::fmod(std::abs(i) * 137.508, 360.0);
  const double value = (i % 2) ? 0.75 : 0.95, sat = 0.8;
  const double c = value * sat, h = hue / 60.0, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h) % 6) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  const double m = value - c;
  return rgb(channel((r + m) * 255), channel((g + m) * 255), channel((b + m) * 255));
}

Colour ramp(double f) {
  static const std::array<Colour, 5> stops = {rgb(68, 1, 84), rgb(59, 82, 139), rgb(33, 145, 140),
                                                  rgb(94, 201, 98), rgb(240, 220, 30)};
  return through(stops, f);
}

Colour ground_ramp(double f) {
  static const std::array<Colour, 3> stops = {colour::ground_low, colour::ground_mid, colour::ground_high};
  return through(stops, f);
}

}  // namespace gs::render
