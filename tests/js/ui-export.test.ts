import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import {
  csvSafeLabel,
  distinctLabels,
  exportFileName,
  parseSegmentsJson,
  segmentsToCsv,
  segmentsToJson,
  truthAsSegments,
  truthToCsv,
} from '../../web/src/app/export-format';
import { FakeClient } from './fake-client';

const doc = {
  motion: '86_01.amc',
  frames: 400,
  fps: 120,
  segments: [
    { start: 0, end: 100, cluster: 0 },
    { start: 100, end: 250, cluster: 1 },
    { start: 250, end: 400, cluster: 0 },
  ],
  names: ['walk', 'jump, high'],
};

describe('CSV export', () => {
  it('writes 1-based inclusive frames and seconds', () => {
    const lines = segmentsToCsv(doc).trim().split('\n');
    expect(lines[0]).toBe('start_frame,end_frame,label,start_s,end_s');
    expect(lines[1]).toBe('1,100,walk,0,0.833333');
    expect(lines[2]).toBe('101,250,jump high,0.833333,2.083333');
    expect(lines[3]).toBe('251,400,walk,2.083333,3.333333');
  });

  it('re-imports through parseLabels as the same segments', async () => {
    const truth = await new FakeClient().parseLabels(segmentsToCsv(doc), 'export.csv');
    expect(truth.map((t) => [t.start, t.end])).toEqual(doc.segments.map((s) => [s.start, s.end]));
    expect(truth.map((t) => t.label)).toEqual(['walk', 'jump high', 'walk']);
    // Label order of first appearance gives back the cluster ids.
    expect(truthAsSegments(truth)).toEqual(doc.segments);
  });

  it('keeps labels parseable', () => {
    expect(csvSafeLabel('a,"b"\nc')).toBe('a b c');
    expect(csvSafeLabel(' , ')).toBe('unnamed');
  });
});

describe('JSON export', () => {
  it('writes 0-based, end-exclusive frames and seconds', () => {
    const body = JSON.parse(segmentsToJson(doc));
    expect(body.frames).toBe(400);
    expect(body.segments[1]).toEqual({ start: 100, end: 250, cluster: 1, label: 'jump, high', start_s: 0.833333, end_s: 2.083333 });
  });

  it('round-trips as a ground truth', () => {
    const truth = parseSegmentsJson(segmentsToJson(doc), 'export.json');
    expect(truth).toEqual([
      { start: 0, end: 100, label: 'walk' },
      { start: 100, end: 250, label: 'jump, high' },
      { start: 250, end: 400, label: 'walk' },
    ]);
    expect(distinctLabels(truth)).toEqual(['walk', 'jump, high']);
  });

  it('reports bad files with file and line', () => {
    expect(() => parseSegmentsJson('{"segments": [', 'bad.json')).toThrow(/^bad\.json:\d+: not valid JSON/);
    expect(() => parseSegmentsJson('{"x": 1}', 'bad.json')).toThrow('bad.json:1: expected an object with a "segments" array');
    const overlapping = '{"segments": [\n {"start": 0, "end": 10, "label": "a"},\n {"start": 5, "end": 20, "label": "b"}\n]}';
    expect(() => parseSegmentsJson(overlapping, 'o.json')).toThrow(/^o\.json:3: segment 2 starts at 5/);
    expect(() => parseSegmentsJson('{"segments": [\n{"start": 3, "end": 3, "label": "a"}]}', 'e.json')).toThrow(/^e\.json:2: segment 1: expected 0 <= start < end/);
    expect(() => parseSegmentsJson('{"segments": []}', 'z.json')).toThrow(/empty/);
  });
});

describe('truth as CSV for evaluate()', () => {
  it('writes what parseLabels reads back', async () => {
    const truth = [
      { start: 0, end: 50, label: 'a' },
      { start: 50, end: 90, label: 'b' },
    ];
    expect(await new FakeClient().parseLabels(truthToCsv(truth), 't.csv')).toEqual(truth);
  });

  it('names download files after the motion', () => {
    expect(exportFileName('86_01.amc', '-segments.csv')).toBe('86_01-segments.csv');
    expect(exportFileName('my take (2).bvh', '.json')).toBe('my_take_2_.json');
  });
});

// The same round trip through the real engine: the studio's CSV must be what the C++ label
// parser reads, and scoring a result against its own export must be perfect.
const wasmPath = fileURLToPath(new URL('../../web/generated/motionseg_core.wasm', import.meta.url));
describe.skipIf(!existsSync(wasmPath))('CSV export through the WASM engine (needs web/generated, made by scripts/build.sh)', () => {
  it('parseLabels reads the export back and evaluate() scores it 100 %', async () => {
    const { loadModule } = await import('../../web/src/core/module');
    const { createDirectClient } = await import('../../web/src/core/client');
    const client = createDirectClient(await loadModule());
    try {
      const sample = await client.synth(1);
      const motion = await client.loadMotion([{ name: 'sample.bvh', data: sample.bvh }]);
      const result = await client.segment(motion.id, {});
      const names = result.segments.map((_, c) => `behaviour ${c}`);
      const csv = segmentsToCsv({ motion: 'sample.bvh', frames: result.frames, fps: result.fps, segments: result.segments, names });
      const truth = await client.parseLabels(csv, 'export.csv');
      expect(truth.map((t) => [t.start, t.end])).toEqual(result.segments.map((s) => [s.start, s.end]));
      expect(truthAsSegments(truth).map((s) => s.cluster)).toEqual(
        // Clusters renumbered by first appearance, as the labels come back.
        (() => {
          const order = new Map<number, number>();
          return result.segments.map((s) => (order.has(s.cluster) ? order.get(s.cluster)! : (order.set(s.cluster, order.size), order.size - 1)));
        })(),
      );
      const scores = await client.evaluate(result.segments, csv, 'export.csv', result.frames, result.fps);
      expect(scores.accuracy).toBe(1);
      expect(scores.precision).toBe(1);
      expect(scores.recall).toBe(1);
      // A JSON export, rewritten as CSV for evaluate(), scores the same.
      const fromJson = parseSegmentsJson(segmentsToJson({ motion: 'sample.bvh', frames: result.frames, fps: result.fps, segments: result.segments, names }), 'export.json');
      const again = await client.evaluate(result.segments, truthToCsv(fromJson), 'export.json', result.frames, result.fps);
      expect(again.accuracy).toBe(1);
    } finally {
      client.dispose();
    }
  });
});
