// Aligned Cluster Analysis (paper Section 7): kernel k-means over variable-length segments with
// DTAK, by coordinate descent (winner-take-all for G, dynamic programming for E).
// All frame numbers here are REDUCED frames (0-based, end exclusive).
//
// Energy (Eqs. 14-16): J = sum over segments i of dist^2(S_i, z_{g_i}), with
//   dist^2(S, z_c) = tau(S,S) - (2/m_c) sum_{j in c} tau(S,S_j) + (1/m_c^2) sum_{j1,j2 in c} tau(S_j1,S_j2),
// tau = segmentDtak (weighted by the reduced-frame weights). Every segment counts once,
// whatever its length (as in the paper); the weights enter only through tau.
//
// One iteration: the centres z_c are the cluster means of the current segmentation (as
// memberships, since psi is implicit); a dynamic programme over segment end points finds the
// segmentation E and labels G (each candidate segment takes its nearest centre) minimising the
// sum of distances to those fixed centres; then the centres are recomputed. The DP cannot
// raise J; the centre update lowers it only where DTAK's Gram matrix is positive semi-definite,
// which DTAK does not guarantee (and, with sampled centres, only as far as the new sample's
// means stand for the clusters), so an iteration that would raise J is rejected and the descent
// stops there: J never rises. Stops also when the segmentation no longer changes, when J stops
// falling (by more than tolerance * |J|), or after maxIterations; returns the last kept
// (lowest-energy) segmentation.
// Cost per iteration O(n * m * nmax) time for m frames of centre members (m = n with every
// segment a member; about AcaOptions::centreFrames when sampled), O((n + m) * nmax) memory
// besides the kernel.
#pragma once
#include <functional>
#include <vector>

#include "motionseg/segmentation/dtak.h"
#include "motionseg/segmentation/segments.h"

namespace motionseg {

struct AcaOptions {
  int nmax = 60;  // longest segment, reduced frames (>= 2 * nmin, or >= 1 when nmin is 1)
  int maxIterations = 20;
  // Added after the lead's two fields, so {nmax, maxIterations} keeps its meaning:
  int nmin = 1;             // shortest segment, reduced frames (>= 1); a sequence shorter than
                            // nmin becomes one segment
  double tolerance = 1e-4;  // stop when J falls by less than tolerance * |J| in an iteration
  // Reduced frames where a segment must begin (splices.h), increasing: no segment reaches
  // across one. Those nearer than nmin to the previous one or to either end are left out.
  std::vector<int> boundaries;
  // Reduced frames of member segments each iteration's centres are estimated from (see
  // centreSample); 0 or at least n: every segment, the exact ACA of the paper. Below n, an
  // iteration costs O(n * centreFrames * nmax) instead of O(n^2 * nmax), and the energy is
  // each segment's dist^2 to its cluster's sample mean.
  int centreFrames = 0;
  // A forced k: an iteration that would leave a cluster with no segment is not taken, and the
  // descent stops there (the user's count of behaviours is kept, as far as the start has it).
  bool keepEveryCluster = false;
};

struct AcaResult {
  std::vector<Segment> segments;            // reduced frames; cover [0, kernel.n); lengths in
                                            // [nmin, nmax], so neighbours may share a cluster (see
                                            // mergeSameClusterRuns, pipeline.h)
  int k = 0;                                // clusters still populated (ids renumbered 0..k-1, keeping
                                            // the order of the initial ids)
  std::vector<double> energy;               // J_aca of the initial segmentation, then after each kept
                                            // iteration: non-increasing, its last entry is the result's
  std::vector<std::vector<Segment>> trace;  // the segmentation behind each energy entry (the
                                            // initial one made feasible, then each kept
                                            // iteration's), cluster ids as in `segments`
                                            // (one a later iteration emptied: from k on)
  int iterations = 0;                       // dynamic-programming sweeps run
};

// initial: a segmentation of [0, kernel.n) (e.g. from CFSFDP), cluster ids >= 0; segments
// longer than nmax are split into equal parts and ones shorter than nmin are joined to their
// left neighbour (the first one to its right) before the first iteration.
// kernel: symmetric, as gaussianKernel builds it (the self-DTAK table relies on it).
// weights: one positive value per reduced frame, or empty for all 1.
// progress(fraction in [0, 1]) is called during the DP sweeps.
// Throws std::invalid_argument on inconsistent input (initial not a partition, bad options).
AcaResult alignedClusterAnalysis(const FrameKernel& kernel, const std::vector<double>& weights,
                                 const std::vector<Segment>& initial, const AcaOptions& options,
                                 const std::function<void(double)>& progress = {});

// The segments whose mean stands for each cluster's centre when about `frames` reduced frames
// may be used: all of them when they fit (or frames <= 0); else each cluster an equal share of
// the budget, a cluster under its share giving the rest to the others, and within its share
// members evenly spaced through the take, at least one per cluster (so the frames kept may
// exceed the budget by up to a segment per cluster). In time order.
std::vector<Segment> centreSample(const std::vector<Segment>& segmentation, int frames);

// J_aca (Eq. 14) of a segmentation under the kernel, centres being its own cluster means.
double acaEnergy(const FrameKernel& kernel, const std::vector<double>& weights, const std::vector<Segment>& segments);

// One step of the coordinate descent (Eq. 17): the segmentation and labels minimising the sum
// of dist^2 to the FIXED centres given by `centres` (a segmentation of [0, n) whose clusters
// define the means; with options.centreFrames, a sample of them as centreSample takes it), over
// all segmentations with lengths in [nmin, nmax]. objective is that minimum. Ties go to the lowest cluster id and then
// to the longest last segment.
struct AcaStep {
  std::vector<Segment> segments;
  double objective = 0;
};
AcaStep acaDynamicProgramming(const FrameKernel& kernel, const std::vector<double>& weights,
                              const std::vector<Segment>& centres, const AcaOptions& options,
                              const std::function<void(double)>& progress = {});

}  // namespace motionseg
