#include "polycrack/core/principal_axes.hpp"

#include <algorithm>
#include <cmath>

namespace polycrack {

PrincipalAxes principalAxes(const SymmetricMatrix3& m) {
  double a[3][3] = {{m.xx, m.xy, m.zx}, {m.xy, m.yy, m.yz}, {m.zx, m.yz, m.zz}};
  double v[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};  // columns: eigenvectors
  constexpr int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const double scale = std::abs(a[0][0]) + std::abs(a[1][1]) + std::abs(a[2][2]) + std::abs(a[0][1]) +
                       std::abs(a[0][2]) + std::abs(a[1][2]);
  constexpr double eps = 0x1.0p-53;
  for (int sweep = 0; sweep < 64; ++sweep) {
    if (a[0][1] == 0.0 && a[0][2] == 0.0 && a[1][2] == 0.0) break;
    for (const auto& pq : pairs) {
      const int p = pq[0], q = pq[1];
      const double apq = a[p][q];
      if (apq == 0.0) continue;
      // An entry that no longer changes either diagonal entry (|a_pp| + 100 |a_pq| == |a_pp|,
      // from the fourth sweep on, as Numerical Recipes' jacobi), or below eps^2 of the matrix's
      // scale (where the diagonal entries are 0), is set to zero: its rotation would change the
      // eigenvalues by less than their rounding.
      const double g = 100.0 * std::abs(apq);
      if ((sweep >= 3 && std::abs(a[p][p]) + g == std::abs(a[p][p]) &&
           std::abs(a[q][q]) + g == std::abs(a[q][q])) ||
          std::abs(apq) <= eps * eps * scale) {
        a[p][q] = a[q][p] = 0.0;
        continue;
      }
      // The rotation in the (p, q) plane that zeroes a_pq: theta = (a_qq - a_pp) / (2 a_pq),
      // t = tan phi = sign(theta) / (|theta| + sqrt(theta^2 + 1)), the smaller root.
      const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
      const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
      const double c = 1.0 / std::sqrt(t * t + 1.0);
      const double s = t * c;
      // A' = J^T A J with J the rotation (c, s; -s, c) in rows/columns p, q.
      for (int k = 0; k < 3; ++k) {
        const double akp = a[k][p], akq = a[k][q];
        a[k][p] = c * akp - s * akq;
        a[k][q] = s * akp + c * akq;
      }
      for (int k = 0; k < 3; ++k) {
        const double apk = a[p][k], aqk = a[q][k];
        a[p][k] = c * apk - s * aqk;
        a[q][k] = s * apk + c * aqk;
      }
      a[p][q] = a[q][p] = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double vkp = v[k][p], vkq = v[k][q];
        v[k][p] = c * vkp - s * vkq;
        v[k][q] = s * vkp + c * vkq;
      }
    }
  }
  int order[3] = {0, 1, 2};
  std::stable_sort(order, order + 3, [&](int i, int j) { return a[i][i] < a[j][j]; });
  Vec3 axis[3];
  for (int k = 0; k < 3; ++k) axis[k] = {v[0][order[k]], v[1][order[k]], v[2][order[k]]};
  // A proper rotation: the third axis turned where the product of the Jacobi rotations and the
  // sort's permutation is a reflection.
  if (triple(axis[0], axis[1], axis[2]) < 0.0) axis[2] = -axis[2];
  return {{a[order[0]][order[0]], a[order[1]][order[1]], a[order[2]][order[2]]}, {axis[0], axis[1], axis[2]}};
}

}  // namespace polycrack
