// Section properties of a planar polygon in space (geometry3d/face_section.hpp) against the
// closed forms of the square, the rectangle and the triangles, in a rotated and shifted plane.
#include "polycrack/geometry3d/face_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace polycrack {
namespace {

// The plane frame: x' = origin + R (u, v, 0), R a rotation about a skew axis.
struct Frame {
  Matrix3 rotation = Matrix3::fromAxisAngle(normalized(Vec3{0.3, -0.8, 0.5}), 1.1);
  Vec3 origin{0.031, -0.047, 0.112};
  Vec3 place(double u, double v) const { return origin + rotation.apply({u, v, 0.0}); }
  Vec3 axis(double u, double v) const { return rotation.apply({u, v, 0.0}); }
  Vec3 normal() const { return rotation.apply({0.0, 0.0, 1.0}); }
};

std::vector<Vec3> placed(const Frame& frame, std::initializer_list<std::pair<double, double>> uv) {
  std::vector<Vec3> loop;
  for (const auto& [u, v] : uv) loop.push_back(frame.place(u, v));
  return loop;
}

void expectParallel(Vec3 a, Vec3 b, double tolerance) { EXPECT_NEAR(length(cross(a, b)), 0.0, tolerance); }

TEST(geometry3dFaceSection, RectangleHasBhCubedOverTwelve) {
  const Frame frame;
  const double b = 0.004, h = 0.0025;  // b along u, h along v [m]
  const std::vector<Vec3> loop = placed(frame, {{0.0, 0.0}, {b, 0.0}, {b, h}, {0.0, h}});
  const FaceSection s = faceSection(loop.data(), 4);
  EXPECT_NEAR(s.area, b * h, 1e-15 * b * h);
  EXPECT_NEAR(length(s.centroid - frame.place(b / 2, h / 2)), 0.0, 1e-16);
  EXPECT_NEAR(length(s.normal - frame.normal()), 0.0, 1e-14);
  const double major = h * b * b * b / 12.0, minor = b * h * h * h / 12.0;  // about v, about u
  EXPECT_NEAR(s.secondMomentMajor, major, 1e-11 * major);
  EXPECT_NEAR(s.secondMomentMinor, minor, 1e-11 * minor);
  expectParallel(s.majorAxis, frame.axis(0.0, 1.0), 1e-10);
  expectParallel(s.minorAxis, frame.axis(1.0, 0.0), 1e-10);
  EXPECT_NEAR(length(cross(s.minorAxis, s.majorAxis) - s.normal), 0.0, 1e-14);
}

TEST(geometry3dFaceSection, SquareHasSFourthOverTwelveAboutEveryAxis) {
  const Frame frame;
  const double side = 0.003;
  const std::vector<Vec3> loop = placed(frame, {{0.0, 0.0}, {side, 0.0}, {side, side}, {0.0, side}});
  const FaceSection s = faceSection(loop.data(), 4);
  const double i = std::pow(side, 4) / 12.0;
  EXPECT_NEAR(s.secondMomentMajor, i, 1e-11 * i);
  EXPECT_NEAR(s.secondMomentMinor, i, 1e-11 * i);
}

TEST(geometry3dFaceSection, RightTriangleHasItsPrincipalMoments) {
  // Legs b (u) and h (v): about the centroid I_uu = b h^3 / 36, I_vv = h b^3 / 36 (moments about
  // the u and v axes), product -b^2 h^2 / 72; principal moments m +- sqrt(d^2 + p^2).
  const Frame frame;
  const double b = 0.005, h = 0.002;
  const std::vector<Vec3> loop = placed(frame, {{0.0, 0.0}, {b, 0.0}, {0.0, h}});
  const FaceSection s = faceSection(loop.data(), 3);
  EXPECT_NEAR(s.area, 0.5 * b * h, 1e-15 * b * h);
  EXPECT_NEAR(length(s.centroid - frame.place(b / 3, h / 3)), 0.0, 1e-16);
  const double iu = b * h * h * h / 36.0, iv = h * b * b * b / 36.0, p = -b * b * h * h / 72.0;
  const double mean = 0.5 * (iu + iv), half = std::sqrt(0.25 * (iu - iv) * (iu - iv) + p * p);
  EXPECT_NEAR(s.secondMomentMajor, mean + half, 1e-11 * (mean + half));
  EXPECT_NEAR(s.secondMomentMinor, mean - half, 1e-10 * (mean - half));
  EXPECT_NEAR(s.secondMomentMajor + s.secondMomentMinor, iu + iv, 1e-11 * (iu + iv));  // polar moment
}

TEST(geometry3dFaceSection, EquilateralTriangleAndRegularHexagonAreIsotropic) {
  const Frame frame;
  const double side = 0.004;
  const std::vector<Vec3> tri = placed(frame, {{0.0, 0.0}, {side, 0.0}, {0.5 * side, 0.5 * std::sqrt(3.0) * side}});
  const FaceSection t = faceSection(tri.data(), 3);
  const double it = std::sqrt(3.0) * std::pow(side, 4) / 96.0;
  EXPECT_NEAR(t.secondMomentMajor, it, 1e-10 * it);
  EXPECT_NEAR(t.secondMomentMinor, it, 1e-10 * it);
  // Regular hexagon of side s: I = 5 sqrt(3) s^4 / 16 about every centroidal axis.
  std::vector<Vec3> hex;
  for (int k = 0; k < 6; ++k) {
    const double angle = k * std::numbers::pi / 3.0;
    hex.push_back(frame.place(side * std::cos(angle), side * std::sin(angle)));
  }
  const FaceSection x = faceSection(hex.data(), 6);
  const double ih = 5.0 * std::sqrt(3.0) * std::pow(side, 4) / 16.0;
  EXPECT_NEAR(x.area, 1.5 * std::sqrt(3.0) * side * side, 1e-14 * side * side);
  EXPECT_NEAR(x.secondMomentMajor, ih, 1e-10 * ih);
  EXPECT_NEAR(x.secondMomentMinor, ih, 1e-10 * ih);
}

}  // namespace
}  // namespace polycrack
