#include "render/style.h"

#include <algorithm>
#include <array>
#include <cmath>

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

Colour palette(int i) {
  static const std::array<Colour, 10> fixed = {
      rgb(31, 119, 180), rgb(255, 127, 14), rgb(44, 160, 44),  rgb(214, 39, 40),  rgb(148, 103, 189),
      rgb(140, 86, 75),  rgb(227, 119, 194), rgb(23, 190, 207), rgb(188, 189, 34), rgb(90, 90, 90)};
  if (i >= 0 && i < static_cast<int>(fixed.size())) return fixed[static_cast<size_t>(i)];
  // Golden-angle hues at full saturation, two brightness levels, for large teams.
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
