#pragma once
// The tangential gradient of a panel-constant surface function (a doublet strength, which in
// Morino's formulation is the surface potential) on a general panel mesh, for the pressure
// -rho (d/dt - U d/dx) phi on every panel (unsteady_lifting.h).
//
// Rule: per panel i, a least-squares plane through the values of its edge neighbours (panels
// sharing a side, whose normal is within 60 deg of panel i's: across a knuckle such as a chine
// or the transom edge the neighbour belongs to another face), in the tangent plane of panel i:
//   minimise sum_j (f_j - f_i - g . P (c_j - c_i))^2 / |c_j - c_i|^2 over g in the tangent plane,
// P the projection on the plane, c the centroids. With y symmetry (about_y0) a side on y = 0
// has the panel's own mirror image as neighbour, carrying f_i times the class sign (+1 for the
// symmetric class). Exact for a linear function on a flat neighbourhood; first order on a curved
// one. A panel with fewer than two usable neighbours gets the gradient along its one neighbour
// (or zero without any); Count() reports how many panels were so reduced.
// Result as sparse weights: grad f (panel i) = sum_k weight_k f_{panel_k}, weights 3-vectors
// (1/m).

#include <Eigen/Core>
#include <vector>

#include "core/mesh/panel_mesh.h"

namespace seaway::lifting {

struct GradientTerm {
  int panel = 0;
  Eigen::Vector3d weight = Eigen::Vector3d::Zero();  // 1/m
};

class SurfaceGradient {
 public:
  // class_sign: +1 (symmetric) or -1 (antisymmetric) for the mirror neighbours of a half mesh.
  SurfaceGradient(const mesh::PanelMesh& mesh, double class_sign = 1.0);

  // Gradient of f (one value per panel) on panel i, 1/m times f's unit.
  Eigen::Vector3d Apply(int panel, const Eigen::VectorXd& f) const;
  const std::vector<GradientTerm>& terms(int panel) const {
    return terms_[static_cast<std::size_t>(panel)];
  }
  int reduced_panels() const { return reduced_; }  // panels with fewer than two neighbours

 private:
  std::vector<std::vector<GradientTerm>> terms_;
  int reduced_ = 0;
};

}  // namespace seaway::lifting
