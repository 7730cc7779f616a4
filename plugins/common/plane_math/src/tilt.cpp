#include <mint/plane_math/tilt.hpp>

#include <cmath>

namespace mint::plane_math {

Tilt tilt_from_normal(const sdk::Vec3& n) {
  return {std::atan2(-n.y(), std::hypot(n.x(), n.z())), std::atan2(n.x(), n.z())};
}

sdk::Mat3 rotation_from_tilt(const Tilt& t) {
  return (Eigen::AngleAxisd(t.ry_rad, sdk::Vec3::UnitY()) * Eigen::AngleAxisd(t.rx_rad, sdk::Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace mint::plane_math
