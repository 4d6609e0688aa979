// cellguard study: the paper's user study in closed-loop simulation (docs/study.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/study/study_report.hpp"
#include "app/study/study_run.hpp"

namespace cellguard::app {
namespace {

void printRun(int done, int total, const study::RunResult& r) {
  std::fprintf(stderr, "[%d/%d] %-12s seed %-2d %-12s ", done, total, study::modeName(r.mode),
               r.seed, r.variant.c_str());
  if (r.finished) {
    std::fprintf(stderr, "total %6.1f s  idle %6.1f s  halts %d  contacts %d  missed %d",
                 r.total_time_s, r.idle_time_s, r.halts, r.contacts, r.missed_intrusions);
  } else {
    std::fprintf(stderr, "NOT FINISHED: %s", r.failure.c_str());
  }
  std::fprintf(stderr, "  (%.0f s)\n", r.wall_s);
}

}  // namespace

void addStudyCommand(CLI::App& app) {
  auto o = std::make_shared<study::StudyOptions>();
  o->out = "study_out";
  CLI::App* cmd = app.add_subcommand(
      "study",
      "Reproduce the paper's user study in closed-loop simulation: the engine assembly (8 rocker "
      "arms, the motor frame, 4 frame screws, the rocker shaft, the nuts) by a modelled operator "
      "and the simulated UR5, in three modes with the same seeds: 'fenced' (the paper's baseline: "
      "the operator 4 m away while the robot moves, a dead man's switch, Task 4 by hand), "
      "'shared' (cellguard's monitor in the loop, the projected buttons) and 'shared_ideal' (a "
      "perfect monitor: the simulator's truth). Then a sensitivity sweep over the robot's speed "
      "and the danger zone's width. Writes study.json, study.md, study.html and PNG plots to "
      "--out, and the monitor's outputs of every shared run to --out/runs/. docs/study.md "
      "states every assumption of the operator model.");
  cmd->add_option("--seeds", o->seeds, "operators (seeds 1..N), each in every mode")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output folder (created; its study files are replaced)")
      ->capture_default_str();
  cmd->add_option("--sensitivity-seeds", o->sensitivity_seeds,
                  "seeds per sensitivity point (robot speed 0.5 and 0.75 of the cell's limit, "
                  "danger margin +0.1 and +0.2 m); 0 skips the sweep")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "runs at once (default: one per core)")
      ->check(CLI::Range(1, 64));
  cmd->callback([o]() {
    try {
      // Before minutes of runs, not after: the folder must be there and writable.
      std::error_code ec;
      std::filesystem::create_directories(o->out, ec);
      const std::filesystem::path probe = o->out / ".cellguard_write_test";
      if (ec || !std::ofstream(probe)) {
        throw std::runtime_error(o->out.string() + ": cannot write the study there" +
                                 (ec ? " (" + ec.message() + ")" : ""));
      }
      std::filesystem::remove(probe, ec);
      std::fprintf(stderr, "cellguard study: %d seeds x 3 modes%s, on %s thread(s)\n", o->seeds,
                   o->sensitivity_seeds > 0 ? " + the sensitivity sweep" : "",
                   o->jobs > 0 ? std::to_string(o->jobs).c_str() : "all");
      const study::StudyResult result = study::runStudy(*o, printRun);
      study::writeStudy(result, o->out);
      std::cout << study::studyTable(result) << "\n";
      std::cout << "Study written to " << o->out.string() << "/ (study.html, study.json, study.md, "
                << "PNG plots; the monitor's outputs of the shared runs in runs/) in "
                << static_cast<int>(result.info.wall_s) << " s.\n";
      for (const auto& r : result.runs) {
        if (!r.finished) {
          std::cerr << "warning: " << study::modeName(r.mode) << " seed " << r.seed << " ("
                    << r.variant << ") did not finish: " << r.failure << "\n";
        }
      }
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace cellguard::app
