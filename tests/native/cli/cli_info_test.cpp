// `motionseg info` and `motionseg positions` through the real binary: JSON on stdout, exit
// codes, and the one "file:line: message" line on stderr for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_run.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;

std::string fixture(const std::string& name) {
  return (fs::path(__FILE__).parent_path().parent_path() / "fixtures" / name).string();
}

motionseg::test::CliOutput run(const std::vector<std::string>& args) { return motionseg::test::runCli(args); }

void expectPosition(const nlohmann::json& joint, const std::string& name, double x, double y, double z) {
  EXPECT_EQ(joint.at("name"), name);
  const auto& p = joint.at("position");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0].get<double>(), x, 1e-9) << name;
  EXPECT_NEAR(p[1].get<double>(), y, 1e-9) << name;
  EXPECT_NEAR(p[2].get<double>(), z, 1e-9) << name;
}

}  // namespace

TEST(CliInfo, BvhInfoIsOneLineOfJson) {
  const motionseg::test::CliOutput r = run({"info", fixture("tiny_arm.bvh")});
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.err, "");
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.back(), '\n');
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);  // compact: a single line
  const auto info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info.at("format"), "bvh");
  EXPECT_EQ(info.at("frames"), 2);
  EXPECT_EQ(info.at("fps"), 120.0);
  ASSERT_EQ(info.at("joints").size(), 2u);
  EXPECT_EQ(info["joints"][0], (nlohmann::json{{"name", "Hips"}, {"parent", -1}}));
  EXPECT_EQ(info["joints"][1], (nlohmann::json{{"name", "Arm"}, {"parent", 0}}));
  // Not a human: info still works and says why there are no key joints.
  EXPECT_TRUE(info.at("keyJoints").empty());
  EXPECT_NE(info.at("keyJointsError").get<std::string>().find("key joints"), std::string::npos);
}

TEST(CliInfo, BvhPositions) {
  const motionseg::test::CliOutput r = run({"positions", fixture("tiny_arm.bvh"), "--frame", "1"});
  ASSERT_EQ(r.exit, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc.at("frame"), 1);
  ASSERT_EQ(doc.at("joints").size(), 2u);
  expectPosition(doc["joints"][0], "Hips", 10, 20, 30);
  expectPosition(doc["joints"][1], "Arm", 10, 21, 30);  // (1,0,0) turned 90 deg about z
}

TEST(CliInfo, AsfAmcInfoAndPositions) {
  const motionseg::test::CliOutput info = run({"info", fixture("tiny.amc"), "--asf", fixture("tiny.asf")});
  ASSERT_EQ(info.exit, 0) << info.err;
  const auto doc = nlohmann::json::parse(info.out);
  EXPECT_EQ(doc.at("format"), "asf/amc");
  EXPECT_EQ(doc.at("frames"), 2);
  ASSERT_EQ(doc.at("joints").size(), 3u);
  EXPECT_EQ(doc["joints"][2], (nlohmann::json{{"name", "lower"}, {"parent", 1}}));

  const motionseg::test::CliOutput pos =
      run({"positions", fixture("tiny.amc"), "--asf", fixture("tiny.asf"), "--frame", "1"});
  ASSERT_EQ(pos.exit, 0) << pos.err;
  const auto p = nlohmann::json::parse(pos.out);
  expectPosition(p["joints"][0], "root", 1, 0, 0);
  expectPosition(p["joints"][1], "upper", 1, 0, 0);
  expectPosition(p["joints"][2], "lower", -1, 0, 0);  // upper (length 2, +y) turned 90 deg about z
}

TEST(CliInfo, BadInputExitsTwoWithFileLineMessage) {
  const std::string path = fixture("bad_values.bvh");
  const motionseg::test::CliOutput r = run({"info", path});
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, path + ":11: expected a decimal number from -1e9 to 1e9 for channel 2 of frame 2, found 'oops'\n");
}

TEST(CliInfo, ArgumentErrors) {
  const motionseg::test::CliOutput outOfRange = run({"positions", fixture("tiny_arm.bvh"), "--frame", "2"});
  EXPECT_EQ(outOfRange.exit, 2);
  EXPECT_EQ(outOfRange.err.rfind("arguments:0: frame 2 is out of range", 0), 0u) << outOfRange.err;

  const motionseg::test::CliOutput noFrame = run({"positions", fixture("tiny_arm.bvh")});
  EXPECT_EQ(noFrame.exit, 2);
  EXPECT_EQ(noFrame.err, "arguments:0: positions needs --frame N (0-based)\n");

  const motionseg::test::CliOutput badFrame = run({"positions", fixture("tiny_arm.bvh"), "--frame", "one"});
  EXPECT_EQ(badFrame.exit, 2);
  EXPECT_EQ(badFrame.err.rfind("arguments:0: --frame expects an integer", 0), 0u) << badFrame.err;

  const motionseg::test::CliOutput noFile = run({"info"});
  EXPECT_EQ(noFile.exit, 2);
  EXPECT_EQ(noFile.err.rfind("arguments:0: info expects one MOTION file", 0), 0u) << noFile.err;

  const motionseg::test::CliOutput missing = run({"info", "/nonexistent/walk.bvh"});
  EXPECT_EQ(missing.exit, 2);
  EXPECT_EQ(missing.err.rfind("/nonexistent/walk.bvh:0: cannot open", 0), 0u) << missing.err;

  const motionseg::test::CliOutput amcAlone = run({"info", fixture("tiny.amc")});
  EXPECT_EQ(amcAlone.exit, 2);
  EXPECT_EQ(amcAlone.err, fixture("tiny.amc") + ":0: an AMC motion needs its ASF skeleton (--asf FILE.asf)\n");
}

TEST(CliInfo, RealCmuFile) {
  MOTIONSEG_REQUIRE_DATA();
  const motionseg::test::CliOutput r = run({"info", motionseg::test::dataPath("cmu86_zhou_aca/86_09.amc"), "--asf",
                                            motionseg::test::dataPath("cmu86_zhou_aca/86.asf")});
  ASSERT_EQ(r.exit, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info.at("frames"), 4794);
  EXPECT_EQ(info.at("joints").size(), 31u);
  EXPECT_EQ(info.at("keyJoints").size(), 12u);
  EXPECT_EQ(info["keyJoints"]["lhumerus"], "lhumerus");
  EXPECT_FALSE(info.contains("keyJointsError"));

  const motionseg::test::CliOutput p =
      run({"positions", motionseg::test::dataPath("bvh11_cmu131/131_01.bvh"), "--frame", "993"});
  ASSERT_EQ(p.exit, 0) << p.err;
  EXPECT_EQ(nlohmann::json::parse(p.out).at("joints").size(), 31u);
}

// "-" is standard input (pipes are tested against Node's CLI in tests/js/cli-node.test.ts).
TEST(CliInfo, ReadsStandardInput) {
  const motionseg::test::CliOutput file = run({"info", fixture("tiny_arm.bvh")});
  ASSERT_EQ(file.exit, 0) << file.err;
  const motionseg::test::CliOutput dash =
      motionseg::test::runCli("info - < " + motionseg::test::shellQuote(fixture("tiny_arm.bvh")));
  EXPECT_EQ(dash.exit, 0) << dash.err;
  EXPECT_EQ(dash.out, file.out);
}
