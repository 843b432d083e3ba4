// The core's reports as data (issue 16) and their English wording, which the command line, the
// files and the logs keep word for word as they were before the reports were typed.
#include <gtest/gtest.h>

#include "experiments/parameters.hpp"
#include "experiments/run_phase.hpp"
#include "session/activity_note.hpp"

namespace capek {
namespace {

TEST(CoreNotes, ActivityNotesInTheirEnglish) {
  using C = ActivityNote::Code;
  EXPECT_EQ(to_string(ActivityNote{}), "");
  EXPECT_EQ(to_string(ActivityNote::text("as is")), "as is");
  EXPECT_EQ(to_string(ActivityNote::with(C::StopsPending)),
            "a stop is latched (emergency stop or drives off): release and reset it first");
  EXPECT_EQ(to_string(ActivityNote::with(C::StopLatched, "software stop")), "a stop is latched (software stop): acknowledge it first");
  EXPECT_EQ(to_string(ActivityNote::with(C::Stopped, "drives off")), "stopped: drives off");
  EXPECT_EQ(to_string(ActivityNote::with(C::LinkEnded, "no state")), "link ended: no state");
  EXPECT_EQ(to_string(ActivityNote::with(C::AskLinkEnded, "no state")), "the link ended: no state");
  EXPECT_EQ(to_string(ActivityNote::with(C::Settings, "kp < 0")), "settings: kp < 0");
  EXPECT_EQ(to_string(ActivityNote::with(C::MotionRefused, "out of reach")), "motion refused: out of reach");
  EXPECT_EQ(to_string(ActivityNote::with(C::RefusedStopLatched, "x")), "refused: a stop is latched (x): acknowledge first");
  // The nested answer of a question: the cleaning's resume, the calibration's move.
  EXPECT_EQ(to_string(ActivityNote::not_resumed(ActivityNote::with(C::NotConfirmed))), "not resumed: not confirmed");
  const ActivityNote asked = ActivityNote::with(C::StopWhileAsked, "software stop");
  const ActivityNote move = ActivityNote::pose_not_confirmed(3, asked);
  EXPECT_EQ(to_string(move), "the move to pose 3: a stop was latched while the question was open: software stop");
  EXPECT_EQ(move.inner_note().code, C::StopWhileAsked);
  ActivityNote disturbed(C::Disturbed, {}, {}, C::None, 2);
  disturbed.count = 3;
  disturbed.value = 1.5;
  EXPECT_EQ(to_string(disturbed), "pose 2 was disturbed in 3 recordings in a row (its force changed by up to 1.500000 N)");
  EXPECT_EQ(to_string(ActivityNote(C::NotAtRest, {}, {}, C::None, 4)), "the arm did not come to rest at pose 4");
}

TEST(CoreNotes, RunPhasesInTheirEnglish) {
  using P = RunPhase::Code;
  EXPECT_EQ(to_string(RunPhase{P::StartMove}), "moving to the start pose");
  EXPECT_EQ(to_string(RunPhase{P::Axis, "x"}), "axis x");
  EXPECT_EQ(to_string(RunPhase{P::ToPose, "P2"}), "to P2");
  EXPECT_EQ(to_string(RunPhase{P::PushFlange, "y", {}, -1}), "push the flange along −y");
  EXPECT_EQ(to_string(RunPhase{P::PushFlange, "y", {}, 1}), "push the flange along +y");
  EXPECT_EQ(to_string(RunPhase{P::Case, "robust-500", "z"}), "case robust-500, axis z");
  EXPECT_EQ(to_string(RunPhase{P::TrajectoryMove, {}, {}, 1, 4}), "T1: move 4");
}

TEST(CoreNotes, ParameterProblemsAsDataAndInEnglish) {
  std::vector<ParamSpec> spec(2);
  spec[0].key = "step_rad";
  spec[0].min = 0;
  spec[0].max = 0.1;
  spec[1].key = "poses";
  spec[1].kind = ParamSpec::Kind::Texts;
  spec[1].choices = {"P1", "P2"};
  const auto loaded = load_params_yaml("joint-step:\n  step_rad: 0.01\n  poses: [P1]\n", "f.yaml", "joint-step", spec);
  ASSERT_TRUE(loaded.ok());
  Params p = *loaded.value;
  const auto range = param_override_problem(p, spec, "step_rad=0.2");
  ASSERT_TRUE(range);
  EXPECT_EQ(range->code, ParamProblem::Code::OutOfRange);
  EXPECT_EQ(range->key, "step_rad");
  EXPECT_EQ(range->got, "0.2");
  EXPECT_EQ(range->max, 0.1);
  EXPECT_EQ(to_string(*range), "step_rad: must be within [0, 0.1], got 0.2");
  const auto choice = param_override_problem(p, spec, "poses=P1,P7");
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->code, ParamProblem::Code::NotAChoice);
  EXPECT_EQ(to_string(*choice), "poses: expected one of P1, P2, got 'P7'");
  const auto unknown = param_override_problem(p, spec, "nope=1");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(to_string(*unknown), "nope: unknown parameter (expected one of: step_rad, poses)");
  const auto bare = param_override_problem(p, spec, "nope");
  ASSERT_TRUE(bare);
  EXPECT_EQ(to_string(*bare), "expected key=value, got 'nope'");
  // The string form is the same words; a good value changes the parameter and reports nothing.
  EXPECT_EQ(apply_param_override(p, spec, "step_rad=x").value_or(""), "step_rad: expected a finite number, got 'x'");
  EXPECT_FALSE(param_override_problem(p, spec, "step_rad=0.05"));
  EXPECT_EQ(p.number("step_rad"), 0.05);
}

// A phrase fills its pattern in one pass: an argument's own "%2" is not filled again, a %N without
// an argument stays, numbers as printf writes them, a nested phrase filled too; a verbatim one as is.
TEST(Phrase, FillsItsPatternOnceInEnglish) {
  const Phrase inner(CAPEK_PHRASE("test", "joint %1 at %2 rad"), {3, Phrase::Arg::f(0.5, 2)});
  const Phrase p(CAPEK_PHRASE("test", "%1 (%2): %3, %4 %%5"), {"100%2", Phrase::Arg::g(1234567.0, 4), inner});
  EXPECT_EQ(to_string(p), "100%2 (1.235e+06): joint 3 at 0.50 rad, %4 %%5");
  EXPECT_EQ(to_string(Phrase("a file's 50% text")), "a file's 50% text");
  EXPECT_TRUE(Phrase().empty());
  EXPECT_FALSE(Phrase(CAPEK_PHRASE("test", "")).verbatim());
  EXPECT_EQ(fill_pattern("%1%1%2", {"a", "b"}), "aab");
}

}  // namespace
}  // namespace capek
