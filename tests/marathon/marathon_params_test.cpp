// The marathon's parameter set: the defaults (the shipped tuning) pass validate(), and every
// field's range is enforced at its boundaries, NaN included, with the error naming the field.
#include "stride/marathon/marathon_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core_errors.h"

namespace stride::marathon {
namespace {

class MarathonParamsTest : public test::CoreTest {};

// The value just outside `bound` (below it when `below`), or false when the field's type has
// none (a bool, or an integer bound at its type's limit).
template <class T>
bool just_outside(T bound, bool below, T& out) {
  if constexpr (std::is_same_v<T, bool>) {
    return false;
  } else if constexpr (std::is_floating_point_v<T>) {
    out = std::nextafter(
        bound, below ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity());
    return true;
  } else {
    if (bound == (below ? std::numeric_limits<T>::min() : std::numeric_limits<T>::max())) {
      return false;
    }
    out = below ? static_cast<T>(bound - 1) : static_cast<T>(bound + 1);
    return true;
  }
}

// Sets the field of `group` that `key` names.
template <class Group, class T>
void set_field(Group& group, const char* key, T value) {
  visit_params(group, [&](const char* name, auto& field, auto, auto) {
    if constexpr (std::is_same_v<std::remove_reference_t<decltype(field)>, T>) {
      if (std::strcmp(name, key) == 0) field = value;
    }
  });
}

// Checks every field of the group `group_of` picks from a MarathonParams: accepted on its
// bounds, refused just outside them (and as NaN), the refusal naming the field. Returns the
// bounds checked from outside.
template <class GroupOf>
int check_every_boundary(GroupOf group_of) {
  int checked = 0;
  MarathonParams defaults;
  visit_params(group_of(defaults), [&](const char* key, const auto& value, auto min, auto max) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(value)>>;
    for (const bool below : {true, false}) {
      MarathonParams p;
      set_field(group_of(p), key, below ? min : max);
      EXPECT_EQ(decision::first_out_of_range(group_of(p)), nullptr) << key << " on its bound";
      T outside{};
      if (!just_outside(below ? min : max, below, outside)) continue;
      set_field(group_of(p), key, outside);
      const char* bad = decision::first_out_of_range(group_of(p));
      EXPECT_TRUE(bad != nullptr && std::strcmp(bad, key) == 0) << key << " just outside";
      ++checked;
    }
    if constexpr (std::is_floating_point_v<T>) {
      MarathonParams p;
      set_field(group_of(p), key, std::numeric_limits<T>::quiet_NaN());
      const char* bad = decision::first_out_of_range(group_of(p));
      EXPECT_TRUE(bad != nullptr && std::strcmp(bad, key) == 0) << key << ": NaN";
    }
  });
  return checked;
}

TEST_F(MarathonParamsTest, TheDefaultsAreValid) {
  EXPECT_EQ(validate(MarathonParams{}), Status::kOk);
  EXPECT_EQ(decision::validate(decision::MotionSteps{}), Status::kOk);
}

TEST_F(MarathonParamsTest, EveryFieldIsRefusedJustOutsideItsRangeAndAcceptedOnIt) {
  int checked = 0;
  checked += check_every_boundary([](MarathonParams & p) -> auto& { return p.decision; });
  checked += check_every_boundary([](MarathonParams & p) -> auto& { return p.perception; });
  checked += check_every_boundary([](MarathonParams & p) -> auto& { return p.plan; });
  checked += check_every_boundary([](MarathonParams & p) -> auto& { return p.loop; });
  checked += check_every_boundary([](MarathonParams & p) -> auto& { return p.decision.steps; });
  EXPECT_GT(checked, 70);  // two bounds of some 40 fields (a bool and a uint8 at 255 have none)
}

TEST_F(MarathonParamsTest, ValidateNamesTheFieldOutOfRange) {
  MarathonParams p;
  p.decision.lookahead_m = 7.0f;
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(decision::validate(p.decision), Status::kOutOfRange);
  ASSERT_FALSE(reported().empty());
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(validate(p), Status::kInvalidArgument);
  p = MarathonParams{};
  p.loop.settle_s = std::nanf("");
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(validate(p.loop), Status::kOutOfRange);
  p = MarathonParams{};
  p.decision.steps.search_cycles_max = 0;
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(decision::validate(p.decision), Status::kOutOfRange);
}

TEST_F(MarathonParamsTest, BandsOutOfOrderAreRefused) {
  MarathonParams p;
  p.decision.warning_offset_m = 0.6f;  // inside its range, beyond the violation band
  EXPECT_FALSE(decision::bands_ordered(p.decision));
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(decision::validate(p.decision), Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::marathon
