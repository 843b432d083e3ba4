#pragma once
#include <string>

namespace capek {

// Where a thesis experiment is (ExperimentHooks::phase), as data (issue 16): to_string() words it in
// English for `capek experiment --progress` and the console in the operator's language. Which
// fields mean something depends on `code`:
//   Axis, ToPose   name (the axis "x", the pose "P1")
//   PushFlange     name (the axis), sign (+1 or −1)
//   Case           name (the case "thesis-K1000"), axis
//   TrajectoryMove index (the move of trajectory T1, 1-based)
struct RunPhase {
  enum class Code {
    StartMove,     // moving to the start pose
    Running,       // the procedure's own part begins
    Plots,         // drawing the report's figures
    MotorOff,      // the brush motor off (brush-noise)
    MotorOn,
    OntoShoe,
    BrushingShoe,
    Axis,            // jacobian-check: deflections along one axis
    ToPose,          // joint-step: to the next pose
    PushFlange,      // real-force: push along an axis, one way
    Case,            // simulated-force: one case, one axis
    TrajectoryMove,  // torque-model-error: one move of T1
  };
  RunPhase(Code c = Code::Running, std::string n = {}, std::string a = {}, int s = 1, int i = 0)
      : code(c), name(std::move(n)), axis(std::move(a)), sign(s), index(i) {}
  Code code;
  std::string name, axis;
  int sign, index;
};

// "moving to the start pose", "axis x", "push the flange along −z", "case K500, axis y", "T1: move 3".
std::string to_string(const RunPhase& p);

}  // namespace capek
