// Hand edits of a segmentation. Every function returns a new list and keeps the invariant the
// engine guarantees: segments are sorted, contiguous and cover [0, frames) exactly, each at least
// one frame long. Frames are 0-based original frames, end exclusive.

import type { Segment } from '../core/types';

/** True when `segments` tile [0, frames) without gaps, overlaps or empty segments. */
export function coversExactly(segments: readonly Segment[], frames: number): boolean {
  if (segments.length === 0) return frames === 0;
  if (segments[0].start !== 0 || segments[segments.length - 1].end !== frames) return false;
  for (let i = 0; i < segments.length; i++) {
    if (segments[i].end <= segments[i].start) return false;
    if (i > 0 && segments[i].start !== segments[i - 1].end) return false;
  }
  return true;
}

/**
 * Where the cut at the start of segment `index` may go: keeps both neighbours >= minLength frames
 * (one already shorter may only grow, so the cut can always move towards it).
 */
export function cutRange(segments: readonly Segment[], index: number, minLength = 1): { lo: number; hi: number } | null {
  if (index <= 0 || index >= segments.length) return null;
  const cut = segments[index].start;
  return { lo: Math.min(cut, segments[index - 1].start + minLength), hi: Math.max(cut, segments[index].end - minLength) };
}

/** Moves the cut at the start of segment `index` to `frame`, clamped so no segment vanishes. */
export function moveCut(segments: readonly Segment[], index: number, frame: number, minLength = 1): Segment[] {
  const range = cutRange(segments, index, minLength);
  if (!range || range.lo > range.hi) return segments.map((s) => ({ ...s }));
  const at = Math.min(range.hi, Math.max(range.lo, Math.round(frame)));
  return segments.map((s, i) => {
    if (i === index - 1) return { ...s, end: at };
    if (i === index) return { ...s, start: at };
    return { ...s };
  });
}

/**
 * Joins segment `index` with the one after it; the result keeps the longer one's cluster (the
 * first's on a tie), so merging a sliver into a long segment does not relabel the long one.
 */
export function mergeWithNext(segments: readonly Segment[], index: number): Segment[] {
  if (index < 0 || index >= segments.length - 1) return segments.map((s) => ({ ...s }));
  const out = segments.map((s) => ({ ...s }));
  const [first, second] = [out[index], out[index + 1]];
  const cluster = second.end - second.start > first.end - first.start ? second.cluster : first.cluster;
  out[index] = { start: first.start, end: second.end, cluster };
  out.splice(index + 1, 1);
  return out;
}

/**
 * Cuts the segment containing `frame` so a new segment starts at `frame`; both halves keep the
 * cluster. No change when `frame` already starts a segment or lies outside the motion.
 */
export function splitAt(segments: readonly Segment[], frame: number): Segment[] {
  const out = segments.map((s) => ({ ...s }));
  const f = Math.round(frame);
  const i = out.findIndex((s) => f > s.start && f < s.end);
  if (i < 0) return out;
  out.splice(i + 1, 0, { start: f, end: out[i].end, cluster: out[i].cluster });
  out[i].end = f;
  return out;
}

/**
 * Assigns segment `index` to `cluster` (an existing id, or the next free one for a new cluster);
 * it becomes one segment with a neighbour already of that cluster, as no cut separates a
 * behaviour from itself.
 */
export function setCluster(segments: readonly Segment[], index: number, cluster: number): Segment[] {
  const out: Segment[] = [];
  segments.forEach((s, i) => {
    const next = i === index ? { ...s, cluster } : { ...s };
    const last = out[out.length - 1];
    const joins = last && last.cluster === next.cluster && (i === index || i === index + 1);
    if (joins) last.end = next.end;
    else out.push(next);
  });
  return out;
}

/**
 * Renumbers clusters 0..k-1 in order of first appearance and drops ids no segment uses any more
 * (after merges), carrying the names along. Keeps colours stable for clusters that survive.
 */
export function compactClusters(
  segments: readonly Segment[],
  names: readonly string[],
): { segments: Segment[]; names: string[]; oldToNew: Map<number, number> } {
  const used = [...new Set(segments.map((s) => s.cluster))].sort((a, b) => a - b);
  const oldToNew = new Map(used.map((c, i) => [c, i]));
  return {
    segments: segments.map((s) => ({ ...s, cluster: oldToNew.get(s.cluster)! })),
    names: used.map((c) => names[c] ?? `cluster ${c + 1}`),
    oldToNew,
  };
}

/** Default display names: the matched truth label when there is one, else "cluster N" (1-based). */
export function defaultClusterNames(k: number, clusterToLabel?: readonly number[], labels?: readonly string[]): string[] {
  const names: string[] = [];
  const used = new Set<string>();
  for (let c = 0; c < k; c++) {
    const l = clusterToLabel?.[c] ?? -1;
    const label = labels && l >= 0 && l < labels.length ? labels[l] : undefined;
    const name = label && !used.has(label) ? label : `cluster ${c + 1}`;
    used.add(name);
    names.push(name);
  }
  return names;
}

/**
 * The names shown from the match to the truth, pinned to their clusters (#27: moving a cut
 * re-ran the match and renamed clusters): a cluster keeps the label it was first shown with, and
 * one without takes its matched label when no other cluster holds that label. '' = none yet.
 */
export function pinMatchedNames(
  pinned: readonly string[],
  k: number,
  clusterToLabel?: readonly number[],
  labels?: readonly string[],
): string[] {
  const out = Array.from({ length: Math.max(k, pinned.length) }, (_, c) => pinned[c] ?? '');
  const taken = new Set(out.filter(Boolean));
  for (let c = 0; c < k; c++) {
    if (out[c]) continue;
    const l = clusterToLabel?.[c] ?? -1;
    const label = labels && l >= 0 && l < labels.length ? labels[l] : undefined;
    if (label && !taken.has(label)) {
      out[c] = label;
      taken.add(label);
    }
  }
  return out;
}

/**
 * Every cut moved to the frame of least motion within ±reach frames of it (motion[f]: how much the
 * body moves at frame f, Teaching.motionAmount), so that clips begin and end at rest and blend
 * better; ties go to the frame nearest the cut, then the earlier. Cuts are taken in order, and
 * none passes a neighbour: every segment keeps at least one frame.
 */
export function snapCutsToStillness(segments: readonly Segment[], motion: ArrayLike<number>, reach: number): Segment[] {
  let out = segments.map((s) => ({ ...s }));
  for (let i = 1; i < out.length; i++) {
    const range = cutRange(out, i)!;
    const cut = out[i].start;
    const lo = Math.max(range.lo, cut - reach);
    const hi = Math.min(range.hi, cut + reach, motion.length - 1);
    let best = cut;
    for (let f = lo; f <= hi; f++) {
      const d = motion[f] - motion[best];
      if (d < 0 || (d === 0 && (Math.abs(f - cut) < Math.abs(best - cut) || (Math.abs(f - cut) === Math.abs(best - cut) && f < best))))
        best = f;
    }
    if (best !== cut) out = moveCut(out, i, best);
  }
  return out;
}
