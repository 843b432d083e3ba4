#include "sim/simulated_cell.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "config/io_box.hpp"
#include "sim/mjcf_builder.hpp"
#include "sim/mujoco_model.hpp"

namespace capek {
namespace {

// solimp "d d 0.001 0.5 2": a constant impedance d, so the contact is a linear spring. MuJoCo's
// soft constraint takes the fraction d of whatever force would accelerate the bodies into each
// other as if rigid: at 0.5 half of the brush's unbalance and of the servo's torque ripple went
// straight into the brush–shoe force (2–4 N at 25 and 13 Hz while brushing, with the flange still
// to 3 µm), which bristles on leather, a soft damped medium, do not do. At 0.1 the spring and the
// damper set below make the force.
constexpr double kContactImpedance = 0.1;
// A sphere about the shoe's origin that holds the built-in shoe and its plate (mjcf_builder.cpp):
// the least the contact gate assumes; a larger shoe's parts widen it (shoe_reach).
constexpr double kShoeRadius = 0.2;

// How far the shoe and its plate reach from the shoe's origin: each part's bounding box.
double shoe_reach(const CellSettings& s) {
  double reach = kShoeRadius;
  for (const ShoePrimitive& part : s.shoe_parts)
    reach = std::max(reach, part.centre_m.norm() + part.half_size_m.norm());
  return reach;
}

// MuJoCo's direct (negative) solref is in acceleration units: a force per penetration of k
// needs solref = −k(1−d)Â, where Â is the inverse weight of the body that moves.
void set_contact_stiffness(mjModel* m, int pair, double k_n_per_m, double damping_ratio, double inv_weight) {
  const double d = kContactImpedance;
  const double b = 2 * damping_ratio * std::sqrt(k_n_per_m / inv_weight);  // with the moving mass 1/Â
  m->pair_solref[2 * pair + 0] = -k_n_per_m * (1 - d) * inv_weight;
  m->pair_solref[2 * pair + 1] = -b * (1 - d) * inv_weight;
  const double imp[5] = {d, d, 0.001, 0.5, 2};
  for (int k = 0; k < 5; ++k) m->pair_solimp[5 * pair + k] = imp[k];
}

// Faster than the brush can move [m/s]: how far it may get in one period decides which contacts
// are tested during it (update_contact_gate).
constexpr double kMaxBrushSpeed = 2.0;
constexpr double kGateSlack = 0.01;     // m, on top of one period's travel
constexpr double kCulledMargin = -1.0;  // m: a pair's margin while it is out of reach

// The running brush's bristles slide over the leather at about 6 m/s. Their drag is μ·F_n at the
// motor's rated speed, along their velocity relative to the surface, and follows the rotor's speed
// below it (the issue: size and direction follow the motor's speed and the normal force): the
// bristles are no rigid surface in Coulomb sliding but flexible tips that strike, bend and let
// go, and fewer strikes a second carry less of the leather along. So the drag grows with the motor
// as it spins up, fades with it as it stops, and is small (under 1 % of μ·F_n) where MuJoCo's
// friction takes over again (kBristleSlidingSpeed): no step in the force at either end. The tanh
// keeps the direction continuous where the slip itself passes through zero.
constexpr double kBristleSlipSpeed = 0.01;  // m/s
// Above this surface speed of the bristles (0.2 Hz of the roller) the contact slides in every
// direction and MuJoCo's own (sticking) friction of the rigid roller is replaced by the
// bristles' (condim 1); below it, as the motor stops, MuJoCo's friction takes over again.
constexpr double kBristleSlidingSpeed = 0.05;  // m/s

// The half-extents of a geom's bounding box in its own frame.
Eigen::Vector3d half_extents(const mjModel* m, int g) {
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return Eigen::Vector3d::Constant(size[0]);
    case mjGEOM_CAPSULE: return {size[0], size[0], size[1] + size[0]};
    case mjGEOM_CYLINDER: return {size[0], size[0], size[1]};
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID: return {size[0], size[1], size[2]};
    default: return Eigen::Vector3d::Constant(1e6);  // planes and the like: never culled
  }
}

// How far a geom reaches from its centre along the unit direction u (its support function),
// u in the geom's frame.
double support(const mjModel* m, int g, const Eigen::Vector3d& u) {
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return size[0];
    case mjGEOM_CAPSULE: return size[0] + size[1] * std::abs(u.z());
    case mjGEOM_CYLINDER: return size[0] * std::hypot(u.x(), u.y()) + size[1] * std::abs(u.z());
    case mjGEOM_BOX: return size[0] * std::abs(u.x()) + size[1] * std::abs(u.y()) + size[2] * std::abs(u.z());
    case mjGEOM_ELLIPSOID: return Eigen::Vector3d(size[0] * u.x(), size[1] * u.y(), size[2] * u.z()).norm();
    default: return 1e6;  // planes and the like: never culled
  }
}

}  // namespace

const char* to_string(EStopSource s) {
  switch (s) {
    case EStopSource::SmartPad: return "smartPAD";
    case EStopSource::ExternalA: return "external (signals 1, 2)";
    case EStopSource::ExternalB: return "external (signals 10, 11)";
    case EStopSource::Partner: return "partner robot";
  }
  return "?";
}

SimulatedCell::SimulatedCell(const RobotDescription& robot, const CellSettings& settings)
    : robot_(robot), settings_(settings), rng_(settings.seed) {}

SimulatedCell::~SimulatedCell() = default;

std::unique_ptr<SimulatedCell> SimulatedCell::create(const RobotDescription& robot, const CellSettings& settings,
                                                     const JointVector& q0, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return std::unique_ptr<SimulatedCell>();
  };
  if (!robot.has_inertials()) return fail("the robot description has no inertials: the cell cannot be simulated");
  if (const auto problems = validate(settings); !problems.empty()) return fail("cell settings: " + problems.front());
  if (!q0.allFinite() || !robot.within_limits(q0)) return fail("the initial pose is outside the joint limits");

  std::unique_ptr<SimulatedCell> cell(new SimulatedCell(robot, settings));
  cell->sim_ = MujocoModel::from_xml(generate_mjcf(robot, settings, {}), error);
  if (!cell->sim_) return nullptr;
  MjcfOptions controller_model;
  controller_model.tool = controller_model.scene = controller_model.servo_joints = false;
  controller_model.perturbed = true;
  cell->model_ = MujocoModel::from_xml(generate_mjcf(robot, settings, controller_model), error);
  if (!cell->model_) return nullptr;

  const MujocoModel& s = *cell->sim_;
  cell->flange_site_ = s.site("flange");
  cell->link7_body_ = s.body("link7");
  cell->brush_geom_ = s.geom("brush");
  // The brush motor is fused into link7 (mjcf_builder.cpp): its forces go to the body that
  // carries the brush geom, at that body's centre of mass.
  cell->brush_body_ = cell->brush_geom_ >= 0 ? s.m()->geom_bodyid[cell->brush_geom_] : -1;
  cell->brush_site_ = s.site("brush_centre");
  cell->shoe_site_ = s.site("shoe_origin");
  cell->shoe_reach_m_ = shoe_reach(settings);
  // The pairs name everything the bristles can touch (mjcf_builder.cpp): "shoe_" + part, "stand_*".
  cell->touch_part_.assign(static_cast<std::size_t>(s.m()->ngeom), std::string());
  cell->touch_shoe_.assign(static_cast<std::size_t>(s.m()->ngeom), 0);
  for (int p = 0; p < s.m()->npair; ++p) {
    const int g = s.m()->pair_geom1[p] == cell->brush_geom_ ? s.m()->pair_geom2[p] : s.m()->pair_geom1[p];
    const char* name = mj_id2name(s.m(), mjOBJ_GEOM, g);
    const std::string full = name ? name : "";
    const bool shoe = full.rfind("shoe_", 0) == 0;
    cell->touch_part_[g] = shoe ? full.substr(5) : full;
    cell->touch_shoe_[g] = shoe;
  }
  const IoBox& box = IoBox::builtin();
  cell->io_external_a_ = box.indexes_of(IoRole::EStopExternalA);
  cell->io_external_b_ = box.indexes_of(IoRole::EStopExternalB);
  cell->io_partner_ = box.indexes_of(IoRole::EStopPartner);
  cell->io_brush_ = box.indexes_of(IoRole::BrushOutput);

  // Bristles and leather in series: one contact stiffness on every pair the brush has.
  if (cell->brush_geom_ >= 0) {
    mjModel* m = s.m();
    const double inv_weight = m->body_invweight0[2 * cell->brush_body_];
    const double k = 1.0 / (1.0 / settings.bristle_stiffness_n_per_m + 1.0 / settings.shoe_stiffness_n_per_m);
    for (int p = 0; p < m->npair; ++p) set_contact_stiffness(m, p, k, settings.shoe_damping_ratio, inv_weight);
  }

  mjData* d = s.d();
  for (int i = 0; i < kJoints; ++i) d->qpos[i] = q0[i];
  cell->accepted_command_ = cell->filter_r_ = cell->hold_q_ = q0;
  cell->ramp_from_ = q0;
  cell->filter_rd_.setZero();
  cell->state_.session = SessionState::CommandingActive;
  cell->state_.quality = ConnectionQuality::Excellent;
  cell->state_.drives.fill(DriveState::Active);
  mj_kinematics(s.m(), d);  // where the brush is, for the first period's contact gate
  cell->update_contact_gate();
  // The first state must be the arm held where it stands, as the servo holds it from then on: with
  // no drive torque yet it would be falling, and τ_ext would read that as a wrench of several N.
  mj_forward(s.m(), d);
  for (int i = 0; i < kJoints; ++i) d->qfrc_applied[i] = d->qfrc_bias[i];
  mj_forward(s.m(), d);
  cell->measure();
  return cell;
}

void SimulatedCell::stop(const std::string& reason) {
  if (!drives_on_) return;
  drives_on_ = false;
  stop_reason_ = reason;
  for (int i = 0; i < kJoints; ++i) hold_q_[i] = sim_->d()->qpos[i];
}

void SimulatedCell::set_estop(EStopSource source, bool pressed) {
  switch (source) {
    case EStopSource::SmartPad: estop_.smartpad = pressed; break;
    case EStopSource::ExternalA: estop_.external_channel_a = pressed; break;
    case EStopSource::ExternalB: estop_.external_channel_b = pressed; break;
    case EStopSource::Partner: estop_.partner = pressed; break;
  }
}

void SimulatedCell::set_partner_jumper(bool fitted) {
  partner_jumper_ = fitted;
}

bool SimulatedCell::reset() {
  if (any_estop() || !partner_jumper_) return false;
  if (!drives_on_) {
    drives_on_ = true;
    stop_reason_.clear();
    for (int i = 0; i < kJoints; ++i) accepted_command_[i] = sim_->d()->qpos[i];
    filter_r_ = ramp_from_ = accepted_command_;
    filter_rd_.setZero();
  }
  return true;
}

const RobotState& SimulatedCell::step(const RobotCommand& command) {
  // The cabinet's own checks, before anything moves: the safety circuits, then the command.
  if (any_estop() || !partner_jumper_) {
    std::string which;
    if (estop_.smartpad)
      which = to_string(EStopSource::SmartPad);
    else if (estop_.external_channel_a)
      which = to_string(EStopSource::ExternalA);
    else if (estop_.external_channel_b)
      which = to_string(EStopSource::ExternalB);
    else
      which = partner_jumper_ ? to_string(EStopSource::Partner) : "partner circuit open (no jumper plug)";
    stop("emergency stop: " + which);
  }
  if (drives_on_) {
    for (int i = 0; i < kJoints && drives_on_; ++i) {
      const double q = command.q_rad[i];
      const double max_step = robot_.joints[i].velocity_max_rad_s * settings_.period_s;
      std::ostringstream why;
      if (!std::isfinite(q)) {
        why << "command for joint " << i + 1 << " is not a number";
      } else if (q < robot_.joints[i].position_min_rad || q > robot_.joints[i].position_max_rad) {
        why << "command for joint " << i + 1 << " outside its limits";
      } else if (std::abs(q - accepted_command_[i]) > max_step * (1 + 1e-9)) {
        why << "command for joint " << i + 1 << " jumps " << std::abs(q - accepted_command_[i])
            << " rad in one period, beyond v_max·T = " << max_step << " rad";
      }
      if (!why.str().empty()) stop(why.str());
    }
    if (drives_on_) {
      ramp_from_ = accepted_command_;
      accepted_command_ = command.q_rad;
    }
  }
  substep_ = 0;
  brush_output_ = command.brush_on;
  for (int k = 0; k < settings_.substeps(); ++k) physics_step();
  ++periods_;
  update_contact_gate();
  // The state at the period's end, as the sensors see it. This also leaves the position- and
  // velocity-dependent quantities (kinematics, contacts, bias forces) fresh for the next
  // period's first physics step, which therefore need not compute them again.
  mj_forward(sim_->m(), sim_->d());
  measure();
  return state_;
}

// Collision detection is a large share of a step, and the only thing that can touch anything is
// the brush. While the brush is farther from the shoe than both can reach in one period,
// contacts are switched off; they are back on before the two can meet. Decided at a period's
// end, for the whole next period, from the last physics step's positions.
void SimulatedCell::update_contact_gate() {
  mjModel* m = sim_->m();
  const mjData* d = sim_->d();
  bool near = false;
  if (brush_site_ >= 0 && shoe_site_ >= 0) {
    const Eigen::Vector3d brush(d->site_xpos + 3 * brush_site_);
    const Eigen::Vector3d shoe(d->site_xpos + 3 * shoe_site_);
    const double reach = settings_.brush_radius_m + settings_.brush_length_m / 2 + shoe_reach_m_;
    const double travel = kMaxBrushSpeed * settings_.period_s;
    near = (brush - shoe).norm() < reach + travel + 0.05;
  }
  if (near)
    m->opt.disableflags &= ~mjDSBL_CONTACT;
  else
    m->opt.disableflags |= mjDSBL_CONTACT;
  // Whether the bristles slide for the coming period: then their friction (update_bristle_friction)
  // replaces MuJoCo's, which would hold the roller as if it were still.
  bristles_sliding_ = 2 * kPi * brush_speed_hz_ * settings_.brush_radius_m > kBristleSlidingSpeed;
  if (!bristles_sliding_) {
    // From the next step on MuJoCo's friction holds the roller: none of the bristles' on top of it.
    bristle_force_.setZero();
    bristle_moment_.setZero();
  }
  if (!near) return;

  // Near the shoe, most of its parts are still out of reach, yet MuJoCo's only cull for an
  // explicit pair is a bounding-sphere test, which a flat sole or plate under the brush passes —
  // and a capsule–box or capsule–ellipsoid test costs more than the rest of a step. So each
  // pair is culled here, for one period, when the brush is separated from the part along one of
  // the part's own axes by more than it can travel: no contact could be missed. A culled pair
  // gets a margin of −1 m: no contact is ever included below it, and the bounding-sphere test
  // (radii + margin < 0) rejects the pair before any narrow phase.
  const double r = settings_.brush_radius_m, h = settings_.brush_length_m / 2;
  const Eigen::Vector3d centre(d->geom_xpos + 3 * brush_geom_);
  const Eigen::Vector3d axis(d->geom_xmat[9 * brush_geom_ + 2], d->geom_xmat[9 * brush_geom_ + 5],
                             d->geom_xmat[9 * brush_geom_ + 8]);
  const double reach = kMaxBrushSpeed * settings_.period_s + kGateSlack;
  for (int p = 0; p < m->npair; ++p) {
    const int g = m->pair_geom1[p] == brush_geom_ ? m->pair_geom2[p] : m->pair_geom1[p];
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * g);
    const Eigen::Vector3d pos(d->geom_xpos + 3 * g);
    const Eigen::Vector3d a = rot.transpose() * (centre + h * axis - pos);
    const Eigen::Vector3d b = rot.transpose() * (centre - h * axis - pos);
    // Separating axes: the part's own three, then the direction from its centre to the nearest
    // point of the brush's axis (tight for the rounded ellipsoids, whose boxes are loose).
    const Eigen::Vector3d half = half_extents(m, g);
    bool apart = false;
    for (int k = 0; k < 3 && !apart; ++k)
      apart = std::min(a[k], b[k]) - r > half[k] + reach || std::max(a[k], b[k]) + r < -half[k] - reach;
    if (!apart) {
      const Eigen::Vector3d ab = b - a;
      const Eigen::Vector3d nearest = a + std::clamp(-a.dot(ab) / ab.squaredNorm(), 0.0, 1.0) * ab;
      if (nearest.norm() > 1e-9) {
        const Eigen::Vector3d u = nearest.normalized();
        apart = std::min(a.dot(u), b.dot(u)) - r > support(m, g, u) + reach;
      }
    }
    m->pair_margin[p] = apart ? kCulledMargin : 0;
    m->pair_dim[p] = bristles_sliding_ ? 1 : 3;
  }
}

void SimulatedCell::physics_step() {
  const mjModel* m = sim_->m();
  mjData* d = sim_->d();
  const double dt = settings_.timestep_s;
  // Positions and velocities: qfrc_bias is now this instant's. At a period's first step the
  // mj_forward that ended the last period has computed them for this very state already.
  if (substep_ > 0) mj_step1(m, d);
  // Where in the period this step is: the interpolation ramp runs from the previous command
  // to the new one over exactly one period.
  const double phase = std::min(1.0, (substep_ + 1) / static_cast<double>(settings_.substeps()));
  for (int i = 0; i < kJoints; ++i) {
    double& r = filter_r_[i];
    double& rd = filter_rd_[i];
    if (drives_on_) {
      // The reference chases the ramp: a first-order approach (smoothing_s) while near it, and
      // never faster than it can still brake at the acceleration limit — so a small, slow command
      // is followed within a few ms, and a large step is met smoothly, without overshoot and
      // without demanding more torque than the joint has.
      const double target = ramp_from_[i] + phase * (accepted_command_[i] - ramp_from_[i]);
      const double e = target - r;
      const double a_max = settings_.acceleration_max_rad_s2;
      double v_want = std::min(std::sqrt(2 * a_max * std::abs(e)), std::abs(e) / std::max(settings_.smoothing_s, dt));
      v_want = std::copysign(std::min(v_want, robot_.joints[i].velocity_max_rad_s), e);
      rd += std::clamp(v_want - rd, -a_max * dt, a_max * dt);
      r += rd * dt;
    } else {
      r = hold_q_[i];  // brakes: hold where the stop caught the arm
      rd = 0;
    }
    const double kp = settings_.kp_nm_per_rad[i], kd = settings_.kd_nms_per_rad[i];
    double tau = kp * (r - d->qpos[i]) + kd * (rd - d->qvel[i]) + d->qfrc_bias[i];
    const double limit = robot_.joints[i].torque_max_nm;
    tau = std::clamp(tau, -limit, limit);
    // −Kd·q̇ is the joint's damping, integrated implicitly by MuJoCo; add it back here. The
    // drive's torque goes in as an applied joint force (the model has no actuators: mjcf_builder).
    d->qfrc_applied[i] = tau + kd * d->qvel[i];
  }
  apply_external_forces();
  mj_step2(m, d);
  ++substep_;
  update_bristle_friction();

  const double target_hz = brush_output_ && settings_.tool == ToolMount::Brush ? settings_.brush_frequency_hz() : 0;
  brush_speed_hz_ += (target_hz - brush_speed_hz_) * (1 - std::exp(-dt / settings_.brush_spinup_s));
  brush_phase_rad_ = std::fmod(brush_phase_rad_ + 2 * kPi * brush_speed_hz_ * dt, 2 * kPi);
}

void SimulatedCell::apply_external_forces() {
  mjData* d = sim_->d();
  // xfrc_applied acts at a body's centre of mass: a force at point p adds (p − CoM) × F. The
  // push and the brush's forces both land on link7, which carries the tool: they add up.
  for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * link7_body_ + k] = 0;
  if (brush_body_ >= 0)
    for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * brush_body_ + k] = 0;
  auto apply = [&](int body, const Eigen::Vector3d& point, const Eigen::Vector3d& f, const Eigen::Vector3d& t) {
    const Eigen::Vector3d com(d->xipos[3 * body], d->xipos[3 * body + 1], d->xipos[3 * body + 2]);
    const Eigen::Vector3d torque = t + (point - com).cross(f);
    for (int k = 0; k < 3; ++k) {
      d->xfrc_applied[6 * body + k] += f[k];
      d->xfrc_applied[6 * body + 3 + k] += torque[k];
    }
  };
  const Eigen::Vector3d flange(d->site_xpos + 3 * flange_site_);
  apply(link7_body_, flange, push_.head<3>(), push_.tail<3>());
  if (brush_body_ < 0) return;
  // The running brush: its rotor's unbalance spins a force at the rotation frequency, the
  // motor's reaction torque acts about its axis, and the offset the thesis saw shifts in.
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r_flange(d->site_xmat + 9 * flange_site_);
  const Eigen::Vector3d axis = r_flange * settings_.motor_axis();
  const Eigen::Vector3d u1 = r_flange * Eigen::Vector3d::UnitZ().cross(settings_.motor_axis()).normalized();
  const Eigen::Vector3d u2 = axis.cross(u1);
  const double w = 2 * kPi * brush_speed_hz_;
  const double running = settings_.brush_frequency_hz() > 0 ? brush_speed_hz_ / settings_.brush_frequency_hz() : 0;
  const Eigen::Vector3d unbalance =
      settings_.brush_unbalance_kgm * w * w * (std::cos(brush_phase_rad_) * u1 + std::sin(brush_phase_rad_) * u2);
  // The offset's causes (the cable, the mean pull of the running roller) turn with the tool: it is
  // set in the flange frame, as the controller's tool file holds it.
  const Eigen::Vector3d offset = running * (r_flange * settings_.brush_on_force_offset_n);
  const Eigen::Vector3d reaction = running * settings_.brush_reaction_torque_nm * axis;
  const Eigen::Vector3d centre(d->site_xpos + 3 * brush_site_);
  apply(brush_body_, centre, unbalance + offset, reaction);
  apply(brush_body_, centre, bristle_force_, bristle_moment_);
}

// The spinning roller drags the leather along under it: at each of the brush's contacts, a
// force μ·F_n·(rotor speed / rated speed) on the brush against the bristles' velocity relative to
// the shoe (their surface speed ω × r plus the brush's own motion there), F_n being the normal
// force MuJoCo has just solved for that contact (kBristleSlipSpeed says why the speed). It is
// applied during the next physics step (1 ms later), as a wrench at the brush centre. While the
// brush runs MuJoCo's friction of these contacts is off (condim 1, update_contact_gate), so this
// is the only tangential force: it fades with the motor, and MuJoCo's friction is back once stopped.
void SimulatedCell::update_bristle_friction() {
  bristle_force_.setZero();
  bristle_moment_.setZero();
  if (brush_geom_ < 0 || !bristles_sliding_) return;
  const mjModel* m = sim_->m();
  mjData* d = sim_->d();
  const Eigen::Vector3d centre(d->geom_xpos + 3 * brush_geom_);
  const Eigen::Vector3d axis(d->geom_xmat[9 * brush_geom_ + 2], d->geom_xmat[9 * brush_geom_ + 5],
                             d->geom_xmat[9 * brush_geom_ + 8]);
  const Eigen::Vector3d spin = 2 * kPi * brush_speed_hz_ * axis;  // the roller turns about +axis
  const double rated_hz = settings_.brush_frequency_hz();
  const double running = rated_hz > 0 ? std::min(1.0, brush_speed_hz_ / rated_hz) : 0.0;
  mjtNum body_velocity[6];  // [ω; v] of the brush's body at its centre of mass, world frame
  mj_objectVelocity(m, d, mjOBJ_BODY, brush_body_, body_velocity, 0);
  const Eigen::Vector3d w_body(body_velocity[0], body_velocity[1], body_velocity[2]);
  const Eigen::Vector3d v_com(body_velocity[3], body_velocity[4], body_velocity[5]);
  const Eigen::Vector3d com(d->xipos + 3 * brush_body_);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != brush_geom_ && con.geom2 != brush_geom_) continue;
    mjtNum local[6];
    mj_contactForce(m, d, c, local);
    const double normal_force = std::max(0.0, local[0]);
    if (normal_force <= 0) continue;
    const Eigen::Vector3d point(con.pos);
    const Eigen::Vector3d n(con.frame[0], con.frame[1], con.frame[2]);
    const Eigen::Vector3d slip = spin.cross(point - centre) + v_com + w_body.cross(point - com);
    const Eigen::Vector3d tangential = slip - slip.dot(n) * n;
    const double speed = tangential.norm();
    if (speed < 1e-12) continue;
    const double mu = con.friction[0];  // the pair's sliding friction, as when the brush is off
    const Eigen::Vector3d f = -mu * normal_force * running * std::tanh(speed / kBristleSlipSpeed) * tangential / speed;
    bristle_force_ += f;
    bristle_moment_ += (point - centre).cross(f);
  }
}

Eigen::Vector3d SimulatedCell::brush_contact_force() const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  if (brush_geom_ < 0) return total;
  const mjModel* m = sim_->m();
  const mjData* d = sim_->d();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != brush_geom_ && con.geom2 != brush_geom_) continue;
    mjtNum local[6];
    mj_contactForce(m, d, c, local);
    // The contact frame's rows are its axes in the world; the force acts on geom2 from geom1.
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(con.frame);
    Eigen::Vector3d f = frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]);
    total += con.geom2 == brush_geom_ ? f : Eigen::Vector3d(-f);
  }
  return total + bristle_force_;  // and the running bristles' friction (update_bristle_friction)
}

std::vector<BrushContact> SimulatedCell::brush_contacts() const {
  std::vector<BrushContact> out;
  if (brush_geom_ < 0) return out;
  const mjModel* m = sim_->m();
  const mjData* d = sim_->d();
  out.reserve(static_cast<std::size_t>(d->ncon));
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != brush_geom_ && con.geom2 != brush_geom_) continue;
    const int other = con.geom1 == brush_geom_ ? con.geom2 : con.geom1;
    mjtNum local[6];
    mj_contactForce(m, d, c, local);
    // The frame's normal points from geom1 to geom2: away from the shoe when the brush is geom2.
    const Eigen::Vector3d n(con.frame[0], con.frame[1], con.frame[2]);
    BrushContact b;
    b.point = Eigen::Vector3d(con.pos[0], con.pos[1], con.pos[2]);
    b.normal = con.geom2 == brush_geom_ ? n : Eigen::Vector3d(-n);
    b.normal_force_n = std::max(0.0, local[0]);
    b.part = touch_part_[other];
    b.shoe = touch_shoe_[other] != 0;
    out.push_back(std::move(b));
  }
  return out;
}

double SimulatedCell::shoe_normal_force() const {
  if (brush_geom_ < 0) return 0;
  const mjModel* m = sim_->m();
  const mjData* d = sim_->d();
  double sum = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != brush_geom_ && con.geom2 != brush_geom_) continue;
    if (!touch_shoe_[con.geom1 == brush_geom_ ? con.geom2 : con.geom1]) continue;
    mjtNum local[6];
    mj_contactForce(m, d, c, local);
    sum += std::max(0.0, local[0]);
  }
  return sum;
}

void SimulatedCell::measure() {
  const mjModel* m = sim_->m();
  const mjData* d = sim_->d();
  RobotState& s = state_;
  // Time as whole periods: MuJoCo's own clock adds up rounding errors of its timestep.
  s.time_s = static_cast<double>(periods_) * settings_.period_s;
  s.cycle = periods_;
  // The joint torque sensor sits between the gear and the link: the drive's torque, less what
  // the rotor's own inertia took. Reported in KUKA's sense (the load on the drive), so that
  // τ_ext = τ_m − τ_c = Jᵀ F for a force F on the flange.
  mjData* md = model_->d();
  for (int i = 0; i < kJoints; ++i) {
    s.q_rad[i] = d->qpos[i];
    const double sensor = d->qfrc_applied[i] + d->qfrc_passive[i] - m->dof_armature[i] * d->qacc[i];
    s.tau_measured_nm[i] = -sensor + settings_.torque_noise_nm[i] * noise_(rng_);
    md->qpos[i] = d->qpos[i];
    md->qvel[i] = d->qvel[i];
    md->qacc[i] = d->qacc[i];
  }
  // τ_c: the controller's model (perturbed inertials, no tool) at the measured motion.
  const mjModel* mm = model_->m();
  mj_kinematics(mm, md);
  mj_comPos(mm, md);
  mj_comVel(mm, md);
  mjtNum rne[kJoints];
  mj_rne(mm, md, 1, rne);
  for (int i = 0; i < kJoints; ++i) {
    s.tau_commanded_nm[i] = -rne[i];
    s.tau_ext_nm[i] = s.tau_measured_nm[i] - s.tau_commanded_nm[i];
  }
  s.q_commanded_rad = drives_on_ ? accepted_command_ : hold_q_;
  s.safety = drives_on_ ? SafetyState::Normal : SafetyState::StopLevel1;
  s.operation_mode = settings_.operation_mode;
  s.drives.fill(drives_on_ ? DriveState::Active : DriveState::Off);
  s.estop = estop_;
  if (!partner_jumper_) s.estop.partner = true;
  // The terminals by their roles in resources/io/io-box.yaml; normally closed ones read 1
  // while their circuit is whole.
  s.io.fill(false);
  for (int i : io_external_a_) s.io[i] = !estop_.external_channel_a;
  for (int i : io_external_b_) s.io[i] = !estop_.external_channel_b;
  for (int i : io_partner_) s.io[i] = !s.estop.partner;
  for (int i : io_brush_) s.io[i] = brush_output_;
  s.brush_output = brush_output_;
  s.contact_n = shoe_normal_force();
}

}  // namespace capek
