#include "polycrack/geometry3d/face_section.hpp"

#include <cmath>

namespace polycrack {

FaceSection faceSection(const Vec3* loop, int n) {
  const Vec3 o = loop[0];
  Vec3 twiceArea;
  for (int k = 1; k + 1 < n; ++k) twiceArea += cross(loop[k] - o, loop[k + 1] - o);
  FaceSection s;
  s.normal = normalized(twiceArea);
  const Vec3 eu = normalized(loop[1] - o);
  const Vec3 ev = cross(s.normal, eu);
  double a2 = 0.0, su = 0.0, sv = 0.0, suu = 0.0, svv = 0.0, suv = 0.0;
  for (int k = 0; k < n; ++k) {
    const Vec3 p = loop[k] - o, q = loop[(k + 1) % n] - o;
    const double u0 = dot(p, eu), v0 = dot(p, ev), u1 = dot(q, eu), v1 = dot(q, ev);
    const double c = u0 * v1 - u1 * v0;
    a2 += c;
    su += c * (u0 + u1);
    sv += c * (v0 + v1);
    suu += c * (u0 * u0 + u0 * u1 + u1 * u1);
    svv += c * (v0 * v0 + v0 * v1 + v1 * v1);
    suv += c * (u0 * v1 + 2.0 * u0 * v0 + 2.0 * u1 * v1 + u1 * v0);
  }
  const double area = 0.5 * a2;
  const double uc = su / (3.0 * a2), vc = sv / (3.0 * a2);
  const double muu = suu / 12.0 - area * uc * uc;
  const double mvv = svv / 12.0 - area * vc * vc;
  const double muv = suv / 24.0 - area * uc * vc;
  const double mean = 0.5 * (muu + mvv);
  const double half = std::hypot(0.5 * (muu - mvv), muv);
  // Direction of the larger eigenvalue of M: the minor axis (the spread is largest along it).
  const double theta = 0.5 * std::atan2(2.0 * muv, muu - mvv);
  const double c = std::cos(theta), sn = std::sin(theta);
  s.area = area;
  s.centroid = o + uc * eu + vc * ev;
  s.secondMomentMajor = mean + half;
  s.secondMomentMinor = mean - half;
  s.minorAxis = c * eu + sn * ev;
  s.majorAxis = cross(s.normal, s.minorAxis);
  return s;
}

}  // namespace polycrack
