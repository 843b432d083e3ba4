#include "fri/fri_state_map.hpp"

#include <limits>
#include <string_view>

namespace capek::fri {
namespace {

void copy(const Joints& j, JointVector& out) {
  if (!j.present) return;
  for (int i = 0; i < kJointCount; ++i) out[i] = j.value[i];
}
Joints joints(const JointVector& v) {
  Joints j;
  j.present = true;
  for (int i = 0; i < kJointCount; ++i) j.value[i] = v[i];
  return j;
}
void add_io(MonitorMessage& m, const char* name, IoType type, IoDirection dir, std::uint64_t value) {
  IoValue& io = m.io[m.io_count++];
  io.set_name(name);
  io.type = type;
  io.direction = dir;
  io.has_digital = true;
  io.digital = value;
}

}  // namespace

void state_from_monitor(const MonitorMessage& m, RobotState& s) {
  if (m.has_connection) {
    s.session = m.session;
    s.quality = m.quality;
  }
  s.reported.safety = m.has_robot_info && m.has_safety;
  s.reported.operation_mode = m.has_robot_info && m.has_operation_mode;
  s.reported.control_mode = m.has_robot_info && m.has_control_mode;
  s.reported.drives = m.has_robot_info && m.drive_count == kJointCount;
  s.reported.tau_ext = m.external_tau.present;
  s.controller_stamp_s = m.has_timestamp ? m.timestamp_sec + m.timestamp_nanosec * 1e-9
                                         : std::numeric_limits<double>::quiet_NaN();
  if (m.has_robot_info) {
    if (m.has_safety) s.safety = m.safety;
    if (m.has_operation_mode) s.operation_mode = m.operation_mode;
    if (m.has_control_mode) s.control_mode = m.control_mode;
    if (m.drive_count == kJointCount)
      for (int i = 0; i < kJointCount; ++i) s.drives[i] = m.drives[i];
  }
  copy(m.measured_q, s.q_rad);
  copy(m.measured_tau, s.tau_measured_nm);
  copy(m.commanded_tau, s.tau_commanded_nm);
  copy(m.external_tau, s.tau_ext_nm);
  // Θ_c: the interpolator's position while commanding (where the overlay starts; FriLink puts its
  // own last command here once it commands), otherwise what the controller reports as commanded
  // (1.x), otherwise the measured position.
  if (m.ipo_q.present)
    copy(m.ipo_q, s.q_commanded_rad);
  else if (m.commanded_q.present)
    copy(m.commanded_q, s.q_commanded_rad);
  else if (m.measured_q.present)
    copy(m.measured_q, s.q_commanded_rad);
  if (m.has_command_mode) s.command_mode = m.command_mode;
  int estops = 0;
  s.reported.io = false;
  for (int k = 0; k < m.io_count; ++k) {
    const IoValue& io = m.io[k];
    const std::string_view name = io.name_view();
    const bool on = io.has_digital && io.digital != 0;
    if (name == kIoTerminals && io.has_digital) {
      for (int i = 0; i < kIoSignals; ++i) s.io[i] = (io.digital >> i) & 1u;
      s.reported.io = true;
    } else if (name == kIoEStopSmartPad) {
      s.estop.smartpad = on;
      ++estops;
    } else if (name == kIoEStopExternalA) {
      s.estop.external_channel_a = on;
      ++estops;
    } else if (name == kIoEStopExternalB) {
      s.estop.external_channel_b = on;
      ++estops;
    } else if (name == kIoEStopPartner) {
      s.estop.partner = on;
      ++estops;
    } else if (name == kIoBrush) {
      s.brush_output = on;
    }
  }
  s.reported.estop = estops == 4;
}

void monitor_from_state(const RobotState& s, Version v, MonitorMessage& m) {
  m.has_robot_info = m.has_number_of_joints = m.has_safety = m.has_operation_mode = m.has_control_mode = true;
  m.number_of_joints = kJointCount;
  m.safety = s.safety;
  m.operation_mode = s.operation_mode;
  m.control_mode = s.control_mode;
  m.drive_count = kJointCount;
  for (int i = 0; i < kJointCount; ++i) m.drives[i] = s.drives[i];
  m.has_monitor_data = true;
  m.measured_q = joints(s.q_rad);
  m.measured_tau = joints(s.tau_measured_nm);
  m.commanded_tau = joints(s.tau_commanded_nm);
  m.external_tau = joints(s.tau_ext_nm);
  m.commanded_q = joints(s.q_commanded_rad);
  m.commanded_q.present = v == Version::V1_15;  // monitor tag 3 is 1.x only
  std::uint64_t terminals = 0;
  for (int i = 0; i < kIoSignals; ++i)
    if (s.io[i]) terminals |= std::uint64_t{1} << i;
  m.io_count = 0;
  add_io(m, kIoTerminals, IoType::Digital, IoDirection::Input, terminals);
  add_io(m, kIoEStopSmartPad, IoType::Boolean, IoDirection::Input, s.estop.smartpad);
  add_io(m, kIoEStopExternalA, IoType::Boolean, IoDirection::Input, s.estop.external_channel_a);
  add_io(m, kIoEStopExternalB, IoType::Boolean, IoDirection::Input, s.estop.external_channel_b);
  add_io(m, kIoEStopPartner, IoType::Boolean, IoDirection::Input, s.estop.partner);
  add_io(m, kIoBrush, IoType::Boolean, IoDirection::Output, s.brush_output);
}

bool add_brush_write(const MonitorMessage& offered, bool brush_on, CommandMessage& c) {
  for (int k = 0; k < offered.io_count; ++k) {
    const IoValue& io = offered.io[k];
    if (io.name_view() != kIoBrush || io.direction != IoDirection::Output || io.type != IoType::Boolean) continue;
    if (c.io_count >= kMaxIo) return false;
    IoValue& w = c.io[c.io_count++];
    w = io;
    w.has_digital = true;
    w.digital = brush_on ? 1 : 0;
    w.has_analog = false;
    return true;
  }
  return false;
}

bool brush_write(const CommandMessage& c, bool& brush_on) {
  for (int k = 0; k < c.io_count; ++k)
    if (c.io[k].name_view() == kIoBrush && c.io[k].has_digital) {
      brush_on = c.io[k].digital != 0;
      return true;
    }
  return false;
}

}  // namespace capek::fri
