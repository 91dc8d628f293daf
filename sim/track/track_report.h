// What `stride-sim track` prints: a track's geometry, length, law check and marker poses as one
// JSON object (docs/tools.md "stride-sim track"), so a user can pick `render --pose` values and
// see what a track file resolves to before walking it.
#pragma once

#include <nlohmann/json.hpp>

#include "track/track.h"

namespace stride::sim {

/// The track's resolved pieces, markers, start, bounds and law check. Lengths in metres rounded
/// to the millimetre, angles in degrees rounded to a hundredth.
nlohmann::ordered_json track_report(const Track& track);

}  // namespace stride::sim
