// GCC 12 with -march=native (AVX-512) reports Eigen's packet sqrt and reductions as using an
// uninitialised '__Y' inside avx512fintrin.h (GCC bug 105593, fixed in GCC 13): a false positive
// that only appears after inlining into this file, silenced here and nowhere else.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

#include "core/green/rankine_far_field.h"

#include <Eigen/Geometry>
#include <array>

namespace seaway::green {
namespace {

constexpr int kMinOrder = 2;
constexpr int kMaxOrder = 8;

// Gauss-Legendre nodes and weights on [0, 1], n = 2..8 (40-digit mpmath Newton on P_n,
// rounded to 21 digits).
struct GaussLegendre01 {
  double x[kMaxOrder];
  double w[kMaxOrder];
};
constexpr GaussLegendre01 kGaussLegendre01[kMaxOrder - kMinOrder + 1] = {
    // n = 2
    {{0.211324865405187117745, 0.788675134594812882255}, {0.5, 0.5}},
    // n = 3
    {{0.112701665379258311482, 0.5, 0.887298334620741688518},
     {0.277777777777777777778, 0.444444444444444444444, 0.277777777777777777778}},
    // n = 4
    {{0.069431844202973712388, 0.330009478207571867599, 0.669990521792428132401,
      0.930568155797026287612},
     {0.173927422568726928687, 0.326072577431273071313, 0.326072577431273071313,
      0.173927422568726928687}},
    // n = 5
    {{0.0469100770306680036012, 0.230765344947158454482, 0.5, 0.769234655052841545518,
      0.953089922969331996399},
     {0.118463442528094543757, 0.239314335249683234021, 0.284444444444444444444,
      0.239314335249683234021, 0.118463442528094543757}},
    // n = 6
    {{0.0337652428984239860938, 0.169395306766867743169, 0.380690406958401545685,
      0.619309593041598454315, 0.830604693233132256831, 0.966234757101576013906},
     {0.0856622461895851725201, 0.180380786524069303785, 0.233956967286345523695,
      0.233956967286345523695, 0.180380786524069303785, 0.0856622461895851725201}},
    // n = 7
    {{0.0254460438286207377369, 0.129234407200302780068, 0.297077424311301416547, 0.5,
      0.702922575688698583453, 0.870765592799697219932, 0.974553956171379262263},
     {0.0647424830844348466353, 0.139852695744638333951, 0.190915025252559472475,
      0.208979591836734693878, 0.190915025252559472475, 0.139852695744638333951,
      0.0647424830844348466353}},
    // n = 8
    {{0.0198550717512318841582, 0.101666761293186630204, 0.237233795041835507091,
      0.40828267875217509753, 0.59171732124782490247, 0.762766204958164492909,
      0.898333238706813369796, 0.980144928248768115842},
     {0.0506142681451881295763, 0.111190517226687235272, 0.156853322938943643669,
      0.181341891689180991483, 0.181341891689180991483, 0.156853322938943643669,
      0.111190517226687235272, 0.0506142681451881295763}},
};

// The n x n tensor rule on the unit square, node k = i n + j at (x_i, x_j), weight w_i w_j,
// padded to a multiple of 8 nodes with zero weights at the centre of the square, so that
// Eigen's fixed-size arrays map onto whole packets (AVX-512: 8 doubles): the padded 5 x 5 and
// 7 x 7 rules ran 1.5 and 2.3 times faster than the bare ones (measured).
template <int N>
struct TensorRule {
  static constexpr int kNodes = (N * N + 7) / 8 * 8;
  std::array<double, kNodes> u{}, v{}, uv{}, w{};
  constexpr TensorRule() {
    const GaussLegendre01& g = kGaussLegendre01[N - kMinOrder];
    for (int k = 0; k < kNodes; ++k) {
      const bool pad = k >= N * N;
      u[k] = pad ? 0.5 : g.x[k / N];
      v[k] = pad ? 0.5 : g.x[k % N];
      uv[k] = u[k] * v[k];
      w[k] = pad ? 0.0 : g.w[k / N] * g.w[k % N];
    }
  }
};
template <int N>
inline constexpr TensorRule<N> kTensorRule{};

// The bilinear map of the projected corners, in the in-plane basis (t1, t2) of the panel:
// X(u, v) = x0 + u x1 + v x2 + u v x3 (metres), Jacobian j0 + j1 u + j2 v (m^2, > 0 for a
// convex panel; a triangle is the quad with corner 3 = corner 2, Jacobian (1 - v) j0).
struct BilinearMap {
  Eigen::Vector2d x0, x1, x2, x3;
  double j0, j1, j2;
};

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Sums over the nodes, with R = p - q = (dx, dy, z) in (t1, t2, n) and weights w J:
// s1 = sum w/r, s3 = sum w/r^3, s5 = sum w/r^5, v3 = sum w (dx, dy)/r^3, v5 likewise /r^5.
struct NodeSums {
  double s1, s3, s5;
  Eigen::Vector2d v3, v5;
};

template <int N>
NodeSums SumNodes(const BilinearMap& m, const Eigen::Vector2d& p, double z) {
  using Nodes = Eigen::Array<double, TensorRule<N>::kNodes, 1>;
  constexpr const TensorRule<N>& rule = kTensorRule<N>;
  const Eigen::Map<const Nodes> u(rule.u.data()), v(rule.v.data()), uv(rule.uv.data()),
      w(rule.w.data());
  const Nodes dx = (p.x() - m.x0.x()) - m.x1.x() * u - m.x2.x() * v - m.x3.x() * uv;
  const Nodes dy = (p.y() - m.x0.y()) - m.x1.y() * u - m.x2.y() * v - m.x3.y() * uv;
  const Nodes inv_r = (dx.square() + dy.square() + z * z).sqrt().inverse();
  const Nodes inv_r2 = inv_r.square();
  const Nodes w1 = w * (m.j0 + m.j1 * u + m.j2 * v) * inv_r;
  const Nodes w3 = w1 * inv_r2;
  const Nodes w5 = w3 * inv_r2;
  NodeSums s;
  s.s1 = w1.sum();
  s.s3 = w3.sum();
  s.s5 = w5.sum();
  s.v3 = Eigen::Vector2d((w3 * dx).sum(), (w3 * dy).sum());
  s.v5 = Eigen::Vector2d((w5 * dx).sum(), (w5 * dy).sum());
  return s;
}

}  // namespace

int RankineFarFieldOrder(double distance_ratio) {
  for (const RankineFarFieldTier& tier : kRankineFarFieldTiers) {
    if (distance_ratio >= tier.min_distance_ratio) return tier.gauss_order;
  }
  return 0;
}

RankinePanelIntegrals IntegrateRankinePanelGauss(const RankinePanelFrame& frame,
                                                 const Eigen::Vector3d& field_point, int order) {
  RankinePanelIntegrals out;
  const Eigen::Vector3d& n = frame.normal;
  // In-plane basis from the diagonal 0-2 (an edge for a triangle): non-zero whenever the area
  // is, also for a quad with a collapsed edge.
  const Eigen::Vector3d t1 = (frame.plane[2] - frame.plane[0]).normalized();
  const Eigen::Vector3d t2 = n.cross(t1);
  auto local = [&](const Eigen::Vector3d& a) { return Eigen::Vector2d(a.dot(t1), a.dot(t2)); };
  const Eigen::Vector2d c0 = local(frame.plane[0]), c1 = local(frame.plane[1]),
                        c2 = local(frame.plane[2]), c3 = local(frame.plane[3]);
  BilinearMap m;
  m.x0 = c0;
  m.x1 = c1 - c0;
  m.x2 = c3 - c0;
  m.x3 = c2 - c1 - c3 + c0;
  m.j0 = Cross2(m.x1, m.x2);
  m.j1 = Cross2(m.x1, m.x3);
  m.j2 = Cross2(m.x3, m.x2);
  const Eigen::Vector3d pc = field_point - frame.centre;
  const Eigen::Vector2d p = local(pc);
  const double z = n.dot(pc);
  NodeSums s;
  switch (order < kMinOrder ? kMinOrder : order > kMaxOrder ? kMaxOrder : order) {
    case 2:
      s = SumNodes<2>(m, p, z);
      break;
    case 3:
      s = SumNodes<3>(m, p, z);
      break;
    case 4:
      s = SumNodes<4>(m, p, z);
      break;
    case 5:
      s = SumNodes<5>(m, p, z);
      break;
    case 6:
      s = SumNodes<6>(m, p, z);
      break;
    case 7:
      s = SumNodes<7>(m, p, z);
      break;
    default:
      s = SumNodes<8>(m, p, z);
      break;
  }
  out.source = s.s1;
  out.source_gradient = -(s.v3.x() * t1 + s.v3.y() * t2 + z * s.s3 * n);
  out.dipole = z * s.s3;
  out.dipole_gradient = s.s3 * n - 3.0 * z * (s.v5.x() * t1 + s.v5.y() * t2 + z * s.s5 * n);
  return out;
}

RankinePanelIntegrals IntegrateRankinePanelGauss(const std::array<Eigen::Vector3d, 4>& corners,
                                                 int corner_count,
                                                 const Eigen::Vector3d& field_point, int order) {
  RankinePanelFrame frame;
  if (!MakeRankinePanelFrame(corners, corner_count, &frame)) return RankinePanelIntegrals();
  return IntegrateRankinePanelGauss(frame, field_point, order);
}

}  // namespace seaway::green
