#include "core/bem/radiation_response.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "absl/strings/str_format.h"

namespace seaway::bem {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxModes = 6;

using RowMajorFloatMap =
    Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

// y.col(c) += scale * (D + sign * I) x.col(c), c < cols, with D, I the float N x N row-major
// blocks (I may be null: full mesh). Converted and accumulated in double; no allocation.
void AccumulateBlock(const float* direct, const float* image, double sign, int n,
                     const Eigen::Ref<const Eigen::MatrixXd>& x, double scale,
                     Eigen::Ref<Eigen::MatrixXd> y) {
  const RowMajorFloatMap d(direct, n, n);
  const int cols = static_cast<int>(x.cols());
  for (int i = 0; i < n; ++i) {
    std::array<double, kMaxModes> sum{};
    const float* drow = d.row(i).data();
    if (image != nullptr) {
      const RowMajorFloatMap im(image, n, n);
      const float* irow = im.row(i).data();
      for (int j = 0; j < n; ++j) {
        const double k = static_cast<double>(drow[j]) + sign * static_cast<double>(irow[j]);
        for (int c = 0; c < cols; ++c) sum[c] += k * x(j, c);
      }
    } else {
      for (int j = 0; j < n; ++j) {
        const double k = static_cast<double>(drow[j]);
        for (int c = 0; c < cols; ++c) sum[c] += k * x(j, c);
      }
    }
    for (int c = 0; c < cols; ++c) y(i, c) += scale * sum[c];
  }
}

}  // namespace

double RadiationHistory::TailRatio(int a, int b) const {
  const int m = static_cast<int>(modes.size());
  const Eigen::VectorXd col = f.col(a * m + b);
  const double peak = col.cwiseAbs().maxCoeff();
  if (!(peak > 0.0)) return 0.0;
  const int samples = static_cast<int>(col.size());
  const int tail = std::max(1, samples / 10);
  return col.tail(tail).cwiseAbs().maxCoeff() / peak;
}

absl::StatusOr<RadiationHistory> ComputeRadiationHistory(const RankineSourceSystem& system,
                                                         const MemoryTables& tables,
                                                         const std::vector<int>& modes) {
  if (modes.empty() || modes.size() > 6) {
    return absl::InvalidArgumentError("modes: 1 to 6 distinct modes in 0..5 required");
  }
  for (std::size_t a = 0; a < modes.size(); ++a) {
    if (modes[a] < 0 || modes[a] > 5) {
      return absl::InvalidArgumentError(absl::StrFormat("modes: %d not in 0..5", modes[a]));
    }
    for (std::size_t b = 0; b < a; ++b) {
      if (modes[a] == modes[b]) {
        return absl::InvalidArgumentError(absl::StrFormat("modes: %d repeated", modes[a]));
      }
    }
  }
  if (system.options().image != FreeSurfaceImage::kInfiniteFrequency) {
    return absl::InvalidArgumentError(
        "system: the impulsive part needs FreeSurfaceImage::kInfiniteFrequency");
  }
  if (tables.speed_m_s() != 0.0) {
    return absl::InvalidArgumentError("tables: only zero speed (U = 0) is supported");
  }
  const int n = system.stored_panels();
  if (tables.panel_count() != n) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "tables: %d panels, system %d", tables.panel_count(), n));
  }
  const int expected_images = system.y_symmetric() ? 2 : 1;
  if (tables.images() != expected_images) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "tables: %d images, system needs %d", tables.images(), expected_images));
  }

  const auto start = std::chrono::steady_clock::now();
  const RadiationLimitResult limit = SolveRadiationLimit(system);
  const int count = static_cast<int>(modes.size());
  const int lags = tables.lags();
  const double dt = tables.time_step_s();
  const double rho = system.options().water_density_kg_m3;
  const double hull_factor = system.y_symmetric() ? 2.0 : 1.0;
  const double inv4pi = 1.0 / (4.0 * kPi);

  RadiationHistory out;
  out.time_step_s = dt;
  out.lags = lags;
  out.modes = modes;
  out.added_mass_inf.resize(count, count);
  for (int a = 0; a < count; ++a) {
    for (int b = 0; b < count; ++b) out.added_mass_inf(a, b) = limit.added_mass(modes[a], modes[b]);
  }
  out.f = Eigen::MatrixXd::Zero(lags + 1, count * count);

  const auto& normals = system.generalized_normals();
  const Eigen::VectorXd& areas = system.areas();
  const int classes = system.y_symmetric() ? 2 : 1;
  for (int cls = 0; cls < classes; ++cls) {
    const SymmetryClass c = static_cast<SymmetryClass>(cls);
    std::vector<int> members;  // positions in `modes`
    for (int a = 0; a < count; ++a) {
      if (!system.y_symmetric() || ModeClass(modes[a]) == c) members.push_back(a);
    }
    if (members.empty()) continue;
    const int mc = static_cast<int>(members.size());
    const double sign = (c == SymmetryClass::kSymmetric) ? 1.0 : -1.0;

    // All allocation before the time loop.
    Eigen::MatrixXd sigma_inf(n, mc);
    Eigen::MatrixXd weighted_normals(n, mc);  // -rho * hull_factor * n_k * area
    for (int q = 0; q < mc; ++q) {
      sigma_inf.col(q) = limit.sigma.col(modes[members[q]]);
      weighted_normals.col(q) =
          -rho * hull_factor * normals.col(modes[members[q]]).cwiseProduct(areas);
    }
    const Eigen::MatrixXd k_inverse = system.SolveSources(c, Eigen::MatrixXd::Identity(n, n));
    const Eigen::MatrixXd& p0 = system.potential(c);
    Eigen::MatrixXd s_history = Eigen::MatrixXd::Zero(n, mc * (lags + 1));  // s^0 = 0
    Eigen::MatrixXd rhs(n, mc), memory_potential(n, mc), chi(n, mc);
    Eigen::MatrixXd force(mc, mc);

    for (int step = 1; step <= lags; ++step) {
      rhs.setZero();
      memory_potential.setZero();
      const auto image_of = [&](int lag, MemoryKernel kind) -> const float* {
        return tables.images() == 2 ? tables.Block(lag, kind, 1) : nullptr;
      };
      // Impulsive source sigma_inf acting through the memory kernel of lag `step`.
      AccumulateBlock(tables.Block(step, MemoryKernel::kNormalVelocity, 0),
                      image_of(step, MemoryKernel::kNormalVelocity), sign, n, sigma_inf, 1.0, rhs);
      AccumulateBlock(tables.Block(step, MemoryKernel::kPotential, 0),
                      image_of(step, MemoryKernel::kPotential), sign, n, sigma_inf, 1.0,
                      memory_potential);
      // Convolution of the memory sources s, trapezoid (end terms zero).
      for (int m = 1; m < step; ++m) {
        const auto s = s_history.middleCols((step - m) * mc, mc);
        AccumulateBlock(tables.Block(m, MemoryKernel::kNormalVelocity, 0),
                        image_of(m, MemoryKernel::kNormalVelocity), sign, n, s, dt, rhs);
        AccumulateBlock(tables.Block(m, MemoryKernel::kPotential, 0),
                        image_of(m, MemoryKernel::kPotential), sign, n, s, dt, memory_potential);
      }
      rhs *= inv4pi;
      for (int q = 0; q < mc; ++q) {
        s_history.col(step * mc + q).noalias() = k_inverse * rhs.col(q);
        chi.col(q).noalias() = p0 * s_history.col(step * mc + q);
      }
      chi -= inv4pi * memory_potential;
      force.noalias() = weighted_normals.transpose() * chi;  // force(k, j) = f_kj
      for (int qa = 0; qa < mc; ++qa) {
        for (int qb = 0; qb < mc; ++qb) {
          out.f(step, members[qa] * count + members[qb]) = force(qa, qb);
        }
      }
    }
  }
  out.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

RadiationFrequencyResponse RadiationToFrequencyDomain(const RadiationHistory& history,
                                                      const std::vector<double>& omega_rad_s,
                                                      double taper_fraction) {
  RadiationFrequencyResponse out;
  out.omega_rad_s = omega_rad_s;
  const int count = static_cast<int>(history.modes.size());
  const int samples = history.lags + 1;
  const double dt = history.time_step_s;
  const double t_end = history.lags * dt;
  const double t_taper = (1.0 - taper_fraction) * t_end;
  Eigen::VectorXd weight(samples);
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    double w = 1.0;
    if (taper_fraction > 0.0 && t > t_taper) {
      w = 0.5 * (1.0 + std::cos(kPi * (t - t_taper) / (t_end - t_taper)));
    }
    const double trapezoid = (k == 0 || k == samples - 1) ? 0.5 : 1.0;
    weight(k) = w * trapezoid * dt;
  }
  Eigen::VectorXd cosine(samples), sine(samples);
  for (const double omega : omega_rad_s) {
    for (int k = 0; k < samples; ++k) {
      cosine(k) = weight(k) * std::cos(omega * k * dt);
      sine(k) = weight(k) * std::sin(omega * k * dt);
    }
    Eigen::MatrixXd a(count, count), b(count, count);
    for (int i = 0; i < count; ++i) {
      for (int j = 0; j < count; ++j) {
        const auto col = history.f.col(i * count + j);
        a(i, j) = history.added_mass_inf(i, j) + col.dot(cosine);
        b(i, j) = omega * col.dot(sine);
      }
    }
    out.added_mass.push_back(a);
    out.damping.push_back(b);
  }
  return out;
}

}  // namespace seaway::bem
