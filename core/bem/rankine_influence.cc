// GCC 12 reports -Wmaybe-uninitialized inside Eigen's AVX-512 GEMM kernels (the matrix
// products below, instantiated in this file; a known false positive of the intrinsics headers).
// The pragma must precede the Eigen includes, since the warning is attributed to their lines.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "core/bem/rankine_influence.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <Eigen/Geometry>

#include "absl/strings/str_format.h"
#include "core/green/rankine_panel.h"
#include "core/green/rankine_panel_frame.h"

namespace seaway::bem {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinRcond = 1e-14;

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double ImageSign(FreeSurfaceImage image) {
  switch (image) {
    case FreeSurfaceImage::kInfiniteFrequency:
      return -1.0;
    case FreeSurfaceImage::kRigidWall:
      return 1.0;
    case FreeSurfaceImage::kNone:
      return 0.0;
  }
  return 0.0;
}

// Runs fn(i) for i in [0, n) on `threads` workers (static interleaved split of rows).
template <typename Fn>
void ParallelRows(int n, int threads, Fn&& fn) {
  if (threads <= 1 || n < 64) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int i = t; i < n; i += threads) fn(i);
    });
  }
  for (auto& th : pool) th.join();
}

}  // namespace

SymmetryClass ModeClass(int mode) {
  return (mode == 0 || mode == 2 || mode == 4) ? SymmetryClass::kSymmetric
                                               : SymmetryClass::kAntisymmetric;
}

absl::Status RankineInfluenceOptions::Validate() const {
  if (!std::isfinite(water_density_kg_m3) || water_density_kg_m3 <= 0.0 ||
      water_density_kg_m3 > 1e5) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "water_density_kg_m3 must be finite in (0, 1e5], got %g", water_density_kg_m3));
  }
  if (!reference_point_m.allFinite()) {
    return absl::InvalidArgumentError("reference_point_m must be finite");
  }
  if (!(waterline_tolerance_fraction >= 0.0 && waterline_tolerance_fraction <= 1e-3)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "waterline_tolerance_fraction must be in [0, 1e-3], got %g", waterline_tolerance_fraction));
  }
  if (threads < 0 || threads > 1024) {
    return absl::InvalidArgumentError(
        absl::StrFormat("threads must be in [0, 1024], got %d", threads));
  }
  return absl::OkStatus();
}

absl::StatusOr<RankineSourceSystem> RankineSourceSystem::Create(
    const mesh::PanelMesh& wetted, const RankineInfluenceOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (wetted.empty()) return absl::InvalidArgumentError("the wetted mesh has no panels");
  if (wetted.symmetry().about_x0) {
    return absl::InvalidArgumentError(
        "symmetry about x = 0 is not supported by the Rankine influence matrices; mirror the "
        "mesh in x first");
  }
  const bool ysym = wetted.symmetry().about_y0;
  if (ysym && options.reference_point_m.y() != 0.0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "a mesh symmetric about y = 0 needs reference_point_m.y = 0 (modes 2, 4, 6 "
        "antisymmetric), got %g",
        options.reference_point_m.y()));
  }
  double extent = 0.0;
  for (const auto& v : wetted.vertices()) {
    if (!v.allFinite()) return absl::InvalidArgumentError("the wetted mesh has non-finite vertices");
    extent = std::max(extent, v.cwiseAbs().maxCoeff());
  }
  const double c = ImageSign(options.image);
  const int n = wetted.panel_count();
  if (options.image != FreeSurfaceImage::kNone) {
    const double zmax = options.waterline_tolerance_fraction * extent;
    for (int p = 0; p < n; ++p) {
      for (int k = 0; k < wetted.panels()[static_cast<std::size_t>(p)].corner_count(); ++k) {
        if (wetted.Corner(p, k).z() > zmax) {
          return absl::InvalidArgumentError(absl::StrFormat(
              "panel %d has a corner above the free surface (z = %g m); the free-surface image "
              "needs a wetted mesh below z = 0 (clip it first)",
              p + 1, wetted.Corner(p, k).z()));
        }
      }
    }
  }

  // Frames of every stored panel and of its image in z = 0 (reflected, corners reversed, as
  // rankine_image_panel.cc does, so the image panel's normal is M n).
  std::vector<green::RankinePanelFrame> direct(static_cast<std::size_t>(n));
  std::vector<green::RankinePanelFrame> image(static_cast<std::size_t>(n));
  for (int p = 0; p < n; ++p) {
    const int nc = wetted.panels()[static_cast<std::size_t>(p)].corner_count();
    std::array<Eigen::Vector3d, 4> corners;
    for (int k = 0; k < nc; ++k) corners[k] = wetted.Corner(p, k);
    if (nc == 3) corners[3] = corners[2];
    std::array<Eigen::Vector3d, 4> mirrored;
    auto mz = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), v.y(), -v.z()); };
    mirrored[0] = mz(corners[0]);
    for (int k = 1; k < nc; ++k) mirrored[k] = mz(corners[nc - k]);
    if (nc == 3) mirrored[3] = mirrored[2];
    if (!green::MakeRankinePanelFrame(corners, nc, &direct[static_cast<std::size_t>(p)]) ||
        !green::MakeRankinePanelFrame(mirrored, nc, &image[static_cast<std::size_t>(p)]) ||
        wetted.geometry()[static_cast<std::size_t>(p)].area <= 0.0) {
      return absl::InvalidArgumentError(absl::StrFormat("panel %d has zero area", p + 1));
    }
  }

  RankineSourceSystem sys;
  sys.options_ = options;
  sys.classes_ = ysym ? 2 : 1;
  sys.summary_.stored_panels = n;
  sys.summary_.full_panels = ysym ? 2 * n : n;
  sys.summary_.classes = sys.classes_;
  sys.normals_.resize(n, 6);
  sys.areas_.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& g = wetted.geometry()[static_cast<std::size_t>(i)];
    sys.normals_.block<1, 3>(i, 0) = g.normal.transpose();
    sys.normals_.block<1, 3>(i, 3) = (g.centroid - options.reference_point_m).cross(g.normal).transpose();
    sys.areas_(i) = g.area;
  }

  const auto t0 = std::chrono::steady_clock::now();
  // Direct (d) and y-image (m) parts; combined per class below.
  Eigen::MatrixXd pd(n, n), kd(n, n), pm, km;
  if (ysym) {
    pm.resize(n, n);
    km.resize(n, n);
  }
  const double f = -1.0 / (4.0 * kPi);
  int threads = options.threads > 0 ? options.threads
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ParallelRows(n, threads, [&](int i) {
    const auto& gi = wetted.geometry()[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& pi = gi.centroid;
    const Eigen::Vector3d& ni = gi.normal;
    const Eigen::Vector3d qi(pi.x(), -pi.y(), pi.z());  // M_y p_i
    const Eigen::Vector3d mi(ni.x(), -ni.y(), ni.z());  // M_y n_i: n_i . M_y g = (M_y n_i) . g
    for (int j = 0; j < n; ++j) {
      const auto& fd = direct[static_cast<std::size_t>(j)];
      const auto& fi = image[static_cast<std::size_t>(j)];
      const green::RankinePanelIntegrals a = green::IntegrateRankinePanel(fd, pi);
      double s = a.source;
      // The self term: principal value of the flat panel's own normal derivative is 0; the
      // fluid-side limit adds +1/2 (see the header).
      double dn = (i == j) ? 0.0 : ni.dot(a.source_gradient);
      if (c != 0.0) {
        const green::RankinePanelIntegrals b = green::IntegrateRankinePanel(fi, pi);
        s += c * b.source;
        dn += c * ni.dot(b.source_gradient);
      }
      pd(i, j) = f * s;
      kd(i, j) = f * dn + (i == j ? 0.5 : 0.0);
      if (ysym) {
        // Panel j's y-image at p_i equals panel j at M_y p_i, gradients mapped by M_y.
        const green::RankinePanelIntegrals am = green::IntegrateRankinePanel(fd, qi);
        double sm = am.source;
        double dnm = mi.dot(am.source_gradient);
        if (c != 0.0) {
          const green::RankinePanelIntegrals bm = green::IntegrateRankinePanel(fi, qi);
          sm += c * bm.source;
          dnm += c * mi.dot(bm.source_gradient);
        }
        pm(i, j) = f * sm;
        km(i, j) = f * dnm;
      }
    }
  });
  if (ysym) {
    sys.p_[0] = pd + pm;
    sys.k_[0] = kd + km;
    sys.p_[1] = pd - pm;
    sys.k_[1] = kd - km;
  } else {
    sys.p_[0] = std::move(pd);
    sys.k_[0] = std::move(kd);
  }
  const auto t1 = std::chrono::steady_clock::now();
  for (int cl = 0; cl < sys.classes_; ++cl) {
    sys.lu_[static_cast<std::size_t>(cl)].compute(sys.k_[static_cast<std::size_t>(cl)]);
  }
  const auto t2 = std::chrono::steady_clock::now();
  sys.summary_.build_seconds = Seconds(t0, t1);
  sys.summary_.factor_seconds = Seconds(t1, t2);
  for (int cl = 0; cl < sys.classes_; ++cl) {
    const double rc = sys.lu_[static_cast<std::size_t>(cl)].rcond();
    sys.summary_.rcond[static_cast<std::size_t>(cl)] = rc;
    if (!(rc >= kMinRcond)) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "the %s source influence matrix is singular (rcond estimate %g)",
          cl == 0 ? "symmetric" : "antisymmetric", rc));
    }
  }
  return sys;
}

Eigen::MatrixXd RankineSourceSystem::SolveSources(SymmetryClass c,
                                                  const Eigen::MatrixXd& normal_velocity) const {
  return lu_[static_cast<std::size_t>(Index(c))].solve(normal_velocity);
}

RadiationLimitResult SolveRadiationLimit(const RankineSourceSystem& system) {
  RadiationLimitResult r;
  r.system = system.summary();
  const auto t0 = std::chrono::steady_clock::now();
  const int n = system.stored_panels();
  const auto& nk = system.generalized_normals();
  r.sigma.resize(n, 6);
  r.phi.resize(n, 6);
  for (int cl = 0; cl < system.summary().classes; ++cl) {
    const SymmetryClass c = static_cast<SymmetryClass>(cl);
    std::vector<int> modes;
    for (int k = 0; k < 6; ++k) {
      if (!system.y_symmetric() || ModeClass(k) == c) modes.push_back(k);
    }
    Eigen::MatrixXd rhs(n, static_cast<int>(modes.size()));
    for (std::size_t m = 0; m < modes.size(); ++m) rhs.col(static_cast<int>(m)) = nk.col(modes[m]);
    const Eigen::MatrixXd sigma = system.SolveSources(c, rhs);
    const Eigen::MatrixXd res = system.normal_velocity(c) * sigma - rhs;
    const Eigen::MatrixXd phi = system.potential(c) * sigma;
    for (std::size_t m = 0; m < modes.size(); ++m) {
      const int col = static_cast<int>(m);
      const double bn = rhs.col(col).norm();
      if (bn > 0.0) r.max_relative_residual = std::max(r.max_relative_residual, res.col(col).norm() / bn);
      r.sigma.col(modes[m]) = sigma.col(col);
      r.phi.col(modes[m]) = phi.col(col);
    }
  }
  const double rho = system.options().water_density_kg_m3;
  const Eigen::VectorXd& area = system.areas();
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 6; ++j) {
      double factor = 1.0;
      if (system.y_symmetric()) factor = ModeClass(k) == ModeClass(j) ? 2.0 : 0.0;
      if (factor == 0.0) continue;
      r.added_mass(k, j) =
          -rho * factor * (r.phi.col(j).array() * nk.col(k).array() * area.array()).sum();
    }
  }
  r.solve_seconds = Seconds(t0, std::chrono::steady_clock::now());
  return r;
}

absl::StatusOr<RadiationLimitResult> ComputeRadiationLimit(const mesh::PanelMesh& wetted,
                                                           const RankineInfluenceOptions& options) {
  absl::StatusOr<RankineSourceSystem> system = RankineSourceSystem::Create(wetted, options);
  if (!system.ok()) return system.status();
  return SolveRadiationLimit(*system);
}

}  // namespace seaway::bem
