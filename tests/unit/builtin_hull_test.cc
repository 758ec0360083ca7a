// Built-in hull specs: the grammar, the defaults, canonical specs and the error messages.
#include "core/mesh/parametric/builtin_hull.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/mesh/parametric/fast_monohull.h"
#include "core/mesh/parametric/primitives.h"
#include "core/mesh/parametric/wigley.h"

namespace seaway::mesh {
namespace {

std::string CanonicalOf(const std::string& spec) {
  absl::StatusOr<BuiltinHull> hull = MakeBuiltinHull(spec);
  EXPECT_TRUE(hull.ok()) << hull.status();
  return hull.ok() ? hull->canonical_spec : std::string();
}

// Expects `spec` to fail with InvalidArgument and a message holding the spec and `fragment`.
void ExpectError(const std::string& spec, const std::string& fragment) {
  absl::StatusOr<BuiltinHull> hull = MakeBuiltinHull(spec);
  ASSERT_FALSE(hull.ok()) << "'" << spec << "' parsed as " << hull->canonical_spec;
  EXPECT_EQ(hull.status().code(), absl::StatusCode::kInvalidArgument) << hull.status();
  const std::string message(hull.status().message());
  EXPECT_NE(message.find("hull spec '" + spec + "'"), std::string::npos) << message;
  EXPECT_NE(message.find(fragment), std::string::npos)
      << "spec '" << spec << "': message '" << message << "' lacks '" << fragment << "'";
}

TEST(BuiltinHullTest, BareNamesTakeTheDocumentedDefaults) {
  EXPECT_EQ(CanonicalOf("hemisphere"), "hemisphere:panels=600,radius=1");
  EXPECT_EQ(CanonicalOf("cylinder"), "cylinder:draft=1,panels=600,radius=1");
  EXPECT_EQ(CanonicalOf("box"), "box:beam=4,draft=2,length=10,panels=600");
  EXPECT_EQ(CanonicalOf("wigley"), "wigley:freeboard=0.09375,length=3,model=III,panels=800");
  EXPECT_EQ(CanonicalOf("phf"), "phf:freeboard=2,panels=800");
  EXPECT_EQ(CanonicalOf("axe"), "axe:freeboard=2,panels=800");
}

TEST(BuiltinHullTest, SpellingsOfOneHullShareACanonicalSpec) {
  const std::vector<std::vector<std::string>> groups = {
      {"hemisphere:radius=2,panels=100", "  HemiSphere : RADIUS = 2.0 , Panels=100 ",
       "hemisphere:panels=100,radius=2e0", "HEMISPHERE:radius=2.000,PANELS=0100"},
      {"wigley", "wigley:model=iii", "Wigley:Model=III,length=3", "wigley:freeboard=0.09375",
       "wigley:length=0,freeboard=-1", "wigley: panels = 800 , model = III"},
      {"wigley:model=classic,length=1.8", "WIGLEY:MODEL=Classic,LENGTH=1.80"},
      {"box:length=12,beam=4,draft=1.5", "box : draft=1.5, beam=4 ,length=12,panels=600"},
      {"phf", "PHF:freeboard=2.0,panels=800"},
  };
  for (const auto& group : groups) {
    const std::string first = CanonicalOf(group.front());
    for (const std::string& spec : group) EXPECT_EQ(CanonicalOf(spec), first) << spec;
  }
  EXPECT_EQ(CanonicalOf("hemisphere:radius=2,panels=100"), "hemisphere:panels=100,radius=2");
  EXPECT_EQ(CanonicalOf("wigley:model=classic,length=1.8,freeboard=0"),
            "wigley:freeboard=0,length=1.8,model=classic,panels=800");
}

TEST(BuiltinHullTest, DifferentHullsHaveDifferentCanonicalSpecs) {
  const std::vector<std::string> specs = {"hemisphere",
                                          "hemisphere:radius=2",
                                          "hemisphere:panels=601",
                                          "cylinder",
                                          "box",
                                          "wigley",
                                          "wigley:model=I",
                                          "wigley:model=classic",
                                          "wigley:length=1.8",
                                          "wigley:freeboard=0",
                                          "phf",
                                          "axe"};
  for (std::size_t i = 0; i < specs.size(); ++i) {
    for (std::size_t j = i + 1; j < specs.size(); ++j) {
      EXPECT_NE(CanonicalOf(specs[i]), CanonicalOf(specs[j])) << specs[i] << " vs " << specs[j];
    }
  }
}

TEST(BuiltinHullTest, CanonicalSpecParsesBackToItself) {
  for (const std::string spec :
       {"hemisphere:radius=0.1", "cylinder:radius=1.25,draft=0.3,panels=300",
        "box:length=1e1,beam=3.3", "wigley:model=IV,length=4.2,panels=1000",
        "wigley:model=classic,length=1.8", "axe:freeboard=3.7"}) {
    const std::string canonical = CanonicalOf(spec);
    EXPECT_EQ(CanonicalOf(canonical), canonical) << spec;
  }
  // %.17g keeps every bit: 0.1 is not printed as "0.1".
  EXPECT_EQ(CanonicalOf("hemisphere:radius=0.1"),
            "hemisphere:panels=600,radius=0.10000000000000001");
}

TEST(BuiltinHullTest, SurfaceIsTheGeneratorsMesh) {
  absl::StatusOr<BuiltinHull> hull = MakeBuiltinHull("hemisphere:radius=2,panels=100");
  ASSERT_TRUE(hull.ok()) << hull.status();
  absl::StatusOr<PanelMesh> direct = MakeHemisphere({2.0, 100});
  ASSERT_TRUE(direct.ok()) << direct.status();
  EXPECT_EQ(hull->kind, "hemisphere");
  EXPECT_EQ(hull->surface.panel_count(), direct->panel_count());
  ASSERT_EQ(hull->surface.vertex_count(), direct->vertex_count());
  for (int v = 0; v < direct->vertex_count(); ++v) {
    EXPECT_EQ(hull->surface.vertices()[v], direct->vertices()[v]);
  }
  EXPECT_FALSE(hull->target_gm_t_m.has_value());

  absl::StatusOr<BuiltinHull> wigley = MakeBuiltinHull("wigley:model=I,panels=200,freeboard=0");
  ASSERT_TRUE(wigley.ok()) << wigley.status();
  absl::StatusOr<PanelMesh> wigley_direct = MakeWigley({WigleyModel::kI, 0.0, 200, 0.0});
  ASSERT_TRUE(wigley_direct.ok()) << wigley_direct.status();
  EXPECT_EQ(wigley->kind, "wigley");
  EXPECT_EQ(wigley->surface.panel_count(), wigley_direct->panel_count());
  EXPECT_FALSE(wigley->target_gm_t_m.has_value());
}

TEST(BuiltinHullTest, FastMonohullsCarryThePublishedGm) {
  for (const auto& [name, kind] :
       {std::pair{"phf", FastMonohullKind::kPhf}, std::pair{"axe", FastMonohullKind::kAxe}}) {
    absl::StatusOr<BuiltinHull> hull = MakeBuiltinHull(std::string(name) + ":panels=200");
    ASSERT_TRUE(hull.ok()) << hull.status();
    EXPECT_EQ(hull->kind, name);
    ASSERT_TRUE(hull->target_gm_t_m.has_value());
    EXPECT_EQ(*hull->target_gm_t_m, PublishedParticulars(kind).gm_t_m);
    EXPECT_FALSE(hull->surface.empty());
  }
}

TEST(BuiltinHullTest, RejectsMalformedSpecsNamingTheProblem) {
  ExpectError("", "empty spec");
  ExpectError("   ", "empty spec");
  ExpectError("foo", "unknown hull 'foo' (allowed: axe, box, cylinder, hemisphere, phf, wigley)");
  ExpectError("Foo:radius=1", "unknown hull 'Foo'");
  ExpectError(":radius=1", "missing hull name before ':'");
  ExpectError("hemisphere:radus=1", "unknown key 'radus' for hemisphere (allowed: panels, radius)");
  ExpectError("box:radius=1",
              "unknown key 'radius' for box (allowed: beam, draft, length, panels)");
  ExpectError("wigley:beam=1",
              "unknown key 'beam' for wigley (allowed: freeboard, length, model, panels)");
  ExpectError("hemisphere:radius=abc", "bad number 'abc' for key 'radius'");
  ExpectError("hemisphere:radius=1m", "bad number '1m' for key 'radius'");
  ExpectError("hemisphere:panels=80.5", "bad number '80.5' for key 'panels'");
  ExpectError("hemisphere:radius=1,RADIUS=2", "duplicate key 'radius'");
  ExpectError("hemisphere:radius", "missing '=' in 'radius'");
  ExpectError("hemisphere:radius=1;panels=10", "bad number '1;panels=10' for key 'radius'");
  ExpectError("hemisphere:", "missing KEY=VALUE after ':'");
  ExpectError("hemisphere:radius=1,", "empty KEY=VALUE item");
  ExpectError("hemisphere:radius=1,,panels=10", "empty KEY=VALUE item");
  ExpectError("hemisphere:=1", "missing key before '=' in '=1'");
  ExpectError("hemisphere:radius=", "missing value for key 'radius'");
  ExpectError("wigley:model=V", "unknown Wigley model 'V' (allowed: I, II, III, IV, classic)");
}

TEST(BuiltinHullTest, PassesOnTheGeneratorsRangeErrors) {
  ExpectError("hemisphere:radius=-1", "radius = -1 m");
  ExpectError("hemisphere:radius=nan", "radius = nan m");
  ExpectError("cylinder:draft=0", "draft = 0 m");
  ExpectError("box:panels=7", "panels = 7");
  ExpectError("wigley:length=-3", "length = -3 m");
  ExpectError("wigley:panels=200001", "panels = 200001");
  ExpectError("wigley:freeboard=4", "freeboard = 4 m");
  ExpectError("phf:freeboard=0", "freeboard_m = 0 m");
  ExpectError("axe:panels=3", "panels = 3");
}

}  // namespace
}  // namespace seaway::mesh
