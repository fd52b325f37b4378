#pragma once
// Reads the numbers of one rotation from text as people paste it: plain rows separated by
// spaces, commas or newlines, NumPy's repr `array([[...]])`, MATLAB's `[a b c; d e f; g h i]`,
// JSON nested lists. Brackets only group (they must balance); `;` separates like a newline.
// Numbers are read with strtod (correctly rounded, C locale); NaN, infinity, hexadecimal and
// numbers too large for a double are rejected. Pure and exception-free.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gimbal::web {

struct PasteResult {
  bool ok = false;
  std::size_t count = 0;   ///< numbers read (also on error, up to the problem)
  std::string message;     ///< what and where, e.g. `value 3 ("x"), line 1, column 7: not a number`
  std::size_t offset = 0;  ///< 0-based byte offset of the problem in the text
  std::vector<std::string> tokens;  ///< each number as written (for its printed precision)
};

/// Reads exactly `expected` numbers from `text` into out[0 .. expected). `what` names the
/// numbers for the count message ("r11 r12 r13 r21 r22 r23 r31 r32 r33").
[[nodiscard]] PasteResult parse_pasted(std::string_view text, std::size_t expected,
                                       const std::string& what, double* out);

}  // namespace gimbal::web
