#include "experiments/run_phase.hpp"

namespace capek {

std::string to_string(const RunPhase& p) {
  using C = RunPhase::Code;
  switch (p.code) {
    case C::StartMove: return "moving to the start pose";
    case C::Running: return "running";
    case C::Plots: return "plots";
    case C::MotorOff: return "motor off";
    case C::MotorOn: return "motor on";
    case C::OntoShoe: return "onto the shoe";
    case C::BrushingShoe: return "brushing the shoe";
    case C::Axis: return "axis " + p.name;
    case C::ToPose: return "to " + p.name;
    case C::PushFlange: return std::string("push the flange along ") + (p.sign > 0 ? "+" : "−") + p.name;
    case C::Case: return "case " + p.name + ", axis " + p.axis;
    case C::TrajectoryMove: return "T1: move " + std::to_string(p.index);
  }
  return {};
}

}  // namespace capek
