#pragma once
// Reads tests/data/euler_golden.csv (written by tests/data/make_euler_golden.py from SciPy and
// transforms3d; never regenerated at test time).
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gimbal/core/convention.hpp"

namespace gimbal::test {

struct GoldenRow {
  std::string kind;    ///< "forward" or "inverse"
  std::string source;  ///< "scipy" or "transforms3d"
  Convention convention;
  std::string convention_name;
  std::array<double, 3> angles{};
  std::array<double, 9> matrix{};  ///< row-major
};

inline std::vector<GoldenRow> read_golden() {
  std::ifstream in(std::string(GIMBAL_TEST_DATA_DIR) + "/euler_golden.csv");
  std::vector<GoldenRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string field;
    std::vector<std::string> f;
    while (std::getline(ss, field, ',')) f.push_back(field);
    if (f.size() != 15) continue;  // the test that reads rows checks the count
    GoldenRow r;
    r.kind = f[0];
    r.source = f[1];
    r.convention_name = f[2];
    const auto c = Convention::parse(f[2]);
    if (!c) continue;
    r.convention = *c;
    std::vector<double> v;
    for (std::size_t k = 3; k < 15; ++k) v.push_back(std::stod(f[k]));
    if (r.kind == "forward") {
      for (std::size_t k = 0; k < 3; ++k) r.angles[k] = v[k];
      for (std::size_t k = 0; k < 9; ++k) r.matrix[k] = v[3 + k];
    } else {
      for (std::size_t k = 0; k < 9; ++k) r.matrix[k] = v[k];
      for (std::size_t k = 0; k < 3; ++k) r.angles[k] = v[9 + k];
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace gimbal::test
