#!/usr/bin/env node
// motionseg in Node: the same commands, flags, JSON (byte for byte) and exit codes as the
// native CLI (wasm/cli), running the WebAssembly build (web/generated/motionseg_core.*).
// Exit 0 on success, 2 on bad input with one "file:line: message" line on stderr, 1 on an
// internal error.
import { readFile, stat, writeFile } from 'node:fs/promises';
import { performance } from 'node:perf_hooks';

const USAGE =
  'usage: motionseg COMMAND [options]\n' +
  '  info MOTION [--asf ASF]                        skeleton, frames, key joints (JSON)\n' +
  '  positions MOTION [--asf ASF] --frame N         world joint positions (JSON)\n' +
  '  synth --out FILE.bvh --labels FILE.csv [--seed N] [--frames N]\n' +
  '  segment MOTION [--asf ASF] [--k 5] [--nmax 60] [--clusters 0] [...]\n' +
  '  eval MOTION [--asf ASF] --labels TRUTH.csv [segment options]\n' +
  '  bench [--manifest bench/manifest.json] [--data DIR] [--out DIR]\n';

/** The native CLI's InputError: the message is the whole stderr line. */
class InputError extends Error {
  constructor(file, line, message) {
    super(`${file}:${line}: ${message}`);
    this.name = 'InputError';
  }
}

// ---- arguments (wasm/cli/args.cpp) ----

function parseArgs(argv, switches) {
  const args = { positional: [], flags: new Map() };
  for (let i = 0; i < argv.length; ++i) {
    const token = argv[i];
    if (token.startsWith('--') && token.length > 2) {
      const name = token.slice(2);
      const eq = name.indexOf('=');
      if (eq >= 0) {
        args.flags.set(name.slice(0, eq), name.slice(eq + 1));
      } else if (switches.includes(name)) {
        args.flags.set(name, '');
      } else {
        if (i + 1 >= argv.length) throw new InputError('arguments', 0, `--${name} expects a value`);
        args.flags.set(name, argv[++i]);
      }
    } else {
      args.positional.push(token);
    }
  }
  return args;
}

const has = (args, name) => args.flags.has(name);
const get = (args, name, fallback = '') => (args.flags.has(name) ? args.flags.get(name) : fallback);

function require_(args, name) {
  const value = args.flags.get(name);
  if (value === undefined || value === '') throw new InputError('arguments', 0, `missing --${name}`);
  return value;
}

// strtol(…, 10) over the whole string, within int range.
function getInt(args, name, fallback) {
  if (!args.flags.has(name)) return fallback;
  const text = args.flags.get(name);
  const match = /^[ \t\n\v\f\r]*([+-]?\d+)$/.exec(text);
  const value = match ? Number(match[1]) : NaN;
  if (!match || !(value >= -2147483647 && value <= 2147483647))
    throw new InputError('arguments', 0, `--${name} expects an integer, got '${text}'`);
  return value;
}

// strtod over the whole string: decimal or hexadecimal floats, inf/infinity, nan.
function getDouble(args, name, fallback) {
  if (!args.flags.has(name)) return fallback;
  const text = args.flags.get(name);
  const body = text.replace(/^[ \t\n\v\f\r]+/, '');
  let value = NaN;
  let ok = false;
  if (/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(body)) {
    value = Number(body);
    ok = true;
  } else if (/^[+-]?(inf|infinity)$/i.test(body)) {
    value = body.startsWith('-') ? -Infinity : Infinity;
    ok = true;
  } else if (/^[+-]?nan$/i.test(body)) {
    ok = true;
  } else if (/^[+-]?0x[0-9a-f]+$/i.test(body)) {
    value = (body.startsWith('-') ? -1 : 1) * parseInt(body.replace(/^[+-]?0x/i, ''), 16);
    ok = true;
  }
  if (text === '' || !ok) throw new InputError('arguments', 0, `--${name} expects a number, got '${text}'`);
  return value;
}

// ---- files (wasm/src/motion_io.cpp readFile) ----

const MAX_FILE_BYTES = 2 ** 30;
const ERRNO_TEXT = {
  ENOENT: 'No such file or directory',
  EACCES: 'Permission denied',
  EPERM: 'Operation not permitted',
  ENOTDIR: 'Not a directory',
  ELOOP: 'Too many levels of symbolic links',
  ENAMETOOLONG: 'File name too long',
  EMFILE: 'Too many open files',
  EISDIR: 'Is a directory',
  EROFS: 'Read-only file system',
  ENOSPC: 'No space left on device',
};

async function readInput(path) {
  let info = null;
  try {
    info = await stat(path);
  } catch {
    // reported by the open below, with its errno
  }
  if (info?.isDirectory()) throw new InputError(path, 0, 'is a directory, expected a file');
  if (info && info.size > MAX_FILE_BYTES) throw new InputError(path, 0, 'file is larger than the 1 GiB limit');
  try {
    return new Uint8Array(await readFile(path));
  } catch (error) {
    const text = ERRNO_TEXT[error.code];
    if (text) throw new InputError(path, 0, `cannot open: ${text}`);
    throw new InputError(path, 0, 'read error');
  }
}

// ---- the module ----

async function loadCore() {
  const glue = new URL('../web/generated/motionseg_core.mjs', import.meta.url);
  const wasm = new URL('../web/generated/motionseg_core.wasm', import.meta.url);
  let factory, wasmBinary;
  try {
    factory = (await import(glue.href)).default;
    wasmBinary = await readFile(wasm);
  } catch (error) {
    throw new Error(`the WebAssembly module is not built (${error.message}); run npm run build`);
  }
  return factory({ wasmBinary });
}

// Reads MOTION (and --asf) and loads it: native loadMotionFiles. Returns the motion and the
// time spent, which `segment` reports as timings_ms.parse as the native CLI does.
async function loadMotionFiles(core, motionPath, asfPath) {
  const start = performance.now();
  const text = await readInput(motionPath);
  const asfText = asfPath ? await readInput(asfPath) : '';
  const motion = core.loadMotion(text, motionPath, asfText, asfPath || '');
  return { motion, parseMs: performance.now() - start };
}

function motionArgument(args, command) {
  if (args.positional.length !== 1)
    throw new InputError(
      'arguments',
      0,
      `${command} expects one MOTION file (BVH, or AMC with --asf ASF), got ${args.positional.length}`,
    );
  return args.positional[0];
}

function print(json) {
  process.stdout.write(json + '\n');
}

// ---- progress bar (stderr), as wasm/cli/cmd_segment.cpp draws it ----

function progressBar(enabled) {
  if (!enabled) return undefined;
  const width = 30;
  let lastStage = '';
  let lastPercent = -1;
  return (stage, fraction) => {
    const percent = Math.floor(Math.min(1, Math.max(0, fraction)) * 100);
    if (stage === lastStage && percent === lastPercent) return;
    lastStage = stage;
    lastPercent = percent;
    const filled = Math.floor((percent * width) / 100);
    process.stderr.write(
      `\r${stage.padEnd(8)} [${'#'.repeat(filled)}${'-'.repeat(width - filled)}] ${String(percent).padStart(3)}%`,
    );
  };
}

// ---- commands ----

async function commandInfo(core, args) {
  const path = motionArgument(args, 'info');
  const { motion } = await loadMotionFiles(core, path, get(args, 'asf'));
  try {
    print(motion.info());
  } finally {
    motion.delete();
  }
  return 0;
}

async function commandPositions(core, args) {
  const path = motionArgument(args, 'positions');
  const frame = getInt(args, 'frame', -1);
  if (!has(args, 'frame')) throw new InputError('arguments', 0, 'positions needs --frame N (0-based)');
  const { motion } = await loadMotionFiles(core, path, get(args, 'asf'));
  try {
    print(motion.positionsJson(frame));
  } finally {
    motion.delete();
  }
  return 0;
}

// Every flag but the non-parameter ones becomes a parameter with its text as value; the core
// (paramsFromJson) is the only place that checks them, for both CLIs.
function paramsJsonFromFlags(args) {
  const params = {};
  for (const [name, value] of args.flags)
    if (name !== 'asf' && name !== 'labels' && name !== 'progress' && name !== 'help') params[name] = value;
  return JSON.stringify(params);
}

function motionPath(args, command) {
  return motionArgument(args, command);
}

// Parameters are checked before the (slow) load, so a typo fails at once.
async function loadAndSegment(core, args, command) {
  const path = motionPath(args, command);
  const params = paramsJsonFromFlags(args);
  core.checkParams(params);
  const { motion, parseMs } = await loadMotionFiles(core, path, get(args, 'asf'));
  try {
    const progress = has(args, 'progress');
    const result = core.segment(motion, params, parseMs, progressBar(progress));
    if (progress) process.stderr.write('\n');
    return result.json;
  } finally {
    motion.delete();
  }
}

const SEGMENT_HELP =
  'usage: motionseg segment MOTION [--asf ASF] [--progress] [--k 5] [--nmax 60] [--clusters 0]\n' +
  '         [--downsample 0] [--merge -1] [--max-run 5] [--bandwidth 1] [--iterations 20]\n' +
  '         [--velocity-weight -1]\n' +
  'prints {frames, fps, k, segments:[{start,end,cluster}], initial, params, timings_ms}\n';

const EVAL_HELP =
  'usage: motionseg eval MOTION [--asf ASF] --labels TRUTH.csv [segment options]\n' +
  'prints {accuracy, precision, recall, k, k_true, cuts, true_cuts, correct_cuts, ...,\n' +
  '        initial:{the same for the CFSFDP segmentation}}\n';

async function commandSegment(core, args) {
  if (has(args, 'help')) {
    process.stdout.write(SEGMENT_HELP);
    return 0;
  }
  print(await loadAndSegment(core, args, 'segment'));
  return 0;
}

async function commandEval(core, args) {
  if (has(args, 'help')) {
    process.stdout.write(EVAL_HELP);
    return 0;
  }
  motionPath(args, 'eval');
  const labelsPath = require_(args, 'labels');
  // The truth is read first: a bad CSV should not cost a whole segmentation.
  const labels = await readInput(labelsPath);
  const truth = JSON.parse(core.parseLabels(labels, labelsPath));
  const result = JSON.parse(await loadAndSegment(core, args, 'eval'));
  const truthEnd = truth[truth.length - 1].end;
  if (truthEnd !== result.frames)
    throw new InputError(
      labelsPath,
      0,
      `the labels cover frames 1..${truthEnd} but ${args.positional[0]} has ${result.frames} frames`,
    );
  print(
    core.evaluate(
      JSON.stringify(result.segments),
      JSON.stringify(result.initial.segments),
      labels,
      labelsPath,
      result.frames,
      result.fps,
    ),
  );
  return 0;
}

const SYNTH_HELP =
  'usage: motionseg synth --out FILE.bvh --labels FILE.csv [--seed N] [--frames N]\n' +
  '  --seed N     any integer 0..18446744073709551615 (default 1); the same seed gives\n' +
  '               the same bytes on every platform\n' +
  '  --frames N   length at 120 fps, 1200..36000 (default 3600 = 30 s)\n';
const SYNTH_MIN_FRAMES = 1200;
const SYNTH_MAX_FRAMES = 36000;

function parseSeed(text) {
  const ok = /^[0-9]{1,20}$/.test(text) && BigInt(text) <= 18446744073709551615n;
  if (!ok)
    throw new InputError('arguments', 0, `--seed expects an integer from 0 to 18446744073709551615, got '${text}'`);
  return text;
}

async function commandSynth(core, args) {
  if (has(args, 'help')) {
    process.stdout.write(SYNTH_HELP);
    return 0;
  }
  // A mistyped option (--frame, --seeds) would otherwise be ignored without a word.
  const known = ['out', 'labels', 'seed', 'frames'];
  for (const name of args.flags.keys())
    if (!known.includes(name)) throw new InputError('arguments', 0, `synth: unknown option --${name}`);
  if (args.positional.length)
    throw new InputError('arguments', 0, `synth takes no MOTION file, got '${args.positional[0]}'`);
  const bvhPath = require_(args, 'out');
  const labelsPath = require_(args, 'labels');
  if (bvhPath === labelsPath)
    throw new InputError('arguments', 0, `--out and --labels name the same file '${bvhPath}'`);
  const seed = has(args, 'seed') ? parseSeed(get(args, 'seed')) : '1';
  const frames = getInt(args, 'frames', 0);
  if (has(args, 'frames') && (frames < SYNTH_MIN_FRAMES || frames > SYNTH_MAX_FRAMES))
    throw new InputError(
      'arguments',
      0,
      `--frames must be between ${SYNTH_MIN_FRAMES} and ${SYNTH_MAX_FRAMES}, got ${get(args, 'frames')}`,
    );
  const sample = core.synth(seed, frames, bvhPath, labelsPath);
  await writeOutput(bvhPath, sample.bvh);
  await writeOutput(labelsPath, sample.labels);
  print(sample.summary);
  return 0;
}

async function writeOutput(path, text) {
  try {
    await writeFile(path, text);
  } catch (error) {
    const reason = ERRNO_TEXT[error.code] ?? error.message;
    throw new InputError(path, 0, `cannot create the file: ${reason}`);
  }
}

async function commandBench() {
  throw new InputError('arguments', 0, 'bench runs natively: use build/native/motionseg bench (npm run bench)');
}

async function main(argv) {
  if (argv.length < 1 || argv[0] === '--help' || argv[0] === '-h') {
    (argv.length < 1 ? process.stderr : process.stdout).write(USAGE);
    return argv.length < 1 ? 2 : 0;
  }
  const commands = {
    info: commandInfo,
    positions: commandPositions,
    synth: commandSynth,
    segment: commandSegment,
    eval: commandEval,
    bench: commandBench,
  };
  const command = Object.hasOwn(commands, argv[0]) ? commands[argv[0]] : undefined;
  if (!command) {
    process.stderr.write(`arguments:0: unknown command '${argv[0]}'\n${USAGE}`);
    return 2;
  }
  try {
    const args = parseArgs(argv.slice(1), ['progress', 'help']);
    const core = await loadCore();
    return await command(core, args);
  } catch (error) {
    // The module's Errors carry the native CLI's stderr line as their message.
    if (error?.name === 'InputError') {
      process.stderr.write(`${error.message}\n`);
      return 2;
    }
    if (error?.name === 'OutOfMemory') {
      process.stderr.write(`${error.message}\n`);
      return 1;
    }
    const message = error?.name === 'InternalError' ? error.message : `motionseg: internal error: ${error?.message ?? error}`;
    process.stderr.write(`${message}\n`);
    return 1;
  }
}

// Flush stdout before exiting: large JSON documents are written asynchronously to pipes.
const code = await main(process.argv.slice(2));
process.exitCode = code;
