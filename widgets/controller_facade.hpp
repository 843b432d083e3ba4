#pragma once
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <atomic>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "calibration/calibration_run.hpp"
#include "check/connection_check.hpp"
#include "clean/cleaning_plan.hpp"
#include "console_link.hpp"
#include "console_status.hpp"
#include "control/controller_settings.hpp"
#include "control/tool.hpp"
#include "experiments/runner.hpp"
#include "fri/fri_link.hpp"
#include "link/state_sample.hpp"
#include "loop/control_loop.hpp"
#include "record/recorder.hpp"
#include "record/spsc_ring.hpp"
#include "sample_history.hpp"
#include "session/session.hpp"
#include "shoe/coverage.hpp"
#include "shoe/shoe_description.hpp"
#include "sim/sim_link.hpp"
#include "sim/simulated_cell.hpp"

namespace capek::console {

// One cycle's normal force of a cleaning, worker to GUI.
struct CleaningForcePoint {
  double t_s = 0, force_n = 0;
  bool truth = false;  // the physics' contact_n
};

// The console's one door to the controller core. A worker thread holds the console's one Session
// (the simulated cell behind SimLink, paced to the wall clock, or the FriLink, under a
// ConsoleLink that gates the robot's session; one ControlLoop for the console's whole life)
// exactly as `capek` wires it, and runs the activities (experiments, calibration) on it; each
// cycle it publishes a Sample and a CellStatus through lock-free SPSC rings. On the GUI thread a
// QTimer drains them into a SampleHistory and emits updated(); widgets read that and the latest
// status, and send requests through the methods below, which only use the loop's thread-safe
// entry points or queue work for the worker's next cycle boundary. Nothing here decides anything
// about control: the loop and its supervisor do. (This file: the worker session and its
// publishing; controller_facade_activities.cpp: the activities; result_text: their summaries.)
class ControllerFacade : public QObject {
  Q_OBJECT
 public:
  struct Options {
    bool realtime = true;  // paced to the wall clock (false: as fast as it goes)
    int poll_hz = 30;      // how often the GUI drains the rings (25–40 Hz)
    QString pose = QStringLiteral("P3");
    // Set: the loop runs over a FriLink to this robot (or capek-sim) instead of the embedded cell.
    std::optional<fri::FriLinkSettings> robot;
  };
  explicit ControllerFacade(Options options, QObject* parent = nullptr);
  ~ControllerFacade() override;

  bool start(QString* error);  // builds the cell, link and loop and starts the worker
  void shutdown();             // stops the worker (and a recording); idempotent

  // GUI thread, as of the last updated().
  const CellStatus& status() const { return status_; }
  const SampleHistory& history() const { return history_; }
  // A latched stop, or a robot session the console refuses to command (its period differs).
  bool stopped() const { return status_.reason != StopReason::None || status_.period_refused; }
  bool period_refused() const { return status_.period_refused; }
  std::uint64_t cycles_seen() const { return statuses_seen_; }
  std::uint64_t gui_drops() const { return gui_drops_.load(); }
  QString link_description() const;  // the link's own English (files, logs)
  // Over FRI the link's description as data, for the console to word (Texts::fri_link); none otherwise.
  std::optional<fri::LinkDescription> fri_link_description() const;
  // False over FRI: the simulated cell's inputs (e-stop buttons, jumper) do not exist there.
  bool simulated() const { return fri_ == nullptr; }
  bool paced() const { return options_.realtime; }  // the embedded cell paced to the wall clock
  // Over FRI: a session is delivering states (false before the first and after a loss).
  bool link_up() const { return link_up_.load(); }
  int link_losses() const { return link_losses_.load(); }
  std::optional<fri::FriLinkStats> fri_stats() const;
  // Over FRI: what arrived and was refused since the wait or the last message accepted
  // (FriLink::refusals(): count, sender, reason, the version it looks like); "" otherwise.
  QString fri_refusals() const;
  // From the cycle in which the e-stop or stop state last changed to the drain that showed it, ms.
  double last_stop_change_latency_ms() const { return last_change_latency_ms_; }
  double period_s() const { return period_s_; }
  // Over FRI: why the robot's session is refused (its period, at which the settings are not valid).
  QString period_refusal() const;
  int poll_interval_ms() const { return poll_.interval(); }
  // The last ~2 s of per-cycle timing, µs.
  const std::deque<double>& recent_cycle_cost_us() const { return cost_us_; }
  const std::deque<double>& recent_jitter_us() const { return jitter_us_; }
  // Every jitter value since collect_jitter(true), for the benchmark.
  void collect_jitter(bool on) {
    collect_ = on;
    collected_jitter_us_.clear();
  }
  const std::vector<double>& collected_jitter_us() const { return collected_jitter_us_; }

  // The settings the loop is running (updated once the loop has taken them).
  ControllerSettings active_settings() const;
  QString active_fingerprint() const;
  // Validated by the loop; taken at a cycle boundary. False with the reasons when invalid.
  bool apply_settings(const ControllerSettings& s, QString* error);

  void software_stop();  // the operator's software Stop (latched like every stop)
  void acknowledge();    // resets the (simulated) cabinet, then asks the supervisor
  QString last_acknowledge_refusal() const;  // English (the core's words), or why the session is refused
  StopCauses last_acknowledge_refusal_causes() const;  // the same causes as figures (Texts::causes)
  // How many Acknowledges the loop refused so far (ControlLoop::acknowledge_refusal_count).
  unsigned acknowledge_refusal_count() const;
  // The simulated cell's inputs (the lab's buttons and plugs).
  void set_estop(EStopSource source, bool pressed);
  void set_partner_jumper(bool fitted);
  // The caller has asked for confirmation. Switching on is refused while a stop is latched (the
  // loop refuses it too, should a stop come between): never kept to act after Acknowledge.
  bool set_brush(bool on, QString* error = nullptr);
  bool move_to(const JointVector& q, QString* error);
  // The same, named for the operator ("P3"): the banner says "moving to P3, 2.1 s left".
  bool move_to(const JointVector& q, const QString& name, QString* error);
  // The operator's move in progress (GUI thread, as of the last updated()): its name and the
  // seconds left of its planned duration; nullopt when none runs (done, stopped, or replaced).
  struct MoveInProgress {
    QString name;
    double seconds_left = 0;
  };
  std::optional<MoveInProgress> move_in_progress() const;
  // How long move_to(q) takes from where the arm is now (its trajectory at the loop's limits), s.
  double move_duration_s(const JointVector& q) const;

  bool start_recording(const QString& dir, Phrase* why);  // the recorder's reason, worded when shown
  void stop_recording();
  bool recording() const { return recorder_.recording(); }
  const Recorder& recorder() const { return recorder_; }
  QString recording_dir() const { return recording_dir_; }
  // Seconds the recording in progress has run (the session's clock), 0 when none runs.
  double recording_seconds() const;

  // Runs a thesis procedure (experiment_names()) through the core's runner on the worker, as an
  // activity of the console's session (its one loop), while the plots, e-stops and recording stay
  // live. The runner asks `confirm` with its question (its plan in English, the start pose, the
  // planned duration) before anything moves, on the GUI thread, and the loop keeps cycling
  // (holding) until the answer.
  // False (nothing started) when busy or the parameters are invalid; everything else —
  // a latched stop, no confirmation — is the runner's refusal, reported by experimentFinished().
  using Confirm = std::function<bool(const Question& q)>;
  bool start_experiment(const QString& name, const std::vector<std::string>& overrides, const QString& out_dir,
                        Confirm confirm, QString* error);
  void abort_experiment() { abort_experiment_ = true; }
  bool experiment_busy() const { return experiment_phase_.load() != ExperimentPhase::None; }
  QString experiment_phase_text() const;  // the runner's last phase, in the current language
  // The running (or last) experiment's progress, 0–1, as the runner reports it: 1 only once a run
  // has completed; an aborted run keeps where it got to.
  double experiment_progress() const { return experiment_progress_.load(); }

  // The payload calibration (issue 8) through the core's run_calibration on the worker, over the
  // console's link like an experiment (plots, e-stops and recording stay live). `confirm` is asked
  // on the GUI thread before every move, with the target; false aborts with nothing moved further.
  // Progress and the running estimate arrive as calibrationProgress(), the end as
  // calibrationFinished(). False (nothing started) when busy or the settings cannot be run.
  // A run that moved and did not complete leaves the arm holding under a latched software stop.
  using ConfirmPose = std::function<bool(int pose, int poses, bool brush_on, const JointVector& q)>;
  bool start_calibration(const CalibrationRunSettings& s, ConfirmPose confirm, QString* error);
  void abort_calibration() { abort_calibration_ = true; }
  bool calibration_busy() const { return calibration_phase_.load() != ExperimentPhase::None; }
  // The poses a calibration with these settings would visit from where the arm is now (GUI thread;
  // empty with the reason when they cannot make a well-conditioned set).
  std::vector<JointVector> plan_calibration(const CalibrationPoseSettings& s, QString* why) const;

  // Shoe cleaning (issue 14) through the core's plan_cleaning and run_cleaning, an activity of the
  // console's session like an experiment.
  // - plan_cleaning: the plan alone, nothing moves, made where it is called (empty with the reason).
  // - plan_cleaning_async: the same on a thread of its own, so that the window stays live (the
  //   built-in shoe's plan takes about 1.4 s); `done` is called on the GUI thread. One plan at a
  //   time: refused at once with the reason while one is being made (cleaning_planning()) and for
  //   settings that do not validate.
  // - start_cleaning: refused at once with its reason while stopped, while another activity runs or
  //   a plan is being made, or when the shoe or the shift cannot be run. Otherwise the cleaning is
  //   busy from here: the plan is made off the GUI thread, and one that cannot be made (or an Abort
  //   meanwhile) ends it as refused, through cleaningFinished(). With the plan, cleaningStarted(),
  //   and on the worker the embedded cell gets the shoe (its primitives at its pose, displaced by
  //   `shift`) when it has another, and the plan is run, asking through `ask` (the StartCleaning
  //   question, and ResumeCleaning after a stop once it is acknowledged), recording into out_dir.
  //   `shift` is the embedded cell's only (refused over FRI). Progress: cleaning_progress(), the
  //   coverage and the normal force below, each updated(); the end: cleaningFinished() with
  //   cleaning_result().
  struct ShoeShift {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    double yaw_rad = 0;
  };
  using Ask = std::function<bool(const Question& q)>;  // GUI thread; true: yes
  std::optional<CleaningPlan> plan_cleaning(const ShoeDescription& shoe, const CleaningSettings& s,
                                            QString* why) const;
  // `why`: the core's reason (a phrase, worded when shown, so it follows a language switch).
  using PlanDone = std::function<void(std::optional<CleaningPlan> plan, const Phrase& why)>;
  bool plan_cleaning_async(const ShoeDescription& shoe, const CleaningSettings& s, PlanDone done, QString* why);
  bool cleaning_planning() const { return planner_.joinable(); }
  bool start_cleaning(const ShoeDescription& shoe, const CleaningSettings& s, const std::optional<ShoeShift>& shift,
                      const QString& out_dir, Ask ask, QString* error);
  void abort_cleaning() { abort_cleaning_ = true; }
  bool cleaning_busy() const { return cleaning_phase_.load() != ExperimentPhase::None; }
  // GUI thread, as of the last updated().
  struct CleaningProgress {
    int stroke = -1, strokes = 0;    // 0-based; -1 before the first
    int touch = -1, touches = 0;     // the touch finding the shoe (0-based); -1 when none runs
    double stroke_fraction = 0;      // of the stroke's brushing, 0–1
    double overall = 0;              // of the plan's strokes, 0–1 (1 once completed)
    double normal_force_n = std::numeric_limits<double>::quiet_NaN();  // the last cycle's
    bool force_truth = false;        // the physics' contact_n (else the controller's wrench along the normal)
    QString phase;                   // the run's last progress message (the core's English: only whether one came is used)
  };
  const CleaningProgress& cleaning_progress() const { return cleaning_progress_; }
  // The running (or last) cleaning's plan (null before the first start).
  std::shared_ptr<const CleaningPlan> cleaning_plan() const { return cleaning_plan_gui_; }
  // Its coverage grid's cells (the shoe's frame) and which are brushed, and where the shoe is.
  const std::vector<CoverageGrid::Cell>& coverage_cells() const { return coverage_cells_; }
  const std::vector<bool>& coverage_brushed() const { return coverage_brushed_; }
  int coverage_brushed_count() const { return coverage_brushed_count_; }
  Pose coverage_shoe_pose() const { return coverage_shoe_pose_; }
  // The normal force of the running (or last) cleaning, every cycle: (controller time s, N).
  const std::deque<std::pair<double, double>>& normal_force_history() const { return normal_force_; }
  struct CleaningResult {
    bool refused = false, completed = false, aborted = false;
    ActivityNote why;  // why refused or not completed, worded when shown (Texts::activity_note)
    int stopped_in = -1, resumes = 0, strokes = 0, strokes_completed = 0;
    double rms_error_n = 0, max_force_n = 0, coverage = 0, duration_s = 0, estimated_s = 0;
    bool truth = false;
    bool located = false;  // the touches found the shoe; where, from where it was expected:
    Eigen::Vector3d found_shift_m = Eigen::Vector3d::Zero();
    double found_yaw_deg = 0, fit_rms_mm = 0;
    QString out_dir;    // empty when nothing was written (refused)
    QStringList files;  // the files written there
    QString figure_error;
  };
  const CleaningResult& cleaning_result() const { return cleaning_result_; }
  // The embedded cell's settings as the 3D view should draw them (its shoe after a cleaning put
  // another; over FRI the cleaning's shoe at its planned pose). GUI thread; cellChanged() says when.
  const CellSettings& shown_cell() const { return shown_cell_; }
  // A scanned shoe (no primitives) drawn as its mesh; null otherwise.
  std::shared_ptr<const TriangleMesh> shown_shoe_mesh() const { return shown_mesh_; }

  // The connection check (issue 15, core/check) over FRI: a monitor-only run of `seconds` of the
  // robot's time in which the console answers every state with the robot's own position (the loop
  // does not cycle; nothing moves), judged against the active tool; report.md and summary.json go
  // to out_dir (made if missing). Refused on the embedded cell and while an activity or a check
  // runs. It starts with the next state (waiting for the robot's session, if there is none yet);
  // its end (done, aborted, or the link lost) is checkFinished(), with check_result().
  bool start_check(double seconds, const QString& out_dir, QString* error);
  void abort_check() { abort_check_ = true; }
  bool check_busy() const { return check_phase_.load() != ExperimentPhase::None; }
  double check_progress() const { return check_progress_.load(); }
  struct CheckResult {
    CheckReport report;
    QString out_dir;
    QString write_error;  // empty when report.md and summary.json were written
  };
  CheckResult check_result() const;  // the last finished check (GUI thread, after checkFinished())

  // The tool the loop compensates (the cell's built-in one until apply_tool).
  ToolDescription active_tool() const;
  // Validated as a tool file is; the loop takes it at a cycle boundary (status().tool_mass_kg
  // shows when), and the loops the console builds later (after an experiment) use it too.
  bool apply_tool(const ToolDescription& tool, QString* error);

 Q_SIGNALS:
  void updated();
  void experimentFinished(bool completed, const QString& summary, const QString& out_dir);
  // GUI thread. `estimate` is the pass's fit so far (ok once 6 poses are recorded).
  void calibrationProgress(const capek::CalibrationProgress& progress, int recorded,
                           const capek::PayloadEstimate& estimate);
  void calibrationFinished(const capek::CalibrationRunResult& result);
  void cleaningReplanned();  // GUI thread: the touches found the shoe; cleaning_plan() is the plan there
  void cleaningStarted();   // GUI thread: the run is confirmed or refused soon; the plan and cells are there
  void cleaningFinished();  // GUI thread: cleaning_result() has it
  void cellChanged();       // shown_cell() changed
  void checkFinished();     // GUI thread: check_result() has it

 private:
  // Planning: the cleaning's plan is being made (GUI thread's; the worker takes Pending only).
  enum class ExperimentPhase { None, Planning, Pending, Running };
  struct CellRequests {
    std::vector<std::pair<EStopSource, bool>> estops;
    std::optional<bool> jumper;
    bool acknowledge = false;
  };

  void poll();
  void run();  // the worker thread
  void take_cell_requests();
  // `notch`: the loop's, or a default (not running) one for a state no loop cycled.
  void publish(const RobotState& state, const Sample& sample, bool stopped, StopReason reason, std::string_view detail,
               double cost_us, double jitter_us, const NotchStatus& notch = {});
  void publish_cycle();                        // the session's cycle just run
  void publish_held(const RobotState& state);  // a state the ConsoleLink answered itself
  void run_experiment_now();
  void run_calibration_now();
  void run_cleaning_now();
  void publish_cleaning();  // worker, each cycle of a cleaning: its force and newly brushed cells
  void drain_cleaning();    // GUI thread, in poll()
  ToolDescription current_tool() const;
  void rebuild_cell(CellSettings settings, const JointVector& q);
  void link_lost();
  void check_settings_taken();
  bool activity_busy() const { return experiment_busy() || calibration_busy() || cleaning_busy() || check_busy(); }
  void start_check_now();                  // worker, before a receive: the pending check begins
  bool observe_check(const RobotState& s);  // worker: each state of the check; false once done
  void finish_check(const std::string& ended);  // worker: evaluate, write, tell the GUI

  Options options_;
  const RobotDescription& robot_;
  CellSettings cell_settings_;
  const ToolDescription* tool_ = nullptr;
  bool follow_period(double robot_period_s, Phrase* why);  // the worker, in the link's receive
  // The loop's period: the cell's, or over FRI the robot's session's once followed (worker writes).
  std::atomic<double> period_s_{0.01};
  mutable std::mutex period_refusal_mutex_;
  Phrase period_refusal_;  // why the robot's period could not be followed
  std::unique_ptr<SimulatedCell> cell_;
  std::unique_ptr<ConsoleLink> link_;  // over SimLink on the cell, or over the FriLink
  fri::FriLink* fri_ = nullptr;        // under link_ when it is the FriLink
  std::unique_ptr<Session> session_;   // the console's one session and loop; cycled by the worker only
  std::atomic<bool> link_up_{false};
  std::atomic<int> link_losses_{0};
  std::atomic<bool> period_refused_{false};  // worker writes: this session's period is not the console's
  std::string lost_reason_;                  // worker
  bool loss_pending_ = false;                // worker: a loss the loop has not cycled (latched) yet
  Sample last_published_;                    // worker: publish()'s last sample
  StateSampler sampler_;                     // worker: samples of states the loop did not cycle
  KinematicState held_fk_;
  Sample held_;
  std::thread worker_;
  std::atomic<bool> quit_{false};

  SpscRing<Sample> samples_{8192};
  SpscRing<CellStatus> statuses_{256};
  std::atomic<std::uint64_t> gui_drops_{0};
  Recorder recorder_;
  QString recording_dir_;
  double recording_started_s_ = 0;  // GUI: the session's time when the recording started

  // GUI: the operator's last named move and when (session time) its planned duration ends.
  QString move_name_;
  double move_end_s_ = 0;
  std::uint64_t move_started_cycle_ = 0;
  Sample last_sample_;  // GUI: the last sample drained

  std::mutex requests_mutex_;
  CellRequests requests_;
  bool partner_jumper_ = true;  // worker

  mutable std::mutex settings_mutex_;
  ControllerSettings active_, submitted_;
  std::atomic<std::uint64_t> submitted_generation_{0};
  std::uint64_t taken_generation_ = 0;  // worker

  std::atomic<ExperimentPhase> experiment_phase_{ExperimentPhase::None};
  std::atomic<bool> abort_experiment_{false};
  std::atomic<double> experiment_progress_{0};
  // Handed over with the phase (written before it is set to Pending, read by the worker after).
  std::string experiment_name_, experiment_dir_;
  std::unique_ptr<Params> experiment_params_;
  Confirm confirm_;
  mutable std::mutex phase_mutex_;
  std::optional<RunPhase> phase_;  // the runner's last phase, worded when shown
  // The cleaning's last progress message, the core's English for `capek clean --progress`: the
  // panel words the stroke and touch from their numbers and uses this only to know one came.
  std::string cleaning_phase_text_;
  std::atomic<ExperimentPhase> calibration_phase_{ExperimentPhase::None};
  std::atomic<bool> abort_calibration_{false};
  CalibrationRunSettings calibration_settings_;  // handed over with the phase, like the experiment's
  ConfirmPose confirm_pose_;
  std::optional<ToolDescription> applied_tool_;       // under settings_mutex_
  std::vector<std::pair<EStopSource, bool>> estops_;  // worker: the cell's inputs, kept over a rebuild
  QString link_description_;

  // The connection check, handed over with its phase like the experiment's.
  std::atomic<ExperimentPhase> check_phase_{ExperimentPhase::None};
  std::atomic<bool> abort_check_{false};
  std::atomic<double> check_progress_{0};
  CheckSettings check_settings_;
  std::string check_dir_;
  std::unique_ptr<ConnectionCheck> check_;  // worker, while it runs
  fri::FriLinkStats check_before_;          // worker: the link's stats when it began
  mutable std::mutex check_mutex_;
  CheckResult check_result_;                // under check_mutex_

  // The cleaning, handed over with its phase like the experiment's.
  std::atomic<ExperimentPhase> cleaning_phase_{ExperimentPhase::None};
  std::atomic<bool> abort_cleaning_{false};
  struct CleaningJob {
    ShoeDescription shoe;
    CleaningSettings settings;
    std::optional<ShoeShift> shift;
    std::string out_dir;
    Ask ask;
    std::shared_ptr<const CleaningPlan> plan;
    std::unique_ptr<CoverageGrid> coverage;
  };
  std::unique_ptr<CleaningJob> cleaning_job_;
  // The thread making a plan (plan_cleaning_async): joined on the GUI thread when its plan is handed
  // over, or at shutdown.
  std::thread planner_;
  void begin_cleaning(std::unique_ptr<CleaningJob> job, std::optional<CleaningPlan> plan, const Phrase& why);
  void end_cleaning_unstarted(ActivityNote why);
  void reset_cleaning_progress();
  // Worker, while a cleaning runs: what publish_cleaning() reads.
  const CleaningJob* cleaning_running_ = nullptr;
  std::vector<unsigned char> coverage_published_;
  std::atomic<int> cleaning_stroke_{-1}, cleaning_touch_{-1}, cleaning_touches_{0};
  std::atomic<double> cleaning_stroke_fraction_{0}, cleaning_overall_{0};
  SpscRing<CleaningForcePoint> cleaning_force_{4096};
  SpscRing<int> cleaning_brushed_{1 << 16};  // the indexes of newly brushed cells
  std::atomic<bool> coverage_overflow_{false};

  // GUI thread.
  CleaningProgress cleaning_progress_;
  std::shared_ptr<const CleaningPlan> cleaning_plan_gui_;
  std::vector<CoverageGrid::Cell> coverage_cells_;
  std::vector<bool> coverage_brushed_;
  int coverage_brushed_count_ = 0;
  Pose coverage_shoe_pose_ = Pose::Identity();
  std::deque<std::pair<double, double>> normal_force_;
  CleaningResult cleaning_result_;
  CellSettings shown_cell_;
  std::shared_ptr<const TriangleMesh> shown_mesh_;
  QTimer poll_;
  CellStatus status_;
  SampleHistory history_;
  std::uint64_t statuses_seen_ = 0;
  std::deque<double> cost_us_, jitter_us_;
  bool collect_ = false;
  bool last_stop_state_ = false;
  double last_change_latency_ms_ = -1;
  std::vector<double> collected_jitter_us_;
};

}  // namespace capek::console
