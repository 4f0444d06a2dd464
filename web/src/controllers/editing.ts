// Hand edits of the result (dragged cuts, merges, splits, snaps, clusters changed or renamed,
// reverting), each one step of the motion's undo history.

import { historyAfterEdit, redoEdit, undoEdit, type EditSnapshot } from '../app/edit-history';
import { coversExactly, mergeWithNext, moveCut, setCluster, snapCutsToStillness, splitAt } from '../app/segment-edit';
import { currentEntry, snapshotOf, withSnapshot, type MotionEntry } from '../app/store';
import { segmentIndexAt } from '../app/timeline-model';
import type { SegmentationController } from './segmentation';
import type { Studio } from './studio';

/** How far Snap cuts to stillness may move a cut: little enough to keep the behaviour's cut. */
const SNAP_REACH_SECONDS = 0.25;
/** The shortest segment a dragged cut leaves (the shortest behaviour the pipeline reports). */
const MIN_SEGMENT_SECONDS = 0.25;

type Segments = MotionEntry['segments'];

export class EditingController {
  // While a cut is dragged the segments follow the pointer; the drag is one edit when it ends.
  private dragStart: { segments: Segments; snapshot: EditSnapshot } | null = null;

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

  /** Merges the segment under the frame with the next one. */
  mergeAt(frame: number): void {
    const entry = currentEntry(this.studio.store.state);
    if (entry) this.merge(segmentIndexAt(entry.segments, Math.floor(frame)));
  }

  reassign(index: number, cluster: number): void {
    this.edit((segments) => setCluster(segments, index, cluster));
  }

  split(frame: number): void {
    this.edit((segments) => splitAt(segments, Math.floor(frame)));
  }

  snapToStillness(): void {
    const motion = currentEntry(this.studio.store.state)?.result?.teaching.motionAmount;
    if (motion) this.edit((s) => snapCutsToStillness(s, motion, Math.round(SNAP_REACH_SECONDS * this.studio.fps())));
  }

  dragCut(index: number, frame: number, done: boolean): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry?.result) return;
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
