#include "core/motion/radiation_memory.h"

namespace seaway::motion {

RadiationMemory::RadiationMemory(const Eigen::MatrixXd& tapered_f, double dt_s)
    : lags_(static_cast<int>(tapered_f.rows()) - 1), dt_(dt_s) {
  kernel_.resize(static_cast<std::size_t>(std::max(lags_, 0)));
  for (int m = 1; m <= lags_; ++m) {
    const double w = (m == lags_ ? 0.5 : 1.0) * dt_s;
    Eigen::Matrix<double, 6, 6>& k = kernel_[static_cast<std::size_t>(m - 1)];
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) k(r, c) = w * tapered_f(m, 6 * r + c);
    }
  }
  v_.assign(static_cast<std::size_t>(std::max(lags_, 1)), Vector6d::Zero());
  a_.assign(v_.size(), Vector6d::Zero());
}

void RadiationMemory::Push(const Vector6d& v, const Vector6d& v_rate) {
  if (lags_ > 0) {
    const std::size_t slot = static_cast<std::size_t>(pushed_ % lags_);
    v_[slot] = v;
    a_[slot] = v_rate;
  }
  ++pushed_;
}

void RadiationMemory::Convolve(Vector6d* with_rate, Vector6d* with_velocity) const {
  Vector6d ca = Vector6d::Zero(), cv = Vector6d::Zero();
  const int n = pushed_;
  const int mmax = std::min(lags_, n);  // samples t_{n-m} with n - m >= 0
  for (int m = 1; m <= mmax; ++m) {
    const std::size_t slot = static_cast<std::size_t>((n - m) % lags_);
    const Eigen::Matrix<double, 6, 6>& k = kernel_[static_cast<std::size_t>(m - 1)];
    // The first sample (t_0) is the lower end of the integral over [0, t_n]: trapezoid weight
    // 1/2 (unless it is also the lag-L end, whose kernel entry already carries the 1/2).
    const double end = (n - m == 0 && m < lags_) ? 0.5 : 1.0;
    ca.noalias() += end * (k * a_[slot]);
    cv.noalias() += end * (k * v_[slot]);
  }
  *with_rate = ca;
  *with_velocity = cv;
}

}  // namespace seaway::motion
