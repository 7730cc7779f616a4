// The drilling point of the module's layout (drill_point_mm: read, inside the layout or a located
// error) and the principle error of a layout on closed-form skins (atan(L / 2R) for the paper's
// L layout; zero for a ring round the drilling point).
#include "layout.hpp"
#include "principle_error.hpp"

#include <mint/sdk/geometry.hpp>
#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace mint;
using perpendicularity::inside_layout;
using sdk::Beam;
using sdk::Vec3;

std::string module_params(const std::string& drill) {
  return "{ mount: { xyz_mm: [0, 0, 550] }, " + drill +
         " sensors: [ { name: S1, plugin: x, pose: { xyz_mm: [0, 0, 0] } }, { name: S2, plugin: x, pose: { xyz_mm: "
         "[100, 0, 0] } }, { name: S3, plugin: x, pose: { xyz_mm: [0, 85, 0] } } ] }";
}

std::string layout_error(const std::string& drill) {
  try {
    perpendicularity::read_layout(sdk::Params::parse(module_params(drill), "cell.yaml"));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(DrillPoint, IsReadAndMustLieInsideTheLayout) {
  const auto none = perpendicularity::read_layout(sdk::Params::parse(module_params(""), "cell.yaml"));
  EXPECT_FALSE(none.drill_point_mm.has_value()) << "absent: S1's spot, as before";
  const auto inside =
      perpendicularity::read_layout(sdk::Params::parse(module_params("drill_point_mm: [20, 30],"), "cell.yaml"));
  ASSERT_TRUE(inside.drill_point_mm.has_value());
  EXPECT_EQ(*inside.drill_point_mm, Vec3(20, 30, 0));
  EXPECT_EQ(layout_error("drill_point_mm: [0, 0],"), "") << "S1's own beam: a corner of the layout";
  EXPECT_EQ(layout_error("drill_point_mm: [50, 42.5],"), "") << "on the edge S2-S3";
  const std::string outside = layout_error("drill_point_mm: [80, 60],");
  EXPECT_NE(outside.find("cell.yaml:1:"), std::string::npos) << outside;
  EXPECT_NE(outside.find("drill_point_mm: (80, 60) mm lies outside the sensors' layout"), std::string::npos) << outside;
  EXPECT_NE(layout_error("drill_point_mm: [1, 2, 3],").find("expected a list of 2 numbers, got 3"), std::string::npos);
}

TEST(DrillPoint, InsideTheLayoutIsTheConvexHullOfTheBeamsOrigins) {
  const std::vector<Beam> square{Beam{{-10, -10, 0}, {0, 0, 1}}, Beam{{10, -10, 5}, {0, 0, 1}},
                                 Beam{{10, 10, 0}, {0, 0, 1}}, Beam{{-10, 10, 0}, {0, 0, 1}},
                                 Beam{{0, 0, 0}, {0, 0, 1}}};
  EXPECT_TRUE(inside_layout(Vec3(0, 0, 0), square));
  EXPECT_TRUE(inside_layout(Vec3(10, 3, 0), square)) << "on an edge";
  EXPECT_TRUE(inside_layout(Vec3(-10, -10, 0), square)) << "a corner";
  EXPECT_FALSE(inside_layout(Vec3(10.001, 0, 0), square));
  EXPECT_FALSE(inside_layout(Vec3(0, -10.5, 0), square));
  const std::vector<Beam> line{Beam{{0, 0, 0}, {0, 0, 1}}, Beam{{20, 0, 0}, {0, 0, 1}}};
  EXPECT_TRUE(inside_layout(Vec3(5, 0, 0), line));
  EXPECT_FALSE(inside_layout(Vec3(5, 1, 0), line));
}

TEST(PrincipleError, ThePapersLayoutReadsHalfItsBaselineOverTheRadiusAndARingReadsNothing) {
  mint::testing::PluginHost host;
  auto vectorial = host.make<sdk::Estimator>("vectorial");
  const std::vector<Beam> l{Beam{{0, 0, 0}, {0, 0, 1}}, Beam{{100, 0, 0}, {0, 0, 1}}, Beam{{0, 85, 0}, {0, 0, 1}}};
  ASSERT_EQ(vectorial->set_geometry(l), sdk::Result::ok);
  using perpendicularity::SkinKind;
  for (const double R : {1000.0, 2000.0, 3000.0}) {
    const auto along_y = perpendicularity::principle_error(*vectorial, l, Vec3::Zero(), 150,
                                                           perpendicularity::closed_form_skin(SkinKind::cylinder_y, R));
    ASSERT_TRUE(along_y.ok) << along_y.why;
    // S2's reading is R - sqrt(R^2 - L1^2) longer: the plane tilts by atan of that over L1.
    EXPECT_NEAR(-along_y.ry_rad, std::atan((R - std::sqrt(R * R - 100.0 * 100.0)) / 100.0), 1e-12);
    EXPECT_NEAR(along_y.rx_rad, 0.0, 1e-12);
    const auto along_x = perpendicularity::principle_error(*vectorial, l, Vec3::Zero(), 150,
                                                           perpendicularity::closed_form_skin(SkinKind::cylinder_x, R));
    EXPECT_NEAR(along_x.rx_rad, std::atan((R - std::sqrt(R * R - 85.0 * 85.0)) / 85.0), 1e-12);
  }
  EXPECT_NEAR(sdk::rad2deg(std::abs(
                  perpendicularity::principle_error(*vectorial, l, Vec3::Zero(), 150,
                                                    perpendicularity::closed_form_skin(SkinKind::cylinder_y, 2000))
                      .ry_rad)),
              1.433, 1e-3);
  auto plane_fit = host.make<sdk::Estimator>("plane_fit");
  const std::vector<Beam> ring{Beam{{20, 0, 0}, {0, 0, 1}}, Beam{{0, 20, 0}, {0, 0, 1}}, Beam{{-20, 0, 0}, {0, 0, 1}},
                               Beam{{0, -20, 0}, {0, 0, 1}}};
  ASSERT_EQ(plane_fit->set_drill_point(Vec3::Zero()), sdk::Result::ok);
  ASSERT_EQ(plane_fit->set_geometry(ring), sdk::Result::ok);
  for (const auto kind : {SkinKind::cylinder_x, SkinKind::cylinder_y, SkinKind::sphere}) {
    const auto e = perpendicularity::principle_error(*plane_fit, ring, Vec3::Zero(), 80,
                                                     perpendicularity::closed_form_skin(kind, 1000));
    ASSERT_TRUE(e.ok);
    EXPECT_LT(e.angle_rad(), 1e-12) << perpendicularity::to_string(kind);
  }
  const auto miss = perpendicularity::principle_error(*plane_fit, ring, Vec3::Zero(), 80,
                                                      perpendicularity::closed_form_skin(SkinKind::sphere, 10));
  EXPECT_FALSE(miss.ok);
  EXPECT_EQ(miss.why, "beam 1 misses the skin");
}

}  // namespace
