#pragma once
// The plane frame from three spots, paper Eq. 4 (docs/conventions.md §Plane frame): origin A;
// x = AB/|AB|; z = (AB x AC)/|AB x AC|; y = z x x.
#include <mint/sdk/types.hpp>

namespace mint::plane_math {

// Shape of the spot triangle: (|AB|^2 + |BC|^2 + |CA|^2) / (4 sqrt(3) area). 1 for an equilateral
// triangle, 2/sqrt(3) = 1.155 for the right isosceles one of a square module, grows without bound
// as the spots become collinear (+inf when they are). Scale free: the estimator's sensitivity to
// distance noise grows with it.
double triangle_condition(const sdk::Vec3& a, const sdk::Vec3& b, const sdk::Vec3& c);

struct PlaneFrame {
  sdk::Mat3 R = sdk::Mat3::Identity();  // S_R_Plane, columns x, y, z
  bool flipped = false;                 // AB x AC pointed back to the module; z and y negated
};

// Eq. 4, with z turned to the side `away` points to (the beams' side). Returns false when the
// spots are coincident or collinear (no normal) or not finite.
bool frame_from_three_points(const sdk::Vec3& a, const sdk::Vec3& b, const sdk::Vec3& c, const sdk::Vec3& away,
                             PlaneFrame& out);

// The frame of a plane with normal `n` (unit, already turned away from the module) whose x axis
// is AB projected on the plane. Returns false when AB is (nearly) along n.
bool frame_from_normal(const sdk::Vec3& n, const sdk::Vec3& a, const sdk::Vec3& b, PlaneFrame& out);

}  // namespace mint::plane_math
