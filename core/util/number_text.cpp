#include "util/number_text.hpp"

#include <charconv>

namespace capek {

std::string number_text(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace capek
