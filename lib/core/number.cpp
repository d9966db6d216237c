#include "core/number.h"

#include <charconv>
#include <cmath>

namespace gs {

std::string shortest(double v) {
  char buf[64];
  // Plain decimals where a reader expects them (100000, not 1e+05); exponents only for the very
  // large and very small, where the digits would be mostly zeros.
  const double a = std::fabs(v);
  const bool fixed = std::isfinite(v) && (a == 0 || (a >= 1e-4 && a < 1e15));
  const auto r = fixed ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                       : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string metres(double v) {
  const double rounded = std::round(v * 1e6) / 1e6;
  return shortest(rounded == 0 ? 0.0 : rounded);  // no "-0"
}

}  // namespace gs
