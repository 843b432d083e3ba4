#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "model/pseudo_inverse.hpp"
#include "model/types.hpp"

namespace capek {

enum class ComplianceMode { Thesis, Robust };
const char* to_string(ComplianceMode m);

// One value outside its range, as validate() finds it: the YAML key, the element of a list key
// (stiffness 0–5: x y z rx ry rz; kp 0–6; -1: a scalar), the range and the value. Front ends
// name it in their own words (the console: "stiffness y: … is above the maximum …").
struct SettingsProblem {
  std::string key;  // "stiffness", "kp", "lowpass_hz", "dls.max_damping"
  int index = -1;
  double min = 0, max = 0, value = 0;
  std::string name;  // validate()'s name for it: "stiffness (rotation)[1]", "lowpass_hz"
  Phrase message;    // what is wrong with it: "must lie in [0.1, 100000], got 0"
  // validate()'s line for it, "name: message": the name as it is, the message translated.
  Phrase phrase() const;
};
// Every problem in one phrase, "name: message; name: message" (empty for none).
Phrase listed(const std::vector<SettingsProblem>& problems);

// Everything the compliance laws use. Validated whole (validate()) and swapped into the loop at
// a cycle boundary, all of it or none. Axes are [x, y, z, rx, ry, rz] in the base frame:
// translations in N/m, kg, N; rotations in Nm/rad, kg·m², Nm.
struct ControllerSettings {
  ComplianceMode mode = ComplianceMode::Robust;
  std::array<double, 6> stiffness{1000, 1000, 1000, 5000, 5000, 5000};  // K (thesis 9.4)
  // Thesis mode: the per-joint P regulator of (8.14), thesis 9.2.
  JointVector kp = (JointVector() << 0.035, 0.015, 0.05, 0.015, 0.05, 0.015, 0.05).finished();
  // Robust mode: M ẍ + D ẋ + K x = F − F_ref per axis, D = 2ζ√(K M).
  std::array<double, 6> virtual_mass{0.3, 0.3, 0.3, 0.02, 0.02, 0.02};
  std::array<double, 6> damping_ratio{1, 1, 1, 1, 1, 1};
  std::array<double, 6> force_reference{0, 0, 0, 0, 0, 0};
  std::array<double, 6> dead_band{0, 0, 0, 0, 0, 0};
  // Contact scheduling (robust mode): the coupled bandwidth √((K + K_env)/M) is held below
  // this fraction of the Nyquist-limited bandwidth the loop's delay allows.
  double max_bandwidth_rad_s = 12;
  double contact_force_n = 3;                    // |F| above this (translation) means contact …
  double environment_stiffness_n_per_m = 20000;  // … with a surface at most this stiff
  // How far below the flange the tool touches (the brush's bristles: 0.16 m to the roller's axis +
  // 0.04 m radius). A surface of stiffness K_env there is a rotational stiffness K_env·l² at the
  // flange, which the rotations' contact schedule must hold too.
  double contact_lever_m = 0.2;
  double approach_speed_m_s = 0.02;  // how fast the force reference may carry the flange towards a surface
  double nullspace_gain = 0.1;       // per cycle, pulls the arm towards the trajectory's joints (keeps δ)
  // Anti-aliasing low-pass on the wrench (0: off). 10 Hz: at 20 Hz the sensor noise near 25 Hz
  // survived into the pressing loop as a 2–4 N spectral line on soft surfaces (tests/sim/test_contact).
  double lowpass_hz = 10;
  bool notch = true;  // the notch that follows the brush frequency
  DampingSettings dls;
  double period_s = 0.01;

  // Every problem, "stiffness[3]: must be positive", empty when the settings can be used.
  std::vector<std::string> validate() const;
  std::vector<SettingsProblem> problems() const;  // the same, each as data
  std::string fingerprint() const;  // 8 hex digits over every value: the console shows it
};

Loaded<ControllerSettings> load_controller_yaml_text(std::string_view text, const std::string& label);
Loaded<ControllerSettings> load_controller_yaml_file(const std::string& path);
std::string controller_yaml(const ControllerSettings& s);  // the same format, for saving

}  // namespace capek
