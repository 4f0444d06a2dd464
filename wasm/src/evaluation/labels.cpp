// Ground-truth label CSV: reading and writing (see metrics.h for the conventions).
//
// Accepted layouts, all with 1-based inclusive frames:
//   start_frame,end_frame,label[,end_boundary_lo,end_boundary_hi][,anything else]
// with or without a header line. Without a header the first three columns are taken as
// start, end and label and the rest is ignored. Rows may leave frames unlabelled (annotation
// tools do; the Bonn files of HDM05 and CMU leave gaps) and may overlap (multi-label files: the
// Bonn "turn" rows lie inside "move" rows): where they overlap, the later row in the file takes
// the shared frames, so the truth is one label per frame, or none.
#include "motionseg/evaluation/labels.h"
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>
#include <string>
#include <vector>

#include "io/text_scan.h"
#include "motionseg/error.h"
#include "motionseg/evaluation/metrics.h"

namespace motionseg {
namespace {

std::string trim(std::string_view text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return std::string(text.substr(begin, end - begin));
}

std::string lower(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A frame number: a decimal integer, or an integral decimal such as "550.0" (some tools write
// frames that way). Nothing else: "0x3c" or "6e1" would be read as 60 by strtod, so they are
// refused. long long, so values past 2^31 read and are reported alike natively and in wasm32.
bool parseFrame(std::string_view text, long long& value) {
  const std::size_t point = text.find('.');
  if (point != std::string_view::npos) {
    const std::string_view fraction = text.substr(point + 1);
    if (fraction.find_first_not_of('0') != std::string_view::npos) return false;
    text = text.substr(0, point);
    if (text.empty() || text == "+" || text == "-") return false;
  }
  return detail::parseInteger(text, std::numeric_limits<long long>::min() / 2,
                              std::numeric_limits<long long>::max() / 2, value);
}

long requireFrame(const std::vector<std::string>& fields, int column, const char* what, const std::string& fileName,
                  int lineNumber) {
  long long value = 0;
  if (!parseFrame(fields[column], value))
    throw InputError(fileName, lineNumber,
                     std::string("expected an integer ") + what + " (1-based frame) in column " +
                         std::to_string(column + 1) + ", got " + detail::quoteToken(fields[column]));
  if (value < 1 || value > kMaxFrames)
    throw InputError(
        fileName, lineNumber,
        std::string(what) + " " + detail::quoteToken(fields[column]) + " is outside 1.." + std::to_string(kMaxFrames));
  return long(value);
}

// One label per frame from rows that may overlap: the later row takes the shared frames. A sweep
// over the rows' ends with the active rows in a heap by file order, so a file of many long rows
// costs O(n log n), not the frames they span. A row cut into pieces by later ones gives one
// segment per piece; only a piece that ends where its row does keeps the row's cut range.
std::vector<TruthSegment> resolveOverlaps(const std::vector<TruthSegment>& rows) {
  std::vector<std::pair<int, int>> events;  // (frame, row): the row starts or ends there
  for (int i = 0; i < int(rows.size()); ++i) {
    events.push_back({rows[i].start, i});
    events.push_back({rows[i].end, i});
  }
  std::sort(events.begin(), events.end());
  std::priority_queue<int> active;  // row indices; the largest (latest) owns the frames
  std::vector<char> ended(rows.size(), 0);
  std::vector<TruthSegment> truth;
  int lastOwner = -1;  // the row the last piece is of
  for (std::size_t e = 0; e < events.size();) {
    const int frame = events[e].first;
    for (; e < events.size() && events[e].first == frame; ++e) {
      const int row = events[e].second;
      if (frame == rows[row].end)
        ended[row] = 1;
      else
        active.push(row);
    }
    while (!active.empty() && ended[active.top()]) active.pop();
    if (active.empty() || e == events.size()) continue;
    const int owner = active.top();
    const TruthSegment& row = rows[owner];
    const int until = events[e].first;
    if (owner == lastOwner && truth.back().end == frame)
      truth.back().end = until;  // an earlier row started or ended beneath this one
    else
      truth.push_back({frame, until, row.label, -1, -1, row.line});
    if (until == row.end) truth.back().endCutLo = row.endCutLo, truth.back().endCutHi = row.endCutHi;
    lastOwner = owner;
  }
  return truth;
}

bool needsQuoting(const std::string& label) {
  if (label.empty()) return true;
  if (std::isspace(static_cast<unsigned char>(label.front())) || std::isspace(static_cast<unsigned char>(label.back())))
    return true;
  return label.find_first_of(",\"\r\n") != std::string::npos;
}

}  // namespace

// A quoted field cannot span lines: labels are single words or short phrases.
std::vector<std::string> splitCsvLine(std::string_view line, const std::string& fileName, int lineNumber) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, wasQuoted = false;
  bool blank = true;  // field holds only spaces (what trim(field).empty() tested, in O(1): per
                      // quote character that made a line of quotes quadratic)
  auto append = [&](char c) {
    field += c;
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          append('"');
          ++i;
        } else {
          quoted = false;
        }
      } else {
        append(c);
      }
    } else if (c == '"' && blank) {
      quoted = wasQuoted = true;
      field.clear();
    } else if (c == ',') {
      fields.push_back(wasQuoted ? field : trim(field));
      field.clear();
      blank = true;
      wasQuoted = false;
    } else {
      append(c);
    }
  }
  if (quoted) throw InputError(fileName, lineNumber, "unterminated quoted field");
  fields.push_back(wasQuoted ? field : trim(field));
  return fields;
}

std::vector<TruthSegment> parseLabelsCsv(std::string_view text, const std::string& fileName) {
  text = detail::withoutByteOrderMark(text);

  int startColumn = 0, endColumn = 1, labelColumn = 2, loColumn = -1, hiColumn = -1;
  bool sawFirstRecord = false;
  std::vector<TruthSegment> rows;
  int lineNumber = 0;
  // Lines as the motion loaders split them ("\n", "\r\n" or a lone "\r").
  detail::LineScanner lines(text, fileName);
  while (lines.nextLine()) {
    const std::string_view line = lines.lineText();
    lineNumber = lines.line();
    std::string trimmed = trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;

    std::vector<std::string> fields = splitCsvLine(line, fileName, lineNumber);
    if (!sawFirstRecord) {
      sawFirstRecord = true;
      long long probe = 0;
      if (!parseFrame(fields[0], probe)) {
        // A header: find the columns by name so any column order and extra columns work.
        startColumn = endColumn = labelColumn = -1;
        for (int c = 0; c < int(fields.size()); ++c) {
          std::string name = lower(fields[c]);
          if (name == "start_frame")
            startColumn = c;
          else if (name == "end_frame")
            endColumn = c;
          else if (name == "label")
            labelColumn = c;
          else if (name == "end_boundary_lo")
            loColumn = c;
          else if (name == "end_boundary_hi")
            hiColumn = c;
        }
        if (startColumn < 0 || endColumn < 0 || labelColumn < 0)
          throw InputError(fileName, lineNumber,
                           "expected a header with columns start_frame,end_frame,label (or no "
                           "header and those three columns first), got " +
                               detail::quoteToken(trimmed));
        if ((loColumn < 0) != (hiColumn < 0))
          throw InputError(fileName, lineNumber, "end_boundary_lo and end_boundary_hi must be given together");
        continue;
      }
    }
    int needed = std::max({startColumn, endColumn, labelColumn, loColumn, hiColumn}) + 1;
    if (int(fields.size()) < needed)
      throw InputError(fileName, lineNumber,
                       "expected at least " + std::to_string(needed) + " comma-separated columns, got " +
                           std::to_string(fields.size()));

    TruthSegment row;
    row.line = lineNumber;
    const long start = requireFrame(fields, startColumn, "start_frame", fileName, lineNumber);
    const long end = requireFrame(fields, endColumn, "end_frame", fileName, lineNumber);
    if (end < start)
      throw InputError(fileName, lineNumber,
                       "end_frame " + std::to_string(end) + " is before start_frame " + std::to_string(start));
    row.start = int(start - 1);
    row.end = int(end);  // 1-based inclusive end == 0-based exclusive end
    row.label = fields[labelColumn];
    if (row.label.empty()) throw InputError(fileName, lineNumber, "expected a label, got an empty field");

    if (loColumn >= 0 && !(fields[loColumn].empty() && fields[hiColumn].empty())) {
      long lo = requireFrame(fields, loColumn, "end_boundary_lo", fileName, lineNumber);
      long hi = requireFrame(fields, hiColumn, "end_boundary_hi", fileName, lineNumber);
      // The boundary values are 1-based frames on which the segment may end; ending on 1-based
      // frame b is the cut whose new segment starts at 0-based frame b, so the numbers carry
      // over unchanged. Some source triples (low, middle, high) are unordered: the range is
      // their hull, middle (= end_frame) included.
      row.endCutLo = int(std::min({lo, hi, end}));
      row.endCutHi = int(std::max({lo, hi, end}));
    }
    rows.push_back(std::move(row));
  }
  // An empty file still has a first line, where the rows were expected.
  if (rows.empty())
    throw InputError(fileName, std::max(1, lineNumber), "expected at least one row start_frame,end_frame,label");
  return resolveOverlaps(rows);
}

bool labelsEveryFrame(const std::vector<TruthSegment>& truth) {
  if (truth.empty() || truth.front().start != 0) return false;
  for (std::size_t i = 1; i < truth.size(); ++i)
    if (truth[i].start != truth[i - 1].end) return false;
  return true;
}

void requireLabelsCoverMotion(const std::vector<TruthSegment>& labels, const std::string& labelsName, int frames,
                              const std::string& motionName) {
  const int end = labels.empty() ? 0 : labels.back().end;
  // An annotation with gaps may leave the end unlabelled; one that labels every frame from the
  // first and stops short is of another take. The error cites the row that ends last.
  if (end > frames || (end != frames && labelsEveryFrame(labels)))
    throw InputError(labelsName, labels.empty() ? 0 : labels.back().line,
                     "the labels cover frames 1.." + std::to_string(end) + " but " + motionName + " has " +
                         std::to_string(frames) + " frames: are they the labels of another take?");
}

std::string writeLabelsCsv(const std::vector<TruthSegment>& truth) {
  bool withBoundaries = false;
  for (const auto& segment : truth) withBoundaries |= segment.endCutLo >= 0 && segment.endCutHi >= 0;
  std::string out = withBoundaries ? "start_frame,end_frame,label,end_boundary_lo,end_boundary_hi\n"
                                   : "start_frame,end_frame,label\n";
  for (const auto& segment : truth) {
    out += std::to_string(segment.start + 1) + ',' + std::to_string(segment.end) + ',';
    if (needsQuoting(segment.label)) {
      out += '"';
      for (char c : segment.label) {
        if (c == '"') out += '"';
        out += (c == '\r' || c == '\n') ? ' ' : c;  // a record stays on one line
      }
      out += '"';
    } else {
      out += segment.label;
    }
    if (withBoundaries) {
      out += ',';
      if (segment.endCutLo >= 0 && segment.endCutHi >= 0)
        out += std::to_string(segment.endCutLo) + ',' + std::to_string(segment.endCutHi);
      else
        out += ',';
    }
    out += '\n';
  }
  return out;
}

}  // namespace motionseg
