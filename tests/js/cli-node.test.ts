// bin/motionseg.cjs against build/native/motionseg: the same stdout JSON (segment timings
// aside), the same exit codes, the same one-line stderr messages.
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, truncateSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, test } from 'vitest';

import { dataPath, haveData, nativeCli, nodeCli, noNativeMessage, repoRoot, run, runNative, runNode } from './wasm-support';

const scratch = mkdtempSync(path.join(tmpdir(), 'motionseg-cli-test-'));
afterAll(() => rmSync(scratch, { recursive: true, force: true }));
const synthBvh = path.join(scratch, 'native-synth.bvh');
const synthCsv = path.join(scratch, 'native-synth.csv');

const cmu = (trial: string) => [dataPath(`cmu86_zhou_aca/${trial}.amc`), '--asf', dataPath('cmu86_zhou_aca/86.asf')];

function expectSameSegmentation(args: string[]): void {
  const native = runNative(['segment', ...args]);
  const node = runNode(['segment', ...args]);
  expect(native.status, native.stderr).toBe(0);
  expect(node.status, node.stderr).toBe(0);
  expect(node.stderr).toBe('');
  const a = JSON.parse(node.stdout);
  const b = JSON.parse(native.stdout);
  // The cut itself must be identical.
  expect(a.k).toBe(b.k);
  expect(a.segments).toEqual(b.segments);
  expect(a.initial).toEqual(b.initial);
  expect(a.reduced_frames).toBe(b.reduced_frames);
  // Everything else but the clock.
  expect(Object.keys(a.timings_ms).sort()).toEqual(Object.keys(b.timings_ms).sort());
  delete a.timings_ms;
  delete b.timings_ms;
  // Same bits natively and in WASM (Eigen runs scalar on both; see CMakeLists.txt).
  expect(a).toEqual(b);
}

describe.skipIf(!nativeCli)('Node CLI = native CLI', () => {
  test('synth: the same summary, and files that load identically', () => {
    const native = runNative(['synth', '--out', synthBvh, '--labels', synthCsv, '--seed', '9']);
    const nodeBvh = path.join(scratch, 'node-synth.bvh');
    const nodeCsv = path.join(scratch, 'node-synth.csv');
    const node = runNode(['synth', '--out', nodeBvh, '--labels', nodeCsv, '--seed', '9']);
    expect(native.status, native.stderr).toBe(0);
    expect(node.status, node.stderr).toBe(0);
    expect(node.stdout).toBe(native.stdout.split(synthBvh).join(nodeBvh).split(synthCsv).join(nodeCsv));
    expect(readFileSync(nodeCsv, 'utf8')).toBe(readFileSync(synthCsv, 'utf8'));
    expect(readFileSync(nodeBvh, 'latin1').slice(0, 2000)).toBe(readFileSync(synthBvh, 'latin1').slice(0, 2000));
  });

  // synth.h promises bit-identical output on every platform.
  test('synth: byte-identical BVH', () => {
    const nodeBvh = path.join(scratch, 'node-synth-2.bvh');
    const nodeCsv = path.join(scratch, 'node-synth-2.csv');
    const nativeBvh = path.join(scratch, 'native-synth-2.bvh');
    const nativeCsv = path.join(scratch, 'native-synth-2.csv');
    expect(runNode(['synth', '--out', nodeBvh, '--labels', nodeCsv]).status).toBe(0);
    expect(runNative(['synth', '--out', nativeBvh, '--labels', nativeCsv]).status).toBe(0);
    const a = readFileSync(nodeBvh, 'latin1');
    const b = readFileSync(nativeBvh, 'latin1');
    const firstDifference = [...a].findIndex((c, i) => c !== b[i]);
    const line = firstDifference < 0 ? -1 : a.slice(0, firstDifference).split('\n').length;
    expect(firstDifference, `first difference on line ${line}`).toBe(-1);
    expect(a.length).toBe(b.length);
  });

  test('segment the synthetic sample', () => {
    runNative(['synth', '--out', synthBvh, '--labels', synthCsv, '--seed', '9']);
    expectSameSegmentation([synthBvh]);
  });

  test('eval the synthetic sample', () => {
    const native = runNative(['eval', synthBvh, '--labels', synthCsv]);
    const node = runNode(['eval', synthBvh, '--labels', synthCsv]);
    expect(native.status, native.stderr).toBe(0);
    expect(node.status, node.stderr).toBe(0);
    expect(node.stdout).toBe(native.stdout);
  });

  test('--progress draws a bar on stderr, stdout unchanged', () => {
    const node = runNode(['segment', synthBvh, '--progress', '--clusters', '3']);
    expect(node.status).toBe(0);
    for (const stage of ['features', 'cfsfdp', 'aca']) expect(node.stderr).toContain(`\r${stage.padEnd(8)} [`);
    expect(node.stderr).toContain('[##############################] 100%');
    expect(node.stderr.endsWith('\n')).toBe(true);
    expect(JSON.parse(node.stdout).params.clusters).toBe(3);
  });

  // The same clip files, byte for byte: placing a clip and writing BVH use no libm function.
  function expectSameClips(args: string[]): void {
    const tag = args.filter((a) => a.startsWith('--')).join('');
    const nodeDir = path.join(scratch, `clips-node-${args.length}${tag}`);
    const nativeDir = path.join(scratch, `clips-native-${args.length}${tag}`);
    const node = runNode(['clips', ...args, '--out', nodeDir]);
    const native = runNative(['clips', ...args, '--out', nativeDir]);
    expect(native.status, native.stderr).toBe(0);
    expect(node.status, node.stderr).toBe(0);
    expect(node.stdout).toBe(native.stdout.split(nativeDir).join(nodeDir));
    const files = readdirSync(nativeDir).sort();
    expect(readdirSync(nodeDir).sort()).toEqual(files);
    const document = JSON.parse(native.stdout);
    expect(files.length).toBe(document.clips.length + (document.asf ? 1 : 0));
    for (const file of files)
      expect(readFileSync(path.join(nodeDir, file), 'latin1') === readFileSync(path.join(nativeDir, file), 'latin1'), file).toBe(true);
  }

  test('score: the same scores', () => {
    runNative(['synth', '--out', synthBvh, '--labels', synthCsv, '--seed', '9']);
    const native = runNative(['score', synthCsv, '--labels', synthCsv]);
    const node = runNode(['score', synthCsv, '--labels', synthCsv]);
    expect(native.status, native.stderr).toBe(0);
    expect(node.stdout).toBe(native.stdout);
    expect(JSON.parse(node.stdout).accuracy).toBe(1);
  });

  test('batch: the same lines for a folder, the clock aside', () => {
    const folder = path.join(scratch, 'batch');
    mkdirSync(folder, { recursive: true });
    runNative(['synth', '--out', path.join(folder, 'take.bvh'), '--labels', path.join(folder, 'take_labels.csv'), '--frames', '1200']);
    writeFileSync(path.join(folder, 'broken.bvh'), 'HIERARCHY\nROOT Hips\n{\n');
    const args = ['batch', folder, '--labels-pattern', '{stem}_labels.csv', '-j', '1'];
    const native = runNative(args);
    const node = runNode(args);
    expect(node.status).toBe(2); // the broken file failed, the take was done
    expect(native.status).toBe(2);
    const lines = (text: string) =>
      text
        .trim()
        .split('\n')
        .map((line) => {
          const { seconds, peak_rss_mb, ...rest } = JSON.parse(line);
          expect(seconds).toBeGreaterThan(0);
          void peak_rss_mb;
          return rest;
        });
    expect(lines(node.stdout)).toEqual(lines(native.stdout));
    // The larger file first: the take, then the broken one.
    expect(lines(node.stdout).map((l) => l.ok)).toEqual([true, false]);
  });

  test('batch in shards, one process each, then --summary of their results: the table of native', () => {
    // How docs/cli.md has Node use several cores: a process per shard, then one summary.
    const folder = path.join(scratch, 'shards');
    mkdirSync(folder, { recursive: true });
    for (const seed of ['1', '2'])
      runNative([
        'synth',
        '--out',
        path.join(folder, `take${seed}.bvh`),
        '--labels',
        path.join(folder, `take${seed}_labels.csv`),
        '--seed',
        seed,
        '--frames',
        '1200',
      ]);
    const results = ['1/2', '2/2'].map((shard, i) => {
      const out = path.join(folder, `results-${i + 1}.jsonl`);
      rmSync(out, { force: true });
      const run = runNode(['batch', folder, '--labels-pattern', '{stem}_labels.csv', '--shard', shard, '--out', out]);
      expect(run.status, run.stderr).toBe(0);
      return out;
    });
    const node = runNode(['batch', '--summary', ...results]);
    expect(node.status, node.stderr).toBe(0);
    expect(node.stdout).toMatch(/^2 files: 2 done, 0 failed, 0 skipped \(done before\); over the 2 scored, mean accuracy /m);
    expect(node.stdout).toBe(runNative(['batch', '--summary', ...results]).stdout);
  });

  test('clips of the synthetic sample, in place', () => {
    runNative(['synth', '--out', synthBvh, '--labels', synthCsv, '--seed', '9']);
    expectSameClips([synthBvh, '--labels', synthCsv, '--in-place']);
  });

  describe.skipIf(!haveData)('CMU 86 (ASF/AMC)', () => {
    // AMC angles, given to 6 decimals, often sit on the BVH writer's rounding boundary, where
    // the C library's atan2 made native and WASM differ.
    test('clips of 86_01 at the Zhou labels, in place', () =>
      expectSameClips([...cmu('86_01'), '--labels', dataPath('cmu86_zhou_aca/86_01_zhou.csv'), '--in-place']));
    test('clips of 86_09 in its own format (AMC, with the ASF)', () =>
      expectSameClips([...cmu('86_09'), '--labels', dataPath('cmu86_zhou_aca/86_09_zhou.csv'), '--keep-format']));
    test('clips of 86_01 in its own format, in place (root lines rewritten)', () =>
      expectSameClips([...cmu('86_01'), '--labels', dataPath('cmu86_zhou_aca/86_01_zhou.csv'), '--keep-format', '--in-place']));
    test('segment 86_01', () => expectSameSegmentation(cmu('86_01')));
    test('segment 86_09', () => expectSameSegmentation(cmu('86_09')));
    test('eval 86_09 against the Zhou truth', () => {
      const args = ['eval', ...cmu('86_09'), '--labels', dataPath('cmu86_zhou_aca/86_09_zhou.csv')];
      const native = runNative(args);
      const node = runNode(args);
      expect(native.status, native.stderr).toBe(0);
      expect(node.status, node.stderr).toBe(0);
      expect(node.stdout).toBe(native.stdout);
    });
    test('info and positions: identical bytes', () => {
      for (const args of [
        ['info', ...cmu('86_09')],
        ['info', dataPath('bvh_parser_samples_20tab/test_freebvh.bvh')],
        ['info', dataPath('bvh11_cmu131/131_03.bvh')],
      ]) {
        const native = runNative(args);
        const node = runNode(args);
        expect(native.status, args.join(' ')).toBe(0);
        expect(node.status, args.join(' ')).toBe(0);
        expect(node.stdout, args.join(' ')).toBe(native.stdout);
      }
      for (const args of [
        ['positions', ...cmu('86_01'), '--frame', '0'],
        ['positions', ...cmu('86_09'), '--frame', '4793'],
        ['positions', dataPath('bvh11_cmu131/131_02.bvh'), '--frame=600'],
        ['positions', dataPath('bvh_parser_samples_20tab/test_mocapbank.bvh'), '--frame', '454'],
      ]) {
        const native = runNative(args);
        const node = runNode(args);
        expect(native.status, args.join(' ')).toBe(0);
        expect(node.status, args.join(' ')).toBe(0);
        // Forward kinematics uses fixed-order arithmetic and its own sin/cos (fixed_order_math.h).
        expect(node.stdout, args.join(' ')).toBe(native.stdout);
      }
    });
  });

  // Each: same exit code and the same stderr (one line, or the usage).
  const failures: string[][] = [
    [],
    ['frobnicate'],
    ['info'],
    ['info', '/nonexistent/motion.bvh'],
    ['info', '/tmp'],
    ['positions', '/nonexistent.bvh'],
    ['positions', 'x.bvh', '--frame', 'seven'],
    ['segment', 'a.bvh', 'b.bvh'],
    ['segment', '/nonexistent.bvh', '--k', '0'],
    ['segment', '/nonexistent.bvh', '--kk', '3'],
    ['segment', '/nonexistent.bvh', '--bandwidth', 'wide'],
    ['segment', '/nonexistent.bvh', '--nmax'],
    ['eval', '/nonexistent.bvh'],
    ['eval', '/nonexistent.bvh', '--labels', '/nonexistent.csv'],
    ['synth', '--out', 'a.bvh'],
    ['synth', '--out', 'a.bvh', '--labels', 'a.bvh'],
    ['synth', '--out', 'a.bvh', '--labels', 'b.csv', '--seed', '-3'],
    ['synth', '--out', 'a.bvh', '--labels', 'b.csv', '--frames', '10'],
    ['synth', '--out', 'a.bvh', '--labels', 'b.csv', '--frame', '1300'],
    ['synth', 'extra', '--out', 'a.bvh', '--labels', 'b.csv'],
    ['clips', '/nonexistent.bvh'],
    ['clips', '/nonexistent.bvh', '--out', '/tmp/x', '--labels', '/nonexistent.csv', '--k', '3'],
    ['score', '/nonexistent.csv', '--labels', '/nonexistent.csv', '--fps', '-1'],
    ['score', '/nonexistent.csv', '--labels', '/nonexistent.csv'],
  ];
  test.each(failures.map((args) => [args.join(' ') || '(no arguments)', args] as const))('fails alike: %s', (_, args) => {
    const native = runNative(args);
    const node = runNode(args);
    expect(native.status).not.toBe(0);
    expect(node.status).toBe(native.status);
    expect(node.stderr).toBe(native.stderr);
    expect(node.stdout).toBe(native.stdout);
  });

  test.skipIf(!haveData)('fails alike on bad files: AMC without ASF, ASF as motion, labels of another length', () => {
    for (const args of [
      ['info', dataPath('cmu86_zhou_aca/86_01.amc')],
      ['info', dataPath('cmu86_zhou_aca/86.asf')],
      ['positions', ...cmu('86_01'), '--frame', '4579'],
      ['eval', ...cmu('86_01'), '--labels', dataPath('cmu86_zhou_aca/86_09_zhou.csv')],
      ['eval', ...cmu('86_01'), '--labels', dataPath('cmu86_zhou_aca/86.asf')],
    ]) {
      const native = runNative(args);
      const node = runNode(args);
      expect(native.status, args.join(' ')).toBe(2);
      expect(node.status, args.join(' ')).toBe(2);
      expect(node.stderr, args.join(' ')).toBe(native.stderr);
    }
  });

  // The cases a hostile corpus found (#18): the same bytes out of both, whatever the input.
  describe('hostile inputs', () => {
    const hostile = path.join(scratch, 'hostile');
    const file = (name: string, text: string | Buffer) => {
      mkdirSync(hostile, { recursive: true });
      writeFileSync(path.join(hostile, name), text);
      return path.join(hostile, name);
    };
    const fixture = (name: string) => path.join(repoRoot, 'tests/native/fixtures', name);
    const bom = '\uFEFF';
    const expectAlike = (args: string[], status: number, input?: string) => {
      const native = runNative(args, input);
      const node = runNode(args, input);
      expect(native.status, `${args.join(' ')}: ${native.stderr}`).toBe(status);
      expect(node.status, args.join(' ')).toBe(status);
      expect(node.stderr, args.join(' ')).toBe(native.stderr);
      expect(node.stdout, args.join(' ')).toBe(native.stdout);
      if (status !== 0) expect(native.stderr.split('\n').length, native.stderr.slice(0, 200)).toBe(2);
      return native;
    };
    const synth = () => {
      const bvh = path.join(hostile, 'synth.bvh');
      if (!existsSync(bvh)) runNative(['synth', '--out', bvh, '--labels', path.join(hostile, 'synth.csv')]);
      return bvh;
    };

    test('label frames are decimal integers, reported alike past 2^31', () => {
      for (const [name, row, phrase] of [
        ['hex.csv', '1,0x3c,a', "got '0x3c'"],
        ['exponent.csv', '1,6e1,a', "got '6e1'"],
        ['big.csv', '1,3000000000,a', "end_frame '3000000000' is outside 1..2000000"],
      ]) {
        const csv = file(name, `start_frame,end_frame,label\n${row}\n`);
        expect(expectAlike(['eval', synth(), '--labels', csv], 2).stderr).toContain(phrase);
      }
    });

    test('one line, quotes capped: a 10 MB CSV header and a file name holding a newline', () => {
      const header = file('header.csv', `${'h'.repeat(10_000_000)}\n1,2,a\n`);
      expect(expectAlike(['eval', synth(), '--labels', header], 2).stderr.length).toBeLessThan(400);
      const named = file('line\nbreak.bvh', 'not a motion\n');
      expect(expectAlike(['info', named], 2).stderr).toContain('line\\x0Abreak.bvh:1:');
    });

    test('devices and files over the limit are refused before reading; clips --out on a file', () => {
      expectAlike(['info', '/dev/zero'], 2);
      const sparse = file('sparse.bvh', '');
      truncateSync(sparse, 2 ** 30 + 1);
      expect(expectAlike(['info', sparse], 2).stderr).toContain('larger than the 1 GiB limit');
      const plain = file('plain.txt', 'x');
      expect(expectAlike(['clips', synth(), '--labels', path.join(hostile, 'synth.csv'), '--out', plain], 2).stderr).toContain(
        'a file of that name exists',
      );
    });

    test('standard input, /dev/stdin and named pipes read alike', () => {
      const bvh = fixture('tiny_arm.bvh');
      const direct = expectAlike(['info', bvh], 0);
      const fifo = path.join(hostile, 'named.pipe');
      if (!existsSync(fifo)) run('mkfifo', [fifo]);
      // Through a shell, so standard input is a pipe (spawnSync's input is a socket, which
      // Linux will not open as /dev/stdin).
      for (const [cli, prefix] of [
        [nativeCli!, ''],
        [process.execPath, `'${nodeCli}' `],
      ]) {
        for (const line of [
          `cat '${bvh}' | "$0" ${prefix}info -`,
          `cat '${bvh}' | "$0" ${prefix}info /dev/stdin`,
          `cat '${bvh}' > '${fifo}' & "$0" ${prefix}info '${fifo}'`,
        ]) {
          const piped = run('sh', ['-c', line, cli]);
          expect(piped.status, `${line}: ${piped.stderr}`).toBe(0);
          expect(piped.stdout, line).toBe(direct.stdout);
        }
      }
    });

    // Each at a documented limit, where Node once ran out of memory before native did: 16M
    // joint-frames from 371 bytes of BVH, and 600,000 AMC frames that list no bone.
    test('the limits stop a file, not WebAssembly memory', { timeout: 60_000 }, () => {
      let bvh = 'HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 0\n';
      for (let j = 1; j < 8; ++j) bvh += `JOINT j${j}\n{\nOFFSET 0 1 0\nCHANNELS 0\n`;
      bvh += 'End Site\n{\nOFFSET 0 1 0\n}\n' + '}\n'.repeat(8) + 'MOTION\nFrames: 2000000\nFrame Time: 0.01\n';
      expect(JSON.parse(expectAlike(['info', file('empty-channels.bvh', bvh)], 0).stdout).frames).toBe(2_000_000);
      const frames = Array.from({ length: 600_000 }, (_, i) => `${i + 1}\n`).join('');
      const amc = file('bare.amc', `:FULLY-SPECIFIED\n:DEGREES\n${frames}`);
      expect(JSON.parse(expectAlike(['info', amc, '--asf', fixture('tiny.asf')], 0).stdout).frames).toBe(600_000);
      // A valid 2.2 MB AMC on a 1,023-bone ASF: the joint-pose limit says so, not the allocator.
      let asf = ':root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n:bonedata\n';
      for (let b = 0; b < 1023; ++b)
        asf += `  begin\n    name b${b}\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n    dof rx\n  end\n`;
      asf += ':hierarchy\n  begin\n    root b0\n';
      for (let b = 0; b < 1022; ++b) asf += `    b${b} b${b + 1}\n`;
      const wide = file('wide.asf', asf + '  end\n');
      const oneBone = file(
        'one-bone.amc',
        ':FULLY-SPECIFIED\n:DEGREES\n' + Array.from({ length: 200_000 }, (_, i) => `${i + 1}\nb0 1\n`).join(''),
      );
      expect(expectAlike(['info', oneBone, '--asf', wide], 2).stderr).toContain('more than 16000000 joint poses');
    });

    test('a UTF-8 byte-order mark is skipped in ASF and AMC as in BVH and CSV', () => {
      const asf = file('bom.asf', bom + readFileSync(fixture('tiny.asf'), 'utf8'));
      const amc = file('bom.amc', bom + readFileSync(fixture('tiny.amc'), 'utf8'));
      const plain = expectAlike(['info', fixture('tiny.amc'), '--asf', fixture('tiny.asf')], 0);
      expect(expectAlike(['info', amc, '--asf', asf], 0).stdout).toBe(plain.stdout);
    });
  });

  test('--help texts', () => {
    for (const args of [['--help'], ['segment', '--help'], ['eval', '--help'], ['synth', '--help']]) {
      const native = runNative(args);
      const node = runNode(args);
      expect(node.status).toBe(native.status);
      expect(node.stdout, args.join(' ')).toBe(native.stdout);
    }
  });
});

if (!nativeCli) describe('Node CLI = native CLI', () => test.skip(noNativeMessage, () => {}));
