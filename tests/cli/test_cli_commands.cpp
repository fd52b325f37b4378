// gimbal check, conventions, demo and --help on the real binary.

#include <gtest/gtest.h>

#include <set>

#include "cli_model.hpp"
#include "cli_runner.hpp"

namespace gimbal::test {
namespace {

/// The 3x3 block printed after a line containing `label` (rows of 3 numbers, optionally in [ ]).
Mat3<LD> matrix_after(const std::string& text, const std::string& label) {
  const auto all = lines(text);
  Mat3<LD> M;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!contains(all[i], label)) continue;
    for (int r = 0; r < 3; ++r) {
      std::string row = all.at(i + 1 + static_cast<std::size_t>(r));
      for (char& c : row)
        if (c == '[' || c == ']') c = ' ';
      std::stringstream s(row);
      for (int c = 0; c < 3; ++c) s >> M(r, c);
      if (!s) ADD_FAILURE() << "cannot read row " << r << " after " << label << ": " << row;
    }
    return M;
  }
  ADD_FAILURE() << "no " << label << " in\n" << text;
  return M;
}

/// The number that follows `label` in `text`.
LD number_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no \"" << label << "\" in\n" << text;
    return std::nan("");
  }
  return std::strtold(text.c_str() + at + label.size(), nullptr);
}

// ---- check --------------------------------------------------------------------------------

TEST(Check, RotationIsARotationAndItsOwnNearest) {
  std::mt19937_64 rng(test_seed() + 3);
  const Mat3d R = random_rotation<double>(rng);
  const CliResult r = run_cli({"check", exact_row(std::vector<double>(R.m.begin(), R.m.end()))});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "a rotation\n")) << r.out;
  EXPECT_FALSE(contains(r.out, "NOT")) << r.out;
  EXPECT_SAME_MATRIX(matrix_after(r.out, "nearest rotation"), R, 1e-15);
}

TEST(Check, ReflectionIsNotARotation) {
  const CliResult r = run_cli({"check", "1", "0", "0", "0", "1", "0", "0", "0", "-1"});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "NOT a rotation: a reflection (determinant -1)")) << r.out;
  EXPECT_TRUE(contains(r.out, "det M = -1")) << r.out;
  // Any rotation at Frobenius distance 2 is nearest (all singular values are 1): the one
  // printed must be a rotation at that distance.
  const Mat3<LD> N = matrix_after(r.out, "nearest rotation");
  const Mat3<LD> M = Mat3<LD>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, -1);
  EXPECT_NEAR(static_cast<double>(determinant(N)), 1.0, 1e-15);
  EXPECT_SAME_MATRIX(N.transpose() * N, Mat3<LD>::identity(), 1e-15);
  EXPECT_NEAR(frobenius_ld(N, M), 2.0, 1e-15);
  EXPECT_NEAR(static_cast<double>(number_after(r.out, "Frobenius distance ")), 2.0, 1e-2);
}

TEST(Check, NotOrthogonalAndNonFinite) {
  CliResult r = run_cli({"check", "2", "0", "0", "0", "2", "0", "0", "0", "2"});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "NOT a rotation: not orthogonal")) << r.out;
  EXPECT_NEAR(static_cast<double>(number_after(r.out, "max |M^T M - I| = ")), 3.0,
              1e-12);  // 2^2 - 1
  EXPECT_SAME_MATRIX(matrix_after(r.out, "nearest rotation"), Mat3d::identity(), 1e-15);
  r = run_cli({"check", "1", "0", "0", "0", "nan", "0", "0", "0", "1"});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "NOT a rotation: has a NaN or infinite entry")) << r.out;
  r = run_cli({"check", "1", "0", "0", "0", "1", "0", "0", "0", "-inf"});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "NaN or infinite")) << r.out;
  r = run_cli({"check", "1", "0", "0", "0", "1", "0", "0", "0"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "too few numbers")) << r.err;
}

TEST(Check, ToleranceOption) {
  const std::vector<std::string> m{"1.0001", "0", "0", "0", "1", "0", "0", "0", "1"};
  std::vector<std::string> args{"check"};
  args.insert(args.end(), m.begin(), m.end());
  EXPECT_EQ(run_cli(args).status, 3);  // 2e-4 > 1e-5, the input tolerance convert uses too
  args.insert(args.begin() + 1, {"--tol", "1e-3"});
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "tolerance 0.001")) << r.out;
}

TEST(Check, StreamAndJson) {
  const std::string in = "1 0 0 0 1 0 0 0 1\n# comment\n1 0 0 0 1 0 0 0 -1\n1 0 0 0 1 0 0 0 nan\n";
  const CliResult r = run_cli({"check", "--format", "json"}, in);
  EXPECT_EQ(r.status, 3);
  write_file(scratch_dir() + "/check.json", r.out);
  write_file(scratch_dir() + "/check.py",
             "import json, sys\n"
             "for line in open(sys.argv[1]):\n"
             "    o = json.loads(line)\n"
             "    d = o.get('distance')\n"
             "    print(o['row'], o['rotation'], o['defect'], None if d is None else float(d))\n");
  const CliResult py =
      run_program(GIMBAL_PYTHON3, {scratch_dir() + "/check.py", scratch_dir() + "/check.json"});
  ASSERT_EQ(py.status, 0) << py.err;
  EXPECT_EQ(py.out, "1 True none 0.0\n3 False reflection 2.0\n4 False non_finite None\n");
  const CliResult text = run_cli({"check"}, in);
  EXPECT_TRUE(contains(text.out, "row 1: a rotation")) << text.out;
  EXPECT_TRUE(contains(text.out, "row 3: NOT a rotation: a reflection")) << text.out;
  EXPECT_EQ(run_cli({"check"}, "1 0 0 0 1 0 0 0 1\n").status, 0);
  const CliResult bad = run_cli({"check"}, "1 0 0 0 1 0 0 0 1\n1 0 0 0 1 0 0 x 1\n");
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(contains(bad.err, "row 2, column 15: not a number")) << bad.err;
}

// ---- conventions --------------------------------------------------------------------------

/// The matrix of the factors "Rz(a1)" "Ry(a2)" "Rx(a3)" (in product order), built here from
/// elementary rotations for the given angles; false if a factor is malformed.
bool formula_matrix(const std::vector<std::string>& factors, const double a[3], Mat3d& M) {
  M = Mat3d::identity();
  for (const std::string& f : factors) {
    if (f.size() != 6 || f[0] != 'R' || f.substr(2, 2) != "(a" || f[5] != ')' || f[4] < '1' ||
        f[4] > '3')
      return false;
    const double t = a[f[4] - '1'];
    M = M * (f[1] == 'x' ? Rx(t) : f[1] == 'y' ? Ry(t) : f[1] == 'z' ? Rz(t) : Mat3d{});
  }
  return true;
}

// (std::regex is avoided here: GCC 12 warns inside <regex> under the sanitizer build.)
TEST(Conventions, ListsAll24AndThePresets) {
  const CliResult r = run_cli({"conventions"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> names;
  const double angles[3] = {0.3, -1.1, 2.0};
  for (const auto& line : lines(r.out)) {
    std::stringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    // name frame kind(1 or 2 words) R = f1 f2 f3 transforms3d
    if (w.size() < 9 || (w[1] != "intrinsic" && w[1] != "extrinsic")) continue;
    const bool two_word_kind = w[2] == "proper";
    ASSERT_EQ(w.size(), two_word_kind ? 10u : 9u) << line;
    const std::string name = w[0], kind = two_word_kind ? w[2] + " " + w[3] : w[2];
    const std::size_t f0 = two_word_kind ? 6 : 5;
    ASSERT_EQ(w[f0 - 2] + w[f0 - 1], "R=") << line;
    const std::vector<std::string> factors(w.begin() + static_cast<long>(f0),
                                           w.begin() + static_cast<long>(f0) + 3);
    const std::string t3d_listed = w.back();
    ASSERT_EQ(name.size(), 3u) << line;
    names.insert(name);
    const bool intrinsic = std::isupper(static_cast<unsigned char>(name[0]));
    EXPECT_EQ(w[1], intrinsic ? "intrinsic" : "extrinsic") << line;
    EXPECT_EQ(kind, name[0] == name[2] ? "proper Euler" : "Tait-Bryan") << line;
    // transforms3d: r (rotating) for intrinsic, s (static) for extrinsic, letters in order
    std::string t3d = intrinsic ? "r" : "s";
    for (char c : name) t3d += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_EQ(t3d_listed, t3d) << line;
    // the formula: intrinsic a1 a2 a3 multiply in order, extrinsic in reverse (docs/conventions.md)
    for (int i = 0; i < 3; ++i) {
      const int k = intrinsic ? i : 2 - i;
      const std::string want =
          std::string("R") + static_cast<char>(std::tolower(static_cast<unsigned char>(name[k]))) +
          "(a" + std::to_string(k + 1) + ")";
      EXPECT_EQ(factors[static_cast<std::size_t>(i)], want) << line;
    }
    const auto conv = Convention::parse(name);
    ASSERT_TRUE(conv) << name;
    EXPECT_EQ(*Convention::parse(t3d), *conv);
    Mat3d M;
    ASSERT_TRUE(formula_matrix(factors, angles, M)) << line;
    EXPECT_SAME_MATRIX(M, to_matrix(EulerAnglesd{*conv, angles[0], angles[1], angles[2]}), 1e-15)
        << line;
  }
  EXPECT_EQ(names.size(), 24u) << r.out;
  std::set<std::string> library;
  for (const auto& c : all_conventions()) library.insert(c.name());
  EXPECT_EQ(names, library);
  for (const char* preset : {"rpy       = xyz", "ypr       = ZYX"})
    EXPECT_TRUE(contains(r.out, preset)) << preset;
  EXPECT_EQ(*Convention::parse("rpy"), *Convention::parse("xyz"));
  EXPECT_EQ(*Convention::parse("ypr"), *Convention::parse("ZYX"));
}

// ---- demo ---------------------------------------------------------------------------------

// The demo's numbers, computed here from the seed's closed forms written out entry by entry
// (with the errata applied), in long double. The demo prints 10 significant digits.
TEST(Demo, ShowsTheSeedsKeyNumbers) {
  const CliResult r = run_cli({"demo"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string& out = r.out;
  const LD d = 3.141592653589793238462643383279502884L / 180;
  const auto zyx = [](LD psi, LD theta, LD phi) {  // seed section 3, R = Rz(psi) Ry(theta) Rx(phi)
    const LD cs = std::cos(psi), ss = std::sin(psi), ct = std::cos(theta), st = std::sin(theta),
             cp = std::cos(phi), sp = std::sin(phi);
    return Mat3<LD>::from_rows(cs * ct, cs * st * sp - ss * cp, cs * st * cp + ss * sp, ss * ct,
                               ss * st * sp + cs * cp, ss * st * cp - cs * sp, -st, ct * sp,
                               ct * cp);
  };
  const auto xyz = [](LD psi, LD theta, LD phi) {  // seed section 3, R = Rx(phi) Ry(theta) Rz(psi)
    const LD cs = std::cos(psi), ss = std::sin(psi), ct = std::cos(theta), st = std::sin(theta),
             cp = std::cos(phi), sp = std::sin(phi);
    return Mat3<LD>::from_rows(ct * cs, -ct * ss, st, sp * st * cs + cp * ss,
                               -sp * st * ss + cp * cs, -sp * ct, -cp * st * cs + sp * ss,
                               cp * st * ss + sp * cs, cp * ct);
  };
  // 10 significant digits printed: relative 1e-9 (absolute for values below 1 in matrices)
  const auto near = [](LD got, LD want) { return std::abs(got - want) <= 1e-9L * std::abs(want); };
  const auto expect_matrix = [&](const std::string& label, const Mat3<LD>& want) {
    const Mat3<LD> got = matrix_after(out, label);
    for (int k = 0; k < 9; ++k)
      EXPECT_TRUE(std::abs(got.m[k] - want.m[k]) <= 1e-9L)
          << label << " entry " << k << ": " << double(got.m[k]) << " vs " << double(want.m[k]);
  };
  const Mat3<LD> R = zyx(30 * d, 20 * d, 10 * d), Q = xyz(30 * d, 20 * d, 10 * d);
  expect_matrix("R_ZYX =", R);
  expect_matrix("R_XYZ =", Q);
  EXPECT_TRUE(near(number_after(out, "|R_ZYX - R_XYZ| (Frobenius) = "), frobenius_ld(R, Q)));
  // both branches (erratum E3): theta' = 180 - theta, psi and phi moved by 180
  EXPECT_TRUE(contains(out, "psi = 30  theta = 20  phi = 10")) << out;
  EXPECT_TRUE(contains(out, "psi = -150  theta = 160  phi = -170")) << out;
  // gimbal lock (erratum E4): theta = 90 fixes psi - phi = 40 - 15; theta = -90 fixes psi + phi
  expect_matrix("R_lock =", zyx(40 * d, 90 * d, 15 * d));
  EXPECT_TRUE(near(number_after(out, "psi - phi = "), 25)) << out;
  EXPECT_TRUE(near(number_after(out, "psi + phi = "), 55)) << out;
  EXPECT_TRUE(contains(out, "psi = 25  theta = 90  phi = 0")) << out;
  // small angles (erratum E2)
  const LD psi = 0.02L, theta = -0.01L, phi = 0.03L;
  const Mat3<LD> exact = zyx(psi, theta, phi);
  const Mat3<LD> first = Mat3<LD>::from_rows(1, -psi, theta, psi, 1, -phi, -theta, phi, 1);
  const Mat3<LD> second =
      Mat3<LD>::from_rows(1, phi * theta - psi, theta + phi * psi, psi, 1 + phi * theta * psi,
                          theta * psi - phi, -theta, phi, 1);
  expect_matrix("R_exact =", exact);
  expect_matrix("R_first =", first);
  expect_matrix("R_second =", second);
  // errors, to the 10 significant digits printed
  EXPECT_TRUE(near(number_after(out, "first-order error |R_first - R_exact| = "),
                   frobenius_ld(first, exact) + 0.0L));
  EXPECT_TRUE(near(number_after(out, "second-order error |R_second - R_exact| = "),
                   frobenius_ld(second, exact) + 0.0L));
  EXPECT_GT(frobenius_ld(first, exact), 1e-4);  // the forms are visibly approximate here
}

// ---- help ---------------------------------------------------------------------------------

TEST(Help, ListsRepsAndExamples) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"convert", "--help"}}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 0);
    for (const char* s : {"matrix", "euler:SEQ", "quat ", "quat:xyzw", "axisangle", "rotvec", "ZYX",
                          "zyx", "rzyx", "rpy", "--deg", "Examples:",
                          "gimbal convert --from euler:ZYX --to matrix --deg 30 20 10"})
      EXPECT_TRUE(contains(r.out, s)) << args[0] << " lacks " << s << "\n" << r.out;
  }
  const CliResult check = run_cli({"check", "--help"});
  EXPECT_EQ(check.status, 0);
  EXPECT_TRUE(contains(check.out, "Exit status")) << check.out;
}

}  // namespace
}  // namespace gimbal::test
