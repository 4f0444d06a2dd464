// `batch -j N` in Node. WebAssembly has no child processes, so this runs N Node processes of
// the CLI, each on one shard of the list (--shard, composed with the user's own) appending to
// one results file, then prints that file's summary (`batch --summary`). Lines of one write
// each, appended (O_APPEND), do not interleave. Returns false when the arguments ask for one
// process (then the CLI runs as it is, and reports any bad argument itself).
'use strict';
const { spawn, spawnSync } = require('node:child_process');
const { mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } = require('node:fs');
const os = require('node:os');
const path = require('node:path');

/** The value of -j N, -jN or --jobs N (the cores when none; null when malformed). */
function jobsOf(args) {
  for (let i = 0; i < args.length; ++i) {
    if (args[i] === '-j' || args[i] === '--jobs') return /^\d+$/.test(args[i + 1] ?? '') ? Number(args[i + 1]) : null;
    if (/^-j\d+$/.test(args[i])) return Number(args[i].slice(2));
  }
  return os.availableParallelism?.() ?? os.cpus().length;
}

/** args without `flag` and its value (and -jN for --jobs). */
function without(args, flag) {
  const kept = [];
  for (let i = 0; i < args.length; ++i) {
    if (args[i] === flag || (flag === '--jobs' && args[i] === '-j')) ++i;
    else if (!(flag === '--jobs' && /^-j\d+$/.test(args[i]))) kept.push(args[i]);
  }
  return kept;
}

function valueOf(args, flag) {
  const i = args.indexOf(flag);
  return i >= 0 ? args[i + 1] : undefined;
}

module.exports = function parallelBatch(cli, args) {
  if (args.includes('--summary') || args.includes('--help')) return false;
  const jobs = jobsOf(args);
  const userShard = /^(\d+)\/(\d+)$/.exec(valueOf(args, '--shard') ?? '1/1');
  const out = valueOf(args, '--out');
  if (!jobs || jobs < 2 || jobs > 256 || !userShard || (args.includes('--out') && !out)) return false;
  const [shard, shards] = [Number(userShard[1]), Number(userShard[2])];
  if (shard < 1 || shard > shards) return false;

  const scratch = out ? null : mkdtempSync(path.join(os.tmpdir(), 'motionseg-batch-'));
  const results = out ?? path.join(scratch, 'results.jsonl');
  try {
    writeFileSync(results, '', { flag: 'a' }); // there even if every shard is empty
  } catch {
    return false; // the CLI says why it cannot append to it
  }
  const sizeBefore = statSync(results).size;
  let rest = args;
  for (const flag of ['--jobs', '--shard', '--out']) rest = without(rest, flag);
  const started = performance.now();
  // The children's stderr, a line at a time: progress lines name their file, and a message that
  // every child gives alike (a bad argument) is shown once.
  const shown = new Set();
  const showOnce = (line) => {
    if (shown.has(line)) return;
    shown.add(line);
    process.stderr.write(line + '\n');
  };
  let worst = 0;
  let running = jobs;
  const finish = () => {
    if (worst === 2 && statSync(results).size === sizeBefore) {
      // Refused before any file was done (a bad argument, said once above): nothing to sum up.
      if (scratch) rmSync(scratch, { recursive: true, force: true });
      process.exitCode = 2;
      return;
    }
    // The lines went to the results file; without --out they are printed as one run prints them.
    if (!out) process.stdout.write(readFileSync(results, 'utf8'));
    const summary = spawnSync(process.execPath, [cli, 'batch', '--summary', results], { encoding: 'utf8' });
    (out ? process.stdout : process.stderr).write(summary.stdout);
    process.stderr.write(summary.stderr);
    process.stderr.write(`batch: ${jobs} Node processes, ${((performance.now() - started) / 1000).toFixed(1)} s\n`);
    if (scratch) rmSync(scratch, { recursive: true, force: true });
    // 2 when a file failed (in this run or left failed by an earlier one), 1 when a process did.
    const statuses = [worst, summary.status ?? 1];
    process.exitCode = statuses.includes(1) ? 1 : Math.max(...statuses);
  };
  for (let j = 0; j < jobs; ++j) {
    // The user's shard split again in `jobs`: index ≡ shard-1 + shards*j (mod shards*jobs).
    const part = `${shard + shards * j}/${shards * jobs}`;
    const child = spawn(process.execPath, [cli, 'batch', ...rest, '--shard', part, '-j', '1', '--out', results], {
      stdio: ['ignore', 'ignore', 'pipe'],
    });
    let pending = '';
    child.stderr.setEncoding('utf8');
    child.stderr.on('data', (text) => {
      const lines = (pending + text).split('\n');
      pending = lines.pop();
      lines.forEach(showOnce);
    });
    child.on('close', (code, signal) => {
      if (pending) showOnce(pending);
      worst = Math.max(worst, signal ? 1 : (code ?? 1));
      if (--running === 0) finish();
    });
  }
  return true;
};
