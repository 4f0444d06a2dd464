// Maps between original frames and the reduced frames the teaching plots are drawn in.
// Reduced frame r stands for original frames [reducedStart[r], reducedStart[r + 1]); so the reduced
// frame of original frame f is the last r with reducedStart[r] <= f. The similarity matrix is a
// coarser grid whose row i starts at original frame similarityFrames[i], mapped the same way.

/** Last index i with sortedStarts[i] <= frame; 0 when frame precedes them all; -1 when empty. */
export function lastAtOrBefore(sortedStarts: ArrayLike<number>, frame: number): number {
  if (sortedStarts.length === 0) return -1;
  let lo = 0;
  let hi = sortedStarts.length - 1;
  if (frame < sortedStarts[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (sortedStarts[mid] <= frame) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

export function reducedFrameOf(reducedStart: ArrayLike<number>, frame: number): number {
  return lastAtOrBefore(reducedStart, frame);
}

/** Rank of reduced frame r's weight in the descending sorted weight curve (ties: first rank). */
export function weightRank(sortedWeights: ArrayLike<number>, weight: number): number {
  // sortedWeights descending: find the first index whose value <= weight.
  let lo = 0;
  let hi = sortedWeights.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (sortedWeights[mid] > weight) lo = mid + 1;
    else hi = mid;
  }
  return Math.min(lo, Math.max(0, sortedWeights.length - 1));
}

/** Order of indices sorting `values` ascending (stable), for plots that need a sorted x axis. */
export function ascendingOrder(values: ArrayLike<number>): number[] {
  const order = Array.from({ length: values.length }, (_, i) => i);
  order.sort((a, b) => values[a] - values[b] || a - b);
  return order;
}

/**
 * The rows of the clustered space (Teaching.spaceRows) in runs of one kind, for the plot's labels:
 * "<joint> centre distance" rows are "centre distances", "<joint> speed" "joint speeds",
 * "<joint> angular velocity x" "angular velocities", "<joint> forward|sideways|up" "body-frame
 * positions" (a take of short actions), and "root …" rows "root".
 */
export function spaceGroups(rowNames: readonly string[]): { label: string; first: number; count: number }[] {
  const kind = (name: string) => {
    if (name.startsWith('root')) return 'root';
    if (name.endsWith(' centre distance')) return 'centre distances';
    if (name.endsWith(' speed')) return 'joint speeds';
    if (/ angular velocity [xyz]$/.test(name)) return 'angular velocities';
    if (/ (forward|sideways|up)$/.test(name)) return 'body-frame positions';
    return name;
  };
  const groups: { label: string; first: number; count: number }[] = [];
  rowNames.forEach((name, row) => {
    const label = kind(name);
    const last = groups[groups.length - 1];
    if (last && last.label === label) last.count++;
    else groups.push({ label, first: row, count: 1 });
  });
  return groups;
}
