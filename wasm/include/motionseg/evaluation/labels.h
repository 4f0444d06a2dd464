// Ground-truth labels: the labels CSV read and written (1-based inclusive frames in the file,
// 0-based end-exclusive in TruthSegment).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace motionseg {

// One labelled interval of a ground truth. Frames 0-based, end exclusive (the CSV is
// 1-based inclusive, so the CSV's end_frame equals `end`). endCutLo/endCutHi: the range of
// cuts (inclusive) in which a reported cut counts as matching this segment's end boundary;
// -1 when the file gives none. From the CSV's end_boundary_lo/hi (1-based frames the segment
// may end on, which are numerically the cut indices) as the hull of {lo, end_frame, hi},
// since some source triples are unordered.
struct TruthSegment {
  int start = 0;
  int end = 0;
  std::string label;
  int endCutLo = -1;
  int endCutHi = -1;
  // The 1-based line of the file's row this stretch is of (parseLabelsCsv), for errors that
  // concern it; 0 when it was not read from a file.
  int line = 0;
};

// CSV "start_frame,end_frame,label" (1-based inclusive; a header line and extra columns are
// allowed; end_boundary_lo/end_boundary_hi columns, when present, fill endCut*). Without a
// header the first three columns are start, end, label. Blank lines and lines starting with
// '#' are skipped. Rows may leave frames unlabelled and may overlap: the later row in the file
// takes the frames it shares with earlier ones. Returns the labelled stretches in frame order,
// none overlapping, gaps where no row applies (a row split by later ones gives one per piece);
// throws InputError(fileName, line, ...) on any malformed field.
std::vector<TruthSegment> parseLabelsCsv(std::string_view text, const std::string& fileName);
// True when the stretches label every frame from the first to their end (no gap).
bool labelsEveryFrame(const std::vector<TruthSegment>& truth);
// Throws InputError(labelsName, line, ...), naming both, when the labels go past the motion's
// last frame (frames: its frame count), or label every frame from the first and stop before it:
// the labels of another take are refused whole. An annotation with gaps may leave the end
// unlabelled. line: the file line of the row that ends last (TruthSegment::line; 0 if unknown).
void requireLabelsCoverMotion(const std::vector<TruthSegment>& labels, const std::string& labelsName, int frames,
                              const std::string& motionName);
// The inverse: "start_frame,end_frame,label" with a header line, 1-based inclusive; the
// columns end_boundary_lo,end_boundary_hi are added when any segment has a cut range.
std::string writeLabelsCsv(const std::vector<TruthSegment>& truth);
// One CSV record as parseLabelsCsv reads it: fields split at commas and trimmed; a
// double-quoted field may hold commas and "" for a quote, but not a line break. Throws
// InputError(fileName, lineNumber, ...) on an unterminated quote.
std::vector<std::string> splitCsvLine(std::string_view line, const std::string& fileName, int lineNumber);

}  // namespace motionseg
