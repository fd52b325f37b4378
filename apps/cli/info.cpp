// gimbal conventions (the 24 conventions and the presets) and gimbal demo (a guided tour of the
// seed document's worked content on one built-in example).

#include <cstdio>
#include <string>

#include "commands.hpp"
#include "format.hpp"
#include "gimbal/ops/small_angle.hpp"

namespace gimbal::cli {

int run_conventions() {
  std::string s =
      "The 24 Euler conventions. The angles a1 a2 a3 come in the order of the letters.\n"
      "Upper case = intrinsic (about the rotating axes), lower case = extrinsic (about the fixed\n"
      "axes), as in SciPy; transforms3d writes r<seq> (rotating) and s<seq> (static).\n"
      "Use any of them as euler:NAME, e.g. --from euler:ZYX --to euler:zxz.\n\n"
      "name  frame      kind          matrix                     transforms3d\n";
  for (const Convention& c : all_conventions()) {
    std::string t3d = c.is_intrinsic() ? "r" : "s";
    for (Axis a : c.axes) t3d += lower_letter(a);
    const std::string d = describe_convention(c);
    const std::string formula = d.substr(d.find("R = "), d.size() - 1 - d.find("R = "));
    std::string line = c.name() + "   " + (c.is_intrinsic() ? "intrinsic  " : "extrinsic  ") +
                       (c.is_proper() ? "proper Euler  " : "Tait-Bryan    ") + formula;
    line += std::string(26 - formula.size() + 1, ' ') + t3d + "\n";
    s += line;
  }
  s += "\nPresets (names for common conventions):\n"
       "  rpy       = xyz  roll a1 (x), pitch a2 (y), yaw a3 (z): R = Rz(yaw) Ry(pitch) Rx(roll)\n"
       "  ypr       = ZYX  yaw a1 (z), pitch a2 (y), roll a3 (x): the same matrix, angles yaw "
       "first\n"
       "\nAt gimbal lock (middle angle +-90 deg for Tait-Bryan, 0 or 180 deg for proper Euler) "
       "only\n"
       "a1 + a3 or a1 - a3 is determined; gimbal sets a3 = 0 (--lock-split first: a1 = 0).\n";
  std::fwrite(s.data(), 1, s.size(), stdout);
  return kExitOk;
}

namespace {

constexpr int kDigits = 10;  // significant digits in the demo: readable, and enough to check

std::string num(double v) {
  const std::string s = format_double(std::abs(v) < 1e-15 ? 0.0 : v, kDigits);
  return s == "-0" ? "0" : s;
}
std::string deg(double radians) { return num(rad_to_deg(radians)); }

void matrix(std::string& s, const char* name, const Mat3d& R) {
  s += std::string("   ") + name + " =\n";
  for (int i = 0; i < 3; ++i) {
    s += "     [";
    for (int j = 0; j < 3; ++j) {
      const std::string c = num(R(i, j));
      s += std::string(c.size() < 16 ? 16 - c.size() : 1, ' ') + c;
    }
    s += " ]\n";
  }
}

std::string zyx_angles(const EulerAnglesd& e) {
  return "psi = " + deg(e.first) + "  theta = " + deg(e.second) + "  phi = " + deg(e.third);
}

double orthogonality(const Mat3d& R) { return is_rotation(R).orthogonality_error; }

}  // namespace

int run_demo() {
  const double psi = deg_to_rad(30.0), theta = deg_to_rad(20.0), phi = deg_to_rad(10.0);
  const Convention zyx = Convention::zyx_intrinsic(), xyz = Convention::xyz_intrinsic();
  std::string s;
  s += "gimbal demo: the seed document's worked content on one example.\n"
       "Angles: yaw psi = 30 deg (about z), pitch theta = 20 deg (about y), roll phi = 10 deg "
       "(about x).\n"
       "Every matrix acts on column vectors; its columns are the rotated axes n, o, a.\n\n";

  // 1. ZYX forward.
  const Mat3d R = to_matrix(EulerAnglesd{zyx, psi, theta, phi});
  s += "1. ZYX, roll-pitch-yaw (seed section 3): R = Rz(psi) Ry(theta) Rx(phi).\n"
       "   Rotate about the fixed x by phi (roll), the fixed y by theta (pitch), the fixed z by "
       "psi\n"
       "   (yaw); the same as intrinsic z, y', x''. (Seed erratum E1: x is roll, z is yaw.)\n";
  matrix(s, "R_ZYX", R);
  s += "   R^T R = I within " + format_double(orthogonality(R), 2) +
       ", det R = " + num(determinant(R)) +
       ": a rotation, so R^-1 = R^T (seed section 1).\n"
       "   Try it: gimbal convert --from euler:ZYX --deg 30 20 10\n\n";

  // 2. XYZ forward.
  const Mat3d Q = to_matrix(EulerAnglesd{xyz, phi, theta, psi});
  s += "2. XYZ (seed section 3): R = Rx(phi) Ry(theta) Rz(psi), the same three angles.\n";
  matrix(s, "R_XYZ", Q);
  s += "   The order matters: |R_ZYX - R_XYZ| (Frobenius) = " + num(frobenius_distance(R, Q)) +
       ".\n"
       "   Try it: gimbal convert --from euler:XYZ --deg 10 20 30\n\n";

  // 3. Inverse, both branches.
  const auto sol = to_euler(R, zyx);
  s +=
      "3. Back from R_ZYX to the angles (seed section 5): two solutions.\n"
      "   solution 1 (theta in [-90, 90] deg):            " +
      zyx_angles(sol.angles) +
      "\n"
      "   solution 2 (theta' = 180 - theta, erratum E3): " +
      zyx_angles(sol.alternate) +
      "\n"
      "   Both give R_ZYX back: |R(solution 1) - R_ZYX| = " +
      format_double(frobenius_distance(to_matrix(sol.angles), R), 2) +
      ", |R(solution 2) - R_ZYX| = " +
      format_double(frobenius_distance(to_matrix(sol.alternate), R), 2) +
      ".\n"
      "   The angles come from atan2 of matrix entries, never asin of one (erratum E7: asin of an\n"
      "   entry near +-1 loses half the digits).\n"
      "   Try it: gimbal convert --from matrix --to euler:ZYX --deg ";
  for (std::size_t k = 0; k < 9; ++k) s += format_double(R.m[k]) + (k < 8 ? " " : "\n\n");

  // 4. Gimbal lock.
  const double lock_psi = deg_to_rad(40.0), lock_phi = deg_to_rad(15.0);
  const Mat3d L = to_matrix(EulerAnglesd{zyx, lock_psi, kHalfPi<double>, lock_phi});
  const auto lock = to_euler(L, zyx);
  const double shift = deg_to_rad(33.0);
  const Mat3d L2 =
      to_matrix(EulerAnglesd{zyx, lock_psi + shift, kHalfPi<double>, lock_phi + shift});
  const Mat3d M = to_matrix(EulerAnglesd{zyx, lock_psi, -kHalfPi<double>, lock_phi});
  const auto lock_minus = to_euler(M, zyx);
  const auto comb = [](LockCombination c) {
    return c == LockCombination::sum ? "psi + phi" : "psi - phi";
  };
  s += "4. Gimbal lock (seed section 5, errata E4 and E6): theta = 90 deg, psi = 40 deg, phi = 15 "
       "deg.\n";
  matrix(s, "R_lock", L);
  s += std::string("   At theta = 90 deg the matrix fixes only ") + comb(lock.determined) + ": " +
       comb(lock.determined) + " = " + deg(lock.determined_angle) + " deg.\n" +
       "   gimbal reports the lock and splits it with the third angle set to 0: " +
       zyx_angles(lock.angles) + "\n" + "   Any psi, phi with the same " + comb(lock.determined) +
       " give this matrix: psi = 73, phi = 48 deg -> |difference| = " +
       format_double(frobenius_distance(L, L2), 2) + ".\n" +
       "   At theta = -90 deg it is the other combination: " + comb(lock_minus.determined) + " = " +
       deg(lock_minus.determined_angle) + " deg (psi = 40, phi = 15 deg).\n" +
       "   (Erratum E4: the seed's recipe here gives a wrong rotation as theta -> -90 deg.)\n" +
       "   Try it: gimbal convert --from euler:ZYX --to euler:ZYX --deg 40 90 15\n\n";

  // 5. Small angles.
  const EulerAnglesd small{zyx, 0.02, -0.01, 0.03};
  const Mat3d exact = to_matrix(small);
  const Mat3d first = small_angle_matrix_first_order(small);
  const Mat3d second = small_angle_matrix_second_order(small);
  s +=
      "5. Small angles (seed section 4, erratum E2): psi = 0.02, theta = -0.01, phi = 0.03 rad.\n"
      "   cos a ~ 1 and sin a ~ a turn R_ZYX into simpler forms; each has an error of order a^2.\n";
  matrix(s, "R_exact", exact);
  s += "   First order, I + [phi theta psi]x = [[1, -psi, theta], [psi, 1, -phi], [-theta, phi, "
       "1]]\n"
       "   (the same for XYZ and every other order):\n";
  matrix(s, "R_first", first);
  s += "   first-order error |R_first - R_exact| = " + num(small_angle_error(small, 1)) +
       "  (a-priori bound " + format_double(small_angle_error_bound(small, 1), 3) +
       ")\n"
       "   Second order (products of angles kept; erratum E2 swaps the seed's phi and psi):\n";
  matrix(s, "R_second", second);
  s += "   second-order error |R_second - R_exact| = " + num(small_angle_error(small, 2)) +
       "  (a-priori bound " + format_double(small_angle_error_bound(small, 2), 3) +
       ")\n\n"
       "More: gimbal conventions (all 24 conventions), gimbal convert --help, docs/cli.md.\n";
  std::fwrite(s.data(), 1, s.size(), stdout);
  return kExitOk;
}

}  // namespace gimbal::cli
