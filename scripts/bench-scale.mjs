#!/usr/bin/env node
// Time and peak memory of `segment` against the length of the take, natively and in Node:
// synthetic takes of 1, 5, 10, 11, 30 and 60 minutes at 120 fps (5-minute synth takes of seeds 1, 2,
// ... played one after the other; each seam is a splice, a cut of the pipeline), each segmented
// once by build/native/motionseg and by bin/motionseg.cjs under GNU time (apt install time).
// Writes docs/scale.md (generated) and prints the table. `npm run bench:scale`.
//
// And in the studio (dist/, built by `npm run build`) in Debian's Chromium: the take given to
// the file input of a freshly opened page, timed until the status says it is segmented, with
// the peak resident memory of the page's renderer process (the module's memory and the file's
// copies in JavaScript); then the page reloaded, timed until the session brings the take back.
//
//   node scripts/bench-scale.mjs [--minutes 1,5,10,11,30,60] [--no-node] [--no-browser]
import { spawnSync } from 'node:child_process';
import { createWriteStream, existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromiumPath, launchChromium, serve, statusSelector } from '../tests/e2e/browser.mjs';
import { benchEnv } from './bench-env.mjs';
import { readmeBlock } from './readme-block.mjs';

const repo = resolve(fileURLToPath(new URL('..', import.meta.url)));
const native = join(repo, 'build/native/motionseg');
const args = process.argv.slice(2);
// 11 minutes: a BVH of about 58 MB, near the 60 MB the studio's restore is held to (issue 27).
const minutes = (args.includes('--minutes') ? args[args.indexOf('--minutes') + 1] : '1,5,10,11,30,60').split(',').map(Number);
const withNode = !args.includes('--no-node');
const dist = join(repo, 'dist');
const withBrowser = !args.includes('--no-browser') && existsSync(chromiumPath) && existsSync(join(dist, 'index.html'));
if (!args.includes('--no-browser') && !withBrowser)
  console.error(`scale: ${chromiumPath} or ${dist}/index.html not found: the browser column is left out`);
const FPS = 120;
const PIECE = 5 * 60 * FPS; // the longest take synth makes

if (!existsSync(native)) throw new Error(`${native} not found: npm run build first`);
if (!existsSync('/usr/bin/time')) throw new Error('needs GNU time: apt install time');
const work = join(tmpdir(), `motionseg-scale-${process.pid}`);
mkdirSync(work, { recursive: true });

/** A take of `frames` frames: synth pieces of seeds 1, 2, ... joined, and their labels joined. */
async function makeTake(frames) {
  const file = join(work, `take_${frames}.bvh`);
  const labels = join(work, `take_${frames}.csv`);
  const out = createWriteStream(file);
  const rows = ['start_frame,end_frame,label'];
  let header = null;
  for (let seed = 1, left = frames; left > 0; seed++) {
    const length = Math.min(PIECE, Math.max(1200, left));
    const piece = join(work, 'piece.bvh');
    const made = spawnSync(native, [
      'synth',
      '--out',
      piece,
      '--labels',
      join(work, 'piece.csv'),
      '--seed',
      String(seed),
      '--frames',
      String(length),
    ]);
    if (made.status !== 0) throw new Error(made.stderr.toString());
    const text = readFileSync(piece, 'latin1');
    const motionAt = text.indexOf('\nFrame Time:');
    const bodyAt = text.indexOf('\n', motionAt + 1) + 1;
    const lines = text
      .slice(bodyAt)
      .split('\n')
      .filter((l) => l.trim());
    const take = lines.slice(0, Math.min(left, lines.length));
    // Labels are 1-based and inclusive (as synth writes them); each piece's moved by what came before.
    const before = frames - left;
    for (const row of readFileSync(join(work, 'piece.csv'), 'utf8').trim().split('\n').slice(1)) {
      const [first, last, label] = row.split(',');
      if (Number(first) <= take.length) rows.push(`${before + Number(first)},${before + Math.min(Number(last), take.length)},${label}`);
    }
    if (header === null) {
      header = text.slice(0, bodyAt).replace(/^Frames:.*$/m, `Frames: ${frames}`);
      out.write(header);
    }
    out.write(take.join('\n') + '\n');
    left -= take.length;
  }
  await new Promise((done) => out.end(done));
  writeFileSync(labels, rows.join('\n') + '\n');
  return { file, labels };
}

/** Wall seconds, peak MB (GNU time's %e and %M) and the scores of one `eval`, or the error's first line. */
function measure(command, commandArgs, env = process.env) {
  const run = spawnSync('/usr/bin/time', ['-f', '@@ %e %M', command, ...commandArgs], { maxBuffer: 1 << 30, env });
  const stderr = run.stderr.toString();
  const match = /@@ ([\d.]+) (\d+)\s*$/.exec(stderr);
  if (run.status !== 0 || !match) return { error: stderr.split('\n')[0] || `exit ${run.status}` };
  const scores = JSON.parse(run.stdout.toString());
  return { seconds: Number(match[1]), mb: Number(match[2]) / 1024, scores };
}

/** Peak resident MB of the renderer processes of the Chromium whose profile is `profile`. */
function rendererPeakMb(profile) {
  let peak = 0;
  for (const pid of readdirSync('/proc').filter((name) => /^\d+$/.test(name))) {
    try {
      const command = readFileSync(`/proc/${pid}/cmdline`, 'utf8');
      if (!command.includes('--type=renderer') || !command.includes(profile)) continue;
      const hwm = /VmHWM:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'));
      if (hwm) peak = Math.max(peak, Number(hwm[1]) / 1024);
    } catch {
      // the process ended meanwhile
    }
  }
  return peak;
}

/** The studio segmenting `file` in a fresh Chromium: wall seconds, the renderer's peak MB and its counts. */
async function measureBrowser(file) {
  let server, context;
  const profile = mkdtempSync(join(tmpdir(), 'motionseg-scale-chromium-'));
  try {
    server = await serve(dist);
    context = await launchChromium(profile);
    const page = await context.newPage();
    const pageErrors = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    await page.waitForSelector(statusSelector('sample.bvh'), { timeout: 120_000 });
    const started = performance.now();
    await page.getByTestId('file-input').setInputFiles(file);
    // A file that does not load leaves the status on the sample and says why in the banner.
    const banner = '[data-testid="error"]:not([hidden])';
    await page.waitForSelector(`${statusSelector(basename(file), ['done', 'failed'])}, ${banner}`, { timeout: 900_000 });
    const seconds = (performance.now() - started) / 1000;
    if (await page.locator(banner).isVisible()) return { error: (await page.locator(banner).textContent()).trim() };
    const text = (await page.getByTestId('status').textContent()).trim();
    const counts = /^(\d+) segments?, (\d+) clusters?/.exec(text);
    if (!counts) return { error: text };
    if (pageErrors.length) return { error: pageErrors[0] };
    const mb = rendererPeakMb(profile);
    if (!mb) return { error: 'no renderer process of this profile found: its memory is unknown' };
    // The session kept (IndexedDB: every open motion's segmentation stored, nothing pending), then
    // the page reloaded: from the page being ready (its load event) to the take shown segmented again.
    const kept = () =>
      page.evaluate(
        () =>
          new Promise((resolve) => {
            if (document.getElementById('session-state')?.dataset.pending !== 'false') return resolve(false);
            const open = indexedDB.open('motionseg-studio');
            open.onerror = () => resolve(false);
            open.onsuccess = () => {
              const db = open.result;
              const count = db.transaction('results').objectStore('results').count();
              count.onsuccess = () => resolve(count.result >= document.querySelectorAll('#motion-select option').length);
              count.onerror = () => resolve(false);
              count.transaction.oncomplete = () => db.close();
            };
          }),
      );
    for (const until = performance.now() + 300_000; !(await kept());) {
      if (performance.now() > until) return { error: 'the session was not kept in 300 s' };
      await page.waitForTimeout(250);
    }
    await page.reload({ waitUntil: 'load' });
    const ready = performance.now();
    const restored = await page
      .waitForSelector(statusSelector(basename(file), ['done']), { timeout: 60_000 })
      .then(() => true)
      .catch(() => false);
    const restoreSeconds = (performance.now() - ready) / 1000;
    if (pageErrors.length) return { error: pageErrors[0] };
    const restore = restored
      ? { restoreSeconds }
      : {
          restoreError: `not back in 60 s: ${(await page.getByTestId('status').textContent()).trim()}; ${(await page.getByTestId('session-notice').textContent()).trim().replace(/\s+/g, ' ')}`,
        };
    return { seconds, mb, segments: Number(counts[1]), k: Number(counts[2]), ...restore };
  } catch (error) {
    return { error: String(error.message ?? error).split('\n')[0] };
  } finally {
    await context?.close();
    server?.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

const rows = [];
for (const m of minutes) {
  const frames = Math.round(m * 60 * FPS);
  const take = await makeTake(frames);
  const evalArgs = ['eval', take.file, '--labels', take.labels];
  const row = { minutes: m, frames, native: measure(native, evalArgs, benchEnv()) };
  // The native CLI puts large blocks on 2 MB pages unless GLIBC_TUNABLES is set (docs/cli.md,
  // "Memory pages"); an empty one measures it on 4 KB pages, for comparison.
  row.smallPages = measure(native, evalArgs, benchEnv({ GLIBC_TUNABLES: '' }));
  if (withNode) row.node = measure('node', [join(repo, 'bin/motionseg.cjs'), ...evalArgs], benchEnv());
  // The same segmentation everywhere; a difference is a bug, and shown.
  const sameCuts = (r, why) => {
    if (r?.scores && row.native.scores && JSON.stringify(r.scores.reported_cuts) !== JSON.stringify(row.native.scores.reported_cuts))
      r.error = why;
  };
  sameCuts(row.node, 'cuts differ from native');
  sameCuts(row.smallPages, 'cuts differ from 2 MB pages');
  if (withBrowser) {
    // The studio shows counts only: its segments are the native cuts (changes of cluster) plus one.
    row.browser = await measureBrowser(take.file);
    const nativeSegments = row.native.scores && row.native.scores.cuts + 1;
    if (!row.browser.error && row.native.scores && (row.browser.k !== row.native.scores.k || row.browser.segments !== nativeSegments))
      row.browser.error = `${row.browser.segments} segments, k ${row.browser.k}; native ${nativeSegments}, k ${row.native.scores.k}`;
  }
  rmSync(take.file);
  rmSync(take.labels);
  rows.push(row);
  const brief = (r) => r && { ...r, scores: r.scores && { accuracy: r.scores.accuracy, k: r.scores.k } };
  console.error(
    `scale: ${m} min: ${JSON.stringify({ ...row, native: brief(row.native), smallPages: brief(row.smallPages), node: brief(row.node) })}`,
  );
}
rmSync(work, { recursive: true, force: true });

const cell = (r, key) => (r.error ? `fails: ${r.error.slice(0, 60)}` : key === 'seconds' ? r.seconds.toFixed(1) : Math.round(r.mb));
const perMinute = (r, m) => (r.error ? '–' : (r.seconds / m).toFixed(2));
const quality = (r) => {
  if (r.error) return '– | – |';
  const s = r.scores;
  return `${s.accuracy.toFixed(3)} / ${s.precision.toFixed(3)} / ${s.recall.toFixed(3)} | ${s.k}/${s.k_true} |`;
};
const lines = [
  '| minutes | frames | native s | native MB | native s per minute | native s, 4 KB pages | accuracy / precision / recall | k |' +
    (withNode ? ' Node s | Node MB | Node / native |' : '') +
    (withBrowser ? ' studio s | studio MB | studio restore s |' : ''),
  '|---:|---:|---:|---:|---:|---:|---:|---:|' + (withNode ? '---:|---:|---:|' : '') + (withBrowser ? '---:|---:|---:|' : ''),
  ...rows.map(
    (r) =>
      `| ${r.minutes} | ${r.frames} | ${cell(r.native, 'seconds')} | ${cell(r.native, 'mb')} | ${perMinute(r.native, r.minutes)} | ${cell(r.smallPages, 'seconds')} | ${quality(r.native)}` +
      (withNode
        ? ` ${cell(r.node, 'seconds')} | ${cell(r.node, 'mb')} | ${r.node.error || r.native.error ? '–' : (r.node.seconds / r.native.seconds).toFixed(2) + '×'} |`
        : '') +
      (withBrowser
        ? ` ${cell(r.browser, 'seconds')} | ${cell(r.browser, 'mb')} | ${r.browser.error ? '–' : (r.browser.restoreError ?? r.browser.restoreSeconds.toFixed(1))} |`
        : ''),
  ),
];
const table = lines.join('\n');
console.log(table);
// Whether the 2 MB pages happen depends on the machine: glibc 2.35 or later, and the kernel's
// transparent huge pages in "madvise" or "always" mode ("always" gives them to the 4 KB column too).
const hugePageMode = (() => {
  try {
    return /\[(\w+)\]/.exec(readFileSync('/sys/kernel/mm/transparent_hugepage/enabled', 'utf8'))?.[1] ?? 'unknown';
  } catch {
    return 'unknown';
  }
})();
const glibc = process.report?.getReport().header.glibcVersionRuntime ?? 'unknown';
writeFileSync(
  join(repo, 'docs/scale.md'),
  `# Time and memory against the length of the take

Generated by \`npm run bench:scale\` (scripts/bench-scale.mjs) on ${new Date().toISOString().slice(0, 10)}; never edited by hand.
\`eval\` (segment, then score against the joined labels) with the default parameters on synthetic takes
at 120 fps (5-minute takes of seeds 1, 2, ... joined; each seam a splice), one run each, wall-clock
seconds and peak resident memory under GNU time; Node is bin/motionseg.cjs, the same CLI in
WebAssembly (its memory includes Node's own; its cuts are checked equal to native's). Every length
keeps 30 reduced frames per second; past 6,000 reduced frames (about 3.3 minutes) ACA's centres are sampled
(docs/pipeline.md, stage 7), so an iteration costs the same per minute at any length. What still
varies per minute is the number of ACA iterations (3 to 6 here). Natively, large blocks are on 2 MB
pages (docs/cli.md, "Memory pages"); "4 KB pages" is the same run with \`GLIBC_TUNABLES=\` (same cuts).
This machine: glibc ${glibc}, transparent huge pages "${hugePageMode}".
"Studio" is the page in Debian's Chromium (headless): the file given to its file input, timed until the
status says it is segmented (reading the file, the worker, the plots), and the peak resident memory of
the page's renderer process, which holds WebAssembly's memory (at most 2 GB) and the file's copies in
JavaScript; its segment and cluster counts are checked equal to native's. "Studio restore" is the
same page reloaded once the session is kept: from the page being ready (its load event) to the take
shown segmented again from the browser's storage (its bytes read and parsed again, its segmentation
as it was).

${table}
`,
);
readmeBlock(
  'bench-scale',
  `Generated by \`npm run bench:scale\` on ${new Date().toISOString().slice(0, 10)} ([docs/scale.md](docs/scale.md)):\n\n${table}`,
);
