#pragma once
// The version of the code that computes a calm-water attitude (core/motion/calm_water.* and how
// the server calls it). It is part of every calm-water key (calm_water_request.h), so results of
// an older version are never served as current ones: BUMP IT whenever a change in
// core/motion/calm_water, core/bem or core/mesh (clip, hydrostatics) changes the attitude for
// the same request.

namespace seaway::server {

// 2: the hull's transom model switch reaches the calm-water solver (transom hulls are solved
//    with the dry transom and its wake by default), and the Morino own-panel fix.
// 3: the settled-within-noise stop refuses a slow drift (80a1702 stored the PHF at 50 kn as
//    settled with a remaining trim step 8.5 times the tolerance).
// 4: the step relaxation doubles back after a slow approach (the PHF at 50 kn crept at 1/16 and
//    did not converge in 20 iterations).
// 5: the source-doublet steady flow (transom hulls) carries its waterline line term
//    (lifting/morino_waterline_term.h), and a steady force above 3 times the weight stops the
//    iteration at once.
// 6: the steady pressure from the full Bernoulli equation (the quadratic term, both routes), and
//    the source route's steady pressure without the twice-counted Rankine term (radiation_impulse.cc
//    step 0).
inline constexpr int kCalmWaterCodeVersion = 6;

}  // namespace seaway::server
