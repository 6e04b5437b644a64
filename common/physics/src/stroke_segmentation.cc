#include "crewsim/physics/stroke_segmentation.h"

#include <algorithm>
#include <cmath>

#include "crewsim/util/check.h"

namespace crewsim::physics {

void SignalView::validate(const char* object) const {
  util::RequirePositive(object, "sample_rate", sample_rate, "Hz");
  util::RequireFinite(object, "t0", t0);
  CREWSIM_THROW_UNLESS(size == 0 || data != nullptr, object, ": null data with size ", size);
  for (std::size_t k = 0; k < size; ++k) {
    CREWSIM_THROW_UNLESS(std::isfinite(data[k]), object, "[", k, "] = ", data[k],
                         ": every sample must be finite");
  }
}

void StrokeDetectorParams::validate() const {
  constexpr const char* kObj = "StrokeDetectorParams";
  util::RequireInRange(kObj, "hysteresis", hysteresis, 1e-4, 0.5, "rad");
  util::RequireInRange(kObj, "min_arc", min_arc, hysteresis, 2.0, "rad");
  util::RequireInRange(kObj, "min_drive_duration", min_drive_duration, 0.05, 2.0, "s");
  util::RequireInRange(kObj, "min_recovery_duration", min_recovery_duration, 0.05, 3.0, "s");
  util::RequireInRange(kObj, "max_stroke_period", max_stroke_period,
                       min_drive_duration + min_recovery_duration, 60.0, "s");
  util::RequireInRange(kObj, "fit_depth", fit_depth, 0.0, hysteresis, "rad");
  util::RequireInRange(kObj, "max_fit_half_span", max_fit_half_span, 0.01, 1.0, "s");
}

StreamingStrokeDetector::StreamingStrokeDetector(const StrokeDetectorParams& params,
                                                 double sample_rate)
    : params_(params) {
  params_.validate();
  util::RequireInRange("StreamingStrokeDetector", "sample_rate", sample_rate, 1.0, 1e5, "Hz");
  // The fit may reach max_side_ either side of an extremum, at least 2.5
  // sample periods (two samples each side at 25 Hz).
  max_side_ = std::max(params_.max_fit_half_span, 2.5 / sample_rate);
  const double span = params_.max_stroke_period + 2.0 * max_side_;
  ring_.resize(static_cast<std::size_t>(std::ceil(span * sample_rate)) + 16);
}

void StreamingStrokeDetector::Reset() {
  n_seen_ = 0;
  n_wobbles_ = 0;
  n_long_ = 0;
  t_last_ = 0.0;
  phase_ = Phase::kStart;
  run_min_ = Extremum{};
  run_max_ = Extremum{};
  n_hist_ = 0;
}

bool StreamingStrokeDetector::InBuffer(std::size_t index) const {
  return index < n_seen_ && n_seen_ - index <= ring_.size();
}

namespace {

// Two-sided parabola with a common vertex (t_v, a):
//   phi = a + k_L (t - t_v)^2 for t < t_v,  a + k_R (t - t_v)^2 for t >= t_v,
// which fits an asymmetric turn (a slow end of the recovery, a quick start of
// the drive) without biasing t_v, unlike one parabola. For a fixed t_v the
// fit is linear in (a, k_L, k_R); Fit() returns its sum of squared residuals.
struct TwoSidedFit {
  double a = 0.0, k_l = 0.0, k_r = 0.0, sse = 0.0;
  bool ok = false;
};

template <typename At>
TwoSidedFit FitTwoSided(const At& at, std::size_t lo, std::size_t hi, double t_v, double w,
                        bool is_min) {
  TwoSidedFit fit;
  double n = 0, sl = 0, sr = 0, sll = 0, srr = 0, y0 = 0, yl = 0, yr = 0, yy = 0;
  const double y_ref = at(lo).phi;  // offset for conditioning
  for (std::size_t k = lo; k <= hi; ++k) {
    const double x = (at(k).t - t_v) / w, y = at(k).phi - y_ref;
    const double ql = x < 0 ? x * x : 0.0, qr = x < 0 ? 0.0 : x * x;
    n += 1;
    sl += ql;
    sr += qr;
    sll += ql * ql;
    srr += qr * qr;
    y0 += y;
    yl += y * ql;
    yr += y * qr;
    yy += y * y;
  }
  if (!(sll > 0 && srr > 0)) return fit;
  // Normal equations [n sl sr; sl sll 0; sr 0 srr] [a kl kr]' = [y0 yl yr]':
  // eliminate kl = (yl - sl a) / sll, kr = (yr - sr a) / srr.
  const double den = n - sl * sl / sll - sr * sr / srr;
  if (!(den > 1e-12 * n)) return fit;
  fit.a = (y0 - sl * yl / sll - sr * yr / srr) / den;
  fit.k_l = (yl - sl * fit.a) / sll;
  fit.k_r = (yr - sr * fit.a) / srr;
  if (is_min ? !(fit.k_l > 0 && fit.k_r > 0) : !(fit.k_l < 0 && fit.k_r < 0)) return fit;
  // At the least-squares solution the residual sum of squares is
  // y'y - b'x (normal equations), so no second pass over the samples.
  fit.sse = std::max(0.0, yy - (fit.a * y0 + fit.k_l * yl + fit.k_r * yr));
  fit.a += y_ref;
  fit.ok = true;
  return fit;
}

}  // namespace

void StreamingStrokeDetector::Refine(Extremum& e, bool is_min) const {
  e.refined = true;
  if (params_.fit_depth <= 0.0 || !InBuffer(e.index)) return;
  const auto at = [this](std::size_t k) -> const Sample& { return At(k); };
  const double sign = is_min ? 1.0 : -1.0;  // depth = sign (phi - phi_extremum) >= 0
  const double w = max_side_;               // s, scale of the fit abscissa
  const auto sse = [&](std::size_t lo, std::size_t hi, double t_v) {
    const TwoSidedFit f = FitTwoSided(at, lo, hi, t_v, w, is_min);
    return f.ok ? f.sse : HUGE_VAL;
  };
  // Two passes: the window grown from the discrete extremum, then from the
  // sample nearest the first vertex. The window extends each way until phi
  // is fit_depth away from the extremum (at least 2 and at most max_side_ s
  // of samples each side), so it adapts to the curvature of each turn.
  std::size_t centre = e.index;
  double phi_c = e.phi;
  bool fitted = false;
  double t_best = e.t, phi_best = e.phi;
  for (int pass = 0; pass < 2; ++pass) {
    const double t_c = At(centre).t;
    std::size_t lo = centre, hi = centre;
    while (lo > 0 && InBuffer(lo - 1) && t_c - At(lo - 1).t <= max_side_ &&
           (sign * (At(lo - 1).phi - phi_c) <= params_.fit_depth || centre - lo < 2)) {
      --lo;
    }
    while (hi + 1 < n_seen_ && At(hi + 1).t - t_c <= max_side_ &&
           (sign * (At(hi + 1).phi - phi_c) <= params_.fit_depth || hi - centre < 2)) {
      ++hi;
    }
    if (centre - lo < 2 || hi - centre < 2) break;
    // Coarse grid over the window, then golden-section search around the best.
    constexpr int kGrid = 10;
    const double t_lo = At(lo).t, t_hi = At(hi).t;
    const double step = (t_hi - t_lo) / kGrid;
    double g_best = t_c, s_best = HUGE_VAL;
    for (int g = 1; g < kGrid; ++g) {
      const double t_v = t_lo + step * g;
      const double s = sse(lo, hi, t_v);
      if (s < s_best) {
        s_best = s;
        g_best = t_v;
      }
    }
    if (!(s_best < HUGE_VAL)) break;
    constexpr double kInvPhi = 0.6180339887498949;
    double x0 = g_best - step, x3 = g_best + step;
    double x1 = x3 - kInvPhi * (x3 - x0), x2 = x0 + kInvPhi * (x3 - x0);
    double f1 = sse(lo, hi, x1), f2 = sse(lo, hi, x2);
    for (int it = 0; it < 22; ++it) {  // 0.618^22 = 2.5e-5 of the grid step
      if (f1 < f2) {
        x3 = x2;
        x2 = x1;
        f2 = f1;
        x1 = x3 - kInvPhi * (x3 - x0);
        f1 = sse(lo, hi, x1);
      } else {
        x0 = x1;
        x1 = x2;
        f1 = f2;
        x2 = x0 + kInvPhi * (x3 - x0);
        f2 = sse(lo, hi, x2);
      }
    }
    const double t_v = f1 < f2 ? x1 : x2;
    const TwoSidedFit fit = FitTwoSided(at, lo, hi, t_v, w, is_min);
    if (!fit.ok) break;
    t_best = t_v;
    phi_best = fit.a;
    phi_c = fit.a;
    fitted = true;
    // Recentre on the sample nearest the vertex.
    while (centre > lo && std::abs(At(centre - 1).t - t_v) < std::abs(At(centre).t - t_v)) --centre;
    while (centre < hi && std::abs(At(centre + 1).t - t_v) < std::abs(At(centre).t - t_v)) ++centre;
  }
  if (fitted) {
    e.t = t_best;
    e.phi = phi_best;
    e.index = centre;
  }
}

void StreamingStrokeDetector::ConfirmExtremum(const Extremum& e_in, bool is_min,
                                              const Sample& now) {
  Extremum e = e_in;
  e.valid = true;
  e.boundary = (e.index == 0);
  const Extremum now_ext{now.t, now.phi, n_seen_ - 1, false, false, true};
  if (n_hist_ > 0) {
    const Extremum& p = hist_[n_hist_ - 1];
    const double min_duration =
        is_min ? params_.min_recovery_duration : params_.min_drive_duration;
    const bool too_close =
        std::abs(e.phi - p.phi) < params_.min_arc || (e.t - p.t) < min_duration;
    if (too_close) {
      // A wobble: discard p and e, resume tracking p's kind from p.
      --n_hist_;
      n_wobbles_ += 2;
      if (is_min) {
        phase_ = Phase::kSeekFinish;
        run_max_ = (now.phi > p.phi) ? now_ext : p;
      } else {
        phase_ = Phase::kSeekCatch;
        run_min_ = (now.phi < p.phi) ? now_ext : p;
      }
      return;
    }
  }
  if (n_hist_ == hist_.size()) {
    for (std::size_t k = 1; k < n_hist_; ++k) {
      hist_[k - 1] = hist_[k];
      hist_is_min_[k - 1] = hist_is_min_[k];
    }
    --n_hist_;
  }
  Refine(e, is_min);  // phi is now past fit_depth, so the window is complete
  hist_[n_hist_] = e;
  hist_is_min_[n_hist_] = is_min;
  ++n_hist_;
  // Every sample since e lies within the hysteresis of e, so `now` is the
  // extremum of the other kind so far.
  if (is_min) {
    phase_ = Phase::kSeekFinish;
    run_max_ = now_ext;
  } else {
    phase_ = Phase::kSeekCatch;
    run_min_ = now_ext;
  }
}

std::optional<Stroke> StreamingStrokeDetector::TryEmit(bool at_end) {
  const auto pop_front = [this]() {
    for (std::size_t k = 1; k < n_hist_; ++k) {
      hist_[k - 1] = hist_[k];
      hist_is_min_[k - 1] = hist_is_min_[k];
    }
    --n_hist_;
  };
  while (n_hist_ > 0 && !hist_is_min_[0]) pop_front();  // a stroke starts at a catch
  if (n_hist_ < (at_end ? 3u : 4u)) return std::nullopt;
  const Extremum c = hist_[0], f = hist_[1], c2 = hist_[2];
  pop_front();
  pop_front();
  if (c.boundary) return std::nullopt;  // recording started inside this stroke
  if (c2.t - c.t > params_.max_stroke_period) {
    ++n_long_;
    return std::nullopt;
  }
  Stroke s;
  s.t_catch = c.t;
  s.t_finish = f.t;
  s.t_next_catch = c2.t;
  s.phi_catch = c.phi;
  s.phi_finish = f.phi;
  s.phi_next_catch = c2.phi;
  s.i_catch = c.index;
  s.i_finish = f.index;
  s.i_next_catch = c2.index;
  return s;
}

std::optional<Stroke> StreamingStrokeDetector::Push(double t, double phi) {
  CREWSIM_THROW_UNLESS(std::isfinite(t) && std::isfinite(phi),
                       "StreamingStrokeDetector::Push: non-finite sample t = ", t, ", phi = ", phi);
  CREWSIM_THROW_UNLESS(n_seen_ == 0 || t > t_last_,
                       "StreamingStrokeDetector::Push: time must increase, got t = ", t,
                       " after ", t_last_);
  t_last_ = t;
  const std::size_t index = n_seen_++;
  ring_[index % ring_.size()] = Sample{t, phi};
  const Sample now{t, phi};
  const Extremum here{t, phi, index, false, false, true};
  const double h = params_.hysteresis;

  // Track the running extremum of the kind sought; confirm it once phi has
  // come back by the hysteresis.
  switch (phase_) {
    case Phase::kStart:
      if (index == 0 || phi < run_min_.phi) run_min_ = here;
      if (index == 0 || phi > run_max_.phi) run_max_ = here;
      if (phi > run_min_.phi + h) {
        ConfirmExtremum(run_min_, true, now);
      } else if (phi < run_max_.phi - h) {
        ConfirmExtremum(run_max_, false, now);
      }
      break;
    case Phase::kSeekCatch:
      if (phi < run_min_.phi) run_min_ = here;
      if (phi > run_min_.phi + h) ConfirmExtremum(run_min_, true, now);
      break;
    case Phase::kSeekFinish:
      if (phi > run_max_.phi) run_max_ = here;
      if (phi < run_max_.phi - h) ConfirmExtremum(run_max_, false, now);
      break;
  }
  return TryEmit(false);
}

std::optional<Stroke> StreamingStrokeDetector::Flush() { return TryEmit(true); }

std::vector<Stroke> SegmentStrokes(const SignalView& phi, const StrokeDetectorParams& params) {
  phi.validate("SegmentStrokes.phi");
  StreamingStrokeDetector detector(params, phi.sample_rate);
  std::vector<Stroke> strokes;
  for (std::size_t k = 0; k < phi.size; ++k) {
    if (auto s = detector.Push(phi.time(k), phi[k])) strokes.push_back(*s);
  }
  if (auto s = detector.Flush()) strokes.push_back(*s);
  return strokes;
}

}  // namespace crewsim::physics
