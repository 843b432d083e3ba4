#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "record/sample.hpp"

namespace capek::console {

// The channels the plots can show, in a fixed order.
enum Channel : int {
  kFx,
  kFy,
  kFz,
  kMx,
  kMy,
  kMz,  // tool-compensated wrench [N, Nm]
  kTau1,
  kTau2,
  kTau3,
  kTau4,
  kTau5,
  kTau6,
  kTau7,  // τ_ext [Nm]
  kXdX,
  kXdY,
  kXdZ,
  kDispX,
  kDispY,
  kDispZ,  // x_d and p − r [mm]
  kQ1,
  kQ2,
  kQ3,
  kQ4,
  kQ5,
  kQ6,
  kQ7,     // joints [deg]
  kRawFx,  // raw fx (for the brush spectrum)
  kChannelCount
};

// The GUI's copy of the recent samples, column-wise so a plot reads one channel contiguously.
// Keeps at least `capacity` samples (scroll-back); trims the oldest half at once when it has
// twice that, so appending is amortised O(1) and every column stays one contiguous array.
class SampleHistory {
 public:
  explicit SampleHistory(std::size_t capacity = 60000);
  void append(const Sample& s);
  void clear();
  std::size_t size() const { return t_.size(); }
  std::span<const double> times() const { return t_; }
  std::span<const float> channel(int c) const { return columns_[static_cast<std::size_t>(c)]; }
  double first_time() const { return t_.empty() ? 0 : t_.front(); }
  double last_time() const { return t_.empty() ? 0 : t_.back(); }
  const Sample& latest() const { return latest_; }

 private:
  std::size_t capacity_;
  double offset_ = 0;
  std::vector<double> t_;
  std::array<std::vector<float>, kChannelCount> columns_;
  Sample latest_;
};

}  // namespace capek::console
