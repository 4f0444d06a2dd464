// The behaviour library's layout in the studio (app/library.ts): a take of the library as named
// segments, its timeline tier in the library's colours, and a behaviour's stretches in every take.
import { describe, expect, test } from 'vitest';

import { libraryTakeIndex, libraryTier, namedFromLibrary, segmentsOfBehaviour, UNKNOWN_COLOUR } from '../../web/src/app/library';
import type { LibrarySummary } from '../../web/src/core/types';

const summary: LibrarySummary = {
  threshold: 1.2,
  nearest_ratio: 0.6,
  loose_ratio: 0.8,
  loose_distance: 2.5,
  takes: [
    { name: 'a.bvh', frames: 30, fps: 10 },
    { name: 'b.bvh', frames: 20, fps: 10 },
  ],
  behaviours: [
    { id: 0, name: 'walk', label: 'walk', colour: '#0072b2', segments: 2, takes: 2, seconds: 2 },
    { id: 1, name: null, label: 'behaviour 2', colour: '#e69f00', segments: 2, takes: 1, seconds: 2 },
  ],
};
// Take a: walk 0-10, behaviour 2 10-20 and 20-30 (two segments of it, one behaviour); take b: walk.
const text = JSON.stringify({
  segments: [
    { take: 0, start: 10, end: 20, behaviour: 1 },
    { take: 0, start: 0, end: 10, behaviour: 0 },
    { take: 1, start: 0, end: 20, behaviour: 0 },
    { take: 0, start: 20, end: 30, behaviour: 1 },
  ],
});

describe('library in the studio', () => {
  test('a take of the library is its stretches in order, neighbours of one behaviour joined', () => {
    expect(libraryTakeIndex(summary, 'b.bvh')).toBe(1);
    expect(libraryTakeIndex(summary, 'c.bvh')).toBe(-1);
    const named = namedFromLibrary(text, summary, 0);
    expect(named.map((n) => [n.start, n.end, n.behaviour, n.label])).toEqual([
      [0, 10, 0, 'walk'],
      [10, 30, 1, 'behaviour 2'],
    ]);
  });

  test('the tier is in the library colours, unknown in grey after them', () => {
    const tier = libraryTier(
      [
        { start: 0, end: 5, behaviour: 1, label: 'behaviour 2', nearest: 1, distance: 0.5, ratio: 0.4 },
        { start: 5, end: 9, behaviour: null, label: 'unknown', nearest: 0, distance: 3, ratio: 0.95 },
      ],
      summary,
    );
    expect(tier.segments).toEqual([
      { start: 0, end: 5, cluster: 1 },
      { start: 5, end: 9, cluster: 2 },
    ]);
    expect(tier.colours).toEqual(['#0072b2', '#e69f00', UNKNOWN_COLOUR]);
    expect(tier.names[2]).toBe('unknown');
  });

  test("a behaviour's stretches in every take, with their seconds", () => {
    const takes = [
      { motionId: 1, name: 'a.bvh', fps: 10, named: namedFromLibrary(text, summary, 0) },
      { motionId: 2, name: 'b.bvh', fps: 10, named: namedFromLibrary(text, summary, 1) },
      { motionId: 3, name: 'c.bvh', fps: 10, named: null },
    ];
    expect(segmentsOfBehaviour(takes, 0)).toEqual([
      { motionId: 1, name: 'a.bvh', start: 0, end: 10, seconds: 1 },
      { motionId: 2, name: 'b.bvh', start: 0, end: 20, seconds: 2 },
    ]);
    expect(segmentsOfBehaviour(takes, 1)).toHaveLength(1);
  });
});
