// Estimator plugins (vectorial, tangent, plane_fit) against closed forms and against an
// independent computation of the plane written here (determinants, not the library's code).
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/testkit/estimator_contract.hpp>
#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using namespace mint;
using sdk::Beam;
using sdk::Mat3;
using sdk::Vec3;
using testkit::distances_to_plane;
using testkit::tilted_normal;

constexpr double kDeg = M_PI / 180.0;

// The paper's prototype: L1 = 100 mm, L2 = 85 mm.
const std::vector<Beam> kPrototype = testkit::orthogonal_layout(100.0, 85.0);

double det3(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a.x() * (b.y() * c.z() - b.z() * c.y()) - a.y() * (b.x() * c.z() - b.z() * c.x()) +
         a.z() * (b.x() * c.y() - b.y() * c.x());
}

// Plane a x + b y + c z = d through three points, by Cramer-style determinants; the unit normal
// (a, b, c) turned to the side `away`.
Vec3 normal_by_determinants(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& away) {
  const double a = det3({1, p1.y(), p1.z()}, {1, p2.y(), p2.z()}, {1, p3.y(), p3.z()});
  const double b = det3({p1.x(), 1, p1.z()}, {p2.x(), 1, p2.z()}, {p3.x(), 1, p3.z()});
  const double c = det3({p1.x(), p1.y(), 1}, {p2.x(), p2.y(), 1}, {p3.x(), p3.y(), 1});
  Vec3 n(a, b, c);
  n.normalize();
  return n.dot(away) < 0 ? Vec3(-n) : n;
}

// The convention's inverse written differently from the library: rx = -asin(n_y),
// ry = atan(n_x / n_z) (n_z > 0).
void thetas_of(const Vec3& n, double& rx, double& ry) {
  rx = -std::asin(n.y());
  ry = std::atan(n.x() / n.z());
}

struct Estimators : ::testing::Test {
  mint::testing::PluginHost host;
  sdk::PlaneEstimate run(sdk::Estimator& e, const std::vector<Beam>& beams, const std::vector<double>& d,
                         sdk::Result expected = sdk::Result::ok) {
    std::string why;
    EXPECT_EQ(e.set_geometry(beams, &why), sdk::Result::ok) << why;
    sdk::PlaneEstimate out;
    EXPECT_EQ(e.estimate(d, out), expected);
    return out;
  }
};

TEST_F(Estimators, TiltAboutXAloneIsEq1WithPlusSign) {
  auto vec = host.make<sdk::Estimator>("vectorial");
  auto tan = host.make<sdk::Estimator>("tangent");
  for (const double deg : {-10.0, -1.0, 0.3, 5.0}) {
    const auto d = distances_to_plane(kPrototype, {0, 0, 60}, tilted_normal(deg * kDeg, 0));
    const double expected = std::atan((d[2] - d[0]) / 85.0);  // Eq. 1 as printed
    EXPECT_NEAR(expected, deg * kDeg, 1e-12);
    for (auto* e : {vec.get(), tan.get()}) {
      const auto out = run(*e, kPrototype, d);
      EXPECT_NEAR(out.theta_rx_rad, expected, 1e-12);
      EXPECT_NEAR(out.theta_ry_rad, 0.0, 1e-12);
    }
  }
}

TEST_F(Estimators, TiltAboutYAloneIsEq1WithMinusSign) {
  auto vec = host.make<sdk::Estimator>("vectorial");
  auto tan = host.make<sdk::Estimator>("tangent");
  for (const double deg : {-10.0, -1.0, 0.3, 5.0}) {
    const auto d = distances_to_plane(kPrototype, {0, 0, 60}, tilted_normal(0, deg * kDeg));
    const double expected = -std::atan((d[1] - d[0]) / 100.0);  // docs/conventions.md §Tilt angles
    EXPECT_NEAR(expected, deg * kDeg, 1e-12);
    for (auto* e : {vec.get(), tan.get()}) {
      const auto out = run(*e, kPrototype, d);
      EXPECT_NEAR(out.theta_rx_rad, 0.0, 1e-12);
      EXPECT_NEAR(out.theta_ry_rad, expected, 1e-12);
    }
  }
}

TEST_F(Estimators, VectorialIsExactForCoupledTiltsAndBuildsEq4Frame) {
  auto vec = host.make<sdk::Estimator>("vectorial");
  for (const double rx : {-8.0, 2.0, 9.0})
    for (const double ry : {-6.0, 4.0}) {
      const Vec3 n = tilted_normal(rx * kDeg, ry * kDeg);
      const auto d = distances_to_plane(kPrototype, {0, 0, 70}, n);
      const auto out = run(*vec, kPrototype, d);
      EXPECT_NEAR(out.theta_rx_rad, rx * kDeg, 1e-12);
      EXPECT_NEAR(out.theta_ry_rad, ry * kDeg, 1e-12);
      EXPECT_NEAR((out.normal - n).norm(), 0.0, 1e-12);
      // Eq. 4: x along AB, origin A
      const Vec3 a(0, 0, d[0]), b(100, 0, d[1]);
      EXPECT_NEAR((out.R.col(0) - (b - a).normalized()).norm(), 0.0, 1e-12);
      EXPECT_NEAR((out.origin_mm - a).norm(), 0.0, 1e-12);
      EXPECT_NEAR(out.R.determinant(), 1.0, 1e-12);
    }
}

TEST_F(Estimators, RandomNonOrthogonalLayoutsMatchAnIndependentPlane) {
  auto vec = host.make<sdk::Estimator>("vectorial");
  auto fit = host.make<sdk::Estimator>("plane_fit");
  std::mt19937_64 rng(2017);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Beam> beams(3);
    for (auto& b : beams) {
      b.origin_mm = Vec3(30 * u(rng), 30 * u(rng), 5 * u(rng));
      b.direction = Vec3(0.35 * u(rng), 0.35 * u(rng), 1.0).normalized();  // within ~20 deg of z
    }
    const Vec3 n = tilted_normal(15 * kDeg * u(rng), 15 * kDeg * u(rng));
    const Vec3 point(10 * u(rng), 10 * u(rng), 80 + 20 * u(rng));
    const auto d = distances_to_plane(beams, point, n);
    std::vector<Vec3> p;
    for (std::size_t i = 0; i < 3; ++i) p.push_back(beams[i].origin_mm + d[i] * beams[i].direction);
    const double area = (p[1] - p[0]).cross(p[2] - p[0]).norm() / 2;
    if (area < 50.0) continue;  // skip nearly collinear spots: those are the degenerate tests
    const Vec3 away = (beams[0].direction + beams[1].direction + beams[2].direction).normalized();
    const Vec3 expected_n = normal_by_determinants(p[0], p[1], p[2], away);
    ASSERT_NEAR((expected_n - n).norm(), 0.0, 1e-9);  // the test's own geometry is right
    double rx, ry;
    thetas_of(expected_n, rx, ry);
    std::string why;
    if (vec->set_geometry(beams, &why) != sdk::Result::ok) continue;  // coplanar by chance
    ASSERT_EQ(fit->set_geometry(beams, &why), sdk::Result::ok) << why;
    for (auto* e : {vec.get(), fit.get()}) {
      sdk::PlaneEstimate out;
      ASSERT_EQ(e->estimate(d, out), sdk::Result::ok) << "trial " << trial;
      EXPECT_NEAR((out.normal - expected_n).norm(), 0.0, 1e-9) << "trial " << trial;
      EXPECT_NEAR(out.theta_rx_rad, rx, 1e-9);
      EXPECT_NEAR(out.theta_ry_rad, ry, 1e-9);
      EXPECT_NEAR((out.R.col(0) - (p[1] - p[0]).normalized()).norm(), 0.0, 1e-9);
      EXPECT_NEAR((out.origin_mm - p[0]).norm(), 0.0, 1e-9);
    }
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

TEST_F(Estimators, TangentAgreesToFirstOrderAndPartsOnCoupledTilts) {
  auto vec = host.make<sdk::Estimator>("vectorial");
  auto tan = host.make<sdk::Estimator>("tangent");
  std::printf("tangent - vectorial on the prototype layout (coupled tilt rx = ry):\n");
  double previous = 0;
  for (const double deg : {0.01, 1.0, 5.0, 10.0}) {
    const double a = deg * kDeg;
    const auto d = distances_to_plane(kPrototype, {0, 0, 60}, tilted_normal(a, a));
    const auto v = run(*vec, kPrototype, d);
    const auto t = run(*tan, kPrototype, d);
    // Closed form: the trace slope of the plane in S's y-z plane is tan(rx)/cos(ry), so Eq. 1
    // gives theta_rx = atan(tan(a)/cos(a)); theta_ry = -atan(slope along x) is exact.
    EXPECT_NEAR(t.theta_rx_rad, std::atan(std::tan(a) / std::cos(a)), 1e-12);
    EXPECT_NEAR(t.theta_ry_rad, a, 1e-12);
    const double diff = t.theta_rx_rad - v.theta_rx_rad;
    EXPECT_NEAR(diff, std::atan(std::tan(a) / std::cos(a)) - a, 1e-12);
    EXPECT_LE(std::abs(diff), a * a * a / 2 * 1.01);  // third order: a*b^2/2 with b = a
    EXPECT_GE(std::abs(diff), previous);
    previous = std::abs(diff);
    std::printf("  %5.2f deg: d_theta_rx = %.3e deg, d_theta_ry = %.3e deg, normal angle %.3e deg\n", deg, diff / kDeg,
                (t.theta_ry_rad - v.theta_ry_rad) / kDeg, std::acos(std::min(1.0, t.normal.dot(v.normal))) / kDeg);
  }
}

TEST_F(Estimators, TangentRefusesNonOrthogonalLayoutsWithAReason) {
  auto tan = host.make<sdk::Estimator>("tangent", "{parallel_tolerance_deg: 0.05, layout_tolerance_mm: 0.05}");
  std::string why;
  auto tilted = kPrototype;
  tilted[1].direction = Vec3(std::sin(0.1 * kDeg), 0, std::cos(0.1 * kDeg));
  EXPECT_EQ(tan->set_geometry(tilted, &why), sdk::Result::invalid_input);
  EXPECT_NE(why.find("S2"), std::string::npos) << why;
  EXPECT_NE(why.find("parallel_tolerance_deg"), std::string::npos) << why;
  auto shifted = kPrototype;
  shifted[2].origin_mm.x() = 0.2;
  EXPECT_EQ(tan->set_geometry(shifted, &why), sdk::Result::invalid_input);
  EXPECT_NE(why.find("S3"), std::string::npos) << why;
  EXPECT_NE(why.find("layout_tolerance_mm"), std::string::npos) << why;
  EXPECT_EQ(tan->set_geometry(std::vector<Beam>(kPrototype.begin(), kPrototype.end() - 1), &why),
            sdk::Result::invalid_input);
  // inside the tolerances: accepted, and a deeper-mounted S2 is referred to z = 0
  auto within = kPrototype;
  within[2].origin_mm.x() = 0.04;
  within[1].origin_mm.z() = -3.0;
  EXPECT_EQ(tan->set_geometry(within, &why), sdk::Result::ok) << why;
  sdk::PlaneEstimate out;
  ASSERT_EQ(tan->estimate(std::vector<double>{50.0, 53.0, 50.0}, out), sdk::Result::ok);
  EXPECT_NEAR(out.theta_ry_rad, 0.0, 1e-12);
}

TEST_F(Estimators, PlaneFitEqualsVectorialForThreeBeams) {
  auto vec = host.make<sdk::Estimator>("vectorial");
  auto fit = host.make<sdk::Estimator>("plane_fit");
  for (const double rx : {-9.0, 0.0, 3.0})
    for (const double ry : {-2.0, 7.0}) {
      const auto d = distances_to_plane(kPrototype, {3, -2, 65}, tilted_normal(rx * kDeg, ry * kDeg));
      const auto v = run(*vec, kPrototype, d);
      const auto f = run(*fit, kPrototype, d);
      EXPECT_NEAR((v.R - f.R).norm(), 0.0, 1e-12);
      EXPECT_NEAR((v.origin_mm - f.origin_mm).norm(), 0.0, 1e-12);
      EXPECT_NEAR(v.theta_rx_rad, f.theta_rx_rad, 1e-12);
      EXPECT_NEAR(v.theta_ry_rad, f.theta_ry_rad, 1e-12);
      EXPECT_NEAR(f.quality, 0.0, 1e-6);  // three points always fit exactly
    }
}

TEST_F(Estimators, PlaneFitWithFourNoisySensorsMatchesLeastSquaresClosedForm) {
  // Four sensors at the corners of L1 x L2; distances with noise sigma. For small tilts the fit is
  // the regression z = c + gx x + gy y, whose slope std is sigma / sqrt(sum (x - mean)^2) =
  // sigma / L1 (four corners), so std(theta_ry) = sigma / L1, std(theta_rx) = sigma / L2; one
  // residual degree of freedom: E[rms^2] = sigma^2 / 4.
  const double l1 = 100, l2 = 85, sigma = 0.01;
  auto beams = kPrototype;
  beams.push_back(Beam{{l1, l2, 0}, {0, 0, 1}});
  auto fit = host.make<sdk::Estimator>("plane_fit");
  std::string why;
  ASSERT_EQ(fit->set_geometry(beams, &why), sdk::Result::ok) << why;
  const double rx = 2 * kDeg, ry = -1 * kDeg;
  const auto exact = distances_to_plane(beams, {0, 0, 60}, tilted_normal(rx, ry));
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  const int n = 20000;
  double sum_x = 0, sum_xx = 0, sum_y = 0, sum_yy = 0, sum_q2 = 0;
  std::vector<double> d(4);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 4; ++i) d[i] = exact[i] + noise(rng);
    sdk::PlaneEstimate out;
    ASSERT_EQ(fit->estimate(d, out), sdk::Result::ok);
    const double ex = out.theta_rx_rad - rx, ey = out.theta_ry_rad - ry;
    sum_x += ex, sum_xx += ex * ex, sum_y += ey, sum_yy += ey * ey;
    sum_q2 += out.quality * out.quality;
  }
  const double std_x = std::sqrt(sum_xx / n - (sum_x / n) * (sum_x / n));
  const double std_y = std::sqrt(sum_yy / n - (sum_y / n) * (sum_y / n));
  std::printf(
      "plane_fit 4 sensors, sigma %.3f mm: std theta_rx %.4e rad (closed form %.4e), "
      "std theta_ry %.4e rad (%.4e), rms residual %.4e mm (%.4e)\n",
      sigma, std_x, sigma / l2, std_y, sigma / l1, std::sqrt(sum_q2 / n), sigma / 2);
  EXPECT_NEAR(std_x / (sigma / l2), 1.0, 0.05);
  EXPECT_NEAR(std_y / (sigma / l1), 1.0, 0.05);
  EXPECT_NEAR(sum_x / n, 0.0, 4 * std_x / std::sqrt(n));  // unbiased
  EXPECT_NEAR(sum_y / n, 0.0, 4 * std_y / std::sqrt(n));
  EXPECT_NEAR(sum_q2 / n / (sigma * sigma / 4), 1.0, 0.05);
}

TEST_F(Estimators, CollinearSpotsAreDegenerate) {
  // S3's beam aims at the middle of AB on the plane z = 60: the spots are collinear there, though
  // the beams are not coplanar (so set_geometry accepts the layout).
  std::vector<Beam> beams = kPrototype;
  beams[2].direction = (Vec3(50, 0, 60) - beams[2].origin_mm).normalized();
  const auto d = distances_to_plane(beams, {0, 0, 60}, Vec3::UnitZ());
  for (const char* name : {"vectorial", "plane_fit"}) {
    auto e = host.make<sdk::Estimator>(name);
    const auto out = run(*e, beams, d, sdk::Result::degenerate);
    EXPECT_FALSE(out.valid) << name;
  }
  // nearly collinear: a 0.1 mm offset on a 100 mm base is beyond the default condition 100
  beams[2].direction = (Vec3(50, 0.1, 60) - beams[2].origin_mm).normalized();
  auto vec = host.make<sdk::Estimator>("vectorial");
  run(*vec, beams, distances_to_plane(beams, {0, 0, 60}, Vec3::UnitZ()), sdk::Result::degenerate);
  auto loose = host.make<sdk::Estimator>("vectorial", "{max_condition: 1e6}");
  run(*loose, beams, distances_to_plane(beams, {0, 0, 60}, Vec3::UnitZ()), sdk::Result::ok);
}

TEST_F(Estimators, BeamParallelToThePlaneIsDegenerate) {
  for (const char* name : {"vectorial", "tangent", "plane_fit"}) {
    auto e = host.make<sdk::Estimator>(name);
    std::vector<double> d{60.0, std::numeric_limits<double>::infinity(), 60.0};
    const auto out = run(*e, kPrototype, d, sdk::Result::degenerate);
    EXPECT_FALSE(out.valid) << name;
    // grazing: plane at 85 deg to the beams (beyond max_incidence_deg 80)
    d = distances_to_plane(kPrototype, {0, 0, 60}, tilted_normal(0, 85 * kDeg));
    run(*e, kPrototype, d, sdk::Result::degenerate);
    auto wide = host.make<sdk::Estimator>(name, "{max_incidence_deg: 89}");
    run(*wide, kPrototype, d, sdk::Result::ok);
  }
}

TEST_F(Estimators, SensorOrderThatFlipsTheCrossProductStillPointsAway) {
  // S2 on +y and S3 on +x: AB x AC points back into the module; the estimate must not.
  const std::vector<Beam> swapped{kPrototype[0], kPrototype[2], kPrototype[1]};
  auto vec = host.make<sdk::Estimator>("vectorial");
  const Vec3 n = tilted_normal(3 * kDeg, -2 * kDeg);
  const auto out = run(*vec, swapped, distances_to_plane(swapped, {0, 0, 60}, n));
  EXPECT_NEAR((out.normal - n).norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.R.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(out.theta_rx_rad, 3 * kDeg, 1e-12);
  EXPECT_NEAR(out.theta_ry_rad, -2 * kDeg, 1e-12);
}

TEST_F(Estimators, LayoutErrorsAreRefusedAtSetGeometry) {
  auto vec = host.make<sdk::Estimator>("vectorial");
  auto fit = host.make<sdk::Estimator>("plane_fit");
  std::string why;
  auto four = kPrototype;
  four.push_back(Beam{{100, 85, 0}, {0, 0, 1}});
  EXPECT_EQ(vec->set_geometry(four, &why), sdk::Result::invalid_input);
  EXPECT_NE(why.find("plane_fit"), std::string::npos) << why;
  EXPECT_EQ(fit->set_geometry(four, &why), sdk::Result::ok) << why;
  EXPECT_EQ(fit->set_geometry(std::vector<Beam>(9), &why), sdk::Result::invalid_input);
  auto not_unit = kPrototype;
  not_unit[0].direction = Vec3(0, 0, 1.01);
  EXPECT_EQ(vec->set_geometry(not_unit, &why), sdk::Result::invalid_input);
  EXPECT_NE(why.find("unit"), std::string::npos) << why;
  EXPECT_EQ(vec->set_geometry(testkit::coplanar_layout(), &why), sdk::Result::degenerate);
  EXPECT_NE(why.find("collinear"), std::string::npos) << why;
}

TEST_F(Estimators, QualityFigures) {
  auto vec = host.make<sdk::Estimator>("vectorial");
  const auto square = testkit::orthogonal_layout(20, 20);
  const auto out = run(*vec, square, {50.0, 50.0, 50.0});
  EXPECT_NEAR(out.quality, 2.0 / std::sqrt(3.0), 1e-12);  // right isosceles triangle
}

TEST_F(Estimators, BadParametersAreRefusedAtCreation) {
  EXPECT_THROW(host.make<sdk::Estimator>("vectorial", "{max_condition: 0.5}"), std::exception);
  EXPECT_THROW(host.make<sdk::Estimator>("tangent", "{parallel_tolerance: 1}"), std::exception);
  EXPECT_THROW(host.make<sdk::Estimator>("plane_fit", "{max_incidence_deg: 95}"), std::exception);
}

}  // namespace
