#pragma once
// The memory of the radiation force in a run (bem/radiation_impulse.h, time-domain form): with
// the effective velocities v = x' + U (0, -x_6, x_5, 0, 0, 0) of the velocity problems and the
// tapered record f_kj(t_m), m = 0..L (f(0) = 0, f(t_L) = 0 after the taper), at t_n
//   with the rate:      C_a,k(t_n) = dt sum_{m=1}^{L} w_m sum_j f_kj(t_m) v_j'(t_{n-m})
//   with the velocity:  C_v,k(t_n) = dt sum_{m=1}^{L} w_m sum_j f_kj(t_m) v_j(t_{n-m})
// (trapezoid over [0, min(t_n, t_L)]: w_L = 1/2 and, while n <= L, w_n = 1/2 for the first
// sample t_0, w_m = 1 otherwise; the m = 0 term vanishes because f(0) = 0, so the sums at t_n
// need only samples before t_n; nothing moves before t = 0, so a start with v(0) or v'(0) not
// zero, e.g. a free decay, is integrated to O(dt^2)). Then the
// velocity problems' force is -A_inf v' - C_a (int K v dtau integrated by parts, K = f') and its
// time integral H = -A_inf v - C_v (for the m-term rows F_5 -= U H_3, F_6 += U H_2).

#include <vector>

#include <Eigen/Core>

namespace seaway::motion {

using Vector6d = Eigen::Matrix<double, 6, 1>;

class RadiationMemory {
 public:
  // tapered_f: (L + 1) x 36, column 6 k + j (SeakeepingModel::tapered_response); dt in s.
  RadiationMemory(const Eigen::MatrixXd& tapered_f, double dt_s);

  // Appends the samples of step n = pushed() (v in m/s, rad/s; rate in m/s^2, rad/s^2).
  void Push(const Vector6d& v, const Vector6d& v_rate);
  int pushed() const { return pushed_; }
  // C_a and C_v at t_n for n = pushed() (the next step), from the samples pushed so far.
  void Convolve(Vector6d* with_rate, Vector6d* with_velocity) const;

 private:
  int lags_ = 0;  // L
  double dt_ = 0.0;
  std::vector<Eigen::Matrix<double, 6, 6>> kernel_;  // [m] = dt w_m f(t_m), m = 1..L (index m-1)
  std::vector<Vector6d> v_, a_;                      // ring buffers of the last L samples
  int pushed_ = 0;
};

}  // namespace seaway::motion
