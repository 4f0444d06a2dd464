// `motionseg library`, `segment --library`, `eval --library` and `batch --library` through the
// real binary, on synthetic takes; and the library's benchmark floors on CMU subject 86.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_run.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using motionseg::test::runCli;
using motionseg::test::slurp;

// Three synthetic takes (2400 frames each) with their labels.
const fs::path& takes() {
  static const fs::path folder = [] {
    const fs::path dir = motionseg::test::scratchFolder() / "library_takes";
    fs::create_directories(dir);
    for (const std::string seed : {"1", "2", "3"})
      EXPECT_EQ(runCli({"synth", "--out", (dir / ("s" + seed + ".bvh")).string(), "--labels",
                        (dir / ("s" + seed + "_labels.csv")).string(), "--seed", seed, "--frames", "2400"})
                    .exit,
                0);
    return dir;
  }();
  return folder;
}

std::string take(const std::string& name) { return (takes() / (name + ".bvh")).string(); }
std::string in(const std::string& name) { return (motionseg::test::scratchFolder() / name).string(); }

nlohmann::json lastLine(const std::string& out) {
  std::string line, last;
  std::istringstream text(out);
  while (std::getline(text, line))
    if (!line.empty()) last = line;
  return nlohmann::json::parse(last);
}

// A labelled library of s1 and s2, built once.
const std::string& namedLibrary() {
  static const std::string path = [] {
    const std::string lib = in("named.json");
    const auto built =
        runCli({"library", "build", take("s1"), take("s2"), "--labels-pattern", "{stem}_labels.csv", "--out", lib});
    EXPECT_EQ(built.exit, 0) << built.err;
    return lib;
  }();
  return path;
}

TEST(CliLibrary, BuildsFromLabelsAndNamesANewTake) {
  const auto shown = runCli({"library", "show", namedLibrary()});
  ASSERT_EQ(shown.exit, 0) << shown.err;
  const nlohmann::json summary = nlohmann::json::parse(shown.out);
  std::set<std::string> names;
  for (const auto& b : summary["behaviours"]) names.insert(b["name"].get<std::string>());
  EXPECT_TRUE(names.count("walk"));
  EXPECT_EQ(summary["takes"].size(), 2u);
  EXPECT_TRUE(summary["threshold"].is_number());

  const std::string csv = in("s3_names.csv");
  const auto segmented = runCli({"segment", take("s3"), "--library", namedLibrary(), "--csv", csv});
  ASSERT_EQ(segmented.exit, 0) << segmented.err;
  const nlohmann::json result = nlohmann::json::parse(segmented.out);
  int expected = 0;
  for (const auto& s : result["library"]["segments"]) {
    EXPECT_EQ(s["start"].get<int>(), expected);
    expected = s["end"].get<int>();
    const std::string label = s["label"];
    EXPECT_TRUE(label == "unknown" ? s["behaviour"].is_null() : names.count(label) == 1) << label;
  }
  EXPECT_EQ(expected, 2400);
  const std::string written = slurp(csv);
  EXPECT_EQ(written.rfind("start_frame,end_frame,label", 0), 0u);

  const auto scored =
      runCli({"eval", take("s3"), "--labels", (takes() / "s3_labels.csv").string(), "--library", namedLibrary()});
  ASSERT_EQ(scored.exit, 0) << scored.err;
  const nlohmann::json names3 = nlohmann::json::parse(scored.out)["names"];
  // Every label of s3 is known to the library (the synthetic sample's eight behaviours).
  EXPECT_GT(names3["accuracy"].get<double>(), 0.45);
  EXPECT_EQ(names3["unknown_frames"].get<int>(), 0);
}

TEST(CliLibrary, TakesSegmentedTogetherAreScoredWithOneMapping) {
  const auto built = runCli({"library", "build", take("s1"), take("s2"), take("s3"), "--truth-pattern",
                             "{stem}_labels.csv", "--out", in("together.json")});
  ASSERT_EQ(built.exit, 0) << built.err;
  const nlohmann::json report = nlohmann::json::parse(built.out);
  EXPECT_EQ(report["per_take"].size(), 3u);
  EXPECT_GT(report["together"]["accuracy"].get<double>(), 0.6);
  for (const auto& b : report["behaviours"]) EXPECT_TRUE(b["name"].is_null());
  // Merged with the named library: its names stay, one each.
  const auto merged = runCli({"library", "merge", namedLibrary(), in("together.json"), "--out", in("merged.json")});
  ASSERT_EQ(merged.exit, 0) << merged.err;
  const nlohmann::json mergedSummary = nlohmann::json::parse(merged.out);
  std::multiset<std::string> names;
  for (const auto& b : mergedSummary["behaviours"])
    if (b["name"].is_string()) names.insert(b["name"].get<std::string>());
  EXPECT_EQ(names.count("walk"), 1u);
  EXPECT_EQ(mergedSummary["takes"].size(), 5u);
}

TEST(CliLibrary, ABadOrNewerLibraryIsRefusedBeforeAnyWork) {
  const std::string bad = in("bad_library.json");
  std::ofstream(bad) << "{\"format\": \"motionseg behaviour library\",\n \"version\": 1,\n \"scale\": [1,";
  auto refused = runCli({"segment", take("s3"), "--library", bad});
  EXPECT_EQ(refused.exit, 2);
  EXPECT_EQ(refused.err.rfind(bad + ":3: not a library file", 0), 0u) << refused.err;
  EXPECT_TRUE(refused.out.empty());

  nlohmann::json newer = nlohmann::json::parse(slurp(namedLibrary()));
  newer["version"] = 9;
  const std::string future = in("future_library.json");
  std::ofstream(future) << newer.dump();
  refused = runCli({"eval", take("s3"), "--labels", (takes() / "s3_labels.csv").string(), "--library", future});
  EXPECT_EQ(refused.exit, 2);
  EXPECT_NE(refused.err.find("a library of version 9, written by a newer motionseg"), std::string::npos) << refused.err;
  refused = runCli({"batch", take("s3"), "--library", future});
  EXPECT_EQ(refused.exit, 2);
  EXPECT_NE(refused.err.find("version 9"), std::string::npos) << refused.err;
  // A labels pattern that finds no labels names the take.
  refused = runCli({"library", "build", take("s3"), "--labels-pattern", "{stem}_none.csv", "--out", in("x.json")});
  EXPECT_EQ(refused.exit, 2);
  EXPECT_NE(refused.err.find("no labels at"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(in("x.json")));
  EXPECT_EQ(runCli(std::vector<std::string>{"library", "fly"}).exit, 2);
  EXPECT_EQ(runCli({"segment", take("s3"), "--csv", in("y.csv")}).exit, 2);
}

TEST(CliLibrary, BatchNamesEveryFileAndSummarisesTheNames) {
  const auto batch = runCli({"batch", take("s3"), take("s2"), "--labels-pattern", "{stem}_labels.csv", "--library",
                             namedLibrary(), "-j", "1"});
  ASSERT_EQ(batch.exit, 0) << batch.err;
  std::istringstream lines(batch.out);
  std::string line;
  int files = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json entry = nlohmann::json::parse(line);
    ASSERT_TRUE(entry["ok"].get<bool>()) << line;
    EXPECT_FALSE(entry["library"].empty());
    EXPECT_TRUE(entry["names"]["accuracy"].is_number());
    EXPECT_FALSE(entry["confusion"].empty());
    ++files;
  }
  EXPECT_EQ(files, 2);
  EXPECT_NE(batch.err.find("named accuracy"), std::string::npos) << batch.err;
  EXPECT_NE(batch.err.find("accuracy with one mapping for all"), std::string::npos) << batch.err;
}

// The bars on subject 86 (docs/library.md), a little under today's numbers: together
// 0.963 with one mapping (the four alone: 0.961 on average), k 13 of 13; names carried to the
// fourth trial from the other three's labels: 0.899 of the frames right, on average.
TEST(CliLibrary, Subject86TogetherAndOpenSetKeepTheirScores) {
  MOTIONSEG_REQUIRE_DATA();
  const std::string asf = motionseg::test::dataPath("cmu86_zhou_aca/86.asf");
  const std::vector<std::string> trials = {"01", "09", "10", "11"};
  auto amc = [](const std::string& t) { return motionseg::test::dataPath("cmu86_zhou_aca/86_" + t + ".amc"); };
  std::vector<std::string> build = {"library", "build"};
  for (const std::string& t : trials) build.push_back(amc(t));
  for (const std::string a : {"--asf", asf.c_str(), "--truth-pattern", "{stem}_zhou.csv", "--out"}) build.push_back(a);
  build.push_back(in("cmu86_together.json"));
  const auto together = runCli(build);
  ASSERT_EQ(together.exit, 0) << together.err;
  const nlohmann::json report = nlohmann::json::parse(together.out);
  EXPECT_GE(report["together"]["accuracy"].get<double>(), 0.95);
  EXPECT_EQ(report["together"]["k"].get<int>(), 13);

  double right = 0;
  for (const std::string& held : trials) {
    std::vector<std::string> three = {"library", "build"};
    for (const std::string& t : trials)
      if (t != held) three.push_back(amc(t));
    const std::string lib = in("cmu86_without_" + held + ".json");
    for (const std::string a : {"--asf", asf.c_str(), "--labels-pattern", "{stem}_zhou.csv", "--out", lib.c_str()})
      three.push_back(a);
    ASSERT_EQ(runCli(three).exit, 0);
    const auto scored =
        runCli({"eval", amc(held), "--asf", asf, "--labels",
                motionseg::test::dataPath("cmu86_zhou_aca/86_" + held + "_zhou.csv"), "--library", lib});
    ASSERT_EQ(scored.exit, 0) << scored.err;
    right += nlohmann::json::parse(scored.out)["names"]["accuracy"].get<double>();
  }
  EXPECT_GE(right / 4, 0.88);
}

}  // namespace
