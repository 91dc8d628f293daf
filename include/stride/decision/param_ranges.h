// The marathon's parameter structs list their fields once, each with its key and valid range,
// in a visit_params(params, f) overload next to the struct: f(key, field, min, max) is called
// for every field, min and max of the field's type, the range closed. validate() checks the
// ranges through it and the host's loader (host/marathon_params.cpp) reads the keys through it,
// so a key, its field and its range are written in one place.
#pragma once

#include <type_traits>

namespace stride::decision {

/// The overloads of visit_params take `P&` for both a const and a mutable struct.
template <class P, class Params>
using if_params_t = std::enable_if_t<std::is_same_v<std::remove_const_t<P>, Params>>;

/// The key of the first field of `params` outside its range (NaN is outside every range), or
/// nullptr when all are inside.
template <class Params>
const char* first_out_of_range(const Params& params) {
  const char* bad = nullptr;
  visit_params(params, [&bad](const char* key, const auto& value, auto min, auto max) {
    if (bad == nullptr && !(value >= min && value <= max)) bad = key;
  });
  return bad;
}

}  // namespace stride::decision
