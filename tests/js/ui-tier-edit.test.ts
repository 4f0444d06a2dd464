// Hand edits of a labelled tier (app/tier-edit.ts): the result's rules on stretches that may
// leave gaps.
import { describe, expect, it } from 'vitest';

import {
  mergeStretchWithNext,
  moveStretchStart,
  noteOf,
  notesTierIndex,
  relabelStretch,
  splitStretch,
  stretchIndexAt,
  stretchesFromResult,
  withNote,
} from '../../web/src/app/tier-edit';

// walk 0-10, jump 10-20, a gap 20-25, walk 25-40.
const tier = [
  { start: 0, end: 10, label: 'walk' },
  { start: 10, end: 20, label: 'jump' },
  { start: 25, end: 40, label: 'walk' },
];
const spans = (t: { start: number; end: number; label: string }[]) => t.map((s) => `${s.start}-${s.end} ${s.label}`);

describe('a labelled tier edited by hand', () => {
  it('a cut between touching stretches moves both; after a gap, the start alone', () => {
    expect(spans(moveStretchStart(tier, 1, 6))).toEqual(['0-6 walk', '6-20 jump', '25-40 walk']);
    expect(spans(moveStretchStart(tier, 2, 22))).toEqual(['0-10 walk', '10-20 jump', '22-40 walk']);
    // Kept clear of the neighbours, each at least minLength long.
    expect(spans(moveStretchStart(tier, 1, -5, 2))).toEqual(['0-2 walk', '2-20 jump', '25-40 walk']);
    expect(spans(moveStretchStart(tier, 2, 10))).toEqual(['0-10 walk', '10-20 jump', '20-40 walk']);
    expect(spans(moveStretchStart(tier, 2, 50, 3))).toEqual(['0-10 walk', '10-20 jump', '37-40 walk']);
  });
  it('splits the stretch under a frame, merges one with the next over a gap, names one', () => {
    expect(stretchIndexAt(tier, 22)).toBe(-1);
    expect(spans(splitStretch(tier, 30))).toEqual(['0-10 walk', '10-20 jump', '25-30 walk', '30-40 walk']);
    expect(spans(splitStretch(tier, 22))).toEqual(spans(tier)); // a gap: nothing to split
    expect(spans(splitStretch(tier, 10))).toEqual(spans(tier)); // a stretch's own start
    expect(spans(mergeStretchWithNext(tier, 1))).toEqual(['0-10 walk', '10-40 jump']);
    expect(spans(relabelStretch(tier, 1, '  hop '))).toEqual(['0-10 walk', '10-20 hop', '25-40 walk']);
    expect(spans(relabelStretch(tier, 1, ' '))).toEqual(spans(tier));
  });
  it('starts from the result with its names', () => {
    expect(
      spans(
        stretchesFromResult(
          [
            { start: 0, end: 5, cluster: 1 },
            { start: 5, end: 9, cluster: 0 },
          ],
          ['walk', ''],
        ),
      ),
    ).toEqual(['0-5 cluster 2', '5-9 walk']);
  });
});

describe('notes on segments', () => {
  it('a note is the Notes stretch over exactly the segment; a new one replaces what overlapped it', () => {
    const notes = withNote([], { start: 10, end: 20 }, ' check the hop ');
    expect(notes).toEqual([{ start: 10, end: 20, label: 'check the hop' }]);
    expect(noteOf(notes, { start: 10, end: 20 })).toBe('check the hop');
    expect(noteOf(notes, { start: 10, end: 21 })).toBe('');
    const both = withNote(notes, { start: 0, end: 10 }, 'first');
    expect(both.map((n) => n.start)).toEqual([0, 10]);
    // A segment moved over both: its note replaces them; an empty one removes it.
    expect(withNote(both, { start: 5, end: 15 }, 'merged')).toEqual([{ start: 5, end: 15, label: 'merged' }]);
    expect(withNote(both, { start: 10, end: 20 }, '  ')).toEqual([{ start: 0, end: 10, label: 'first' }]);
    expect(
      notesTierIndex([
        { name: 'Notes', source: 'elan.eaf' },
        { name: 'Notes', source: 'studio' },
      ]),
    ).toBe(1);
  });
});
