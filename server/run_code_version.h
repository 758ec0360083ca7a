#pragma once
// The version of the code that computes a run's record. It is part of every run key
// (server/run_request.h, RunKeyText), together with the table code version, so runs computed by
// an older version are never served as current ones: BUMP IT whenever a change in core/motion,
// core/waves or core/analysis (or in how the server builds a run from its request: batch layout
// aside) changes the values or the statistics of a run for the same request.

namespace seaway::server {

// 2: the sea is cut at 0.9 pi / dt in encounter frequency (run_sea.h) and its summary stored.
// 3: the cross-flow C_D from section shape by default (core/motion/cross_flow_drag.h).
// 4: the cross flow's wave velocity from fixed-point phasors (round-off) and the actual-hull
//    pressure's wave tables reused across Runge-Kutta stages (within the tabulation bound of
//    wave_point_sampler.h): records of version 3 differ at those levels.
// 5: with the hull's transom model on (and a transom), the radiation of surge, heave and pitch
//    carries the transom flow (core/motion/transom_radiation.h).
// 6: ... and their diffraction (core/motion/transom_hydrodynamics.h).
// 7: the rate memory's lag-0 share (dt/2) f(0) in A_inf (non-zero for the transom route only).
inline constexpr int kRunCodeVersion = 7;

}  // namespace seaway::server
