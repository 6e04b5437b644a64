// Regularity index lambda(y) of a signal over many strokes (Filippeschi &
// Ruffaldi 2013, section V-A, eq. 31-32) and the average stroke profile with
// its one-STD band (their Fig. 13-16).
//
// Each stroke (catch to next catch) is mapped to normalised cycle time
// u in [0, 1) and cut into n bins; the values of bin i from every stroke form
// the cluster Y_i, and
//   (31) z_i = sigma(Y_i) / |mean(Y_i)|
//   (32) lambda(y) = mean over the included bins of z_i.
// Definitions the paper leaves open (see docs/model.md, section 8):
//  - sigma is the sample standard deviation (divisor N - 1, MATLAB's std);
//  - kResampled (default): each stroke contributes ONE value to each bin, y
//    interpolated (4-point Lagrange) at the bin centre u_i = (i + 1/2) / n.
//    An exactly periodic signal then gives lambda = 0 at any sample rate and
//    any non-integer number of samples per stroke. kRawSamples puts every raw
//    sample whose u falls in bin i into Y_i, as the paper's example does ("15
//    by 10 samples"); it adds the variation of y across the bin width, so a
//    periodic signal gives lambda > 0;
//  - a bin whose |mean| is below min_abs_mean_fraction x the largest |mean| of
//    the profile, or has fewer than 2 values, has an undefined CV: it is
//    excluded from (32) and counted in n_excluded (e.g. the recovery of a
//    handle force, which is zero there). The mean uses |mean| so z_i >= 0.
#pragma once

#include <cstddef>
#include <vector>

#include "crewsim/physics/stroke_segmentation.h"

namespace crewsim::physics {

/// How a stroke's samples fill the bins.
enum class BinningMethod { kResampled, kRawSamples };

/// Parameters of the regularity index.
struct RegularityParams {
  /// Bins per stroke, n in (31); 100 as in the paper's example.
  int n_bins = 100;
  /// Bins with |mean| < this fraction of max_i |mean_i| are excluded from (32).
  /// 0.05: a force at 5 % of its peak is near the sensor offset.
  double min_abs_mean_fraction = 0.05;
  /// How samples fill the bins (see the file comment).
  BinningMethod method = BinningMethod::kResampled;

  /// Throws crewsim::Error naming the field, bound and value.
  void validate() const;
};

/// The average stroke profile and the regularity index.
struct RegularityResult {
  std::vector<double> u;       ///< normalised cycle time of each bin centre, [0, 1).
  std::vector<double> mean;    ///< per-bin mean of Y_i (units of y).
  std::vector<double> std;     ///< per-bin sample standard deviation of Y_i (units of y).
  std::vector<std::size_t> count;  ///< values in Y_i.
  std::vector<double> z;       ///< (31) per-bin CV; NaN where excluded.
  std::vector<bool> included;  ///< bin used in (32).
  double lambda = 0.0;         ///< (32) mean of the included z_i; NaN if none.
  std::size_t n_included = 0;  ///< bins used in (32).
  std::size_t n_excluded = 0;  ///< bins with undefined CV (|mean| ~ 0 or < 2 values).
  std::size_t n_strokes = 0;   ///< strokes that contributed.
};

/// Computes (31)-(32) for signal y over `strokes` (time order not required).
/// Strokes not fully inside the recording are skipped. Throws crewsim::Error
/// on a bad signal, bad params or fewer than 2 usable strokes. O(samples + strokes x n).
RegularityResult ComputeRegularity(const SignalView& y, const std::vector<Stroke>& strokes,
                                   const RegularityParams& params = {});

/// y interpolated at time t (s) by the 4-point Lagrange cubic through the
/// neighbouring samples (2-point linear at the ends); t is clamped to the record.
double InterpolateCubic(const SignalView& y, double t);

}  // namespace crewsim::physics
