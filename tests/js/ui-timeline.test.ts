import { describe, expect, it } from 'vitest';
import {
  clampView,
  cutFrames,
  followPlayhead,
  frameAtX,
  frameToX,
  fullView,
  gapsOf,
  hitCut,
  MIN_SPAN,
  nextCut,
  panBy,
  previousCut,
  refinementOf,
  scoredCut,
  segmentIndexAt,
  tickStep,
  ticks,
  tierAt,
  tierLayout,
  trueCutAt,
  xToFrame,
  zoomAt,
} from '../../web/src/app/timeline-model';
import { truthCuts, type MotionEntry } from '../../web/src/app/store';
import { lastAtOrBefore, reducedFrameOf, spaceGroups, weightRank } from '../../web/src/app/teaching-map';

const segments = [
  { start: 0, end: 100, cluster: 0 },
  { start: 100, end: 250, cluster: 1 },
  { start: 250, end: 400, cluster: 0 },
];

describe('view geometry', () => {
  it('maps frames to pixels and back', () => {
    const view = { start: 100, end: 300 };
    expect(frameToX(view, 400, 200)).toBe(200);
    expect(xToFrame(view, 400, 200)).toBe(200);
    expect(frameAtX(view, 400, -50, 400)).toBe(75);
    expect(frameAtX({ start: 0, end: 400 }, 400, -50, 400)).toBe(0);
    expect(frameAtX(view, 1000, 5000, 400)).toBe(399);
  });

  it('zooms around the anchor, keeping it under the same pixel', () => {
    const view = fullView(1000);
    const zoomed = zoomAt(view, 1000, 250, 0.5);
    expect(zoomed.end - zoomed.start).toBe(500);
    expect(frameToX(zoomed, 800, 250)).toBeCloseTo(frameToX(view, 800, 250));
  });

  it('never zooms beyond the motion or below the minimum span', () => {
    expect(zoomAt(fullView(1000), 1000, 500, 4)).toEqual({ start: 0, end: 1000 });
    const tiny = zoomAt(fullView(1000), 1000, 999, 1e-6);
    expect(tiny.end - tiny.start).toBe(MIN_SPAN);
    expect(tiny.end).toBeLessThanOrEqual(1000);
    expect(clampView({ start: NaN, end: NaN }, 50)).toEqual({ start: 0, end: 50 });
  });

  it('pans within bounds', () => {
    const view = { start: 0, end: 100 };
    expect(panBy(view, 1000, 50)).toEqual({ start: 50, end: 150 });
    expect(panBy(view, 1000, -50)).toEqual({ start: 0, end: 100 });
    expect(panBy(view, 1000, 5000)).toEqual({ start: 900, end: 1000 });
  });

  it('follows the playhead by paging when it leaves the view', () => {
    const view = { start: 0, end: 100 };
    expect(followPlayhead(view, 1000, 50)).toBe(view);
    const next = followPlayhead(view, 1000, 120);
    expect(next.end - next.start).toBe(100);
    expect(120).toBeGreaterThanOrEqual(next.start);
    expect(120).toBeLessThan(next.end);
    const back = followPlayhead({ start: 500, end: 600 }, 1000, 10);
    expect(back.start).toBeLessThanOrEqual(10);
    expect(followPlayhead(fullView(1000), 1000, 999)).toEqual(fullView(1000));
  });
});

describe('hit testing and cuts', () => {
  it('lists cuts and finds the segment under a frame', () => {
    expect(cutFrames(segments)).toEqual([100, 250]);
    expect(segmentIndexAt(segments, 0)).toBe(0);
    expect(segmentIndexAt(segments, 99)).toBe(0);
    expect(segmentIndexAt(segments, 100)).toBe(1);
    expect(segmentIndexAt(segments, 399)).toBe(2);
    expect(segmentIndexAt(segments, 400)).toBe(-1);
    expect(segmentIndexAt(segments, -1)).toBe(-1);
  });

  it('finds the frames a truth with gaps leaves unlabelled, and its cuts as the scores count them', () => {
    const truth = [
      { start: 10, end: 100, label: 'walk' },
      { start: 100, end: 200, label: 'run' },
      { start: 240, end: 300, label: 'run' }, // one behaviour, its annotation interrupted
      { start: 320, end: 380, label: 'hop' }, // another behaviour after unlabelled frames
    ];
    expect(gapsOf(truth, 400)).toEqual([
      { start: 0, end: 10 },
      { start: 200, end: 240 },
      { start: 300, end: 320 },
      { start: 380, end: 400 },
    ]);
    expect(gapsOf(segments, 400)).toEqual([]);
    // The truth's cuts are where the scores put them (module.test checks the core's rule on this truth).
    const windows = [100, 310].map((frame) => ({ frame, lo: frame - 60, hi: frame + 60 }));
    expect(truthCuts({ scores: { final: { true_cut_windows: windows } } } as unknown as MotionEntry)).toEqual([100, 310]);
    expect(truthCuts({ truth: { name: 't.csv', segments: truth }, scores: null } as unknown as MotionEntry)).toEqual([]);
  });

  it('picks the nearest cut within the pixel tolerance', () => {
    const view = fullView(400); // 1 px per frame at width 400
    expect(hitCut(segments, view, 400, 103, 5)).toBe(1);
    expect(hitCut(segments, view, 400, 246, 5)).toBe(2);
    expect(hitCut(segments, view, 400, 180, 5)).toBe(-1);
    expect(hitCut(segments, view, 400, 0, 5)).toBe(-1); // the start of the motion is no cut
  });

  it('jumps to the previous and next cut', () => {
    expect(nextCut(segments, 0)).toBe(100);
    expect(nextCut(segments, 100)).toBe(250);
    expect(nextCut(segments, 300)).toBeNull();
    expect(previousCut(segments, 300)).toBe(250);
    expect(previousCut(segments, 250)).toBe(100);
    expect(previousCut(segments, 50)).toBe(0);
  });

  it('stacks tiers and finds the tier under y', () => {
    const boxes = tierLayout(['final', 'initial', 'truth'], 118, 18, 4);
    expect(boxes.map((b) => b.name)).toEqual(['final', 'initial', 'truth']);
    expect(boxes[1].y).toBeGreaterThan(boxes[0].y + boxes[0].height - 1);
    expect(tierAt(boxes, boxes[2].y + 1)?.name).toBe('truth');
    expect(tierAt(boxes, 2)).toBeNull();
  });

  it('chooses readable tick steps', () => {
    const step = tickStep({ start: 0, end: 1200 }, 600, 120, 70);
    expect(step.unit).toBe('s');
    expect((600 / 1200) * step.frames).toBeGreaterThanOrEqual(70);
    expect(ticks({ start: 5, end: 30 }, 10)).toEqual([10, 20, 30]);
    expect(ticks({ start: 0, end: 10 }, 0)).toEqual([]);
  });
});

describe('reduced frames', () => {
  it('maps an original frame to the last reduced frame starting at or before it', () => {
    const starts = [0, 4, 9, 10, 20];
    expect(reducedFrameOf(starts, 0)).toBe(0);
    expect(reducedFrameOf(starts, 3)).toBe(0);
    expect(reducedFrameOf(starts, 4)).toBe(1);
    expect(reducedFrameOf(starts, 9)).toBe(2);
    expect(reducedFrameOf(starts, 19)).toBe(3);
    expect(reducedFrameOf(starts, 500)).toBe(4);
    expect(lastAtOrBefore([], 5)).toBe(-1);
    expect(lastAtOrBefore(new Int32Array([2, 8]), 1)).toBe(0);
  });

  it('ranks a weight in the descending weight curve', () => {
    const sorted = [0.9, 0.5, 0.5, 0.1];
    expect(weightRank(sorted, 0.9)).toBe(0);
    expect(weightRank(sorted, 0.5)).toBe(1);
    expect(weightRank(sorted, 0.1)).toBe(3);
  });

  it('groups the rows of the clustered space by kind', () => {
    const joints = ['lhumerus', 'rfoot'];
    const context = [...joints.map((j) => `${j} centre distance`), ...joints.map((j) => `${j} speed`), 'root speed', 'root vertical speed'];
    expect(spaceGroups(context)).toEqual([
      { label: 'centre distances', first: 0, count: 2 },
      { label: 'joint speeds', first: 2, count: 2 },
      { label: 'root', first: 4, count: 2 },
    ]);
    const features = [
      'lhumerus centre distance',
      'root horizontal speed',
      'root vertical velocity',
      'lhumerus angular velocity x',
      'lhumerus angular velocity y',
    ];
    expect(spaceGroups(features).map((g) => [g.label, g.count])).toEqual([
      ['centre distances', 1],
      ['root', 2],
      ['angular velocities', 2],
    ]);
    // A take of short actions: the body-frame positions after the trunk's uprightness.
    const positions = ['root speed', 'trunk uprightness', 'lwrist forward', 'lwrist sideways', 'lwrist up', 'rfoot up'];
    expect(spaceGroups(positions).map((g) => [g.label, g.count])).toEqual([
      ['root', 1],
      ['trunk uprightness', 1],
      ['body-frame positions', 4],
    ]);
    expect(spaceGroups([])).toEqual([]);
  });
});

describe('cut refinement', () => {
  const aca = [
    { start: 0, end: 90, cluster: 0 },
    { start: 90, end: 250, cluster: 1 },
    { start: 250, end: 400, cluster: 0 },
  ];
  it('says where ACA had put each cut of the result', () => {
    expect(refinementOf(segments, aca, 1)).toEqual({ aca: 90, refined: 100 });
    expect(refinementOf(segments, aca, 2)).toEqual({ aca: 250, refined: 250 });
  });
  it("says nothing for a non-cut or a result that is no longer ACA's", () => {
    expect(refinementOf(segments, aca, 0)).toBeNull();
    expect(refinementOf(segments, aca, 3)).toBeNull();
    expect(refinementOf(segments, aca.slice(0, 2), 1)).toBeNull();
    expect(
      refinementOf(
        segments,
        aca.map((s) => ({ ...s, cluster: 1 - s.cluster })),
        1,
      ),
    ).toBeNull();
  });
});

describe('scored cuts', () => {
  const scores = {
    reported_cuts: [
      { frame: 100, match: 0 },
      { frame: 250, match: -1 },
    ],
    true_cut_windows: [
      { frame: 110, lo: 50, hi: 170 },
      { frame: 300, lo: 240, hi: 360 },
    ],
    true_cut_offsets: [-10, -50],
  };
  it('says which true cut a reported cut found, if any', () => {
    expect(scoredCut(scores, 100)).toEqual({ frame: 100, found: { frame: 110, lo: 50, hi: 170 } });
    expect(scoredCut(scores, 250)).toEqual({ frame: 250, found: null });
    expect(scoredCut(scores, 180)).toBeNull(); // not a scored cut (e.g. scores of older segments)
    expect(scoredCut(null, 100)).toBeNull();
  });
  it('says where a true cut counts and which cut found it', () => {
    expect(trueCutAt(scores, 110)).toEqual({ lo: 50, hi: 170, foundBy: 100, nearest: -10 });
    expect(trueCutAt(scores, 300)).toEqual({ lo: 240, hi: 360, foundBy: null, nearest: -50 });
    expect(trueCutAt({ ...scores, reported_cuts: [], true_cut_offsets: [] }, 300)).toEqual({
      lo: 240,
      hi: 360,
      foundBy: null,
      nearest: null,
    });
    expect(trueCutAt(scores, 250)).toBeNull();
  });
});
