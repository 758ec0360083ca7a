#pragma once
// The CSV files of `seaway coefficients` from a Coefficients message (coefficients.proto). Each
// starts with '#' lines (what, hull id and name, speed in m/s and kn, dt, K, g, frame and
// modes, units, the phase convention, warnings), then one header line and the rows; SI units,
// modes 1-6, 10 significant digits:
//   radiation:  omega_e_rad_s,i,j,A,B                        rows per omega_e, i, j
//               (A_inf, B_inf as '#' lines)
//   excitation: omega_rad_s,omega_e_rad_s,heading_deg,i,X_re,X_im    per heading, omega, i;
//               per metre of wave amplitude
//   rao:        omega_rad_s,omega_e_rad_s,heading_deg,i,rao_abs,rao_phase_deg   likewise;
//               m/m (i = 1-3), rad/m (i = 4-6), phase in degrees in [-180, 180]

#include <string>

#include "seaway/v1/coefficients.pb.h"

namespace seaway::client {

std::string RadiationCsv(const v1::Coefficients& c);
std::string ExcitationCsv(const v1::Coefficients& c);
// PREFIX_deflection.csv: omega_e_rad_s,foil,i,X_re,X_im (hulls with hydrofoils).
std::string DeflectionCsv(const v1::Coefficients& c);
std::string RaoCsv(const v1::Coefficients& c);  // meaningful only when c.raos() is not empty

}  // namespace seaway::client
