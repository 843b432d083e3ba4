#include "sample_history.hpp"

#include <cmath>

namespace capek::console {

SampleHistory::SampleHistory(std::size_t capacity) : capacity_(capacity) {
  t_.reserve(2 * capacity_);
  for (auto& c : columns_) c.reserve(2 * capacity_);
}

void SampleHistory::clear() {
  t_.clear();
  offset_ = 0;
  for (auto& c : columns_) c.clear();
}

void SampleHistory::append(const Sample& s) {
  if (t_.size() >= 2 * capacity_) {
    t_.erase(t_.begin(), t_.begin() + static_cast<std::ptrdiff_t>(capacity_));
    for (auto& c : columns_) c.erase(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(capacity_));
  }
  // A new record (the loop restarted after an experiment) starts its time at 0 again: keep the
  // axis monotonic by continuing from the last time.
  if (!t_.empty() && s.t_s + offset_ <= t_.back()) offset_ = t_.back() + 0.01 - s.t_s;
  t_.push_back(s.t_s + offset_);
  constexpr double kDeg = 180.0 / M_PI;
  for (int i = 0; i < 6; ++i) columns_[kFx + i].push_back(static_cast<float>(s.wrench_ctrl[i]));
  for (int i = 0; i < 7; ++i) columns_[kTau1 + i].push_back(static_cast<float>(s.tau_ext_nm[i]));
  for (int i = 0; i < 3; ++i) {
    columns_[kXdX + i].push_back(static_cast<float>(1e3 * s.deflection[i]));
    columns_[kDispX + i].push_back(static_cast<float>(1e3 * (s.flange_p_m[i] - s.reference_p_m[i])));
  }
  for (int i = 0; i < 7; ++i) columns_[kQ1 + i].push_back(static_cast<float>(kDeg * s.q_rad[i]));
  columns_[kRawFx].push_back(static_cast<float>(s.wrench_raw[0]));
  latest_ = s;
}

}  // namespace capek::console
