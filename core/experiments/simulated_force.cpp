#include "experiments/simulated_force.hpp"

#include <cmath>

#include "analysis/step_metrics.hpp"
#include "loop/control_loop.hpp"
#include "record/recorder.hpp"
#include "util/json_writer.hpp"

namespace capek {
namespace {

constexpr const char* kStepNames[4] = {"0→+F", "+F→0", "0→−F", "−F→0"};

}  // namespace

SimulatedForceResult run_simulated_force(RobotLink& link, const RobotDescription& robot,
                                         const ControllerSettings& settings, const ToolDescription& tool,
                                         const SimulatedForceParams& p, const std::string& out_dir, RunMeta meta,
                                         const std::function<bool()>& should_abort) {
  SimulatedForceResult result;
  ControlLoop loop(robot, settings, SupervisorSettings{}, tool);
  Recorder recorder;
  meta.fault_codes = fault_code_table();
  std::string error;
  if (!recorder.start(out_dir, true, meta, &error)) {
    result.aborted = true;
    result.abort_reason = "cannot record: " + error;
    return result;
  }
  // The levels of the injected force: lead-in at 0, then +F, 0, −F, 0.
  const double levels[5] = {0, p.force_n, 0, -p.force_n, 0};
  const double starts[5] = {0, p.lead_in_s, p.lead_in_s + p.hold_s, p.lead_in_s + 2 * p.hold_s,
                            p.lead_in_s + 3 * p.hold_s};
  const double end_s = p.lead_in_s + 4 * p.hold_s;

  std::vector<double> t, d;
  RobotState state;
  if (!link.receive(state)) {
    result.aborted = true;
    result.abort_reason = "no state from the robot: " + link.last_error();
    recorder.stop();
    return result;
  }
  const double t_start = state.time_s;
  int level = -1;
  while (true) {
    const double now = state.time_s - t_start;
    if (now > end_s + 1e-9) {
      result.completed = true;
      break;
    }
    if (should_abort && should_abort()) {
      result.aborted = true;
      result.abort_reason = "aborted by the operator";
      loop.request_stop();
    }
    int want = 0;
    for (int k = 0; k < 5; ++k)
      if (now + 1e-9 >= starts[k]) want = k;
    if (want != level) {
      level = want;
      Wrench w = Wrench::Zero();
      w[p.axis] = levels[level];
      loop.set_injected_wrench(w);
    }
    const RobotCommand& cmd = loop.cycle(state);
    link.send(cmd);
    const Sample& s = loop.sample();
    recorder.push(s);
    t.push_back(now);
    d.push_back(s.flange_p_m[p.axis] - s.reference_p_m[p.axis]);
    if (loop.supervisor().stopped()) {
      result.aborted = true;
      if (result.abort_reason.empty())
        result.abort_reason = std::string("stopped: ") + describe(loop.supervisor().reason()) + " " +
                              std::string(loop.supervisor().detail());
      // Hold a moment so the record shows the stop, then end.
      for (int k = 0; k < 10 && link.receive(state); ++k) {
        link.send(loop.cycle(state));
        recorder.push(loop.sample());
      }
      break;
    }
    if (!link.receive(state)) {
      result.aborted = true;
      result.abort_reason = "link ended: " + link.last_error();
      break;
    }
  }

  // Metrics of each transition that was fully recorded.
  const double k = settings.stiffness[p.axis];
  for (int step = 0; step < 4; ++step) {
    const double t0 = starts[step + 1];
    const double t1 = t0 + p.hold_s;
    if (t.empty() || t.back() < t1 - 1e-6) break;
    std::vector<double> ts, ys;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t0 - 0.5 && t[i] <= t1 + 1e-9) {
        ts.push_back(t[i]);
        ys.push_back(d[i]);
      }
    StepMetricsOptions o;
    o.settling_band_fraction = 0.05;
    o.settling_band_min = 2e-4;
    const StepMetrics m = step_metrics(ts, ys, t0, o);
    StepResult r;
    r.step = kStepNames[step];
    r.deflection_m = m.measured_final_value;
    r.expected_m = levels[step + 1] / k;
    r.time_constant_s = m.time_constant_63;
    r.overshoot = m.overshoot;
    r.settled = m.settled;
    result.steps.push_back(r);
  }
  recorder.stop();
  result.samples = recorder.samples_written();
  result.drops = recorder.drops();

  JsonWriter j;
  j.begin_object();
  j.key("experiment").value("simulated-force");
  j.key("axis").value(std::string(1, "xyz"[p.axis]));
  j.key("force_n").value(p.force_n);
  j.key("stiffness_n_per_m").value(k);
  j.key("mode").value(to_string(settings.mode));
  j.key("completed").value(result.completed);
  j.key("aborted").value(result.aborted);
  if (result.aborted) j.key("abort_reason").value(result.abort_reason);
  j.key("samples").value(static_cast<long long>(result.samples));
  j.key("drops").value(static_cast<long long>(result.drops));
  j.key("steps").begin_array();
  for (const auto& s : result.steps) {
    j.begin_object().key("step").value(s.step).key("deflection_m").value(s.deflection_m);
    j.key("expected_m").value(s.expected_m).key("time_constant_s").value(s.time_constant_s);
    j.key("overshoot").value(s.overshoot).key("settled").value(s.settled).end_object();
  }
  j.end_array().end_object();
  write_text_file_atomically(out_dir + "/summary.json", j.str() + "\n", &error);
  return result;
}

}  // namespace capek
