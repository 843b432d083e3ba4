#pragma once
#include <string>

namespace capek {

// `v` in the shortest form that reads back as the same double, '.' whatever the locale ("3",
// "0.01", "1e-05"), for text that is not JSON: YAML and MJCF written out, messages. A NaN or an
// infinity as "nan", "inf", "-inf".
std::string number_text(double v);

}  // namespace capek
