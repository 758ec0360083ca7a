#pragma once
// Assembles a PanelMesh from panels given by their corner coordinates, as parametric hull
// generators produce them: corners that coincide (within a tolerance) become one vertex,
// quadrilaterals with a repeated corner become triangles, and panels that collapse to a line
// or a point are dropped.

#include <Eigen/Core>
#include <vector>

#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

class MeshBuilder {
 public:
  // weld_tolerance: metres; corners closer than this are one vertex.
  explicit MeshBuilder(double weld_tolerance) : weld_tolerance_(weld_tolerance) {}

  // Corners in order counter-clockwise seen from the fluid (normal into the fluid).
  void AddQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
               const Eigen::Vector3d& d, PanelTag tag = PanelTag::kHull);
  void AddTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   PanelTag tag = PanelTag::kHull);
  // Adds a structured grid: rows i = 0..ni-1, columns j = 0..nj-1 of points, one quad per
  // cell with corners (i,j), (i+1,j), (i+1,j+1), (i,j+1); `flip` reverses the corner order.
  void AddGrid(const std::vector<std::vector<Eigen::Vector3d>>& points, bool flip,
               PanelTag tag = PanelTag::kHull);
  // Marks the segment a-b as part of the transom edge (resolved to vertices at Build time).
  void AddTransomEdge(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

  PanelMesh Build(MeshSymmetry symmetry) const;

 private:
  double weld_tolerance_;
  std::vector<Eigen::Vector3d> corners_;
  std::vector<Panel> panels_;
  std::vector<Edge> transom_;
};

}  // namespace seaway::mesh
