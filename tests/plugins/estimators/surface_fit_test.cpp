// surface_fit and the drilling point on curved skins. Distances come from closed forms (the
// testkit's ray-sphere / ray-cylinder roots, and the height of a square tool's beams above the
// tangent plane), as `mint estimate` is fed.
#include "surface_models.hpp"

#include <mint/alloc_counter.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/testkit/estimator_contract.hpp>
#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace mint;
using sdk::Beam;
using sdk::Vec3;
using testkit::CurvedSkin;

constexpr double kDeg = M_PI / 180.0;

std::uint64_t count_allocations(void (*fn)(void*), void* context) {
  mint::testing::AllocCounter::start();
  fn(context);
  mint::testing::AllocCounter::stop();
  return mint::testing::AllocCounter::count();
}

std::vector<Beam> beams_at(const std::vector<std::array<double, 2>>& xy) {
  std::vector<Beam> b;
  for (const auto& p : xy) b.push_back(Beam{{p[0], p[1], 0}, {0, 0, 1}});
  return b;
}

// A square tool over a convex cylinder (axis y) or sphere: each beam parallel to the tool axis
// at (x, y) reads d0 plus the skin's height above the tangent plane at D, R - sqrt(R^2 - r^2).
double square_height(double radius, double x, double y, bool sphere) {
  const double r2 = x * x + (sphere ? y * y : 0.0);
  return radius - std::sqrt(radius * radius - r2);
}

struct SurfaceFitPlugin : ::testing::Test {
  mint::testing::PluginHost host;
  sdk::Owned<sdk::Estimator> make(const std::string& params, const std::vector<Beam>& layout,
                                  const Vec3* drill = nullptr) {
    auto e = host.make<sdk::Estimator>("surface_fit", params);
    std::string why;
    if (drill) {
      EXPECT_EQ(e->set_drill_point(*drill, &why), sdk::Result::ok) << why;
    }
    EXPECT_EQ(e->set_geometry(layout, &why), sdk::Result::ok) << why;
    return e;
  }
};

// The first figure: the paper's L layout (D at S1) on the R 2 m fuselage it measures
// 1.43 deg of tilt on a square tool with a plane; surface_fit with the part's radius: <= 0.01 deg.
TEST_F(SurfaceFitPlugin, ThePapersLayoutOnAFuselageIsSquareWithThePartsRadius) {
  const auto layout = testkit::orthogonal_layout(100, 85);
  const double R = 2000;
  const std::vector<double> d{150.0, 150.0 + square_height(R, 100, 0, false), 150.0};
  auto vectorial = host.make<sdk::Estimator>("vectorial");
  ASSERT_EQ(vectorial->set_geometry(layout), sdk::Result::ok);
  sdk::PlaneEstimate plane;
  ASSERT_EQ(vectorial->estimate(d, plane), sdk::Result::ok);
  EXPECT_NEAR(std::abs(plane.theta_ry_rad) / kDeg, std::atan(100.0 / (2 * R)) / kDeg, 1e-3) << "the plane's error";
  EXPECT_NEAR(std::abs(plane.theta_ry_rad) / kDeg, 1.432, 1e-3);
  auto fit = make("{ model: cylinder, radius_mm: 2000, axis: y }", layout);
  sdk::PlaneEstimate e;
  ASSERT_EQ(fit->estimate(d, e), sdk::Result::ok);
  EXPECT_LE(std::abs(e.theta_rx_rad) / kDeg, 0.01);
  EXPECT_LE(std::abs(e.theta_ry_rad) / kDeg, 0.01);
  EXPECT_NEAR(e.theta_ry_rad, 0.0, 1e-12) << "exact, not only within 0.01 deg";
  EXPECT_NEAR((e.origin_mm - Vec3(0, 0, 150)).norm(), 0.0, 1e-9) << "the drilling point (S1's beam) on the skin";
}

// R 1 000 to 3 000 mm, cylinders along x and y, spheres, convex and concave, tilted tools: the
// sphere and cylinder models with the part's radius, on the L layout and on a 4-sensor ring, are
// exact at the drilling point.
TEST_F(SurfaceFitPlugin, SpheresAndCylindersOfKnownRadiusAreExactAtTheDrillingPoint) {
  const auto l_layout = testkit::orthogonal_layout(100, 85);
  const auto ring = beams_at({{20, 0}, {0, 20}, {-20, 0}, {0, -20}});
  for (const double R : {1000.0, 2000.0, 3000.0})
    for (const auto kind : {CurvedSkin::Kind::sphere, CurvedSkin::Kind::cylinder_x, CurvedSkin::Kind::cylinder_y})
      for (const bool convex : {true, false}) {
        const CurvedSkin skin{kind, R, convex};
        const std::string model = kind == CurvedSkin::Kind::sphere ? "sphere" : "cylinder";
        const std::string axis = kind == CurvedSkin::Kind::cylinder_x   ? ", axis: x"
                                 : kind == CurvedSkin::Kind::cylinder_y ? ", axis: y"
                                                                        : "";
        const std::string params = "{ model: " + model + ", radius_mm: " + std::to_string(R) + axis +
                                   ", convex: " + (convex ? "true" : "false") + " }";
        SCOPED_TRACE(params);
        const Vec3 s1(0, 0, 0), centre(0, 0, 0), inside(30, 25, 0);
        auto on_l = make(params, l_layout, &inside);
        testkit::expect_curved_skin_contract(*on_l, l_layout, skin, inside, 1e-10);
        auto at_s1 = make(params, l_layout);
        testkit::expect_curved_skin_contract(*at_s1, l_layout, skin, s1, 1e-10);
        auto on_ring = make(params, ring, &centre);
        testkit::expect_curved_skin_contract(*on_ring, ring, skin, centre, 1e-10);
      }
}

// Unknown radius: one more sensor and the curvature is fitted too.
TEST_F(SurfaceFitPlugin, AnUnknownRadiusIsFittedFromOneMoreSensor) {
  const auto four = beams_at({{0, 0}, {30, 0}, {0, 25}, {-20, -15}});
  const Vec3 drill(5, 5, 0);
  auto sphere = make("{ model: sphere }", four, &drill);
  testkit::expect_curved_skin_contract(*sphere, four, {CurvedSkin::Kind::sphere, 1500, true}, drill, 1e-9);
  auto cylinder = make("{ model: cylinder, axis: y }", four, &drill);
  testkit::expect_curved_skin_contract(*cylinder, four, {CurvedSkin::Kind::cylinder_y, 2500, false}, drill, 1e-9);
  // With three sensors an unknown radius is a layout error that says what to add.
  auto three = host.make<sdk::Estimator>("surface_fit", "{ model: sphere }");
  std::string why;
  EXPECT_EQ(three->set_geometry(testkit::orthogonal_layout(20, 20), &why), sdk::Result::invalid_input);
  EXPECT_EQ(why, "model sphere needs 4 sensors, the module has 3 (give radius_mm: then 3 suffice)");
  auto quadric = host.make<sdk::Estimator>("surface_fit", "{ model: quadric }");
  EXPECT_EQ(quadric->set_geometry(testkit::orthogonal_layout(20, 20), &why), sdk::Result::invalid_input);
  EXPECT_EQ(why, "model quadric needs 6 sensors, the module has 3");
}

// Six sensors on a 25 mm circle whose centre is (-10, -5) mm from the drilling point: a plane
// through them gives the normal at the circle's centre (0.29 deg off at R 2 m). Six spots on one
// circle cannot determine a quadric's mean curvature, so a quadric knows neither the normal at D
// nor the skin's height there (at the centre: the normal, not the height): refused with the
// fixes. With a seventh sensor off the circle the quadric gives the normal at D within 0.01 deg
// on cylinders and spheres.
TEST_F(SurfaceFitPlugin, AQuadricGivesTheNormalAtAnOffCentreDrillingPoint) {
  std::vector<std::array<double, 2>> xy;
  for (int k = 0; k < 6; ++k) xy.push_back({-10 + 25 * std::cos(k * M_PI / 3), -5 + 25 * std::sin(k * M_PI / 3)});
  const auto ring = beams_at(xy);
  const Vec3 drill(0, 0, 0), ring_centre(-10, -5, 0);
  const CurvedSkin fuselage{CurvedSkin::Kind::cylinder_y, 2000, true};
  {  // a plane through the ring: the normal at the centre, not at D
    auto plane = make("{ model: plane }", ring, &drill);
    const auto d = testkit::distances_to_skin(ring, fuselage, drill, 60, 0, 0);
    sdk::PlaneEstimate e;
    ASSERT_EQ(plane->estimate(d, e), sdk::Result::ok);
    EXPECT_NEAR(std::abs(e.theta_ry_rad) / kDeg, std::asin(10.0 / 2000) / kDeg, 1e-3);
    EXPECT_NEAR(std::abs(e.theta_ry_rad) / kDeg, 0.286, 1e-3);
  }
  {
    // D, the circle's centre, or by default S1's beam origin (on the circle)
    for (const Vec3* at : {&drill, &ring_centre, static_cast<const Vec3*>(nullptr)}) {
      auto quadric = host.make<sdk::Estimator>("surface_fit", "{ model: quadric }");
      std::string why;
      if (at) {
        EXPECT_EQ(quadric->set_drill_point(*at, &why), sdk::Result::ok);
      }
      EXPECT_EQ(quadric->set_geometry(ring, &why), sdk::Result::degenerate);
      EXPECT_NE(why.find("model quadric: the spots lie on one conic (six on one circle, say)"), std::string::npos)
          << why;
      EXPECT_NE(why.find("add a sensor off the circle, or give the part's radius"), std::string::npos) << why;
    }
  }
  auto seven_xy = xy;
  seven_xy.push_back({-4, 3});
  const auto seven = beams_at(seven_xy);
  for (const auto& skin : {fuselage, CurvedSkin{CurvedSkin::Kind::cylinder_x, 1000, true},
                           CurvedSkin{CurvedSkin::Kind::sphere, 3000, false}}) {
    SCOPED_TRACE(skin.radius_mm);
    auto with_seventh = make("{ model: quadric }", seven, &drill);
    testkit::expect_curved_skin_contract(*with_seventh, seven, skin, drill, 0.01 * kDeg);
  }
}

// The plane estimators report the normal where the tool axis meets their plane once given a
// drilling point (the SDK moves the origin; the normal is the same everywhere).
TEST(DrillPoint, APlaneEstimatorsOriginMovesOntoTheToolAxis) {
  mint::testing::PluginHost host;
  const auto layout = testkit::orthogonal_layout(100, 85);
  const Vec3 n = testkit::tilted_normal(2 * kDeg, -3 * kDeg);
  const auto d = testkit::distances_to_plane(layout, Vec3(0, 0, 150), n);
  for (const char* name : {"vectorial", "tangent", "plane_fit"}) {
    SCOPED_TRACE(name);
    auto e = host.make<sdk::Estimator>(name);
    ASSERT_EQ(e->set_geometry(layout), sdk::Result::ok);
    sdk::PlaneEstimate at_s1, at_drill;
    ASSERT_EQ(e->estimate(d, at_s1), sdk::Result::ok);
    EXPECT_EQ(e->set_drill_point(Vec3(40, 30, 0)), sdk::Result::ok);
    ASSERT_EQ(e->estimate(d, at_drill), sdk::Result::ok);
    EXPECT_EQ(at_drill.theta_rx_rad, at_s1.theta_rx_rad);
    EXPECT_EQ(at_drill.theta_ry_rad, at_s1.theta_ry_rad);
    // On the estimator's own plane (its origin and normal at S1), above (40, 30); for vectorial
    // and plane_fit that is the true plane (tangent's normal is approximate for coupled tilts).
    const Vec3& o = at_s1.origin_mm;
    const Vec3& m = at_s1.normal;
    const double z = o.z() + (m.x() * (o.x() - 40) + m.y() * (o.y() - 30)) / m.z();
    EXPECT_NEAR((at_drill.origin_mm - Vec3(40, 30, z)).norm(), 0.0, 1e-9);
    if (std::string(name) != "tangent") {
      EXPECT_NEAR(z, 150 - (n.x() * 40 + n.y() * 30) / n.z(), 1e-9);
    }
  }
}

// The models directly: the tilt's standard deviation from the sensors' noise against a Monte
// Carlo of the fit (20 000 trials, within 3 %).
TEST(SurfaceModels, TheTiltsDeviationMatchesAMonteCarlo) {
  const std::vector<Vec3> xy{{20, 0, 0}, {0, 20, 0}, {-20, 0, 0}, {0, -20, 0}, {14, 14, 0}, {-14, 9, 0}};
  const std::vector<double> sigma{0.002, 0.002, 0.004, 0.002, 0.003, 0.002};
  for (const auto model : {surface_fit::Model::plane, surface_fit::Model::quadric, surface_fit::Model::cylinder}) {
    surface_fit::ModelSpec m;
    m.model = model;
    m.curvature_known = model == surface_fit::Model::cylinder;
    m.curvature_per_mm = 1.0 / 2000;
    m.axis = Vec3::UnitY();
    std::vector<Vec3> spots = xy;
    for (auto& p : spots) p.z() = 80 + 0.5 * m.curvature_per_mm * p.x() * p.x();
    const auto nominal = surface_fit::fit_surface(m, spots, sigma, Vec3::Zero());
    ASSERT_TRUE(nominal.ok) << nominal.why;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> unit(0.0, 1.0);
    double sx = 0, sxx = 0, sy = 0, syy = 0;
    constexpr int kTrials = 20000;
    for (int t = 0; t < kTrials; ++t) {
      auto noisy = spots;
      for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i].z() += sigma[i] * unit(rng);
      const auto f = surface_fit::fit_surface(m, noisy, sigma, Vec3::Zero());
      ASSERT_TRUE(f.ok);
      const double rx = -std::asin(f.normal.y()), ry = std::atan2(f.normal.x(), f.normal.z());
      sx += rx, sxx += rx * rx, sy += ry, syy += ry * ry;
    }
    const double std_rx = std::sqrt(sxx / kTrials - (sx / kTrials) * (sx / kTrials));
    const double std_ry = std::sqrt(syy / kTrials - (sy / kTrials) * (sy / kTrials));
    EXPECT_NEAR(nominal.tilt_rx_std_rad / std_rx, 1.0, 0.03) << static_cast<int>(model);
    EXPECT_NEAR(nominal.tilt_ry_std_rad / std_ry, 1.0, 0.03) << static_cast<int>(model);
  }
}

// The estimator contract on planes (model plane with the orthogonal layout; quadric with six
// beams), and its estimate allocates nothing.
TEST(SurfaceFitContract, PlaneAndQuadricModelsPassTheEstimatorContract) {
  mint::testing::PluginHost host;
  auto plane = host.make<sdk::Estimator>("surface_fit", "{ model: plane }");
  testkit::expect_estimator_contract(*plane, testkit::orthogonal_layout(20, 20), 50.0, count_allocations);
  auto quadric = host.make<sdk::Estimator>("surface_fit", "{ model: quadric }");
  const auto six = beams_at({{0, 0}, {20, 0}, {0, 20}, {-15, 5}, {10, -18}, {-8, -12}});
  testkit::expect_estimator_contract(*quadric, six, 50.0, count_allocations);
  auto cylinder = host.make<sdk::Estimator>("surface_fit", "{ model: cylinder, radius_mm: 2000, axis: y }");
  ASSERT_EQ(cylinder->set_geometry(testkit::orthogonal_layout(100, 85)), sdk::Result::ok);
  const auto d = testkit::distances_to_skin(testkit::orthogonal_layout(100, 85),
                                            {CurvedSkin::Kind::cylinder_y, 2000, true}, Vec3::Zero(), 150, 0.01, 0.02);
  sdk::PlaneEstimate out;
  struct Ctx {
    sdk::Estimator* e;
    const std::vector<double>* d;
    sdk::PlaneEstimate* out;
  } ctx{cylinder.get(), &d, &out};
  const auto n = count_allocations(
      [](void* c) {
        auto* k = static_cast<Ctx*>(c);
        for (int i = 0; i < 100; ++i) (void)k->e->estimate(*k->d, *k->out);
      },
      &ctx);
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(out.valid);
}

// Bad parameters are located errors with the reason.
TEST_F(SurfaceFitPlugin, BadParametersSayWhatIsWrong) {
  auto expect_error = [&](const std::string& params, const std::string& fragment) {
    try {
      host.make<sdk::Estimator>("surface_fit", params);
      ADD_FAILURE() << params << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error("{ model: cylinder, radius_mm: -5, axis: y }", "radius_mm: expected a radius > 0 mm, got -5");
  expect_error("{ model: cylinder, radius_mm: 2000 }", "model cylinder needs axis");
  expect_error("{ model: plane, radius_mm: 2000 }", "only the sphere and cylinder models take the part's radius");
  expect_error("{ model: sphere, convex: false }", "convex gives the sign of a known radius");
  expect_error("{ model: cone }", "expected plane, quadric, sphere or cylinder, got 'cone'");
  expect_error("{ model: cylinder, radius_mm: 2000, axis: [0, 0, 1] }", "the axis cannot be along the tool axis");
}

}  // namespace
