#pragma once
// Renders hulls for people (aligned tables) and for machines (JSON objects with stable keys:
// id, name, panels, volume_m3, wetted_area_m2, lcb_m, vcb_m, waterplane_area_m2, gm_t_m,
// gm_l_m, restoring (6 x 6, SI), and more; see docs/client.md).

#include <string>
#include <vector>

#include "client/json_writer.h"
#include "seaway/v1/hull.pb.h"

namespace seaway::client {

// One hull in full: identity, main dimensions, hydrostatics, restoring matrix.
std::string FormatHullDetails(const v1::Hull& hull);
// One line per hull.
std::string FormatHullTable(const std::vector<v1::Hull>& hulls);
// The hull as one JSON object written into `json`.
void WriteHullJson(const v1::Hull& hull, JsonWriter& json);

}  // namespace seaway::client
