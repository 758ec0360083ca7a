// The incident wave field's inputs (core/waves/wave_field.h): components and options out of
// range are refused with the component's number, the field, its value and the range.

#include <limits>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/waves/wave_field.h"
#include "tests/support/status_matchers.h"

namespace seaway::waves {
namespace {

using ::seaway::test_support::IsErrorWithMessage;
using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(WaveFieldInputTest, RefusesBadComponentsNamingTheComponent) {
  const WaveComponent good{1.0, 0.8, 180.0, 0.0};
  EXPECT_TRUE(WaveField::Create({good}).ok());
  EXPECT_THAT(WaveField::Create({}), IsErrorWithMessage(HasSubstr("0 components")));
  WaveComponent bad = good;
  bad.amplitude_m = kNaN;
  EXPECT_THAT(WaveField::Create({good, bad}),
              IsErrorWithMessage(HasSubstr("component 2"), HasSubstr("amplitude_m = nan")));
  bad = good;
  bad.omega_rad_s = -0.8;
  EXPECT_THAT(WaveField::Create({bad}),
              IsErrorWithMessage(HasSubstr("component 1"), HasSubstr("omega_rad_s = -0.8")));
  bad = good;
  bad.heading_deg = kNaN;
  EXPECT_THAT(WaveField::Create({bad}), IsErrorWithMessage(HasSubstr("heading_deg = nan")));
}

TEST(WaveFieldInputTest, RefusesBadOptions) {
  const WaveComponent good{1.0, 0.8, 180.0, 0.0};
  WaveFieldOptions o;
  o.gravity_m_s2 = 0.0;
  EXPECT_THAT(WaveField::Create({good}, o),
              IsErrorWithMessage(HasSubstr("gravity_m_s2 = 0"), HasSubstr("(0, 100]")));
  o = {};
  o.density_kg_m3 = -1.0;
  EXPECT_THAT(WaveField::Create({good}, o), IsErrorWithMessage(HasSubstr("density_kg_m3 = -1")));
  o = {};
  o.speed_m_s = kNaN;
  EXPECT_THAT(WaveField::Create({good}, o),
              IsErrorWithMessage(HasSubstr("speed_m_s = nan"), HasSubstr("[-100, 100]")));
}

TEST(WaveFieldInputTest, HeadSeasHaveExactlyNoTransverseWavenumber) {
  const WaveField head = *WaveField::Create({{1.0, 0.8, 180.0, 0.3}});
  EXPECT_EQ(head.Elevation(0.0, 5.0, 1.0), head.Elevation(0.0, -5.0, 1.0));
  EXPECT_EQ(head.Kinematics({1.0, 3.0, -1.0}, 2.0).velocity_m_s.y(), 0.0);
}

}  // namespace
}  // namespace seaway::waves
