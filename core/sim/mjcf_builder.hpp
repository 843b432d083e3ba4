#pragma once
#include <string>

#include "model/robot_description.hpp"
#include "sim/cell_settings.hpp"

namespace capek {

// What goes into a generated MuJoCo model.
struct MjcfOptions {
  bool tool = true;          // the tool bodies of settings.tool (none, flange, flange + brush motor)
  bool scene = true;         // the shoe on its stand
  bool servo_joints = true;  // armature and servo damping (the simulated robot); off for a pure dynamics model
  bool perturbed = false;    // the controller's model: inertials with settings' mass and CoM errors
  // A motor actuator per joint (the bench's bare arm). The cell applies its drive torques as
  // joint forces (qfrc_applied) instead, which spares MuJoCo's actuation stage.
  bool motors = false;
};

// The cell as MJCF, generated from the robot description and the cell settings, so the
// physics has no numbers of its own. Body i is DH frame i; joint i turns about z_{i−1}.
// Names the simulation relies on: joints j1…j7, bodies link1…link7, sites flange, brush_centre
// and shoe_origin, geoms brush and shoe_* / stand_*. The tool is part of body link7 (its
// inertials added to the link's) and the shoe part of the world body: neither has a joint.
std::string generate_mjcf(const RobotDescription& robot, const CellSettings& settings, const MjcfOptions& options);

}  // namespace capek
