// The behaviour library (library.h, library_file.h) on hand-made takes whose answer is known.
#include "motionseg/library/library.h"

#include <gtest/gtest.h>

#include <string>

#include "motionseg/error.h"
#include "motionseg/library/library_file.h"
#include "pipeline_fixtures.h"

namespace motionseg {
namespace {

constexpr double kFps = 60;
constexpr int kPart = 240;  // 4 s a behaviour

// A take of the given behaviours, 4 s each, with the true segments (cluster = index into names).
TakeSegments take(const std::string& name, const std::vector<std::pair<test::Behaviour, std::string>>& parts,
                  bool labelled) {
  std::vector<std::pair<test::Behaviour, int>> sequence;
  for (const auto& [behaviour, label] : parts) sequence.push_back({behaviour, kPart});
  const Motion motion = test::sequence(kFps, sequence);
  TakeSegments out;
  out.take = {name, motion.frameCount, kFps};
  out.context = describeTake(motion);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    auto it = std::find(names.begin(), names.end(), parts[i].second);
    if (it == names.end()) it = names.insert(names.end(), parts[i].second);
    out.segments.push_back({int(i) * kPart, int(i + 1) * kPart, int(it - names.begin())});
  }
  if (labelled) out.names = names;
  return out;
}

// The behaviour of the segment that holds `frame` of take `t`.
int behaviourAt(const Library& library, int t, int frame) {
  for (const LibrarySegment& s : library.segments)
    if (s.take == t && s.start <= frame && frame < s.end) return s.behaviour;
  return -1;
}

TEST(Library, TakesSegmentedTogetherShareTheBehavioursTheyShare) {
  // Two takes sharing walk and punch; the second also squats.
  const std::vector<TakeSegments> takes = {
      take("a", {{test::walk, "walk"}, {test::punch, "punch"}, {test::walk, "walk"}, {test::punch, "punch"}}, false),
      take("b", {{test::squat, "squat"}, {test::punch, "punch"}, {test::walk, "walk"}, {test::squat, "squat"}}, false)};
  const Library library = buildLibrary(takes);
  ASSERT_EQ(library.behaviours.size(), 3u);
  EXPECT_TRUE(std::isfinite(library.threshold));
  const int walk = behaviourAt(library, 0, 10), punch = behaviourAt(library, 0, kPart + 10);
  EXPECT_NE(walk, punch);
  EXPECT_EQ(behaviourAt(library, 1, 2 * kPart + 10), walk);
  EXPECT_EQ(behaviourAt(library, 1, kPart + 10), punch);
  const int squat = behaviourAt(library, 1, 10);
  EXPECT_NE(squat, walk);
  EXPECT_NE(squat, punch);
  for (const Behaviour& b : library.behaviours) {
    EXPECT_TRUE(b.name.empty());
    EXPECT_EQ(b.colour.size(), 7u);
  }
  // The same input, the same library.
  EXPECT_EQ(libraryToJson(buildLibrary(takes)), libraryToJson(library));
}

TEST(Library, NamesCarryToANewTakeAndAnUnseenBehaviourIsUnknown) {
  const std::vector<TakeSegments> takes = {
      take("a", {{test::walk, "walk"}, {test::punch, "punch"}, {test::walk, "walk"}}, true),
      take("b", {{test::punch, "punch"}, {test::walk, "walk"}, {test::punch, "punch"}}, true)};
  const Library library = buildLibrary(takes);
  ASSERT_EQ(library.behaviours.size(), 2u);
  EXPECT_EQ(library.behaviours[0].name, "walk");
  EXPECT_EQ(library.behaviours[1].name, "punch");
  // A new take: walk, squat (never seen), punch.
  const TakeSegments fresh = take("c", {{test::walk, "walk"}, {test::squat, "squat"}, {test::punch, "punch"}}, false);
  const std::vector<NamedSegment> named = applyLibrary(library, fresh.context, fresh.segments, {});
  ASSERT_EQ(named.size(), 3u);
  EXPECT_EQ(behaviourLabel(library, named[0].behaviour), "walk");
  EXPECT_EQ(named[1].behaviour, -1);
  EXPECT_GT(named[1].distance, named[0].distance);
  EXPECT_GE(named[1].nearest, 0);
  EXPECT_EQ(behaviourLabel(library, named[2].behaviour), "punch");
  EXPECT_EQ(library.nearestRatio, 0);  // two behaviours: named by the threshold alone
  // Neighbours named alike are one segment.
  const std::vector<Segment> halves = {{0, kPart / 2, 0}, {kPart / 2, kPart, 1}, {kPart, 3 * kPart, 2}};
  const std::vector<NamedSegment> joined = applyLibrary(library, fresh.context, halves, {});
  ASSERT_GE(joined.size(), 2u);
  EXPECT_EQ(joined[0].end, kPart);
  EXPECT_EQ(behaviourLabel(library, joined[0].behaviour), "walk");
}

// A take whose frames are given: `pattern[r]` on row r plus a little deterministic noise, 100
// frames a segment at 30 per second, one segment per pattern.
TakeSegments handMade(const std::vector<Eigen::VectorXd>& patterns, const std::vector<std::string>& names) {
  TakeSegments out;
  constexpr int kFrames = 100;
  const int count = int(patterns.size()) * kFrames;
  out.take = {"hand-made", count, 30};
  out.context.fps = 30;
  out.context.frameCount = count;
  out.context.context.resize(kLibraryRows, count);
  for (int f = 0; f < count; ++f) {
    out.context.frames.push_back(f);
    for (int r = 0; r < kLibraryRows; ++r)
      out.context.context(r, f) = patterns[std::size_t(f / kFrames)](r) + 0.3 * std::sin(1.7 * f + 2.3 * r);
  }
  std::vector<std::string> distinct;
  for (std::size_t p = 0; p < patterns.size(); ++p) {
    int id = int(p);
    if (!names.empty()) {
      auto it = std::find(distinct.begin(), distinct.end(), names[p]);
      if (it == distinct.end()) it = distinct.insert(distinct.end(), names[p]);
      id = int(it - distinct.begin());
    }
    out.segments.push_back({int(p) * kFrames, int(p + 1) * kFrames, id});
  }
  out.names = distinct;
  return out;
}

// Behaviour `which` of three, each high on ten rows of its own, as patterns for handMade.
// shift: added to rows 30-39, which none of the three moves (another performer's few rows far
// off). sharedWithFirst: that many of the first behaviour's rows the third one moves too, so that
// the three are not equally far apart.
Eigen::VectorXd rowsBehaviour(int which, double shift = 0, int sharedWithFirst = 0) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(kLibraryRows);
  for (int r = which * 10; r < which * 10 + 10; ++r) v(r) += 4;
  if (which == 2)
    for (int r = 0; r < sharedWithFirst; ++r) v(r) += 4;
  for (int r = 30; r < 40; ++r) v(r) += shift;
  return v;
}

// A library of the three behaviours, each done twice alike.
Library threeBehaviours(int sharedWithFirst) {
  std::vector<Eigen::VectorXd> patterns;
  for (int repeat = 0; repeat < 2; ++repeat)
    for (int which = 0; which < 3; ++which) patterns.push_back(rowsBehaviour(which, 0, sharedWithFirst));
  return buildLibrary({handMade(patterns, {"a", "b", "c", "a", "b", "c"})});
}

double distanceToNearest(const Library& library, const TakeSegments& take, const NamedSegment& named) {
  return momentsDistance(momentsOf(take.context, library.scale, named.start, named.end),
                         library.behaviours[std::size_t(named.nearest)].moments);
}

TEST(Library, AnotherPerformerFartherFromEveryBehaviourIsStillNamed) {
  // The third behaviour shares two rows with the first: a behaviour left out of this library is
  // nearer one of the others than the next, and the ratio learnt is well under 1.
  const int shared = 2;
  const Library library = threeBehaviours(shared);
  ASSERT_EQ(library.behaviours.size(), 3u);
  EXPECT_GT(library.nearestRatio, 0);
  EXPECT_LT(library.nearestRatio, 0.9);
  // The same behaviours as another performer does them: a few rows of theirs far off, so that
  // each is beyond the threshold of its own behaviour, yet far nearer it than any other.
  const TakeSegments other =
      handMade({rowsBehaviour(1, 2, shared), rowsBehaviour(0, 2, shared), rowsBehaviour(2, 2, shared)}, {});
  const std::vector<NamedSegment> named = applyLibrary(library, other.context, other.segments, {});
  ASSERT_EQ(named.size(), 3u);
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_GT(distanceToNearest(library, other, named[s]), library.threshold);
    EXPECT_LT(named[s].ratio, library.nearestRatio);
  }
  EXPECT_EQ(behaviourLabel(library, named[0].behaviour), "b");
  EXPECT_EQ(behaviourLabel(library, named[1].behaviour), "a");
  EXPECT_EQ(behaviourLabel(library, named[2].behaviour), "c");
  // Halfway between two behaviours is neither: no nearer one than the other.
  const TakeSegments between = handMade({(rowsBehaviour(0, 0, shared) + rowsBehaviour(1, 0, shared)) / 2}, {});
  const std::vector<NamedSegment> unsure = applyLibrary(library, between.context, between.segments, {});
  ASSERT_EQ(unsure.size(), 1u);
  EXPECT_EQ(unsure[0].behaviour, -1);
  EXPECT_GT(unsure[0].ratio, 0.95);
}

TEST(Library, ASegmentClearlyNearerOneBehaviourIsNamedHoweverTightTheLibrarysOwnRepetitions) {
  // Three behaviours equally far apart, each done twice alike: the library's own segments are far
  // nearer their behaviour (against the next, about 0.3) than another performer's will be.
  const Library library = threeBehaviours(0);
  ASSERT_EQ(library.behaviours.size(), 3u);
  // Its behaviour left out, each of the library's segments is as near the other two: a ratio near
  // 1 is what a behaviour the library has not seen looks like, and the ratio learnt is that.
  EXPECT_GT(library.nearestRatio, 0.9);
  // Another performer's a, two fifths of the way to b: beyond the threshold of every behaviour,
  // and its ratio (about 0.7) above what the library's own repetitions alone would allow (about
  // 0.56), yet clearly nearer a than b.
  const Eigen::VectorXd a = rowsBehaviour(0, 2), b = rowsBehaviour(1, 2);
  const TakeSegments other = handMade({a + 0.4 * (b - a)}, {});
  const std::vector<NamedSegment> named = applyLibrary(library, other.context, other.segments, {});
  ASSERT_EQ(named.size(), 1u);
  EXPECT_GT(distanceToNearest(library, other, named[0]), library.threshold);
  EXPECT_GT(named[0].ratio, 0.65);
  EXPECT_LT(named[0].ratio, 0.8);
  EXPECT_EQ(behaviourLabel(library, named[0].behaviour), "a");
}

TEST(Library, ANamedSegmentHoldingTwoBehavioursIsCutWhereTheyChange) {
  const Library library = threeBehaviours(0);
  ASSERT_EQ(library.behaviours.size(), 3u);
  // 200 frames of a, then 100 of b, given as one segment (as the take's own clusters might):
  // nearer a than b as a whole, so named, and cut where b begins.
  const TakeSegments other = handMade({rowsBehaviour(0), rowsBehaviour(0), rowsBehaviour(1)}, {});
  const std::vector<NamedSegment> named = applyLibrary(library, other.context, {{0, 300, 0}}, {});
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(behaviourLabel(library, named[0].behaviour), "a");
  EXPECT_EQ(behaviourLabel(library, named[1].behaviour), "b");
  EXPECT_NEAR(named[0].end, 200, 3);
  EXPECT_EQ(named[1].start, named[0].end);
  EXPECT_EQ(named[1].end, 300);
  // One behaviour's segments stay whole.
  const std::vector<NamedSegment> whole = applyLibrary(library, other.context, {{0, 200, 0}, {200, 300, 1}}, {});
  ASSERT_EQ(whole.size(), 2u);
  EXPECT_EQ(whole[0].end, 200);
}

TEST(Library, AnUnknownSegmentIsCutWhereTheTakesFinerSegmentsAreAndEachPartNamed) {
  const int shared = 2;
  const Library library = threeBehaviours(shared);
  // a then b as one segment: as near one as the other, so unknown, and whole (the library's
  // decoding does not cut an unknown segment).
  const TakeSegments other = handMade({rowsBehaviour(0, 0, shared), rowsBehaviour(1, 0, shared)}, {});
  const std::vector<Segment> whole = {{0, 200, 0}}, finer = {{0, 100, 0}, {100, 200, 1}};
  const std::vector<NamedSegment> alone = applyLibrary(library, other.context, whole, {});
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_EQ(alone[0].behaviour, -1);
  // The take's finer segments part them: each part named.
  const std::vector<NamedSegment> parted = applyLibrary(library, other.context, whole, finer);
  ASSERT_EQ(parted.size(), 2u);
  EXPECT_EQ(behaviourLabel(library, parted[0].behaviour), "a");
  EXPECT_EQ(behaviourLabel(library, parted[1].behaviour), "b");
  EXPECT_EQ(parted[0].end, 100);
  // A behaviour the library has not seen stays unknown in every part, and the parts are one again.
  Eigen::VectorXd unseen = Eigen::VectorXd::Zero(kLibraryRows);
  for (int r = 40; r < 50; ++r) unseen(r) = 4;
  const TakeSegments fresh = handMade({unseen, unseen}, {});
  const std::vector<NamedSegment> still = applyLibrary(library, fresh.context, whole, finer);
  ASSERT_EQ(still.size(), 1u);
  EXPECT_EQ(still[0].behaviour, -1);
  EXPECT_EQ(still[0].end, 200);
  // An unknown part between two named ones stays apart from them.
  const TakeSegments mixed = handMade({rowsBehaviour(0, 0, shared), unseen, unseen, rowsBehaviour(1, 0, shared)}, {});
  const std::vector<NamedSegment> around =
      applyLibrary(library, mixed.context, {{0, 400, 0}}, {{0, 100, 0}, {100, 200, 1}, {200, 300, 2}, {300, 400, 3}});
  ASSERT_EQ(around.size(), 3u);
  EXPECT_EQ(behaviourLabel(library, around[0].behaviour), "a");
  EXPECT_EQ(around[1].behaviour, -1);
  EXPECT_EQ(around[1].start, 100);
  EXPECT_EQ(around[1].end, 300);
  EXPECT_EQ(behaviourLabel(library, around[2].behaviour), "b");
}

TEST(Library, ALooseRatioNamesOnlyWithinTheLibrarysOwnDistances) {
  // Three behaviours, the third sharing two rows with the first: left out in turn, each is nearer
  // one of the other two than the next by a ratio of its own, and the loose pair is learnt from
  // those ratios and distances.
  Library library = threeBehaviours(2);
  ASSERT_EQ(library.behaviours.size(), 3u);
  EXPECT_GT(library.looseRatio, library.nearestRatio);
  EXPECT_GT(library.looseDistance, library.threshold);
  EXPECT_TRUE(std::isfinite(library.looseDistance));
  // Three segments, each a take of its own (so that none is joined to another): two fifths of the
  // way from a to b; the same with a few rows far off (as near a by ratio, farther by distance);
  // halfway from a to b (near a, but no nearer it than b).
  const Eigen::VectorXd a = rowsBehaviour(0, 0, 2), b = rowsBehaviour(1, 0, 2);
  const Eigen::VectorXd nearA = a + 0.4 * (b - a);
  const std::vector<TakeSegments> takes = {handMade({nearA}, {}), handMade({nearA + rowsBehaviour(0, 3, 2) - a}, {}),
                                           handMade({a + 0.5 * (b - a)}, {})};
  // Named by the loose pair alone (the nearest ratio and the threshold set out of reach).
  library.nearestRatio = 0.01, library.threshold = 0.01;
  const auto applied = [&](const TakeSegments& take) {
    const std::vector<NamedSegment> named = applyLibrary(library, take.context, take.segments, {});
    EXPECT_EQ(named.size(), 1u);
    return named.front();
  };
  library.looseRatio = library.looseDistance = 0;
  std::vector<NamedSegment> before;
  std::vector<double> distance;
  for (const TakeSegments& take : takes) {
    before.push_back(applied(take));
    EXPECT_EQ(before.back().behaviour, -1);
    distance.push_back(distanceToNearest(library, take, before.back()));
  }
  ASSERT_LT(distance[0], distance[1]);
  ASSERT_LT(distance[2], distance[1]);
  ASSERT_LT(std::max(before[0].ratio, before[1].ratio), before[2].ratio);
  library.looseRatio = (std::max(before[0].ratio, before[1].ratio) + before[2].ratio) / 2;
  library.looseDistance = (std::max(distance[0], distance[2]) + distance[1]) / 2;
  EXPECT_EQ(behaviourLabel(library, applied(takes[0]).behaviour), "a");  // under both
  EXPECT_EQ(applied(takes[1]).behaviour, -1);                            // too far
  EXPECT_EQ(applied(takes[2]).behaviour, -1);                            // no nearer a than b
  // The far one would be named by the ratio alone: the distance is what refuses it.
  library.looseDistance = distance[1] + 1;
  EXPECT_EQ(behaviourLabel(library, applied(takes[1]).behaviour), "a");
}

TEST(Library, MixedLabelledAndUnlabelledTakesAreRefused) {
  std::vector<TakeSegments> takes = {take("a", {{test::walk, "walk"}}, true), take("b", {{test::punch, "p"}}, false)};
  EXPECT_THROW(buildLibrary(takes), InputError);
  EXPECT_THROW(buildLibrary({}), InputError);
}

TEST(Library, MergedLibrariesJoinNamesAndLinkTheUnnamed) {
  const Library walkPunch =
      buildLibrary({take("a", {{test::walk, "walk"}, {test::punch, "punch"}, {test::walk, "walk"}}, true)});
  const Library walkSquat =
      buildLibrary({take("b", {{test::squat, "squat"}, {test::walk, "walk"}, {test::squat, "squat"}}, true)});
  const Library merged = mergeLibraries(walkPunch, walkSquat);
  ASSERT_EQ(merged.behaviours.size(), 3u);
  std::vector<std::string> names;
  for (const Behaviour& b : merged.behaviours) names.push_back(b.name);
  EXPECT_EQ(std::count(names.begin(), names.end(), "walk"), 1);
  EXPECT_EQ(merged.takes.size(), 2u);
  EXPECT_EQ(merged.segments.size(), walkPunch.segments.size() + walkSquat.segments.size());
  // Both takes' walks are the one "walk".
  const int walk = behaviourAt(merged, 0, 10);
  EXPECT_EQ(behaviourLabel(merged, walk), "walk");
  EXPECT_EQ(behaviourAt(merged, 1, kPart + 10), walk);
}

TEST(LibraryFile, RoundTripsAndRefusesWhatItCannotRead) {
  const Library library =
      buildLibrary({take("a", {{test::walk, "walk"}, {test::punch, "punch"}, {test::walk, "walk"}}, true)});
  const std::string text = libraryToJson(library).dump();
  const Library read = libraryFromText(text, "lib.json");
  EXPECT_EQ(libraryToJson(read), libraryToJson(library));
  ASSERT_EQ(read.behaviours.size(), library.behaviours.size());
  for (std::size_t b = 0; b < read.behaviours.size(); ++b) {
    EXPECT_EQ(read.behaviours[b].moments.count, library.behaviours[b].moments.count);
    EXPECT_TRUE(read.behaviours[b].moments.mean.isApprox(library.behaviours[b].moments.mean, 1e-12));
  }
  const auto message = [](const std::string& text) {
    try {
      libraryFromText(text, "lib.json");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  nlohmann::json newer = libraryToJson(library);
  newer["version"] = 4;
  EXPECT_EQ(message(newer.dump()),
            "lib.json:0: a library of version 4, written by a newer motionseg; this one reads version 3: update "
            "motionseg or build the library again");
  // Version 2 had no loose ratio and distance: read, its naming learnt again from its segments
  // (three behaviours, so that there is a ratio to learn).
  const Library three = threeBehaviours(2);
  ASSERT_GT(three.looseRatio, 0);
  nlohmann::json older = libraryToJson(three);
  older["version"] = 2;
  older.erase("loose_ratio");
  older.erase("loose_distance");
  older["nearest_ratio"] = 0.5;
  const Library relearnt = libraryFromText(older.dump(), "lib.json");
  EXPECT_EQ(relearnt.nearestRatio, three.nearestRatio);
  EXPECT_EQ(relearnt.looseRatio, three.looseRatio);
  EXPECT_EQ(relearnt.looseDistance, three.looseDistance);
  nlohmann::json missing = libraryToJson(library);
  missing.erase("loose_distance");
  EXPECT_NE(message(missing.dump()).find("loose_distance"), std::string::npos);
  newer["version"] = 1;
  EXPECT_EQ(message(newer.dump()),
            "lib.json:0: a library of version 1, written by an older motionseg that described frames without the "
            "body-frame positions this one names by: build it again from its takes");
  EXPECT_NE(message("{\"format\": \"something else\"}").find("not a library file"), std::string::npos);
  EXPECT_EQ(message("{\n\"format\": \n").rfind("lib.json:3: not a library file", 0), 0u);
  nlohmann::json broken = libraryToJson(library);
  broken["segments"][1]["mean"][3] = "x";
  EXPECT_EQ(message(broken.dump()), "lib.json:0: segments[1].mean[3]: expected a number");
  broken = libraryToJson(library);
  broken["segments"][0]["behaviour"] = 7;
  EXPECT_EQ(message(broken.dump()), "lib.json:0: segments[0].behaviour: expected a whole number from 0 to 1");
  broken = libraryToJson(library);
  broken["rows"][0] = "another feature";
  EXPECT_NE(message(broken.dump()).find("describes frames otherwise"), std::string::npos);
  broken = libraryToJson(library);
  broken.erase("threshold");
  EXPECT_EQ(message(broken.dump()), "lib.json:0: library.threshold: missing");
}

}  // namespace
}  // namespace motionseg

namespace motionseg {
namespace {

TEST(Library, RenamedAndJoinedBehavioursHoldInEveryTake) {
  Library library =
      buildLibrary({take("a", {{test::walk, "walk"}, {test::punch, "punch"}, {test::squat, "squat"}}, true),
                    take("b", {{test::punch, "punch"}, {test::walk, "walk"}}, true)});
  ASSERT_EQ(library.behaviours.size(), 3u);
  renameBehaviour(library, 1, "jab");
  EXPECT_EQ(behaviourLabel(library, behaviourAt(library, 1, 10)), "jab");  // take b's punch too
  EXPECT_THROW(renameBehaviour(library, 1, "walk"), InputError);
  EXPECT_THROW(renameBehaviour(library, 5, "x"), InputError);
  const double squatFrames = library.behaviours[2].moments.count, jabFrames = library.behaviours[1].moments.count;
  joinBehaviours(library, 2, 1);  // jab into squat: squat keeps its name, and is id 1 now
  ASSERT_EQ(library.behaviours.size(), 2u);
  EXPECT_EQ(library.behaviours[1].name, "squat");
  EXPECT_DOUBLE_EQ(library.behaviours[1].moments.count, squatFrames + jabFrames);
  EXPECT_EQ(behaviourAt(library, 1, 10), 1);
  EXPECT_EQ(behaviourAt(library, 0, 2 * kPart + 10), 1);
  EXPECT_THROW(joinBehaviours(library, 1, 1), InputError);
  // Joined ids survive the file.
  EXPECT_EQ(libraryToJson(libraryFromText(libraryToJson(library).dump(), "x")), libraryToJson(library));
}

}  // namespace
}  // namespace motionseg
