// Evaluation against ground truth (paper Section 8.2, Eqs. 18-21).
#pragma once
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "motionseg/evaluation/labels.h"
#include "motionseg/segmentation/segments.h"

namespace motionseg {

// Cuts. A cut at c (0-based) is the boundary where a new segment starts at frame c, i.e.
// between frames c-1 and c; 1 <= c <= frames-1. A segment [start, end) ends at cut `end`.
//
// Labelled rows as a segmentation to score: cluster ids 0, 1, ... by first appearance of each
// label; labels, if given, receives the label of each id.
std::vector<Segment> segmentsFromLabels(const std::vector<TruthSegment>& rows,
                                        std::vector<std::string>* labels = nullptr);

// Where a reported cut counts as finding the true cut at `frame`: [lo, hi], original frames.
struct CutWindow {
  int frame = 0, lo = 0, hi = 0;
};

struct Scores {
  double accuracy = 0;  // Hungarian-matched frame accuracy (Eqs. 18-19)
  // Frame accuracy as TMM, ACA and HACA are compared on CMU 86 by third parties: frames inside
  // a truth transition range left out, each cluster mapped to the label most of its frames
  // carry (many-to-one, so extra clusters cost nothing).
  double tolerantAccuracy = 0;
  double precision = 0;  // correct reported cuts / reported cuts (Eq. 20)
  double recall = 0;     // correct reported cuts / true cuts (Eq. 21)
  int k = 0;             // clusters reported
  int kTrue = 0;         // distinct true labels
  int cuts = 0;          // reported cuts
  int trueCuts = 0;
  int correctCuts = 0;
  std::vector<int> clusterToLabel;        // per cluster id: index into labels, -1 if unmatched
                                          // (or matched to a label it shares no frame with)
  std::vector<std::string> labels;        // distinct true labels in order of first appearance
  std::vector<int> cutFrames;             // the reported cuts (first frame of the new behaviour)
  std::vector<int> cutMatch;              // per reported cut: the true cut it found (index into
                                          // trueCutWindows), -1 if none (Eq. 20's wrong ones)
  std::vector<CutWindow> trueCutWindows;  // per true cut, in order
  // How far the cuts are, whatever the windows: per true cut, the nearest reported cut minus
  // it, in frames (the earlier one on a tie); empty when no cut is reported.
  std::vector<int> trueCutOffsets;
  double medianCutError = -1;  // median of |trueCutOffsets| in seconds; -1 when it is empty
};

// The median (of an even count, the mean of the middle two); -1 when there are no values.
double median(std::vector<double> values);

// frames: length of the sequence; result must be a partition of [0, frames) (else
// std::invalid_argument); the truth (parseLabelsCsv's stretches) in frame order, none
// overlapping, within [0, frames), and may leave frames unlabelled (else InputError("labels", 0, ...)).
//
// Accuracy: frame confusion matrix C[cluster][label] over the labelled frames; the one-to-one
// assignment of clusters to labels maximising the matched frames (Hungarian method on the
// rectangular matrix, so k and k_true may differ and frames of unmatched clusters count as
// wrong); accuracy = matched / labelled frames (unlabelled frames count for nothing).
//
// Cuts: reported cuts are the segment starts where the cluster changes (adjacent segments of
// one cluster are one behaviour). True cuts: between two adjacent truth stretches, at their
// boundary t, found by a reported cut r in t's [endCutLo, endCutHi] if the truth gives a range,
// else when |r - t| <= round(0.5 * fps); between two stretches of different labels with
// unlabelled frames between them, one cut, found by a reported cut anywhere in the gap or within
// round(0.5 * fps) of it (its frame, for the cut error, is the gap's middle); none between two
// stretches of one label across a gap. Each true cut matches at most one reported cut and vice
// versa; the number of correct cuts is the maximum matching.
// Edge cases: precision = 1 when no cut is reported and none is true, 0 when none is reported
// but some are true; recall = 1 when there are no true cuts.
// Tolerant accuracy: as accuracy, but over the frames outside every transition range (frames
// [endCutLo, endCutHi) of a segment with a range; truth without ranges leaves all in) and
// with each cluster counted for its majority label there (1 when no frame is left).
// Cut error: precision and recall only say whether a cut fell in its window; the offsets say by
// how much each true cut was missed or hit, as boundary-error studies report it.
Scores evaluate(const std::vector<Segment>& result, const std::vector<TruthSegment>& truth, int frames, double fps);

// The accuracy of the best one-to-one mapping of result clusters to labels (Hungarian method):
// confusion is row-major clusters x labels of shared frames; matched frames / all frames (0
// when there are none).
double matchedAccuracy(const std::vector<double>& confusion, int clusters, int labels);

// Several takes scored as one: their frames one after another, so that one cluster-to-label
// mapping (accuracy) holds for all of them; a cluster id means the same behaviour in every take
// (a library's, library.h). Use its accuracy: its cuts count the seams between takes as cuts.
// results, truths and frames: one entry per take, each as evaluate() wants it.
Scores evaluateTogether(const std::vector<std::vector<Segment>>& results,
                        const std::vector<std::vector<TruthSegment>>& truths, const std::vector<int>& frames,
                        double fps);

// The frames each (name, label) pair shares: named's stretches (a result's names; "" where it
// says unknown) against the truth's, both in frame order.
std::map<std::pair<std::string, std::string>, int> sharedFrames(const std::vector<TruthSegment>& named,
                                                                const std::vector<TruthSegment>& truth);

// Names compared with the truth's labels directly, no matching: a library's result (library.h).
// named: the result's stretches with their names ("" where the result says unknown); known: the
// names the result could have given. A labelled frame is right when its name is its label, or
// when it is unknown and its label is not among the known names.
struct NameScores {
  double accuracy = 0;         // right frames / labelled frames
  double knownAccuracy = 1;    // the same over frames whose label is known (1 when none)
  double unknownAccuracy = 1;  // over frames whose label is not known: unknown is right (1 when none)
  int knownFrames = 0, unknownFrames = 0;
};
NameScores evaluateNames(const std::vector<TruthSegment>& named, const std::vector<TruthSegment>& truth,
                         const std::vector<std::string>& known);

}  // namespace motionseg
