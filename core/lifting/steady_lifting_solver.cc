#include "core/lifting/steady_lifting_solver.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "absl/strings/str_format.h"
#include "core/lifting/doublet_panel.h"
#include "core/lifting/trailing_edge_condition.h"
#include "core/lifting/wake_geometry.h"

namespace seaway::lifting {
namespace {

using Eigen::Vector3d;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// A flat panel given by its corners (quad or triangle), for the integrals.
struct FlatPanel {
  std::array<Vector3d, 4> corners;
  int corner_count = 4;
};

// Derivative at 0 of f through (0, f0), (t1, f1), (t2, f2): the three-point rule, t1 != t2,
// both nonzero (signed offsets along the line), or the two-point rule when t2 is absent.
double ThreePointDerivative(double f0, double t1, double f1, bool has2, double t2, double f2) {
  if (!has2) return (f1 - f0) / t1;
  return (t2 * t2 * (f1 - f0) - t1 * t1 * (f2 - f0)) / (t1 * t2 * (t2 - t1));
}

// A neighbour in the stencil chain: panel index and whether it is the y-mirror image.
struct ChainPoint {
  int panel = -1;
  bool mirrored = false;
};

}  // namespace

absl::Status SteadyLiftingOptions::Validate() const {
  auto bad = [](const char* field, double v) {
    return absl::InvalidArgumentError(
        absl::StrFormat("steady lifting options: %s = %g out of range", field, v));
  };
  if (!(speed_m_s > 0.0 && speed_m_s <= 1e3)) return bad("speed_m_s", speed_m_s);
  if (!(wake_length_m >= 0.0 && std::isfinite(wake_length_m))) return bad("wake_length_m", wake_length_m);
  if (!(first_wake_panel_length_m >= 0.0 && std::isfinite(first_wake_panel_length_m))) {
    return bad("first_wake_panel_length_m", first_wake_panel_length_m);
  }
  if (!(wake_growth >= 1.0 && wake_growth <= 3.0)) return bad("wake_growth", wake_growth);
  if (threads < 0 || threads > 1024) return bad("threads", threads);
  return absl::OkStatus();
}

absl::StatusOr<SteadyLiftingSolution> SolveSteadyLifting(const LiftingSurface& surface,
                                                         const SteadyLiftingOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  const mesh::PanelMesh& body = surface.body;
  const int n_body = body.panel_count();
  const int n_strips = static_cast<int>(surface.strips.size());
  if (n_body == 0) return absl::InvalidArgumentError("steady lifting: empty body mesh");
  if (body.symmetry().about_x0) {
    return absl::InvalidArgumentError("steady lifting: about_x0 symmetry is not supported");
  }
  if (n_strips == 0) return absl::InvalidArgumentError("steady lifting: no trailing-edge strips");
  if (static_cast<int>(surface.stencil.size()) != n_body) {
    return absl::InvalidArgumentError("steady lifting: one surface stencil per panel required");
  }
  for (int k = 0; k < n_strips; ++k) {
    const TrailingEdgeStrip& s = surface.strips[static_cast<std::size_t>(k)];
    if (s.last_row.empty() || s.row_ahead.size() != s.last_row.size()) {
      return absl::InvalidArgumentError(absl::StrFormat("steady lifting: strip %d malformed", k + 1));
    }
    for (const auto* row : {&s.last_row, &s.row_ahead}) {
      for (const WeightedPanel& w : *row) {
        if (w.panel < 0 || w.panel >= n_body) {
          return absl::InvalidArgumentError(
              absl::StrFormat("steady lifting: strip %d refers to panel %d of %d", k + 1,
                              w.panel + 1, n_body));
        }
      }
    }
  }
  const bool mirror = body.symmetry().about_y0;
  double extent = 0.0, max_coord = 0.0;
  {
    Vector3d lo = body.vertices()[0], hi = lo;
    for (const Vector3d& v : body.vertices()) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
      max_coord = std::max(max_coord, v.cwiseAbs().maxCoeff());
    }
    if (mirror) lo.y() = std::min(lo.y(), -hi.y());
    extent = (hi - lo).norm();
  }
  if (options.image != bem::FreeSurfaceImage::kNone) {
    for (const Vector3d& v : body.vertices()) {
      if (v.z() > 1e-9 * max_coord) {
        return absl::InvalidArgumentError(
            absl::StrFormat("steady lifting: vertex at z = %g above the free surface", v.z()));
      }
    }
  }
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto t_build = std::chrono::steady_clock::now();
  const double U = options.speed_m_s;
  const auto& geometry = body.geometry();

  SteadyLiftingSolution out;
  // Sources from the body condition: sigma = dphi/dn = -n . V_inf = U n_x.
  out.sigma.resize(n_body);
  for (int j = 0; j < n_body; ++j) out.sigma[j] = U * geometry[static_cast<std::size_t>(j)].normal.x();

  // Wake rows per strip (same row lengths for every strip, from that strip's own last row).
  const double wake_length = options.wake_length_m > 0.0 ? options.wake_length_m : 50.0 * extent;
  std::vector<std::vector<FlatPanel>> wake(static_cast<std::size_t>(n_strips));
  int rows = 0;
  for (int k = 0; k < n_strips; ++k) {
    const TrailingEdgeStrip& s = surface.strips[static_cast<std::size_t>(k)];
    double first = options.first_wake_panel_length_m;
    if (first <= 0.0) {
      for (const WeightedPanel& w : s.last_row) {
        double lo = 1e300, hi = -1e300;
        const int nc = body.panels()[static_cast<std::size_t>(w.panel)].corner_count();
        for (int c = 0; c < nc; ++c) {
          lo = std::min(lo, body.Corner(w.panel, c).x());
          hi = std::max(hi, body.Corner(w.panel, c).x());
        }
        first += (hi - lo) / static_cast<double>(s.last_row.size());
      }
    }
    double start = 0.0, length = first;
    auto& strip_wake = wake[static_cast<std::size_t>(k)];
    while (start < wake_length) {
      const double end = std::min(start + length, wake_length);
      FlatPanel p;
      p.corners = WakePanel(s, start, end);
      strip_wake.push_back(p);
      start = end;
      length *= options.wake_growth;
    }
    rows = static_cast<int>(strip_wake.size());
    const FlatPanel& w0 = strip_wake.front();
    out.first_wake_panel.push_back(w0.corners);
    out.first_wake_centroid.push_back(0.25 * (w0.corners[0] + w0.corners[1] + w0.corners[2] +
                                              w0.corners[3]));
  }

  // The (N + n) system: rows 0..N-1 the inner Dirichlet condition at the centroids, rows N..
  // the closing condition per strip.
  const int n_total = n_body + n_strips;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_total, n_total);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_total);
  std::vector<std::array<Vector3d, 4>> corners(static_cast<std::size_t>(n_body));
  std::vector<int> corner_count(static_cast<std::size_t>(n_body));
  for (int j = 0; j < n_body; ++j) {
    corners[static_cast<std::size_t>(j)] = PanelCorners(body, j);
    corner_count[static_cast<std::size_t>(j)] = body.panels()[static_cast<std::size_t>(j)].corner_count();
  }
  ParallelFor(n_body, threads, [&](int i) {
    const Vector3d p = geometry[static_cast<std::size_t>(i)].centroid;
    const Vector3d pm = MirrorY(p);
    double source_potential = 0.0;
    for (int j = 0; j < n_body; ++j) {
      const auto& cj = corners[static_cast<std::size_t>(j)];
      const int ncj = corner_count[static_cast<std::size_t>(j)];
      // Own panel: the Dirichlet condition holds just inside the body, the direct part's limit
      // from behind (-1/2; IntegrateOwnSourceDoubletPanel).
      SourceDoubletPanelInfluence f = j == i ? IntegrateOwnSourceDoubletPanel(cj, ncj, p, options.image)
                                             : IntegrateSourceDoubletPanel(cj, ncj, p, options.image);
      double dpot = f.doublet.potential, spot = f.source.potential;
      if (mirror) {
        // The mirror panel (normal M n) at p equals panel j at M p (rankine_image_panel.h's
        // identity for y instead of z).
        const SourceDoubletPanelInfluence g = IntegrateSourceDoubletPanel(cj, ncj, pm, options.image);
        dpot += g.doublet.potential;
        spot += g.source.potential;
      }
      a(i, j) = dpot;
      source_potential += spot * out.sigma[j];
    }
    rhs[i] = -source_potential;
    for (int k = 0; k < n_strips; ++k) {
      double w = 0.0;
      for (const FlatPanel& wp : wake[static_cast<std::size_t>(k)]) {
        w += IntegrateDoubletPanel(wp.corners, wp.corner_count, p, options.image).potential;
        if (mirror) {
          w += IntegrateDoubletPanel(wp.corners, wp.corner_count, pm, options.image).potential;
        }
      }
      a(i, n_body + k) = w;
    }
  });
  std::vector<PressureJumpRow> closing;
  for (int k = 0; k < n_strips; ++k) {
    PressureJumpRow row =
        LinearisedPressureJumpRow(body, surface.strips[static_cast<std::size_t>(k)], out.sigma,
                                  out.first_wake_centroid[static_cast<std::size_t>(k)]);
    for (const WeightedPanel& w : row.body) a(n_body + k, w.panel) += w.weight;
    a(n_body + k, n_body + k) += row.wake;
    rhs[n_body + k] = -row.constant;
    closing.push_back(std::move(row));
  }
  out.summary.build_seconds = Seconds(t_build);

  const auto t_solve = std::chrono::steady_clock::now();
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  out.summary.rcond = lu.rcond();
  if (!(out.summary.rcond > 1e-14)) {
    return absl::FailedPreconditionError(
        absl::StrFormat("steady lifting: singular system (rcond %g)", out.summary.rcond));
  }
  const Eigen::VectorXd x = lu.solve(rhs);
  out.summary.max_relative_residual = (a * x - rhs).norm() / std::max(rhs.norm(), 1e-300);
  out.summary.solve_seconds = Seconds(t_solve);
  out.summary.body_panels = n_body;
  out.summary.strips = n_strips;
  out.summary.wake_rows = rows;
  out.mu = x.head(n_body);
  out.wake_mu = x.tail(n_strips);
  out.closing_residual.resize(n_strips);
  for (int k = 0; k < n_strips; ++k) {
    const PressureJumpRow& row = closing[static_cast<std::size_t>(k)];
    double r = row.constant + row.wake * out.wake_mu[k];
    for (const WeightedPanel& w : row.body) r += w.weight * out.mu[w.panel];
    out.closing_residual[k] = r;
  }

  // Surface velocity from differences of mu along the stencil chains.
  auto centre = [&](const ChainPoint& c) {
    const Vector3d& g = geometry[static_cast<std::size_t>(c.panel)].centroid;
    return c.mirrored ? MirrorY(g) : g;
  };
  // Derivative of mu along the chain prev - i - next; returns the direction (unit, tangent
  // plane of panel i) and the derivative, or false without neighbours.
  auto chain_derivative = [&](int i, ChainPoint prev, ChainPoint prev2, ChainPoint next,
                              ChainPoint next2, Vector3d* dir, double* deriv) {
    const Vector3d& n = geometry[static_cast<std::size_t>(i)].normal;
    const Vector3d ci = geometry[static_cast<std::size_t>(i)].centroid;
    const double f0 = out.mu[i];
    auto project = [&](const Vector3d& v) { return (v - v.dot(n) * n).normalized(); };
    if (prev.panel >= 0 && next.panel >= 0) {
      const double t1 = -(ci - centre(prev)).norm(), t2 = (centre(next) - ci).norm();
      *dir = project(centre(next) - centre(prev));
      *deriv = ThreePointDerivative(f0, t1, out.mu[prev.panel], true, t2, out.mu[next.panel]);
      return true;
    }
    if (next.panel >= 0) {
      const double t1 = (centre(next) - ci).norm();
      const bool has2 = next2.panel >= 0;
      const double t2 = has2 ? t1 + (centre(next2) - centre(next)).norm() : 0.0;
      *dir = project(centre(next) - ci);
      *deriv = ThreePointDerivative(f0, t1, out.mu[next.panel], has2, t2,
                                    has2 ? out.mu[next2.panel] : 0.0);
      return true;
    }
    if (prev.panel >= 0) {
      const double t1 = -(ci - centre(prev)).norm();
      const bool has2 = prev2.panel >= 0;
      const double t2 = has2 ? t1 - (centre(prev) - centre(prev2)).norm() : 0.0;
      *dir = project(ci - centre(prev));
      *deriv = ThreePointDerivative(f0, t1, out.mu[prev.panel], has2, t2,
                                    has2 ? out.mu[prev2.panel] : 0.0);
      return true;
    }
    return false;
  };
  const Vector3d v_inf(-U, 0.0, 0.0);
  out.surface_velocity.resize(static_cast<std::size_t>(n_body));
  out.pressure_coefficient.resize(n_body);
  const auto& st = surface.stencil;
  for (int i = 0; i < n_body; ++i) {
    const SurfaceStencil& s = st[static_cast<std::size_t>(i)];
    const Vector3d& n = geometry[static_cast<std::size_t>(i)].normal;
    Vector3d tangential = Vector3d::Zero();
    Vector3d e1, e2;
    double d1 = 0.0, d2 = 0.0;
    // Chordwise: prev2 / next2 continue the chain in the same direction.
    ChainPoint cp{s.chord_prev, false}, cn{s.chord_next, false};
    ChainPoint cp2, cn2;
    if (cp.panel < 0 && cn.panel >= 0) cn2 = {st[static_cast<std::size_t>(cn.panel)].chord_next, false};
    if (cn.panel < 0 && cp.panel >= 0) {
      // The previous panel's chain may turn around the nose; its own "prev" continues away
      // from i unless that is i itself.
      const SurfaceStencil& sp = st[static_cast<std::size_t>(cp.panel)];
      cp2 = {sp.chord_prev == i ? sp.chord_next : sp.chord_prev, false};
    }
    const bool has1 = s.has_gradient() && chain_derivative(i, cp, cp2, cn, cn2, &e1, &d1);
    // Spanwise.
    ChainPoint sp{s.span_prev, s.span_prev_mirrored}, sn{s.span_next, false};
    ChainPoint sp2, sn2;
    if (sp.panel < 0 && sn.panel >= 0) sn2 = {st[static_cast<std::size_t>(sn.panel)].span_next, false};
    if (sn.panel < 0 && sp.panel >= 0) {
      if (sp.mirrored) {
        sp2 = {st[static_cast<std::size_t>(sp.panel)].span_next, true};
      } else {
        const SurfaceStencil& q = st[static_cast<std::size_t>(sp.panel)];
        sp2 = {q.span_prev, q.span_prev_mirrored};
      }
    }
    const bool has2 = s.has_gradient() && chain_derivative(i, sp, sp2, sn, sn2, &e2, &d2);
    if (has1 && has2) {
      // g = x e1 + y e2 in the tangent plane with g.e1 = d1, g.e2 = d2.
      const double c12 = e1.dot(e2), det = 1.0 - c12 * c12;
      const double xa = (d1 - c12 * d2) / det, ya = (d2 - c12 * d1) / det;
      tangential = xa * e1 + ya * e2;
    } else if (has1) {
      tangential = d1 * e1;
    }
    // V = V_inf + grad phi, grad phi = (tangential gradient of mu) + n dphi/dn, dphi/dn = sigma:
    // the normal component n.V_inf + sigma vanishes (the body condition).
    const Vector3d v = v_inf + tangential + n * out.sigma[i];
    out.surface_velocity[static_cast<std::size_t>(i)] = v;
    out.pressure_coefficient[i] = 1.0 - v.squaredNorm() / (U * U);
  }
  // Forces over the full surface (the mirror half: normal (n_x, -n_y, n_z), same Cp).
  const double s_ref = surface.reference_area_m2 > 0.0 ? surface.reference_area_m2 : 1.0;
  Vector3d cf = Vector3d::Zero();
  for (int i = 0; i < n_body; ++i) {
    const mesh::PanelGeometry& g = geometry[static_cast<std::size_t>(i)];
    Vector3d contribution = -out.pressure_coefficient[i] * g.area * g.normal;
    if (mirror) contribution += -out.pressure_coefficient[i] * g.area * MirrorY(g.normal);
    cf += contribution;
  }
  out.force_coefficient = cf / s_ref;
  out.lift_coefficient_pressure = out.force_coefficient.z();
  out.lift_coefficient_circulation =
      CirculationLiftCoefficient(surface.strips, out.wake_mu, mirror, U, s_ref);
  return out;
}

}  // namespace seaway::lifting
