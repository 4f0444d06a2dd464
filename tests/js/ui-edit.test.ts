import { describe, expect, it } from 'vitest';
import {
  compactClusters,
  coversExactly,
  defaultClusterNames,
  mergeWithNext,
  moveCut,
  pinMatchedNames,
  setCluster,
  snapCutsToStillness,
  splitAt,
} from '../../web/src/app/segment-edit';
import {
  emptyHistory,
  historyAfterEdit,
  MAX_UNDO_STEPS,
  redoEdit,
  undoEdit,
  type EditHistory,
  type EditSnapshot,
} from '../../web/src/app/edit-history';
import { clusterNames, type MotionEntry } from '../../web/src/app/store';
import type { Scores } from '../../web/src/core/types';

const base = [
  { start: 0, end: 100, cluster: 0 },
  { start: 100, end: 250, cluster: 1 },
  { start: 250, end: 400, cluster: 2 },
];

describe('cut editing', () => {
  it('drags a cut and keeps the coverage', () => {
    const moved = moveCut(base, 1, 130);
    expect(moved[0]).toEqual({ start: 0, end: 130, cluster: 0 });
    expect(moved[1]).toEqual({ start: 130, end: 250, cluster: 1 });
    expect(coversExactly(moved, 400)).toBe(true);
    expect(base[0].end).toBe(100); // input untouched
  });

  it('clamps a dragged cut so no segment vanishes', () => {
    expect(moveCut(base, 1, -50)[0]).toEqual({ start: 0, end: 1, cluster: 0 });
    expect(moveCut(base, 1, 10_000)[1]).toEqual({ start: 249, end: 250, cluster: 1 });
    expect(moveCut(base, 2, 100, 10)[1].end).toBe(110);
    expect(moveCut(base, 0, 50)).toEqual(base); // no cut before the first segment
    expect(coversExactly(moveCut(base, 2, 10_000), 400)).toBe(true);
  });

  // #17: a cut could be dragged until a segment was one frame long.
  it('keeps every segment at least minLength frames while dragging; a shorter one may only grow', () => {
    expect(moveCut(base, 1, 10_000, 30)[1]).toEqual({ start: 220, end: 250, cluster: 1 });
    expect(moveCut(base, 1, -50, 30)[0]).toEqual({ start: 0, end: 30, cluster: 0 });
    const sliver = [
      { start: 0, end: 5, cluster: 0 },
      { start: 5, end: 400, cluster: 1 },
    ];
    expect(moveCut(sliver, 1, 2, 30)[0].end).toBe(5); // not shorter
    expect(moveCut(sliver, 1, 20, 30)[0].end).toBe(20); // longer is fine
  });

  it("merges with the next segment, keeping the longer one's cluster", () => {
    const merged = mergeWithNext(base, 0); // 100 frames of cluster 0, then 150 of cluster 1
    expect(merged).toEqual([
      { start: 0, end: 250, cluster: 1 },
      { start: 250, end: 400, cluster: 2 },
    ]);
    expect(coversExactly(merged, 400)).toBe(true);
    expect(mergeWithNext(base, 2)).toEqual(base); // the last one has no next
    // #17: "Merge ↓" on a one-frame segment relabelled the 4.6 s segment after it.
    const sliver = [
      { start: 0, end: 1, cluster: 3 },
      { start: 1, end: 550, cluster: 1 },
    ];
    expect(mergeWithNext(sliver, 0)).toEqual([{ start: 0, end: 550, cluster: 1 }]);
  });

  it('splits at the playhead', () => {
    const split = splitAt(base, 180);
    expect(split).toHaveLength(4);
    expect(split[1]).toEqual({ start: 100, end: 180, cluster: 1 });
    expect(split[2]).toEqual({ start: 180, end: 250, cluster: 1 });
    expect(coversExactly(split, 400)).toBe(true);
    expect(splitAt(base, 100)).toEqual(base); // already a cut
    expect(splitAt(base, 400)).toEqual(base); // outside
  });

  it('detects broken coverage', () => {
    expect(coversExactly(base, 400)).toBe(true);
    expect(coversExactly(base, 401)).toBe(false);
    expect(
      coversExactly(
        [
          { start: 0, end: 10, cluster: 0 },
          { start: 11, end: 20, cluster: 0 },
        ],
        20,
      ),
    ).toBe(false);
    expect(coversExactly([{ start: 0, end: 0, cluster: 0 }], 0)).toBe(false);
    expect(coversExactly([], 0)).toBe(true);
  });

  it('random edit sequences always keep the coverage', () => {
    let seed = 3;
    const rand = (n: number) => (seed = (seed * 1103515245 + 12345) % 2147483648) % n;
    let segs = base.map((s) => ({ ...s }));
    for (let i = 0; i < 500; i++) {
      const op = rand(3);
      if (op === 0) segs = splitAt(segs, rand(400));
      else if (op === 1 && segs.length > 1) segs = mergeWithNext(segs, rand(segs.length - 1));
      else if (segs.length > 1) segs = moveCut(segs, 1 + rand(segs.length - 1), rand(400));
      expect(coversExactly(segs, 400)).toBe(true);
    }
  });
});

describe('snapping cuts to stillness', () => {
  // Still at 90 and at 262 (motion 0), busy elsewhere; a second still frame at 110 as far from 100 as 90.
  const motion = Array.from({ length: 400 }, (_, f) => (f === 90 || f === 110 || f === 262 ? 0 : 1 + (f % 7)));
  it('moves each cut to the stillest frame within reach, the earlier of two as near', () => {
    const snapped = snapCutsToStillness(base, motion, 15);
    expect(snapped.map((s) => s.start)).toEqual([0, 90, 262]);
    expect(coversExactly(snapped, 400)).toBe(true);
    expect(snapped.map((s) => s.cluster)).toEqual([0, 1, 2]);
  });
  it('stays within reach, and keeps a cut where nothing within reach is stiller', () => {
    // Motion 1 + f % 7: the least within 5 frames is 1, at 98 (of 100) and at 252 (of 250; 245 is farther).
    expect(snapCutsToStillness(base, motion, 5).map((s) => s.start)).toEqual([0, 98, 252]);
    expect(snapCutsToStillness(base, new Array(400).fill(2), 30)).toEqual(base);
  });
  it('never empties a segment, whatever the reach', () => {
    const short = [
      { start: 0, end: 3, cluster: 0 },
      { start: 3, end: 5, cluster: 1 },
      { start: 5, end: 10, cluster: 0 },
    ];
    const snapped = snapCutsToStillness(short, [5, 0, 5, 5, 5, 5, 5, 5, 0, 5], 100);
    expect(coversExactly(snapped, 10)).toBe(true);
    expect(snapped.map((s) => s.start)).toEqual([0, 1, 8]);
  });
});

describe('clusters and names', () => {
  it('reassigns a segment to another cluster', () => {
    expect(setCluster(base, 1, 2)[1].cluster).toBe(2);
    expect(setCluster(base, 1, 5)).toEqual([base[0], { ...base[1], cluster: 5 }, base[2]]);
  });

  // #17: reassigning to the neighbour's cluster kept the cut between them.
  it('joins neighbours of one cluster when a segment is reassigned', () => {
    expect(setCluster(base, 1, 0)).toEqual([
      { start: 0, end: 250, cluster: 0 },
      { start: 250, end: 400, cluster: 2 },
    ]);
    const sandwich = [...base, { start: 400, end: 500, cluster: 0 }];
    expect(setCluster(sandwich, 2, 0)).toEqual([
      { start: 0, end: 100, cluster: 0 },
      { start: 100, end: 250, cluster: 1 },
      { start: 250, end: 500, cluster: 0 },
    ]);
    const between = [
      { start: 0, end: 10, cluster: 0 },
      { start: 10, end: 20, cluster: 1 },
      { start: 20, end: 30, cluster: 0 },
    ];
    expect(setCluster(between, 1, 0)).toEqual([{ start: 0, end: 30, cluster: 0 }]);
    expect(coversExactly(setCluster(between, 1, 0), 30)).toBe(true);
  });

  it('compacts cluster ids after merges and carries the names', () => {
    const merged = mergeWithNext(base, 0); // cluster 0 disappears
    const compact = compactClusters(merged, ['walk', 'jump', 'kick']);
    expect(compact.segments.map((s) => s.cluster)).toEqual([0, 1]);
    expect(compact.names).toEqual(['jump', 'kick']);
  });

  it('names clusters after their matched truth labels, once each', () => {
    expect(defaultClusterNames(3, [1, -1, 1], ['walk', 'jump'])).toEqual(['jump', 'cluster 2', 'cluster 3']);
    expect(defaultClusterNames(2)).toEqual(['cluster 1', 'cluster 2']);
  });

  it('#27: a name once shown stays with its cluster when an edit changes the match to the truth', () => {
    const labels = ['JumpJack', 'Jog', 'Walk'];
    const scored = (clusterToLabel: number[]) => ({ final: { cluster_to_label: clusterToLabel, labels } as unknown as Scores });
    const segments = [
      { start: 0, end: 100, cluster: 0 },
      { start: 100, end: 200, cluster: 1 },
      { start: 200, end: 300, cluster: 2 },
    ];
    // Scored once: cluster 0 is shown as JumpJack, 1 as Jog; cluster 2 matches nothing.
    let shown = pinMatchedNames([], 3, [0, 1, -1], labels);
    expect(shown).toEqual(['JumpJack', 'Jog', '']);
    let entry = { segments, names: [], shownNames: shown, scores: scored([0, 1, -1]) } as unknown as MotionEntry;
    expect(clusterNames(entry)).toEqual(['JumpJack', 'Jog', 'cluster 3']);
    // A widened segment swaps the match of clusters 0 and 1, and cluster 2 now matches Walk.
    shown = pinMatchedNames(shown, 3, [1, 0, 2], labels);
    expect(shown).toEqual(['JumpJack', 'Jog', 'Walk']);
    entry = { ...entry, shownNames: shown, scores: scored([1, 0, 2]) } as MotionEntry;
    expect(clusterNames(entry)).toEqual(['JumpJack', 'Jog', 'Walk']);
    // A cluster made by hand takes a label no other cluster shows, never a shown one.
    const more = { ...entry, segments: [...segments, { start: 300, end: 400, cluster: 3 }], scores: scored([1, 0, -1, 2]) } as MotionEntry;
    expect(clusterNames(more)).toEqual(['JumpJack', 'Jog', 'Walk', 'cluster 4']);
    // The user's own name wins.
    expect(clusterNames({ ...entry, names: ['', 'run'] } as MotionEntry)).toEqual(['JumpJack', 'run', 'Walk']);
  });
});

describe('undo and redo', () => {
  const engine: EditSnapshot = { segments: base, names: [], edited: false };
  // Applies an edit to `state`, recording it as the studio does.
  function apply(history: EditHistory, state: EditSnapshot, next: EditSnapshot) {
    return { history: historyAfterEdit(history, state, next), state: next };
  }

  it('undoes and redoes a sequence of edits in order', () => {
    const moved: EditSnapshot = { segments: moveCut(base, 1, 130), names: [], edited: true };
    const renamed: EditSnapshot = { ...moved, names: ['walk'] };
    let s = apply(emptyHistory(), engine, moved);
    s = apply(s.history, s.state, renamed);
    const once = undoEdit(s.history, s.state)!;
    expect(once.snapshot).toEqual(moved);
    const twice = undoEdit(once.history, once.snapshot)!;
    expect(twice.snapshot).toEqual(engine);
    expect(undoEdit(twice.history, twice.snapshot)).toBeNull();
    const again = redoEdit(twice.history, twice.snapshot)!;
    expect(again.snapshot).toEqual(moved);
    expect(redoEdit(again.history, again.snapshot)!.snapshot).toEqual(renamed);
  });

  it('a new edit after an undo drops the redo steps', () => {
    const moved: EditSnapshot = { segments: moveCut(base, 1, 130), names: [], edited: true };
    const split: EditSnapshot = { segments: splitAt(base, 300), names: [], edited: true };
    const s = apply(emptyHistory(), engine, moved);
    const back = undoEdit(s.history, s.state)!;
    expect(back.history.future).toHaveLength(1);
    const other = historyAfterEdit(back.history, back.snapshot, split);
    expect(other.future).toHaveLength(0);
    expect(redoEdit(other, split)).toBeNull();
    expect(undoEdit(other, split)!.snapshot).toEqual(engine);
  });

  it('an edit that changes nothing is not an undo step', () => {
    const same: EditSnapshot = { segments: base.map((s) => ({ ...s })), names: [], edited: false };
    expect(historyAfterEdit(emptyHistory(), engine, same).past).toHaveLength(0);
    const flagged = historyAfterEdit(emptyHistory(), engine, { ...same, edited: true });
    expect(flagged.past).toHaveLength(1);
  });

  it('keeps at most MAX_UNDO_STEPS steps, dropping the oldest', () => {
    let history = emptyHistory();
    let state = engine;
    for (let i = 1; i <= MAX_UNDO_STEPS + 5; i++) {
      const next: EditSnapshot = { segments: moveCut(base, 1, 100 + (i % 140)), names: [String(i)], edited: true };
      history = historyAfterEdit(history, state, next);
      state = next;
    }
    expect(history.past).toHaveLength(MAX_UNDO_STEPS);
    expect(history.past[0].names).toEqual(['5']);
  });
});
