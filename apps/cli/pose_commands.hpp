#pragma once
// The pose commands: `gimbal convert` with a POSE on either side, `gimbal apply` (a pose to
// points or directions read from standard input), `gimbal compose` and `gimbal inverse`
// (one-offs, on poses and on rotations). docs/cli.md, "Poses".

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"

namespace CLI {
class App;
}

namespace gimbal::cli {

/// `gimbal convert` when --from or --to is a POSE (called by run_convert).
int run_pose_convert(const ConvertArgs& args);

/// The options of apply, compose and inverse, filled by CLI11.
struct PoseCommandArgs {
  CLI::App* apply = nullptr;
  CLI::App* compose = nullptr;
  CLI::App* inverse = nullptr;
  std::string pose, from, to, format = "csv", result_format = "text", on_error = "stop";
  std::vector<std::string> values;
  bool degrees = false, direction = false, invert = false, header = false, no_header = false;
  InputOptions input;
  TableOptions table;
  int digits = 0;
};

/// The json writers of `gimbal convert` (defined in convert.cpp), shared with the pose
/// output and `gimbal check`: a number as csv writes it (`digits` significant, 0: shortest
/// round trip), an array of them, a quoted string, the `"keep":{...},` member of a stream row
/// (nothing without kept columns or a table), and the member of one rotation REP
/// (`"quat_wxyz":[...]`, ...) as convert writes it.
void append_json_number(std::string& s, double v, int digits);
void append_json_array(std::string& s, const double* v, std::size_t n, int digits);
void append_json_string(std::string& s, std::string_view text);
void append_json_kept(std::string& s, const Table* table);
void append_json_rotation(std::string& s, const Rep& rep, Rotation& rotation, const ConvertArgs& a);

/// Adds the three subcommands to `app`; their arguments land in `args`.
void add_pose_commands(CLI::App& app, PoseCommandArgs& args);

/// The exit status of the pose subcommand that was given, or nothing when none was.
[[nodiscard]] std::optional<int> run_pose_commands(PoseCommandArgs& args);

}  // namespace gimbal::cli
