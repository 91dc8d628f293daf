#include "stride/marathon/marathon_params.h"

namespace stride::marathon {

Status validate(const LoopParams& params) {
  if (const char* key = decision::first_out_of_range(params)) {
    return report_error(Status::kOutOfRange, key);
  }
  return Status::kOk;
}

Status validate(const MarathonParams& params) {
  if (decision::validate(params.decision) != Status::kOk ||
      decision::validate(params.perception) != Status::kOk ||
      decision::validate(params.plan) != Status::kOk || validate(params.loop) != Status::kOk) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

}  // namespace stride::marathon
