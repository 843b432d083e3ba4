#pragma once
// KDL as an independent oracle (tests) and baseline (bench). Only test and bench targets may
// include this: KDL never enters capek_core or the capek executable.
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "model/robot_description.hpp"
#include "model/types.hpp"

namespace capek::kdl {

// One KDL segment per joint, Rz(q) · Frame::DH(a, α, d, θ_offset) — KDL's DH is the same
// standard convention as ours — then a fixed segment for flange_from_frame7, so the chain's tip
// is the flange and KDL's Jacobian refers to the same point as capek::flange_jacobian.
KDL::Chain make_chain(const RobotDescription& robot);

KDL::Frame to_kdl(const Pose& pose);
Pose from_kdl(const KDL::Frame& frame);

KDL::JntArray to_kdl(const JointVector& q);
JointVector from_kdl(const KDL::JntArray& q);

// KDL's Jacobian (rows [v; ω], base frame, reference point at the tip) as ours.
Jacobian from_kdl(const KDL::Jacobian& j);

}  // namespace capek::kdl
