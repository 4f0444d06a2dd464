// Hand edits of the result (dragged cuts, merges, splits, snaps, clusters changed or renamed,
// reverting), and of a labelled tier with the same rules (the truth, or a tier of one's own:
// app/tier-edit.ts), each one step of the motion's undo history.

import { historyAfterEdit, redoEdit, undoEdit, type EditSnapshot } from '../app/edit-history';
import { coversExactly, mergeWithNext, moveCut, setCluster, snapCutsToStillness, splitAt } from '../app/segment-edit';
import { truthToCsv } from '../app/export-format';
import { clusterNames, currentEntry, snapshotOf, tierStretches, withSnapshot, type AppState, type MotionEntry } from '../app/store';
import {
  mergeStretchWithNext,
  moveStretchStart,
  NOTES_TIER,
  notesTierIndex,
  relabelStretch,
  splitStretch,
  stretchIndexAt,
  stretchesFromResult,
  withNote,
} from '../app/tier-edit';
import type { TruthSegment } from '../core/types';
import { segmentIndexAt } from '../app/timeline-model';
import type { SegmentationController } from './segmentation';
import type { Studio } from './studio';

/** How far Snap cuts to stillness may move a cut: little enough to keep the behaviour's cut. */
const SNAP_REACH_SECONDS = 0.25;
/** The shortest segment a dragged cut leaves (the shortest behaviour the pipeline reports). */
const MIN_SEGMENT_SECONDS = 0.25;

type Segments = MotionEntry['segments'];
type EditTier = AppState['editTier'];

/** The entry with that labelled tier's stretches replaced (the truth's CSV, which is scored, with them). */
function withTierStretches(entry: MotionEntry, tier: EditTier, stretches: TruthSegment[]): MotionEntry {
  if (tier === 'truth' && entry.truth) return { ...entry, truth: { ...entry.truth, segments: stretches, csv: truthToCsv(stretches) } };
  const i = Number(tier.slice('annotation-'.length));
  return { ...entry, annotations: entry.annotations.map((a, k) => (k === i ? { ...a, segments: stretches } : a)) };
}

export class EditingController {
  // While a cut is dragged the segments follow the pointer; the drag is one edit when it ends.
  private dragStart: { segments: Segments; snapshot: EditSnapshot } | null = null;
  private tierDragStart: { stretches: readonly TruthSegment[]; snapshot: EditSnapshot } | null = null;

  constructor(
    private readonly studio: Studio,
    private readonly segmentation: SegmentationController,
  ) {}

  /**
   * Every hand edit goes through here, so that it can be undone: `change` makes the new entry,
   * and `before` (default: the entry as it is) is what undo brings back.
   */
  private record(id: number, change: (entry: MotionEntry) => MotionEntry, before?: EditSnapshot): void {
    this.studio.store.updateMotion(id, (m) => {
      const next = change(m);
      return { ...next, history: historyAfterEdit(m.history, before ?? snapshotOf(m), snapshotOf(next)) };
    });
    this.studio.finishStatus();
    this.segmentation.scheduleEvaluate(id);
  }

  /** A change of the shown result's segments; one that would not tile the take is refused. */
  edit(change: (segments: Segments) => Segments): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry?.result) return;
    const segments = change(entry.segments);
    if (!coversExactly(segments, entry.motion.info.frames)) return;
    this.record(entry.motion.id, (m) => ({ ...m, segments, edited: true }));
  }

  merge(index: number): void {
    this.edit((segments) => mergeWithNext(segments, index));
  }

  /** The tier edits go to: the result, or a labelled tier the entry has. */
  private target(entry: MotionEntry): EditTier {
    const tier = this.studio.store.state.editTier;
    return tier !== 'final' && tierStretches(entry, tier) ? tier : 'final';
  }

  /** A change of the labelled tier edits go to, one step of the undo history. */
  private editTier(change: (stretches: readonly TruthSegment[]) => TruthSegment[]): boolean {
    const entry = currentEntry(this.studio.store.state);
    if (!entry) return false;
    const tier = this.target(entry);
    const stretches = tierStretches(entry, tier);
    if (tier === 'final' || !stretches) return false;
    const changed = change(stretches);
    const same =
      changed.length === stretches.length &&
      changed.every((s, i) => s.start === stretches[i].start && s.end === stretches[i].end && s.label === stretches[i].label);
    if (!same) this.record(entry.motion.id, (m) => withTierStretches(m, tier, changed));
    return true;
  }

  /** Merges the segment under the frame with the next one (on the tier edits go to). */
  mergeAt(frame: number): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry) return;
    if (this.editTier((s) => mergeStretchWithNext(s, stretchIndexAt(s, Math.floor(frame))))) return;
    this.merge(segmentIndexAt(entry.segments, Math.floor(frame)));
  }

  /** Names the stretch under the frame on the labelled tier edits go to. */
  labelAt(frame: number, label: string): void {
    this.editTier((s) => relabelStretch(s, stretchIndexAt(s, Math.floor(frame)), label));
  }

  /** A note on result segment `index`; '' removes it. */
  note(index: number, text: string): void {
    const segment = currentEntry(this.studio.store.state)?.segments[index];
    if (segment) this.noteOver(segment, text);
  }

  /** A note on the stretch under the frame on the labelled tier edits go to; '' removes it. */
  noteAt(frame: number, text: string): void {
    const entry = currentEntry(this.studio.store.state);
    const stretches = entry && tierStretches(entry, this.target(entry));
    const stretch = stretches?.[stretchIndexAt(stretches, Math.floor(frame))];
    if (stretch) this.noteOver(stretch, text);
  }

  /** The note over exactly these frames, on the Notes tier (made when first needed). */
  private noteOver(frames: { start: number; end: number }, text: string): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry) return;
    this.record(entry.motion.id, (m) => {
      const at = notesTierIndex(m.annotations);
      const notes = withNote(at >= 0 ? m.annotations[at].segments : [], frames, text);
      if (at >= 0) return { ...m, annotations: m.annotations.map((a, i) => (i === at ? { ...a, segments: notes } : a)) };
      return notes.length ? { ...m, annotations: [...m.annotations, { name: NOTES_TIER, source: 'studio', segments: notes }] } : m;
    });
  }

  /** A tier of one's own, the result's segments and names to start from; edits go to it then. */
  newTierFromResult(): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry?.result) return;
    const taken = new Set(entry.annotations.map((a) => a.name));
    let n = 1;
    while (taken.has(`Tier ${n}`)) n++;
    const tier = { name: `Tier ${n}`, source: 'studio', segments: stretchesFromResult(entry.segments, clusterNames(entry)) };
    this.record(entry.motion.id, (m) => ({ ...m, annotations: [...m.annotations, tier] }));
    this.studio.store.set({ editTier: `annotation-${entry.annotations.length}` });
  }

  reassign(index: number, cluster: number): void {
    this.edit((segments) => setCluster(segments, index, cluster));
  }

  split(frame: number): void {
    if (this.editTier((s) => splitStretch(s, Math.floor(frame)))) return;
    this.edit((segments) => splitAt(segments, Math.floor(frame)));
  }

  snapToStillness(): void {
    const motion = currentEntry(this.studio.store.state)?.result?.teaching.motionAmount;
    if (motion) this.edit((s) => snapCutsToStillness(s, motion, Math.round(SNAP_REACH_SECONDS * this.studio.fps())));
  }

  dragCut(index: number, frame: number, done: boolean): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry) return;
    const tier = this.target(entry);
    if (tier !== 'final') return this.dragTierCut(entry, tier, index, frame, done);
    if (!entry.result) return;
    this.dragStart ??= { segments: entry.segments, snapshot: snapshotOf(entry) };
    const start = this.dragStart;
    const minLength = Math.max(1, Math.round(MIN_SEGMENT_SECONDS * this.studio.fps()));
    const segments = moveCut(start.segments, index, frame, minLength);
    if (!done) {
      this.studio.store.updateMotion(entry.motion.id, (m) => ({ ...m, segments }));
      return;
    }
    const moved = segments.some((s, i) => s.start !== start.segments[i].start);
    this.dragStart = null;
    // A cut dropped where it was picked up is no edit (and no undo step).
    this.record(entry.motion.id, (m) => ({ ...m, segments, edited: start.snapshot.edited || moved }), start.snapshot);
  }

  /** A cut of a labelled tier dragged: the stretches follow the pointer, one edit when it ends. */
  private dragTierCut(entry: MotionEntry, tier: EditTier, index: number, frame: number, done: boolean): void {
    const current = tierStretches(entry, tier)!;
    this.tierDragStart ??= { stretches: current, snapshot: snapshotOf(entry) };
    const start = this.tierDragStart;
    const minLength = Math.max(1, Math.round(MIN_SEGMENT_SECONDS * this.studio.fps()));
    const stretches = moveStretchStart(start.stretches, index, frame, minLength);
    if (!done) {
      this.studio.store.updateMotion(entry.motion.id, (m) => withTierStretches(m, tier, stretches));
      return;
    }
    this.tierDragStart = null;
    const moved = stretches.some((s, i) => s.start !== start.stretches[i].start);
    // Dropped where it was picked up: the tier as it was (the same stretches), no undo step.
    this.record(
      entry.motion.id,
      (m) => withTierStretches(m, tier, moved ? stretches : (start.stretches as TruthSegment[])),
      start.snapshot,
    );
  }

  rename(cluster: number, name: string): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry) return;
    const names = [...entry.names];
    names[cluster] = name;
    this.record(entry.motion.id, (m) => ({ ...m, names }));
  }

  /** Back to the segmentation's own result, as one more edit. */
  revert(): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry?.result) return;
    this.record(entry.motion.id, (m) => ({ ...m, segments: m.result!.segments.map((s) => ({ ...s })), edited: false }));
  }

  step(direction: 'undo' | 'redo'): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry?.result) return;
    const step = (direction === 'undo' ? undoEdit : redoEdit)(entry.history, snapshotOf(entry));
    if (!step) return;
    this.studio.store.updateMotion(entry.motion.id, (m) => ({ ...withSnapshot(m, step.snapshot), history: step.history }));
    this.studio.finishStatus();
    this.segmentation.scheduleEvaluate(entry.motion.id);
  }
}
