// The status line of a take (app/store.ts statusText): what the run made, a take left whole, and
// the paper's comparison when there is one.
import { describe, expect, it } from 'vitest';

import { statusText, type MotionEntry } from '../../web/src/app/store';
import type { Scores } from '../../web/src/core/types';

function entry(clusters: number[], patch: Partial<MotionEntry> = {}, params: Record<string, unknown> = {}): MotionEntry {
  const segments = clusters.map((cluster, i) => ({ start: i * 10, end: (i + 1) * 10, cluster }));
  return {
    motion: { name: 'take.bvh', info: { frames: segments.length * 10 } },
    result: { timings_ms: { total: 1200 }, params: { method: 'motionseg', without: '', ...params } },
    segments,
    edited: false,
    paper: null,
    scores: null,
    ...patch,
  } as unknown as MotionEntry;
}

describe('the status line', () => {
  it('says what the run made and how long it took', () => {
    expect(statusText(entry([0, 1, 0]))).toBe('3 segments, 2 clusters, 1.2 s');
    expect(statusText(entry([0, 1], { edited: true }))).toBe('2 segments, 2 clusters, 1.2 s (edited)');
  });
  it('says when nothing was cut, and what to try when an addition was left out', () => {
    expect(statusText(entry([0]))).toBe('1 segment, 1 cluster, 1.2 s (nothing was cut)');
    expect(statusText(entry([0], {}, { without: 'context' }))).toBe(
      '1 segment, 1 cluster, 1.2 s, without context (nothing was cut: try it with every addition)',
    );
  });
  it('names the paper comparison, scored when there is a truth', () => {
    const paper = [
      { start: 0, end: 15, cluster: 0 },
      { start: 15, end: 20, cluster: 1 },
    ];
    expect(statusText(entry([0, 1], { paper }))).toBe('2 segments, 2 clusters, 1.2 s; the paper as published: 2 clusters');
    const scores = { paper: { accuracy: 0.4567 } as Scores } as MotionEntry['scores'];
    expect(statusText(entry([0, 1], { paper, scores }))).toBe(
      '2 segments, 2 clusters, 1.2 s; the paper as published: 2 clusters, 45.7 % accurate',
    );
  });
});
