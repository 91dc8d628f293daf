// The loader of data/marathon.yaml: the shipped file holds every key and equals the core's
// defaults (so the two cannot drift), the motion library gives the decision's default motion
// steps, and every bad file is one line naming the file, the key path and the valid range.
#include "stride/host/marathon_params.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "stride/host/error.h"
#include "stride/host/marathon_setup.h"

namespace stride::host {
namespace {

const std::string kShipped = std::string(STRIDE_SOURCE_DIR) + "/data/marathon.yaml";

std::string write_temp(const std::string& text) {
  static int counter = 0;
  const std::string path = ::testing::TempDir() + "marathon_params_" + std::to_string(getpid()) +
                           "_" + std::to_string(counter++) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  try {
    parse_marathon_params(text, "params.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A number as YAML text that reads back as exactly `value`.
template <class T>
std::string yaml_text(T value) {
  std::ostringstream out;
  if constexpr (std::is_same_v<T, bool>) {
    out << (value ? "true" : "false");
  } else if constexpr (std::is_floating_point_v<T>) {
    out.precision(9);
    out << value;
  } else {
    out << +value;
  }
  return out.str();
}

// Calls f("group.key", group, key, field, min, max) for every key of the set.
template <class F>
void for_each_key(marathon::MarathonParams& params, F&& f) {
  marathon::visit_groups(params, [&](const char* group, auto& group_params) {
    visit_params(group_params, [&](const char* key, auto& field, auto min, auto max) {
      f(std::string(group) + "." + key, std::string(group), std::string(key), field, min, max);
    });
  });
}

// The value of the field `path` (group.key) names in `params`.
template <class T>
T field_at(marathon::MarathonParams params, const std::string& path) {
  T out{};
  for_each_key(params, [&](const std::string& at, const std::string&, const std::string&,
                           auto& field, auto, auto) {
    if constexpr (std::is_same_v<std::remove_reference_t<decltype(field)>, T>) {
      if (at == path) out = field;
    }
  });
  return out;
}

TEST(MarathonParamsFile, TheShippedFileHoldsEveryKeyAndEqualsTheCoreDefaults) {
  const YAML::Node root = YAML::LoadFile(kShipped);
  const marathon::MarathonParams loaded = load_marathon_params(kShipped);
  marathon::MarathonParams defaults;
  int keys = 0;
  for_each_key(defaults, [&](const std::string& path, const std::string& group,
                             const std::string& key, auto& field, auto, auto) {
    EXPECT_TRUE(root[group] && root[group][key]) << path << " is missing from " << kShipped;
    using T = std::remove_reference_t<decltype(field)>;
    EXPECT_EQ(field_at<T>(loaded, path), field)
        << path << ": the shipped file and the core's default differ";
    ++keys;
  });
  EXPECT_EQ(keys, 43);
  EXPECT_EQ(marathon::validate(loaded), Status::kOk);
}

TEST(MarathonParamsFile, TheHit2LibraryGivesTheDefaultMotionSteps) {
  const MarathonLibrary lib =
      load_marathon_library(std::string(STRIDE_SOURCE_DIR) + "/data/motions/hit2.yaml");
  const marathon::MarathonParams params = load_marathon_params(kShipped);
  const decision::ControllerConfig controller = make_marathon_controller(lib, params, "hit2.yaml");
  const decision::MotionSteps defaults;
  EXPECT_EQ(controller.decision.steps.forward_step_m, defaults.forward_step_m);
  EXPECT_EQ(controller.decision.steps.side_step_m, defaults.side_step_m);
  EXPECT_EQ(controller.decision.steps.gap_turn_cycles, defaults.gap_turn_cycles);
  EXPECT_EQ(controller.decision.steps.search_cycles_max, defaults.search_cycles_max);
  // The step back is the library's backward, as measured.
  EXPECT_NEAR(controller.decision.steps.step_back_m, 0.110f, 0.005f);
  EXPECT_TRUE(controller.plan.use_planner);
}

// The shipped library has a motion of every intent's name (the step back's is "backward").
TEST(MarathonParamsFile, EveryIntentButStopPlaysTheLibraryMotionOfItsName) {
  const MarathonLibrary lib =
      load_marathon_library(std::string(STRIDE_SOURCE_DIR) + "/data/motions/hit2.yaml");
  const decision::ControllerConfig controller =
      make_marathon_controller(lib, load_marathon_params(kShipped), "hit2.yaml");
  for (std::size_t k = 0; k < decision::kIntentCount; ++k) {
    const auto intent = static_cast<decision::Intent>(k);
    const std::int16_t entry = controller.intent_motion[k];
    const char* name = decision::intent_motion_name(intent);
    if (intent == decision::Intent::kStop) {
      EXPECT_EQ(name, nullptr);
      continue;
    }
    ASSERT_NE(name, nullptr) << decision::to_string(intent);
    ASSERT_NE(entry, decision::kNoMotion) << name;
    EXPECT_STREQ(lib.motion(entry).name.data(), name);
  }
}

// The chained library's start and stop are the loop's bridges, found by their chain field and
// kept out of the planner's table; a standing motion costs the bridges around it too.
TEST(MarathonParamsFile, TheChainedLibraryGivesTheLoopItsStartAndStop) {
  const MarathonLibrary lib =
      load_marathon_library(std::string(STRIDE_SOURCE_DIR) + "/data/motions/hit2.yaml");
  ASSERT_NE(lib.walk_start, nullptr);
  ASSERT_NE(lib.walk_stop, nullptr);
  EXPECT_STREQ(lib.walk_start->name.data(), "walk_start");
  EXPECT_STREQ(lib.walk_stop->name.data(), "walk_stop");
  const float bridges = lib.walk_start->energy + lib.walk_stop->energy;
  bool stands = false;
  for (std::size_t entry = 0; entry < lib.table.size(); ++entry) {
    const gait::Motion& m = lib.motion(static_cast<std::int16_t>(entry));
    EXPECT_NE(&m, lib.walk_start);
    EXPECT_NE(&m, lib.walk_stop);
    const float extra = m.chain == gait::Chain::kStand ? bridges : 0.0f;
    stands = stands || m.chain == gait::Chain::kStand;
    EXPECT_FLOAT_EQ(lib.table[entry].energy, m.energy + extra) << m.name.data();
  }
  EXPECT_TRUE(stands);
  const decision::ControllerConfig controller =
      make_marathon_controller(lib, load_marathon_params(kShipped), "hit2.yaml");
  EXPECT_EQ(&start_motion(lib, controller), lib.walk_start) << "it starts standing";
  const MarathonVision vision;
  const marathon::MarathonLoopConfig loop =
      make_marathon_loop_config(lib, controller, vision, marathon::LoopParams{}, 0.01f, "x");
  EXPECT_EQ(loop.walk_start, lib.walk_start);
  EXPECT_EQ(loop.walk_stop, lib.walk_stop);
}

TEST(MarathonParamsFile, AMissingKeyKeepsItsDefaultAndAnEmptyFileIsTheDefaults) {
  const marathon::MarathonParams p = parse_marathon_params("decision:\n  lookahead_m: 0.6\n", "x");
  EXPECT_FLOAT_EQ(p.decision.lookahead_m, 0.6f);
  EXPECT_EQ(p.decision.lookahead_open_m, marathon::MarathonParams{}.decision.lookahead_open_m);
  EXPECT_EQ(parse_marathon_params("", "x").loop.settle_s, marathon::LoopParams{}.settle_s);
}

TEST(MarathonParamsFile, EveryKeyIsAcceptedOnItsBoundsAndRefusedJustOutsideNamingKeyAndRange) {
  marathon::MarathonParams defaults;
  int refused = 0;
  for_each_key(defaults, [&](const std::string& path, const std::string& group,
                             const std::string& key, auto& field, auto min, auto max) {
    using T = std::remove_reference_t<decltype(field)>;
    const auto file = [&](const std::string& value) {
      return group + ":\n  " + key + ": " + value + "\n";
    };
    for (const bool below : {true, false}) {
      const T bound = below ? min : max;
      // A bound may break the bands' order (decision.correction_offset_m at 0.5): that is
      // another error, which names the band.
      const std::string on_bound = error_of(file(yaml_text(bound)));
      EXPECT_TRUE(on_bound.empty() || on_bound.find("must lie above") != std::string::npos)
          << path << " on its bound: " << on_bound;
      if constexpr (std::is_same_v<T, bool>) continue;
      std::string outside;
      if constexpr (std::is_floating_point_v<T>) {
        outside = yaml_text(std::nextafter(bound, below ? -1e30f : 1e30f));
      } else {
        outside = std::to_string(static_cast<long long>(bound) + (below ? -1 : 1));
      }
      const std::string error = error_of(file(outside));
      EXPECT_EQ(error.rfind("params.yaml: " + path + ": ", 0), 0u) << error;
      EXPECT_NE(error.find(" is out of range ["), std::string::npos) << error;
      EXPECT_EQ(error.find('\n'), std::string::npos) << error;
      ++refused;
    }
  });
  EXPECT_EQ(refused, 84);  // two bounds of 42 numbers (use_planner is a bool)
}

TEST(MarathonParamsFile, TheMessageGivesTheRangeAsItIsWritten) {
  EXPECT_EQ(error_of("decision:\n  lookahead_m: 7\n"),
            "params.yaml: decision.lookahead_m: 7 is out of range [0.05, 2]");
  EXPECT_EQ(error_of("decision:\n  line_streak_min: 300\n"),
            "params.yaml: decision.line_streak_min: 300 is out of range [1, 255]");
  EXPECT_EQ(error_of("plan:\n  horizon: 0\n"),
            "params.yaml: plan.horizon: 0 is out of range [1, 8]");
}

TEST(MarathonParamsFile, NanAndInfinityAreRefused) {
  for (const char* value : {".nan", ".inf", "-.inf", "nan", "1e40"}) {
    const std::string error = error_of(std::string("loop:\n  settle_s: ") + value + "\n");
    EXPECT_NE(error.find("params.yaml: loop.settle_s: "), std::string::npos) << value;
    EXPECT_NE(error.find("is not a finite number (range [0, 2])"), std::string::npos)
        << value << ": " << error;
  }
}

TEST(MarathonParamsFile, UnknownKeysAndGroupsAreErrorsNamingThem) {
  EXPECT_EQ(error_of("decision:\n  lookahed_m: 0.5\n"),
            "params.yaml: decision.lookahed_m: unknown key");
  EXPECT_EQ(error_of("decision:\n  forward_step_m: 0.3\n"),
            "params.yaml: decision.forward_step_m: unknown key")
      << "the motion steps come from the library, not the file";
  EXPECT_NE(error_of("gait:\n  speed: 1\n").find("params.yaml: gait: unknown group"),
            std::string::npos);
}

TEST(MarathonParamsFile, WrongTypesAreErrorsNamingKeyAndRange) {
  EXPECT_EQ(error_of("decision:\n  lookahead_m: far\n"),
            "params.yaml: decision.lookahead_m: 'far' is not a number (range [0.05, 2])");
  EXPECT_EQ(error_of("decision:\n  gap_cycles_max: 12.5\n"),
            "params.yaml: decision.gap_cycles_max: '12.5' is not an integer (range [1, 1000])");
  EXPECT_EQ(error_of("plan:\n  use_planner: 1\n"),
            "params.yaml: plan.use_planner: '1' is not true or false (range [false, true])");
  EXPECT_EQ(error_of("loop:\n  settle_s: [1, 2]\n"),
            "params.yaml: loop.settle_s: a non-scalar is not a number (range [0, 2])");
  EXPECT_EQ(error_of("loop: 3\n"), "params.yaml: loop: expected a mapping of keys");
  EXPECT_EQ(error_of("- 1\n"), "params.yaml: expected a mapping of groups at the top");
  EXPECT_NE(error_of("decision: [\n").find("params.yaml: not valid YAML"), std::string::npos);
}

TEST(MarathonParamsFile, BandsOutOfOrderNameTheBands) {
  EXPECT_EQ(error_of("decision:\n  warning_offset_m: 0.6\n"),
            "params.yaml: decision.warning_offset_m: 0.6 must lie above "
            "decision.correction_offset_m (0.05) and below decision.violation_offset_m (0.5)");
}

TEST(MarathonParamsFile, AMissingFileIsAnErrorNamingIt) {
  try {
    load_marathon_params("/no/such/marathon.yaml");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/marathon.yaml: cannot open"), std::string::npos)
        << e.what();
  }
  const std::string path = write_temp("plan:\n  pos_tol_m: -1\n");
  try {
    load_marathon_params(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": plan.pos_tol_m: -1 is out of range [0, 1]");
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace stride::host
