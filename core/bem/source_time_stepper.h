#pragma once
// The time step of the body-linear time-domain solver (docs/formulation.md section 4; the
// "direct route"): for one symmetry class and any number of right-hand sides (e.g. the modes of
// the class and the incident wave), given the normal velocity v^n on the hull at t_n = n dt,
//   K sigma^n = v^n + (dt / 4 pi) sum_{m=1}^{min(n,K)} w_nm N^m sigma^(n-m)
//   phi^n     = P sigma^n - (dt / 4 pi) sum_{m=1}^{min(n,K)} w_nm Pm^m sigma^(n-m)
//   b^n       = -U V sigma^n - (dt / 4 pi) [ (1/2) Pt^0 sigma^n + sum_{m=1}^{min(n,K)} w_nm Pt^m sigma^(n-m) ]
// with the trapezoid weights w_nm = 1, except 1/2 for the start of the record (m = n); N^0 = 0
// and Pm^0 = 0 (G^F vanishes at zero lag), Pt^0 = InfluenceTables::memory_dt_lag_zero. The
// blocks are the class's (direct + s image) memory tables with the waterline term folded in.
// b is the direct-form pressure rate: (d/dt - U d/dx) phi = d(P sigma)/dt + b on every panel
// (radiation_impulse.h), p = -rho of that.
//
// A unit impulse of the body condition, v = n_j delta(t), is sigma^0 = 2 sigma_inf / dt with
// K sigma_inf = n_j (the start weight 1/2 then gives N^n sigma_inf exactly) and v^n = 0 after.
//
// Cost per step: one pass over the N, Pm (and Pt) blocks of all K lags (memory_convolution.h),
// one LU solve of order N per right-hand side, and the Rankine products. History: K + 1 steps.
// Not thread-safe; the memory sums are parallel inside.

#include <vector>

#include <Eigen/Core>

#include "core/bem/influence_tables.h"
#include "core/bem/memory_convolution.h"

namespace seaway::bem {

class SourceTimeStepper {
 public:
  // columns in [1, kMaxConvolutionColumns]; with_pressure_rate: also b (reads the Pt blocks).
  // `tables` must outlive the stepper.
  SourceTimeStepper(const InfluenceTables& tables, SymmetryClass c, int columns,
                    bool with_pressure_rate);

  // sigma^0 (N x columns, m/s); zero by default. Only before the first Step. Also sets phi^0
  // (= P sigma^0) and b^0 for it. A caller that stands for an impulse with sigma^0 = 2
  // sigma_inf / dt gets phi^0, P sigma^0 and b^0 of that discrete delta (b^0 holds -(2 U / dt)
  // V sigma_inf): they are not the regular parts at t = 0+ (radiation_impulse.cc takes those).
  void SetInitialSources(const Eigen::MatrixXd& sigma0);
  // An established record instead of a start at rest: past[m] = sigma^(-m), m = 0..K (N x
  // columns each, m/s), e.g. the periodic steady state of a sea that has been running forever
  // (harmonic_response.h). Only before the first Step. From then on every lag has weight 1 (the
  // record has no start inside the memory window), also for columns whose past is zero: a
  // column that starts at rest in an established stepper gets the start weight 1/2 only if the
  // caller halves its sigma^0 (AddToSources). Sets phi^0 and b^0.
  void SetEstablishedHistory(const std::vector<Eigen::MatrixXd>& past);
  // Adds the response of K sigma = dv to the current step's sources (dv: N x columns, m/s,
  // a normal velocity the last Step did not include), with phi and b updated to match: the
  // instantaneous part of an input that is only known after the memory part has been used
  // (the direct route of a run, motion/direct_disturbance.h).
  void AddToSources(const Eigen::MatrixXd& dv);
  // Advances n -> n + 1 with v^(n+1) (N x columns, m/s).
  void Step(const Eigen::MatrixXd& normal_velocity);

  int step() const { return step_; }
  const Eigen::MatrixXd& sources() const { return sigma_; }             // sigma^n, m/s
  const Eigen::MatrixXd& rankine_potential() const { return p_sigma_; }  // P sigma^n, m^2/s
  const Eigen::MatrixXd& potential() const { return phi_; }             // phi^n, m^2/s
  const Eigen::MatrixXd& pressure_rate() const { return b_; }           // b^n, m^2/s^2

 private:
  const float* Image(int lag, MemoryKernel kind) const;
  // Lags 1..LastLag() enter the sums at the current step; weight 1/2 on the record's start.
  int LastLag() const;
  double LagWeight(int m) const;
  Eigen::MatrixXd& History(int step);
  void Observe();  // phi and b at the current step from the history

  const InfluenceTables& tables_;
  SymmetryClass class_;
  int n_ = 0;
  int cols_ = 0;
  int lags_ = 0;
  double dt_ = 0.0;
  double sign_ = 1.0;
  bool pressure_ = false;
  int step_ = 0;
  bool established_ = false;
  std::vector<Eigen::MatrixXd> history_;  // ring: sigma^k at history_[k % (K + 1)]
  Eigen::MatrixXd sigma_, p_sigma_, phi_, b_, work_;
  std::vector<ConvolutionTerm> terms_;
};

}  // namespace seaway::bem
