// The marathon's parameter file (data/marathon.yaml): the groups decision, perception, plan and
// loop of marathon::MarathonParams, read over the core's defaults.
//
// A key the file leaves out keeps its default (the defaults are the shipped tuning, so a file
// for an experiment need only name what it changes); a key the core does not know is an error,
// so a misspelt key cannot pass for a default silently. Every value is checked against its
// range (NaN and infinities refused); an error is one line naming the file, the key path and
// the valid range, e.g. "data/marathon.yaml: decision.lookahead_m: 7 is out of range [0.05, 2]".
#pragma once

#include <string>

#include "stride/marathon/marathon_params.h"

namespace stride::host {

/// Reads `path` over the defaults and checks the result (Error naming the file and key).
marathon::MarathonParams load_marathon_params(const std::string& path);

/// The same from YAML text; `where` (the file name) starts every error.
marathon::MarathonParams parse_marathon_params(const std::string& text, const std::string& where);

/// Checks every range and the decision's band order; Error "WHERE: GROUP.KEY: ..." otherwise.
void check_marathon_params(const marathon::MarathonParams& params, const std::string& where);

}  // namespace stride::host
