#pragma once
#include <string>

#include "util/phrase.hpp"

namespace capek {

// `v` in the shortest form that reads back as the same double, '.' whatever the locale ("3",
// "0.01", "1e-05"), for text that is not JSON: YAML and MJCF written out, messages. A NaN or an
// infinity as "nan", "inf", "-inf".
std::string number_text(double v);

// number_text(v) as a phrase's figure: printf's %.*g at the fewest digits that write exactly
// number_text(v), so the English is the same and the console writes the figure in its locale. The
// one form %g cannot write (one digit at 10⁻⁴, "1e-04"; also a NaN or an infinity) is a text: it
// has no decimal point to localise.
Phrase::Arg number_arg(double v);

}  // namespace capek
