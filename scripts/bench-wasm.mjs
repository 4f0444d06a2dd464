#!/usr/bin/env node
// Native vs WebAssembly: segments the same files with build/native/motionseg and with the WASM
// module in this Node process, and prints the median times and their ratio.
//
//   node scripts/bench-wasm.mjs [--runs 7] [--module DIR] [--native PATH] [--json FILE]
//
// Time = parse + whole pipeline, as each reports it in timings_ms.total (so neither process
// start-up nor module instantiation is counted), and CPU time. Each side runs once untimed per sequence
// first: V8 compiles WASM functions with its baseline compiler and only optimises those that
// get hot, and a long first call stays in baseline code; the warm-up measures the optimised
// module that a page segmenting repeatedly runs. The cold first run, nearer what one call of
// the Node CLI sees, is reported too. Native and WASM runs alternate, so that load from other
// processes affects both alike. Bar: WASM <= 1.5x native on 86_09. Then the CLI itself, one
// process per command, native against Node (bin/motionseg.cjs), start-up included.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { benchEnv } from './bench-env.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}

const runs = Number(option('runs', '7'));
const moduleDir = path.resolve(option('module', path.join(repo, 'web/generated')));
const native = path.resolve(option('native', path.join(repo, 'build/native/motionseg')));
const jsonOut = option('json', '');
const dataDir = process.env.MOTIONSEG_DATA ?? path.resolve(repo, '../shared/data');

if (!Number.isInteger(runs) || runs < 1) fail(`--runs expects a positive integer, got ${option('runs')}`);
for (const file of [native, path.join(moduleDir, 'motionseg_core.mjs'), path.join(moduleDir, 'motionseg_core.wasm')])
  if (!existsSync(file)) fail(`${file} not found: build first (npm run build, or scripts/build.sh --no-web)`);

function fail(message) {
  console.error(`bench-wasm: ${message}`);
  process.exit(2);
}

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};

// ---- the sequences ----

const scratch = mkdtempSync(path.join(tmpdir(), 'motionseg-bench-'));
process.on('exit', () => rmSync(scratch, { recursive: true, force: true }));

const sequences = [];
const cmu = (name) => ({
  name,
  motion: path.join(dataDir, `cmu86_zhou_aca/${name}.amc`),
  asf: path.join(dataDir, 'cmu86_zhou_aca/86.asf'),
});
for (const name of ['86_01', '86_09']) {
  const s = cmu(name);
  if (existsSync(s.motion) && existsSync(s.asf)) sequences.push(s);
  else console.error(`bench-wasm: skipping ${name}: ${s.motion} not found (set MOTIONSEG_DATA)`);
}
// The synthetic sample, written once by the native CLI so both sides read the same bytes.
{
  const bvh = path.join(scratch, 'synth.bvh');
  const csv = path.join(scratch, 'synth.csv');
  const made = spawnSync(native, ['synth', '--out', bvh, '--labels', csv], { encoding: 'utf8' });
  if (made.status !== 0) fail(`native synth failed: ${made.stderr.trim()}`);
  sequences.push({ name: 'synth', motion: bvh });
}

// ---- the two runners ----

// CPU time as well as wall-clock: on a machine shared with other work the wall-clock ratio
// says more about the neighbours than about WASM. The native CPU time comes from GNU time
// (whole process: start-up and reading the file included) when it is installed.
const gnuTime = existsSync('/usr/bin/time') ? '/usr/bin/time' : null;
// Every timed process runs as on a default machine (bench-env.mjs).
const childEnv = benchEnv();

function runNative(s) {
  const args = ['segment', s.motion, ...(s.asf ? ['--asf', s.asf] : [])];
  const options = { encoding: 'utf8', maxBuffer: 1 << 28, env: childEnv };
  const result = gnuTime ? spawnSync(gnuTime, ['-f', 'MOTIONSEG_CPU %U %S', native, ...args], options) : spawnSync(native, args, options);
  if (result.status !== 0) fail(`native segment ${s.name} failed: ${result.stderr.trim()}`);
  const json = JSON.parse(result.stdout);
  const cpu = /MOTIONSEG_CPU ([\d.]+) ([\d.]+)/.exec(result.stderr);
  return {
    ms: json.timings_ms.total,
    cpuMs: cpu ? (Number(cpu[1]) + Number(cpu[2])) * 1000 : NaN,
    k: json.k,
    segments: json.segments,
    frames: json.frames,
  };
}

const factory = (await import(path.join(moduleDir, 'motionseg_core.mjs'))).default;
const core = await factory({ wasmBinary: readFileSync(path.join(moduleDir, 'motionseg_core.wasm')) });

function runWasm(s) {
  // Bytes read outside the timing, like the native CLI's parse time starts at its own read.
  const text = new Uint8Array(readFileSync(s.motion));
  const asf = s.asf ? new Uint8Array(readFileSync(s.asf)) : '';
  const cpuStart = process.cpuUsage();
  const started = performance.now();
  const motion = core.loadMotion(text, s.motion, asf, s.asf ?? '');
  const parseMs = performance.now() - started;
  try {
    const json = JSON.parse(core.segment(motion, '', parseMs).json);
    const cpu = process.cpuUsage(cpuStart);
    return {
      ms: json.timings_ms.total,
      cpuMs: (cpu.user + cpu.system) / 1000,
      k: json.k,
      segments: json.segments,
      frames: json.frames,
    };
  } finally {
    motion.delete();
  }
}

// ---- measure ----

const rows = [];
for (const s of sequences) {
  process.stderr.write(`${s.name}: warm-up`);
  const coldWasm = runWasm(s);
  const coldNative = runNative(s);
  const nativeMs = [];
  const wasmMs = [];
  const nativeCpu = [];
  const wasmCpu = [];
  let same = JSON.stringify(coldNative.segments) === JSON.stringify(coldWasm.segments) && coldNative.k === coldWasm.k;
  for (let r = 0; r < runs; ++r) {
    process.stderr.write(` ${r + 1}`);
    const n = runNative(s);
    const w = runWasm(s);
    nativeMs.push(n.ms);
    wasmMs.push(w.ms);
    nativeCpu.push(n.cpuMs);
    wasmCpu.push(w.cpuMs);
    same &&= JSON.stringify(n.segments) === JSON.stringify(w.segments) && n.k === w.k;
  }
  process.stderr.write('\n');
  rows.push({
    sequence: s.name,
    frames: coldNative.frames,
    k: coldNative.k,
    nativeMs: median(nativeMs),
    wasmMs: median(wasmMs),
    wasmColdMs: coldWasm.ms,
    ratio: median(wasmMs) / median(nativeMs),
    nativeCpuMs: median(nativeCpu),
    wasmCpuMs: median(wasmCpu),
    cpuRatio: median(wasmCpu) / median(nativeCpu),
    sameSegments: same,
  });
}

// ---- report ----

const header = [
  'sequence',
  'frames',
  'k',
  'native ms',
  'wasm ms',
  'wasm/native',
  'native cpu ms',
  'wasm cpu ms',
  'cpu ratio',
  'wasm cold ms',
  'same segments',
];
const lines = rows.map((r) => [
  r.sequence,
  String(r.frames),
  String(r.k),
  r.nativeMs.toFixed(0),
  r.wasmMs.toFixed(0),
  `${r.ratio.toFixed(2)}x`,
  Number.isNaN(r.nativeCpuMs) ? '-' : r.nativeCpuMs.toFixed(0),
  r.wasmCpuMs.toFixed(0),
  Number.isNaN(r.cpuRatio) ? '-' : `${r.cpuRatio.toFixed(2)}x`,
  r.wasmColdMs.toFixed(0),
  r.sameSegments ? 'yes' : 'NO',
]);
const widths = header.map((h, i) => Math.max(h.length, ...lines.map((l) => l[i].length)));
const format = (cells) => cells.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
console.log(`median of ${runs} after one warm-up run; module ${path.relative(repo, moduleDir) || '.'}`);
console.log(format(header));
console.log(widths.map((w) => '-'.repeat(w)).join('  '));
for (const l of lines) console.log(format(l));

const bar = rows.find((r) => r.sequence === '86_09');
if (bar) {
  const cpu = Number.isNaN(bar.cpuRatio) ? '' : `, CPU time ${bar.cpuRatio.toFixed(2)}x`;
  console.log(`bar (wasm <= 1.5x native on 86_09): ${bar.ratio <= 1.5 ? 'met' : 'NOT met'} (wall-clock ${bar.ratio.toFixed(2)}x${cpu})`);
}

// ---- the CLI as a user runs it: one process per command, wall-clock ----
// bin/motionseg.cjs (the CLI compiled to WebAssembly, web/generated/cli) against the native CLI,
// each command a fresh process: Node's own start-up, loading and compiling the module and
// reading the file all count, as when a script calls `npx motionseg` once per file. Bars (issue
// 19): segment 86_09 <= 1.5x native; info on a small BVH <= 0.1 s.
const nodeCli = path.join(repo, 'bin/motionseg.cjs');
const cliGlue = path.join(repo, 'web/generated/cli/motionseg.js');
// Node's start-up with this machine's NODE_EXTRA_CA_CERTS is printed too.
const extraCerts = process.env.NODE_EXTRA_CA_CERTS;
const wallMs = (command, args, env = childEnv) => {
  const started = performance.now();
  const result = spawnSync(command, args, { encoding: 'utf8', maxBuffer: 1 << 28, env });
  const ms = performance.now() - started;
  if (result.status !== 0) fail(`${command} ${args.join(' ')} failed: ${result.stderr.trim()}`);
  return ms;
};
const cold = [];
const smallBvh = path.join(dataDir, 'bvh_parser_samples_20tab/test_freebvh.bvh');
const s09 = sequences.find((s) => s.name === '86_09');
const commands = [
  ...(s09 ? [{ name: 'segment 86_09', args: ['segment', s09.motion, '--asf', s09.asf] }] : []),
  ...(existsSync(smallBvh) ? [{ name: 'info test_freebvh.bvh (69 frames)', args: ['info', smallBvh] }] : []),
];
if (existsSync(cliGlue) && commands.length) {
  const baseline = [];
  const baselineWithCerts = [];
  for (let r = 0; r < runs; ++r) {
    baseline.push(wallMs(process.execPath, ['-e', '']));
    if (extraCerts) baselineWithCerts.push(wallMs(process.execPath, ['-e', ''], process.env));
  }
  for (const c of commands) {
    const nativeRuns = [];
    const nodeRuns = [];
    for (let r = 0; r < runs; ++r) {
      nativeRuns.push(wallMs(native, c.args));
      nodeRuns.push(wallMs(process.execPath, [nodeCli, ...c.args]));
    }
    cold.push({ command: c.name, nativeMs: median(nativeRuns), nodeMs: median(nodeRuns) });
  }
  console.log('');
  console.log(`the CLI, one process per command (median of ${runs}, wall-clock; node -e '' alone: ${median(baseline).toFixed(0)} ms)`);
  if (extraCerts)
    console.log(`  NODE_EXTRA_CA_CERTS is unset for these runs; with it, node -e '' takes ${median(baselineWithCerts).toFixed(0)} ms`);
  for (const c of cold)
    console.log(
      `  ${c.command.padEnd(36)} native ${c.nativeMs.toFixed(0).padStart(4)} ms  Node ${c.nodeMs.toFixed(0).padStart(4)} ms  ${(c.nodeMs / c.nativeMs).toFixed(2)}x`,
    );
  const segmentRow = cold.find((c) => c.command.startsWith('segment'));
  const infoRow = cold.find((c) => c.command.startsWith('info'));
  if (segmentRow) {
    const ratio = segmentRow.nodeMs / segmentRow.nativeMs;
    console.log(`bar (Node CLI segment 86_09 <= 1.5x native): ${ratio <= 1.5 ? 'met' : 'NOT met'} (${ratio.toFixed(2)}x)`);
  }
  if (infoRow)
    console.log(
      `bar (Node CLI info on a small BVH <= 0.1 s): ${infoRow.nodeMs <= 100 ? 'met' : 'NOT met'} (${(infoRow.nodeMs / 1000).toFixed(2)} s)`,
    );
} else {
  console.error(`bench-wasm: ${cliGlue} or the data not found: the CLI's cold runs are left out`);
}

if (jsonOut) {
  const { writeFileSync } = await import('node:fs');
  writeFileSync(jsonOut, JSON.stringify({ runs, module: moduleDir, rows, cold }, null, 2) + '\n');
}
if (rows.some((r) => !r.sameSegments)) {
  console.error('bench-wasm: native and WASM segmentations differ');
  process.exitCode = 1;
}
