// Undo and redo of hand edits, one history per motion. A snapshot holds what an edit may change
// (the segments, the cluster names, whether the result differs from the engine's); every edit
// records the snapshot from before it, and undo swaps the current state with the last one. A new
// segmentation starts a new history: its edits were made to a result that no longer exists.
//
// Pure (no DOM), so it can be tested in Node.

import type { Segment, TruthSegment } from '../core/types';

export interface EditSnapshot {
  segments: readonly Segment[];
  names: readonly string[];
  edited: boolean;
  /**
   * The labelled tiers a hand edit may change too (app/tier-edit.ts): the truth's stretches and
   * each annotation tier's; absent in snapshots kept before they could be edited.
   */
  tiers?: { truth: readonly TruthSegment[] | null; annotations: readonly (readonly TruthSegment[])[] };
}

export interface EditHistory {
  past: readonly EditSnapshot[]; // oldest first
  future: readonly EditSnapshot[]; // next redo last
}

/** Undo steps kept per motion; the oldest are dropped beyond it. */
export const MAX_UNDO_STEPS = 200;

export function emptyHistory(): EditHistory {
  return { past: [], future: [] };
}

function sameSnapshot(a: EditSnapshot, b: EditSnapshot): boolean {
  return (
    a.edited === b.edited &&
    a.segments.length === b.segments.length &&
    a.segments.every((s, i) => s.start === b.segments[i].start && s.end === b.segments[i].end && s.cluster === b.segments[i].cluster) &&
    a.names.length === b.names.length &&
    a.names.every((n, i) => n === b.names[i]) &&
    // An edit of a labelled tier makes new arrays; one that changed nothing returns them as they were.
    a.tiers?.truth === b.tiers?.truth &&
    (a.tiers?.annotations.length ?? 0) === (b.tiers?.annotations.length ?? 0) &&
    (a.tiers?.annotations ?? []).every((t, i) => t === b.tiers?.annotations[i])
  );
}

/**
 * The history after an edit that turned `before` into `after`: `before` becomes the last undo
 * step and the redo steps are gone. An edit that changed nothing leaves the history as it was.
 */
export function historyAfterEdit(history: EditHistory, before: EditSnapshot, after: EditSnapshot): EditHistory {
  if (sameSnapshot(before, after)) return history;
  return { past: [...history.past, before].slice(-MAX_UNDO_STEPS), future: [] };
}

/** Undoes the last edit: the snapshot to show and the history that redoes to `current`; null when there is none. */
export function undoEdit(history: EditHistory, current: EditSnapshot): { history: EditHistory; snapshot: EditSnapshot } | null {
  if (history.past.length === 0) return null;
  return {
    snapshot: history.past[history.past.length - 1],
    history: { past: history.past.slice(0, -1), future: [...history.future, current] },
  };
}

/** Redoes the last undone edit; null when there is none. */
export function redoEdit(history: EditHistory, current: EditSnapshot): { history: EditHistory; snapshot: EditSnapshot } | null {
  if (history.future.length === 0) return null;
  return {
    snapshot: history.future[history.future.length - 1],
    history: { past: [...history.past, current], future: history.future.slice(0, -1) },
  };
}
