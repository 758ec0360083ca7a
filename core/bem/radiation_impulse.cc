#include "core/bem/radiation_impulse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>

#include "absl/strings/str_format.h"
#include "core/bem/response_transform.h"
#include "core/bem/source_time_stepper.h"
#include "core/bem/response_transform.h"

namespace seaway::bem {
namespace {
constexpr double kPi = 3.14159265358979323846;


// Modes of a symmetry class (all six on a full mesh).
std::vector<int> ClassModes(const RankineSourceSystem& system, int cls) {
  std::vector<int> modes;
  for (int k = 0; k < 6; ++k) {
    if (!system.y_symmetric() || static_cast<int>(ModeClass(k)) == cls) modes.push_back(k);
  }
  return modes;
}

}  // namespace

Matrix6d SpeedTermDampingInf(const Matrix6d& a, double u) {
  Matrix6d b = Matrix6d::Zero();
  b.col(4) += u * a.col(2);
  b.col(5) -= u * a.col(1);
  b.row(4) -= u * a.row(2);
  b.row(5) += u * a.row(1);
  return b;
}

Matrix6cd ApplyBodyConditionSpeedTerms(const Matrix6cd& z, double speed_m_s, double omega) {
  const std::complex<double> q = speed_m_s / std::complex<double>(0.0, omega);  // U / (i w)
  Matrix6cd c = z;
  c.col(4) += q * z.col(2);
  c.col(5) -= q * z.col(1);
  return c;
}

Matrix6cd ApplySpeedTerms(const Matrix6cd& z, double speed_m_s, double omega) {
  const std::complex<double> q = speed_m_s / std::complex<double>(0.0, omega);  // U / (i w)
  const Matrix6cd c = ApplyBodyConditionSpeedTerms(z, speed_m_s, omega);
  Matrix6cd r = c;
  r.row(4) -= q * c.row(2);
  r.row(5) += q * c.row(1);
  return r;
}

double RadiationImpulseResponse::TailRatio(int k, int j) const {
  const Eigen::VectorXd col = kernel.col(6 * k + j);
  const double peak = col.cwiseAbs().maxCoeff();
  if (!(peak > 0.0)) return 0.0;
  const int samples = static_cast<int>(col.size());
  const int tail = std::max(1, samples / 10);
  return col.tail(tail).cwiseAbs().maxCoeff() / peak;
}

double RadiationImpulseResponse::WorstTailRatio() const {
  const double largest = kernel.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 6; ++j) {
      if (kernel.col(6 * k + j).cwiseAbs().maxCoeff() >= 1e-3 * largest) {
        worst = std::max(worst, TailRatio(k, j));
      }
    }
  }
  return worst;
}

absl::StatusOr<RadiationImpulseResponse> ComputeRadiationImpulseResponse(
    const InfluenceTables& tables, const RadiationImpulseOptions& options) {
  if (options.steps < 0 || options.steps > 100000) {
    return absl::InvalidArgumentError(
        absl::StrFormat("steps must be in [0, 100000], got %d", options.steps));
  }
  const MemoryTableView& memory = tables.memory();
  if (!memory.has_kind(MemoryKernel::kPotentialDt)) {
    return absl::InvalidArgumentError(
        "the memory tables lack the time-derivative kernels (build with time_derivatives)");
  }
  const auto start = std::chrono::steady_clock::now();
  const RankineSourceSystem& system = tables.rankine();
  const InfluenceTableOptions& opt = tables.options();
  const int n = system.stored_panels();
  const int lags = memory.layout.lags;  // K
  const int steps = options.steps > 0 ? options.steps : lags;
  const double dt = memory.layout.time_step_s;
  const double u = memory.layout.speed_m_s;
  const double rho = opt.water_density_kg_m3;
  const double hull_factor = system.y_symmetric() ? 2.0 : 1.0;

  RadiationImpulseResponse out;
  out.speed_m_s = u;
  out.time_step_s = dt;
  out.lags = lags;
  out.steps = steps;
  out.f = Eigen::MatrixXd::Zero(steps + 1, 36);
  out.direct_g1 = Eigen::MatrixXd::Zero(steps + 1, 36);
  out.direct_g2 = Eigen::MatrixXd::Zero(steps + 1, 36);
  out.sigma_inf.resize(n, 6);
  out.sigma_inf.setZero();
  out.panel_chi.assign(6, Eigen::MatrixXd::Zero(n, steps + 1));
  out.panel_b.assign(6, Eigen::MatrixXd::Zero(n, steps + 1));

  const auto& normals = system.generalized_normals();
  const Eigen::VectorXd& areas = system.areas();
  const int classes = system.y_symmetric() ? 2 : 1;
  for (int cls = 0; cls < classes; ++cls) {
    const SymmetryClass c = static_cast<SymmetryClass>(cls);
    const std::vector<int> modes = ClassModes(system, cls);
    const int mc = static_cast<int>(modes.size());
    Eigen::MatrixXd rhs_normals(n, mc), weighted(n, mc);  // weighted: -rho hf n_k dS
    for (int q = 0; q < mc; ++q) {
      rhs_normals.col(q) = normals.col(modes[q]);
      weighted.col(q) = -rho * hull_factor * normals.col(modes[q]).cwiseProduct(areas);
    }
    const Eigen::MatrixXd sigma_inf = system.SolveSources(c, rhs_normals);
    const Eigen::MatrixXd& p0 = system.potential(c);
    const Eigen::MatrixXd& vx = system.velocity_x(c);
    const Eigen::MatrixXd a_inf = weighted.transpose() * (p0 * sigma_inf);
    const Eigen::MatrixXd b_inf_direct = -u * (weighted.transpose() * (vx * sigma_inf));
    for (int qa = 0; qa < mc; ++qa) {
      out.sigma_inf.col(modes[qa]) = sigma_inf.col(qa);
      for (int qb = 0; qb < mc; ++qb) {
        out.added_mass_inf(modes[qa], modes[qb]) = a_inf(qa, qb);
        out.direct_damping_inf(modes[qa], modes[qb]) = b_inf_direct(qa, qb);
      }
    }
    // The march: sigma^0 = 2 sigma_inf / dt stands for the impulse (source_time_stepper.h).
    SourceTimeStepper stepper(tables, c, mc, /*with_pressure_rate=*/true);
    stepper.SetInitialSources((2.0 / dt) * sigma_inf);
    const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n, mc);
    for (int step = 0; step <= steps; ++step) {
      if (step > 0) stepper.Step(zero);
      // At t = 0+ the memory part s and chi are 0 (the impulse is sigma_inf delta(t) itself).
      const Eigen::MatrixXd chi = step == 0 ? zero : stepper.potential();
      const Eigen::MatrixXd ps = step == 0 ? zero : stepper.rankine_potential();
      // b: at t = 0+ only the regular part, -(1/4 pi) Pt^0 sigma_inf (the header's b^0). The
      // stepper's b^0 also holds -U V sigma^0 = -(2 U / dt) V sigma_inf, the discrete delta of
      // the impulsive -U (V sigma_inf) delta(t), which direct_damping_inf (and the steady
      // pressure's Rankine term) already carry: kept in, the record's trapezoid weight dt / 2
      // counted that term twice (the calm-water source route's heave force was 16 % too large on
      // the classic Wigley at Fn 0.4, docs/theory.md 9.2.1).
      const Eigen::MatrixXd b = step == 0 ? Eigen::MatrixXd(-(1.0 / (4.0 * kPi)) *
                                                            (tables.memory_dt_lag_zero(c) * sigma_inf))
                                          : stepper.pressure_rate();
      const Eigen::MatrixXd f = weighted.transpose() * chi;
      const Eigen::MatrixXd g1 = weighted.transpose() * ps;
      const Eigen::MatrixXd g2 = weighted.transpose() * b;
      for (int qa = 0; qa < mc; ++qa) {
        for (int qb = 0; qb < mc; ++qb) {
          const int col = 6 * modes[qa] + modes[qb];
          out.f(step, col) = f(qa, qb);
          out.direct_g1(step, col) = g1(qa, qb);
          out.direct_g2(step, col) = g2(qa, qb);
        }
      }
      for (int qb = 0; qb < mc; ++qb) {
        out.panel_chi[static_cast<std::size_t>(modes[qb])].col(step) = chi.col(qb);
        out.panel_b[static_cast<std::size_t>(modes[qb])].col(step) = b.col(qb);
      }
    }
  }
  // K = f' by central differences (one-sided at the ends), for output and health checks.
  out.kernel.resize(steps + 1, 36);
  for (int step = 0; step <= steps; ++step) {
    const int lo = std::max(0, step - 1);
    const int hi = std::min(steps, step + 1);
    out.kernel.row(step) = (out.f.row(hi) - out.f.row(lo)) / ((hi - lo) * dt);
  }
  out.damping_inf = SpeedTermDampingInf(out.added_mass_inf, u);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

RadiationCoefficients RadiationCoefficientsFromImpulse(const RadiationImpulseResponse& response,
                                                       const std::vector<double>& omega_e_rad_s,
                                                       double taper_fraction, ForceForm form) {
  RadiationCoefficients out;
  out.omega_e_rad_s = omega_e_rad_s;
  out.added_mass_inf = response.added_mass_inf;
  const double u = response.speed_m_s;
  const ResponseTransform transform(response.steps, response.time_step_s, taper_fraction);
  for (const double w : omega_e_rad_s) {
    Matrix6cd z;
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < 6; ++j) {
        const int col = 6 * k + j;
        double a = 0.0, b = 0.0;
        if (form == ForceForm::kOgilvieTuck) {
          // A = A_inf + Re F(w), B = -w Im F(w).
          const std::complex<double> fh = transform.Apply(response.f.col(col), w);
          a = response.added_mass_inf(k, j) + fh.real();
          b = -w * fh.imag();
        } else {
          // int K e^{-i w t} = i w G1 + G2; A = A_inf + Im / w, B = B_inf + Re.
          const std::complex<double> kh =
              std::complex<double>(0.0, w) * transform.Apply(response.direct_g1.col(col), w) +
              transform.Apply(response.direct_g2.col(col), w);
          a = response.added_mass_inf(k, j) + kh.imag() / w;
          b = response.direct_damping_inf(k, j) + kh.real();
        }
        z(k, j) = std::complex<double>(-w * w * a, w * b);
      }
    }
    Matrix6cd full = form == ForceForm::kOgilvieTuck ? ApplySpeedTerms(z, u, w)
                                                     : ApplyBodyConditionSpeedTerms(z, u, w);
    if (form == ForceForm::kOgilvieTuck && response.line_kernel.size() > 0) {
      // The transom line term: Z = i w (B_line + int K_line e^{-i w t}), columns only.
      Matrix6cd zl;
      for (int k = 0; k < 6; ++k) {
        for (int j = 0; j < 6; ++j) {
          const std::complex<double> kh = transform.Apply(response.line_kernel.col(6 * k + j), w);
          zl(k, j) = std::complex<double>(0.0, w) * (response.line_damping_inf(k, j) + kh);
        }
      }
      full += ApplyBodyConditionSpeedTerms(zl, u, w);
    }
    out.added_mass.push_back(-full.real() / (w * w));
    out.damping.push_back(full.imag() / w);
  }
  out.damping_inf = form == ForceForm::kOgilvieTuck ? response.damping_inf
                                                    : response.direct_damping_inf;
  if (form == ForceForm::kOgilvieTuck) out.damping_inf += response.line_damping_inf;
  if (form == ForceForm::kDirect) {
    out.damping_inf.col(4) += u * response.added_mass_inf.col(2);
    out.damping_inf.col(5) -= u * response.added_mass_inf.col(1);
  }
  return out;
}

}  // namespace seaway::bem
