// The marathon loop's looks as LCM telemetry (docs/formats.md channels): what the camera showed
// (STRIDE_VISION), what the decision chose (STRIDE_DECISION) and the plan behind it
// (STRIDE_PLAN). The robot and the simulator publish the same messages from the same code.
#pragma once

#include <cstdint>

#include "stride/decision/line_perception.h"
#include "stride/host/telemetry.h"
#include "stride/marathon/marathon_loop.h"

namespace stride::host {

/// Publishes one look of `loop` (tick.looked must be true; otherwise nothing is published),
/// stamped `utime` (microseconds), as frame number `frame`.
void publish_look(Telemetry& telemetry, std::int64_t utime, std::int32_t frame,
                  const marathon::MarathonLoop& loop, const marathon::MarathonLoopConfig& config,
                  const decision::PerceptionWork& work, const marathon::LoopTick& tick);

}  // namespace stride::host
