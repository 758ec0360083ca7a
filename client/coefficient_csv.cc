#include "client/coefficient_csv.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "client/table_args.h"

namespace seaway::client {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Preamble(const v1::Coefficients& c, const std::string& what, const std::string& units) {
  const v1::TablesSummary& t = c.tables();
  std::string s = absl::StrFormat("# Seaway %s\n", what);
  absl::StrAppend(&s, absl::StrFormat("# hull: %s (%s)\n", t.hull_id(), t.hull_name()));
  absl::StrAppend(
      &s, absl::StrFormat("# speed: %.10g m/s (%.10g kn); dt: %.10g s; memory steps K: %d; "
                          "g: %.10g m/s^2\n",
                          t.speed_m_s(), t.speed_m_s() / kMetresPerSecondPerKnot, t.time_step_s(),
                          t.memory_steps(), t.gravity_m_s2()));
  absl::StrAppend(
      &s, absl::StrFormat("# frame: the hull's mesh frame, x forward, y to port, z up, origin on "
                          "the calm waterplane; ship advancing in +x; modes 1-6 surge, sway, "
                          "heave, roll, pitch, yaw about (%.10g, %.10g, %.10g) m (the mesh "
                          "origin); heading 180 deg = head seas; %d panels\n",
                          t.reference_point_m().x(), t.reference_point_m().y(),
                          t.reference_point_m().z(), t.panels()));
  absl::StrAppend(&s, "# units: ", units, "\n");
  absl::StrAppend(&s, "# phase: ", c.phase_convention(), "\n");
  for (const std::string& w : t.warnings()) absl::StrAppend(&s, "# warning: ", w, "\n");
  for (const std::string& w : c.warnings()) absl::StrAppend(&s, "# warning: ", w, "\n");
  return s;
}

std::string MatrixLines(const char* name, const v1::Matrix6& m) {
  std::string s;
  for (int i = 0; i < 6; ++i) {
    absl::StrAppend(&s, absl::StrFormat("# %s row %d:", name, i + 1));
    for (int j = 0; j < 6; ++j) {
      const int k = 6 * i + j;
      absl::StrAppend(&s, absl::StrFormat(" %.10g", k < m.values_size() ? m.values(k) : 0.0));
    }
    absl::StrAppend(&s, "\n");
  }
  return s;
}

double At(const google::protobuf::RepeatedField<double>& v, int i) {
  return i < v.size() ? v[i] : std::nan("");
}

}  // namespace

std::string RadiationCsv(const v1::Coefficients& c) {
  std::string s = Preamble(
      c, "radiation coefficients: added mass A and damping B at encounter frequency omega_e",
      "omega_e in rad/s; A in kg (i, j <= 3), kg m (one of i, j >= 4), kg m^2 (i, j >= 4); B in "
      "kg/s, kg m/s, kg m^2/s; force F_i = -(-omega_e^2 A_ij + i omega_e B_ij) X_j");
  const v1::RadiationCoefficients& r = c.radiation();
  absl::StrAppend(&s, MatrixLines("A_inf", r.added_mass_inf()));
  absl::StrAppend(&s, MatrixLines("B_inf", r.damping_inf()));
  absl::StrAppend(&s, "omega_e_rad_s,i,j,A,B\n");
  for (int f = 0; f < r.omega_e_rad_s_size() && f < r.added_mass_size() && f < r.damping_size();
       ++f) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        absl::StrAppend(&s, absl::StrFormat("%.10g,%d,%d,%.10g,%.10g\n", r.omega_e_rad_s(f), i + 1,
                                            j + 1, At(r.added_mass(f).values(), 6 * i + j),
                                            At(r.damping(f).values(), 6 * i + j)));
      }
    }
  }
  return s;
}

std::string ExcitationCsv(const v1::Coefficients& c) {
  std::string s = Preamble(
      c, "wave excitation X (Froude-Krylov + diffraction) per metre of wave amplitude",
      "omega (wave) and omega_e (encounter) in rad/s; heading in deg; X in N/m (i = 1-3) and "
      "N m/m (i = 4-6)");
  absl::StrAppend(&s, "omega_rad_s,omega_e_rad_s,heading_deg,i,X_re,X_im\n");
  for (const v1::ExcitationCoefficients& e : c.excitation()) {
    for (int f = 0; f < e.omega_rad_s_size() && f < e.total_size(); ++f) {
      for (int i = 0; i < 6; ++i) {
        absl::StrAppend(&s, absl::StrFormat("%.10g,%.10g,%.10g,%d,%.10g,%.10g\n", e.omega_rad_s(f),
                                            At(e.omega_e_rad_s(), f), e.heading_deg(), i + 1,
                                            At(e.total(f).re(), i), At(e.total(f).im(), i)));
      }
    }
  }
  return s;
}

std::string RaoCsv(const v1::Coefficients& c) {
  std::string s = Preamble(c, "motion RAOs per metre of wave amplitude",
                           "omega (wave) and omega_e (encounter) in rad/s; heading in deg; "
                           "rao_abs in m/m (i = 1-3) and rad/m (i = 4-6); rao_phase_deg in deg");
  absl::StrAppend(&s, "omega_rad_s,omega_e_rad_s,heading_deg,i,rao_abs,rao_phase_deg\n");
  for (const v1::MotionRaos& r : c.raos()) {
    for (int f = 0; f < r.omega_rad_s_size() && f < r.rao_size(); ++f) {
      for (int i = 0; i < 6; ++i) {
        const double re = At(r.rao(f).re(), i), im = At(r.rao(f).im(), i);
        absl::StrAppend(&s, absl::StrFormat("%.10g,%.10g,%.10g,%d,%.10g,%.10g\n", r.omega_rad_s(f),
                                            At(r.omega_e_rad_s(), f), r.heading_deg(), i + 1,
                                            std::hypot(re, im), std::atan2(im, re) * 180.0 / kPi));
      }
    }
  }
  return s;
}

std::string DeflectionCsv(const v1::Coefficients& c) {
  std::string s = Preamble(c, "force on the hull per radian of harmonic hydrofoil deflection (nose up, about its quarter chord)",
                           "omega_e (encounter) in rad/s; X in N/rad (i = 1-3) and N m/rad (i = 4-6); modes 1, 3, 5 only");
  absl::StrAppend(&s, "omega_e_rad_s,foil,i,X_re,X_im\n");
  for (const v1::DeflectionForce& d : c.deflection()) {
    for (int f = 0; f < d.omega_e_rad_s_size() && f < d.force_size(); ++f) {
      for (int i = 0; i < 6; ++i) {
        absl::StrAppend(&s, absl::StrFormat("%.10g,%s,%d,%.10g,%.10g\n", d.omega_e_rad_s(f), d.foil(), i + 1,
                                            At(d.force(f).re(), i), At(d.force(f).im(), i)));
      }
    }
  }
  return s;
}

}  // namespace seaway::client
