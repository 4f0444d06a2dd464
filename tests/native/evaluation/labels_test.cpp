// Label CSV reading and writing: the formats of the shared data, and clear refusals.
#include <gtest/gtest.h>

#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"
#include "motionseg/io/motion_io.h"
#include "test_data.h"

using namespace motionseg;

namespace {

std::string errorOf(const std::string& text) {
  try {
    parseLabelsCsv(text, "t.csv");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(Labels, HeaderAndOneBasedInclusiveFrames) {
  auto truth = parseLabelsCsv("start_frame,end_frame,label\n1,10,walk\n11,25,jump\n", "t.csv");
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_EQ(truth[0].start, 0);
  EXPECT_EQ(truth[0].end, 10);
  EXPECT_EQ(truth[0].label, "walk");
  EXPECT_EQ(truth[1].start, 10);
  EXPECT_EQ(truth[1].end, 25);
  EXPECT_EQ(truth[1].endCutLo, -1);
  EXPECT_EQ(truth[1].endCutHi, -1);
}

TEST(Labels, NoHeaderCrlfBomCommentsAndExtraColumns) {
  auto truth = parseLabelsCsv("\xEF\xBB\xBF# made by hand\r\n1, 5 ,\"a, b\",x\r\n\r\n6,8,c,y\r\n", "t.csv");
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_EQ(truth[0].label, "a, b");
  EXPECT_EQ(truth[1].start, 5);
  EXPECT_EQ(truth[1].end, 8);
}

TEST(Labels, ColumnsFoundByNameInAnyOrder) {
  auto truth = parseLabelsCsv("label,extra,END_FRAME,start_frame\nwalk,0,4,1\nrun,0,9,5\n", "t.csv");
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_EQ(truth[1].label, "run");
  EXPECT_EQ(truth[1].start, 4);
  EXPECT_EQ(truth[1].end, 9);
}

TEST(Labels, BoundaryRangeIsTheHullOfTheTriple) {
  // The 86_05 row "jump 3881 3840 4000": middle below low.
  auto truth = parseLabelsCsv(
      "start_frame,end_frame,label,end_boundary_lo,end_boundary_hi\n"
      "1,3840,jump,3881,4000\n3841,4550,walk,4480,4590\n4551,5000,punch,5000,5000\n",
      "t.csv");
  EXPECT_EQ(truth[0].endCutLo, 3840);
  EXPECT_EQ(truth[0].endCutHi, 4000);
  EXPECT_EQ(truth[1].endCutLo, 4480);
  EXPECT_EQ(truth[1].endCutHi, 4590);
}

TEST(Labels, ErrorsNameFileLineAndExpectation) {
  EXPECT_EQ(errorOf(""), "t.csv:1: expected at least one row start_frame,end_frame,label");
  EXPECT_EQ(errorOf("# only a comment\n\n"), "t.csv:2: expected at least one row start_frame,end_frame,label");
  EXPECT_NE(errorOf("start,stop,what\n1,2,a\n").find("t.csv:1: expected a header"), std::string::npos);
  EXPECT_NE(errorOf("1,2,a\n3,x,b\n").find("t.csv:2: expected an integer end_frame"), std::string::npos);
  EXPECT_NE(errorOf("1,2,a\n3,2,b\n").find("t.csv:2: end_frame 2 is before start_frame 3"), std::string::npos);
  EXPECT_NE(errorOf("1,5\n").find("t.csv:1: expected at least 3"), std::string::npos);
  EXPECT_NE(errorOf("1,5,\n").find("t.csv:1: expected a label"), std::string::npos);
  EXPECT_NE(errorOf("1,5,\"open\n").find("t.csv:1: unterminated"), std::string::npos);
  EXPECT_NE(errorOf("0,5,a\n").find("outside 1.."), std::string::npos);
  EXPECT_NE(errorOf("1,99999999999999999999,a\n").find("t.csv:1:"), std::string::npos);
  EXPECT_NE(errorOf("start_frame,end_frame,label,end_boundary_lo\n1,2,a,1\n").find("together"), std::string::npos);
  // Found by fuzzing: converting these to an integer frame was undefined behaviour.
  EXPECT_NE(errorOf("1,nan,a\n").find("t.csv:1: expected an integer end_frame"), std::string::npos);
  EXPECT_NE(errorOf("1,1e300,a\n").find("t.csv:1: expected an integer end_frame"), std::string::npos);
}

// Frame numbers are decimal integers ("550.0" too, as some tools write them): strtod read
// "0x3c" and "6e1" as frame 60, and a long of 32 bits (wasm32) wrapped 3000000000 round.
TEST(Labels, FramesAreDecimalIntegersOnly) {
  EXPECT_EQ(errorOf("1,0x3c,a\n"), "t.csv:1: expected an integer end_frame (1-based frame) in column 2, got '0x3c'");
  EXPECT_EQ(errorOf("1,6e1,a\n"), "t.csv:1: expected an integer end_frame (1-based frame) in column 2, got '6e1'");
  EXPECT_EQ(errorOf("1,60.5,a\n").substr(0, 38), "t.csv:1: expected an integer end_frame");
  EXPECT_EQ(errorOf("1,.0,a\n").substr(0, 38), "t.csv:1: expected an integer end_frame");
  EXPECT_EQ(errorOf("1,3000000000,a\n"), "t.csv:1: end_frame '3000000000' is outside 1..2000000");
  EXPECT_EQ(errorOf("1,99999999999999999999999,a\n"),
            "t.csv:1: end_frame '99999999999999999999999' is outside 1..2000000");
  const auto rows = parseLabelsCsv("1,550.0,a\n+551,600.000,b\n", "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].end, 550);
  EXPECT_EQ(rows[1].start, 550);
}

// Every message is one line, whatever the file holds: quotes are capped and escaped.
TEST(Labels, MessagesQuoteAtMostFortyBytes) {
  const std::string header(10'000'000, 'h');
  const std::string message = errorOf(header + "\n1,2,a\n");
  EXPECT_LT(message.size(), 300u);
  EXPECT_NE(message.find("'hhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhh...'"), std::string::npos);
  EXPECT_EQ(errorOf("1,\x01\x02,a\n"),
            "t.csv:1: expected an integer end_frame (1-based frame) in column 2, got '\\x01\\x02'");
}

// Found by fuzzing: a lone CR did not end a row (one row, label "a\r11"), and a field of many
// quotes took quadratic time (its blankness was re-checked per quote).
TEST(Labels, LoneCarriageReturnsEndRowsAndQuotesAreLinear) {
  const auto rows = parseLabelsCsv("1,10,a\r11,20,b\r", "cr.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].label, "a");
  EXPECT_EQ(rows[1].end, 20);
  const auto mixed = parseLabelsCsv("1,10,a\r\n11,20,b\n21,30,c\r", "mixed.csv");
  ASSERT_EQ(mixed.size(), 3u);
  EXPECT_EQ(mixed[2].label, "c");
  // 200,000 quotes: a field that is one quoted run; it parses (as before) without the wait.
  const std::string quotes = "1,1,\"" + std::string(200000, '"') + "\"\n";
  EXPECT_NO_THROW(parseLabelsCsv(quotes, "quotes.csv"));
}

TEST(Labels, WriteThenParseRoundTrips) {
  std::vector<TruthSegment> truth = {
      {0, 10, "walk", -1, -1}, {10, 30, "say \"hi\", then", -1, -1}, {30, 31, "x", -1, -1}};
  std::string csv = writeLabelsCsv(truth);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "start_frame,end_frame,label");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, 8), "1,10,wal");
  auto back = parseLabelsCsv(csv, "w.csv");
  ASSERT_EQ(back.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(back[i].start, truth[i].start);
    EXPECT_EQ(back[i].end, truth[i].end);
    EXPECT_EQ(back[i].label, truth[i].label);
  }
  truth[0].endCutLo = 5;
  truth[0].endCutHi = 12;
  back = parseLabelsCsv(writeLabelsCsv(truth), "w.csv");
  EXPECT_EQ(back[0].endCutLo, 5);
  EXPECT_EQ(back[0].endCutHi, 12);
  EXPECT_EQ(back[1].endCutLo, -1);
}

TEST(Labels, SharedDataFiles) {
  MOTIONSEG_REQUIRE_DATA();
  auto zhou = parseLabelsCsv(readFile(test::dataPath("cmu86_zhou_aca/86_01_zhou.csv")), "86_01_zhou.csv");
  ASSERT_EQ(zhou.size(), 7u);
  EXPECT_EQ(zhou.back().end, 4579);
  EXPECT_EQ(zhou[0].label, "walk");
  EXPECT_EQ(zhou[0].endCutLo, 500);
  EXPECT_EQ(zhou[0].endCutHi, 600);
  auto zhou05 = parseLabelsCsv(readFile(test::dataPath("cmu86_zhou_aca/86_05_zhou.csv")), "86_05_zhou.csv");
  EXPECT_EQ(zhou05[3].endCutLo, 3840);
  for (const char* name : {"13_29", "13_30", "13_31"}) {
    auto mocap6 =
        parseLabelsCsv(readFile(test::dataPath(std::string("mocap6_fox_hughes/") + name + "_labels_120fps.csv")), name);
    EXPECT_GE(mocap6.size(), 5u);
    EXPECT_EQ(mocap6[0].start, 0);
  }
  auto mocap29 = parseLabelsCsv(readFile(test::dataPath("mocap6_fox_hughes/13_29_labels_120fps.csv")), "x");
  EXPECT_EQ(mocap29.back().end, 4592);
  // The Bonn 86_11 file happens to be a partition; 86_01 leaves gaps (frames 1-27 first) and
  // has "turn" rows overlapping "move" rows, which take the frames they share.
  auto bonn11 = parseLabelsCsv(readFile(test::dataPath("bonn_manual_annotations/86_11_bonn.csv")), "b");
  EXPECT_EQ(bonn11.back().end, 5674);
  auto bonn01 = parseLabelsCsv(readFile(test::dataPath("bonn_manual_annotations/86_01_bonn.csv")), "86_01_bonn.csv");
  ASSERT_GE(bonn01.size(), 3u);
  EXPECT_EQ(bonn01[0].start, 27);  // "28,484,move"
  EXPECT_EQ(bonn01[0].end, 416);   // until "417,553,turn" takes over
  EXPECT_EQ(bonn01[1].label, "turn");
  EXPECT_EQ(bonn01.back().end, 4579);
  for (std::size_t i = 1; i < bonn01.size(); ++i) EXPECT_GE(bonn01[i].start, bonn01[i - 1].end);
}

// #17: real annotations leave frames unlabelled and overlap; the later row takes shared frames.
TEST(Labels, GapsAreUnlabelledAndLaterRowsTakeOverlaps) {
  auto gaps = parseLabelsCsv("start_frame,end_frame,label\n11,20,a\n31,40,b\n", "g.csv");
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].start, 10);
  EXPECT_EQ(gaps[1].start, 30);
  EXPECT_FALSE(labelsEveryFrame(gaps));
  // "move" 1-100 with "turn" 41-60 inside it: move, turn, move.
  auto inside = parseLabelsCsv("1,100,move\n41,60,turn\n", "i.csv");
  ASSERT_EQ(inside.size(), 3u);
  EXPECT_EQ(inside[0].end, 40);
  EXPECT_EQ(inside[1].label, "turn");
  EXPECT_EQ(inside[2].start, 60);
  EXPECT_EQ(inside[2].label, "move");
  EXPECT_TRUE(labelsEveryFrame(inside));
  // A row hidden whole by a later one is gone; a row under an earlier one is not split by it.
  auto hidden = parseLabelsCsv("21,30,a\n1,50,b\n", "h.csv");
  ASSERT_EQ(hidden.size(), 1u);
  EXPECT_EQ(hidden[0].label, "b");
  // Only the piece that ends where its row does keeps the row's cut range.
  auto ranged = parseLabelsCsv(
      "start_frame,end_frame,label,end_boundary_lo,end_boundary_hi\n1,100,a,95,105\n41,60,b,,\n101,200,c,,\n", "r.csv");
  ASSERT_EQ(ranged.size(), 4u);
  EXPECT_EQ(ranged[0].endCutLo, -1);
  EXPECT_EQ(ranged[2].endCutLo, 95);
  // Two touching rows of one label stay two stretches (a cut between them, as before).
  EXPECT_EQ(parseLabelsCsv("1,10,a\n11,20,a\n", "t.csv").size(), 2u);
  // Many long overlapping rows cost their count, not the frames they span.
  std::string many;
  for (int i = 0; i < 200'000; ++i) many += "1,2000000,x" + std::to_string(i % 3) + "\n";
  EXPECT_EQ(parseLabelsCsv(many, "m.csv").size(), 1u);
}

TEST(Labels, LabelsOfAnotherTakeAreRefused) {
  const auto partition = parseLabelsCsv("1,1698,walk\n", "short.csv");
  EXPECT_NO_THROW(requireLabelsCoverMotion(partition, "short.csv", 1698, "m.bvh"));
  try {
    requireLabelsCoverMotion(partition, "short.csv", 4653, "m.bvh");
    FAIL() << "a partition that stops short was accepted";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "short.csv:1: the labels cover frames 1..1698 but m.bvh has 4653 frames: are they the labels of "
                 "another take?");
  }
  // #27: the error cites the line of the row that ends last (a header, a blank line and a comment
  // before it), never line 0; with overlaps, the row that owns the last frames.
  const auto headed = parseLabelsCsv("start_frame,end_frame,label\n1,900,walk\n\n# run\n901,1698,run\n", "h.csv");
  EXPECT_EQ(headed.back().line, 5);
  try {
    requireLabelsCoverMotion(headed, "h.csv", 1000, "m.bvh");
    FAIL() << "labels past the motion's end were accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("h.csv:5: the labels cover frames 1..1698 but m.bvh has 1000 frames", 0),
              0u)
        << error.what();
  }
  const auto overlapped = parseLabelsCsv("1,2000,walk\n1500,1800,hop\n", "o.csv");
  ASSERT_EQ(overlapped.size(), 3u);
  EXPECT_EQ(overlapped[1].line, 2);
  EXPECT_EQ(overlapped[2].line, 1);
  try {
    requireLabelsCoverMotion(overlapped, "o.csv", 1900, "m.bvh");
    FAIL() << "labels past the motion's end were accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("o.csv:1: the labels cover frames 1..2000", 0), 0u) << error.what();
  }
  // An annotation with gaps may leave the end unlabelled, but not go past it.
  const auto annotated = parseLabelsCsv("28,500,move\n601,1698,jump\n", "a.csv");
  EXPECT_NO_THROW(requireLabelsCoverMotion(annotated, "a.csv", 4653, "m.bvh"));
  EXPECT_THROW(requireLabelsCoverMotion(annotated, "a.csv", 1000, "m.bvh"), InputError);
}
