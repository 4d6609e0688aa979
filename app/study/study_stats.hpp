#pragma once

// Descriptive statistics of the study's runs: mean, sample standard deviation and the 95 %
// confidence interval of the mean (Student's t), and the ratios the paper reports.

#include <vector>

namespace cellguard::study {

/// The summary of one sample. Every field is NaN where it is undefined (see summarise()).
struct Summary {
  int n = 0;          ///< finite values summarised (NaN and ±inf are skipped)
  double mean = 0.0;  ///< NaN when n = 0
  double sd = 0.0;  ///< sample standard deviation (divides by n − 1); 0 for n = 1, NaN for n = 0
  double ci_low = 0.0;  ///< 95 % CI of the mean: mean − t(0.975, n − 1)·sd/√n; NaN for n < 2
  double ci_high = 0.0;  ///< mean + t(0.975, n − 1)·sd/√n; NaN for n < 2
};

/// Summarises `values`, skipping the non-finite ones (a run that did not reach a sub-task has
/// NaN there). The interval is undefined for fewer than two values and is then NaN.
Summary summarise(const std::vector<double>& values);

/// The 0.975 quantile of Student's t with `dof` degrees of freedom: the tabulated value for
/// 1..30, 1.96 (the normal's) above; NaN for dof < 1.
double tQuantile975(int dof);

/// numerator / denominator; NaN when either is not finite or the denominator is 0.
double ratio(double numerator, double denominator);

/// One value of one seed (e.g. a run's total time).
struct SeedValue {
  int seed = 0;
  double value = 0.0;
};

/// The per-seed ratios numerator/denominator over the seeds both lists hold with finite values
/// and a non-zero denominator, in the order of `numerator`. A seed listed twice in `denominator`
/// pairs with its first entry.
std::vector<double> pairedRatios(const std::vector<SeedValue>& numerator,
                                 const std::vector<SeedValue>& denominator);

}  // namespace cellguard::study
