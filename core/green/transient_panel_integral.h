#pragma once
// Panel integrals of the transient (memory) kernel G^F (transient_green_function.h) over one
// flat constant-strength source panel S_j, for the memory tables (docs/formulation.md section
// 3, ../shared/docs/green-function-notes.md sections 6-7).
//
// Quantities, for a field point p, a source point q on S_j, a lag t > 0 and a horizontal offset
// d = (dx, dy) added by the caller (forward speed: d = (U t, 0)):
//   R = |(x_p - x_q + dx, y_p - y_q + dy)|,  Z = z_p + z_q,  r' = sqrt(R^2 + Z^2) (the distance
//   from p to the image of q, shifted by -d),
//   potential    int G^F dS_q                                           [m/s]
//   gradient     int grad_p G^F dS_q,  grad_p G^F = G_R (x_p - x_q + dx, y_p - y_q + dy, 0)/R
//                + G_Z e_z (G_R term 0 at R = 0)                         [1/s]
//   potential_t  int dG^F/dt dS_q                                       [m/s^2]
//   gradient_t   int d/dt grad_p G^F dS_q (G_Rt, G_Zt in place of G_R, G_Z)   [1/s^2]
// Lengths in metres (ship axes, z up, fluid z <= 0; the panel may touch z = 0), t in s, g in
// m/s^2. t <= 0 returns zeros (G^F vanishes before the impulse).
//
// ERROR SCALE. The kernel oscillates in t, so at a zero crossing both |int f dS| and int |f| dS
// are near zero while a rule's error is not (it scales with the oscillation's amplitude): the
// centroid rule showed 1e-5 of int |f| dS there, 2e-7 of the amplitude. The scale of each
// output f is therefore the integral over the panel of the envelope of its oscillation in t,
//   E_f = sqrt(f^2 + (f_t / omega)^2),   omega = max(g t R / (2 r'^2), 1 / t),
// omega being the local angular frequency of the kernel (the t-derivative of its phase
// g t^2 R / (4 r'^2)), floored at 1/t where it does not oscillate; for gradient_t, which has no
// second t-derivative here, E = sqrt(|grad G_t|^2 + omega^2 |grad G|^2); vector outputs use
// vector norms. E_f >= |f| pointwise, so scale >= int |f| dS >= |int f dS|, and for
// A sin(omega t + phi) it is A whatever the phase. IntegrateTransientPanelComposite returns it.
// The tolerance is relative to this scale. (It is the quadrature error for the kernel as
// implemented; the kernel's own accuracy is in transient_green_function.h.)
//
// THE BOUND ON THE KERNEL'S VARIATION OVER A PANEL. From the large-time form (notes section 3)
// F = F_alg + F_wave, F_wave ~ sqrt(2) beta s^(-1/2) e^(-mu beta^2/4) cos(s beta^2/4 + ...),
// and in dimensional variables the wave factor is exp(-g t^2 / (4 w)) with w = |Z| + i R:
// its imaginary part is the phase s beta^2/4 = g t^2 R / (4 r'^2), its real part the damping
// mu beta^2/4 = |Z| g t^2 / (4 r'^2), and |w| = r'. Moving q by a unit step in any direction
// changes w by at most 1 (|Z| moves with z_q, R with x_q, y_q, each at most at unit rate), so
//   |grad_q (g t^2 / (4 w))| <= kappa = g t^2 / (4 r'^2)     [rad/m]
// bounds both the local wavenumber of the phase and the rate of change of the damping. Over a
// (sub-)panel of diameter h (longest corner-to-corner distance) this gives the phase count
//   theta = h g t^2 / (4 r'_min^2)   [rad],
// and the prefactors (sqrt(g / r'^3), the r'^(-3/2) to r'^(-3) geometric factors of the four
// outputs, and F_alg, a series in 1/beta^2 with P_n(mu)) vary on the length r':
//   rho = h / r'_min.
// (kappa r' = beta^2/4, so for beta <~ 2 the geometric term dominates.) r'_min is the exact
// distance from p to the image panel (corners (x - dx, y - dy, -z)); r'_max, |Z|_min follow
// from its corners. Damping credit: the wave part is e^(-D) below its undamped size, D >=
// D_min = |Z|_min g t^2 / (4 r'_max^2) on the panel; relative to the non-oscillatory part of
// the worst output (gradient_t: F_Z_beta ~ 480/beta^6 algebraic vs ~ beta^4/8 e^(-D) wave)
// its weight is W = min(1, beta^10 e^(-D_min)), beta = t sqrt(g / r'_min) floored at 4 (W = 1
// where the kernel is not yet in its large-time form). The error of an n x n rule on the wave
// part scales as W (theta / theta_n)^(2n), so W enters the rate as W^(1/(2n)). The power 10 is
// measured too: with beta^4 the damping credit admitted failing cases, with beta^10 none (the
// same set of failures as with no credit at all).
//
// THE RULE. A (sub-)panel takes the lowest n in 1..8 with
//   rate_n = rho / rho_n + W^(1/(2n)) theta / theta_n <= 1      (the two errors add)
// where n = 1 is the centroid rule (area x kernel at the area centroid: exact for linear
// integrands, error ~ (h / r')^2) and n >= 2 the n x n Gauss-Legendre rule on the panel's
// bilinear map (a triangle as the collapsed quad, corner 3 = corner 2). If even n = 8 fails, the
// panel is split into four (quads: the bilinear sub-squares; triangles: the midpoint split) and
// each child chooses again, the child with the largest rate_8 first, until every leaf has a rule
// or TransientPanelOptions::max_subpanels leaves exist; then the remaining ones take 8 x 8 and
// summary.capped is set (an unconverged integral is reported, never hidden). A cheap bounding
// sphere test takes the centroid rule at once far away. Thresholds at tolerance 1e-6:
//   n                 1       2      3     4     5     6     7     8
//   rho_n (h/r')    1.8e-3  0.015  0.13  0.38  0.65  0.90  1.20  1.40
//   theta_n (rad)   3.3e-3  0.20   1.0   2.5   4.0   7.0   10    14
// i.e. in a smooth kernel the centroid rule from r' > 550 h, 2 x 2 from 67 h, 3 x 3 from 7.7 h,
// 4 x 4 from 2.6 h, ..., 8 x 8 down to 0.7 h. They are the measured limits (worst over quads
// and triangles; 10000 random configurations of the sweep below, a training set separate from
// the validation sets) at which every n x n error stays below 5e-7, a factor 2 under the
// target. Other tolerances scale both by (tol / 1e-6)^(1/k), k = 2n + 1 for looser and
// max(2n - 1, 2) for tighter ones (errors go as rate^(2n) on quads, rate^(2n-1) on collapsed
// triangles: the exponent is taken on the safe side each way).
//
// MEASURED ERROR (max over the four outputs, relative to the envelope scale, against 16 x 16
// Gauss on m x m parameter squares, m = 4, 8, .. 64, accepted when m and m/2 agree to 1e-11;
// tests/verification/transient_panel_integral_test.cc prints the full map). Sweep: h 0.05-2 m,
// five shapes (square, skewed, triangle, aspect 5, trapezoid) in three orientations, field
// point 0.5 h to 50 h from the centroid, panel top at z = 0 down to 5 m, field point 1e-3 h
// below z = 0 to 5 m deep, t 0.05-20 s, g = 9.81, half the cases at U = 0-10 m/s; 40 % of them
// near-surface pairs (panel top and field point within 0.05 h of z = 0). At tolerance 1e-6,
// worst error over the uncapped cases, by depth class and speed (test, 1200 cases):
//   deep U = 0  3.0e-9    deep U > 0  1.5e-7    shallow U = 0  2.3e-7   shallow U > 0  1.4e-7
//   near-surface U = 0  3.2e-7              near-surface U > 0  1.1e-7
// and over 9000 further cases (two scratch sweeps) worst 7.8e-7, none above 1e-6. Tolerance
// 1e-4: worst 2.4e-5 (3000 cases); 1e-8: worst 8.6e-9 (3000 cases). The centroid rule's error
// falls as (h / r')^2 (measured orders 1.96-2.00 from r'/h = 25 to 200).
//
// WHERE IT IS WEAK: near-surface pairs at large t. There the kernel is ~ sqrt(2) g t / R^2
// sin(g t^2 / (4R)) and theta reaches 1e3-1e5 rad over the panel; the damping by |z_p| is the
// only relief. 1.7 % of the sweep hit the default cap of 256 sub-panels, all near-surface or
// shallow pairs at r'_min < 10 h (mostly < 3 h), nearly all at U = 0 (in the test sweep: all
// near-surface, U = 0, t > 2 s); there the result is whatever 8 x 8 on the last leaves gives,
// and summary.capped says so. With forward speed the pair separates (R ~ U t) and the cost
// stays small.
//
// COST (point-kernel evaluations per call; bench/transient_panel_integral_bench.cc for ns):
// test sweep at 1e-6, mean (max): deep 8-11 (36), shallow U > 0 30 (2885), shallow U = 0 136
// (5033), near-surface U > 0 30 (3317), near-surface U = 0 1676 (16384, capped ones included).
// Memory tables of the 796-panel PHF at dt = 0.05 s, lags 1..100: mean 19 evaluations per call
// at U = 0 and 10 at Fn 0.6 (99 % one Gauss rule, 1 % subdivided; no pair of a 55 m hull is
// far enough apart for the centroid rule at 1e-6). On the (shared, loaded) 2-core test
// machine: about 125-145 ns per kernel evaluation, 0.2 us per centroid call, 1.3 us per 3 x 3,
// 4.5 us per 6 x 6, 58 us near the surface at t = 5 s, 2 ms when capped at t = 20 s.
//
// Allocation-free and thread-safe: no state but the Gauss-Legendre table (built once, under a
// function-local static) and a thread_local cache of the rescaled thresholds; the work array of
// the subdivision lives on the stack (kTransientPanelSubpanelCapacity x 112 bytes = 57 KB).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "absl/status/status.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::green {

// Largest n of the n x n Gauss rule on one (sub-)panel; a sub-panel that would need more is
// split into four.
inline constexpr int kTransientPanelMaxOrder = 8;
// Hard ceiling on TransientPanelOptions::max_subpanels (the fixed work array of the rule).
inline constexpr int kTransientPanelSubpanelCapacity = 512;

struct TransientPanelOptions {
  // Target error of every output, relative to its envelope scale (header comment), in
  // [1e-12, 0.1]. The thresholds are measured at 1e-6 and rescaled for other values.
  double tolerance = 1e-6;
  // Cap on the number of sub-panels (leaves) of the adaptive subdivision: at most
  // max_subpanels x 64 kernel evaluations per call.
  int max_subpanels = 256;
  absl::Status Validate() const;
};

// The four integrals over the panel, for unit source density, q on S_j, lag t:
struct TransientPanelIntegrals {
  double potential = 0.0;                                // int G^F dS_q,               m/s
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();    // int grad_p G^F dS_q,        1/s
  double potential_t = 0.0;                              // int dG^F/dt dS_q,           m/s^2
  Eigen::Vector3d gradient_t = Eigen::Vector3d::Zero();  // int d/dt grad_p G^F dS_q,   1/s^2
};

// Error scales of the four integrals (header comment): the integral over the panel of the
// envelope of each integrand's oscillation in t, same units as the integrals.
struct TransientPanelNorms {
  double potential = 0.0;
  double gradient = 0.0;
  double potential_t = 0.0;
  double gradient_t = 0.0;
};

enum class TransientPanelRule : std::uint8_t {
  kNone = 0,        // t <= 0, degenerate panel or bad input: all zeros, no evaluation
  kCentroid = 1,    // area x kernel at the area centroid
  kGauss = 2,       // one n x n rule (2 <= n <= 8) on the whole panel
  kSubdivided = 3,  // adaptive subdivision into sub-panels, each with its own rule
};

struct TransientPanelSummary {
  TransientPanelRule rule = TransientPanelRule::kNone;
  int kernel_evaluations = 0;  // calls of EvaluateTransientGreenFunction
  int subpanels = 0;           // leaves integrated (1 unless subdivided)
  int max_order = 0;           // largest n used on a leaf (1 = centroid)
  // The subdivision cap (max_subpanels) was hit: some sub-panels that asked to be split were
  // integrated by the 8 x 8 rule instead, so the result may miss the tolerance.
  bool capped = false;
};

struct TransientPanelResult {
  TransientPanelIntegrals integrals;
  TransientPanelSummary summary;
};

// One source panel prepared once (geometry only): corners projected on the mean plane as in
// rankine_panel_frame.h, metres, the input frame (ship axes, z up, z <= 0 in the fluid).
struct TransientPanel {
  int corner_count = 0;                    // 3 or 4; 0 = degenerate (zero area)
  std::array<Eigen::Vector3d, 4> corners;  // projected corners; corners[3] = corners[2] for 3
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // unit, as rankine_panel.h
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // area centroid, m
  double area = 0.0;                                   // m^2
  double diameter = 0.0;                               // longest corner-to-corner distance, m
  double radius = 0.0;                                 // max |corner - centroid|, m
  double z_top = 0.0;                                  // highest corner z, m
};

// Prepares the panel from the first corner_count (3, anything else = 4) corners, ordered as in
// rankine_panel.h. Returns false (and corner_count = 0) for a panel of zero area.
bool MakeTransientPanel(const std::array<Eigen::Vector3d, 4>& corners, int corner_count,
                        TransientPanel* panel);

// The adaptive rule. field_point p: metres, same frame. offset d = (dx, dy), metres, added to
// the horizontal separation: the kernel is evaluated at R = |(x_p - x_q + dx, y_p - y_q + dy)|,
// Z = z_p + z_q (forward speed: d = (U t, 0), docs/formulation.md section 3). t: lag, s
// (t <= 0 gives zeros, rule kNone). g: gravity, m/s^2 (> 0).
TransientPanelResult IntegrateTransientPanel(const TransientPanel& panel,
                                             const Eigen::Vector3d& field_point,
                                             const Eigen::Vector2d& offset, double t, double g,
                                             const TransientPanelOptions& options = {});

TransientPanelResult IntegrateTransientPanel(const std::array<Eigen::Vector3d, 4>& corners,
                                             int corner_count, const Eigen::Vector3d& field_point,
                                             const Eigen::Vector2d& offset, double t, double g,
                                             const TransientPanelOptions& options = {});

// Panel `panel` of `mesh` (its stored corners; symmetry images are not included).
TransientPanelResult IntegrateTransientPanel(const mesh::PanelMesh& mesh, int panel,
                                             const Eigen::Vector3d& field_point,
                                             const Eigen::Vector2d& offset, double t, double g,
                                             const TransientPanelOptions& options = {});

// A fixed composite rule, for references, tests and benchmarks: the panel's bilinear map
// (a triangle as the quad with corner 3 = corner 2) cut into subdivisions x subdivisions equal
// parameter squares, each integrated by the order x order Gauss-Legendre rule (order clamped
// to 1..32). If norms is not null it receives the envelope scales by the same rule.
TransientPanelIntegrals IntegrateTransientPanelComposite(const TransientPanel& panel,
                                                         const Eigen::Vector3d& field_point,
                                                         const Eigen::Vector2d& offset, double t,
                                                         double g, int order, int subdivisions,
                                                         TransientPanelNorms* norms = nullptr);

// A single rule on the whole panel, no subdivision: order 1 = the centroid rule (area x kernel
// at the area centroid), order >= 2 = the order x order Gauss rule (clamped to 32). For the
// measurement of the thresholds.
TransientPanelIntegrals IntegrateTransientPanelFixed(const TransientPanel& panel,
                                                     const Eigen::Vector3d& field_point,
                                                     const Eigen::Vector2d& offset, double t,
                                                     double g, int order);

}  // namespace seaway::green
