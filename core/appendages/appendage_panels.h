#pragma once
// A picture of the transom appendages for export (VTK): each one as a flat quad panel tagged
// mesh::PanelTag::kAppendage, added to a copy of the hull's mesh. A trim flap: its chord aft of
// the transom edge, turned down by its deflection, over its span centred on y = 0; an
// interceptor: its blade, vertical, from the edge down by its height; a hydrofoil: its panelled
// surface (hydrofoil.h) at attitude zero. For a half mesh (y >= 0) only the half y >= 0 is
// drawn. Not for hydrodynamics: the panels have no flow meaning.

#include "core/appendages/appendage_set.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::appendages {

mesh::PanelMesh WithAppendagePanels(const mesh::PanelMesh& hull, const AppendageSet& set);

}  // namespace seaway::appendages
