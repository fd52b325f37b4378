#pragma once
// The "Which convention is this?" panel: gimbal::identify (gimbal/ops/identify.hpp) on the
// page's rotation and three angles printed by other software.

#include <string>

#include "display.hpp"
#include "json.hpp"
#include "paste.hpp"
#include "rep.hpp"

namespace gimbal::web {

/// Writes the member "identify": {ok, message | groups, nearest, advice} for the rotation as
/// typed (`from`, its numbers and tokens; for REPs other than matrix and quaternion the core's
/// matrix, so `rotation` is only read then) and the `angles_text` the other software printed
/// (any paste format; their printed precision sets the tolerance). Each group: text (its
/// representative's description), members (the equivalent readings), residual (rad), fits,
/// software (programs documented to print it), calls ({library, code}).
void write_identify(Json& j, const cli::Rep& from, const double* values, const PasteResult& typed,
                    cli::Rotation& rotation, const std::string& angles_text,
                    const Display& display);

}  // namespace gimbal::web
