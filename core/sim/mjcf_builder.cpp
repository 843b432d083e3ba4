#include "sim/mjcf_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "util/number_text.hpp"

namespace capek {
namespace {

std::string num(double v) {
  return number_text(std::abs(v) < 1e-15 ? 0.0 : v);
}
std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}
std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}
std::string full_inertia(const Eigen::Matrix3d& i) {
  return num(i(0, 0)) + " " + num(i(1, 1)) + " " + num(i(2, 2)) + " " + num(i(0, 1)) + " " + num(i(0, 2)) + " " +
         num(i(1, 2));
}

// A solid cylinder's inertia about its centre, axis along z: a stand-in for a tool part
// whose real inertia nobody measured (its mass and CoM are what matter to the forces).
Eigen::Matrix3d cylinder_inertia(double m, double r, double h) {
  const double side = m * (3 * r * r + h * h) / 12, axial = m * r * r / 2;
  return Eigen::Vector3d(side, side, axial).asDiagonal();
}

// Adds a rigid part (its mass, CoM and inertia about that CoM, all in the body's frame) to the body's inertial.
void add_part(LinkInertial& body, double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia) {
  const double total = body.mass_kg + mass;
  const Eigen::Vector3d c = (body.mass_kg * body.com_m + mass * com) / total;
  // Parallel axes: m(|r|²·1 − r·rᵀ) moves an inertia from a part's CoM to the common one.
  auto shift = [&c](double m, const Eigen::Vector3d& at) {
    const Eigen::Vector3d r = at - c;
    return Eigen::Matrix3d(m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()));
  };
  body.inertia_kgm2 = body.inertia_kgm2 + shift(body.mass_kg, body.com_m) + inertia + shift(mass, com);
  body.mass_kg = total;
  body.com_m = c;
}

// The tool is rigid on link7 and has no joint of its own. Its parts are written into link7
// itself (their inertials added to link7's, their geoms and sites in link7's frame) rather than
// as child bodies: the same rigid body, and every physics step has two bodies fewer to go
// through. `flange` is the flange frame in frame 7.
void add_tool_inertials(LinkInertial& link7, const CellSettings& s, const Pose& flange) {
  const Eigen::Matrix3d r = flange.linear();
  add_part(link7, s.flange.mass_kg, flange * s.flange.com_m,
           r * cylinder_inertia(s.flange.mass_kg, 0.04, 0.03) * r.transpose());
  if (s.tool == ToolMount::Brush) {
    // The motor's inertia as a cylinder about the flange axis, as when it was a body of its own.
    add_part(link7, s.brush_motor.mass_kg, flange * s.brush_motor.com_m,
             r * cylinder_inertia(s.brush_motor.mass_kg, 0.05, 0.12) * r.transpose());
  }
}

void write_tool_geoms(std::ostringstream& x, const CellSettings& s, const Pose& flange, const std::string& ind) {
  const Eigen::Matrix3d r = flange.linear();
  const std::string along_flange = vec(r * Eigen::Vector3d::UnitZ());
  x << ind << "<geom name=\"extended_flange\" type=\"cylinder\" size=\"0.04 0.015\" pos=\""
    << vec(flange * Eigen::Vector3d(0, 0, 0.015)) << "\" zaxis=\"" << along_flange << "\" "
    << "rgba=\"0.6 0.6 0.65 1\"/>\n";
  if (s.tool == ToolMount::Brush) {
    const Eigen::Vector3d axis = r * s.motor_axis();
    x << ind << "<geom name=\"bracket\" type=\"box\" size=\"0.02 0.02 0.05\" pos=\""
      << vec(flange * Eigen::Vector3d(0, 0, 0.08)) << "\" quat=\"" << quat(r) << "\" rgba=\"0.3 0.3 0.3 1\"/>\n";
    x << ind << "<geom name=\"motor\" type=\"cylinder\" size=\"0.045 0.06\" pos=\"" << vec(flange * s.brush_motor.com_m)
      << "\" zaxis=\"" << vec(axis) << "\" rgba=\"0.2 0.25 0.35 1\"/>\n";
    // The roller brush as drawn; it touches nothing itself.
    x << ind << "<geom name=\"brush_roller\" type=\"capsule\" size=\"" << num(s.brush_radius_m) << " "
      << num(s.brush_length_m / 2) << "\" pos=\"" << vec(flange * s.brush_centre_m) << "\" zaxis=\"" << vec(axis)
      << "\" rgba=\"0.55 0.4 0.2 1\"/>\n";
    // The bristles' contact: the only part of the robot that touches anything (its contact pairs).
    // A sphere of the roller's radius at its centre, because a sphere meets every convex geom in
    // exactly one contact: a capsule lying on a box face makes two, each with the full stiffness,
    // and the surface would press back twice as hard as its setting says whenever the roller lies flat.
    // Its frame's z is the roller's axis, as the capsule's: the bristle friction and the contact gate
    // read the axis from it.
    x << ind << "<geom name=\"brush\" type=\"sphere\" size=\"" << num(s.brush_radius_m) << "\" pos=\""
      << vec(flange * s.brush_centre_m) << "\" zaxis=\"" << vec(axis) << "\" rgba=\"0.55 0.4 0.2 0\"/>\n";
    x << ind << "<site name=\"brush_centre\" pos=\"" << vec(flange * s.brush_centre_m) << "\"/>\n";
  }
}

// The stand's parts the bristles can touch besides the shoe's own (write_scene).
constexpr const char* kStandGeoms[] = {"stand_post", "stand_plate"};

// The shoe from its primitives (settings.shoe_parts) on a stand, where it really stands
// (settings.actual_shoe_pose(): the plan's shoe_pose, shifted). The shoe is fixed: its geoms are
// written into the world body at that pose rather than into a body of its own, which MuJoCo
// would otherwise move through its kinematics every step.
void write_scene(std::ostringstream& x, const CellSettings& s) {
  const std::string env = "condim=\"3\" friction=\"" + num(s.shoe_friction) + " 0.005 0.0001\"";
  const Pose shoe = s.actual_shoe_pose();
  const Eigen::Vector3d p = shoe.translation();
  const std::string q = quat(shoe.linear());
  auto at = [&](const Eigen::Vector3d& in_shoe) { return vec(shoe * in_shoe); };
  x << "    <geom name=\"stand_post\" type=\"cylinder\" size=\"0.03 " << num(std::max(0.01, (p.z() - 0.01) / 2))
    << "\" pos=\"" << num(p.x()) << " " << num(p.y()) << " " << num(std::max(0.01, (p.z() - 0.01) / 2)) << "\" " << env
    << " rgba=\"0.5 0.5 0.5 1\"/>\n";
  x << "    <site name=\"shoe_origin\" pos=\"" << vec(p) << "\" quat=\"" << q << "\"/>\n";
  x << "    <geom name=\"stand_plate\" type=\"box\" size=\"" << vec(kStandPlate.half_size_m) << "\" pos=\""
    << at(kStandPlate.centre_m)
    << "\" quat=\"" << q << "\" " << env << " rgba=\"0.45 0.45 0.45 1\"/>\n";
  for (const ShoePrimitive& part : s.shoe_parts) {
    const char* type = part.type == ShoePrimitive::Type::Box ? "box" : "ellipsoid";
    const char* colour = part.region == ShoeRegion::Sole ? "0.15 0.15 0.15 1" : "0.35 0.2 0.1 1";  // rubber, leather
    x << "    <geom name=\"shoe_" << part.name << "\" type=\"" << type << "\" size=\"" << vec(part.half_size_m)
      << "\" pos=\"" << at(part.centre_m) << "\" quat=\"" << q << "\" " << env << " rgba=\"" << colour << "\"/>\n";
  }
}

}  // namespace

std::string generate_mjcf(const RobotDescription& robot, const CellSettings& s, const MjcfOptions& o) {
  // The only contacts the cell has are the bristles' with the shoe and its stand. They are
  // listed as explicit pairs and MuJoCo tests only those (collision="predefined"): its
  // broad phase over all body pairs, which found nothing else anyway, was a large share of
  // a step. A model without them (the bare arm, the controller's model) keeps MuJoCo's default.
  // The brush–vamp contact (capsule–ellipsoid) is found by MPR: its depth to 10 µm instead of
  // MuJoCo's 1 µm is 0.02 N at the contact's stiffness, and its iterations fewer.
  const bool contacts = o.tool && s.tool == ToolMount::Brush && o.scene && s.shoe_present;
  std::ostringstream x;
  x << "<mujoco model=\"capek_cell\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option timestep=\"" << num(s.timestep_s) << "\" integrator=\"Euler\" cone=\"elliptic\" "
    << "gravity=\"0 0 -9.81\"" << (contacts ? " collision=\"predefined\" mpr_tolerance=\"1e-5\"" : "") << "/>\n"
    << "  <size njmax=\"200\" nconmax=\"50\"/>\n"
    << "  <default><geom contype=\"0\" conaffinity=\"0\" rgba=\"0.95 0.5 0.1 1\"/></default>\n"
    << "  <worldbody>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"1.5 1.5 0.1\" rgba=\"0.8 0.8 0.8 1\"/>\n"
    << "    <geom name=\"base\" type=\"cylinder\" size=\"0.1 0.075\" pos=\"0 0 0.075\" rgba=\"0.3 0.3 0.3 1\"/>\n";
  if (o.scene && s.shoe_present) write_scene(x, s);
  std::string ind = "    ";
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& j = robot.joints[i];
    // Frame i in frame i−1 at q = 0: Rz(offset)·Tz(d)·Tx(a)·Rx(alpha).
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(j.theta_offset_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d r = rz * Eigen::AngleAxisd(j.alpha_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Vector3d t = rz * Eigen::Vector3d(j.a_m, 0, j.d_m);
    // The joint turns about z_{i−1} through o_{i−1}: both written in frame i.
    const Eigen::Vector3d axis = r.transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d joint_pos = -(r.transpose() * t);
    LinkInertial in =
        j.inertial.value_or(LinkInertial{1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 1e-3});
    if (o.perturbed) {
      const double scale = s.model_mass_scale[i];
      in.mass_kg *= scale;
      in.inertia_kgm2 *= scale;
      in.com_m += s.model_com_offset_m[i];
    }
    const bool tool = i == kJoints - 1 && o.tool && s.tool != ToolMount::None;
    if (tool) add_tool_inertials(in, s, robot.flange_from_frame7);
    x << ind << "<body name=\"link" << i + 1 << "\" pos=\"" << vec(t) << "\" quat=\"" << quat(r) << "\">\n";
    x << ind << "  <joint name=\"j" << i + 1 << "\" type=\"hinge\" pos=\"" << vec(joint_pos) << "\" axis=\""
      << vec(axis) << "\"";
    if (o.servo_joints)
      x << " damping=\"" << num(s.kd_nms_per_rad[i]) << "\" armature=\"" << num(s.armature_kgm2[i]) << "\"";
    x << "/>\n";
    x << ind << "  <inertial pos=\"" << vec(in.com_m) << "\" mass=\"" << num(in.mass_kg) << "\" fullinertia=\""
      << full_inertia(in.inertia_kgm2) << "\"/>\n";
    // Visual geometry: a capsule along the link from o_{i−1} to o_i, or a joint sphere.
    if (t.norm() > 1e-9)
      x << ind << "  <geom type=\"capsule\" size=\"0.06\" fromto=\"" << vec(joint_pos) << " 0 0 0\"/>\n";
    else
      x << ind << "  <geom type=\"sphere\" size=\"0.065\"/>\n";
    if (i == kJoints - 1) {
      x << ind << "  <site name=\"flange\" pos=\"" << vec(robot.flange_from_frame7.translation()) << "\" quat=\""
        << quat(robot.flange_from_frame7.linear()) << "\"/>\n";
      if (tool) write_tool_geoms(x, s, robot.flange_from_frame7, ind + "  ");
    }
    ind += "  ";
  }
  for (int i = kJoints - 1; i >= 0; --i) {
    ind.resize(ind.size() - 2);
    x << ind << "</body>\n";
  }
  x << "  </worldbody>\n";
  if (contacts) {
    // Friction as MuJoCo would mix it for the two geoms (the larger); stiffness and damping are
    // set on the compiled pairs (simulated_cell.cpp).
    const std::string mu = num(std::max(s.brush_friction, s.shoe_friction));
    x << "  <contact>\n";
    // Everything the bristles can touch: the stand, then each part of the shoe.
    auto pair = [&](const std::string& geom) {
      x << "    <pair geom1=\"brush\" geom2=\"" << geom << "\" condim=\"3\" friction=\"" << mu << " " << mu
        << " 0.005 0.0001 0.0001\"/>\n";
    };
    for (const char* g : kStandGeoms) pair(g);
    for (const ShoePrimitive& part : s.shoe_parts) pair("shoe_" + part.name);
    x << "  </contact>\n";
  }
  if (o.motors) {
    x << "  <actuator>\n";
    for (int i = 0; i < kJoints; ++i)
      x << "    <motor name=\"m" << i + 1 << "\" joint=\"j" << i + 1 << "\" gear=\"1\" ctrllimited=\"false\"/>\n";
    x << "  </actuator>\n";
  }
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace capek
