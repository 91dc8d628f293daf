// stride-plan: the local planner of docs/method.md §8 on a motion library (docs/tools.md).
//
//   stride-plan --library LIB.yaml --goal X,Y,THETA_DEG --horizon N --method exact|random
//               [--seed K] [--samples M] [--pos-tol METRES] [--angle-tol DEG]
//               [--angle-weight M_PER_RAD] [--max-rejections R] [--max-nodes N]
//               [--time-budget-ms T]
//
// Prints {"status", "reached", "sequence", "energy", "end_pose": [x, y, theta_deg], "plan_us",
// "evaluated"}: the answer of stride::planner::plan_exact or plan_random, how it was found
// ("exact": the proven answer; "budget": the budget ran out, the best sequence so far; "none":
// it ran out with no sequence better than standing still), the time of that call in
// microseconds, and the poses it computed (exact: search nodes; random: motion draws).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "stride/config.h"
#include "stride/gait/motion.h"
#include "stride/host/cli.h"
#include "stride/host/motion_library.h"
#include "stride/math/se2.h"
#include "stride/planner/local_planner.h"

namespace {

using stride::host::Error;

// A float as a JSON number with the digits a float carries (0.12, not 0.11999999731779099).
double tidy(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", static_cast<double>(value));
  return std::strtod(text, nullptr);
}

// Parses one finite number, the whole of `text`.
bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

stride::math::Pose2 parse_goal(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ',')) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.push_back("");
  double v[3];
  if (parts.size() != 3 || !parse_number(parts[0], v[0]) || !parse_number(parts[1], v[1]) ||
      !parse_number(parts[2], v[2])) {
    throw Error("--goal: expected X,Y,THETA_DEG (three finite numbers), got '" + text + "'");
  }
  for (double x : v) {
    if (!std::isfinite(static_cast<float>(x))) {
      throw Error("--goal: '" + text + "' is out of the range of a float");
    }
  }
  const double max_m = stride::planner::kMaxGoalM;
  if (std::fabs(v[0]) > max_m || std::fabs(v[1]) > max_m) {
    throw Error("--goal: X and Y must lie within +-" + std::to_string(static_cast<int>(max_m)) +
                " m, got '" + text + "'");
  }
  return stride::math::Pose2{
      static_cast<float>(v[0]), static_cast<float>(v[1]),
      stride::math::wrap_angle(static_cast<float>(v[2] * stride::math::kPiDouble / 180.0))};
}

struct Options {
  std::string library;
  std::string goal;
  long long horizon = 0;
  std::string method;
  unsigned long long seed = 1;
  long long samples = 2000;
  double pos_tol_m = 0.03;
  double angle_tol_deg = 10.0;
  double angle_weight = stride::planner::kDefaultAngleWeightMPerRad;
  long long max_rejections = 0;
  long long max_nodes = stride::planner::kDefaultMaxNodes;
  double time_budget_ms = 0.0;
};

const char* status_name(stride::planner::PlanStatus status) {
  switch (status) {
    case stride::planner::PlanStatus::kExact: return "exact";
    case stride::planner::PlanStatus::kBudget: return "budget";
    case stride::planner::PlanStatus::kNone: break;
  }
  return "none";
}

// The time budget: true once the steady clock passes the deadline.
bool past_deadline(const void* context) {
  const auto* deadline = static_cast<const std::chrono::steady_clock::time_point*>(context);
  return std::chrono::steady_clock::now() >= *deadline;
}

// The flags' checks, before the library is read (cheap, and the message names the flag).
void check_flags(const Options& o) {
  if (o.method != "exact" && o.method != "random") {
    throw Error("--method: expected exact or random, got '" + o.method + "'");
  }
  const auto max_horizon = static_cast<long long>(stride::config::kMaxHorizon);
  if (o.horizon < 1 || o.horizon > max_horizon) {
    throw Error("--horizon: must be 1.." + std::to_string(max_horizon) + ", got " +
                std::to_string(o.horizon));
  }
  if (!std::isfinite(static_cast<float>(o.pos_tol_m)) || o.pos_tol_m < 0.0) {
    throw Error("--pos-tol: must be a number >= 0 (metres)");
  }
  if (!std::isfinite(static_cast<float>(o.angle_tol_deg)) || o.angle_tol_deg < 0.0) {
    throw Error("--angle-tol: must be a number >= 0 (degrees)");
  }
  if (!std::isfinite(static_cast<float>(o.angle_weight)) || o.angle_weight < 0.0 ||
      o.angle_weight > stride::planner::kMaxAngleWeightMPerRad) {
    throw Error("--angle-weight: must be a number in 0..100 (metres per radian)");
  }
  if (o.samples < 1 || o.samples > 100000000) {
    throw Error("--samples: must be 1..100000000, got " + std::to_string(o.samples));
  }
  if (o.max_rejections < 0 || o.max_rejections > 1000000) {
    throw Error("--max-rejections: must be 0..1000000 (0: 4 x motions)");
  }
  if (o.max_nodes < 1 || o.max_nodes > 4000000000LL) {
    throw Error("--max-nodes: must be 1..4000000000, got " + std::to_string(o.max_nodes));
  }
  if (!std::isfinite(o.time_budget_ms) || o.time_budget_ms < 0.0 || o.time_budget_ms > 3.6e6) {
    throw Error("--time-budget-ms: must be a number in 0..3600000 (0: none)");
  }
}

// The planner's table of `library` (read from `path`): every motion needs a measured energy.
std::vector<stride::planner::BasicMotion> planner_table(const stride::gait::MotionLibrary& library,
                                                        const std::string& path) {
  if (library.count == 0) throw Error(path + ": motions: the library has no motion");
  std::vector<stride::planner::BasicMotion> motions(library.count);
  for (std::size_t i = 0; i < library.count; ++i) {
    const stride::gait::Motion& m = library.motions[i];
    const std::string at = path + ": motions[" + std::to_string(i) + "] (" + m.name.data() + ")";
    if (!m.has_energy) {
      throw Error(at +
                  ".energy: not measured (null); the planner needs every motion's "
                  "energy (measure it with stride-sim motion)");
    }
    if (!std::isfinite(m.energy) || m.energy < 0.0f) {
      throw Error(at + ".energy: must be a finite number >= 0");
    }
    if (std::fabs(m.displacement.dx_m) > stride::planner::kMaxStepM ||
        std::fabs(m.displacement.dy_m) > stride::planner::kMaxStepM) {
      throw Error(at + ".displacement: dx and dy must lie within +-10 m for the planner");
    }
    if (std::fabs(m.displacement.dtheta_rad) > stride::math::kPi) {
      throw Error(at + ".displacement.dtheta_deg: must lie in [-180, 180]");
    }
    motions[i] = stride::planner::BasicMotion{m.displacement.dx_m, m.displacement.dy_m,
                                              m.displacement.dtheta_rad, m.duration_s, m.energy};
  }
  return motions;
}

void run(const Options& o) {
  check_flags(o);
  const stride::math::Pose2 goal = parse_goal(o.goal);
  const std::unique_ptr<stride::gait::MotionLibrary> library =
      stride::host::load_motion_library(o.library);
  const std::vector<stride::planner::BasicMotion> motions = planner_table(*library, o.library);

  stride::planner::PlanRequest request;
  request.goal = goal;
  request.horizon = static_cast<std::size_t>(o.horizon);
  request.pos_tol_m = static_cast<float>(o.pos_tol_m);
  request.angle_tol_rad = static_cast<float>(o.angle_tol_deg * stride::math::kPiDouble / 180.0);
  request.angle_weight_m_per_rad = static_cast<float>(o.angle_weight);
  request.max_nodes = static_cast<std::uint32_t>(o.max_nodes);
  const stride::planner::MotionTable table{motions.data(), motions.size()};

  stride::planner::Plan plan;
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double, std::milli>(o.time_budget_ms));
  if (o.time_budget_ms > 0.0) {
    request.expired = past_deadline;
    request.expired_context = &deadline;
  }
  stride::Status status;
  if (o.method == "exact") {
    status = stride::planner::plan_exact(table, request, plan);
  } else {
    stride::planner::RandomPlannerParams params;
    params.seed = o.seed;
    params.samples = static_cast<std::uint32_t>(o.samples);
    params.max_rejections = static_cast<std::uint32_t>(o.max_rejections);
    status = stride::planner::plan_random(table, request, params, plan);
  }
  const auto stop = std::chrono::steady_clock::now();
  if (!stride::ok(status)) {
    throw Error(o.library + ": the planner refused the library or request (" +
                std::string(stride::to_string(status)) + ")");
  }

  nlohmann::json sequence = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.count; ++i) {
    sequence.push_back(std::string(library->motions[plan.motion[i]].name.data()));
  }
  const double plan_us = std::chrono::duration<double, std::micro>(stop - start).count();
  nlohmann::json out;
  out["status"] = status_name(plan.status);
  out["reached"] = plan.reached;
  out["sequence"] = sequence;
  out["energy"] = tidy(plan.energy);
  out["end_pose"] = {tidy(plan.end_pose.x_m), tidy(plan.end_pose.y_m),
                     tidy(stride::math::rad_to_deg(plan.end_pose.theta_rad))};
  out["plan_us"] = std::round(plan_us * 1000.0) / 1000.0;
  out["evaluated"] = plan.evaluated;
  stride::host::print_json(out);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The least-energy local planner (docs/method.md §8)", "stride-plan"};
  Options o;
  app.add_option("--library", o.library, "motion library YAML (docs/formats.md)")->required();
  app.add_option("--goal", o.goal, "local goal X,Y,THETA_DEG in the robot frame (m, m, deg)")
      ->required();
  app.add_option("--horizon", o.horizon, "at most this many motions (1..8)")->required();
  app.add_option("--method", o.method, "exact | random")->required();
  app.add_option("--seed", o.seed, "random planner: PRNG seed")
      ->capture_default_str()
      ->check(stride::host::NonNegativeInteger());
  app.add_option("--samples", o.samples, "random planner: motion draws in total")
      ->capture_default_str();
  app.add_option("--pos-tol", o.pos_tol_m, "position tolerance, metres")->capture_default_str();
  app.add_option("--angle-tol", o.angle_tol_deg, "heading tolerance, degrees")
      ->capture_default_str();
  app.add_option("--angle-weight", o.angle_weight,
                 "metres per radian of heading error in the nearest-pose fallback")
      ->capture_default_str();
  app.add_option("--max-rejections", o.max_rejections,
                 "random planner: draws without progress before a trial ends (0: 4 x motions)")
      ->capture_default_str();
  app.add_option("--max-nodes", o.max_nodes,
                 "exact planner: node budget; past it, the best plan so far (status budget)")
      ->capture_default_str();
  app.add_option("--time-budget-ms", o.time_budget_ms,
                 "exact planner: time budget in milliseconds, as the node budget (0: none)")
      ->capture_default_str();
  app.callback([&o] { run(o); });
  return stride::host::run_tool(app, argc, argv);
}
