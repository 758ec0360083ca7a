#pragma once
// A closed rectangular box with its deck, built panel by panel: the test body of the clipping
// tests (tests/unit/clip_test.cc, tests/verification/clip_hydrostatics_test.cc), whose
// hydrostatics at any attitude have exact references.

#include <Eigen/Core>
#include <algorithm>

#include "core/mesh/mesh_builder.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::test_support {

// Metres; panel counts over the full length, beam and depth (draft + freeboard).
struct DeckedBoxSpec {
  double length = 10.0, beam = 4.0, draft = 1.5, freeboard = 1.0;
  int nx = 8, ny = 4, nz = 5;
  bool half = false;     // y >= 0 only (ny / 2 panels across), flagged about_y0
  bool transom = false;  // stern face tagged kTransom, its port corner and bottom edge marked
};

// Adds nu x nv quads with corners origin + (i/nu) u + (j/nv) v; the normal is along u x v.
inline void AddFace(mesh::MeshBuilder& builder, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& u, const Eigen::Vector3d& v, int nu, int nv,
                    mesh::PanelTag tag = mesh::PanelTag::kHull) {
  auto at = [&](int i, int j) {
    return Eigen::Vector3d(origin + (static_cast<double>(i) / nu) * u +
                           (static_cast<double>(j) / nv) * v);
  };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      builder.AddQuad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), tag);
    }
  }
}

// The box from z = -draft to z = +freeboard (deck included), normals out, centred on the
// origin in x and y. With `transom`, the stern face is tagged kTransom and its port vertical
// corner and bottom edge are marked as transom edge (segments of the panel edges).
inline mesh::PanelMesh MakeDeckedBox(const DeckedBoxSpec& s) {
  using mesh::PanelTag;
  const double L = s.length, b = 0.5 * s.beam, T = s.draft, H = s.draft + s.freeboard;
  const double y0 = s.half ? 0.0 : -b;
  const double width = b - y0;
  const int ny = s.half ? std::max(1, s.ny / 2) : s.ny;
  mesh::MeshBuilder builder(1e-9 * L);
  const Eigen::Vector3d ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  AddFace(builder, {-L / 2, b, -T}, H * ez, L * ex, s.nz, s.nx);                // port side, +y
  if (!s.half) AddFace(builder, {-L / 2, -b, -T}, L * ex, H * ez, s.nx, s.nz);  // starboard, -y
  AddFace(builder, {-L / 2, y0, -T}, width * ey, L * ex, ny, s.nx);             // bottom, -z
  AddFace(builder, {-L / 2, y0, s.freeboard}, L * ex, width * ey, s.nx, ny);    // deck, +z
  AddFace(builder, {L / 2, y0, -T}, width * ey, H * ez, ny, s.nz);              // bow, +x
  AddFace(builder, {-L / 2, y0, -T}, H * ez, width * ey, s.nz, ny,
          s.transom ? PanelTag::kTransom : PanelTag::kHull);  // stern, -x
  if (s.transom) {
    for (int k = 0; k < s.nz; ++k) {
      builder.AddTransomEdge({-L / 2, b, -T + H * k / s.nz}, {-L / 2, b, -T + H * (k + 1) / s.nz});
    }
    for (int j = 0; j < ny; ++j) {
      builder.AddTransomEdge({-L / 2, y0 + width * j / ny, -T},
                             {-L / 2, y0 + width * (j + 1) / ny, -T});
    }
  }
  return builder.Build(mesh::MeshSymmetry{false, s.half});
}

}  // namespace seaway::test_support
