// The studio's session as it is kept in the browser (IndexedDB, controllers/session.ts) between
// reloads: per motion, its files (kept apart, as Blobs, written once), the parameters it was
// segmented with, its labels, and the hand edits with their undo history. The results are not
// kept: the engine makes the same segmentation again from the same files and parameters (the
// same bits natively and in the browser), and the edits are put back on it.
//
// Pure (no DOM, no IndexedDB), so it can be tested in Node.

import type { Segment, SegmentParams } from '../core/types';
import type { EditHistory, EditSnapshot } from './edit-history';
import { coversExactly } from './segment-edit';
import type { MotionEntry } from './store';

/** The format's version; a session of a newer one is not read (and not overwritten until cleared). */
export const SESSION_VERSION = 1;

export interface SavedEdits {
  segments: Segment[];
  names: string[];
  shownNames: string[];
  edited: boolean;
  history: { past: EditSnapshot[]; future: EditSnapshot[] };
}

export interface SavedMotion {
  /** The key of its files in the files store. */
  key: string;
  /** The built-in sample. */
  builtIn?: boolean;
  /** The names of its files: [bvh] or [asf, amc]. */
  files: string[];
  params: SegmentParams;
  /** Whether the paper as published was run beside it (a Paper tier). */
  comparePaper: boolean;
  truth: { name: string; csv: string; tier?: string } | null;
  /** The ELAN tiers read with the truth (absent in sessions saved before they were kept). */
  annotations?: { name: string; source: string; segments: { start: number; end: number; label: string }[] }[];
  /** The result as shown, when it was segmented; null: not segmented yet. */
  edits: SavedEdits | null;
}

export interface SavedSession {
  version: number;
  /** Date.now() when it was saved. */
  savedAt: number;
  /** The key of the motion shown. */
  current: string | null;
  motions: SavedMotion[];
  /** The behaviour library open (its file's text and name), when there is one. */
  library?: { text: string; name: string };
}

const plainSegments = (segments: readonly Segment[]): Segment[] =>
  segments.map((s) => ({ start: s.start, end: s.end, cluster: s.cluster }));
const plainStretches = (stretches: readonly { start: number; end: number; label: string }[]) =>
  stretches.map((t) => ({ start: t.start, end: t.end, label: t.label }));
const plainSnapshot = (s: EditSnapshot): EditSnapshot => ({
  segments: plainSegments(s.segments),
  names: [...s.names],
  edited: s.edited,
  // The labelled tiers' edits undo after a reload too (absent in sessions saved before them).
  ...(s.tiers
    ? { tiers: { truth: s.tiers.truth ? plainStretches(s.tiers.truth) : null, annotations: s.tiers.annotations.map(plainStretches) } }
    : {}),
});

/** What is kept of an entry whose files are stored under `key`. */
export function savedMotionOf(entry: MotionEntry, key: string): SavedMotion {
  return {
    key,
    ...(entry.builtIn ? { builtIn: true } : {}),
    files: [...entry.files],
    params: { ...entry.params },
    comparePaper: entry.paper !== null,
    truth: entry.truth
      ? { name: entry.truth.name, csv: entry.truth.csv, ...(entry.truth.tier !== undefined ? { tier: entry.truth.tier } : {}) }
      : null,
    ...(entry.annotations?.length
      ? {
          annotations: entry.annotations.map((a) => ({
            name: a.name,
            source: a.source,
            segments: a.segments.map((s) => ({ start: s.start, end: s.end, label: s.label })),
          })),
        }
      : {}),
    edits: entry.result
      ? {
          segments: plainSegments(entry.segments),
          names: [...entry.names],
          shownNames: [...entry.shownNames],
          edited: entry.edited,
          history: { past: entry.history.past.map(plainSnapshot), future: entry.history.future.map(plainSnapshot) },
        }
      : null,
  };
}

/** Why a stored value cannot be restored (a newer version, or not a session at all); null when it can. */
export function sessionProblem(value: unknown): string | null {
  if (!value || typeof value !== 'object') return 'no session';
  const v = value as Partial<SavedSession>;
  if (typeof v.version !== 'number') return 'not a motionseg session';
  if (v.version > SESSION_VERSION) return `a session of a newer studio (format ${v.version}; this one reads ${SESSION_VERSION})`;
  if (!Array.isArray(v.motions) || typeof v.savedAt !== 'number') return 'not a motionseg session';
  return null;
}

/**
 * The entry fields the saved edits put back on a fresh segmentation of `frames` frames; null when
 * they do not fit it (a take whose segments do not tile it would break every edit).
 */
export function editsToRestore(
  edits: SavedEdits,
  frames: number,
): Pick<MotionEntry, 'segments' | 'names' | 'shownNames' | 'edited' | 'history'> | null {
  const fits = (s: readonly Segment[]) => coversExactly(s, frames);
  const history: EditHistory = edits.history;
  if (!fits(edits.segments) || ![...history.past, ...history.future].every((s) => fits(s.segments))) return null;
  return {
    segments: plainSegments(edits.segments),
    names: [...edits.names],
    shownNames: [...edits.shownNames],
    edited: edits.edited,
    history: { past: history.past.map(plainSnapshot), future: history.future.map(plainSnapshot) },
  };
}

/**
 * True when the session is the built-in sample alone as the studio opens on it (its own labels,
 * the default parameters, no edit, no name): nothing worth bringing back with a notice.
 */
export function isPristineSample(session: SavedSession, defaults: SegmentParams): boolean {
  if (session.motions.length !== 1) return false;
  const [m] = session.motions;
  const sameParams = Object.keys(m.params).every((k) => m.params[k] === (defaults[k] ?? ''));
  return Boolean(
    m.builtIn &&
    !m.comparePaper &&
    sameParams &&
    m.truth?.name === 'sample-labels.csv' &&
    m.edits &&
    !m.edits.edited &&
    m.edits.names.every((n) => !n.trim()) &&
    m.edits.history.past.length === 0 &&
    m.edits.history.future.length === 0,
  );
}
