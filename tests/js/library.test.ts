// The behaviour library through the WASM module in Node, against the native CLI: the same
// library file from the same takes, the same names for a new take, edits that hold in every
// take, and a bad or newer file refused with the CLI's message.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, test } from 'vitest';

import type { Motion } from '../../web/src/core/module';
import { module, nativeCli, noNativeMessage, runNative } from './wasm-support';

const scratch = mkdtempSync(path.join(tmpdir(), 'motionseg-library-test-'));
afterAll(() => rmSync(scratch, { recursive: true, force: true }));

/** Synthetic takes (2400 frames each) written as the CLI's synth writes them, and loaded. */
async function takes(seeds: number[]) {
  const m = await module();
  return seeds.map((seed) => {
    const { bvh, labels } = m.synth(seed, 2400);
    const file = path.join(scratch, `s${seed}.bvh`);
    writeFileSync(file, bvh);
    writeFileSync(path.join(scratch, `s${seed}_labels.csv`), labels);
    return { file, labels, labelsName: path.join(scratch, `s${seed}_labels.csv`), motion: m.load(bvh, file) };
  });
}

function dispose(list: { motion: Motion }[]) {
  for (const t of list) t.motion.dispose();
}

describe.skipIf(!nativeCli)(`library (${nativeCli ? 'module and native CLI' : noNativeMessage})`, () => {
  test('takes segmented together and labelled takes give the native library, byte for byte', async () => {
    const m = await module();
    const list = await takes([1, 2]);
    try {
      const segmented = m.buildLibrary(list.map((t) => ({ motion: t.motion, name: t.file, segments: m.segment(t.motion).segments })));
      const native = path.join(scratch, 'together.json');
      expect(runNative(['library', 'build', list[0].file, list[1].file, '--out', native]).status).toBe(0);
      expect(segmented + '\n').toBe(readFileSync(native, 'utf8'));

      const labelled = m.buildLibrary(list.map((t) => ({ motion: t.motion, name: t.file, labels: { csv: t.labels, name: t.labelsName } })));
      const nativeNamed = path.join(scratch, 'named.json');
      expect(
        runNative(['library', 'build', list[0].file, list[1].file, '--labels-pattern', '{stem}_labels.csv', '--out', nativeNamed]).status,
      ).toBe(0);
      expect(labelled + '\n').toBe(readFileSync(nativeNamed, 'utf8'));
      const summary = m.librarySummary(labelled, 'named.json');
      expect(summary.behaviours.map((b) => b.name)).toContain('walk');
    } finally {
      dispose(list);
    }
  });

  test('a new take gets the native names, and a rename or a join holds in every take', async () => {
    const m = await module();
    const list = await takes([1, 2, 3]);
    try {
      const library = m.buildLibrary(
        list.slice(0, 2).map((t) => ({ motion: t.motion, name: t.file, labels: { csv: t.labels, name: t.labelsName } })),
      );
      const libraryFile = path.join(scratch, 'apply.json');
      writeFileSync(libraryFile, library + '\n');
      const fresh = list[2];
      const result = m.segment(fresh.motion);
      const named = m.applyLibrary({ text: library, name: libraryFile }, fresh.motion, result.segments, result.finer, {
        csv: fresh.labels,
        name: fresh.labelsName,
      });
      const native = runNative(['segment', fresh.file, '--library', libraryFile]);
      expect(native.status).toBe(0);
      expect(named.segments).toEqual(JSON.parse(native.stdout).library.segments);
      const scored = runNative(['eval', fresh.file, '--labels', fresh.labelsName, '--library', libraryFile]);
      expect(named.names).toEqual(JSON.parse(scored.stdout).names);
      expect(named.names!.accuracy).toBeGreaterThan(0.45);

      // A library of one take knows few of the third's behaviours: the unknown segments come out
      // alike natively and in the module (the finer cuts passed as segment --library passes them).
      const small = m.buildLibrary([
        { motion: list[0].motion, name: list[0].file, labels: { csv: list[0].labels, name: list[0].labelsName } },
      ]);
      const smallFile = path.join(scratch, 'small.json');
      writeFileSync(smallFile, small + '\n');
      const partly = m.applyLibrary({ text: small, name: smallFile }, fresh.motion, result.segments, result.finer);
      expect(partly.segments.some((s) => s.behaviour === null)).toBe(true);
      const nativePartly = runNative(['segment', fresh.file, '--library', smallFile]);
      expect(nativePartly.status).toBe(0);
      expect(partly.segments).toEqual(JSON.parse(nativePartly.stdout).library.segments);

      const walk = m.librarySummary(library, 'x').behaviours.find((b) => b.name === 'walk')!;
      const renamed = m.renameBehaviour(library, 'x', walk.id, 'stroll');
      expect(m.librarySummary(renamed, 'x').behaviours[walk.id].label).toBe('stroll');
      const again = m.applyLibrary({ text: renamed, name: 'x' }, fresh.motion, result.segments, result.finer);
      expect(again.segments.map((s) => s.label)).toEqual(named.segments.map((s) => (s.label === 'walk' ? 'stroll' : s.label)));
      expect(() => m.renameBehaviour(library, 'x', walk.id, 'jog')).toThrow('a behaviour is already called "jog"');

      const before = m.librarySummary(library, 'x').behaviours;
      const joined = m.librarySummary(m.joinBehaviours(library, 'x', 0, 1), 'x').behaviours;
      expect(joined).toHaveLength(before.length - 1);
      expect(joined[0].segments).toBe(before[0].segments + before[1].segments);
    } finally {
      dispose(list);
    }
  });

  test('a bad or newer library is refused with the CLI message', async () => {
    const m = await module();
    const [one] = await takes([1]);
    try {
      const bad = '{"format": "motionseg behaviour library",\n "version": 1,\n "scale": [1,';
      const file = path.join(scratch, 'bad.json');
      writeFileSync(file, bad);
      const native = runNative(['segment', one.file, '--library', file]);
      expect(native.status).toBe(2);
      expect(() => m.applyLibrary({ text: bad, name: file }, one.motion, [{ start: 0, end: 2400, cluster: 0 }], [])).toThrow(
        native.stderr.trim(),
      );
      const library = JSON.parse(m.buildLibrary([{ motion: one.motion, name: 'a', labels: { csv: one.labels, name: 'a.csv' } }]));
      expect(() => m.librarySummary(JSON.stringify({ ...library, version: 1 }), 'old.json')).toThrow(
        'old.json:0: a library of version 1, written by an older motionseg',
      );
      library.version = 4;
      expect(() => m.librarySummary(JSON.stringify(library), 'new.json')).toThrow(
        'new.json:0: a library of version 4, written by a newer motionseg; this one reads version 3',
      );
      // Segments that do not tile the take are refused, not named; so are finer ones.
      const current = { text: JSON.stringify({ ...library, version: 3 }), name: 'l' };
      expect(() => m.applyLibrary(current, one.motion, [{ start: 0, end: 10, cluster: 0 }], [])).toThrow(/segments/);
      const frames = one.motion.frameCount;
      expect(() =>
        m.applyLibrary(current, one.motion, [{ start: 0, end: frames, cluster: 0 }], [{ start: 0, end: 10, cluster: 0 }]),
      ).toThrow(/finer/);
    } finally {
      dispose([one]);
    }
  });
});
