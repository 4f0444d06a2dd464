// Application state and a minimal observable store. Views subscribe and redraw what changed
// (they compare the fields they use by reference; every update replaces what it changes).

import type { LoadedMotion, NamedSegment, Scores, Segment, SegmentationResult, SegmentParams, TruthSegment } from '../core/types';
import type { LibraryState } from './library';
import { colourSlots, type ColourSlots } from './colors';
import { count, formatDuration } from './format';
import type { EditHistory, EditSnapshot } from './edit-history';
import { distinctLabels, truthAsSegments, truthToCsv } from './export-format';
import { defaultClusterNames } from './segment-edit';
import { initialPlayback, type PlaybackState } from './playback';
import { fullView, type TimelineView } from './timeline-model';

export interface Truth {
  name: string;
  /** The ELAN tier it was read from, when it came from an .eaf (written back under that name). */
  tier?: string;
  /** CSV text handed to evaluate() (the file itself, or a JSON import rewritten as CSV). */
  csv: string;
  segments: TruthSegment[];
}

export interface MotionEntry {
  motion: LoadedMotion;
  /** The names of the files it was loaded from: [bvh], or [asf, amc]. */
  files: string[];
  /** Those files as they were read (kept with the session, app/session.ts). */
  sources: readonly Blob[];
  /** The built-in sample (a session of it alone, untouched, is not kept). */
  builtIn?: boolean;
  params: SegmentParams;
  result: SegmentationResult | null;
  /** The final segmentation as shown: the engine's, then any hand edits; empty until segmented. */
  segments: Segment[];
  /** Names the user gave, per final cluster ('' or missing = the default, see clusterNames()). */
  names: string[];
  /**
   * The truth's labels the clusters were shown with, pinned (pinMatchedNames): a name once shown
   * stays with its cluster through edits; a new segmentation or a new truth starts again.
   */
  shownNames: string[];
  truth: Truth | null;
  /**
   * Annotation tiers read with an ELAN file besides the one taken as the truth: labelled
   * stretches (0-based, end exclusive, gaps allowed), shown under the truth and written again
   * on export.
   */
  annotations: AnnotationTier[];
  /** The paper as published on the same take and parameters, when asked for (a comparison tier). */
  paper: Segment[] | null;
  scores: EntryScores | null;
  edited: boolean;
  /** Undo and redo of the hand edits since the last segmentation (edit-history.ts). */
  history: EditHistory;
  /** The take's segments named by the behaviour library (app/library.ts); none before it is built or applied. */
  named?: NamedSegment[] | null;
}

export interface AnnotationTier {
  name: string;
  /** The file it was read from. */
  source: string;
  segments: TruthSegment[];
}

/** The scores of each tier against the truth (paper: when there is a comparison; aca: ACA's
 * result before the cut refinement, when the refinement ran). */
export interface EntryScores {
  final: Scores;
  initial: Scores;
  aca?: Scores;
  paper?: Scores;
}

export interface AppState {
  motions: MotionEntry[];
  currentId: number | null;
  playback: PlaybackState;
  view: TimelineView;
  /** Frame under the pointer in the timeline or a plot; highlighted everywhere. */
  hoverFrame: number | null;
  followRoot: boolean;
  busy: { task: string; stage: string; fraction: number; cancellable: boolean } | null;
  status: string;
  errors: string[];
  /** The behaviour library over the open takes (app/library.ts), once built or loaded. */
  library: LibraryState | null;
  /** The tier hand edits apply to: the result ('final'), the truth, or an annotation tier of one's own. */
  editTier: 'final' | 'truth' | `annotation-${number}`;
}

export type Listener = (state: AppState, previous: AppState) => void;

export class Store {
  private current: AppState;
  private listeners = new Set<Listener>();

  constructor(initial?: Partial<AppState>) {
    this.current = {
      motions: [],
      currentId: null,
      playback: initialPlayback(),
      view: fullView(1),
      hoverFrame: null,
      followRoot: false,
      busy: null,
      status: 'Loading the sample…',
      errors: [],
      library: null,
      editTier: 'final',
      ...initial,
    };
  }

  get state(): AppState {
    return this.current;
  }

  set(patch: Partial<AppState>): void {
    const previous = this.current;
    this.current = { ...previous, ...patch };
    for (const listener of this.listeners) listener(this.current, previous);
  }

  /** Replaces the entry of motion `id` with `update(entry)`. */
  updateMotion(id: number, update: (entry: MotionEntry) => MotionEntry): void {
    this.set({ motions: this.current.motions.map((m) => (m.motion.id === id ? update(m) : m)) });
  }

  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }
}

export function currentEntry(state: AppState): MotionEntry | null {
  return state.motions.find((m) => m.motion.id === state.currentId) ?? null;
}

/** What an edit of `entry` may change, for its undo history. */
export function snapshotOf(entry: MotionEntry): EditSnapshot {
  return {
    segments: entry.segments,
    names: entry.names,
    edited: entry.edited,
    tiers: { truth: entry.truth?.segments ?? null, annotations: entry.annotations.map((a) => a.segments) },
  };
}

/** `entry` showing `snapshot` (an undo or redo step); labelled tiers as the snapshot has them, where they still exist. */
export function withSnapshot(entry: MotionEntry, snapshot: EditSnapshot): MotionEntry {
  const tiers = snapshot.tiers;
  const truth = entry.truth && tiers?.truth ? { ...entry.truth, segments: [...tiers.truth], csv: truthToCsv(tiers.truth) } : entry.truth;
  // An annotation tier made after the snapshot goes with its undo; one it holds comes back.
  const annotations = tiers
    ? tiers.annotations.map((segments, i) => ({
        ...(entry.annotations[i] ?? { name: `Tier ${i + 1}`, source: 'studio' }),
        segments: [...segments],
      }))
    : entry.annotations;
  return { ...entry, segments: [...snapshot.segments], names: [...snapshot.names], edited: snapshot.edited, truth, annotations };
}

/** The stretches of a labelled tier of the entry (the truth, or annotation tier N); null when it has none (or for the result). */
export function tierStretches(entry: MotionEntry, tier: AppState['editTier']): readonly TruthSegment[] | null {
  if (tier === 'truth') return entry.truth?.segments ?? null;
  if (tier.startsWith('annotation-')) return entry.annotations[Number(tier.slice('annotation-'.length))]?.segments ?? null;
  return null;
}

/** Colour slots for the three tiers of an entry (see colors.ts). */
export function entryColours(entry: MotionEntry): ColourSlots {
  const truthLabels = entry.truth ? (entry.scores?.final.labels ?? distinctLabels(entry.truth.segments)) : [];
  return colourSlots({
    final: entry.segments,
    initial: entry.result?.initial.segments ?? [],
    truthLabels,
    finalToLabel: entry.scores?.final.cluster_to_label,
    initialToLabel: entry.scores?.initial.cluster_to_label,
    paper: entry.paper ?? [],
    paperToLabel: entry.scores?.paper?.cluster_to_label,
  });
}

/** Truth intervals as tier segments whose cluster indexes the label order evaluate() uses. */
export function truthTier(entry: MotionEntry): Segment[] {
  if (!entry.truth) return [];
  const labels = entry.scores?.final.labels;
  if (!labels) return truthAsSegments(entry.truth.segments);
  const index = new Map(labels.map((l, i) => [l, i]));
  return entry.truth.segments.map((t) => ({ start: t.start, end: t.end, cluster: index.get(t.label) ?? -1 }));
}

/** The truth's true cuts (original frames), where the scores place them (metrics.h); none before scoring. */
export function truthCuts(entry: MotionEntry): number[] {
  return entry.scores?.final.true_cut_windows.map((w) => w.frame) ?? [];
}

/**
 * Display name per final cluster: the user's, else the truth label it was first shown with
 * (shownNames), else the matched truth label when no other cluster shows it, else "cluster N".
 */
export function clusterNames(entry: MotionEntry): string[] {
  const shown = entry.shownNames ?? [];
  const k = Math.max(0, ...entry.segments.map((s) => s.cluster + 1), entry.names.length);
  const pinned = new Set(shown.filter(Boolean));
  const defaults = defaultClusterNames(k, entry.scores?.final.cluster_to_label, entry.scores?.final.labels);
  return defaults.map((name, c) => entry.names[c]?.trim() || shown[c] || (pinned.has(name) ? `cluster ${c + 1}` : name));
}

/** Names for a tier that is not the result: the matched truth label, else "<prefix> N". */
function matchedNames(segments: readonly Segment[], scores: Scores | undefined, prefix: string): string[] {
  const k = Math.max(0, ...segments.map((s) => s.cluster + 1));
  const map = scores?.cluster_to_label;
  const labels = scores?.labels ?? [];
  return Array.from({ length: k }, (_, c) => (map && map[c] >= 0 && labels[map[c]]) || `${prefix} ${c + 1}`);
}

/** Names for the initial tier: the matched truth label, else "initial N". */
export function initialNames(entry: MotionEntry): string[] {
  return matchedNames(entry.result?.initial.segments ?? [], entry.scores?.initial, 'initial');
}

/** Names for the paper-as-published tier: the matched truth label, else "paper N". */
export function paperNames(entry: MotionEntry): string[] {
  return matchedNames(entry.paper ?? [], entry.scores?.paper, 'paper');
}

/** Whether a result's cuts went through the refinement (not when it was left out). */
export function refined(params: SegmentParams): boolean {
  return params.method !== 'paper' && !(params.without ?? '').split(',').includes('refinement');
}

/** How a result was made, when not by motionseg's whole pipeline ('' when it was). */
export function methodNote(params: SegmentParams): string {
  if (params.method === 'paper') return 'the paper as published';
  return params.without ? `without ${params.without.split(',').join(', ')}` : '';
}

export function statusText(entry: MotionEntry): string {
  if (!entry.result) return `${entry.motion.name}: ${entry.motion.info.frames} frames, not segmented yet`;
  const k = new Set(entry.segments.map((s) => s.cluster)).size;
  const took = formatDuration(entry.result.timings_ms.total / 1000, 1);
  const n = entry.segments.length;
  const note = methodNote(entry.result.params);
  // A take left whole is said to be so: with an addition left out it can be the cause.
  const whole =
    k === 1 && !entry.edited
      ? ` (nothing was cut${note ? `: try it with ${note.startsWith('without') ? 'every addition' : "motionseg's method"}` : ''})`
      : '';
  const paper = entry.paper ? `; the paper as published: ${count(new Set(entry.paper.map((s) => s.cluster)).size, 'cluster')}` : '';
  const paperScore = entry.paper && entry.scores?.paper ? `, ${(100 * entry.scores.paper.accuracy).toFixed(1)} % accurate` : '';
  return (
    `${n} segment${n === 1 ? '' : 's'}, ${k} cluster${k === 1 ? '' : 's'}, ${took}${note ? `, ${note}` : ''}` +
    `${whole}${entry.edited ? ' (edited)' : ''}${paper}${paperScore}`
  );
}
