#pragma once
// The forward-speed waterline line integral of the source-doublet (Morino) formulation in the
// STEADY state (docs/theory.md 9.2; the source formulation's counterpart is
// core/bem/waterline_table.h, derived in docs/theory.md section 4).
//
// From the exterior Green identity with the transient Green function, with the collocation
// point inside the body (Morino: left-hand side 0), the line term is
//   + (1/4 pi) (U/g) int_0^t dtau oint_Gamma [ -2 G^F phi_tau + U G^F phi_x + U phi dG^F/dx_p ] N_1 dl
// (D/dtau at a fixed earth point integrated by parts along the ship-fixed waterline, G^F = 0
// at zero lag, dG^F/dx_q = -dG^F/dx_p; phi_tau at a fixed ship point). In the steady state
// phi_tau = 0: the steady Neumann-Kelvin potential formulation's
//   (U^2/g) (1/4 pi) oint (G phi_x + phi dG/dx_p) N_1 dl,   G = dt sum_m c_m G^F(t_m),
// whose n_1 sigma part of phi_x is the source formulation's term (U^2/g) n_1 N_1 sigma G^F.
//
// Discretisation. The waterline Gamma = the body panels' edges on z = 0
// (bem::FindWaterlineSegments; a dry transom's face is not in the body, so the contour ends at
// the transom's corners), chained end to start. Per segment w of panel j(w): phi = mu_j,
// phi_x = (grad mu)_x of panel j (SurfaceGradient) + n_1 sigma_j. With the waterline's unit
// tangent t and normal N in the waterplane (e_x = t_x t + N_1 N; N from panel j's normal, the
// horizontal part of the surface normal being normal to the smooth surface's waterline: the
// polyline's own direction zig-zags where the hydrodynamic clip snapped vertices onto z = 0,
// which made the PHF's pitch moment at 35 kn jump by 7 MN m between attitudes 0.02 deg apart):
//   phi dG/dx_p = phi t_x dG/ds_p + phi N_1 dG/dnu_p.
// The normal part is integrated per segment. The tangential part is NOT: its segment integral
// is exactly -[G(end) - G(start)], point values of a kernel that grows like 1/depth at the
// waterline (the high-wavenumber part of G^F is 2/r'), so with phi constant per segment the
// jumps of phi N_1 t_x between segments meet a 1/depth kernel at every node: measured on the
// classic Wigley at Fn 0.4, heave force -13.85 N on 100 panels but -113.9 N on 396 (the source
// route -15.80 / -16.07 N). It is integrated by parts along Gamma instead, as for a continuous
// phi: sum_w f_w [G(end) - G(start)] = sum_nodes (f_a - f_b) G(node) + f_last G(end_last) -
// f_first G(start_first), f = phi N_1 t_x, with G(node) taken as the mean of the line
// integrals of the node's two segments (G(end) of a chain's end segment as its own mean).
// A sharp corner of the waterline (a wedge bow) makes f jump there, and its term is
// regularised the same way (one segment's length). The lag sums use SolveSteady's weights
// c_m (lifting::SteadyLagWeights), direct + image for the symmetric class of a half mesh
// (about_y0; the image segment carries the same phi, phi_x).
//
// Not in the time-domain march, the harmonic solve or the radiation: steady state only.
// Units: the matrix and vector below are in the body equations' units (m^2/s per m^2/s of mu,
// m^2/s).

#include <Eigen/Core>
#include <vector>

#include "absl/status/statusor.h"
#include "core/bem/waterline_table.h"
#include "core/lifting/surface_gradient.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::lifting {

struct MorinoWaterlineOptions {
  double speed_m_s = 1.0;     // U, (0, 100]
  double time_step_s = 0.05;  // dt, (0, 100]
  int lags = 100;             // K, [1, 100000]
  double gravity_m_s2 = 9.81; // (0, 100]
  double tolerance = 1e-5;    // of each line integral (green::TransientSegmentOptions), [1e-12, 0.1]
  int threads = 0;            // 0 = hardware concurrency, [0, 1024]
};

class MorinoWaterlineTerm {
 public:
  // body: the Morino body (collocation at its centroids, all below z = 0). A body without
  // waterline edges gives an empty term (segments() == 0). Errors: InvalidArgument for options
  // out of range; those of bem::FindWaterlineSegments.
  static absl::StatusOr<MorinoWaterlineTerm> Build(const mesh::PanelMesh& body,
                                                   const MorinoWaterlineOptions& options);

  int segments() const { return static_cast<int>(segments_.size()); }
  const std::vector<bem::WaterlineSegment>& segment_list() const { return segments_; }

  // With lag weights c_m (index m = 1..K; size K + 1, index 0 unused; they must be those of
  // the solve the term joins, with this term's dt and K, e.g. SteadyLagWeights): the N x N
  // matrix that multiplies mu in the body rows (added to SolveSteady's matrix), and the
  // N-vector of the sigma part (subtracted from its right-hand side). InvalidArgument for
  // weights of another size or sigma not of N finite values.
  absl::StatusOr<Eigen::MatrixXd> SteadyDoubletMatrix(const std::vector<double>& lag_weights) const;
  absl::StatusOr<Eigen::VectorXd> SteadySourceTerm(const std::vector<double>& lag_weights,
                                                   const Eigen::VectorXd& sigma) const;
  // Chain ends of the waterline (2 per open chain: the transom's corners or a half mesh's
  // centreline; 0 for a closed one). More than expected means segments whose ends do not meet
  // (a mesh with duplicated vertices), each end then taking the regularised end term.
  int chain_ends() const;

 private:
  int n_ = 0, lags_ = 0;
  double speed_ = 0.0, dt_ = 0.0, gravity_ = 9.81;
  std::vector<bem::WaterlineSegment> segments_;
  std::vector<std::vector<GradientTerm>> gradient_;  // per segment: the gradient of mu, panel j(w)
  std::vector<int> next_, previous_;                 // chain along Gamma, -1 at an end
  // Per segment: the waterline's unit normal N in the waterplane from the panel's normal, and
  // the tangent's x-component t_x (t = (N_2, -N_1) along the segment's direction).
  std::vector<Eigen::Vector2d> normal_;
  std::vector<double> tangent_x_;
  // [m] N x W, m = 1..K (index 0 empty): int_w G^F dl, and int_w N . grad_p G^F dl (1/s, 1/(m s)).
  std::vector<Eigen::MatrixXd> potential_, normal_gradient_;

  absl::Status CheckWeights(const std::vector<double>& c) const;
  // The lag sum dt sum_m c_m X^m (N x W).
  Eigen::MatrixXd LagSum(const std::vector<Eigen::MatrixXd>& x, const std::vector<double>& c) const;
};

}  // namespace seaway::lifting
