#include "util/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace capek {

std::string number_text(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

Phrase::Arg number_arg(double v) {
  const std::string shortest = number_text(v);
  if (std::isfinite(v))
    for (int precision = 1; precision <= 17; ++precision) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.*g", precision, v);
      if (shortest == buf) return Phrase::Arg::g(v, precision);
    }
  return shortest;
}

}  // namespace capek
