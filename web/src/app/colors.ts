// Cluster colours that stay consistent across the timeline tiers, the skeleton and the table.
//
// A "slot" is an index into the palette. With a ground truth loaded, truth label i owns slot i and
// every reported cluster takes the slot of the label the Hungarian matching of evaluate() gave it
// (Scores.cluster_to_label), so "walk" has the same colour in every tier. Without a truth, final
// cluster c owns slot c, and each cluster of another tier (the initial CFSFDP one, the paper-as-
// published comparison) takes the slot of the final cluster it overlaps most, under a one-to-one
// assignment. Clusters left unmatched get fresh slots after all matched ones, in cluster order, so
// two unrelated clusters never share a colour.
//
// Everything here is pure (no DOM) so it can be tested in Node.

import type { Segment } from '../core/types';

// Okabe-Ito's colour-blind-safe set first, then Tableau 10 hues that stay distinct from it; grey
// last, since it reads as "unassigned".
export const PALETTE: readonly string[] = [
  '#0072b2',
  '#e69f00',
  '#009e73',
  '#cc79a7',
  '#56b4e9',
  '#d55e00',
  '#f0e442',
  '#8c564b',
  '#9467bd',
  '#bcbd22',
  '#17becf',
  '#ff9896',
  '#98df8a',
  '#c5b0d5',
  '#c49c94',
  '#7f7f7f',
];

/** Colour of a palette slot; beyond the fixed palette, golden-angle hues keep neighbours apart. */
export function slotColour(slot: number): string {
  if (slot < 0) return '#b0b0b0';
  if (slot < PALETTE.length) return PALETTE[slot];
  const hue = Math.round((slot * 137.508) % 360);
  return `hsl(${hue} 65% 50%)`;
}

/** Number of clusters referenced by segments: one more than the largest id (0 when empty). */
export function clusterCount(segments: readonly Segment[]): number {
  let k = 0;
  for (const s of segments) k = Math.max(k, s.cluster + 1);
  return k;
}

/** overlap[a][b] = frames where cluster a of `rows` and cluster b of `cols` are both active. */
export function overlapMatrix(rows: readonly Segment[], cols: readonly Segment[], rowCount: number, colCount: number): number[][] {
  const overlap = Array.from({ length: rowCount }, () => new Array<number>(colCount).fill(0));
  // Both lists are sorted and cover the same frames: one merge-style sweep is enough.
  let j = 0;
  for (const r of rows) {
    while (j < cols.length && cols[j].end <= r.start) j++;
    for (let m = j; m < cols.length && cols[m].start < r.end; m++) {
      const frames = Math.min(r.end, cols[m].end) - Math.max(r.start, cols[m].start);
      if (frames > 0 && r.cluster < rowCount && cols[m].cluster < colCount && r.cluster >= 0 && cols[m].cluster >= 0) {
        overlap[r.cluster][cols[m].cluster] += frames;
      }
    }
  }
  return overlap;
}

/**
 * One-to-one assignment of rows to columns maximising the summed weight (Hungarian method,
 * O(n^3) on the padded square matrix). Returns, per row, its column or -1; a row is also left at -1
 * when its only possible partners have zero weight, since a colour shared without overlap misleads.
 */
export function maxWeightAssignment(weight: readonly (readonly number[])[]): number[] {
  const rows = weight.length;
  const cols = rows ? Math.max(0, ...weight.map((r) => r.length)) : 0;
  const n = Math.max(rows, cols);
  if (n === 0) return [];
  let maxW = 0;
  for (const r of weight) for (const w of r) maxW = Math.max(maxW, w);
  // Minimise cost = maxW - weight; padding cells cost maxW (weight 0).
  const cost = (i: number, j: number) => maxW - (i < rows && j < (weight[i]?.length ?? 0) ? weight[i][j] : 0);
  const u = new Array<number>(n + 1).fill(0);
  const v = new Array<number>(n + 1).fill(0);
  const p = new Array<number>(n + 1).fill(0); // p[j]: row (1-based) assigned to column j
  const way = new Array<number>(n + 1).fill(0);
  for (let i = 1; i <= n; i++) {
    p[0] = i;
    let j0 = 0;
    const minv = new Array<number>(n + 1).fill(Infinity);
    const used = new Array<boolean>(n + 1).fill(false);
    do {
      used[j0] = true;
      const i0 = p[j0];
      let delta = Infinity;
      let j1 = 0;
      for (let j = 1; j <= n; j++) {
        if (used[j]) continue;
        const cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (let j = 0; j <= n; j++) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] !== 0);
    do {
      const j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  const result = new Array<number>(rows).fill(-1);
  for (let j = 1; j <= n; j++) {
    const i = p[j] - 1;
    if (i >= 0 && i < rows && j - 1 < cols && (weight[i][j - 1] ?? 0) > 0) result[i] = j - 1;
  }
  return result;
}

/** Per cluster of `from`: the cluster of `to` it overlaps most (one-to-one), or -1. */
export function matchByOverlap(from: readonly Segment[], to: readonly Segment[]): number[] {
  return maxWeightAssignment(overlapMatrix(from, to, clusterCount(from), clusterCount(to)));
}

export interface ColourInput {
  final: readonly Segment[];
  initial: readonly Segment[];
  /** Distinct truth labels (first-appearance order, as evaluate() reports them); empty without truth. */
  truthLabels: readonly string[];
  /** evaluate(final).cluster_to_label; ignored without truth. */
  finalToLabel?: readonly number[];
  /** evaluate(initial).cluster_to_label; ignored without truth. */
  initialToLabel?: readonly number[];
  /** The paper as published on the same take, when compared; its scores' cluster_to_label. */
  paper?: readonly Segment[];
  paperToLabel?: readonly number[];
}

export interface ColourSlots {
  final: number[]; // per final cluster
  initial: number[]; // per initial cluster
  paper: number[]; // per cluster of the paper's result (empty without one)
  truth: number[]; // per truth label
}

/** Palette slots for every cluster of every tier (see the comment at the top of the file). */
export function colourSlots(input: ColourInput): ColourSlots {
  const kFinal = clusterCount(input.final);
  const hasTruth = input.truthLabels.length > 0;
  const truth = input.truthLabels.map((_, i) => i);
  const validLabel = (l: number | undefined) => hasTruth && l !== undefined && l >= 0 && l < input.truthLabels.length;
  const final = Array.from({ length: kFinal }, (_, c) =>
    hasTruth ? (validLabel(input.finalToLabel?.[c]) ? input.finalToLabel![c] : -1) : c,
  );
  let next = Math.max(truth.length, hasTruth ? 0 : kFinal);
  for (let c = 0; c < kFinal; c++) if (final[c] < 0) final[c] = next++;

  // Another tier's clusters: the slot of their matched label; else that of the final cluster they
  // overlap most, unless another cluster of this tier took that slot already; else a fresh one.
  const follow = (segments: readonly Segment[], toLabel: readonly number[] | undefined): number[] => {
    const k = clusterCount(segments);
    const slots = Array.from({ length: k }, (_, c) => (validLabel(toLabel?.[c]) ? toLabel![c] : -1));
    const toFinal = matchByOverlap(segments, input.final);
    const taken = new Set(slots.filter((s) => s >= 0));
    for (let c = 0; c < k; c++) {
      if (slots[c] >= 0) continue;
      const f = toFinal[c];
      if (f >= 0 && !taken.has(final[f])) {
        slots[c] = final[f];
        taken.add(slots[c]);
      }
    }
    for (let c = 0; c < k; c++) if (slots[c] < 0) slots[c] = next++;
    return slots;
  };
  const initial = follow(input.initial, input.initialToLabel);
  const paper = follow(input.paper ?? [], input.paperToLabel);
  return { final, initial, paper, truth };
}
