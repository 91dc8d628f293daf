// The conventions every tool follows (docs/tools.md "Exit status and errors", docs/formats.md
// "JSON summaries the tools print"), checked on the built binaries: exit 3 for a run that did not
// finish, one JSON object on stdout with sorted keys and no float noise, each option's default
// in --help; and the fixes that came with them.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "stride/host/color_config.h"
#include "tool_run.h"

namespace {

using nlohmann::ordered_json;

const std::string kBin = std::string(STRIDE_BIN_DIR) + "/";
const std::string kSource = std::string(STRIDE_SOURCE_DIR) + "/";
const std::string kImage = std::string(STRIDE_TEST_DATA_DIR) + "/images/fira-marathon_image0.png";
const std::string kColors = kSource + "data/colors/marathon.yaml";

stride::test::ToolRun tool(const std::string& command) {
  return stride::test::run_command(kBin + command);
}

std::string tmp(const std::string& name) { return testing::TempDir() + "/conventions-" + name; }

// The one JSON object a tool printed: stdout is exactly one line.
ordered_json one_object(const stride::test::ToolRun& r) {
  EXPECT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "one line: " << r.out;
  const ordered_json j = ordered_json::parse(r.out);
  EXPECT_TRUE(j.is_object()) << r.out;
  return j;
}

// Significant digits of a number as JSON writes it (the shortest text that reads back the
// same): float noise like 253.01000000000002 needs 17, a number rounded to its meaning few.
int significant_digits(double value) {
  std::string text = ordered_json(value).dump();
  const std::size_t exponent = text.find_first_of("eE");
  if (exponent != std::string::npos) text.resize(exponent);
  std::string digits;
  for (char c : text) {
    if (c >= '0' && c <= '9') digits += c;
  }
  const std::size_t first = digits.find_first_not_of('0');
  return first == std::string::npos ? 0 : static_cast<int>(digits.size() - first);
}

// Every object's keys in sorted order and every floating-point number without noise, at any
// depth; `path` names what failed.
void expect_tidy(const ordered_json& j, const std::string& path) {
  if (j.is_object()) {
    std::string previous;
    for (auto it = j.begin(); it != j.end(); ++it) {
      EXPECT_LT(previous, it.key()) << path << ": keys not sorted at '" << it.key() << "'";
      previous = it.key();
      expect_tidy(it.value(), path + "." + it.key());
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      expect_tidy(j[i], path + "[" + std::to_string(i) + "]");
  } else if (j.is_number_float()) {
    EXPECT_LE(significant_digits(j.get<double>()), 9) << path << " = " << j.dump();
  }
}

TEST(ToolConventions, AMarathonThatDoesNotFinishExitsThreeAndOneThatDoesZero) {
  const auto cut = tool(
      "stride-sim marathon --track circle --max-seconds 2 --lcm-url memq:// "
      "--out " +
      tmp("cut"));
  EXPECT_EQ(cut.status, 3) << cut.err;
  const ordered_json j = one_object(cut);
  EXPECT_FALSE(j["finished"].get<bool>());
  EXPECT_EQ(j["end_mode"], "time_limit");
  expect_tidy(j, "marathon");

  const auto done = tool("stride-sim marathon --track " + std::string(STRIDE_TEST_DATA_DIR) +
                         "/marathon/short-straight.yaml --max-seconds 60 --out " + tmp("done"));
  ASSERT_EQ(done.status, 0) << done.err;
  const ordered_json d = one_object(done);
  EXPECT_TRUE(d["finished"].get<bool>());
  // steps are footsteps, motions the motions played: each forward motion takes several steps.
  const int motions = d["motions"].get<int>(), steps = d["steps"].get<int>();
  EXPECT_GT(motions, 0) << done.out;
  EXPECT_GE(steps, 2 * motions) << done.out;
  expect_tidy(d, "marathon");

  // The run's log, summarised by stride-log.
  const auto log = tool("stride-log summary " + tmp("done") + "/telemetry.lcm");
  ASSERT_EQ(log.status, 0) << log.err;
  expect_tidy(one_object(log), "stride-log summary");
}

TEST(ToolConventions, SimulatorPlannerAndGaitPrintTidyJson) {
  const auto stand = tool("stride-sim stand --seconds 1");
  ASSERT_EQ(stand.status, 0) << stand.err;
  expect_tidy(one_object(stand), "stand");

  const auto motion = tool("stride-sim motion --name left");
  ASSERT_EQ(motion.status, 0) << motion.err;
  expect_tidy(one_object(motion), "motion");

  const auto track = tool("stride-sim track --track hurocup");
  ASSERT_EQ(track.status, 0) << track.err;
  expect_tidy(one_object(track), "track");

  const auto plan =
      tool("stride-plan --library " + kSource +
           "data/motions/hit2_standing.yaml --goal 0.6,0.1,10 --horizon 3 --method exact");
  ASSERT_EQ(plan.status, 0) << plan.err;
  expect_tidy(one_object(plan), "stride-plan");

  const auto check = tool("stride-gait check");
  ASSERT_EQ(check.status, 0) << check.err;
  expect_tidy(one_object(check), "stride-gait check");
}

TEST(ToolConventions, VisionPrintsTidyJson) {
  for (const std::string& command :
       {"segment --colors " + kColors + " --image " + kImage,
        "classify --colors " + kColors + " --image " + kImage + " --mask " + tmp("mask.png"),
        "line --colors " + kColors + " --image " + kImage + " --color line --camera " + kSource +
            "data/cameras/pro5000.yaml",
        "marker --colors " + kColors + " --image " + kImage,
        "calibrate --auto --image " + kImage}) {
    const auto r = tool("stride-vision " + command);
    ASSERT_EQ(r.status, 0) << command << ": " << r.err;
    expect_tidy(one_object(r), command);
  }
}

TEST(ToolConventions, TheServoEmulatorPrintsOneObjectAtItsEnd) {
  const auto r = tool("stride-servo-emu --no-pace --duration-s 0.3");
  ASSERT_EQ(r.status, 0) << r.err;
  const ordered_json j = one_object(r);
  EXPECT_EQ(j["device"].get<std::string>().rfind("/dev/pts/", 0), 0u) << r.out;
  EXPECT_EQ(j["servos"], 24);
  EXPECT_TRUE(j["stats"].is_object()) << r.out;
  expect_tidy(j, "stride-servo-emu");
  // The device, needed while it runs, is told on stderr at the start.
  EXPECT_NE(r.err.find("ready on " + j["device"].get<std::string>()), std::string::npos) << r.err;
}

TEST(ToolConventions, CalibratePrintsJsonAndTheYamlOnlyWhenAsked) {
  const std::string roi = "calibrate --image " + std::string(STRIDE_TEST_DATA_DIR) +
                          "/images/fira-marathon_image560.png --roi 232,300,14,150 --name tape";
  const auto report = tool("stride-vision " + roi);
  ASSERT_EQ(report.status, 0) << report.err;
  const ordered_json j = one_object(report);
  expect_tidy(j, "calibrate");
  EXPECT_EQ(j["kind"], "chromatic");
  EXPECT_EQ(j["seed"]["h"].size(), 2u);
  const std::string entry = j["yaml"].get<std::string>();

  const auto yaml = tool("stride-vision " + roi + " --yaml");
  ASSERT_EQ(yaml.status, 0) << yaml.err;
  EXPECT_EQ(yaml.out, entry) << "--yaml prints the entry alone";
  EXPECT_EQ(stride::host::parse_color_config("colors:\n" + yaml.out, "--yaml").names[0], "tape");

  const auto out = tool("stride-vision " + roi + " --out " + tmp("tape.yaml"));
  ASSERT_EQ(out.status, 0) << out.err;
  EXPECT_EQ(one_object(out)["out"], tmp("tape.yaml"));
  std::ifstream file(tmp("tape.yaml"));
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_EQ(text.str(), entry);
}

// An option line of --help: the option's names and type, and its text (continued lines joined).
std::vector<std::string> option_entries(const std::string& help) {
  std::vector<std::string> entries;
  std::istringstream in(help);
  std::string line;
  bool in_options = false;
  while (std::getline(in, line)) {
    if (line.rfind("Options:", 0) == 0) in_options = true;
    if (line.rfind("Subcommands:", 0) == 0) in_options = false;
    if (!in_options) continue;
    if (line.rfind("  -", 0) == 0) {
      entries.push_back(line);
    } else if (!entries.empty() && line.rfind("    ", 0) == 0) {
      entries.back() += " " + line.substr(line.find_first_not_of(' '));
    }
  }
  return entries;
}

TEST(ToolConventions, HelpShowsTheDefaultOfEveryOptionThatTakesAValue) {
  const std::vector<std::string> commands = {"stride-sim stand",        "stride-sim motion",
                                             "stride-sim render",       "stride-sim track",
                                             "stride-sim marathon",     "stride-vision segment",
                                             "stride-vision calibrate", "stride-gait generate",
                                             "stride-gait check",       "stride-plan",
                                             "stride-servo-emu",        "stride-log summary"};
  for (const std::string& command : commands) {
    const auto r = tool(command + " --help");
    ASSERT_EQ(r.status, 0) << command << ": " << r.err;
    const auto entries = option_entries(r.out);
    EXPECT_GT(entries.size(), 1u) << command;
    for (const std::string& entry : entries) {
      // The names and what follows them up to the text: "--seed UINT:>= 0", a flag's name alone
      // or with "Excludes: ...".
      const std::string head = entry.substr(2, entry.find("  ", 2) - 2);
      const std::size_t space = head.find(' ');
      const bool takes_value = space != std::string::npos &&
                               head.compare(space + 1, 9, "Excludes:") != 0 &&
                               head.compare(space + 1, 6, "Needs:") != 0;
      if (!takes_value || head.find("REQUIRED") != std::string::npos) continue;
      EXPECT_NE(entry.find("default"), std::string::npos) << command << ": " << entry;
    }
  }
  const auto marathon = tool("stride-sim marathon --help").out;
  EXPECT_NE(marathon.find("Physics and sensor noise seed (default 1)"), std::string::npos);
  EXPECT_NE(marathon.find("Lighting variation seed (0: clean) (default 0)"), std::string::npos);
  EXPECT_NE(marathon.find("(default data/cameras/pro5000.yaml)"), std::string::npos) << marathon;
  const auto emu = tool("stride-servo-emu --help").out;
  EXPECT_NE(emu.find("probability a reply is lost (default 0)"), std::string::npos) << emu;
  const auto segment = tool("stride-vision segment --help").out;
  EXPECT_NE(segment.find("(default 0.5)"), std::string::npos) << segment;
}

// The overlay blends each class over the image: a pixel of the line keeps part of the image's
// value; the floor is not painted.
TEST(ToolConventions, TheSegmentOverlayBlendsTheLineAndLeavesTheFloor) {
  const auto r = tool("stride-vision segment --colors " + kColors + " --image " + kImage +
                      " --overlay " + tmp("overlay.png") + " --alpha 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  const ordered_json j = one_object(r);
  const cv::Mat image = cv::imread(kImage), overlay = cv::imread(tmp("overlay.png"));
  ASSERT_EQ(image.size(), overlay.size());
  // The line's blob: its painted pixels are halfway between the image and the line's colour
  // (the palette's first, yellow in BGR), so both show.
  // The marks of the line and, apart, of the other classes (a pixel of the line's box may also
  // be another class's blob, box, dot or label).
  cv::Mat line_marks(image.size(), CV_8U, cv::Scalar(0)), others = line_marks.clone();
  for (const auto& blob : j["blobs"]) {
    if (!blob["accepted"].get<bool>() || blob["color"] == "floor") continue;
    const auto& b = blob["bbox"];
    // The box and its label above it.
    int baseline = 0;
    const cv::Size label = cv::getTextSize(blob["color"].get<std::string>(),
                                           cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline);
    const cv::Point top_left(b[0].get<int>() - 2, b[1].get<int>() - 20),
        bottom_right(std::max(b[2].get<int>(), b[0].get<int>() + label.width) + 2,
                     b[3].get<int>() + 2);
    // Its centroid's dot (3 px), wider than a thin blob's box.
    const auto& c = blob["centroid"];
    const cv::Point dot(static_cast<int>(std::lround(c[0].get<double>())),
                        static_cast<int>(std::lround(c[1].get<double>())));
    cv::Mat& marks = blob["color"] == "line" ? line_marks : others;
    cv::rectangle(marks, top_left, bottom_right, cv::Scalar(255), -1);
    cv::circle(marks, dot, 4, cv::Scalar(255), -1);
  }
  int blended = 0;
  for (const auto& blob : j["blobs"]) {
    if (!blob["accepted"].get<bool>() || blob["color"] != "line") continue;
    const auto& b = blob["bbox"];
    for (int y = b[1].get<int>() + 2; y < b[3].get<int>() - 2; ++y) {
      for (int x = b[0].get<int>() + 2; x < b[2].get<int>() - 2; ++x) {
        const cv::Vec3b was = image.at<cv::Vec3b>(y, x), now = overlay.at<cv::Vec3b>(y, x);
        const cv::Vec3b yellow(0, 255, 255);
        if (was == now || now == yellow || others.at<std::uint8_t>(y, x) != 0) {
          continue;  // not the line, its centroid's dot, or another class's mark
        }
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(now[c], 0.5 * was[c] + 0.5 * yellow[c], 1.0);
        ++blended;
      }
    }
  }
  EXPECT_GT(blended, 1000) << "the line's pixels are blended";
  // Outside the other classes' boxes (the floor), the image is as it was.
  cv::Mat changed;
  cv::Mat diff;
  cv::absdiff(image, overlay, diff);
  cv::cvtColor(diff, changed, cv::COLOR_BGR2GRAY);
  cv::Mat painted;
  cv::bitwise_or(line_marks, others, painted);
  changed.setTo(0, painted);
  EXPECT_EQ(cv::countNonZero(changed), 0) << "the floor is left unpainted";
}

TEST(ToolConventions, Kid20BringsItsOwnLibraryAndGaitDefaults) {
  const std::string kid20 = kSource + "data/robots/kid20.urdf";
  const auto motion = tool("stride-sim motion --robot " + kid20 + " --name forward");
  ASSERT_EQ(motion.status, 0) << motion.err;
  EXPECT_FALSE(one_object(motion)["fell"].get<bool>()) << motion.out;

  // A robot without a library of its own: one line naming the file it looked for.
  const std::string wolfgang = std::string(STRIDE_TEST_DATA_DIR) + "/robots/wolfgang.urdf";
  const auto missing = tool("stride-sim motion --robot " + wolfgang + " --name forward");
  EXPECT_EQ(missing.status, 1);
  EXPECT_TRUE(missing.out.empty()) << missing.out;
  EXPECT_NE(missing.err.find("motions/wolfgang.yaml does not exist"), std::string::npos)
      << missing.err;
  EXPECT_EQ(missing.err.find('\n'), missing.err.size() - 1) << missing.err;

  // generate takes kid20's step time, 0.45 s, from kid20.robot.yaml; a flag still wins over it:
  // at the HIT-2's 0.4 s kid20's servos are too slow for forward.
  const auto generate = [&](const std::string& flags) {
    return tool("stride-gait generate --robot " + kid20 + " --out " + tmp("kid20.yaml") + flags);
  };
  const auto from_file = generate("");
  ASSERT_EQ(from_file.status, 0) << from_file.err;
  const auto given = generate(" --step-time 0.45");
  ASSERT_EQ(given.status, 0) << given.err;
  EXPECT_EQ(one_object(from_file)["motions"], one_object(given)["motions"]);
  const auto hit2_step = generate(" --step-time 0.4");
  EXPECT_EQ(hit2_step.status, 1) << hit2_step.out;
  EXPECT_NE(hit2_step.err.find("servo speed"), std::string::npos) << hit2_step.err;
}

}  // namespace
