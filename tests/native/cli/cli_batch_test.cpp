// `motionseg batch` through the real binary: files found in a folder, labels by a naming rule,
// a bad file reported in its line while the rest are done, -j 2 giving the lines of -j 1, a
// rerun with --out skipping what is done, --shard splitting the list, and --summary of the
// shards' results files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using motionseg::test::runCli;

// Two short synthetic takes with their labels, and a file that is no BVH.
const fs::path& takes() {
  static const fs::path folder = [] {
    const fs::path dir = motionseg::test::scratchFolder() / "batch_takes";
    fs::create_directories(dir / "more");
    for (const auto& [name, seed] : std::vector<std::pair<std::string, std::string>>{{"a", "1"}, {"more/b", "2"}})
      EXPECT_EQ(runCli({"synth", "--out", (dir / (name + ".bvh")).string(), "--labels",
                        (dir / (name + "_labels.csv")).string(), "--seed", seed, "--frames", "1200"})
                    .exit,
                0);
    std::ofstream(dir / "broken.bvh") << "HIERARCHY\nROOT Hips\n{\n";
    return dir;
  }();
  return folder;
}

std::map<std::string, nlohmann::json> linesByFile(const std::string& text) {
  std::map<std::string, nlohmann::json> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json entry = nlohmann::json::parse(line);
    lines[fs::path(entry.at("motion").get<std::string>()).filename().string()] = entry;
  }
  return lines;
}

}  // namespace

TEST(CliBatch, SegmentsAndScoresAFolderAndReportsABadFileWithoutStopping) {
  const auto r = runCli({"batch", takes().string(), "--labels-pattern", "{stem}_labels.csv", "-j", "2"});
  EXPECT_EQ(r.exit, 2) << "one file failed";
  const auto lines = linesByFile(r.out);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  for (const char* name : {"a.bvh", "b.bvh"}) {
    const nlohmann::json& line = lines.at(name);
    EXPECT_TRUE(line.at("ok").get<bool>()) << line.dump();
    EXPECT_EQ(line.at("frames"), 1200);
    EXPECT_GE(line.at("segments").size(), 1u);
    EXPECT_GT(line.at("scores").at("accuracy").get<double>(), 0.55) << name;  // 0.698 and 0.629 today
    EXPECT_TRUE(line.at("labels").get<std::string>().find("_labels.csv") != std::string::npos);
  }
  EXPECT_FALSE(lines.at("broken.bvh").at("ok").get<bool>());
  EXPECT_EQ(lines.at("broken.bvh").at("error").get<std::string>().rfind((takes() / "broken.bvh").string() + ":", 0), 0u)
      << lines.at("broken.bvh").dump();
  EXPECT_NE(r.err.find("3 files: 2 done, 1 failed"), std::string::npos) << r.err;
}

TEST(CliBatch, ParallelJobsGiveTheLinesOfOne) {
  const auto one = linesByFile(runCli({"batch", takes().string(), "--labels-pattern", "{stem}_labels.csv", "-j1"}).out);
  const auto two =
      linesByFile(runCli({"batch", takes().string(), "--labels-pattern", "{stem}_labels.csv", "--jobs", "2"}).out);
  ASSERT_EQ(one.size(), two.size());
  for (const auto& [name, line] : one) {
    nlohmann::json a = line, b = two.at(name);
    for (nlohmann::json* entry : {&a, &b}) entry->erase("seconds"), entry->erase("peak_rss_mb");
    EXPECT_EQ(a, b) << name;
  }
}

TEST(CliBatch, ARerunSkipsWhatIsDoneAndShardsSplitTheList) {
  const fs::path out = motionseg::test::scratchFolder() / "batch_results.jsonl";
  fs::remove(out);
  const std::string folder = takes().string();
  const auto first = runCli({"batch", folder, "--out", out.string(), "--shard", "1/2"});
  EXPECT_NE(first.out.find("2 files: "), std::string::npos) << "the summary goes to stdout with --out: " << first.out;
  const auto second = runCli({"batch", folder, "--out", out.string(), "--shard", "2/2"});
  EXPECT_NE(second.out.find("1 files: "), std::string::npos) << second.out;
  // Together the shards did every file once.
  EXPECT_EQ(linesByFile(motionseg::test::slurp(out)).size(), 3u);
  // A rerun over all of them skips the two done, tries the broken one again.
  const auto rerun = runCli({"batch", folder, "--out", out.string()});
  EXPECT_NE(rerun.out.find("3 files: 0 done, 1 failed, 2 skipped (done before)"), std::string::npos) << rerun.out;
  EXPECT_EQ(rerun.exit, 2);
}

TEST(CliBatch, SummaryOfShardsResultsFiles) {
  const fs::path one = motionseg::test::scratchFolder() / "batch_shard_1.jsonl";
  const fs::path two = motionseg::test::scratchFolder() / "batch_shard_2.jsonl";
  fs::remove(one);
  fs::remove(two);
  const std::string folder = takes().string();
  // Dealt largest first: a take to each shard, then broken.bvh to the first.
  EXPECT_EQ(
      runCli({"batch", folder, "--out", one.string(), "--shard", "1/2", "--labels-pattern", "{stem}_labels.csv"}).exit,
      2);
  EXPECT_EQ(
      runCli({"batch", folder, "--out", two.string(), "--shard", "2/2", "--labels-pattern", "{stem}_labels.csv"}).exit,
      0);
  const auto summary = runCli({"batch", "--summary", one.string(), two.string()});
  EXPECT_EQ(summary.exit, 2) << "a file is still failed";
  EXPECT_NE(summary.out.find("3 files: 2 done, 1 failed, 0 skipped"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("over the 2 scored, mean accuracy"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("of work in 2 results files"), std::string::npos) << summary.out;
  for (const char* name : {"a.bvh", "b.bvh", "broken.bvh"})
    EXPECT_NE(summary.out.find(name), std::string::npos) << name;

  // A later line of the same motion counts: the broken file, repaired and run again, is done.
  std::ofstream(one, std::ios::app) << nlohmann::json{{"motion", (fs::path(folder) / "broken.bvh").string()},
                                                      {"ok", true},
                                                      {"frames", 10},
                                                      {"k", 1},
                                                      {"segments", nlohmann::json::array()},
                                                      {"seconds", 0.5}}
                                           .dump()
                                    << "\n"
                                    << "{\"motion\": \"cut sh";  // the last line of an interrupted run
  const auto again = runCli({"batch", "--summary", one.string(), two.string()});
  EXPECT_EQ(again.exit, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("3 files: 3 done, 0 failed"), std::string::npos) << again.out;

  const auto missing = runCli({"batch", "--summary", "/nonexistent/results.jsonl"});
  EXPECT_EQ(missing.exit, 2);
  EXPECT_EQ(missing.err, "/nonexistent/results.jsonl:0: cannot open the results file\n");
  EXPECT_EQ(runCli(std::vector<std::string>{"batch", "--summary"}).err,
            "arguments:0: batch --summary expects one or more results files (--out)\n");
}

TEST(CliBatch, ARunAfterAnInterruptedOneStartsOnANewLine) {
  const fs::path out = motionseg::test::scratchFolder() / "batch_cut.jsonl";
  std::ofstream(out, std::ios::trunc) << "{\"motion\": \"cut sh";  // the last line of an interrupted run
  const std::string take = (takes() / "a.bvh").string();
  EXPECT_EQ(runCli({"batch", take, "--out", out.string()}).exit, 0);
  std::istringstream in(motionseg::test::slurp(out));
  std::string cut, line;
  std::getline(in, cut);
  std::getline(in, line);
  EXPECT_EQ(cut, "{\"motion\": \"cut sh");
  const nlohmann::json entry = nlohmann::json::parse(line, nullptr, false);
  ASSERT_TRUE(entry.is_object()) << line;
  EXPECT_EQ(entry.at("motion"), take);
  EXPECT_TRUE(entry.at("ok").get<bool>());
}

TEST(CliBatch, ShardsAreDealtLargestFirst) {
  // In name order every other file is long: dealt by name, one shard would get both long ones.
  const fs::path dir = motionseg::test::scratchFolder() / "batch_sizes";
  fs::create_directories(dir);
  for (const auto& [name, frames] :
       std::vector<std::pair<std::string, std::string>>{{"a", "2400"}, {"b", "1200"}, {"c", "2400"}, {"d", "1200"}})
    ASSERT_EQ(runCli({"synth", "--out", (dir / (name + ".bvh")).string(), "--labels",
                      (dir / (name + "_labels.csv")).string(), "--frames", frames})
                  .exit,
              0);
  for (const std::string shard : {"1/2", "2/2"}) {
    const auto lines = linesByFile(runCli({"batch", dir.string(), "--shard", shard}).out);
    ASSERT_EQ(lines.size(), 2u) << shard;
    int frames = 0;
    for (const auto& [name, line] : lines) frames += line.at("frames").get<int>();
    EXPECT_EQ(frames, 3600) << "shard " << shard << " has one long and one short take";
  }
}

TEST(CliBatch, BadArgumentsAreRefused) {
  EXPECT_EQ(runCli(std::string("batch")).exit, 2);
  const auto shard = runCli({"batch", takes().string(), "--shard", "3/2"});
  EXPECT_EQ(shard.exit, 2);
  EXPECT_EQ(shard.err, "arguments:0: --shard expects I/N with 1 <= I <= N, got '3/2'\n");
  for (const char* bad : {"1/99999999999", "1/2/3", "+1/2", "1/", "/2", "1 /2"})
    EXPECT_EQ(runCli({"batch", takes().string(), "--shard", bad}).exit, 2) << bad;
  EXPECT_EQ(runCli({"batch", takes().string(), "--nope", "1"}).err, "arguments:0: batch: unknown option --nope\n");
}

TEST(CliBatch, ACsvManifestNamesFilesAndLabelsRelativeToIt) {
  const fs::path manifest = takes() / "manifest.csv";
  std::ofstream(manifest) << "# the takes to score\nmotion,asf,labels\na.bvh,,a_labels.csv\nmore/b.bvh,,\n";
  const auto r = runCli({"batch", "--manifest", manifest.string(), "-j", "2"});
  EXPECT_EQ(r.exit, 0) << r.err;
  const auto lines = linesByFile(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  EXPECT_TRUE(lines.at("a.bvh").contains("scores"));
  EXPECT_FALSE(lines.at("b.bvh").contains("scores")) << "no labels named: segmented only";
  std::ofstream(manifest) << "file,labels\na.bvh,a_labels.csv\n";
  EXPECT_EQ(runCli({"batch", "--manifest", manifest.string()}).err,
            manifest.string() + ":1: expected a header naming the columns motion[,asf][,labels][,label]\n");
}
