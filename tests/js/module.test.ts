// The WASM module in Node against the native CLI: every motion file of the shared data loads
// with the same info and positions, segmentation and evaluation agree, errors carry the CLI's
// stderr line, progress arrives in order, and the hand-written declarations match the module.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, test } from 'vitest';

import { pickFiles } from '../../web/src/core/module';
import { segmentCommand } from '../../web/src/app/export-format';
import { defaultParams } from '../../web/src/views/params-panel';
import {
  caseArgs,
  dataPath,
  haveData,
  loadCase,
  module,
  motionCases,
  nativeCli,
  noDataMessage,
  noNativeMessage,
  repoRoot,
  runNative,
} from './wasm-support';

const scratch = mkdtempSync(path.join(tmpdir(), 'motionseg-module-test-'));
afterAll(() => rmSync(scratch, { recursive: true, force: true }));

/** Member names declared in one interface of the hand-written .d.ts. */
function declaredMembers(interfaceName: string): string[] {
  const text = readFileSync(path.join(repoRoot, 'web/src/core/motionseg_core.d.ts'), 'utf8')
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .replace(/\/\/.*$/gm, '');
  const start = text.indexOf(`export interface ${interfaceName} {`);
  expect(start, `interface ${interfaceName} in motionseg_core.d.ts`).toBeGreaterThanOrEqual(0);
  let depth = 0;
  let body = '';
  for (let i = text.indexOf('{', start); i < text.length; ++i) {
    if (text[i] === '{') depth++;
    if (text[i] === '}') depth--;
    body += text[i];
    if (depth === 0) break;
  }
  // Members sit at nesting depth 1: "name(" or "name:" at the start of a line.
  const names: string[] = [];
  let level = 0;
  for (const line of body.split('\n')) {
    const match = /^\s*([A-Za-z_$][\w$]*)\??\s*[(:]/.exec(line);
    if (level === 1 && match) names.push(match[1]);
    for (const c of line) level += c === '{' || c === '(' ? 1 : c === '}' || c === ')' ? -1 : 0;
  }
  return names;
}

function errorOf(run: () => unknown): string {
  try {
    run();
  } catch (e) {
    return (e as Error).message;
  }
  return 'no error';
}

describe('declarations', () => {
  test('every member of RawModule and RawMotion exists at run time', async () => {
    const m = await module();
    const moduleMembers = declaredMembers('RawModule');
    expect(moduleMembers).toContain('segment');
    expect(moduleMembers.length).toBeGreaterThan(8);
    for (const name of moduleMembers) expect(m.raw, `module.${name}`).toHaveProperty(name);
    const motionMembers = declaredMembers('RawMotion');
    expect(motionMembers).toContain('worldPositions');
    const { bvh } = m.synth(1);
    const motion = m.raw.loadMotion(bvh, 'synth.bvh', '', '');
    try {
      for (const name of motionMembers)
        expect(typeof (motion as unknown as Record<string, unknown>)[name], `Motion.${name}`).toBe('function');
    } finally {
      motion.delete();
    }
  });

  test('teaching arrays have the declared types', async () => {
    const m = await module();
    const motion = m.load(m.synth(2).bvh, 'synth.bvh');
    try {
      const t = m.segment(motion).teaching;
      const expected: Record<string, unknown> = {
        reducedStart: Int32Array,
        reducedWeight: Float64Array,
        decisionStart: Int32Array,
        rho: Float64Array,
        delta: Float64Array,
        weight: Float64Array,
        centers: Int32Array,
        sortedWeights: Float64Array,
        inflectionRatio: Float64Array,
        energy: Float64Array,
        similarity: Float32Array,
        similarityFrames: Int32Array,
        space: Float32Array,
        motionAmount: Float32Array,
        cutChange: Float32Array,
        restRecurrence: Float32Array,
      };
      for (const [key, type] of Object.entries(expected))
        expect((t as unknown as Record<string, unknown>)[key], key).toBeInstanceOf(type as never);
      expect(t.similarity.length).toBe(t.similaritySize * t.similaritySize);
      expect(t.similarityFrames.length).toBe(t.similaritySize);
      // A short take's decision graph has a point per reduced frame.
      expect(t.rho.length).toBe(t.reducedStart.length);
      expect(Array.from(t.decisionStart)).toEqual(Array.from(t.reducedStart));
      // The space CFSFDP clustered: the behaviour context's 27 named rows, each in [0, 1].
      expect(t.spaceRows).toHaveLength(27);
      expect(t.spaceRows[0]).toBe('lhumerus centre distance');
      expect(t.spaceRows.at(-1)).toBe('trunk uprightness');
      expect(t.space.length).toBe(27 * t.reducedStart.length);
      expect(Math.min(...t.space)).toBe(0);
      expect(Math.max(...t.space)).toBe(1);
      expect(m.segment(motion, { method: 'paper' }).teaching.spaceRows).toHaveLength(50); // the frame features
      expect(t.motionAmount.length).toBe(motion.info().frames); // one per original frame
      expect(Math.min(...t.motionAmount)).toBeGreaterThanOrEqual(0);
      expect(t.centers.length).toBeGreaterThan(0);
      expect(t.inflection).toBeGreaterThan(0);
      // Behaviours of seconds: no cut placed by the pose's change, none joined at rest.
      expect(t.cutChange).toHaveLength(0);
      expect(t.restRecurrence).toHaveLength(0);
      // The same behaviours squeezed into 10 s are short actions: both per reduced frame.
      const busy = m.load(m.synth(2, 1200).bvh, 'busy.bvh');
      try {
        const r = m.segment(busy);
        expect(r.time_scale.seconds).toBeCloseTo(0.45);
        expect(r.teaching.cutChange).toHaveLength(r.teaching.reducedStart.length);
        expect(r.teaching.restRecurrence).toHaveLength(r.teaching.reducedStart.length);
        expect(Math.max(...r.teaching.restRecurrence)).toBe(1);
        expect(r.rest.min_recurrence).toBeCloseTo(0.2);
        for (const cut of r.rest.joined) expect(r.segments.map((s) => s.start)).not.toContain(cut);
      } finally {
        busy.dispose();
      }
    } finally {
      motion.dispose();
    }
  });
});

describe.skipIf(!haveData)('every motion file of the shared data', () => {
  const cases = motionCases();
  test('the data has BVH and ASF/AMC files', () => {
    expect(cases.filter((c) => !c.asf).length).toBeGreaterThanOrEqual(5);
    expect(cases.filter((c) => c.asf).length).toBeGreaterThanOrEqual(40);
  });

  test.each(cases.map((c) => [c.motion, c] as const))('%s', async (_name, c) => {
    const m = await module();
    const motion = await loadCase(m, c);
    try {
      const info = motion.info();
      expect(info.frames).toBeGreaterThan(0);
      const frames = motion.frames();
      const size = info.frames * info.joints.length * 3;
      expect(frames.origins.length).toBe(size);
      expect(frames.tips.length).toBe(size);
      const picks = [0, Math.floor(info.frames / 2), info.frames - 1];
      for (const frame of picks) {
        const positions = motion.positions(frame);
        positions.joints.forEach((joint, j) => {
          for (let axis = 0; axis < 3; ++axis)
            expect(frames.origins[(frame * info.joints.length + j) * 3 + axis]).toBeCloseTo(joint.position[axis], 2);
        });
      }
      if (!nativeCli) return;
      const nativeInfo = runNative(['info', ...caseArgs(c)]);
      expect(nativeInfo.status).toBe(0);
      expect(motion.raw.info() + '\n').toBe(nativeInfo.stdout);
      // Positions: the same bytes as the native CLI (FK uses fixed-order arithmetic).
      for (const frame of picks) {
        const native = runNative(['positions', ...caseArgs(c), '--frame', String(frame)]);
        expect(native.status).toBe(0);
        expect(motion.raw.positionsJson(frame) + '\n', `frame ${frame}`).toBe(native.stdout);
      }
    } finally {
      motion.dispose();
    }
  });
});

describe.skipIf(!haveData)('loading', () => {
  test('bytes and a Latin-1 string give the same motion', async () => {
    const m = await module();
    const file = dataPath('bvh_parser_samples_20tab/test_mocapbank.bvh');
    const bytes = new Uint8Array(readFileSync(file));
    const a = m.load(bytes, file);
    const b = m.load(readFileSync(file, 'latin1'), file);
    try {
      expect(a.raw.info()).toBe(b.raw.info());
      expect(a.raw.positionsJson(7)).toBe(b.raw.positionsJson(7));
    } finally {
      a.dispose();
      b.dispose();
    }
  });

  test('MotionFile lists: an ASF and an AMC in either order', async () => {
    const m = await module();
    const asf = { name: '86.asf', data: new Uint8Array(readFileSync(dataPath('cmu86_zhou_aca/86.asf'))) };
    const amc = {
      name: 'HDM_bk_walk.amc',
      data: new Uint8Array(readFileSync(dataPath('hdm05_ca_sheet04/HDM_bk_walk.amc'))),
    };
    const hdmAsf = { name: 'HDM_bk.asf', data: readFileSync(dataPath('hdm05_ca_sheet04/HDM_bk.asf'), 'latin1') };
    // What each file is, is the core's call: by name, else by its first bytes.
    const kindOf = (name: string, head: string) => m.raw.fileKind(name, head);
    expect(pickFiles([asf, amc], kindOf).motion).toBe(amc);
    expect(pickFiles([amc, hdmAsf], kindOf).asf).toBe(hdmAsf);
    expect(pickFiles([{ ...hdmAsf, name: 'skeleton' }, amc], kindOf).motion).toBe(amc);
    expect(m.raw.fileKind('take', 'HIERARCHY\nROOT Hips')).toBe('bvh');
    expect(m.raw.fileKind('notes.txt', '')).toBe('labels');
    expect(m.fileKinds()).toEqual({ bvh: ['bvh'], asf: ['asf'], amc: ['amc'], labels: ['csv', 'json', 'txt'] });
    expect(() => pickFiles([amc, amc], kindOf)).toThrow(/expected one BVH, or one ASF and one AMC/);
    expect(() => pickFiles([asf], kindOf)).toThrow(/expected one BVH/);
    const motion = m.loadMotion([amc, hdmAsf]);
    try {
      expect(motion.info().format).toBe('asf/amc');
      expect(motion.frameCount).toBe(542);
      expect(motion.name).toBe('HDM_bk_walk.amc');
    } finally {
      motion.dispose();
    }
  });
});

// Bad inputs: the module's Error message is the native CLI's stderr line, and the module keeps
// working afterwards.
const badFiles: Array<[string, string]> = [
  ['empty.bvh', ''],
  ['truncated.bvh', 'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n'],
  ['badnumber.bvh', 'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n}\n'],
  [
    'frames.bvh',
    'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 3\nFrame Time: 0.0083333\n0 0 0\n0 0 0\n',
  ],
  ['notmotion.txt', 'hello world\n'],
  ['alone.amc', ':FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\n'],
];

describe('errors', () => {
  test.each(badFiles)('%s: the CLI message, then the module still works', async (name, text) => {
    const m = await module();
    const file = path.join(scratch, name);
    writeFileSync(file, text, 'latin1');
    let message = '';
    let errorName = '';
    try {
      m.load(new Uint8Array(readFileSync(file)), file).dispose();
    } catch (error) {
      message = (error as Error).message;
      errorName = (error as Error).name;
    }
    expect(message, 'the load must fail').not.toBe('');
    expect(errorName).toBe('InputError');
    expect(message.startsWith(`${file}:`)).toBe(true);
    if (nativeCli) {
      const native = runNative(['info', file]);
      expect(native.status).toBe(2);
      expect(native.stderr).toBe(`${message}\n`);
    }
    const ok = m.load(m.synth(1).bvh, 'synth.bvh');
    expect(ok.frameCount).toBe(3600);
    ok.dispose();
  });

  test('parameters, frames, labels and segments are checked', async () => {
    const m = await module();
    const motion = m.load(m.synth(3).bvh, 'synth.bvh');
    try {
      expect(() => m.segment(motion, { k: 0 })).toThrow(/^parameters:0: k must be in 1\.\.100, got 0(\.0)?$/);
      expect(() => m.segment(motion, { nope: 1 } as never)).toThrow(/^parameters:0: unknown parameter 'nope'/);
      expect(() => m.raw.segment(motion.raw, '[1,', 0)).toThrow(/^parameters:0: expected a JSON object/);
      expect(() => motion.positions(3600)).toThrow(/^arguments:0: frame 3600 is out of range/);
      expect(() => m.parseLabels('start_frame,end_frame,label\n1,x,walk\n', 'bad.csv')).toThrow(/^bad\.csv:2: /);
      // Labels of another take are refused whole, naming the file and both lengths.
      const short = 'start_frame,end_frame,label\n1,1698,walk\n';
      expect(m.parseLabels(short, 'short.csv')).toEqual([{ start: 0, end: 1698, label: 'walk' }]);
      expect(() => m.parseLabels(short, 'short.csv', { frames: 3600, motion: 'synth.bvh' })).toThrow(
        /^short\.csv:2: the labels cover frames 1\.\.1698 but synth\.bvh has 3600 frames/,
      );
      // Gaps are unlabelled and left out of the scores; a later row takes the frames it shares.
      const gapped = 'start_frame,end_frame,label\n1,50,a\n101,200,b\n41,60,c\n';
      expect(m.parseLabels(gapped, 'gapped.csv', { frames: 300, motion: 'x.bvh' })).toEqual([
        { start: 0, end: 40, label: 'a' },
        { start: 40, end: 60, label: 'c' },
        { start: 100, end: 200, label: 'b' },
      ]);
      const scored = m.evaluate(
        [
          { start: 0, end: 80, cluster: 0 },
          { start: 80, end: 300, cluster: 1 },
        ],
        gapped,
        'gapped.csv',
        300,
        120,
      );
      expect(scored.accuracy).toBeCloseTo(140 / 160, 12); // a's 40 and b's 100 of the 160 labelled frames
      // A gap between two labels is one true cut at its middle; a gap inside one label none.
      const interrupted = 'start_frame,end_frame,label\n11,100,walk\n101,200,run\n241,300,run\n321,380,hop\n';
      const cutsOf = m.evaluate([{ start: 0, end: 400, cluster: 0 }], interrupted, 'interrupted.csv', 400, 120);
      expect(cutsOf.true_cut_windows.map((w) => w.frame)).toEqual([100, 310]);
      const segments = [{ start: 0, end: 100, cluster: 0 }];
      expect(() => m.evaluate(segments, 'start_frame,end_frame,label\n1,100,a\n', 't.csv', 200, 120)).toThrow(
        /^segments:0: segments end at frame 100, expected 200$/,
      );
      expect(() => m.raw.evaluate('{}', '[]', 'x', 't.csv', 10, 120)).toThrow(/^segments:0: expected a JSON array/);
      expect(() => m.raw.synth('-1', 0)).toThrow(/^synth:0: the seed must be an integer/);
      expect(() => m.synth(1, 5)).toThrow(/^synth:0: /);
      // The studio's list of additions is the core's, in its order.
      const known = /\(known: ([^)]*)\)/.exec(errorOf(() => m.segment(motion, { without: 'nope' })))?.[1];
      expect(known).toBe(
        m
          .describeParameters()
          .additions.map((a) => a.name)
          .join(', '),
      );
      // Still usable.
      expect(m.segment(motion, { clusters: 3 }).k).toBeGreaterThan(0);
    } finally {
      motion.dispose();
    }
  });

  test('the core describes its parameters once: the defaults, the ranges and the additions come from one table', async () => {
    const m = await module();
    const table = m.describeParameters();
    const defaults = m.defaultParams();
    expect(Object.keys(defaults).sort()).toEqual([...table.parameters.map((p) => p.name), 'method', 'without'].sort());
    for (const p of table.parameters) expect(defaults[p.name], p.name).toBe(p.default);
    expect(defaultParams(table)).toEqual({ ...defaults, method: 'motionseg', without: '' });
    expect(table.parameters.find((p) => p.name === 'k')).toMatchObject({ min: 1, max: 100, integer: true, studio: true, paper: 5 });
    expect(table.methods.map((x) => x.name)).toEqual(['motionseg', 'paper']);
    // Every bounded range is the one the core enforces.
    const motion = m.load(m.synth(3).bvh, 'synth.bvh');
    try {
      for (const p of table.parameters.filter((q) => q.max !== null && q.integer))
        expect(() => m.segment(motion, { [p.name]: p.max! + 1 }), p.name).toThrow(new RegExp(`^parameters:0: ${p.name} must be in`));
    } finally {
      motion.dispose();
    }
  });

  test('a throwing progress callback stops segmentation and its error comes back', async () => {
    const m = await module();
    const motion = m.load(m.synth(4).bvh, 'synth.bvh');
    try {
      const stop = new RangeError('stop here');
      let calls = 0;
      expect(() =>
        m.segment(
          motion,
          {},
          {
            onProgress: () => {
              if (++calls === 3) throw stop;
            },
          },
        ),
      ).toThrow(stop);
      expect(calls).toBe(3); // nothing after the throw
      expect(m.segment(motion).k).toBeGreaterThan(0);
    } finally {
      motion.dispose();
    }
  });

  test('a disposed motion cannot be used', async () => {
    const m = await module();
    const motion = m.load(m.synth(5).bvh, 'synth.bvh');
    motion.dispose();
    expect(motion.disposed).toBe(true);
    expect(() => motion.info()).toThrow();
    motion.dispose(); // twice is harmless
  });
});

describe('progress', () => {
  // #17: the studio's bar restarted at every stage (0.89, then 0.00).
  test('stages arrive in order; one fraction for the whole run, never falling, from 0 to 1', async () => {
    const m = await module();
    const motion = m.load(m.synth(6).bvh, 'synth.bvh');
    try {
      const seen: Array<[string, number]> = [];
      m.segment(motion, {}, { onProgress: (stage, fraction) => seen.push([stage, fraction]) });
      const stages = [...new Set(seen.map(([s]) => s))];
      expect(stages).toEqual(['features', 'cfsfdp', 'aca']);
      const fractions = seen.map(([, f]) => f);
      expect(fractions[0]).toBe(0);
      for (let i = 1; i < fractions.length; ++i) expect(fractions[i]).toBeGreaterThanOrEqual(fractions[i - 1]);
      // Each stage ends where its measured share does (10 %, 20 %, 70 % of the run).
      const endOf = (stage: string) => seen.filter(([s]) => s === stage).at(-1)![1];
      expect(endOf('features')).toBeCloseTo(0.1, 12);
      expect(endOf('cfsfdp')).toBeCloseTo(0.3, 12);
      // No stage comes back once the next has started.
      const order = seen.map(([s]) => stages.indexOf(s));
      for (let i = 1; i < order.length; ++i) expect(order[i]).toBeGreaterThanOrEqual(order[i - 1]);
      expect(seen[seen.length - 1]).toEqual(['aca', 1]);
    } finally {
      motion.dispose();
    }
  });
});

describe.skipIf(!nativeCli)('segment and eval equal the native CLI', () => {
  const synthBvh = path.join(scratch, 'synth.bvh');
  const synthCsv = path.join(scratch, 'synth.csv');

  test('the synthetic sample', async () => {
    // Both read the file the native CLI wrote (see cli-node.test.ts for synth itself).
    expect(runNative(['synth', '--out', synthBvh, '--labels', synthCsv, '--seed', '7']).status).toBe(0);
    const m = await module();
    const motion = m.load(new Uint8Array(readFileSync(synthBvh)), synthBvh);
    try {
      const ours = m.segment(motion);
      const native = runNative(['segment', synthBvh]);
      expect(native.status).toBe(0);
      const theirs = JSON.parse(native.stdout);
      expect(ours.k).toBe(theirs.k);
      expect(ours.segments).toEqual(theirs.segments);
      expect(ours.initial).toEqual(theirs.initial);
      expect(ours.aca).toEqual(theirs.aca); // ACA's result and its trace, iteration by iteration
      expect(ours.aca.trace).toHaveLength(ours.teaching.energy.length);
      expect(ours.segments.length).toBeGreaterThan(1);

      const scores = m.evaluate(ours.segments, readFileSync(synthCsv, 'utf8'), synthCsv, ours.frames, ours.fps, ours.initial.segments);
      const nativeEval = runNative(['eval', synthBvh, '--labels', synthCsv]);
      expect(nativeEval.status).toBe(0);
      expect(scores).toEqual(JSON.parse(nativeEval.stdout));
      expect(scores.accuracy).toBeGreaterThan(0);
    } finally {
      motion.dispose();
    }
  });

  test("the JSON export's command makes the same segmentation with the native CLI", async () => {
    const take = path.join(scratch, 'command.bvh');
    expect(runNative(['synth', '--out', take, '--labels', path.join(scratch, 'command.csv'), '--seed', '3']).status).toBe(0);
    const m = await module();
    const motion = m.load(new Uint8Array(readFileSync(take)), take);
    try {
      const defaults = defaultParams(m.describeParameters());
      const params = { ...defaults, nmax: 40, without: 'merges,splices', bandwidth: 1.5 };
      const ours = m.segment(motion, params);
      const command = segmentCommand([take], params, defaults);
      expect(command).toBe(`motionseg segment ${take} --without merges,splices --nmax 40 --bandwidth 1.5`);
      const native = runNative(command.split(' ').slice(1)); // no word of it needs quotes
      expect(native.status).toBe(0);
      expect(JSON.parse(native.stdout).segments).toEqual(ours.segments);
    } finally {
      motion.dispose();
    }
  });

  test('a 90 s take, segmented in linked windows', async () => {
    const longBvh = path.join(scratch, 'long.bvh');
    expect(runNative(['synth', '--out', longBvh, '--labels', path.join(scratch, 'long.csv'), '--frames', '10800']).status).toBe(0);
    const m = await module();
    const motion = m.load(new Uint8Array(readFileSync(longBvh)), longBvh);
    try {
      const ours = m.segment(motion);
      const theirs = JSON.parse(runNative(['segment', longBvh]).stdout);
      expect(ours.initial.windows).toHaveLength(2);
      expect(ours.initial.windows[0]).toBe(0);
      expect(ours.initial).toEqual(theirs.initial);
      expect(ours.segments).toEqual(theirs.segments);

      // The paper as published: the whole take in one CFSFDP, ACA's cuts unrefined.
      const paper = m.segment(motion, { method: 'paper' });
      const nativePaper = JSON.parse(runNative(['segment', longBvh, '--method', 'paper']).stdout);
      expect(paper.params.method).toBe('paper');
      expect(paper.initial.windows).toEqual([0]);
      expect(paper.cut_decisions).toEqual([]);
      expect(paper.segments).toEqual(paper.aca.segments);
      expect(paper.initial).toEqual(nativePaper.initial);
      expect(paper.segments).toEqual(nativePaper.segments);
      expect(paper.teaching.energy).toEqual(Float64Array.from(nativePaper.energy));
      // One addition left out: without the refinement, the result is ACA's.
      const unrefined = m.segment(motion, { without: 'refinement' });
      expect(unrefined.params.without).toBe('refinement');
      expect(unrefined.segments).toEqual(ours.aca.segments);
    } finally {
      motion.dispose();
    }
  });

  test.skipIf(!haveData)('86_01 with the Zhou ground truth, any segments evaluated', async () => {
    const m = await module();
    const c = { motion: 'cmu86_zhou_aca/86_01.amc', asf: 'cmu86_zhou_aca/86.asf' };
    const labels = dataPath('cmu86_zhou_aca/86_01_zhou.csv');
    const motion = await loadCase(m, c);
    try {
      const ours = m.segment(motion, { clusters: 5, nmax: 40 });
      const nativeEval = runNative(['eval', ...caseArgs(c), '--labels', labels, '--clusters', '5', '--nmax', '40']);
      expect(nativeEval.status).toBe(0);
      const scores = m.evaluate(ours.segments, readFileSync(labels), labels, ours.frames, ours.fps, ours.initial.segments);
      expect(scores).toEqual(JSON.parse(nativeEval.stdout));
      // Segments not from the pipeline: thirds of the sequence.
      const third = Math.floor(ours.frames / 3);
      const custom = [
        { start: 0, end: third, cluster: 0 },
        { start: third, end: 2 * third, cluster: 1 },
        { start: 2 * third, end: ours.frames, cluster: 0 },
      ];
      const customScores = m.evaluate(custom, readFileSync(labels), labels, ours.frames, ours.fps);
      expect(customScores.k).toBe(2);
      expect(customScores.cuts).toBe(2);
      expect(customScores.accuracy).toBeGreaterThan(0);
      expect(customScores.accuracy).toBeLessThan(1);
      // Windows aside, how far each true cut is from the nearer of the two cuts at the thirds.
      const trueCuts = customScores.true_cut_windows.map((w) => w.frame);
      expect(customScores.true_cut_offsets).toEqual(
        trueCuts.map((t) => (Math.abs(third - t) <= Math.abs(2 * third - t) ? third - t : 2 * third - t)),
      );
      expect(customScores.median_cut_error_s).toBeGreaterThan(0);
    } finally {
      motion.dispose();
    }
  });
});

if (!nativeCli) describe('segment and eval equal the native CLI', () => test.skip(noNativeMessage, () => {}));
if (!haveData) describe('shared data', () => test.skip(noDataMessage, () => {}));
