#include "crewsim/physics/regularity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crewsim/util/check.h"

namespace crewsim::physics {

void RegularityParams::validate() const {
  constexpr const char* kObj = "RegularityParams";
  util::RequireInRange(kObj, "n_bins", n_bins, 1, 100000);
  util::RequireInRange(kObj, "min_abs_mean_fraction", min_abs_mean_fraction, 0.0, 1.0);
}

double InterpolateCubic(const SignalView& y, double t) {
  CREWSIM_THROW_UNLESS(y.size >= 1, "InterpolateCubic: empty signal");
  if (y.size == 1) return y[0];
  const double last = static_cast<double>(y.size - 1);
  const double s = std::clamp((t - y.t0) * y.sample_rate, 0.0, last);
  const std::size_t j = std::min(static_cast<std::size_t>(s), y.size - 2);
  const double x = s - static_cast<double>(j);  // in [0, 1] between samples j and j + 1
  if (y.size < 4) return y[j] + x * (y[j + 1] - y[j]);
  // Stencil j-1 .. j+2, shifted inward at the ends.
  const std::size_t k0 = j == 0 ? 0 : std::min(j - 1, y.size - 4);
  const double p = s - static_cast<double>(k0);  // abscissa relative to k0 (nodes 0,1,2,3)
  const double y0 = y[k0], y1 = y[k0 + 1], y2 = y[k0 + 2], y3 = y[k0 + 3];
  return -y0 * (p - 1) * (p - 2) * (p - 3) / 6 + y1 * p * (p - 2) * (p - 3) / 2 -
         y2 * p * (p - 1) * (p - 3) / 2 + y3 * p * (p - 1) * (p - 2) / 6;
}

RegularityResult ComputeRegularity(const SignalView& y, const std::vector<Stroke>& strokes,
                                   const RegularityParams& params) {
  params.validate();
  y.validate("ComputeRegularity.y");
  CREWSIM_THROW_UNLESS(y.size >= 2, "ComputeRegularity: need at least 2 samples, got ", y.size);
  const std::size_t n = static_cast<std::size_t>(params.n_bins);
  const double t_end = y.time(y.size - 1);

  // Welford accumulators per bin.
  std::vector<double> mean(n, 0.0), m2(n, 0.0);
  std::vector<std::size_t> count(n, 0);
  const auto add = [&](std::size_t i, double v) {
    ++count[i];
    const double d = v - mean[i];
    mean[i] += d / static_cast<double>(count[i]);
    m2[i] += d * (v - mean[i]);
  };

  RegularityResult r;
  for (const Stroke& s : strokes) {
    const double T = s.period();
    if (!(T > 0) || s.t_catch < y.t0 || s.t_next_catch > t_end) continue;
    ++r.n_strokes;
    if (params.method == BinningMethod::kResampled) {
      for (std::size_t i = 0; i < n; ++i) {
        const double u = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
        add(i, InterpolateCubic(y, s.t_catch + u * T));
      }
    } else {
      // Samples with t in [t_catch, t_next_catch): u = (t - t_catch) / T.
      const double k_first = std::ceil((s.t_catch - y.t0) * y.sample_rate);
      for (auto k = static_cast<std::size_t>(std::max(0.0, k_first)); k < y.size; ++k) {
        const double t = y.time(k);
        if (t >= s.t_next_catch) break;
        const double u = (t - s.t_catch) / T;
        const auto i = std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
        add(i, y[k]);
      }
    }
  }
  CREWSIM_THROW_UNLESS(r.n_strokes >= 2, "ComputeRegularity: need at least 2 strokes inside the ",
                       "recording, got ", r.n_strokes, " of ", strokes.size());

  double max_abs_mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (count[i] > 0) max_abs_mean = std::max(max_abs_mean, std::abs(mean[i]));
  }
  const double threshold = params.min_abs_mean_fraction * max_abs_mean;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.u.resize(n);
  r.mean = mean;
  r.std.assign(n, nan);
  r.count = count;
  r.z.assign(n, nan);
  r.included.assign(n, false);
  double z_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    r.u[i] = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    if (count[i] == 0) r.mean[i] = nan;
    if (count[i] >= 2) r.std[i] = std::sqrt(m2[i] / static_cast<double>(count[i] - 1));
    const bool ok = count[i] >= 2 && std::abs(mean[i]) > threshold && std::abs(mean[i]) > 0.0;
    if (!ok) {
      ++r.n_excluded;
      continue;
    }
    r.z[i] = r.std[i] / std::abs(mean[i]);  // (31)
    r.included[i] = true;
    z_sum += r.z[i];
    ++r.n_included;
  }
  r.lambda = r.n_included > 0 ? z_sum / static_cast<double>(r.n_included) : nan;  // (32)
  return r;
}

}  // namespace crewsim::physics
