#include "app/study/study_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "app/run/runner.hpp"
#include "app/sim/standin_controller.hpp"
#include "app/study/operator_agent.hpp"

namespace cellguard::study {
namespace {

using perception::SafetyState;

// The mode's controller: what the robot is told and what the operator sees, frame by frame.
class Controller {
 public:
  Controller(const RunSpec& spec, const config::ScenarioConfig& scenario,
             const std::filesystem::path& out)
      : mode_(spec.mode), standin_(scenario.cell, sim::Restart::kManual, true) {
    if (mode_ != Mode::kShared) return;
    run::RunnerOptions o;
    o.out = out;
    o.name = scenario.name;
    o.source = "cellguard study";
    o.video = false;
    o.progress = false;
    o.key_frames = false;
    runner_ = std::make_unique<run::Runner>(scenario.cell, std::nullopt, o);
  }

  /// The decision on this frame: the robot may move in the next period.
  bool decide(const sim::SimFrame& frame, const OperatorAgent& agent) {
    switch (mode_) {
      case Mode::kFenced:
        display_ = Display{};
        return agent.switchHeld();
      case Mode::kSharedIdeal: {
        const bool may_move = standin_.decide(frame.truth).may_move;
        display_.run = !standin_.halted() && !standin_.stopped();
        return may_move;
      }
      case Mode::kShared:
        break;
    }
    for (const auto& reading : frame.joint_readings) runner_->addJoint(reading);
    if (frame.delivered) {
      perception::FrameSet more;
      if (!frame.more_cameras.empty()) {
        more.push_back(frame.depth);
        more.insert(more.end(), frame.more_cameras.begin(), frame.more_cameras.end());
      }
      const perception::FrameResult& r = more.empty()
                                             ? runner_->process(frame.depth, frame.robot_state)
                                             : runner_->process(more, frame.robot_state);
      // The projector outlines the regions offered for CONFIRM, in WAIT_CONFIRM and in HALT.
      if (r.evaluated) display_.confirm_pending = !r.confirm_requests.empty();
    } else {
      runner_->tick(frame.truth.timestamp);
    }
    const SafetyState s = runner_->monitor().state();
    display_.run = s == SafetyState::kRun;
    wait_confirm_ = s == SafetyState::kWaitConfirm;
    return display_.run;
  }
  const Display& display() const { return display_; }
  bool waitingForConfirm() const { return wait_confirm_; }
  run::Runner* runner() { return runner_.get(); }

 private:
  Mode mode_;
  sim::StandInController standin_;
  std::unique_ptr<run::Runner> runner_;
  Display display_;
  bool wait_confirm_ = false;
};

double mark(const OperatorAgent& agent, const std::string& name) {
  const auto it = agent.marks().find(name);
  return it == agent.marks().end() ? std::nan("") : it->second;
}

// Figures gathered frame by frame.
struct Tally {
  std::uint64_t moving = 0, idle = 0;  // frames, from the operator's start on
  int halts = 0, confirms = 0;
  std::vector<double> halted_at;  // [s] each RUN -> stopped transition
  bool was_run = false, was_confirm = false;
  double min_distance = std::numeric_limits<double>::infinity();

  void add(const sim::FrameTruth& t, const sim::Simulator& sim, const OperatorAgent& agent,
           const Controller& controller, Mode mode) {
    if (!std::isnan(mark(agent, "start"))) {
      // Holding the shaft for the operator (the paper's force mode) is work, not idling.
      const bool holding =
          sim.signals().raised(signal::kShaftHeld) && !sim.signals().raised(signal::kShaftReleased);
      if (t.robot_moving) {
        ++moving;
        min_distance = std::min(min_distance, t.min_distance_m);
      } else if (!holding) {
        ++idle;
      }
    }
    const bool run_now = controller.display().run;
    if (mode != Mode::kFenced && was_run && !run_now) {
      ++halts;
      halted_at.push_back(t.timestamp);
    }
    if (controller.waitingForConfirm() && !was_confirm) ++confirms;
    was_run = run_now;
    was_confirm = controller.waitingForConfirm();
  }
};

void fillTasks(const OperatorAgent& agent, double end, RunResult& r) {
  const char* ends[] = {"task1_end", "task2_end", "task3_end", "task4_end"};
  double prev = mark(agent, "start");
  for (int k = 0; k < kTaskCount; ++k) {
    const double e = k + 1 < kTaskCount ? mark(agent, ends[k]) : end;
    r.task_s[static_cast<size_t>(k)] = e - prev;
    prev = e;
  }
}

// Halts with nobody's body touching Z_d or Z_r in the truth within 1 s either side (the window
// of run::EvaluationConfig: a few frames early or late at hand speed).
int falseHalts(const std::vector<double>& halted_at, const std::vector<run::TruthSample>& truth) {
  constexpr double kWindow = 1.0;
  int n = 0;
  for (const double t : halted_at) {
    bool near = false;
    for (const run::TruthSample& s : truth)
      near |= s.touching && std::abs(s.timestamp - t) <= kWindow;
    n += near ? 0 : 1;
  }
  return n;
}

void fillTimes(const Tally& tally, const OperatorAgent& agent, double end, double period,
               RunResult& r) {
  r.total_time_s = end - mark(agent, "start");  // NaN unless finished
  r.idle_time_s = std::isnan(end) ? end : static_cast<double>(tally.idle) * period;
  r.robot_moving_s = static_cast<double>(tally.moving) * period;
  fillTasks(agent, end, r);
  r.halts = tally.halts;
  r.confirm_requests = tally.confirms;
  r.restarts = agent.restarts();
  r.min_distance_m = tally.min_distance;
}

// Intrusions, missed ones and contacts against the truth: the monitor's own evaluation (its
// run's summary.json) in the shared mode, the controller's decisions otherwise.
void fillSafety(Controller& controller, const std::vector<run::TruthSample>& truth,
                const std::vector<run::Decision>& decisions, double period, RunResult& r) {
  std::optional<run::TruthMetrics> m;
  if (run::Runner* runner = controller.runner())
    m = runner->finish(truth).truth;
  else
    m = run::evaluate(decisions, truth, period, static_cast<double>(r.frames) * period);
  if (!m) return;
  r.intrusions = m->intrusions;
  r.missed_intrusions = m->missed_intrusions;
  r.contacts = m->contacts.value_or(0);
}

RunResult startResult(const RunSpec& spec, const config::ScenarioConfig& scenario) {
  RunResult r;
  r.mode = spec.mode;
  r.seed = spec.seed;
  r.variant = spec.variant;
  r.robot_speed_scale = spec.speed_scale;
  r.danger_margin_m = scenario.cell.zones.danger_margin;
  return r;
}

}  // namespace

RunResult runAssembly(const RunSpec& spec, const OperatorModel& model,
                      const std::filesystem::path& out) {
  const auto wall0 = std::chrono::steady_clock::now();
  AssemblyLayout layout;
  const config::ScenarioConfig scenario = studyScenario(spec, layout);
  sim::SimOptions options;
  options.render = spec.mode == Mode::kShared;  // only the monitor needs the depth images
  sim::Simulator sim(scenario, options);
  OperatorAgent agent(spec.mode, layout,
                      drawOperator(model, static_cast<std::uint64_t>(spec.seed)));
  // The shared run's monitor writes its outputs somewhere: a scratch folder when `out` is empty.
  const std::filesystem::path dir =
      !out.empty() || spec.mode != Mode::kShared
          ? out
          : std::filesystem::temp_directory_path() /
                ("cellguard_study_" +
                 std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  Controller controller(spec, scenario, dir);
  RunResult r = startResult(spec, scenario);
  std::vector<run::TruthSample> truth;
  std::vector<run::Decision> decisions;
  sim::RobotCommand command;
  command.may_move = false;
  Tally tally;
  double end = std::nan("");
  while (!sim.done()) {
    const sim::SimFrame frame = sim.step(command);
    const sim::FrameTruth& t = frame.truth;
    ++r.frames;
    truth.push_back({t.frame, t.timestamp, t.person_in_danger, t.danger_overlap_cells > 0,
                     !t.fault.empty(), t.contact, t.min_distance_m});
    command.may_move = controller.decide(frame, agent);
    decisions.push_back({t.frame, t.timestamp, !command.may_move, !command.may_move,
                         command.may_move, !command.may_move});
    agent.update(sim, controller.display());
    tally.add(t, sim, agent, controller, spec.mode);
    if (agent.done() && sim.robot().finished()) {
      r.finished = true;
      end = t.timestamp;
      break;
    }
    if (agent.stalled()) {
      r.failure = "stalled: the robot stayed stopped through " +
                  std::to_string(OperatorAgent::kMaxFutileRestarts) + " restarts in a row";
      break;
    }
  }
  if (!r.finished && r.failure.empty())
    r.failure = "not finished within " + std::to_string(static_cast<int>(spec.max_duration)) + " s";
  const double period = sim.framePeriod();
  fillTimes(tally, agent, r.finished ? end : std::nan(""), period, r);
  r.false_halts = falseHalts(tally.halted_at, truth);
  fillSafety(controller, truth, decisions, period, r);
  if (out.empty() && !dir.empty()) std::filesystem::remove_all(dir);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace cellguard::study
