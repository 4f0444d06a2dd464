// A behaviour library: one vocabulary of behaviours over many takes. Each behaviour is a model
// of its segments that a new segment is compared with, so that segment ids (and names) mean the
// same in every take.
//
// Conventions
// - Frames: ORIGINAL frames of each take, 0-based, end exclusive (as in pipeline.h).
// - A frame is described by its behaviour context (features.h contextFeatures over
//   +-kLibraryContextSeconds: centre distances in heights, speeds in rad/s and heights/s, the
//   trunk's uprightness), each row divided by the library's scale: the row's standard deviation
//   over every frame the library was built from. The library's units are those scaled rows.
// - A segment is summarised by the moments of its frames' scaled contexts, a behaviour by the
//   pooled moments of its segments, and the two compared by linking.h momentsDistance: all from
//   the moments alone, so libraries merge exactly without their frames.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "motionseg/evaluation/labels.h"
#include "motionseg/model/motion.h"
#include "motionseg/segmentation/features.h"
#include "motionseg/segmentation/linking.h"
#include "motionseg/segmentation/segments.h"

namespace motionseg {

// The context's half-width, in seconds: one gait cycle or clap, and still short enough that
// the 0.5-3 s actions of HDM05 are not averaged with their neighbours (the take's short time
// scale, pipeline.h).
constexpr double kLibraryContextSeconds = 0.5;
// The library's rows: the behaviour context with the key joints' body-frame positions.
constexpr bool kLibraryPositions = true;
constexpr int kLibraryRows = kLibraryPositions ? kPositionContextRows : kContextRows;

// The frames of one take as the library sees them: the context of every sampled original frame
// (about 30 a second), in the context's own units (not yet scaled).
struct TakeContext {
  Eigen::MatrixXd context;  // kLibraryRows x sampled frames
  std::vector<int> frames;  // the original frame of each column, ascending
  int frameCount = 0;       // the take's frames
  double fps = 0;
};
TakeContext describeTake(const Motion& motion);

struct LibraryTake {
  std::string name;  // as given when built (a file name)
  int frames = 0;
  double fps = 0;
};

struct LibrarySegment {
  int take = 0;  // index into Library::takes
  int start = 0, end = 0;
  int behaviour = 0;  // index into Library::behaviours
  Moments moments;
};

struct Behaviour {
  std::string name;    // empty: not named yet
  std::string colour;  // "#rrggbb"
  Moments moments;     // pooled over its segments
};

struct Library {
  static constexpr int kVersion = 3;
  std::vector<double> scale;  // per context row: the divisor of that row
  // Two behaviours nearer than this (momentsDistance) are one: the takes' clusters are linked by
  // it when built unlabelled. Learnt when built: the distance that best tells a segment's
  // distance to its own behaviour (left out of it) from its distance to the nearest other one
  // (linking.h separatingThreshold).
  double threshold = 0;
  // A segment is named by its nearest behaviour when within the threshold of it, or when that
  // behaviour is nearer than nearestRatio times the next one (namingDistance): another performer
  // is farther from every behaviour at once, and a ratio holds where a distance does not. Learnt
  // when built, merged or joined (learnNaming); 0: by the threshold alone.
  double nearestRatio = 0;
  // Also named when nearer its nearest behaviour than looseRatio times the next one while no
  // farther from it (momentsDistance) than looseDistance: a ratio that alone would name a
  // behaviour the library has not seen too often, held to the distances at which the library's
  // own segments lie from behaviours not their own. Learnt with nearestRatio; 0: not used. Else
  // the segment is unknown.
  double looseRatio = 0, looseDistance = 0;
  std::vector<LibraryTake> takes;
  std::vector<LibrarySegment> segments;
  std::vector<Behaviour> behaviours;
};

// A take to build from: its context, and its segments with take-local cluster ids (a
// segmentation: segmentMotion's `segments`) or with one id per label (from labels).
struct TakeSegments {
  LibraryTake take;
  TakeContext context;
  std::vector<Segment> segments;
  std::vector<std::string> names;  // per cluster id: its name; empty when unlabelled
};

// Takes segmented one by one (names empty): each take's clusters are its behaviours to begin
// with; then, nearest first, two behaviours of different takes are merged while the distance
// of each to the other is within the threshold learnt from the takes' own clusters, never two
// that share a take (a take's own clusters are distinct behaviours by its segmentation).
// Labelled takes (names given for every take): one behaviour per name, over every take.
// Throws InputError("library", 0, ...) when there is nothing to build from.
Library buildLibrary(const std::vector<TakeSegments>& takes);

// The segments of labelled stretches: one cluster id per distinct label, in order of first
// appearance across `truth`; names receives the label of each id. Unlabelled frames are left
// out (the segments need not tile the take).
std::vector<Segment> segmentsOfLabels(const std::vector<TruthSegment>& truth, std::vector<std::string>& names);

// Two libraries as one: behaviours of the same name joined, the unnamed ones linked as
// buildLibrary links takes' clusters (a behaviour of each library never with another of
// its own); the scale is the pooled one and the threshold learnt again. Throws InputError
// when their scales differ in length.
Library mergeLibraries(const Library& a, const Library& b);

// Each take's segments in the library, their cluster the behaviour (a take's own segmentation,
// when the library was built from takes segmented together), in frame order.
std::vector<std::vector<Segment>> segmentsOfTakes(const Library& library);

// The user's edits, which apply to every take of the library. renameBehaviour: "" unnames it;
// refused (InputError("library", 0, ...)) when another behaviour has the name (join them
// instead) or the id is out of range. joinBehaviours: other's segments become keep's, other is
// removed and the ids after it move down by one (an id id > other becomes id - 1).
void renameBehaviour(Library& library, int behaviour, const std::string& name);
void joinBehaviours(Library& library, int keep, int other);

// The scaled moments of frames [start, end) of a take.
Moments momentsOf(const TakeContext& take, const std::vector<double>& scale, int start, int end);

// The distance a segment is named by: momentsDistance over the three quarters of the rows where
// the segment and the behaviour are nearest. Another performer differs from the library on a few
// rows (how high a knee goes, how wide an arm swings), and those alone must not decide.
double namingDistance(const Moments& segment, const Moments& behaviour);

// Library::nearestRatio, looseRatio and looseDistance from the library's own segments, weighted
// by frames. The nearest ratio (linking.h bestSeparation): a segment's namingDistance to its
// behaviour without it over its distance to the nearest other behaviour (a behaviour the library
// knows), against its distance to the nearest other over the next other's (its behaviour left
// out: one the library does not know); at least the ratio that names a tenth of that unseen side
// (the first side, a segment against its own repetitions, is tighter in the library than another
// performer's right names are: HDM05, bd's cuts against bk's takes). The loose ratio and distance:
// the ratio and the distance to the nearest other (momentsDistance) that each name four tenths
// of the unseen side, never under the nearest ratio and the threshold. All 0 when either side
// has no sample (fewer than three behaviours, or none of two segments). A library file keeps
// what it was saved with until it is built, merged or joined again (one of version 2, without
// the loose pair, is learnt again when read: library_file.h).
void learnNaming(Library& library);

// Each segment of a take given the nearest behaviour, or none.
struct NamedSegment {
  int start = 0, end = 0;
  int behaviour = -1;   // index into Library::behaviours; -1: unknown
  int nearest = -1;     // the nearest behaviour, known or not (-1 when the library has none)
  double distance = 0;  // to the nearest behaviour (namingDistance)
  double ratio = 1;     // that distance over the next nearest behaviour's (1 with one behaviour)
};
// segments: a partition of the take (segmentMotion's `segments`). A named segment is cut where
// the take, decoded against the library's behaviours frame by frame, changes behaviour, and each
// part named alone (a part unknown alone keeps the segment's name). An unknown segment is cut
// where `finer`, a finer partition of the same take in frame order, has a cut (segmentMotion's
// `finerSegments`: the pipeline's later steps join behaviours the library may know apart), and
// each part named alone. Then neighbours given the same behaviour are joined (unknown ones are not:
// each stays the take's own behaviour).
std::vector<NamedSegment> applyLibrary(const Library& library, const TakeContext& take,
                                       const std::vector<Segment>& segments, const std::vector<Segment>& finer);

// The name a behaviour shows: its own, else "behaviour N" (1-based); "unknown" for -1.
std::string behaviourLabel(const Library& library, int behaviour);

}  // namespace motionseg
