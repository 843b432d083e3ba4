#pragma once
// A session as `capek` makes one: one loop over a link, started, with an Asker that answers every
// question with `answer` (yes unless told otherwise) and counts the questions.
#include <functional>
#include <memory>
#include <vector>

#include "session/session.hpp"

namespace capek {

struct TestSession {
  std::vector<Question> asked;
  std::function<bool(const Question&)> answer = [](const Question&) { return true; };
  ImmediateAsker asker{[this](const Question& q) {
    asked.push_back(q);
    return answer(q);
  }};
  Session session;

  TestSession(RobotLink& link, SimulatedCell* cell, const ControllerSettings& settings = {},
              const ToolDescription& tool = ToolDescription::none())
      : session(link, RobotDescription::builtin(), settings, tool, cell) {
    session.set_asker(&asker);
    session.start();
  }
};

}  // namespace capek
