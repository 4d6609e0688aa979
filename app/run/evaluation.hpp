#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace cellguard::run {

/// What the monitor decided for one frame, as the evaluation needs it.
struct Decision {
  std::uint64_t frame = 0;
  double timestamp = 0.0;  ///< [s]
  bool halt = false;       ///< the frame stopped the robot: a HALT condition found in it, or
                           ///< (frame not evaluated: learning, bad) the robot was held anyway
  bool intrusion = false;  ///< a change cluster met Z_d (seen or running into unseen cells)
  bool may_move = false;   ///< state after the frame is RUN
  bool halted = false;     ///< state after the frame is HALT
};

/// Ground truth of one frame (truth.csv, or the simulator's FrameTruth).
struct TruthSample {
  std::uint64_t frame = 0;
  double timestamp = 0.0;
  bool in_danger = false;  ///< person_in_danger
  bool touching = false;   ///< any of the person's cells in Z_d ∪ Z_r (danger_overlap_cells > 0)
  bool fault = false;      ///< a scripted sensor fault is active (truth.csv `fault`)
  bool contact = false;    ///< the person touches the moving robot in 3-D (FrameTruth::contact)
  /// 3-D distance between the person and the robot [m] (FrameTruth::min_distance_m; +infinity
  /// without a person); empty when the truth has no 3-D geometry (a dataset's truth.csv).
  std::optional<double> distance_m{};
};

/// A run of consecutive truth frames with person_in_danger, [first, last].
struct Interval {
  std::uint64_t first = 0;
  std::uint64_t last = 0;
};

/// Median, 99th percentile and maximum (nearest-rank); all 0 for no values.
struct Stats {
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};
Stats stats(std::vector<double> values);

/// The safety figures of one run against its truth (docs/processing.md, "Evaluation").
struct TruthMetrics {
  int intrusions = 0;                  ///< intervals of person_in_danger
  int missed_intrusions = 0;           ///< intervals in which no frame halted
  std::optional<double> delay_median;  ///< [frames] first halting frame − interval start
  std::optional<double> delay_max;
  int false_halts = 0;  ///< intrusion HALT onsets with no truth intrusion within the window
  double false_halts_per_min = 0.0;
  double idle_fraction = 0.0;            ///< share of time the robot was not allowed to move
  std::vector<std::uint64_t> missed_at;  ///< first frame of each missed interval
  std::vector<std::uint64_t> false_halt_frames;
  /// Onsets of contact (a contact frame after one without); empty when the truth has no 3-D
  /// geometry. Zone sizing must bring this to 0.
  std::optional<int> contacts;
  std::vector<std::uint64_t> contact_at;  ///< frame of each contact onset
  /// Per HALT (a decision into HALT after one that let the robot move), the smallest 3-D
  /// person–robot distance in truth frames from the HALT up to the next decision that lets the
  /// robot move again (or the run's end) [m]; +infinity when nobody was there.
  std::vector<double> distance_after_halt;
  /// The smallest of distance_after_halt [m]; empty when there was no such HALT or the truth has
  /// no 3-D geometry.
  std::optional<double> min_distance_after_halt;
};

/// How the evaluation counts.
struct EvaluationConfig {
  /// An intrusion HALT onset is false when no truth frame within this many seconds before or
  /// after it has the person's exact body touching Z_d ∪ Z_r (any overlap; person_in_danger
  /// needs the detection capability, 25 cells by default, while the monitor halts on a cluster
  /// of min_cluster_size cells with one cell in Z_d, so halting on a smaller overlap is the
  /// conservative side, not a false halt), or a sensor fault is active (a bumped camera moves
  /// every edge: halting then is the fail-safe at work). 1 s covers a few frames early or late
  /// at hand speed.
  double false_halt_window_s = 1.0;
};

/// Intervals of person_in_danger, by truth frame number (a gap in frame numbers ends one).
std::vector<Interval> intrusionIntervals(const std::vector<TruthSample>& truth);

/// Share of [first timestamp, last timestamp + period) in which the robot was not allowed to
/// move; each decision holds until the next one.
double idleFraction(const std::vector<Decision>& decisions, double period);

/// HALT onsets: frames whose decision has `intrusion` while the previous decision did not.
std::vector<std::size_t> intrusionOnsets(const std::vector<Decision>& decisions);

/// Contact onsets: frames of truth samples with `contact` whose predecessor (by frame number) had
/// none or is missing.
std::vector<std::uint64_t> contactOnsets(const std::vector<TruthSample>& truth);

/// For each HALT (a decision with `halted` after one with `may_move`), the smallest
/// TruthSample::distance_m over truth frames with timestamps in [the HALT's, the next
/// `may_move` decision's), or to the end of the truth; +infinity when no such frame has a finite
/// distance. Truth samples without distance_m are ignored.
std::vector<double> distancesAfterHalts(const std::vector<Decision>& decisions,
                                        const std::vector<TruthSample>& truth);

/// Compares decisions (frames processed, in order) with truth (every frame, also those the
/// camera dropped), with contacts and distances after HALTs when the truth has 3-D distances.
/// Detection delay counts truth frames from an interval's start to its first
/// frame with a halting decision; an interval without one is missed. `duration_s` scales
/// false_halts_per_min.
TruthMetrics evaluate(const std::vector<Decision>& decisions, const std::vector<TruthSample>& truth,
                      double period, double duration_s, const EvaluationConfig& config = {});

}  // namespace cellguard::run
