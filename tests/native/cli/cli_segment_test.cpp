// The parameter JSON and documents of report_segmentation.cpp, and the `segment`, `eval` and
// `bench` commands run as a user would run them.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.h"
#include "motionseg/error.h"
#include "motionseg/report/report_motion.h"
#include "motionseg/report/report_segmentation.h"
#include "motionseg/segmentation/parameters.h"
#include "test_data.h"

using namespace motionseg;
namespace fs = std::filesystem;

namespace {

using Output = test::CliOutput;

const fs::path& scratch() { return test::scratchFolder(); }

Output run(const std::string& arguments) { return test::runCli(arguments); }
using test::slurp;

// A short synthetic motion and its truth, written once per test run.
const std::pair<std::string, std::string>& synthFiles() {
  static const std::pair<std::string, std::string> files = [] {
    const std::string bvh = (scratch() / "synth.bvh").string(), csv = (scratch() / "synth.csv").string();
    Output o = run("synth --out '" + bvh + "' --labels '" + csv + "' --seed 3 --frames 2400");
    EXPECT_EQ(o.exit, 0) << o.err;
    return std::make_pair(bvh, csv);
  }();
  return files;
}

void expectPartition(const nlohmann::json& segments, int frames) {
  int expected = 0;
  for (const auto& s : segments) {
    ASSERT_EQ(s["start"].get<int>(), expected);
    ASSERT_GT(s["end"].get<int>(), expected);
    ASSERT_GE(s["cluster"].get<int>(), 0);
    expected = s["end"].get<int>();
  }
  ASSERT_EQ(expected, frames);
}

}  // namespace

TEST(Params, FromJsonReadsFlagNamesNumbersAndStrings) {
  SegmentationParams p = paramsFromJson({{"k", 7},
                                         {"nmax", "40"},
                                         {"clusters", 3},
                                         {"downsample", "2"},
                                         {"merge", "0.25"},
                                         {"max-run", 4},
                                         {"bandwidth", 1.5},
                                         {"iterations", "0"},
                                         {"velocity-weight", 0.5},
                                         {"method", "paper"}});
  EXPECT_EQ(p.knn, 7);
  EXPECT_EQ(p.nmax, 40);
  EXPECT_EQ(p.clusters, 3);
  EXPECT_EQ(p.downsample, 2);
  EXPECT_DOUBLE_EQ(p.mergeThreshold, 0.25);
  EXPECT_EQ(p.maxRun, 4);
  EXPECT_DOUBLE_EQ(p.bandwidthScale, 1.5);
  EXPECT_EQ(p.maxIterations, 0);
  EXPECT_DOUBLE_EQ(p.velocityWeight, 0.5);
  EXPECT_EQ(p.additions, Additions::none());
  // Round trip, and defaults for what is missing.
  SegmentationParams back = paramsFromJson(paramsToJson(p));
  EXPECT_EQ(back.knn, 7);
  EXPECT_EQ(back.additions, Additions::none());
  EXPECT_EQ(paramsToJson(SegmentationParams{})["method"], "motionseg");
  EXPECT_EQ(paramsToJson(SegmentationParams{})["without"], "");
  // Additions left out by name; the others stay.
  SegmentationParams some = paramsFromJson({{"without", "refinement,windows"}});
  EXPECT_FALSE(some.additions.refinement);
  EXPECT_FALSE(some.additions.windows);
  EXPECT_TRUE(some.additions.context && some.additions.countChecks && some.additions.mergeTurns &&
              some.additions.minBehaviour && some.additions.splices && some.additions.timeScale);
  EXPECT_EQ(paramsToJson(some)["method"], "motionseg");
  EXPECT_EQ(paramsToJson(some)["without"], "windows,refinement");  // pipeline order
  EXPECT_EQ(paramsFromJson(paramsToJson(some)).additions, some.additions);
  // Every addition left out is the paper.
  std::string all;
  for (const std::string& name : additionNames()) all += name + ",";
  EXPECT_EQ(additionNames().size(), 10u);
  EXPECT_EQ(paramsFromJson({{"without", all}}).additions, Additions::none());
  EXPECT_EQ(paramsToJson(paramsFromJson({{"without", all}}))["method"], "paper");
  EXPECT_DOUBLE_EQ(back.mergeThreshold, 0.25);
  SegmentationParams defaults = paramsFromJson(nlohmann::json::object());
  EXPECT_EQ(defaults.knn, SegmentationParams{}.knn);
  EXPECT_EQ(defaults.nmax, SegmentationParams{}.nmax);
  EXPECT_EQ(defaults.additions, Additions{});
  EXPECT_EQ(paramsToJson(SegmentationParams{}).size(), 11u);
}

TEST(Params, FromJsonRefusesWhatItCannotUse) {
  auto message = [](const nlohmann::json& json) -> std::string {
    try {
      paramsFromJson(json);
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "parameters");
      EXPECT_EQ(error.line(), 0);
      return error.message();
    }
    return "accepted";
  };
  EXPECT_NE(message({{"knn", 5}}).find("unknown parameter 'knn'"), std::string::npos);
  EXPECT_NE(message({{"knn", 5}}).find("method"), std::string::npos);  // among the known ones
  EXPECT_NE(message({{"method", "fast"}}).find("method expects 'motionseg' or 'paper', got \"fast\""),
            std::string::npos);
  EXPECT_NE(message({{"method", 1}}).find("method expects"), std::string::npos);
  EXPECT_NE(message({{"without", "refine"}})
                .find("unknown addition 'refine' in without (known: context, k-checks, merges, windows, min-behaviour, "
                      "refinement, splices, time-scale, decode, rest)"),
            std::string::npos);
  EXPECT_NE(message({{"without", 3}}).find("without expects a list of additions"), std::string::npos);
  EXPECT_NE(message({{"k", 0}}).find("k must be in 1..100"), std::string::npos);
  EXPECT_NE(message({{"k", 2.5}}).find("k expects an integer"), std::string::npos);
  EXPECT_NE(message({{"nmax", "sixty"}}).find("nmax expects a number, got 'sixty'"), std::string::npos);
  EXPECT_NE(message({{"nmax", ""}}).find("expects a number"), std::string::npos);
  EXPECT_NE(message({{"nmax", true}}).find("expects a number"), std::string::npos);
  EXPECT_NE(message({{"bandwidth", 0}}).find("bandwidth must be greater than 0"), std::string::npos);
  EXPECT_NE(message({{"iterations", -1}}).find("iterations must be in 0..1000"), std::string::npos);
  EXPECT_NE(message({{"nmax", 1e12}}).find("nmax must be in"), std::string::npos);
  EXPECT_NE(message({{"merge", "nan"}}).find("expects a number"), std::string::npos);
  EXPECT_NE(message(nlohmann::json::array()).find("expected an object"), std::string::npos);
}

TEST(Report, SegmentationAndEvaluationDocuments) {
  SegmentationResult r;
  r.frames = 10;
  r.fps = 120;
  r.k = 2;
  r.segments = {{0, 4, 0}, {4, 10, 1}};
  r.initialK = 1;
  r.initialSegments = {{0, 10, 0}};
  r.reducedStart = {0, 2, 4, 6};
  r.energy = {3.0, 2.0};
  r.timings = {1.0, 2.0, 3.0, 6.5};
  nlohmann::json j = segmentationJson(r, 0.5);
  EXPECT_EQ(j["frames"], 10);
  EXPECT_EQ(j["k"], 2);
  EXPECT_EQ(j["segments"][1], nlohmann::json({{"start", 4}, {"end", 10}, {"cluster", 1}}));
  EXPECT_EQ(j["initial"]["k"], 1);
  EXPECT_EQ(j["initial"]["segments"].size(), 1u);
  EXPECT_EQ(j["params"]["nmax"], 60);
  EXPECT_EQ(j["reduced_frames"], 4);
  EXPECT_DOUBLE_EQ(j["timings_ms"]["parse"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["timings_ms"]["aca"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j["timings_ms"]["total"].get<double>(), 7.0);

  Scores f;
  f.accuracy = 0.75;
  f.k = 2;
  f.kTrue = 3;
  f.clusterToLabel = {2, -1};
  f.labels = {"a", "b", "c"};
  Scores i;
  i.accuracy = 0.5;
  nlohmann::json e = evaluationJson(f, i);
  EXPECT_DOUBLE_EQ(e["accuracy"].get<double>(), 0.75);
  EXPECT_EQ(e["k_true"], 3);
  EXPECT_EQ(e["cluster_to_label"], nlohmann::json({2, -1}));
  EXPECT_EQ(e["labels"][2], "c");
  EXPECT_DOUBLE_EQ(e["initial"]["accuracy"].get<double>(), 0.5);
  for (const char* key : {"precision", "recall", "cuts", "true_cuts", "correct_cuts"}) {
    EXPECT_TRUE(e.contains(key)) << key;
    EXPECT_TRUE(e["initial"].contains(key)) << key;
  }
}

TEST(CliSegment, SegmentsASynthSampleDeterministically) {
  const auto& [bvh, csv] = synthFiles();
  Output a = run("segment '" + bvh + "' --nmax 40");
  ASSERT_EQ(a.exit, 0) << a.err;
  nlohmann::json j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["frames"], 2400);
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 120.0);
  EXPECT_EQ(j["params"]["nmax"], 40);
  expectPartition(j["segments"], 2400);
  expectPartition(j["initial"]["segments"], 2400);
  EXPECT_GE(j["k"].get<int>(), 1);
  EXPECT_TRUE(a.err.empty()) << "no progress unless asked: " << a.err;
  Output b = run("segment '" + bvh + "' --nmax=40");
  ASSERT_EQ(b.exit, 0) << b.err;
  nlohmann::json k = nlohmann::json::parse(b.out);
  EXPECT_EQ(j["segments"], k["segments"]);
  EXPECT_EQ(j["initial"], k["initial"]);
}

TEST(CliSegment, ProgressBarOnlyWhenAsked) {
  const auto& [bvh, csv] = synthFiles();
  Output o = run("segment '" + bvh + "' --progress");
  ASSERT_EQ(o.exit, 0) << o.err;
  EXPECT_NE(o.err.find("features"), std::string::npos);
  EXPECT_NE(o.err.find("aca"), std::string::npos);
  EXPECT_NE(o.err.find("100%"), std::string::npos);
  EXPECT_NO_THROW(nlohmann::json::parse(o.out));  // stdout stays clean JSON
}

TEST(CliSegment, EvalScoresTheSynthSample) {
  const auto& [bvh, csv] = synthFiles();
  Output o = run("eval '" + bvh + "' --labels '" + csv + "'");
  ASSERT_EQ(o.exit, 0) << o.err;
  nlohmann::json e = nlohmann::json::parse(o.out);
  for (const char* key : {"accuracy", "precision", "recall"}) {
    EXPECT_GE(e[key].get<double>(), 0.0);
    EXPECT_LE(e[key].get<double>(), 1.0);
    EXPECT_GE(e["initial"][key].get<double>(), 0.0);
  }
  EXPECT_GE(e["k_true"].get<int>(), 2);
  EXPECT_GT(e["true_cuts"].get<int>(), 0);
  EXPECT_EQ(e["cluster_to_label"].size(), e["k"].get<std::size_t>());
  // Given the true number of behaviours, clean synthetic behaviours with exact truth must be
  // recovered far better than chance (1/8), and ACA must not undo the initial segmentation.
  Output forced = run("eval '" + bvh + "' --labels '" + csv + "' --clusters " + std::to_string(e["k_true"].get<int>()));
  ASSERT_EQ(forced.exit, 0) << forced.err;
  nlohmann::json f = nlohmann::json::parse(forced.out);
  EXPECT_GT(f["accuracy"].get<double>(), 0.6);
  EXPECT_GE(f["accuracy"].get<double>(), f["initial"]["accuracy"].get<double>() - 0.05);
}

// `score` gives eval's scores for segments made elsewhere: the same numbers as eval when fed
// the segments eval scored, written as a CSV.
TEST(CliScore, ScoresACsvSegmentationLikeEval) {
  const auto& [bvh, csv] = synthFiles();
  Output segmented = run("segment '" + bvh + "'");
  ASSERT_EQ(segmented.exit, 0) << segmented.err;
  const nlohmann::json doc = nlohmann::json::parse(segmented.out);
  const std::string resultCsv = (scratch() / "result.csv").string();
  {
    std::ofstream file(resultCsv);
    file << "start_frame,end_frame,label,start_s\n";  // extra columns, as the studio writes
    for (const auto& s : doc["segments"])
      file << s["start"].get<int>() + 1 << "," << s["end"].get<int>() << ",c" << s["cluster"].get<int>() << ",0\n";
  }
  Output scored = run("score '" + resultCsv + "' --labels '" + csv + "'");
  ASSERT_EQ(scored.exit, 0) << scored.err;
  Output evaluated = run("eval '" + bvh + "' --labels '" + csv + "'");
  ASSERT_EQ(evaluated.exit, 0) << evaluated.err;
  const nlohmann::json s = nlohmann::json::parse(scored.out), e = nlohmann::json::parse(evaluated.out);
  for (const char* key :
       {"accuracy", "precision", "recall", "k", "k_true", "cuts", "true_cuts", "correct_cuts", "labels"})
    EXPECT_EQ(s[key], e[key]) << key;
  EXPECT_EQ(s["result_labels"].size(), s["k"].get<std::size_t>());
  // The truth against itself is perfect.
  const nlohmann::json self = nlohmann::json::parse(run("score '" + csv + "' --labels '" + csv + "'").out);
  EXPECT_EQ(self["accuracy"], 1.0);
  EXPECT_EQ(self["precision"], 1.0);
  EXPECT_EQ(self["recall"], 1.0);
}

TEST(CliScore, ExplainsBadInput) {
  const auto& csv = synthFiles().second;
  const std::string shortCsv = (scratch() / "score-short.csv").string();
  std::ofstream(shortCsv) << "1,100,a\n101,2000,b\n";
  Output o = run("score '" + shortCsv + "' --labels '" + csv + "'");
  EXPECT_EQ(o.exit, 2);
  // The line of the labels' last row, the one that ends past the motion.
  EXPECT_EQ(o.err.rfind(csv + ":9: the labels cover frames 1..2400 but " + shortCsv + " has 2000 frames", 0), 0u)
      << o.err;
  const std::string gapCsv = (scratch() / "score-gap.csv").string();
  std::ofstream(gapCsv) << "1,100,a\n201,2400,b\n";
  o = run("score '" + gapCsv + "' --labels '" + csv + "'");
  EXPECT_EQ(o.exit, 2);
  EXPECT_EQ(o.err, gapCsv + ":0: the segments must cover every frame from 1 on, without gaps or overlaps\n");
  o = run("score '" + csv + "' --labels '" + csv + "' --fps 0");
  EXPECT_EQ(o.exit, 2);
  EXPECT_EQ(o.err, "arguments:0: --fps must be a positive frame rate, got 0\n");
  o = run("score '" + csv + "' --labels '" + csv + "' --k 3");
  EXPECT_EQ(o.exit, 2);
  EXPECT_EQ(o.err, "arguments:0: score: unknown option --k\n");
  o = run("score '" + csv + "'");
  EXPECT_EQ(o.exit, 2);
  EXPECT_EQ(o.err, "arguments:0: missing --labels\n");
}

TEST(CliSegment, BadInvocationsExitTwoWithOneLine) {
  const auto& [bvh, csv] = synthFiles();
  Output unknown = run("segment '" + bvh + "' --knn 5");
  EXPECT_EQ(unknown.exit, 2);
  EXPECT_EQ(unknown.err.rfind("parameters:0: unknown parameter 'knn'", 0), 0u) << unknown.err;
  Output range = run("segment '" + bvh + "' --k 0");
  EXPECT_EQ(range.exit, 2);
  EXPECT_EQ(range.err.rfind("parameters:0: k must be in 1..100", 0), 0u) << range.err;
  Output noFile = run("segment");
  EXPECT_EQ(noFile.exit, 2);
  EXPECT_EQ(noFile.err.rfind("arguments:0: segment expects one MOTION file", 0), 0u) << noFile.err;
  Output noLabels = run("eval '" + bvh + "'");
  EXPECT_EQ(noLabels.exit, 2);
  EXPECT_EQ(noLabels.err, "arguments:0: missing --labels\n");
  const std::string badCsv = (scratch() / "bad.csv").string();
  std::ofstream(badCsv) << "start_frame,end_frame,label\n1,100,a\n90,80,b\n";
  Output bad = run("eval '" + bvh + "' --labels '" + badCsv + "'");
  EXPECT_EQ(bad.exit, 2);
  EXPECT_EQ(bad.err.rfind(badCsv + ":3: end_frame 80 is before start_frame 90", 0), 0u) << bad.err;
  const std::string shortCsv = (scratch() / "short.csv").string();
  std::ofstream(shortCsv) << "1,100,a\n101,2000,b\n";
  Output mismatch = run("eval '" + bvh + "' --labels '" + shortCsv + "'");
  EXPECT_EQ(mismatch.exit, 2);
  EXPECT_NE(mismatch.err.find("the labels cover frames 1..2000"), std::string::npos) << mismatch.err;
}

TEST(CliSegment, RealCmuSequenceAgainstZhouLabels) {
  MOTIONSEG_REQUIRE_DATA();
  // CPU time of the child rather than wall time, so a busy machine does not fail the budget.
  auto childCpuSeconds = [] {
    struct rusage usage {};
    getrusage(RUSAGE_CHILDREN, &usage);
    return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
           1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  };
  const double cpuBefore = childCpuSeconds();
  Output o = run("eval '" + test::dataPath("cmu86_zhou_aca/86_09.amc") + "' --asf '" +
                 test::dataPath("cmu86_zhou_aca/86.asf") + "' --labels '" +
                 test::dataPath("cmu86_zhou_aca/86_09_zhou.csv") + "'");
  ASSERT_EQ(o.exit, 0) << o.err;
  nlohmann::json e = nlohmann::json::parse(o.out);
  EXPECT_EQ(e["k_true"], 4);  // walk, look_around, clap, stand_and_clap
  EXPECT_EQ(e["true_cuts"], 4);
  EXPECT_GT(e["accuracy"].get<double>(), 0.9);  // 0.933 today (docs/benchmarks.md)
  // The budget: the whole pipeline on 86_09 (4794 frames) within 1 s on one core; this
  // includes loading the AMC and scoring.
  EXPECT_LT(childCpuSeconds() - cpuBefore, 1.0);

  // ACA's energy on real features never rises from one iteration to the next.
  Output seg = run("segment '" + test::dataPath("cmu86_zhou_aca/86_09.amc") + "' --asf '" +
                   test::dataPath("cmu86_zhou_aca/86.asf") + "'");
  ASSERT_EQ(seg.exit, 0) << seg.err;
  const nlohmann::json energy = nlohmann::json::parse(seg.out)["energy"];
  ASSERT_GE(energy.size(), 2u);
  for (std::size_t i = 1; i < energy.size(); ++i)
    EXPECT_LE(energy[i].get<double>(), energy[i - 1].get<double>() + 1e-9) << "iteration " << i;
  EXPECT_LT(energy.back().get<double>(), energy.front().get<double>());
}

TEST(CliBench, RunsAManifestAndWritesTables) {
  const fs::path dir = scratch() / "bench";
  fs::create_directories(dir);
  synthFiles();
  std::ofstream(dir / "manifest.json") << nlohmann::json{
      {"data", scratch().string()},
      {"params", {{"nmax", 40}}},
      {"development", {"pairs"}},
      {"sequences",
       {{{"name", "file_pair"}, {"group", "pairs"}, {"motion", "synth.bvh"}, {"labels", "synth.csv"}},
        {{"name", "built_in"}, {"group", "synth"}, {"synth", {{"seed", 2}, {"frames", 1200}}}},
        {{"name", "missing"},
         {"group", "pairs"},
         {"motion", "absent.bvh"},
         {"labels", "synth.csv"}}}}}.dump();
  // --data explicitly: $MOTIONSEG_DATA would otherwise take precedence over the manifest's.
  Output o = run("bench --manifest '" + (dir / "manifest.json").string() + "' --data '" + scratch().string() +
                 "' --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(o.exit, 0) << o.err;
  nlohmann::json results = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  ASSERT_EQ(results["sequences"].size(), 3u);
  const auto& pair = results["sequences"][0];
  EXPECT_EQ(pair["group"], "pairs");
  EXPECT_EQ(pair["frames"], 2400);
  EXPECT_GT(pair["reduced_frames"].get<int>(), 0);
  EXPECT_LT(pair["reduced_frames"].get<int>(), 2400);
  EXPECT_GT(pair["peak_rss_mb"].get<double>(), 1.0);
  EXPECT_GT(pair["cpu_s"].get<double>(), 0.0);
  EXPECT_EQ(pair["params"]["nmax"], 40);
  EXPECT_TRUE(pair["final"].contains("accuracy"));
  EXPECT_TRUE(pair["final"].contains("tolerant_accuracy"));
  EXPECT_EQ(results["sequences"][1]["frames"], 1200);
  EXPECT_NE(results["sequences"][2]["error"].get<std::string>().find("absent.bvh"), std::string::npos);
  // Groups in order of appearance, the development benchmark after the last group it holds;
  // a sequence that failed is in no mean.
  const auto& groups = results["groups"];
  std::vector<std::string> order;
  const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(slurp(dir / "out" / "results.json"));
  for (auto it = ordered["groups"].begin(); it != ordered["groups"].end(); ++it) order.push_back(it.key());
  EXPECT_EQ(order, (std::vector<std::string>{"pairs", "development", "synth"}));
  EXPECT_EQ(groups["pairs"]["sequences"], 1);
  EXPECT_EQ(groups["development"]["sequences"], 1);
  EXPECT_DOUBLE_EQ(groups["pairs"]["final"]["accuracy"].get<double>(), pair["final"]["accuracy"].get<double>());
  EXPECT_EQ(groups["pairs"]["worst"]["name"], "file_pair");
  EXPECT_EQ(groups["pairs"]["final"]["k_exact"], pair["final"]["k"] == pair["final"]["k_true"] ? 1 : 0);
  // Each stage's scores: CFSFDP, ACA alone, ACA + refinement.
  EXPECT_DOUBLE_EQ(groups["pairs"]["aca"]["accuracy"].get<double>(), pair["aca"]["accuracy"].get<double>());
  EXPECT_DOUBLE_EQ(groups["pairs"]["initial"]["accuracy"].get<double>(), pair["initial"]["accuracy"].get<double>());
  // The cut error of a group of one is that sequence's own median.
  const double error = pair["final"]["median_cut_error_s"].get<double>();
  EXPECT_GE(error, 0.0);
  EXPECT_DOUBLE_EQ(groups["pairs"]["final"]["cut_error_s"].get<double>(), error);
  // The tables: the summary by group, the stages, the additions, every sequence.
  const std::string table = slurp(dir / "out" / "results.md");
  char summary[160];
  std::snprintf(summary, sizeof summary, "| pairs | 1 | %.3f | %.3f | %.3f | %.3f | %.2f |",
                pair["final"]["accuracy"].get<double>(), pair["final"]["precision"].get<double>(),
                pair["final"]["recall"].get<double>(), pair["final"]["tolerant_accuracy"].get<double>(), error);
  EXPECT_NE(table.find(summary), std::string::npos) << table;
  EXPECT_NE(table.find("| file_pair | pairs | 2400 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| missing | pairs | error: "), std::string::npos) << table;
  // The paper as published and each addition left out, run on the same sequence with the
  // manifest's other parameters; leaving the refinement out gives ACA's own scores.
  const auto& paper = pair["paper"];
  EXPECT_TRUE(paper.contains("accuracy"));
  EXPECT_EQ(paper["k_true"], pair["final"]["k_true"]);
  EXPECT_DOUBLE_EQ(groups["pairs"]["paper"]["accuracy"].get<double>(), paper["accuracy"].get<double>());
  for (const std::string& name : additionNames()) {
    EXPECT_TRUE(pair["without"][name].contains("accuracy")) << name;
    EXPECT_NE(table.find("| `" + name + "` |"), std::string::npos) << name;
  }
  EXPECT_DOUBLE_EQ(groups["pairs"]["without"]["refinement"]["accuracy"].get<double>(),
                   pair["aca"]["accuracy"].get<double>());
  EXPECT_NE(table.find("| all (the paper as published) |"), std::string::npos);

  // --quick: the scores alone, no variants; --group: one group's sequences.
  o = run("bench --manifest '" + (dir / "manifest.json").string() + "' --data '" + scratch().string() + "' --out '" +
          (dir / "quick").string() + "' --quick --group synth");
  ASSERT_EQ(o.exit, 0) << o.err;
  results = nlohmann::json::parse(slurp(dir / "quick" / "results.json"));
  ASSERT_EQ(results["sequences"].size(), 1u);
  EXPECT_EQ(results["sequences"][0]["name"], "built_in");
  EXPECT_FALSE(results["sequences"][0].contains("paper"));
  EXPECT_FALSE(results["groups"]["synth"].contains("paper"));
  EXPECT_EQ(slurp(dir / "quick" / "results.md").find("the paper as published) |"), std::string::npos);
}

// "tempo" plays a sequence faster or slower: its frame rate scaled, its frames and truth kept.
TEST(CliBench, ATempoScalesTheFrameRate) {
  const fs::path dir = scratch() / "tempo";
  fs::create_directories(dir);
  const nlohmann::json synth = {{"seed", 2}, {"frames", 1200}};
  std::ofstream(dir / "manifest.json") << nlohmann::json{{"sequences",
                                                          {{{"name", "own"}, {"synth", synth}},
                                                           {{"name", "slow"}, {"synth", synth}, {"tempo", 0.8}},
                                                           {{"name", "bad"}, {"synth", synth}, {"tempo", 0}}}}}
                                              .dump();
  Output o = run("bench --manifest '" + (dir / "manifest.json").string() + "' --data '" + dir.string() + "' --out '" +
                 (dir / "out").string() + "' --quick");
  ASSERT_EQ(o.exit, 0) << o.err;
  const nlohmann::json results = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  ASSERT_EQ(results["sequences"].size(), 3u);
  const auto &own = results["sequences"][0], &slow = results["sequences"][1];
  EXPECT_EQ(own["fps"], 120.0);
  EXPECT_DOUBLE_EQ(slow["fps"].get<double>(), 96.0);
  EXPECT_EQ(slow["frames"], own["frames"]);
  EXPECT_EQ(slow["final"]["k_true"], own["final"]["k_true"]);
  EXPECT_NE(results["sequences"][2]["error"].get<std::string>().find("tempo"), std::string::npos);
}

TEST(CliBench, JoinsHdm05CutsCrossFadedOrAsTheyAre) {
  MOTIONSEG_REQUIRE_DATA();
  const fs::path dir = scratch() / "join";
  fs::create_directories(dir);
  auto join = [](std::vector<std::string> cuts, const std::string& seams) {
    return nlohmann::json{
        {"asf", "hdm05_cuts_jointlearning/HDM_bd.asf"},
        {"cuts_csv", {"hdm05_cuts_jointlearning/cuts_labels.csv", "hdm05_cuts_extra/cuts_labels.csv"}},
        {"cuts", cuts},
        {"seams", seams}};
  };
  const std::vector<std::string> two = {"hdm05_cuts_jointlearning/HDM_bd_jogLeftCircle4StepsRstart_001_120.amc",
                                        "hdm05_cuts_extra/HDM_bd_squat1Reps_003_120.amc"};
  std::ofstream(dir / "manifest.json") << nlohmann::json{
      {"sequences",
       {{{"name", "as_they_are"}, {"join", join(two, "hard")}},
        {{"name", "cross_faded"}, {"seed", 7}, {"join", join(two, "crossfade")}},
        {{"name", "mixed_actors"},
         {"join", join({"hdm05_cuts_jointlearning/HDM_bd_squat1Reps_001_120.amc",
                        "hdm05_cuts_jointlearning/HDM_bk_squat1Reps_013_120.amc"},
                       "hard")}},
        {{"name", "bad_seams"},
         {"join", join(two, "blend")}}}}}.dump();
  Output o = run("bench --manifest '" + (dir / "manifest.json").string() + "' --data '" + test::sharedDataDir() +
                 "' --out '" + (dir / "out").string() + "' --export '" + (dir / "export").string() + "' --quick");
  ASSERT_EQ(o.exit, 0) << o.err;
  nlohmann::json results = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  EXPECT_EQ(results["sequences"][0]["frames"], 244 + 136);  // frame counts from the two cuts CSVs
  EXPECT_EQ(results["sequences"][0]["final"]["true_cuts"], 1);
  EXPECT_NE(results["sequences"][2]["error"].get<std::string>().find("one actor per sequence"), std::string::npos);
  EXPECT_NE(results["sequences"][3]["error"].get<std::string>().find("expected \"seams\": \"crossfade\" or \"hard\""),
            std::string::npos);
  EXPECT_EQ(slurp(dir / "export" / "as_they_are_labels.csv"),
            "start_frame,end_frame,label\n1,244,jogLeftCircle4StepsRstart\n245,380,squat1Reps\n");
  // Cross-faded: the squat overlaps the jog's end for 0.3-0.6 s (a third of the squat's 136
  // frames at most), the true cut in the middle of the overlap, the overlap its transition range.
  std::istringstream fadedCsv(slurp(dir / "export" / "cross_faded_labels.csv"));
  std::string header, first, second;
  std::getline(fadedCsv, header);
  std::getline(fadedCsv, first);
  std::getline(fadedCsv, second);
  int end = 0, lo = 0, hi = 0;
  ASSERT_EQ(std::sscanf(first.c_str(), "1,%d,jogLeftCircle4StepsRstart,%d,%d", &end, &lo, &hi), 3) << first;
  const int overlap = hi - lo;
  EXPECT_GE(overlap, 36);  // 0.3 s at 120 fps
  EXPECT_LE(overlap, 136 / 3);
  EXPECT_EQ(lo, 244 - overlap);
  EXPECT_EQ(end, lo + overlap / 2);
  EXPECT_EQ(results["sequences"][1]["frames"], 380 - overlap);
  EXPECT_EQ(second, std::to_string(end + 1) + "," + std::to_string(380 - overlap) + ",squat1Reps,,");
  auto positions = [&](const std::string& name, int frame) {
    Output p = run("positions '" + (dir / "export" / (name + ".bvh")).string() + "' --frame " + std::to_string(frame));
    EXPECT_EQ(p.exit, 0) << p.err;
    std::vector<Eigen::Vector3d> out;
    const nlohmann::json pose = nlohmann::json::parse(p.out);
    for (const auto& joint : pose["joints"]) {
      const auto& q = joint["position"];
      out.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
    }
    return out;
  };
  // The second cut starts where the first ended, on the ground plane (Y is up).
  const auto last = positions("as_they_are", 243), next = positions("as_they_are", 244),
             far = positions("as_they_are", 200);
  EXPECT_NEAR(last[0].x(), next[0].x(), 1e-3);
  EXPECT_NEAR(last[0].z(), next[0].z(), 1e-3);
  EXPECT_GT(std::abs(far[0].x() - last[0].x()) + std::abs(far[0].z() - last[0].z()), 0.5);  // the jog does move
  // How far the joints move relative to the root from one frame to the next.
  auto largestStep = [&](const std::string& name, int frame) {
    auto a = positions(name, frame), b = positions(name, frame + 1);
    double largest = 0;
    for (std::size_t j = 0; j < a.size(); ++j) largest = std::max(largest, ((b[j] - b[0]) - (a[j] - a[0])).norm());
    return largest;
  };
  double jog = 0;
  for (int frame = 180; frame < 200; ++frame) jog = std::max(jog, largestStep("as_they_are", frame));
  EXPECT_GT(jog, 0.0);
  // As they are, the pose jumps at the seam (a splice, which the pipeline finds and cuts at);
  // cross-faded, no frame of the fade moves further than twice a frame of the jog.
  EXPECT_GT(largestStep("as_they_are", 243), 4 * jog);
  for (int frame = lo - 1; frame <= hi; frame += 4) EXPECT_LE(largestStep("cross_faded", frame), 2 * jog) << frame;
  Output seg = run("segment '" + (dir / "export" / "as_they_are.bvh").string() + "'");
  ASSERT_EQ(seg.exit, 0) << seg.err;
  EXPECT_EQ(nlohmann::json::parse(seg.out)["splices"], nlohmann::json::array({244}));
  seg = run("segment '" + (dir / "export" / "cross_faded.bvh").string() + "'");
  ASSERT_EQ(seg.exit, 0) << seg.err;
  EXPECT_EQ(nlohmann::json::parse(seg.out)["splices"], nlohmann::json::array());
}

// The regression floors of the HDM05 joins, the long takes, the tempo group and the library, with the
// project's own manifest (issue 25): a little under today's means, so that a change that loses
// quality there fails. Today (docs/benchmarks.md): smooth test half 0.770 / 0.702 / 0.661 (worst
// 0.473), tuning half 0.826 / 0.768 / 0.757 (worst 0.592), its wider draw of 120 joins 0.761 /
// 0.735 / 0.655 (worst 0.420), many-clip 0.736 (tuning) and 0.728
// (test), hard seams 0.881 / 0.814 / 0.993, long 0.873, tempo 0.907. And the seams are what they claim: no
// cross-fade holds a splice (a splice of a cut's own can be elsewhere: two of bk's hold a real
// jump), and every hard seam is one.
TEST(CliBench, TheJoinsKeepTheirScores) {
  MOTIONSEG_REQUIRE_DATA();
  const fs::path dir = scratch() / "joins";
  Output o = run("bench --manifest '" + test::benchManifest() + "' --data '" + test::sharedDataDir() + "' --out '" +
                 dir.string() + "' --quick");
  ASSERT_EQ(o.exit, 0) << o.err;
  const nlohmann::json results = nlohmann::json::parse(slurp(dir / "results.json"));
  struct Floor {
    const char* group;
    int sequences;
    double accuracy, precision, recall, worst;
  };
  for (const Floor& f :
       {Floor{"hdm05_test", 20, 0.75, 0.68, 0.64, 0.45}, Floor{"hdm05_tuning", 20, 0.81, 0.75, 0.74, 0.57},
        Floor{"hdm05_wide_tuning", 120, 0.75, 0.72, 0.64, 0.40}, Floor{"hdm05_many_tuning", 4, 0.72, 0.76, 0.73, 0.61},
        Floor{"hdm05_many_test", 4, 0.70, 0.76, 0.78, 0.58}, Floor{"hdm05_spliced", 20, 0.86, 0.79, 0.97, 0.62},
        Floor{"long", 4, 0.86, 0.70, 0.78, 0.81}, Floor{"tempo", 14, 0.89, 0.68, 0.75, 0.65}}) {
    const nlohmann::json& group = results["groups"][f.group];
    EXPECT_EQ(group["sequences"], f.sequences) << f.group;
    EXPECT_GE(group["final"]["accuracy"].get<double>(), f.accuracy) << f.group;
    EXPECT_GE(group["final"]["precision"].get<double>(), f.precision) << f.group;
    EXPECT_GE(group["final"]["recall"].get<double>(), f.recall) << f.group;
    EXPECT_GE(group["worst"]["accuracy"].get<double>(), f.worst) << f.group;
  }
  // The behaviour library's scenarios (issue 26; docs/library.md): subject 86's four trials
  // together 0.963 and each named by the others 0.899; bd's cuts carried to bk's joins 0.763
  // (tuning), 0.755 (the 60 wide tuning joins) and 0.787 (test), a left-out class unknown for 77,
  // 71 and 73 % of its frames, the other classes' for 14, 14 and 15 %.
  std::map<std::string, nlohmann::json> scenario;
  for (const auto& s : results["library"]) {
    ASSERT_FALSE(s.contains("error")) << s.dump();
    scenario[s.at("name").get<std::string>()] = s;
  }
  ASSERT_EQ(scenario.size(), 6u);
  EXPECT_GE(scenario.at("cmu86_together").at("accuracy").get<double>(), 0.95);
  EXPECT_GE(scenario.at("cmu86_open_set").at("accuracy").get<double>(), 0.88);
  for (const char* carry :
       {"hdm05_bd_tuning_to_bk_tuning", "hdm05_bd_tuning_to_bk_wide_tuning", "hdm05_bd_tuning_to_bk_test"}) {
    const nlohmann::json& row = scenario.at(carry);
    EXPECT_GE(row.at("named_accuracy").get<double>(), 0.74) << carry;
    EXPECT_GE(row.at("left_out_unknown").get<double>(), 0.70) << carry;
    EXPECT_LE(row.at("others_unknown").get<double>(), 0.17) << carry;
  }
  int smooth = 0, hard = 0;
  for (const auto& sequence : results["sequences"]) {
    const std::string group = sequence["group"];
    if (group.rfind("hdm05_", 0) != 0) continue;
    const auto& splices = sequence["splices"];
    for (const auto& window : sequence["final"]["true_cut_windows"]) {
      const bool spliced = std::any_of(splices.begin(), splices.end(), [&](const nlohmann::json& s) {
        return s.get<int>() >= window["lo"].get<int>() && s.get<int>() <= window["hi"].get<int>();
      });
      if (group == "hdm05_spliced") {
        EXPECT_TRUE(spliced) << sequence["name"] << " seam at " << window["frame"];
        ++hard;
      } else {
        EXPECT_FALSE(spliced) << sequence["name"] << " cross-fade at " << window["frame"];
        ++smooth;
      }
    }
  }
  EXPECT_GT(smooth, 400);
  EXPECT_GT(hard, 100);
}

// A forced k is a promise (issue 27): every sequence of the bench, forced to 6 clusters, gets
// 6, whatever its own count; ACA stops before an iteration that would empty a cluster, and no
// cluster is absorbed away.
TEST(CliBench, AForcedCountIsKeptOnEverySequence) {
  MOTIONSEG_REQUIRE_DATA();
  const fs::path dir = scratch() / "forced_k";
  fs::create_directories(dir);
  nlohmann::json manifest = nlohmann::json::parse(slurp(test::benchManifest()));
  manifest["params"] = {{"clusters", 6}};
  manifest["data"] = test::sharedDataDir();
  std::ofstream(dir / "manifest.json") << manifest.dump();
  Output o =
      run("bench --manifest '" + (dir / "manifest.json").string() + "' --out '" + (dir / "out").string() + "' --quick");
  ASSERT_EQ(o.exit, 0) << o.err;
  const nlohmann::json results = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  EXPECT_GE(results["sequences"].size(), 94u);  // every sequence of the manifest
  for (const auto& sequence : results["sequences"]) {
    ASSERT_TRUE(sequence.contains("final")) << sequence.dump();
    EXPECT_EQ(sequence["final"]["k"], 6) << sequence["name"];
  }
}

TEST(CliBench, JoinsWholeTakesWithTheirTruth) {
  const fs::path dir = scratch() / "takes";
  fs::create_directories(dir);
  synthFiles();  // scratch()/synth.bvh, 2400 frames
  std::ofstream(dir / "ab.csv") << "start_frame,end_frame,label,end_boundary_lo,end_boundary_hi\n"
                                   "1,1200,a,1150,1250\n1201,2400,b,2400,2400\n";
  std::ofstream(dir / "bc.csv") << "1,1000,b\n1001,2400,c\n";
  std::ofstream(dir / "arm.bvh")
      << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition "
         "Zposition Zrotation Xrotation Yrotation\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\n"
         "MOTION\nFrames: 2\nFrame Time: 0.0083333\n0 0 0 0 0 0\n0 0 0 0 0 0\n";
  std::ofstream(dir / "arm.csv") << "1,2,x\n";
  auto take = [](const std::string& motion, const std::string& labels) {
    return nlohmann::json{{"motion", motion}, {"labels", labels}};
  };
  std::ofstream(dir / "manifest.json") << nlohmann::json{
      {"sequences",
       {{{"name", "twice"}, {"takes", {take("synth.bvh", "takes/ab.csv"), take("synth.bvh", "takes/ab.csv")}}},
        {{"name", "goes_on"}, {"takes", {take("synth.bvh", "takes/ab.csv"), take("synth.bvh", "takes/bc.csv")}}},
        {{"name", "other_skeleton"},
         {"takes",
          {take("synth.bvh", "takes/ab.csv"),
           take("takes/arm.bvh",
                "takes/arm.csv")}}}}}}.dump();
  Output o = run("bench --manifest '" + (dir / "manifest.json").string() + "' --data '" + scratch().string() +
                 "' --out '" + (dir / "out").string() + "' --export '" + (dir / "export").string() + "'");
  ASSERT_EQ(o.exit, 0) << o.err;
  nlohmann::json results = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  EXPECT_EQ(results["sequences"][0]["frames"], 4800);
  EXPECT_EQ(results["sequences"][0]["final"]["true_cuts"], 3);
  // The second take's truth follows it; the seam is a cut without a transition range (+-0.5 s),
  // and a behaviour that goes on across the seam stays one segment.
  EXPECT_EQ(slurp(dir / "export" / "twice_labels.csv"),
            "start_frame,end_frame,label,end_boundary_lo,end_boundary_hi\n"
            "1,1200,a,1150,1250\n1201,2400,b,,\n2401,3600,a,3550,3650\n3601,4800,b,4800,4800\n");
  EXPECT_EQ(slurp(dir / "export" / "goes_on_labels.csv"),
            "start_frame,end_frame,label,end_boundary_lo,end_boundary_hi\n"
            "1,1200,a,1150,1250\n1201,3400,b,,\n3401,4800,c,,\n");
  EXPECT_NE(results["sequences"][2]["error"].get<std::string>().find("skeleton or frame rate differs"),
            std::string::npos)
      << results["sequences"][2].dump();
}
