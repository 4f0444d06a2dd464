// Evaluation against ground truth (paper Section 8.2, Eqs. 18-21).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "motionseg/pipeline.h"

namespace motionseg {

// One labelled interval of a ground truth. Frames 0-based, end exclusive (the CSV is
// 1-based inclusive). endCutLo/endCutHi: the range (original frames, inclusive) in which a
// reported cut counts as matching this segment's end boundary; -1 when the file gives none.
struct TruthSegment {
  int start = 0;
  int end = 0;
  std::string label;
  int endCutLo = -1;
  int endCutHi = -1;
};

// CSV "start_frame,end_frame,label" (1-based inclusive; a header line and extra columns are
// allowed; end_boundary_lo/end_boundary_hi columns, when present, fill endCut*).
std::vector<TruthSegment> parseLabelsCsv(std::string_view text, const std::string& fileName);
// The inverse: "start_frame,end_frame,label" with a header line, 1-based inclusive.
std::string writeLabelsCsv(const std::vector<TruthSegment>& truth);

struct Scores {
  double accuracy = 0;   // Hungarian-matched frame accuracy (Eqs. 18-19)
  double precision = 0;  // correct reported cuts / reported cuts (Eq. 20)
  double recall = 0;     // correct reported cuts / true cuts (Eq. 21)
  int k = 0;             // clusters reported
  int kTrue = 0;         // distinct true labels
  int cuts = 0;          // reported cuts
  int trueCuts = 0;
  int correctCuts = 0;
  std::vector<int> clusterToLabel;  // per reported cluster: index into labels, -1 if unmatched
  std::vector<std::string> labels;  // distinct true labels in order of first appearance
};

// frames: length of the sequence. tolerance: cut tolerance in frames where the truth gives no
// transition range (default: half a second at fps).
Scores evaluate(const std::vector<Segment>& result, const std::vector<TruthSegment>& truth,
                int frames, double fps);

}  // namespace motionseg
