#pragma once
#include <array>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "link/robot_state.hpp"

namespace capek {

// What a terminal of the I/O box is for, as far as the cell is concerned.
enum class IoRole { None, EStopExternalA, EStopExternalB, EStopPartner, BrushOutput };

struct IoSignal {
  int number = 0;  // 1…40, KUKA's order
  std::string name;
  IoRole role = IoRole::None;
  bool normally_closed = false;  // reads 1 while its circuit is whole
};

// The 40 I/O-box signals (resources/io/io-box.yaml, compiled in): names for the console and
// roles for the simulated cell, so neither repeats which terminal does what.
struct IoBox {
  std::array<IoSignal, kIoSignals> signals;
  std::vector<int> indexes_of(IoRole role) const;  // 0-based indexes into RobotState::io
  static const IoBox& builtin();
};

Loaded<IoBox> load_io_box_yaml_text(std::string_view text, const std::string& label);

}  // namespace capek
