// capek fk / capek ik: kinematics as machine-readable JSON, one object per answer.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "config/robot_yaml.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "model/forward_kinematics.hpp"
#include "util/json.hpp"

namespace capek::cli {
namespace {

RobotDescription robot_from(Args& args) {
  const auto file = args.value("--description");
  if (!file) return RobotDescription::builtin();
  auto loaded = load_robot_yaml_file(*file);
  if (!loaded.ok()) {
    std::string first = loaded.errors.front().to_string();
    if (loaded.errors.size() > 1) first += " (and " + std::to_string(loaded.errors.size() - 1) + " more)";
    args.fail("--description: " + first);
  }
  return *loaded.value;
}

std::string ik_json(const IkResult& r) {
  nlohmann::ordered_json solutions = nlohmann::ordered_json::array();
  for (int c = 0; c < 8; ++c) {
    const IkSolution& s = r.columns[c];
    const ArmConfiguration cfg = ArmConfiguration::from_column(c);
    solutions.push_back({{"q", s.has_q ? json_numbers(s.q) : nlohmann::ordered_json::array()},
                         {"valid", s.valid()},
                         {"reason", to_string(s.reason())},
                         {"configuration", {{"shoulder", cfg.shoulder}, {"elbow", cfg.elbow}, {"wrist", cfg.wrist}}}});
  }
  return json_text({{"solutions", std::move(solutions)}});
}

Pose pose_from_12(const double* v) {
  Pose t = Pose::Identity();
  t.matrix() << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], 0, 0, 0, 1;
  return t;
}

// Streams one JSON line per input line; a bad line yields {"error": …} there, a message
// naming FILE:LINE on stderr, and exit code 2 at the end.
int ik_batch(const RobotDescription& robot, const std::string& file) {
  std::ifstream in_file;
  std::istream* in = &std::cin;
  if (file != "-") {
    in_file.open(file);
    if (!in_file) throw UsageError("ik: --batch: cannot open '" + file + "'");
    in = &in_file;
  }
  std::string line;
  int line_no = 0, bad = 0;
  while (std::getline(*in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::vector<double> v;
    std::string w;
    bool ok = true;
    while (words >> w) {
      const auto x = parse_number(w);
      if (!x) ok = false;
      v.push_back(x.value_or(0));
    }
    if (v.empty() && ok) continue;  // blank line
    if (!ok || v.size() != 13) {
      const std::string msg =
          "line " + std::to_string(line_no) + ": expected 13 finite numbers (12 pose values, then delta)";
      std::fprintf(stderr, "capek ik: --batch %s:%d: expected 13 finite numbers\n", file.c_str(), line_no);
      std::printf("%s\n", json_text({{"error", msg}}).c_str());
      ++bad;
    } else {
      std::printf("%s\n", ik_json(solve_ik(robot, pose_from_12(v.data()), v[12])).c_str());
    }
    std::fflush(stdout);
  }
  return bad ? 2 : 0;
}

}  // namespace

int cmd_fk(Args& args) {
  const RobotDescription robot = robot_from(args);
  const auto q = args.numbers("--joints", 7);
  if (!q) args.fail("--joints q1 … q7 is required (radians)");
  args.finish();
  JointVector jq = Eigen::Map<const JointVector>(q->data());
  const KinematicState k = forward_kinematics(robot, jq);
  nlohmann::ordered_json t = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.push_back(k.flange.matrix()(r, c));
  const nlohmann::ordered_json answer = {
      {"T", std::move(t)},
      {"delta", arm_angle(robot, jq)},
      {"points",
       {{"S", json_numbers(k.S)}, {"E", json_numbers(k.E)}, {"W", json_numbers(k.W)}, {"F", json_numbers(k.F)}}},
      {"within_limits", robot.within_limits(jq)}};
  std::printf("%s\n", json_text(answer).c_str());
  return 0;
}

int cmd_ik(Args& args) {
  const RobotDescription robot = robot_from(args);
  if (const auto batch = args.value("--batch")) {
    args.finish();
    return ik_batch(robot, *batch);
  }
  const auto pose = args.numbers("--pose", 12);
  if (!pose) args.fail("--pose r11 r12 r13 px r21 r22 r23 py r31 r32 r33 pz is required (or --batch FILE)");
  const auto delta = args.numbers("--delta", 1);
  if (!delta) args.fail("--delta D is required (radians)");
  args.finish();
  std::printf("%s\n", ik_json(solve_ik(robot, pose_from_12(pose->data()), (*delta)[0])).c_str());
  return 0;
}

}  // namespace capek::cli
