// The local planners of docs/method.md §8: the exact planner against brute-force enumeration (same
// energy, same sequence, same tie-breaking), the fallback when nothing reaches, the node budget's
// best-so-far answers, the random planner's promises (never better than exact, optimal on easy
// goals with a generous budget, repeatable), the integer arithmetic against float, and the
// error paths.
#include "stride/planner/local_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "brute_force_planner.h"
#include "core_errors.h"

namespace stride::planner {
namespace {

using math::deg_to_rad;
using math::Pose2;
using test::brute_force_plan;
using test::Candidate;

// Under qemu-arm with soft float the oracle is ~50x slower: fewer and shorter cases there.
#if defined(__arm__)
constexpr int kOracleCases = 150;  // horizons 1..4: about 2 s under qemu-arm
constexpr std::size_t kOracleMaxHorizon = 4;
constexpr int kRandomCases = 40;
#else
constexpr int kOracleCases = 400;
constexpr std::size_t kOracleMaxHorizon = 5;
constexpr int kRandomCases = 120;
#endif

// The six basic motions of the paper (docs/method.md §8), HIT-2-sized.
const std::array<BasicMotion, 6> kPaperMotions = {{
    {0.06f, 0.0f, 0.0f, 0.8f, 12.0f},              // 0 forward
    {-0.04f, 0.0f, 0.0f, 0.8f, 11.0f},             // 1 backward
    {0.0f, 0.03f, 0.0f, 0.8f, 10.0f},              // 2 left
    {0.0f, -0.03f, 0.0f, 0.8f, 10.0f},             // 3 right
    {0.0f, 0.0f, deg_to_rad(20.0f), 0.8f, 9.0f},   // 4 turn left
    {0.0f, 0.0f, deg_to_rad(-20.0f), 0.8f, 9.0f},  // 5 turn right
}};

MotionTable table_of(const std::vector<BasicMotion>& motions) {
  return MotionTable{motions.data(), motions.size()};
}
template <std::size_t N>
MotionTable table_of(const std::array<BasicMotion, N>& motions) {
  return MotionTable{motions.data(), N};
}

PlanRequest request_for(float x_m, float y_m, float theta_deg, std::size_t horizon) {
  PlanRequest r;
  r.goal = Pose2{x_m, y_m, deg_to_rad(theta_deg)};
  r.horizon = horizon;
  return r;
}

std::vector<std::uint8_t> sequence_of(const Plan& p) {
  return std::vector<std::uint8_t>(p.motion.begin(), p.motion.begin() + p.count);
}
std::vector<std::uint8_t> sequence_of(const Candidate& c) {
  return std::vector<std::uint8_t>(c.motions.begin(), c.motions.begin() + c.count);
}

// The plan's reported pose, energy and flags follow from its own motion list.
::testing::AssertionResult self_consistent(const MotionTable& table, const PlanRequest& request,
                                           const Plan& plan) {
  std::int64_t energy = 0;
  for (std::size_t i = 0; i < plan.count; ++i) {
    if (plan.motion[i] >= table.count) return ::testing::AssertionFailure() << "bad index";
    energy += energy_units(table.motions[plan.motion[i]].energy);
  }
  const FixedPose pose = end_pose(table, plan.motion.data(), plan.count);
  const GoalRule rule = make_goal_rule(request);
  const GoalError e = goal_error(pose, rule);
  if (plan.count > request.horizon) return ::testing::AssertionFailure() << "too long";
  if (energy != plan.energy_units || plan.energy != energy_of_units(energy)) {
    return ::testing::AssertionFailure() << "energy " << plan.energy;
  }
  if (pose.x_um != plan.end_fixed.x_um || pose.y_um != plan.end_fixed.y_um ||
      pose.theta_bam != plan.end_fixed.theta_bam) {
    return ::testing::AssertionFailure() << "end pose differs";
  }
  const Pose2 shown = to_float(pose);
  if (shown.x_m != plan.end_pose.x_m || shown.y_m != plan.end_pose.y_m ||
      shown.theta_rad != plan.end_pose.theta_rad) {
    return ::testing::AssertionFailure() << "end pose in metres differs";
  }
  if (e.reached != plan.reached || miss_um(e, rule) != plan.miss_um) {
    return ::testing::AssertionFailure() << "reached/miss differ";
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_answer(const Plan& plan, const Candidate& oracle) {
  if (plan.reached != oracle.error.reached || plan.energy_units != oracle.energy ||
      sequence_of(plan) != sequence_of(oracle) || plan.miss_um != oracle.miss_um ||
      plan.status != PlanStatus::kExact) {
    auto failure = ::testing::AssertionFailure();
    failure << "planner: reached " << plan.reached << " energy " << plan.energy << " miss "
            << plan.miss_um << " status " << static_cast<int>(plan.status) << " seq";
    for (auto k : sequence_of(plan)) failure << " " << int{k};
    failure << "; oracle: reached " << oracle.error.reached << " energy " << oracle.energy
            << " miss " << oracle.miss_um << " seq";
    for (auto k : sequence_of(oracle)) failure << " " << int{k};
    return failure;
  }
  return ::testing::AssertionSuccess();
}

// A random library of `n` motions. Quantised libraries (steps on a grid, integer energies) make
// exact energy ties common, so the tie rules are exercised; continuous ones are generic.
std::vector<BasicMotion> random_library(std::mt19937& rng, std::size_t n, bool quantised) {
  std::vector<BasicMotion> motions(n);
  std::uniform_real_distribution<float> step(-0.08f, 0.08f);
  std::uniform_real_distribution<float> turn(-0.6f, 0.6f);
  std::uniform_real_distribution<float> energy(1.0f, 20.0f);
  std::uniform_int_distribution<int> grid(-2, 2);
  std::uniform_int_distribution<int> joules(1, 6);
  std::uniform_int_distribution<int> kind(0, 3);
  for (auto& m : motions) {
    if (quantised) {
      m.dx_m = 0.03f * static_cast<float>(grid(rng));
      m.dy_m = 0.03f * static_cast<float>(grid(rng) / 2);
      m.dtheta_rad = deg_to_rad(15.0f * static_cast<float>(grid(rng)));
      m.energy = static_cast<float>(joules(rng));
    } else {
      const int k = kind(rng);  // pure steps, pure turns, and mixed motions
      m.dx_m = k == 1 ? 0.0f : step(rng);
      m.dy_m = k == 1 ? 0.0f : 0.5f * step(rng);
      m.dtheta_rad = k == 0 ? 0.0f : turn(rng);
      m.energy = energy(rng);
    }
    m.duration_s = 0.8f;
  }
  return motions;
}

// A goal: near the end of a random sequence (mostly reachable) or anywhere (often not).
PlanRequest random_request(std::mt19937& rng, const MotionTable& table, std::size_t horizon) {
  PlanRequest r;
  r.horizon = horizon;
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  if (std::uniform_int_distribution<int>(0, 2)(rng) != 0) {
    std::uniform_int_distribution<std::size_t> pick(0, table.count - 1);
    std::uniform_int_distribution<std::size_t> length(1, horizon);
    Pose2 pose;
    for (std::size_t i = length(rng); i > 0; --i) {
      const BasicMotion& m = table.motions[pick(rng)];
      pose = math::compose(pose, Pose2{m.dx_m, m.dy_m, m.dtheta_rad});
    }
    r.goal = Pose2{pose.x_m + 0.02f * unit(rng), pose.y_m + 0.02f * unit(rng),
                   math::wrap_angle(pose.theta_rad + 0.1f * unit(rng))};
  } else {
    r.goal = Pose2{0.4f * unit(rng), 0.4f * unit(rng), math::kPi * unit(rng)};
  }
  r.pos_tol_m = std::uniform_real_distribution<float>(0.0f, 0.05f)(rng);
  r.angle_tol_rad = std::uniform_real_distribution<float>(0.0f, 0.3f)(rng);
  r.angle_weight_m_per_rad = std::uniform_real_distribution<float>(0.0f, 0.5f)(rng);
  return r;
}

class LocalPlannerTest : public stride::test::CoreTest {};

TEST_F(LocalPlannerTest, WalksForwardTwiceForAGoalTwoStepsAhead) {
  Plan plan;
  const PlanRequest request = request_for(0.12f, 0.0f, 0.0f, 3);
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_TRUE(plan.reached);
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{0, 0}));
  EXPECT_FLOAT_EQ(plan.energy, 24.0f);
  EXPECT_TRUE(self_consistent(table_of(kPaperMotions), request, plan));
}

TEST_F(LocalPlannerTest, AGoalWithinToleranceNeedsNoMotion) {
  Plan plan;
  const PlanRequest request = request_for(0.01f, -0.01f, 5.0f, 3);
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_TRUE(plan.reached);
  EXPECT_EQ(plan.count, 0u);
  EXPECT_EQ(plan.energy, 0.0f);
  Plan random;
  ASSERT_TRUE(ok(plan_random(table_of(kPaperMotions), request, RandomPlannerParams{}, random)));
  EXPECT_TRUE(random.reached);
  EXPECT_EQ(random.count, 0u);
}

TEST_F(LocalPlannerTest, TurnsThenStepsWhenTheGoalIsOffToTheSide) {
  // 40 deg left and 0.06 m ahead along the new heading: turn, turn, forward (30 J) beats
  // anything with side steps.
  const float h = deg_to_rad(40.0f);
  PlanRequest request = request_for(0.06f * std::cos(h), 0.06f * std::sin(h), 40.0f, 4);
  request.pos_tol_m = 0.01f;
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_TRUE(plan.reached);
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{4, 4, 0}));
  EXPECT_FLOAT_EQ(plan.energy, 30.0f);
}

TEST_F(LocalPlannerTest, EqualEnergyGoesToFewerMotions) {
  // A double step costs exactly two single steps: the one-motion sequence wins.
  const std::array<BasicMotion, 3> motions = {{
      {0.05f, 0.0f, 0.0f, 0.8f, 2.0f},  // 0 single step
      {0.0f, 0.0f, 0.3f, 0.8f, 1.0f},   // 1 turn (a distraction)
      {0.10f, 0.0f, 0.0f, 1.2f, 4.0f},  // 2 double step
  }};
  PlanRequest request = request_for(0.10f, 0.0f, 0.0f, 3);
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(motions), request, plan)));
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{2}));
  EXPECT_EQ(plan.energy, 4.0f);
}

TEST_F(LocalPlannerTest, EqualEnergyAndLengthGoesToLowerIndices) {
  // Two identical forward steps and a left step: [0, 2] and [2, 0] end at the same place for the
  // same energy as [1, 2] and [2, 1]; the lexicographically smallest, [0, 2], wins.
  const std::array<BasicMotion, 3> motions = {{
      {0.05f, 0.0f, 0.0f, 0.8f, 3.0f},
      {0.05f, 0.0f, 0.0f, 0.8f, 3.0f},
      {0.0f, 0.05f, 0.0f, 0.8f, 3.0f},
  }};
  PlanRequest request = request_for(0.05f, 0.05f, 0.0f, 2);
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(motions), request, plan)));
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{0, 2}));
  // And the tie among ties is the oracle's too.
  EXPECT_TRUE(same_answer(plan, brute_force_plan(table_of(motions), request)));
}

TEST_F(LocalPlannerTest, AnUnreachableGoalGetsTheNearestSequence) {
  // 1 m ahead with 3 motions: nothing reaches; three forward steps end nearest.
  const PlanRequest request = request_for(1.0f, 0.0f, 0.0f, 3);
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_FALSE(plan.reached);
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{0, 0, 0}));
  EXPECT_NEAR(plan.miss, 1.0f - 0.18f, 1e-5f);
  EXPECT_TRUE(self_consistent(table_of(kPaperMotions), request, plan));
}

TEST_F(LocalPlannerTest, NearestTiesGoToLeastEnergy) {
  // 1 m ahead in 2 motions is out of reach; a second forward step, identical but cheaper, makes
  // [0,0], [0,6], [6,0] and [6,6] equally near, and the cheapest, [6,6], wins.
  std::vector<BasicMotion> motions(kPaperMotions.begin(), kPaperMotions.end());
  motions.push_back(kPaperMotions[0]);
  motions.back().energy = 11.5f;
  const PlanRequest request = request_for(1.0f, 0.0f, 0.0f, 2);
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(motions), request, plan)));
  EXPECT_FALSE(plan.reached);
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{6, 6}));
  EXPECT_TRUE(same_answer(plan, brute_force_plan(table_of(motions), request)));
}

TEST_F(LocalPlannerTest, TheAngleWeightDecidesBetweenPositionAndHeading) {
  // Goal 0.06 m ahead and turned 40 deg, one motion: forward fixes the position, a turn helps
  // the heading by 20 deg = 0.349 rad. With weight w, forward misses 0.698 w, a turn 0.06 +
  // 0.349 w: the turn wins when w < 0.172 m/rad.
  PlanRequest request = request_for(0.06f, 0.0f, 40.0f, 1);
  Plan plan;
  request.angle_weight_m_per_rad = 0.3f;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{4}));
  request.angle_weight_m_per_rad = 0.1f;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{0}));
}

TEST_F(LocalPlannerTest, TheSameMotionsInAnotherOrderTieExactly) {
  // Three straight steps whose permutations, and nothing else of up to three steps, reach
  // 0.63 m within 0.03 m. In float, left to right, the order 1, 2, 0 sums to 23.1549988 and
  // 0, 1, 2 to 23.1550007; in micro-units every order is the same energy, so the tie rule takes
  // the lowest indices.
  const std::vector<BasicMotion> steps = {{0.11f, 0.0f, 0.0f, 1.0f, 18.719f},
                                          {0.23f, 0.0f, 0.0f, 1.0f, 1.002f},
                                          {0.29f, 0.0f, 0.0f, 1.0f, 3.434f}};
  ASSERT_LT((steps[1].energy + steps[2].energy) + steps[0].energy,
            (steps[0].energy + steps[1].energy) + steps[2].energy);
  const PlanRequest request = request_for(0.63f, 0.0f, 0.0f, 3);
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(steps), request, plan)));
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{0, 1, 2}));
  EXPECT_TRUE(same_answer(plan, brute_force_plan(table_of(steps), request)));
  Plan random;
  ASSERT_TRUE(ok(plan_random(table_of(steps), request, RandomPlannerParams{}, random)));
  EXPECT_EQ(sequence_of(random), (std::vector<std::uint8_t>{0, 1, 2}));
}

TEST_F(LocalPlannerTest, ExactEqualsBruteForceOnRandomLibrariesAndGoals) {
  std::mt19937 rng(20261213);
  int reached = 0;
  int fallback = 0;
  for (int trial = 0; trial < kOracleCases; ++trial) {
    const std::size_t n = 6 + static_cast<std::size_t>(trial % 3);  // 6, 7, 8 motions
    const bool quantised = trial % 2 == 1;
    const auto motions = random_library(rng, n, quantised);
    const MotionTable table = table_of(motions);
    const std::size_t horizon = 1 + static_cast<std::size_t>(trial) % kOracleMaxHorizon;
    const PlanRequest request = random_request(rng, table, horizon);
    Plan plan;
    ASSERT_TRUE(ok(plan_exact(table, request, plan)));
    std::size_t enumerated = 0;
    const Candidate oracle = brute_force_plan(table, request, &enumerated);
    ASSERT_TRUE(same_answer(plan, oracle)) << "trial " << trial << " horizon " << horizon;
    ASSERT_TRUE(self_consistent(table, request, plan)) << "trial " << trial;
    // Pruning never costs more than enumerating (twice, plus a greedy walk, when the fallback
    // search runs too).
    EXPECT_LE(plan.evaluated, oracle.error.reached ? enumerated : 2 * enumerated + horizon * n);
    (oracle.error.reached ? reached : fallback) += 1;
  }
  // Both rules were exercised, each in a good share of the cases.
  EXPECT_GT(reached, kOracleCases / 4);
  EXPECT_GT(fallback, kOracleCases / 10);
}

TEST_F(LocalPlannerTest, ExactEqualsBruteForceWhenSomeMotionsAreRuledOut) {
  std::mt19937 rng(20261217);
  int restricted = 0;  // answers that the full set of motions would have changed
  for (int trial = 0; trial < kOracleCases / 2; ++trial) {
    const std::size_t n = 6 + static_cast<std::size_t>(trial % 3);
    const auto motions = random_library(rng, n, trial % 2 == 1);
    const MotionTable table = table_of(motions);
    const std::size_t horizon = 1 + static_cast<std::size_t>(trial) % kOracleMaxHorizon;
    PlanRequest request = random_request(rng, table, horizon);
    const Candidate unrestricted = brute_force_plan(table, request);
    std::uniform_int_distribution<std::uint32_t> mask(1u, (std::uint32_t{1} << n) - 1u);
    request.first_motions = mask(rng);
    if (trial % 2 == 0) request.motions = mask(rng) | request.first_motions;
    Plan plan;
    ASSERT_TRUE(ok(plan_exact(table, request, plan)));
    const Candidate oracle = brute_force_plan(table, request);
    ASSERT_TRUE(same_answer(plan, oracle)) << "trial " << trial << " horizon " << horizon;
    if (plan.count > 0) {
      EXPECT_TRUE(may_open_with(request, plan.motion[0])) << "trial " << trial;
    }
    for (std::size_t i = 1; i < plan.count; ++i) {
      EXPECT_TRUE(may_hold(request, plan.motion[i])) << "trial " << trial;
    }
    RandomPlannerParams params;
    params.seed = static_cast<std::uint64_t>(trial);
    params.samples = 300;
    Plan random;
    ASSERT_TRUE(ok(plan_random(table, request, params, random)));
    if (random.count > 0) {
      EXPECT_TRUE(may_open_with(request, random.motion[0])) << "trial " << trial;
    }
    for (std::size_t i = 1; i < random.count; ++i) {
      EXPECT_TRUE(may_hold(request, random.motion[i])) << "trial " << trial;
    }
    if (!same_answer(plan, unrestricted)) ++restricted;
  }
  EXPECT_GT(restricted, kOracleCases / 10);
}

TEST_F(LocalPlannerTest, ExactEqualsTheUnprunedWalkAtTheMaximumHorizon) {
  // Horizons 6..kMaxHorizon with small libraries: a fixed one with a zero-energy turn and a
  // mixed motion (the corners of the bounds), and random 4-motion ones.
  std::mt19937 rng(7);
  const std::vector<BasicMotion> fixed = {
      {0.05f, 0.0f, 0.0f, 0.8f, 2.0f},
      {0.0f, 0.0f, 0.4f, 0.8f, 0.0f},
      {0.02f, 0.02f, -0.2f, 0.8f, 1.0f},
  };
#if defined(__arm__)
  constexpr int kCases = 4;
#else
  constexpr int kCases = 60;
#endif
  for (int trial = 0; trial < kCases; ++trial) {
    const auto motions = trial % 2 == 0 ? fixed : random_library(rng, 4, trial % 4 == 1);
    const std::size_t horizon = trial % 2 == 0 ? config::kMaxHorizon : 6;
    const PlanRequest request = random_request(rng, table_of(motions), horizon);
    Plan plan;
    ASSERT_TRUE(ok(plan_exact(table_of(motions), request, plan)));
    EXPECT_TRUE(same_answer(plan, test::exhaustive_dfs_plan(table_of(motions), request)))
        << "trial " << trial;
  }
}

TEST_F(LocalPlannerTest, PruningCutsTheSearchOnTypicalGoals) {
  // Horizon 6 with the paper's six motions: 55987 sequences; branch and bound looks at a
  // small fraction for a reachable goal.
  const PlanRequest request = request_for(0.2f, 0.05f, 30.0f, 6);
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_TRUE(plan.reached);
  EXPECT_LT(plan.evaluated, 55987u / 10u);
}

TEST_F(LocalPlannerTest, RandomIsNeverBetterThanExact) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < kRandomCases; ++trial) {
    const auto motions =
        random_library(rng, 6 + static_cast<std::size_t>(trial % 3), trial % 2 == 1);
    const MotionTable table = table_of(motions);
    const PlanRequest request = random_request(rng, table, 1 + static_cast<std::size_t>(trial % 4));
    Plan exact;
    Plan random;
    RandomPlannerParams params;
    params.seed = static_cast<std::uint64_t>(trial);
    params.samples = 300;
    ASSERT_TRUE(ok(plan_exact(table, request, exact)));
    ASSERT_TRUE(ok(plan_random(table, request, params, random)));
    ASSERT_TRUE(self_consistent(table, request, random)) << "trial " << trial;
    EXPECT_LE(random.evaluated, params.samples);
    if (random.reached) {
      ASSERT_TRUE(exact.reached) << "trial " << trial;
      EXPECT_GE(random.energy, exact.energy) << "trial " << trial;
    } else if (!exact.reached) {
      EXPECT_GE(random.miss, exact.miss) << "trial " << trial;
    }
  }
}

TEST_F(LocalPlannerTest, RandomFindsTheOptimumOnEasyGoalsWithAGenerousBudget) {
  struct Goal {
    float x_m, y_m, theta_deg;
    std::size_t horizon;
  };
  const Goal goals[] = {{0.12f, 0.0f, 0.0f, 3},   {0.06f, 0.0f, 0.0f, 2},  {0.0f, 0.06f, 0.0f, 3},
                        {0.0f, 0.0f, 40.0f, 3},   {0.0f, 0.0f, -60.0f, 3}, {-0.08f, 0.0f, 0.0f, 3},
                        {0.06f, -0.03f, 0.0f, 3}, {0.18f, 0.0f, 0.0f, 3}};
  for (const Goal& g : goals) {
    const PlanRequest request = request_for(g.x_m, g.y_m, g.theta_deg, g.horizon);
    Plan exact;
    Plan random;
    RandomPlannerParams params;
    params.seed = 12345;
    params.samples = 20000;
    ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, exact)));
    ASSERT_TRUE(ok(plan_random(table_of(kPaperMotions), request, params, random)));
    ASSERT_TRUE(exact.reached);
    EXPECT_TRUE(random.reached) << g.x_m << "," << g.y_m << "," << g.theta_deg;
    EXPECT_EQ(random.energy, exact.energy) << g.x_m << "," << g.y_m << "," << g.theta_deg;
    EXPECT_EQ(sequence_of(random), sequence_of(exact));
  }
}

TEST_F(LocalPlannerTest, RandomRepeatsWithTheSameSeed) {
  const PlanRequest request = request_for(0.15f, 0.04f, 25.0f, 4);
  RandomPlannerParams params;
  params.samples = 500;
  bool any_difference = false;
  Plan first_of_seed1;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    params.seed = seed;
    Plan a;
    Plan b;
    ASSERT_TRUE(ok(plan_random(table_of(kPaperMotions), request, params, a)));
    ASSERT_TRUE(ok(plan_random(table_of(kPaperMotions), request, params, b)));
    EXPECT_EQ(sequence_of(a), sequence_of(b));
    EXPECT_EQ(a.energy, b.energy);
    EXPECT_EQ(a.evaluated, b.evaluated);
    EXPECT_EQ(a.reached, b.reached);
    if (seed == 1u) {
      first_of_seed1 = a;
    } else if (sequence_of(a) != sequence_of(first_of_seed1) ||
               a.reached != first_of_seed1.reached) {
      any_difference = true;
    }
  }
  // The seed matters at all (with a small budget some seeds end elsewhere)...
  params.samples = 12;
  for (std::uint64_t seed = 1; seed < 40 && !any_difference; ++seed) {
    params.seed = seed;
    Plan a;
    ASSERT_TRUE(ok(plan_random(table_of(kPaperMotions), request, params, a)));
    if (sequence_of(a) != sequence_of(first_of_seed1)) any_difference = true;
  }
  EXPECT_TRUE(any_difference);
}

TEST_F(LocalPlannerTest, RandomFallsBackToTheNearestItFound) {
  const PlanRequest request = request_for(1.0f, 0.0f, 0.0f, 3);
  RandomPlannerParams params;
  params.samples = 5000;
  Plan plan;
  ASSERT_TRUE(ok(plan_random(table_of(kPaperMotions), request, params, plan)));
  EXPECT_FALSE(plan.reached);
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{0, 0, 0}));
  EXPECT_TRUE(self_consistent(table_of(kPaperMotions), request, plan));
}

TEST_F(LocalPlannerTest, ATinyNodeBudgetGivesTheBestSoFarFlaggedAsSuch) {
  // Two forward steps reach 0.12 m; 10 nodes are the root, the first pass (the six single
  // motions) and three sequences of the second, before [0, 0] is seen.
  const PlanRequest exact_request = request_for(0.12f, 0.0f, 0.0f, 3);
  Plan exact;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), exact_request, exact)));
  EXPECT_EQ(exact.status, PlanStatus::kExact);
  PlanRequest request = exact_request;
  request.max_nodes = 10;
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_EQ(plan.status, PlanStatus::kBudget);
  EXPECT_EQ(plan.evaluated, 10u);
  EXPECT_FALSE(plan.reached);
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{0}));  // the nearest single motion
  EXPECT_TRUE(self_consistent(table_of(kPaperMotions), request, plan));
  // A budget of the root alone: nothing beats standing still, so no plan.
  request.max_nodes = 1;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_EQ(plan.status, PlanStatus::kNone);
  EXPECT_EQ(plan.count, 0u);
  // A budget that suffices changes nothing.
  request.max_nodes = exact.evaluated;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_EQ(plan.status, PlanStatus::kExact);
  EXPECT_EQ(sequence_of(plan), sequence_of(exact));
}

TEST_F(LocalPlannerTest, BudgetAnswersAreNeverBetterThanTheExactOne) {
  std::mt19937 rng(4242);
  int cut = 0;
  for (int trial = 0; trial < kRandomCases; ++trial) {
    const auto motions = random_library(rng, 6 + static_cast<std::size_t>(trial % 3), trial % 2);
    const MotionTable table = table_of(motions);
    PlanRequest request = random_request(rng, table, 2 + static_cast<std::size_t>(trial % 3));
    Plan exact;
    ASSERT_TRUE(ok(plan_exact(table, request, exact)));
    request.max_nodes = 1 + static_cast<std::uint32_t>(trial) % exact.evaluated;
    Plan plan;
    ASSERT_TRUE(ok(plan_exact(table, request, plan)));
    ASSERT_TRUE(self_consistent(table, request, plan)) << "trial " << trial;
    EXPECT_LE(plan.evaluated, request.max_nodes);
    if (plan.status == PlanStatus::kExact) {
      EXPECT_TRUE(same_answer(plan, brute_force_plan(table, request))) << "trial " << trial;
      continue;
    }
    ++cut;
    EXPECT_EQ(plan.status == PlanStatus::kNone, plan.count == 0 && !plan.reached);
    if (plan.reached) {
      ASSERT_TRUE(exact.reached) << "trial " << trial;
      EXPECT_GE(plan.energy_units, exact.energy_units) << "trial " << trial;
    } else if (!exact.reached) {
      EXPECT_GE(plan.miss_um, exact.miss_um) << "trial " << trial;
    }
  }
  EXPECT_GT(cut, kRandomCases / 2);
}

bool always_expired(const void* context) {
  ++*static_cast<int*>(const_cast<void*>(context));
  return true;
}

TEST_F(LocalPlannerTest, AnExpiredTimeBudgetStopsTheSearch) {
  // The longest horizon over the paper's motions toward an unreachable goal: far more than
  // kExpiryPollNodes nodes, so the clock is asked, and its "expired" stops the search there.
  PlanRequest request = request_for(2.0f, 1.0f, 90.0f, config::kMaxHorizon);
  int asked = 0;
  request.expired = always_expired;
  request.expired_context = &asked;
  Plan plan;
  ASSERT_TRUE(ok(plan_exact(table_of(kPaperMotions), request, plan)));
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(plan.evaluated, kExpiryPollNodes);
  EXPECT_EQ(plan.status, PlanStatus::kBudget);
  EXPECT_TRUE(self_consistent(table_of(kPaperMotions), request, plan));
}

TEST(FixedPoseTest, CosSinFollowTheCircle) {
  // Every 2^20th binary angle and the octant edges: within 5e-9 of double cos and sin, and
  // c^2 + s^2 within 1e-8 of 1 (what the planner's per-motion rounding allowance assumes).
  double worst = 0.0;
  double worst_norm = 0.0;
  for (std::uint64_t a = 0; a < (std::uint64_t{1} << 32); a += (std::uint64_t{1} << 20) + 7) {
    for (std::uint64_t edge : {a, a & ~std::uint64_t{0x1FFFFFFF}}) {
      const auto bam = static_cast<std::uint32_t>(edge);
      const CosSin cs = cos_sin(bam);
      const double angle = static_cast<double>(bam) / kBamPerTurn * 2.0 * math::kPiDouble;
      const double c = cs.cos_q30 / 1073741824.0;
      const double s = cs.sin_q30 / 1073741824.0;
      worst = std::max({worst, std::fabs(c - std::cos(angle)), std::fabs(s - std::sin(angle))});
      worst_norm = std::max(worst_norm, std::fabs(c * c + s * s - 1.0));
    }
  }
  EXPECT_LT(worst, 5e-9);
  EXPECT_LT(worst_norm, 1e-8);
  EXPECT_EQ(cos_sin(0).cos_q30, 1 << 30);
  EXPECT_EQ(cos_sin(0).sin_q30, 0);
  EXPECT_EQ(cos_sin(0x80000000u).cos_q30, -(1 << 30));
}

TEST(FixedPoseTest, ComposingFollowsDoubleWithinHalfAMicrometrePerMotion) {
  // Random walks of eight motions: the integer end pose within 8 x 0.5 um (each motion rounds
  // its coordinates once) and 1e-6 rad of double composition of the same rounded steps.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> step(-0.9f, 0.9f);
  std::uniform_real_distribution<float> turn(-math::kPi, math::kPi);
  for (int trial = 0; trial < 200; ++trial) {
    FixedPose fixed;
    double x = 0.0, y = 0.0, theta = 0.0;
    for (int k = 0; k < 8; ++k) {
      const FixedPose d = to_fixed(Pose2{step(rng), step(rng), turn(rng)});
      fixed = compose(fixed, d);
      const double dx = d.x_um * 1e-6, dy = d.y_um * 1e-6;
      x += std::cos(theta) * dx - std::sin(theta) * dy;
      y += std::sin(theta) * dx + std::cos(theta) * dy;
      theta += static_cast<std::int32_t>(d.theta_bam) / kBamPerTurn * 2.0 * math::kPiDouble;
    }
    EXPECT_NEAR(fixed.x_um * 1e-6, x, 4.1e-6) << "trial " << trial;
    EXPECT_NEAR(fixed.y_um * 1e-6, y, 4.1e-6) << "trial " << trial;
    EXPECT_NEAR(std::remainder(bam_to_rad(fixed.theta_bam) - theta, 2.0 * math::kPiDouble), 0.0,
                1e-6);
  }
  EXPECT_EQ(isqrt(0), 0u);
  EXPECT_EQ(isqrt(15), 3u);
  EXPECT_EQ(isqrt(16), 4u);
  EXPECT_EQ(isqrt(std::uint64_t{4294967295} * 4294967295u), 4294967295u);
  EXPECT_EQ(isqrt(std::uint64_t{4294967295} * 4294967295u - 1u), 4294967294u);
}

TEST_F(LocalPlannerTest, BadInputIsRefusedAndLeavesThePlanUntouched) {
  Plan plan;
  plan.count = 7;
  plan.energy = -3.0f;
  const MotionTable good = table_of(kPaperMotions);
  auto refused = [&](const MotionTable& t, const PlanRequest& r, Status want) {
    expect_core_error(want);
    const Status got = plan_exact(t, r, plan);
    expect_core_error(want);
    const Status got_random = plan_random(t, r, RandomPlannerParams{}, plan);
    return got == want && got_random == want && plan.count == 7 && plan.energy == -3.0f;
  };
  PlanRequest r = request_for(0.1f, 0.0f, 0.0f, 3);
  EXPECT_TRUE(refused(MotionTable{nullptr, 0}, r, Status::kInvalidArgument));
  EXPECT_TRUE(refused(MotionTable{kPaperMotions.data(), 0}, r, Status::kInvalidArgument));
  std::vector<BasicMotion> many(config::kMaxMotions + 1, kPaperMotions[0]);
  EXPECT_TRUE(refused(table_of(many), r, Status::kCapacityExceeded));
  std::vector<BasicMotion> bad(kPaperMotions.begin(), kPaperMotions.end());
  bad[2].energy = NAN;  // not measured
  EXPECT_TRUE(refused(table_of(bad), r, Status::kInvalidArgument));
  bad[2].energy = -1.0f;
  EXPECT_TRUE(refused(table_of(bad), r, Status::kInvalidArgument));
  bad[2].energy = 2.0f * kMaxEnergy;  // micro-unit sums would overflow
  EXPECT_TRUE(refused(table_of(bad), r, Status::kInvalidArgument));
  bad[2].energy = 1.0f;
  bad[2].dtheta_rad = 4.0f;
  EXPECT_TRUE(refused(table_of(bad), r, Status::kInvalidArgument));
  r.horizon = 0;
  EXPECT_TRUE(refused(good, r, Status::kOutOfRange));
  r.horizon = config::kMaxHorizon + 1;
  EXPECT_TRUE(refused(good, r, Status::kOutOfRange));
  r.horizon = 3;
  r.goal.x_m = INFINITY;
  EXPECT_TRUE(refused(good, r, Status::kInvalidArgument));
  r.goal.x_m = 0.1f;
  r.pos_tol_m = -0.01f;
  EXPECT_TRUE(refused(good, r, Status::kInvalidArgument));
  r.pos_tol_m = 0.03f;
  r.angle_weight_m_per_rad = -1.0f;
  EXPECT_TRUE(refused(good, r, Status::kInvalidArgument));
  r.angle_weight_m_per_rad = kMaxAngleWeightMPerRad * 1.5f;
  EXPECT_TRUE(refused(good, r, Status::kInvalidArgument));
  r.angle_weight_m_per_rad = 0.2f;
  r.goal.y_m = -kMaxGoalM * 1.01f;  // beyond the integer micro-metres
  EXPECT_TRUE(refused(good, r, Status::kInvalidArgument));
  r.goal.y_m = 0.0f;
  r.max_nodes = 0;
  EXPECT_TRUE(refused(good, r, Status::kInvalidArgument));
  r.max_nodes = kDefaultMaxNodes;
  r.first_motions = std::uint32_t{1} << kPaperMotions.size();  // no motion of the table
  EXPECT_TRUE(refused(good, r, Status::kInvalidArgument));
  r.first_motions = kAnyMotion;
  bad[2].dtheta_rad = 0.0f;
  bad[2].dx_m = kMaxStepM * 1.1f;
  EXPECT_TRUE(refused(table_of(bad), r, Status::kInvalidArgument));
  RandomPlannerParams no_samples;
  no_samples.samples = 0;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(plan_random(good, r, no_samples, plan), Status::kInvalidArgument);
  EXPECT_EQ(plan.count, 7u);
  // The maxima themselves are accepted.
  r.horizon = config::kMaxHorizon;
  std::vector<BasicMotion> full(config::kMaxMotions, kPaperMotions[0]);
  r.goal = Pose2{0.06f, 0.0f, 0.0f};
  EXPECT_TRUE(ok(plan_exact(table_of(full), r, plan)));
  EXPECT_EQ(sequence_of(plan), (std::vector<std::uint8_t>{0}));
}

}  // namespace
}  // namespace stride::planner
