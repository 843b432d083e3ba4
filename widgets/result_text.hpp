#pragma once
#include <QString>

#include "experiments/runner.hpp"

namespace capek::console {

// The experiments panel's summary of a run: refused / completed / aborted with the reason, the
// samples and drops, and up to 14 key metrics flattened ("pose.P1.rise_time_s: 0.05").
QString experiment_summary_text(const ExperimentOutcome& r);

}  // namespace capek::console
