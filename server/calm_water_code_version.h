#pragma once
// The version of the code that computes a calm-water attitude (core/motion/calm_water.* and how
// the server calls it). It is part of every calm-water key (calm_water_request.h), so results of
// an older version are never served as current ones: BUMP IT whenever a change in
// core/motion/calm_water, core/bem or core/mesh (clip, hydrostatics) changes the attitude for
// the same request.

namespace seaway::server {

inline constexpr int kCalmWaterCodeVersion = 1;

}  // namespace seaway::server
