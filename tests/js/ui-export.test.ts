import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { strFromU8, strToU8, unzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import {
  clipRanges,
  clipsKind,
  csvSafeLabel,
  distinctLabels,
  exportFileName,
  parseSegmentsJson,
  segmentsToCsv,
  segmentCommand,
  segmentsToJson,
  truthAsSegments,
  truthToCsv,
} from '../../web/src/app/export-format';
import type { MotionsegModule } from '../../web/src/core/module';
import type { MotionsegClient } from '../../web/src/core/types';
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

describe('the command that makes a segmentation again', () => {
  const defaults = { method: 'motionseg' as const, without: '', k: 5, nmax: 60, clusters: 0 };
  it('names the files and only the parameters that differ from the defaults', () => {
    expect(segmentCommand(['walk.bvh'], defaults, defaults)).toBe('motionseg segment walk.bvh');
    expect(segmentCommand(['86.asf', '86_01.amc'], { ...defaults, nmax: 40, without: 'merges,splices' }, defaults)).toBe(
      'motionseg segment 86_01.amc --asf 86.asf --without merges,splices --nmax 40',
    );
    expect(segmentCommand(['x.bvh'], { ...defaults, method: 'paper' }, defaults)).toBe('motionseg segment x.bvh --method paper');
  });
  it('scores against the labels file with eval when there is one', () => {
    expect(segmentCommand(['86.asf', '86_01.amc'], defaults, defaults, '86_01_zhou.csv')).toBe(
      'motionseg eval 86_01.amc --asf 86.asf --labels 86_01_zhou.csv',
    );
    expect(segmentCommand(['x.bvh'], { ...defaults, method: 'paper' }, defaults, "x's labels.csv")).toBe(
      `motionseg eval x.bvh --labels 'x'\\''s labels.csv' --method paper`,
    );
  });
  it('quotes what a shell would split or expand', () => {
    expect(segmentCommand(["my take's 1.bvh"], defaults, defaults)).toBe(`motionseg segment 'my take'\\''s 1.bvh'`);
    expect(segmentCommand(['$HOME.bvh'], defaults, defaults)).toBe(`motionseg segment '$HOME.bvh'`);
    expect(segmentCommand(['-take.bvh'], defaults, defaults)).toBe('motionseg segment ./-take.bvh');
  });
});

describe('JSON export', () => {
  it('writes 0-based, end-exclusive frames and seconds', () => {
    const body = JSON.parse(segmentsToJson(doc));
    expect(body.frames).toBe(400);
    expect(body.segments[1]).toEqual({ start: 100, end: 250, cluster: 1, label: 'jump, high', start_s: 0.833333, end_s: 2.083333 });
  });

  it('says how the segments were made and how they scored, when it knows', () => {
    expect(JSON.parse(segmentsToJson(doc))).not.toHaveProperty('made_by');
    const scores = (accuracy: number) => ({
      accuracy,
      tolerant_accuracy: accuracy,
      precision: 0.5,
      recall: 1,
      k: 2,
      k_true: 2,
      cuts: 2,
      true_cuts: 1,
      correct_cuts: 1,
      median_cut_error_s: 0.25,
      cluster_to_label: [0, 1],
      labels: ['walk', 'jump'],
      reported_cuts: [],
      true_cut_windows: [],
      true_cut_offsets: [30],
    });
    const body = JSON.parse(
      segmentsToJson({
        ...doc,
        madeBy: { command: 'motionseg segment 86_01.amc --asf 86.asf', params: { k: 5, nmax: 60 }, edited: true },
        scores: { truth: 'zhou.csv', stages: { initial: scores(0.5), aca: undefined, final: scores(0.9) } },
      }),
    );
    expect(body.made_by).toEqual({ command: 'motionseg segment 86_01.amc --asf 86.asf', params: { k: 5, nmax: 60 }, edited_by_hand: true });
    expect(Object.keys(body.scores)).toEqual(['truth', 'initial', 'final']); // a stage not run is left out
    expect(body.scores.final).toEqual({
      accuracy: 0.9,
      tolerant_accuracy: 0.9,
      precision: 0.5,
      recall: 1,
      k: 2,
      k_true: 2,
      cuts: 2,
      true_cuts: 1,
      correct_cuts: 1,
      median_cut_error_s: 0.25,
    });
    // Still a segments file: it reads back as a ground truth.
    expect(parseSegmentsJson(JSON.stringify(body), 'x.json')).toHaveLength(3);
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
    expect(() => parseSegmentsJson('{"segments": [\n{"start": 3, "end": 3, "label": "a"}]}', 'e.json')).toThrow(
      /^e\.json:2: segment 1: expected 0 <= start < end/,
    );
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

  it('#27: every kind of clips zip has a name of its own, on a BVH take and on an AMC take', () => {
    for (const format of ['bvh', 'asf/amc']) {
      const names = [false, true].flatMap((inPlace) => [false, true].map((keepFormat) => clipsKind(format, { inPlace, keepFormat })));
      expect(new Set(names).size).toBe(4);
    }
    expect(clipsKind('bvh', { inPlace: false, keepFormat: false })).toBe('bvh');
    expect(clipsKind('bvh', { inPlace: false, keepFormat: true })).toBe('bvh-own');
    expect(clipsKind('bvh', { inPlace: true, keepFormat: true })).toBe('bvh-own-in-place');
    expect(clipsKind('asf/amc', { inPlace: false, keepFormat: true })).toBe('amc');
    expect(clipsKind('asf/amc', { inPlace: true, keepFormat: false })).toBe('bvh-in-place');
  });
});

// The same round trip through the real engine: the studio's CSV must be what the C++ label
// parser reads, and scoring a result against its own export must be perfect.
describe('clips', () => {
  it('cuts one clip per segment, labelled with its cluster name', () => {
    expect(clipRanges(doc)).toEqual([
      { start: 0, end: 100, label: 'walk' },
      { start: 100, end: 250, label: 'jump high' },
      { start: 250, end: 400, label: 'walk' },
    ]);
    expect(clipRanges({ ...doc, names: [] })[1].label).toBe('cluster 2');
  });
});

const wasmPath = fileURLToPath(new URL('../../web/generated/motionseg_core.wasm', import.meta.url));
// As wasm-support.ts says where the data is (not imported: it loads the module, which may not be built).
const dataPath = (relative: string) =>
  `${process.env.MOTIONSEG_DATA ?? fileURLToPath(new URL('../../../shared/data', import.meta.url))}/${relative}`;

/**
 * Runs `run` with a direct client on a fresh WASM module, disposed afterwards; imported when
 * called, so that the file loads where web/generated has not been built.
 */
async function withWasmClient(run: (client: MotionsegClient, module: MotionsegModule) => Promise<void>): Promise<void> {
  const { loadModule } = await import('../../web/src/core/module');
  const { createDirectClient } = await import('../../web/src/core/client');
  const module = await loadModule();
  const client = createDirectClient(module);
  try {
    await run(client, module);
  } finally {
    client.dispose();
  }
}

describe.skipIf(!existsSync(wasmPath))('CSV export through the WASM engine (needs web/generated, made by scripts/build.sh)', () => {
  it('parseLabels reads the export back and evaluate() scores it 100 %', async () => {
    await withWasmClient(async (client) => {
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
          return result.segments.map((s) =>
            order.has(s.cluster) ? order.get(s.cluster)! : (order.set(s.cluster, order.size), order.size - 1),
          );
        })(),
      );
      const scores = await client.evaluate(result.segments, csv, 'export.csv', result.frames, result.fps);
      expect(scores.accuracy).toBe(1);
      expect(scores.precision).toBe(1);
      expect(scores.recall).toBe(1);
      // A JSON export, rewritten as CSV for evaluate(), scores the same.
      const fromJson = parseSegmentsJson(
        segmentsToJson({ motion: 'sample.bvh', frames: result.frames, fps: result.fps, segments: result.segments, names }),
        'export.json',
      );
      const again = await client.evaluate(result.segments, truthToCsv(fromJson), 'export.json', result.frames, result.fps);
      expect(again.accuracy).toBe(1);
    });
  });
});

const asBvh = { inPlace: false, keepFormat: false };
const ownFormat = { inPlace: false, keepFormat: true };

describe.skipIf(!existsSync(wasmPath))('clips through the WASM engine (needs web/generated, made by scripts/build.sh)', () => {
  it('cuts the take into BVH files that load back with the right frames, names and placement', async () => {
    await withWasmClient(async (client, module) => {
      const sample = await client.synth(1);
      const motion = await client.loadMotion([{ name: 'sample.bvh', data: sample.bvh }]);
      const truth = await client.parseLabels(sample.labels, 'sample.csv');
      const ranges = truth.map((t) => ({ start: t.start, end: t.end, label: t.label }));
      const files = await client.clips(motion.id, ranges, asBvh);
      expect(files.map((f) => f.name)).toEqual(ranges.map((r, i) => `sample_${String(i + 1).padStart(2, '0')}_${r.label}.bvh`));
      const take = module.loadMotion([{ name: 'sample.bvh', data: sample.bvh }]);
      const third = module.loadMotion([{ name: files[2].name, data: files[2].data }]);
      try {
        expect(third.frameCount).toBe(ranges[2].end - ranges[2].start);
        // Not in place: the clip's first frame is the take's frame, joint for joint.
        const a = third.positions(0).joints,
          b = take.positions(ranges[2].start).joints;
        for (let j = 0; j < a.length; j++) for (let k = 0; k < 3; k++) expect(a[j].position[k]).toBeCloseTo(b[j].position[k], 2);
      } finally {
        third.dispose();
        take.dispose();
      }
      // In place, one clip: its root starts on the ground origin, at the take's height.
      const [placed] = await client.clips(motion.id, ranges, { inPlace: true, keepFormat: false }, 2);
      expect(placed.name).toBe(files[2].name);
      const clip = module.loadMotion([{ name: placed.name, data: placed.data }]);
      try {
        const root = clip.positions(0).joints[0].position;
        expect(Math.abs(root[0]) + Math.abs(root[2])).toBeLessThan(1e-3);
      } finally {
        clip.dispose();
      }
      // Bad ranges are the engine's errors, and the motion stays usable.
      await expect(client.clips(motion.id, [{ start: 10, end: 5, label: 'x' }], asBvh)).rejects.toThrow(
        /sample\.bvh:0: a clip must be a non-empty range of frames \[start, end\) within \[0, 3600\), got \[10, 5\)/,
      );
      expect(await client.clips(motion.id, ranges.slice(0, 1), asBvh)).toHaveLength(1);

      // The zip the worker makes: the same files, deflated, plus the extra ones.
      const index = { name: 'sample-segments.csv', text: 'start_frame,end_frame,label\n1,10,d\u00e9p\u00f4t\n' };
      const zip = await client.clipsZip(motion.id, ranges, asBvh, [index]);
      expect([...zip.subarray(0, 4)]).toEqual([0x50, 0x4b, 0x03, 0x04]); // "PK\3\4"
      const total = files.reduce((n, f) => n + f.data.length, 0);
      expect(zip.length).toBeLessThan(total / 2); // deflated
      const back = unzipSync(zip);
      expect(Object.keys(back)).toEqual([...files.map((f) => f.name), index.name]);
      for (const f of files) expect(back[f.name]).toEqual(f.data);
      expect(strFromU8(back[index.name])).toBe(index.text);
    });
  });
  it("keeps the format: the clips are the take's own lines, byte for byte, read back to its frames", async () => {
    await withWasmClient(async (client, module) => {
      // A joint name in Latin-1 (0xE9) and CRLF line breaks: both reach the clip untouched.
      const take = strToU8(
        'HIERARCHY\r\nROOT h\u00e9ps\r\n{\r\n OFFSET 0 0 0\r\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n' +
          ' End Site\r\n {\r\n  OFFSET 0 1 0\r\n }\r\n}\r\nMOTION\r\nFrames: 3\r\nFrame Time: 0.0333333\r\n' +
          '0 0 0 0 0 0\r\n1.0000001 2 3 4 5 6\r\n2 0 0 0 0 0\r\n',
        true, // Latin-1: one byte per character
      );
      const motion = await client.loadMotion([{ name: 'latin.bvh', data: take }]);
      const [clip] = await client.clips(
        motion.id,
        [
          { start: 0, end: 1, label: 'a' },
          { start: 1, end: 3, label: 'b' },
        ],
        ownFormat,
        1,
      );
      expect(clip.name).toBe('latin_02_b.bvh');
      expect(strFromU8(clip.data, true)).toBe(
        'HIERARCHY\r\nROOT h\u00e9ps\r\n{\r\n OFFSET 0 0 0\r\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n' +
          ' End Site\r\n {\r\n  OFFSET 0 1 0\r\n }\r\n}\r\nMOTION\r\nFrames: 2\r\nFrame Time: 0.0333333\r\n' +
          '1.0000001 2 3 4 5 6\r\n2 0 0 0 0 0\r\n',
      );
      // The sample: every clip reads back to exactly the take's joint positions.
      const sample = await client.synth(1);
      const held = await client.loadMotion([{ name: 'sample.bvh', data: sample.bvh }]);
      const truth = await client.parseLabels(sample.labels, 'sample.csv');
      const ranges = truth.map((t) => ({ start: t.start, end: t.end, label: t.label }));
      const files = await client.clips(held.id, ranges, ownFormat);
      const whole = module.loadMotion([{ name: 'sample.bvh', data: sample.bvh }]);
      try {
        for (const [i, f] of files.entries()) {
          const back = module.loadMotion([{ name: f.name, data: f.data }]);
          try {
            expect(back.frameCount).toBe(ranges[i].end - ranges[i].start);
            for (const frame of [0, back.frameCount - 1])
              expect(back.positions(frame).joints).toEqual(whole.positions(ranges[i].start + frame).joints);
          } finally {
            back.dispose();
          }
        }
      } finally {
        whole.dispose();
      }
      // In place in the own format: only the root's values change; the clip starts at the origin.
      const [placed] = await client.clips(held.id, ranges, { inPlace: true, keepFormat: true }, 2);
      const placedClip = module.loadMotion([{ name: placed.name, data: placed.data }]);
      try {
        const root = placedClip.positions(0).joints[0].position;
        expect(Math.abs(root[0]) + Math.abs(root[2])).toBeLessThan(1e-5);
        const lines = strFromU8(placed.data).split('\n');
        const own = strFromU8(files[2].data).split('\n');
        const frame = lines.findIndex((l) => l.startsWith('Frame Time:')) + 1;
        expect(lines[frame].split(' ').slice(6)).toEqual(own[frame].split(' ').slice(6));
      } finally {
        placedClip.dispose();
      }
    });
  });

  it.skipIf(!existsSync(dataPath('cmu86_zhou_aca/86_01.amc')))(
    'keeps the format of an AMC take: AMC clips, and its ASF in the zip',
    async () => {
      await withWasmClient(async (client, module) => {
        const asf = readFileSync(dataPath('cmu86_zhou_aca/86.asf'));
        const amc = readFileSync(dataPath('cmu86_zhou_aca/86_01.amc'));
        const motion = await client.loadMotion([
          { name: '86.asf', data: asf },
          { name: '86_01.amc', data: amc },
        ]);
        const ranges = [
          { start: 0, end: 1184, label: 'walk' },
          { start: 1184, end: 4579, label: 'the rest' },
        ];
        const zip = unzipSync(await client.clipsZip(motion.id, ranges, ownFormat, []));
        expect(Object.keys(zip)).toEqual(['86_01_01_walk.amc', '86_01_02_the_rest.amc', '86.asf']);
        expect(zip['86.asf']).toEqual(new Uint8Array(asf));
        // Frame 1185 of the take is frame 1 of the second clip, its lines as written.
        const text = strFromU8(amc, true),
          clip = strFromU8(zip['86_01_02_the_rest.amc'], true);
        const lines = (t: string, from: string, to: string) => t.slice(t.indexOf(from) + from.length, t.indexOf(to));
        expect(lines(clip, '\r\n1\r\n', '\r\n2\r\n')).toBe(lines(text, '\r\n1185\r\n', '\r\n1186\r\n'));
        const back = module.loadMotion([
          { name: '86.asf', data: asf },
          { name: '86_01_02_the_rest.amc', data: zip['86_01_02_the_rest.amc'] },
        ]);
        const take = module.loadMotion([
          { name: '86.asf', data: asf },
          { name: '86_01.amc', data: amc },
        ]);
        try {
          expect(back.frameCount).toBe(4579 - 1184);
          expect(back.positions(100).joints).toEqual(take.positions(1284).joints);
        } finally {
          back.dispose();
          take.dispose();
        }
      });
    },
  );
});
