#pragma once
#include <memory>

#include "experiments/runner.hpp"

// The factories behind the registry (runner.cpp), one per procedure file.
namespace capek {
std::unique_ptr<Procedure> make_jacobian_check();
std::unique_ptr<Procedure> make_torque_model_error();
std::unique_ptr<Procedure> make_joint_step();
std::unique_ptr<Procedure> make_simulated_force();
std::unique_ptr<Procedure> make_real_force();
std::unique_ptr<Procedure> make_brush_noise();

// Helpers the procedures share.
JointVector pose_or_throw(const std::string& name);  // a named pose of resources/poses.yaml
// "thesis"/"robust" → the mode; kp scaled by K/1000 — the thesis's halved gains at K = 500 (9.4).
ControllerSettings thesis_gains(ControllerSettings base, ComplianceMode mode, double k_translation);
}  // namespace capek
