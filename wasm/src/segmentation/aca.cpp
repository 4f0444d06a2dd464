// Aligned Cluster Analysis (paper Section 7.3-7.4); the model and the guarantees are stated in
// aca.h. This file is about doing the dynamic programme in O(n m nmax) time and O((n + m) nmax)
// memory, m being the frames of the centres' members (all n frames, or a sample of segments).
//
// The DP sweeps the end frame v of the last segment. For a candidate segment [s, v) it needs
// tau([s,v), S_j) for every member S_j of the centres. The DTAK table of [s, v) against S_j
// is the table of [s, v-1) against S_j plus one row (the row of frame v-1), so for each live
// start s one row per S_j is kept. The members' frames are laid end to end, so "one row per
// S_j" is one buffer over all m of them, in which the recursion restarts at each member's
// first frame. The buffers of the nmax live starts are updated together, many starts per SIMD
// instruction (see advanceTables).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "motionseg/segmentation/aca.h"

namespace motionseg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct FrameWeights {
  std::vector<double> w;       // per reduced frame
  std::vector<double> prefix;  // prefix[i] = sum of w[0..i)
  double range(int start, int end) const { return prefix[end] - prefix[start]; }
};

FrameWeights frameWeights(const FrameKernel& kernel, const std::vector<double>& weights) {
  if (kernel.n < 0 || (!kernel.lazy && kernel.values.size() != std::size_t(kernel.n) * std::size_t(kernel.n)))
    throw std::invalid_argument("ACA: the kernel is not n x n");
  if (!weights.empty() && int(weights.size()) != kernel.n)
    throw std::invalid_argument("ACA: one weight per reduced frame expected");
  FrameWeights fw;
  fw.w.assign(kernel.n, 1.0);
  fw.prefix.assign(kernel.n + 1, 0.0);
  for (int i = 0; i < kernel.n; ++i) {
    if (!weights.empty()) {
      if (!(weights[i] > 0) || !std::isfinite(weights[i]))
        throw std::invalid_argument("ACA: weights must be positive and finite");
      fw.w[i] = weights[i];
    }
    fw.prefix[i + 1] = fw.prefix[i] + fw.w[i];
  }
  return fw;
}

void checkOptions(const AcaOptions& options) {
  // Splitting an over-long initial segment into equal parts keeps them >= nmin only when
  // nmax >= 2 nmin (or nmin is 1).
  if (options.nmin < 1 || options.nmax < std::max(1, options.nmin == 1 ? 1 : 2 * options.nmin))
    throw std::invalid_argument("ACA: expected 1 <= nmin and nmax >= 2 * nmin (or nmin = 1), got nmin " +
                                std::to_string(options.nmin) + ", nmax " + std::to_string(options.nmax));
  if (options.maxIterations < 0) throw std::invalid_argument("ACA: maxIterations must be >= 0");
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("ACA: tolerance must be >= 0");
}

void checkPartition(const std::vector<Segment>& segments, int n, const char* what) {
  std::string why;
  if (!tilesFrames(segments, n, &why)) throw std::invalid_argument(std::string("ACA: ") + what + ": " + why);
}

// tau between two ranges, with a caller-owned row buffer (same recursion as segmentDtak).
double rangeDtak(const FrameKernel& kernel, const FrameWeights& fw, int xStart, int xEnd, int yStart, int yEnd,
                 std::vector<double>& row, std::vector<float>& scratch) {
  const int ny = yEnd - yStart;
  row.resize(ny);
  const double* w = fw.w.data();
  for (int x = xStart; x < xEnd; ++x) {
    const double a = w[x];
    const float* kernelRow = kernel.row(x, yStart, yEnd, scratch);
    double left, diagonal;
    {
      const double k = kernelRow[0], b = w[yStart];
      diagonal = row[0];
      left = row[0] = (x == xStart) ? (a + b) * k : diagonal + a * k;
    }
    for (int j = 1; j < ny; ++j) {
      const double k = kernelRow[j], b = w[yStart + j];
      const double up = row[j];
      const double value = (x == xStart) ? left + b * k : std::max({up + a * k, diagonal + (a + b) * k, left + b * k});
      diagonal = up;
      row[j] = left = value;
    }
  }
  return row[ny - 1] / (fw.range(xStart, xEnd) + fw.range(yStart, yEnd));
}

// Per cluster of a segmentation: members, sum of tau_ii, and sum over ordered member pairs of
// tau_ij (the last term of Eq. 15 times m_c^2). Clusters are indexed densely by ascending id.
struct ClusterStats {
  std::vector<int> ids;    // cluster id of each dense index
  std::vector<int> dense;  // per segment: its dense cluster index
  std::vector<int> count;  // m_c
  std::vector<double> selfSum, pairSum;
  double energy() const {
    double total = 0;
    for (std::size_t c = 0; c < ids.size(); ++c) total += selfSum[c] - pairSum[c] / count[c];
    return total;
  }
};

// The distinct cluster ids of `segments`, ascending, and per segment the index of its id.
void denseClusters(const std::vector<Segment>& segments, std::vector<int>& ids, std::vector<int>& dense) {
  ids.clear();
  for (const auto& segment : segments) ids.push_back(segment.cluster);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  dense.clear();
  for (const auto& segment : segments)
    dense.push_back(int(std::lower_bound(ids.begin(), ids.end(), segment.cluster) - ids.begin()));
}

ClusterStats clusterStats(const FrameKernel& kernel, const FrameWeights& fw, const std::vector<Segment>& segments) {
  ClusterStats stats;
  denseClusters(segments, stats.ids, stats.dense);
  const int k = int(stats.ids.size());
  stats.count.assign(k, 0);
  stats.selfSum.assign(k, 0.0);
  stats.pairSum.assign(k, 0.0);
  for (int c : stats.dense) ++stats.count[c];
  std::vector<double> row;
  std::vector<float> scratch;
  const int m = int(segments.size());
  for (int i = 0; i < m; ++i) {
    const Segment& a = segments[i];
    for (int j = i; j < m; ++j) {
      if (stats.dense[j] != stats.dense[i]) continue;
      const Segment& b = segments[j];
      double tau = rangeDtak(kernel, fw, a.start, a.end, b.start, b.end, row, scratch);
      if (i == j) {
        stats.selfSum[stats.dense[i]] += tau;
        stats.pairSum[stats.dense[i]] += tau;
      } else {
        stats.pairSum[stats.dense[i]] += 2 * tau;  // tau is symmetric
      }
    }
  }
  return stats;
}

// selfTau[s * lanes + (L - 1)] = tau([s, s+L), [s, s+L)) for L <= lanes. The self table is
// symmetric, so growing [s, s+L-1) by one frame adds one row whose last entry needs only
// that row and the previous one: one row buffer per start. It reads only the kernel's band
// within lanes of the diagonal, gathered first (O(n lanes) values, also on demand).
std::vector<double> selfDtakTable(const FrameKernel& kernel, const FrameWeights& fw, int lanes) {
  const int n = kernel.n;
  // band[t * lanes + (lanes - 1) - (t - y)] = k(t, y) for t - lanes < y <= t.
  std::vector<float> band(std::size_t(n) * lanes, 0.0f), scratch;
  for (int t = 0; t < n; ++t) {
    const int first = std::max(0, t - lanes + 1);
    const float* values = kernel.row(t, first, t + 1, scratch);
    std::copy(values, values + (t + 1 - first), &band[std::size_t(t) * lanes + (lanes - 1) - (t - first)]);
  }
  std::vector<double> table(std::size_t(n) * lanes, 0.0);
  std::vector<double> row(lanes);
  const double* w = fw.w.data();
  for (int s = 0; s < n; ++s) {
    const int longest = std::min(lanes, n - s);
    for (int length = 1; length <= longest; ++length) {
      const int t = s + length - 1;  // the frame being added, both as row and as column
      const double a = w[t];
      // kernelRow[y] = k(t, y) for s <= y <= t
      const float* kernelRow = &band[std::size_t(t) * lanes + (lanes - 1) - t];
      if (length == 1) {
        row[0] = 2 * a * kernelRow[t];
      } else {
        double oldPrevious = row[0];  // row[j - 1] before it was overwritten
        row[0] = row[0] + a * kernelRow[s];
        for (int j = 1; j < length - 1; ++j) {
          const double k = kernelRow[s + j], b = w[s + j];
          const double up = row[j];
          row[j] = std::max({up + a * k, oldPrevious + (a + b) * k, row[j - 1] + b * k});
          oldPrevious = up;
        }
        // Diagonal cell: its upper neighbour is, by symmetry, the cell just computed on its left.
        const double k = kernelRow[t];
        const double side = row[length - 2];
        row[length - 1] = std::max({side + a * k, oldPrevious + 2 * a * k, side + a * k});
      }
      table[std::size_t(s) * lanes + length - 1] = row[length - 1] / (2 * fw.range(s, t + 1));
    }
  }
  return table;
}

// The table layout and the hot loop of ACA (positions * lanes cells per end frame, a position
// being a frame of the centres' members laid end to end).
//
// Cells are float32: the loop is bound by vector width, and float doubles the lanes per
// instruction (4 per SIMD128 register, 8 per AVX2 register) and halves the table's cache
// footprint. A cell is a sum along one alignment path, at most 2 * nmax increments, so its
// rounding error stays below ~1e-5 relative; tau is divided and summed in double. Checked
// on every sequence of bench/manifest.json: the segmentations and scores are the same as with
// double cells, and they ran 1.05-2.7x faster natively (whole pipeline).
// Float add, multiply and max are exact IEEE operations, so native and WebAssembly agree bit
// for bit.
//
// Lanes (live starts) are grouped in blocks of `width`; a block's cells for all positions are
// contiguous, position-major: cell (p, lane) is at ((lane / width) * positions + p) * width +
// lane % width.
// advanceTables walks one block down all positions with the block's previous-frame values (the
// "above" and "left" neighbours of the recursion) held in vector registers, so each cell costs
// one load and one store (interleaving all lanes per frame needed a neighbours' buffer: two
// more memory accesses per cell). The recursion along y is a chain of dependent add+max, so a
// block needs several independent vectors to keep the FP units busy, but not more than there
// are registers: kVectors 32-byte vectors, measured best at 8 natively (8 AVX2 registers; 64
// lanes, one block for the default nmax 60) and 4 in WebAssembly (8 SIMD128 registers; V8
// spills beyond that).
using Cell = float;
#if defined(__GNUC__) && !defined(__clang__)
// The helpers below are inlined into both clones; there is no call whose ABI could differ.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
typedef Cell CellVector __attribute__((vector_size(32), aligned(alignof(Cell))));
constexpr int kPerVector = int(sizeof(CellVector) / sizeof(Cell));
#if defined(__wasm__)
constexpr int kVectors = 4;
#else
constexpr int kVectors = 8;
#endif

inline CellVector loadCells(const Cell* p) {
  CellVector v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void storeCells(Cell* p, CellVector v) { __builtin_memcpy(p, &v, sizeof v); }
template <std::size_t... I>
inline CellVector broadcastLanes(Cell x, std::index_sequence<I...>) {
  return CellVector{((void)I, x)...};
}
inline CellVector broadcast(Cell x) { return broadcastLanes(x, std::make_index_sequence<kPerVector>()); }
// std::max per lane: b when a < b, else a (the same operand on ties and NaNs as std::max).
inline CellVector maxCells(CellVector a, CellVector b) { return a < b ? b : a; }

// Per position p (member frame y), the three increments of the recursion for the row of frame x
// (weights a = w[x], b = w[y], kernel value k): from above a*k, diagonal (a+b)*k, from the
// left b*k. Computed once per end frame instead of once per block. Three arrays rather than
// one array of triples: GCC merges adjacent scalar loads of a struct into one short vector
// and then builds the broadcasts through the stack.
struct Steps {
  const Cell* vertical;
  const Cell* diagonal;
  const Cell* horizontal;
};

// One block width's worth of advanceTables (Vectors vectors per block), inlined into each
// clone of advanceTables so that every clone gets its own instruction set's code.
template <int Vectors>
__attribute__((always_inline)) inline void advanceBlocks(Cell* table, int blocks, int positions, const Segment* members,
                                                         int m, Steps steps, const Cell* corner) {
  constexpr int width = Vectors * kPerVector;
  for (int block = 0; block < blocks; ++block) {
    Cell* column = table + std::size_t(block) * std::size_t(positions) * width;
    CellVector seed[Vectors];
    for (int i = 0; i < Vectors; ++i) seed[i] = loadCells(corner + block * width + kPerVector * i);
    for (int j = 0; j < m; ++j) {
      const int first = members[j].start, end = members[j].end;  // positions
      Cell* cell = column + std::size_t(first) * width;
      CellVector above[Vectors], left[Vectors];
      {
        const CellVector vertical = broadcast(steps.vertical[first]), diagonal = broadcast(steps.diagonal[first]);
        for (int i = 0; i < Vectors; ++i) {
          above[i] = loadCells(cell + kPerVector * i);
          left[i] = maxCells(above[i] + vertical, seed[i] + diagonal);
          storeCells(cell + kPerVector * i, left[i]);
        }
      }
      for (int y = first + 1; y < end; ++y) {
        cell += width;
        const CellVector vertical = broadcast(steps.vertical[y]), diagonal = broadcast(steps.diagonal[y]),
                         horizontal = broadcast(steps.horizontal[y]);
        for (int i = 0; i < Vectors; ++i) {
          const CellVector old = loadCells(cell + kPerVector * i);
          left[i] = maxCells(maxCells(old + vertical, above[i] + diagonal), left[i] + horizontal);
          storeCells(cell + kPerVector * i, left[i]);
          above[i] = old;
        }
      }
    }
  }
}

// Vectors per block for `lanes` live starts: the fewest that hold them all in one block
// (a short nmax should not pay for 64 lanes), else kVectors and several blocks.
int vectorsPerBlock(int lanes) {
  for (int vectors = 1; vectors < kVectors; vectors *= 2)
    if (vectors * kPerVector >= lanes) return vectors;
  return kVectors;
}

// Adds the row of frame x to the tables of every live start against every segment; `steps`
// holds its increments, `corner` the seed of each lane's first cell per segment (0 for the
// start just opened, -inf otherwise). Only exact IEEE operations (add, multiply, max;
// contraction is off), so the AVX2 clone, the baseline and WebAssembly give the same bits.
// Never inlined: called once per end frame, V8 optimises it after a few calls, which it could
// not do inside dynamicProgramme's long call, one per ACA iteration (wasm/bindings/wasm.cmake).
#if defined(__x86_64__) && defined(__GNUC__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
__attribute__((noinline)) void
advanceTables(Cell* table, int vectors, int blocks, int positions, const Segment* members, int m, Steps steps,
              const Cell* corner) {
  switch (vectors) {
    case 1:
      advanceBlocks<1>(table, blocks, positions, members, m, steps, corner);
      break;
    case 2:
      advanceBlocks<2>(table, blocks, positions, members, m, steps, corner);
      break;
    case 4:
      advanceBlocks<4>(table, blocks, positions, members, m, steps, corner);
      break;
    default:
      advanceBlocks<kVectors>(table, blocks, positions, members, m, steps, corner);
      break;
  }
}

struct Sweep {
  const FrameKernel& kernel;
  const FrameWeights& fw;
  const std::vector<double>& selfTau;
  int lanes;
};

// For dynamicProgramme: what it knows of the candidates for the last segment [s, v) at one v.
struct LastSegments {
  const double* selfTau;       // tau of [s, s + L) with itself, per start and length (lanes per start)
  const double* accumulated;   // per cluster (padded lanes each) and lane: sum of tau to its members
  const double* inverseCount;  // per cluster: 1 / m_c
  const double* constant;      // per cluster: its pair sum / m_c^2
  int clusters, padded, lanes;
};

// Each candidate start s of the last segment [s, v) takes its nearest centre (winner takes all);
// the cheapest s, with the cost of the best segmentation of [0, s) before it, is v's answer.
// Ties keep the earlier start and the lower cluster.
void chooseLastSegment(const LastSegments& last, int firstStart, int lastStart, int v, std::vector<double>& best,
                       std::vector<int>& bestStart, std::vector<int>& bestCluster) {
  for (int s = firstStart; s <= lastStart; ++s) {
    if (best[s] == kInf) continue;
    const int lane = s % last.lanes;
    const double self = last.selfTau[std::size_t(s) * last.lanes + (v - s - 1)];
    double bestCost = kInf;
    int bestC = -1;
    for (int c = 0; c < last.clusters; ++c) {
      const double cost =
          self - 2 * last.accumulated[std::size_t(c) * last.padded + lane] * last.inverseCount[c] + last.constant[c];
      if (cost < bestCost) {
        bestCost = cost;
        bestC = c;
      }
    }
    const double total = best[s] + bestCost;
    if (total < best[v]) {
      best[v] = total;
      bestStart[v] = s;
      bestCluster[v] = bestC;
    }
  }
}

// The DP of Eq. 17 against the centres whose members are `members` (stats =
// clusterStats(members)): the segments of the current segmentation, or a sample of them
// (centreSample). The tables run over the members' frames laid end to end: position p of
// `placed` is reduced frame columns.frame(p).
AcaStep dynamicProgramme(const Sweep& sweep, const std::vector<Segment>& members, const ClusterStats& stats, int nmin,
                         int nmax, const std::vector<int>& boundaries, const std::function<void(double)>& progress,
                         double progressFrom, double progressSpan) {
  const FrameKernel& kernel = sweep.kernel;
  const FrameWeights& fw = sweep.fw;
  const int n = kernel.n, lanes = sweep.lanes;
  const int k = int(stats.ids.size());
  const int m = int(members.size());
  const int shortest = std::min(nmin, n);
  std::vector<double> inverseCount(k), constant(k);
  for (int c = 0; c < k; ++c) {
    inverseCount[c] = 1.0 / stats.count[c];
    constant[c] = stats.pairSum[c] * inverseCount[c] * inverseCount[c];
  }
  std::vector<double> segmentWeight(m);
  std::vector<Segment> placed(m);
  std::vector<int> memberFrames;
  for (int j = 0; j < m; ++j) {
    segmentWeight[j] = fw.range(members[j].start, members[j].end);
    const int at = int(memberFrames.size());
    placed[j] = {at, at + members[j].end - members[j].start, members[j].cluster};
    for (int y = members[j].start; y < members[j].end; ++y) memberFrames.push_back(y);
  }
  const int positions = int(memberFrames.size());
  const KernelColumns columns(kernel, std::move(memberFrames));

  // All buffers are allocated once per sweep; nothing is allocated per candidate. Lanes
  // beyond `lanes` (padding to whole blocks) stay -inf and are never read.
  const int vectors = vectorsPerBlock(lanes), width = vectors * kPerVector;
  const int blocks = (lanes + width - 1) / width, padded = blocks * width;
  const auto cellIndex = [positions, width](int p, int lane) {
    return (std::size_t(lane / width) * std::size_t(positions) + std::size_t(p)) * width + std::size_t(lane % width);
  };
  constexpr Cell kCellInf = std::numeric_limits<Cell>::infinity();
  std::vector<Cell> table(std::size_t(positions) * padded, -kCellInf);
  std::vector<Cell> seed(padded, -kCellInf);
  std::vector<Cell> vertical(positions), diagonal(positions), horizontal(positions);
  // The kernel rows of the next kRowTile frames against the members, computed together.
  constexpr int kRowTile = 16;
  std::vector<float> kernelRows(std::size_t(kRowTile) * positions);
  int tileStart = 0;
  std::vector<double> memberWeight(positions);
  for (int p = 0; p < positions; ++p) memberWeight[p] = fw.w[columns.frame(p)];
  std::vector<double> candidateWeight(padded, 1.0), accumulated(std::size_t(k) * padded);
  std::vector<double> best(n + 1, kInf);
  std::vector<int> bestStart(n + 1, -1), bestCluster(n + 1, -1);
  best[0] = 0;
  const double* w = fw.w.data();

  auto boundary = boundaries.begin();  // the first boundary at or after v
  int pieceStart = 0;                  // the last boundary before v: no segment reaches across it
  for (int v = 1; v <= n; ++v) {
    const int x = v - 1;
    if (boundary != boundaries.end() && *boundary == x) pieceStart = *boundary++;
    const double a = w[x];
    if (x % kRowTile == 0) columns.rows(tileStart = x, std::min(kRowTile, n - x), kernelRows.data());
    const float* kernelRow = &kernelRows[std::size_t(x - tileStart) * positions];
    // The lane of start s = x begins a fresh table: no row above it (its stale column is
    // cleared to -inf, strided writes against lanes times as many cell updates), and its
    // first cell of each segment is the corner u_11 (seed 0).
    const int freshLane = x % lanes;
    const int previousFresh = (x + lanes - 1) % lanes;
    seed[previousFresh] = -kCellInf;
    seed[freshLane] = 0;
    for (int p = 0; p < positions; ++p) table[cellIndex(p, freshLane)] = -kCellInf;
    for (int p = 0; p < positions; ++p) {
      const double kv = kernelRow[p], b = memberWeight[p];
      vertical[p] = Cell(a * kv);
      diagonal[p] = Cell((a + b) * kv);
      horizontal[p] = Cell(b * kv);
    }

    const Steps steps{vertical.data(), diagonal.data(), horizontal.data()};
    advanceTables(table.data(), vectors, blocks, positions, placed.data(), m, steps, seed.data());

    const int firstStart = std::max(pieceStart, v - nmax), lastStart = v - shortest;
    if (lastStart >= firstStart) {
      for (int s = std::max(0, v - lanes); s < v; ++s) candidateWeight[s % lanes] = fw.range(s, v);
      std::fill(accumulated.begin(), accumulated.end(), 0.0);
      for (int j = 0; j < m; ++j) {
        double* sum = &accumulated[std::size_t(stats.dense[j]) * padded];
        const double weightJ = segmentWeight[j];
        for (int block = 0; block < blocks; ++block) {
          const Cell* last = &table[cellIndex(placed[j].end - 1, block * width)];
          for (int l = 0; l < width; ++l) {
            const int lane = block * width + l;
            sum[lane] += last[l] / (candidateWeight[lane] + weightJ);
          }
        }
      }
      const LastSegments last{
          sweep.selfTau.data(), accumulated.data(), inverseCount.data(), constant.data(), k, padded, lanes};
      chooseLastSegment(last, firstStart, lastStart, v, best, bestStart, bestCluster);
    }
    if (progress && (v % 256 == 0 || v == n)) progress(progressFrom + progressSpan * v / n);
  }
  if (!(best[n] < kInf)) throw std::logic_error("ACA: no feasible segmentation");

  AcaStep step;
  step.objective = best[n];
  for (int v = n; v > 0; v = bestStart[v]) step.segments.push_back({bestStart[v], v, stats.ids[bestCluster[v]]});
  std::reverse(step.segments.begin(), step.segments.end());
  return step;
}

// The objective of Eq. 17 for `segments` against the fixed centres, in double throughout.
// The DP's own sum went through float cells (see advanceTables), ~1e-7 relative; callers of
// the single step get the exact value of the segmentation it chose.
double stepObjective(const FrameKernel& kernel, const FrameWeights& fw, const std::vector<double>& selfTau, int lanes,
                     const std::vector<Segment>& centres, const ClusterStats& stats,
                     const std::vector<Segment>& segments) {
  std::vector<double> row;
  std::vector<float> scratch;
  double total = 0;
  for (const Segment& segment : segments) {
    const int c = int(std::lower_bound(stats.ids.begin(), stats.ids.end(), segment.cluster) - stats.ids.begin());
    double cross = 0;
    for (std::size_t j = 0; j < centres.size(); ++j)
      if (stats.dense[j] == c)
        cross += rangeDtak(kernel, fw, segment.start, segment.end, centres[j].start, centres[j].end, row, scratch);
    const double inverseCount = 1.0 / stats.count[c];
    const double self = selfTau[std::size_t(segment.start) * lanes + (segment.end - segment.start - 1)];
    total += self - 2 * cross * inverseCount + stats.pairSum[c] * inverseCount * inverseCount;
  }
  return total;
}

// The boundaries a segmentation keeps: options.boundaries inside (0, n), increasing, each at
// least nmin from the one before it and from n (a piece shorter than nmin could hold no segment).
std::vector<int> usableBoundaries(const std::vector<int>& boundaries, int n, int nmin) {
  std::vector<int> kept;
  int previous = 0;
  for (int b : boundaries)
    if (b - previous >= nmin && n - b >= nmin) kept.push_back(previous = b);
  return kept;
}

// Makes the initial segmentation feasible: lengths in [nmin, nmax], none across a boundary.
std::vector<Segment> feasibleInitial(const std::vector<Segment>& initial, int n, int nmin, int nmax,
                                     const std::vector<int>& boundaries) {
  if (n < nmin) return {{0, n, initial.front().cluster}};
  std::vector<Segment> split;
  std::size_t next = 0;  // the first initial segment that reaches into the piece
  for (std::size_t piece = 0; piece <= boundaries.size(); ++piece) {
    const int from = piece == 0 ? 0 : boundaries[piece - 1];
    const int to = piece < boundaries.size() ? boundaries[piece] : n;
    while (initial[next].end <= from) ++next;
    std::vector<Segment> joined;
    for (std::size_t i = next; i < initial.size() && initial[i].start < to; ++i) {
      const Segment segment{std::max(from, initial[i].start), std::min(to, initial[i].end), initial[i].cluster};
      if (!joined.empty() && segment.end - segment.start < nmin)
        joined.back().end = segment.end;
      else
        joined.push_back(segment);
    }
    if (joined.size() > 1 && joined[0].end - joined[0].start < nmin) {
      joined[1].start = from;
      joined.erase(joined.begin());
    }
    for (const auto& segment : joined) {
      const int length = segment.end - segment.start;
      const int parts = (length + nmax - 1) / nmax;
      const int base = length / parts, longer = length % parts;  // nmax >= 2 nmin keeps base >= nmin
      int start = segment.start;
      for (int p = 0; p < parts; ++p) {
        const int end = start + base + (p < longer ? 1 : 0);
        split.push_back({start, end, segment.cluster});
        start = end;
      }
    }
  }
  return split;
}

// What one iteration's centres are: their member segments and the statistics over them.
struct Centres {
  std::vector<Segment> members;
  ClusterStats stats;
  bool whole = false;  // the members are the whole segmentation
};

Centres centresOf(const FrameKernel& kernel, const FrameWeights& fw, const std::vector<Segment>& segmentation,
                  int centreFrames) {
  Centres centres;
  centres.members = centreSample(segmentation, centreFrames);
  centres.whole = centres.members.size() == segmentation.size();
  centres.stats = clusterStats(kernel, fw, centres.members);
  return centres;
}

// J_aca of a segmentation against its centres. With every segment a member this is Eq. 14
// as ClusterStats sums it; with a sample it is the sum of each segment's dist^2 (Eq. 15) to
// the sample's mean of its cluster.
double energyOf(const Sweep& sweep, const std::vector<Segment>& segmentation, const Centres& centres) {
  if (centres.whole) return centres.stats.energy();
  return stepObjective(sweep.kernel, sweep.fw, sweep.selfTau, sweep.lanes, centres.members, centres.stats,
                       segmentation);
}

bool sameSegmentation(const std::vector<Segment>& a, const std::vector<Segment>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].start != b[i].start || a[i].end != b[i].end || a[i].cluster != b[i].cluster) return false;
  return true;
}

}  // namespace

std::vector<Segment> centreSample(const std::vector<Segment>& segmentation, int frames) {
  long long total = 0;
  for (const Segment& s : segmentation) total += s.end - s.start;
  if (frames <= 0 || total <= frames) return segmentation;
  // Members of each cluster, in time order, and the clusters by their frames, fewest first.
  std::vector<int> ids, dense;
  denseClusters(segmentation, ids, dense);
  std::vector<std::vector<int>> members(ids.size());
  std::vector<long long> clusterFrames(ids.size(), 0);
  for (std::size_t i = 0; i < segmentation.size(); ++i) {
    const int c = dense[i];
    members[c].push_back(int(i));
    clusterFrames[c] += segmentation[i].end - segmentation[i].start;
  }
  std::vector<int> byFrames(ids.size());
  for (std::size_t c = 0; c < ids.size(); ++c) byFrames[c] = int(c);
  std::stable_sort(byFrames.begin(), byFrames.end(), [&](int a, int b) { return clusterFrames[a] < clusterFrames[b]; });
  // Water-filling: a cluster within an equal share of what is left keeps every member, and
  // gives what it does not use to the larger ones; a larger one keeps members evenly spaced
  // through the take, as many as its share holds at its mean length (at least one).
  std::vector<char> kept(segmentation.size(), 0);
  long long left = frames;
  for (std::size_t rank = 0; rank < byFrames.size(); ++rank) {
    const int c = byFrames[rank];
    const long long share = left / (long long)(byFrames.size() - rank);
    const int count = int(members[c].size());
    int chosen = count;
    if (clusterFrames[c] > share) chosen = int(std::clamp<long long>(share * count / clusterFrames[c], 1, count));
    long long used = 0;
    for (int j = 0; j < chosen; ++j) {
      const int i = members[c][std::size_t((2LL * j + 1) * count / (2LL * chosen))];
      kept[i] = 1;
      used += segmentation[i].end - segmentation[i].start;
    }
    left = std::max(0LL, left - used);
  }
  std::vector<Segment> sample;
  for (std::size_t i = 0; i < segmentation.size(); ++i)
    if (kept[i]) sample.push_back(segmentation[i]);
  return sample;
}

double acaEnergy(const FrameKernel& kernel, const std::vector<double>& weights, const std::vector<Segment>& segments) {
  FrameWeights fw = frameWeights(kernel, weights);
  checkPartition(segments, kernel.n, "the segmentation");
  return clusterStats(kernel, fw, segments).energy();
}

AcaStep acaDynamicProgramming(const FrameKernel& kernel, const std::vector<double>& weights,
                              const std::vector<Segment>& centres, const AcaOptions& options,
                              const std::function<void(double)>& progress) {
  checkOptions(options);
  FrameWeights fw = frameWeights(kernel, weights);
  checkPartition(centres, kernel.n, "the centre segmentation");
  if (kernel.n == 0) return {};
  const int lanes = std::min(options.nmax, kernel.n);
  std::vector<double> selfTau = selfDtakTable(kernel, fw, lanes);
  const Centres fixed = centresOf(kernel, fw, centres, options.centreFrames);
  AcaStep step = dynamicProgramme({kernel, fw, selfTau, lanes}, fixed.members, fixed.stats, options.nmin, options.nmax,
                                  usableBoundaries(options.boundaries, kernel.n, options.nmin), progress, 0.0, 1.0);
  step.objective = stepObjective(kernel, fw, selfTau, lanes, fixed.members, fixed.stats, step.segments);
  return step;
}

AcaResult alignedClusterAnalysis(const FrameKernel& kernel, const std::vector<double>& weights,
                                 const std::vector<Segment>& initial, const AcaOptions& options,
                                 const std::function<void(double)>& progress) {
  checkOptions(options);
  FrameWeights fw = frameWeights(kernel, weights);
  checkPartition(initial, kernel.n, "the initial segmentation");
  AcaResult result;
  if (kernel.n == 0) return result;
  const int lanes = std::min(options.nmax, kernel.n);
  std::vector<double> selfTau = selfDtakTable(kernel, fw, lanes);
  const Sweep sweep{kernel, fw, selfTau, lanes};

  const std::vector<int> boundaries = usableBoundaries(options.boundaries, kernel.n, options.nmin);
  std::vector<Segment> current = feasibleInitial(initial, kernel.n, options.nmin, options.nmax, boundaries);
  Centres centres = centresOf(kernel, fw, current, options.centreFrames);
  double energy = energyOf(sweep, current, centres);
  result.energy.push_back(energy);
  result.trace.push_back(current);
  std::vector<Segment> best = current;
  const double span = options.maxIterations > 0 ? 1.0 / options.maxIterations : 1.0;
  for (int iteration = 0; iteration < options.maxIterations; ++iteration) {
    AcaStep step = dynamicProgramme(sweep, centres.members, centres.stats, options.nmin, options.nmax, boundaries,
                                    progress, iteration * span, span);
    Centres nextCentres = centresOf(kernel, fw, step.segments, options.centreFrames);
    // The clusters of a segmentation are its centres' (a sample keeps at least one member each).
    if (options.keepEveryCluster && nextCentres.stats.ids.size() < centres.stats.ids.size()) break;
    const double nextEnergy = energyOf(sweep, step.segments, nextCentres);
    result.iterations = iteration + 1;
    // An iteration is kept only if it lowers J: the trace and the result never rise, even
    // where the centre update does not help (DTAK's Gram matrix need not be positive
    // semi-definite, and the kernel is stored as float).
    if (nextEnergy < energy) {
      best = step.segments;
      result.energy.push_back(nextEnergy);
      result.trace.push_back(step.segments);
    }
    // Late iterations move a few boundaries by a frame or two for a gain far below what
    // changes a score, so a fall smaller than options.tolerance * |J| counts as stopped.
    const bool falling = nextEnergy < energy - std::max(options.tolerance, 1e-12) * std::max(1e-12, std::abs(energy));
    if (sameSegmentation(step.segments, current) || !falling) break;
    current = std::move(step.segments);
    centres = std::move(nextCentres);
    energy = nextEnergy;
  }

  std::vector<int> ids;
  for (const auto& segment : best) ids.push_back(segment.cluster);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  // The trace's clusters that a later iteration emptied come after the result's, from k on.
  std::vector<int> emptied;
  for (const auto& segments : result.trace)
    for (const auto& segment : segments)
      if (!std::binary_search(ids.begin(), ids.end(), segment.cluster)) emptied.push_back(segment.cluster);
  std::sort(emptied.begin(), emptied.end());
  emptied.erase(std::unique(emptied.begin(), emptied.end()), emptied.end());
  const auto compact = [&](std::vector<Segment>& segments) {
    for (auto& segment : segments) {
      const auto at = std::lower_bound(ids.begin(), ids.end(), segment.cluster);
      segment.cluster =
          at != ids.end() && *at == segment.cluster
              ? int(at - ids.begin())
              : int(ids.size() + (std::lower_bound(emptied.begin(), emptied.end(), segment.cluster) - emptied.begin()));
    }
  };
  compact(best);
  for (auto& segments : result.trace) compact(segments);
  result.k = int(ids.size());
  result.segments = std::move(best);
  if (progress) progress(1.0);
  return result;
}

}  // namespace motionseg
