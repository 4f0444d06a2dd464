// End-to-end cases for tests/e2e/run.mjs. Each case gets a fresh page at 1280x720 (the #27 cases
// again at 1920x1080: run.mjs runsAtBothSizes); the runner fails a case that logged a console
// error. Cases with needsData read /work/shared/data in place (never copied) and are skipped
// without it.

import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { strFromU8, unzipSync } from 'fflate';
import { statusSelector } from './browser.mjs';

const STATUS_DONE = /^\d+ segments?, \d+ clusters?, \d+(\.\d+)? m?s/;

function assert(condition, message) {
  if (!condition) throw new Error(message);
}

/** Waits until the status says a segmentation of `motion` finished. */
async function waitSegmented(page, motion, timeout = 120_000) {
  const status = page.getByTestId('status');
  await page.waitForSelector(statusSelector(motion), { timeout });
  const text = (await status.textContent()).trim();
  assert(STATUS_DONE.test(text), `status should read "N segments, K clusters, T s", got "${text}"`);
  return text;
}

async function openSample(page, baseUrl) {
  await page.goto(baseUrl);
  await waitSegmented(page, 'sample.bvh');
}

/**
 * A synthetic take of `frames` frames at 120 fps, NAME.bvh, made by the native CLI the build puts
 * beside the tests (`motionseg synth`), opened in the studio and segmented there; returns the
 * native CLI's own `segment` of it, to compare with.
 */
async function openSynthTake(page, name, frames, timeout, seed = 1, segmentArgs = []) {
  const cli = fileURLToPath(new URL('../../build/native/motionseg', import.meta.url));
  const dir = mkdtempSync(join(tmpdir(), `motionseg-${name}-`));
  try {
    const bvh = join(dir, `${name}.bvh`);
    const made = spawnSync(
      cli,
      ['synth', '--out', bvh, '--labels', join(dir, `${name}.csv`), '--frames', String(frames), '--seed', String(seed)],
      {
        encoding: 'utf8',
      },
    );
    assert(made.status === 0, `motionseg synth failed: ${made.stderr}`);
    const native = JSON.parse(spawnSync(cli, ['segment', bvh, ...segmentArgs], { encoding: 'utf8', maxBuffer: 1 << 26 }).stdout);
    await page.getByTestId('file-input').setInputFiles(bvh);
    await waitSegmented(page, `${name}.bvh`, timeout);
    return native;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

async function rows(page) {
  return page.getByTestId('segment-row').count();
}

/** [start, end] of every segment row (0-based, end exclusive, as the table shows them). */
async function rowRanges(page) {
  return page.$$eval('[data-testid="segment-row"]', (trs) =>
    trs.map((tr) => [
      Number(tr.querySelector('[data-field="start"]').textContent),
      Number(tr.querySelector('[data-field="end"]').textContent),
    ]),
  );
}

async function frameCounter(page) {
  const text = await page.getByTestId('frame-counter').textContent();
  const m = /frame (\d+) \/ (\d+)/.exec(text);
  assert(m, `frame counter should read "frame F / N", got "${text}"`);
  return { frame: Number(m[1]), last: Number(m[2]) };
}

/**
 * What the WebGL canvas shows, read from its pixels: how many something was drawn on (the
 * background is transparent), and the box of the skeleton's joints (the lit near-white spheres;
 * the grid's lines are darker) in canvas pixels with the canvas size, null when none is drawn.
 */
async function viewerPixels(page) {
  return page.evaluate(() => {
    const gl = document.querySelector('#viewer canvas');
    const c = document.createElement('canvas');
    c.width = gl.width;
    c.height = gl.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(gl, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let [painted, minX, minY, maxX, maxY, count] = [0, Infinity, Infinity, -1, -1, 0];
    for (let y = 0; y < c.height; y++)
      for (let x = 0; x < c.width; x++) {
        const i = (y * c.width + x) * 4;
        if (d[i + 3] > 0) painted++;
        if (d[i + 3] > 200 && d[i] > 140 && d[i + 1] > 140 && d[i + 2] > 140) {
          count++;
          minX = Math.min(minX, x);
          maxX = Math.max(maxX, x);
          minY = Math.min(minY, y);
          maxY = Math.max(maxY, y);
        }
      }
    return { painted, joints: count < 20 ? null : { minX, minY, maxX, maxY, width: c.width, height: c.height } };
  });
}

const paintedPixels = async (page) => (await viewerPixels(page)).painted;
const jointsBox = async (page) => (await viewerPixels(page)).joints;

export const cases = [
  {
    name: 'opens on the built-in sample, segmented and scored',
    async run({ page, baseUrl, artefacts }) {
      await openSample(page, baseUrl);
      const n = await rows(page);
      assert(n >= 2, `the sample should have several segment rows, got ${n}`);
      const ranges = await rowRanges(page);
      assert(ranges[0][0] === 0, 'the first segment starts at frame 0');
      for (let i = 1; i < ranges.length; i++) assert(ranges[i][0] === ranges[i - 1][1], `segments ${i} and ${i + 1} must touch`);
      const { last } = await frameCounter(page);
      assert(ranges[ranges.length - 1][1] === last + 1, 'the segments cover every frame');
      const metrics = await page.getByTestId('metrics').textContent();
      assert(
        /accuracy/.test(metrics) && /Final/.test(metrics) && /Initial/.test(metrics),
        `metrics should show initial and final scores, got "${metrics}"`,
      );
      // Each stage's gain: Initial, then ACA before the cut refinement, then Final.
      const stages = await page.$$eval('[data-testid="metrics"] tbody tr', (trs) => trs.map((tr) => tr.dataset.stage));
      assert(stages.join() === 'initial,aca,final', `metrics rows by stage: ${stages}`);
      assert((await page.locator('.uplot').count()) === 4, 'four uPlot plots (decision graph, weights, energy, cut decision)');
      // The weights plot says how k was found: the candidates before the inflection, plus splits.
      const weightsTitle = await page.locator('#plot-weights .u-title').textContent();
      const found = /k = (\d+)(?: \((\d+) at the inflection)?/.exec(weightsTitle);
      assert(found, `the weights plot should state k, got "${weightsTitle}"`);
      if (found[2]) {
        const split = Number(/(\d+) split off/.exec(weightsTitle)?.[1] ?? 0);
        assert(split > 0, `the title names a step besides the inflection: "${weightsTitle}"`);
        assert(Number(found[1]) === Number(found[2]) + split, `k = inflection + splits: "${weightsTitle}"`);
      }
      await page.waitForTimeout(300);
      const painted = await paintedPixels(page);
      assert(painted > 500, `the skeleton should be drawn in the WebGL canvas (${painted} painted pixels)`);
      // The viewer and the timeline fit the first screen at 1280x720.
      const timelineBox = await page.getByTestId('timeline').boundingBox();
      assert(
        timelineBox && timelineBox.y + timelineBox.height <= 720,
        `the timeline should be visible without scrolling (bottom at ${timelineBox?.y + timelineBox?.height})`,
      );
      await page.screenshot({ path: join(artefacts, 'studio-sample-1280x720.png') });
      await page.screenshot({ path: join(artefacts, 'studio-sample-full.png'), fullPage: true });
      // A narrow laptop window: one column, nothing wider than the window.
      await page.setViewportSize({ width: 860, height: 800 });
      await page.waitForTimeout(200);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert(overflow <= 0, `no horizontal scrolling at 860 px (${overflow} px too wide)`);
      await page.screenshot({ path: join(artefacts, 'studio-sample-860.png'), fullPage: true });
    },
  },
  {
    name: 'keyboard: space plays, K pauses, arrows step, ] jumps to the next cut',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      await page.locator('body').click({ position: { x: 5, y: 700 } });
      const before = (await frameCounter(page)).frame;
      await page.keyboard.press('Space');
      await page.waitForTimeout(400);
      await page.keyboard.press('k');
      const played = (await frameCounter(page)).frame;
      assert(played > before, `Space should play (frame ${before} -> ${played})`);
      await page.keyboard.press('ArrowRight');
      assert((await frameCounter(page)).frame === played + 1, 'ArrowRight steps one frame');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowLeft');
      assert((await frameCounter(page)).frame === played - 1, 'ArrowLeft steps back one frame');
      await page.keyboard.press('Home');
      await page.keyboard.press(']');
      const ranges = await rowRanges(page);
      assert((await frameCounter(page)).frame === ranges[1][0], `] should jump to the first cut (${ranges[1][0]})`);
      await page.keyboard.press('[');
      assert((await frameCounter(page)).frame === 0, '[ should jump back to the start');
      // L twice: forward at 2x.
      await page.keyboard.press('l');
      await page.keyboard.press('l');
      assert((await page.locator('#speed-value').textContent()).startsWith('2.0'), 'L L plays at 2x');
      await page.keyboard.press('k');
    },
  },
  {
    name: 'timeline: click seeks, hover shows the segment, wheel zooms',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const canvas = page.locator('#timeline-canvas');
      const box = await canvas.boundingBox();
      await page.mouse.click(box.x + 78 + (box.width - 78) * 0.5, box.y + 40);
      const { frame, last } = await frameCounter(page);
      assert(Math.abs(frame - last / 2) <= last * 0.02, `a click in the middle seeks to the middle (${frame} of ${last})`);
      await page.mouse.move(box.x + 78 + (box.width - 78) * 0.25, box.y + 40);
      const tip = page.locator('#timeline-tooltip');
      await tip.waitFor({ state: 'visible' });
      assert(/frames \d+–\d+/.test(await tip.textContent()), 'the tooltip gives the segment frames');
      await page.mouse.wheel(0, -400);
      await page.waitForTimeout(100);
      // Zoomed in: the full motion no longer fits, so the axis shows finer ticks; check via a second click.
      await page.mouse.click(box.x + box.width - 2, box.y + 40);
      const zoomed = (await frameCounter(page)).frame;
      assert(zoomed < last - 5, `after zooming in, the right edge is no longer the last frame (${zoomed} of ${last})`);
      // Double-click plays that segment once, as a loop range.
      await page.getByRole('button', { name: 'Fit' }).click();
      const ranges = await rowRanges(page);
      const [a, b] = ranges[1];
      await page.mouse.dblclick(box.x + 78 + ((a + b) / 2 / (last + 1)) * (box.width - 78), box.y + 30);
      const range = await page.locator('#loop-range').textContent();
      assert(range === `range ${a}–${b - 1}`, `double-click plays segment 2 (${a}–${b - 1}), range shows "${range}"`);
      await page.keyboard.press('k');
    },
  },
  {
    name: 'edits: merge, split at the playhead, rename a cluster',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const n = await rows(page);
      await page.getByTestId('merge').first().click();
      assert((await rows(page)) === n - 1, 'merge removes one row');
      let ranges = await rowRanges(page);
      const mid = Math.floor((ranges[0][0] + ranges[0][1]) / 2);
      // Seek to its start by clicking its number cell (the row's middle holds the label field).
      await page.locator('[data-testid="segment-row"]').first().locator('td').first().click();
      for (let i = 0; i < mid; i++) {
        if (i > 40) break;
        await page.keyboard.press('ArrowRight');
      }
      const at = (await frameCounter(page)).frame;
      await page.getByTestId('split').click();
      assert((await rows(page)) === n, 'split adds one row');
      ranges = await rowRanges(page);
      assert(
        ranges.some((r) => r[0] === at),
        `a segment now starts at the playhead (${at})`,
      );
      assert(/\(edited\)/.test(await page.getByTestId('status').textContent()), 'the status says the result was edited');
      const label = page.getByTestId('segment-label').first();
      await label.fill('warm-up');
      await label.press('Enter');
      const labels = await page.$$eval('[data-testid="segment-label"]', (els) => els.map((e) => e.value));
      assert(labels.filter((l) => l === 'warm-up').length >= 2, `renaming a cluster renames all its segments (${labels.join(', ')})`);
    },
  },
  {
    name: 'snap cuts to stillness moves each cut by at most 0.25 s, as one edit that can be undone',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const before = await rowRanges(page);
      assert(await page.getByTestId('undo').isDisabled(), 'nothing to undo yet');
      await page.getByTestId('snap-cuts').click();
      const after = await rowRanges(page);
      assert(after.length === before.length, 'as many segments as before');
      const reach = Math.round(0.25 * 120); // the sample is 120 fps
      const moves = after.slice(1).map((r, i) => r[0] - before[i + 1][0]);
      assert(
        moves.every((d) => Math.abs(d) <= reach),
        `every cut within 0.25 s of where it was: ${moves}`,
      );
      assert(
        moves.some((d) => d !== 0),
        `the synthetic sample's cuts are not all at rest already: ${moves}`,
      );
      assert(/\(edited\)/.test(await page.getByTestId('status').textContent()), 'the status says the result was edited');
      await page.getByTestId('undo').click();
      assert(JSON.stringify(await rowRanges(page)) === JSON.stringify(before), 'Undo puts the cuts back');
    },
  },
  {
    name: 'loads a BVH from the shared data and segments it',
    needsData: true,
    async run({ page, baseUrl, data, artefacts }) {
      await openSample(page, baseUrl);
      await page.getByTestId('file-input').setInputFiles(data('bvh11_cmu131/131_01.bvh'));
      const status = await waitSegmented(page, '131_01.bvh');
      assert((await rows(page)) >= 1, 'segment rows for 131_01.bvh');
      const { last } = await frameCounter(page);
      assert(last === 993, `131_01.bvh has 994 frames (counter says last ${last})`);
      const options = await page.getByTestId('motion-select').locator('option').allTextContents();
      assert(options.length === 2 && options.some((o) => o.startsWith('sample.bvh')), `both motions are listed: ${options}`);
      await page.waitForTimeout(300);
      assert((await paintedPixels(page)) > 500, 'the CMU skeleton is drawn');
      // Follow the root while playing: the walker stays in the picture.
      await page.locator('#follow-root').check();
      await page.locator('#follow-root').blur(); // Space on a focused checkbox would toggle it
      await page.keyboard.press('Space');
      await page.waitForTimeout(1500);
      await page.keyboard.press('k');
      assert((await frameCounter(page)).frame > 60, 'playback advanced');
      assert((await paintedPixels(page)) > 500, 'with Follow root the skeleton is still in view');
      await page.screenshot({ path: join(artefacts, 'studio-131_01.png') });
      console.log(`    131_01.bvh: ${status}`);
    },
  },
  {
    name: 'the camera frames the whole path of a take that walks away, and Follow root glides to the performer',
    needsData: true,
    async run({ page, baseUrl, data, artefacts }) {
      await openSample(page, baseUrl);
      await page.getByTestId('file-input').setInputFiles(data('bvh11_cmu131/131_02.bvh'));
      await waitSegmented(page, '131_02.bvh');
      const canvas = page.locator('#timeline-canvas');
      const box = await canvas.boundingBox();
      const seek = async (fraction) => {
        await page.mouse.click(box.x + 78 + (box.width - 79) * fraction, box.y + 40);
        await page.waitForTimeout(200);
      };
      const inside = (b) => b && b.minX > 2 && b.minY > 2 && b.maxX < b.width - 3 && b.maxY < b.height - 3;
      // Without following, every pose of the take is in the picture (8.5 s is where it used to leave).
      for (const fraction of [0, 0.25, 0.5, 0.68, 0.82, 0.999]) {
        await seek(fraction);
        const joints = await jointsBox(page);
        const { frame } = await frameCounter(page);
        assert(inside(joints), `at frame ${frame} the whole skeleton is in view: ${JSON.stringify(joints)}`);
      }
      await seek(0.82);
      const far = await jointsBox(page);
      await page.screenshot({ path: join(artefacts, 'viewer-131_02-framed.png') });
      // Follow root: the camera glides in and centres the performer, and keeps them there while playing.
      await page.locator('#follow-root').check();
      await page.locator('#follow-root').blur();
      await page.waitForTimeout(1800);
      const centred = (b) => Math.abs((b.minX + b.maxX) / 2 - b.width / 2) < 0.12 * b.width;
      const near = await jointsBox(page);
      assert(inside(near) && centred(near), `followed, the performer is centred: ${JSON.stringify(near)}`);
      assert(near.maxY - near.minY > 1.3 * (far.maxY - far.minY), `and seen closer: ${JSON.stringify({ far, near })}`);
      await seek(0.3); // a jump back: the camera eases over, it does not stay behind
      await page.waitForTimeout(1800);
      const back = await jointsBox(page);
      assert(inside(back) && centred(back), `after a seek the performer is centred again: ${JSON.stringify(back)}`);
      await page.keyboard.press('Space');
      await page.waitForTimeout(1200);
      await page.keyboard.press('k');
      await page.waitForTimeout(1500);
      const played = await jointsBox(page);
      assert(inside(played) && centred(played), `after playing, still centred: ${JSON.stringify(played)}`);
      await page.screenshot({ path: join(artefacts, 'viewer-131_02-follow.png') });
    },
  },
  {
    name: 'loads an ASF + AMC pair and segments it',
    needsData: true,
    async run({ page, baseUrl, data, artefacts }) {
      await openSample(page, baseUrl);
      await page.getByTestId('file-input').setInputFiles([data('hdm05_ca_sheet04/HDM_bk.asf'), data('hdm05_ca_sheet04/HDM_bk_walk.amc')]);
      const status = await waitSegmented(page, 'HDM_bk_walk.amc');
      assert((await rows(page)) >= 1, 'segment rows for HDM_bk_walk.amc');
      assert((await frameCounter(page)).last === 541, 'HDM_bk_walk.amc has 542 frames');
      const selected = await page.getByTestId('motion-select').evaluate((s) => s.selectedOptions[0].textContent);
      assert(/HDM_bk_walk\.amc .*asf\/amc/.test(selected), `the AMC is the motion shown: ${selected}`);
      await page.waitForTimeout(300);
      assert((await paintedPixels(page)) > 500, 'the HDM05 skeleton is drawn');
      await page.screenshot({ path: join(artefacts, 'studio-HDM_bk_walk.png') });
      console.log(`    HDM_bk_walk.amc: ${status}`);
    },
  },
  {
    name: 'a truncated file shows its error and keeps the previous motion',
    async run({ page, baseUrl, data, dataDir }) {
      await openSample(page, baseUrl);
      const before = await rowRanges(page);
      let text;
      try {
        text = readFileSync(data('bvh11_cmu131/131_01.bvh'), 'utf8');
      } catch {
        // Without the shared data, a small BVH stands in (the case needs no real capture).
        text = `HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n\tEnd Site\n\t{\n\t\tOFFSET 0 10 0\n\t}\n}\nMOTION\nFrames: 50\nFrame Time: 0.0333333\n${'0 0 0 0 0 0\n'.repeat(50)}`;
        console.log(`    (no ${dataDir}: using a generated BVH)`);
      }
      const cut = text.slice(0, Math.floor(text.length * 0.6));
      await page.getByTestId('file-input').setInputFiles({ name: 'truncated.bvh', mimeType: 'text/plain', buffer: Buffer.from(cut) });
      const error = page.getByTestId('error');
      await error.waitFor({ state: 'visible', timeout: 30_000 });
      const message = (await error.textContent()).trim();
      assert(/truncated\.bvh:\d+: \S/.test(message), `the error should read "truncated.bvh:line: message", got "${message}"`);
      const selected = await page.getByTestId('motion-select').evaluate((s) => s.selectedOptions[0].textContent);
      assert(selected.startsWith('sample.bvh'), `the sample is still shown (${selected})`);
      assert((await page.getByTestId('motion-select').locator('option').count()) === 1, 'no broken motion was added');
      assert(JSON.stringify(await rowRanges(page)) === JSON.stringify(before), 'the segments are unchanged');
      console.log(`    error shown: ${message.split('\n')[0].slice(0, 120)}`);
    },
  },
  {
    name: 'labels of another take are refused whole: the previous truth, its colours and scores stay',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const metricsBefore = await page.getByTestId('metrics').textContent();
      const truthBefore = await page.locator('#tier-truth').textContent();
      const colourOf = () =>
        page
          .getByTestId('segment-row')
          .first()
          .locator('.swatch')
          .evaluate((e) => getComputedStyle(e).backgroundColor);
      const colourBefore = await colourOf();
      const csv = 'start_frame,end_frame,label\n1,900,walk\n901,1698,run\n';
      await page.getByTestId('labels-input').setInputFiles({ name: 'other-take.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
      const error = page.getByTestId('error');
      await error.waitFor({ state: 'visible', timeout: 30_000 });
      const message = (await error.textContent()).trim();
      assert(
        /other-take\.csv:3: the labels cover frames 1\.\.1698 but sample\.bvh has \d+ frames/.test(message),
        `the error names the file and both lengths, got "${message}"`,
      );
      await page.waitForTimeout(400);
      const metricsAfter = await page.getByTestId('metrics').textContent();
      assert(!/Scoring/.test(metricsAfter), `nothing is left scoring: "${metricsAfter}"`);
      assert(metricsAfter === metricsBefore, `the scores are those of the previous truth: "${metricsAfter}"`);
      const truthAfter = await page.locator('#tier-truth').textContent();
      assert(truthAfter === truthBefore, `the truth tier is the previous one: "${truthAfter}"`);
      assert((await colourOf()) === colourBefore, 'the colours are unchanged');
    },
  },
  {
    name: 'labels with gaps and overlaps: the gaps are unlabelled, shown grey and left out of the scores',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      // Frames 601-700 and 1699 on unlabelled; the third row takes 551-600 over from the first.
      const csv = 'start_frame,end_frame,label\n1,600,walk\n701,1698,run\n551,600,hop\n';
      await page.getByTestId('labels-input').setInputFiles({ name: 'gapped.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
      const legend = page.locator('#tier-truth');
      await page.waitForFunction(() => document.querySelector('#tier-truth')?.textContent?.includes('gapped.csv'), null, {
        timeout: 30_000,
      });
      const { last } = await frameCounter(page);
      const unlabelled = 100 + (last + 1 - 1698);
      const text = await legend.textContent();
      assert(
        text.includes(`gapped.csv, 3 segments, 3 labels, ${unlabelled} frames unlabelled (left out of the scores)`),
        `the truth tier counts the unlabelled frames: "${text}"`,
      );
      assert(await page.getByTestId('error').isHidden(), 'no error');
      await page.waitForFunction(() => /accuracy/i.test(document.querySelector('[data-testid="metrics"]')?.textContent ?? ''), null, {
        timeout: 30_000,
      });
      const box = await page.locator('#timeline-canvas').boundingBox();
      const width = box.width - 78;
      const tierHeight = Math.floor((box.height - 2 - 18 - 3 * 4) / 3);
      const truthY = box.y + 18 + 4 + 2 * (tierHeight + 4) + tierHeight / 2;
      await page.mouse.move(box.x + 78 + ((650 + 0.5) / (last + 1)) * width, truthY);
      const tip = page.locator('#timeline-tooltip');
      await tip.waitFor({ state: 'visible' });
      const tipText = await tip.textContent();
      assert(/^unlabelled: frames 600–699 \(.*\), left out of the scores$/.test(tipText), `the gap's tooltip: "${tipText}"`);
    },
  },
  {
    name: 'export CSV re-imports as the same segments (and scores 100 %)',
    async run({ page, baseUrl, artefacts }) {
      await openSample(page, baseUrl);
      const ranges = await rowRanges(page);
      const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-csv').click()]);
      assert(download.suggestedFilename() === 'sample-segments.csv', `file name ${download.suggestedFilename()}`);
      const csv = readFileSync(await download.path(), 'utf8');
      const lines = csv.trim().split('\n');
      assert(lines[0] === 'start_frame,end_frame,label,start_s,end_s', `CSV header: ${lines[0]}`);
      const exported = lines
        .slice(1)
        .map((l) => l.split(','))
        .map((c) => [Number(c[0]) - 1, Number(c[1])]);
      assert(JSON.stringify(exported) === JSON.stringify(ranges), 'the CSV holds the table rows (1-based inclusive)');
      await page.getByTestId('labels-input').setInputFiles({ name: 'sample-segments.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
      const finalRow = page.locator('[data-testid="metrics"] tr[data-stage="final"]');
      await page.waitForFunction(() => document.querySelector('[data-testid="metrics"]')?.textContent.includes('sample-segments.csv'));
      const truthTier = await page.getByTestId('truth-tier').textContent();
      assert(truthTier.includes(`sample-segments.csv, ${ranges.length} segments`), `the truth tier is the export: ${truthTier}`);
      const cells = await finalRow.locator('td').allTextContents();
      assert(
        cells.slice(0, 3).every((c) => c === '100.0 %'),
        `the result scored against its own export is perfect: ${cells}`,
      );

      const [json] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-json').click()]);
      const doc = JSON.parse(readFileSync(await json.path(), 'utf8'));
      assert(
        JSON.stringify(doc.segments.map((s) => [s.start, s.end])) === JSON.stringify(ranges),
        'the JSON holds the table rows (0-based, end exclusive)',
      );
      assert(typeof doc.segments[0].start_s === 'number' && doc.fps > 0, 'the JSON has seconds and fps');
      // How it was made, and how it scored against the truth loaded then (its own CSV export).
      assert(
        doc.made_by?.command === 'motionseg eval sample.bvh --labels sample-segments.csv' && doc.made_by.edited_by_hand === false,
        `made_by: ${JSON.stringify(doc.made_by)}`,
      );
      assert(
        doc.made_by.params.k === 5 && doc.made_by.params.method === 'motionseg',
        `the engine's parameters: ${JSON.stringify(doc.made_by.params)}`,
      );
      assert(
        doc.scores?.truth === 'sample-segments.csv' && doc.scores.final.accuracy === 1 && 'initial' in doc.scores,
        `scores: ${JSON.stringify(doc.scores)}`,
      );
      // The JSON loads back as labels too.
      await page
        .getByTestId('labels-input')
        .setInputFiles({ name: 'sample-segments.json', mimeType: 'application/json', buffer: readFileSync(await json.path()) });
      await page.waitForFunction(() => document.querySelector('[data-testid="metrics"]')?.textContent.includes('sample-segments.json'));
      const jsonCells = await finalRow.locator('td').allTextContents();
      assert(
        jsonCells.slice(0, 3).every((c) => c === '100.0 %'),
        `scored against its JSON export: ${jsonCells}`,
      );
      const [png] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-png').click()]);
      const bytes = readFileSync(await png.path());
      await png.saveAs(join(artefacts, 'timeline-export.png'));
      assert(bytes.subarray(1, 4).toString() === 'PNG' && bytes.length > 1000, 'the timeline PNG is an image');
    },
  },
  {
    name: 'clips: one BVH per segment in a zip, named after the labels; a clip loads back',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const ranges = await rowRanges(page);
      const label = page.getByTestId('segment-label').first();
      await label.fill('slow walk');
      await label.press('Enter');
      await page.getByTestId('clips-in-place').check();
      const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-clips').click()]);
      assert(download.suggestedFilename() === 'sample-clips-bvh-in-place.zip', `file name ${download.suggestedFilename()}`);
      const entries = unzipSync(readFileSync(await download.path()));
      const names = Object.keys(entries);
      assert(names.length === ranges.length + 1, `${ranges.length} clips and the CSV, got ${names.join(', ')}`);
      assert(names[0] === 'sample_01_slow_walk.bvh', `the first clip is named after its label: ${names[0]}`);
      assert(names[names.length - 1] === 'sample-segments.csv', `the index CSV comes last: ${names.at(-1)}`);
      names.slice(0, -1).forEach((name, i) => {
        assert(new RegExp(`^sample_${String(i + 1).padStart(2, '0')}_[\\w.-]+\\.bvh$`).test(name), `clip name ${name}`);
        const text = strFromU8(entries[name]);
        const frames = Number(/\nFrames: (\d+)\n/.exec(text)?.[1]);
        assert(text.startsWith('HIERARCHY\n') && frames === ranges[i][1] - ranges[i][0], `${name}: ${frames} frames for ${ranges[i]}`);
      });
      // The row's own button saves the same file.
      const [one] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-clip').nth(1).click()]);
      assert(one.suggestedFilename() === names[1], `row 2 saves ${names[1]}, got ${one.suggestedFilename()}`);
      assert(readFileSync(await one.path(), 'utf8') === strFromU8(entries[names[1]]), 'the row clip equals the zipped one');
      // A clip is a motion of its own: it opens and segments.
      await page
        .getByTestId('file-input')
        .setInputFiles({ name: names[1], mimeType: 'text/plain', buffer: Buffer.from(entries[names[1]]) });
      await waitSegmented(page, names[1]);
      assert((await page.getByTestId('motion-select').locator('option').count()) === 2, 'the take and the clip are both loaded');
      const counter = await frameCounter(page);
      assert(counter.last === ranges[1][1] - ranges[1][0] - 1, `the clip has its segment's frames: ${JSON.stringify(counter)}`);
    },
  },
  {
    name: 'clips in the own format: an AMC take gives AMC clips, its lines as written, with its ASF',
    needsData: true,
    async run({ page, baseUrl, data }) {
      await openSample(page, baseUrl);
      const asf = data('hdm05_ca_sheet04/HDM_bk.asf'),
        amc = data('hdm05_ca_sheet04/HDM_bk_walk.amc');
      await page.getByTestId('file-input').setInputFiles([asf, amc]);
      await waitSegmented(page, 'HDM_bk_walk.amc');
      const ranges = await rowRanges(page);
      await page.getByTestId('clips-keep-format').check();
      const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-clips').click()]);
      assert(download.suggestedFilename() === 'HDM_bk_walk-clips-amc.zip', `file name ${download.suggestedFilename()}`);
      const entries = unzipSync(readFileSync(await download.path()));
      const names = Object.keys(entries);
      assert(names.length === ranges.length + 2, `${ranges.length} clips, the ASF and the CSV, got ${names.join(', ')}`);
      assert(
        names.slice(0, -2).every((n) => /^HDM_bk_walk_\d\d_[\w.-]+\.amc$/.test(n)),
        `AMC clips: ${names.join(', ')}`,
      );
      assert(names.at(-2) === 'HDM_bk.asf' && Buffer.from(entries['HDM_bk.asf']).equals(readFileSync(asf)), 'the ASF as loaded');
      // The last clip's last frame is the take's last frame, renumbered, its lines as written.
      const take = readFileSync(amc, 'latin1'),
        clip = strFromU8(entries[names.at(-3)], true);
      const last = ranges.at(-1);
      // The lines after a frame's number line (a bone line is never a bare integer).
      const after = (text, number) => {
        const lines = text.split(/\r?\n/);
        return lines.slice(lines.indexOf(String(number)) + 1).join('\n');
      };
      assert(after(clip, last[1] - last[0]) === after(take, last[1]), "the last frame's lines as written");
      await page.getByTestId('file-input').setInputFiles([
        { name: 'HDM_bk.asf', mimeType: 'text/plain', buffer: readFileSync(asf) },
        { name: names.at(-3), mimeType: 'text/plain', buffer: Buffer.from(entries[names.at(-3)]) },
      ]);
      await waitSegmented(page, names.at(-3));
      const counter = await frameCounter(page);
      assert(counter.last === last[1] - last[0] - 1, `the clip has its segment's frames: ${JSON.stringify(counter)} for ${last}`);
      // In place as well: only the root's line changes, and it starts at the ground origin.
      await page.getByTestId('motion-select').selectOption({ index: 1 });
      await page.getByTestId('clips-in-place').check();
      const [placed] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-clips').click()]);
      assert(placed.suggestedFilename() === 'HDM_bk_walk-clips-amc-in-place.zip', `file name ${placed.suggestedFilename()}`);
      const placedClip = strFromU8(unzipSync(readFileSync(await placed.path()))[names.at(-3)], true);
      const root = /\n1\r?\nroot ([^\r\n]*)/.exec(placedClip)?.[1].split(' ').map(Number);
      assert(root && Math.abs(root[0]) < 1e-6 && Math.abs(root[2]) < 1e-6, `the first root line is at the origin: ${root}`);
      assert(
        after(placedClip, last[1] - last[0]).replace(/^root [^\n]*\n/m, '') === after(take, last[1]).replace(/^root [^\n]*\n/m, ''),
        'the other lines as written',
      );
    },
  },
  {
    name: 'one progress bar for the whole run: it never falls back, and names the stage beside it',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      // Every value and stage the bar shows, as the page changes them.
      await page.evaluate(() => {
        const bar = document.getElementById('progress-bar');
        const stage = document.getElementById('progress-stage');
        window.__progress = [];
        // Setting a <progress>'s value sets its attribute, which an observer sees.
        new MutationObserver(() => window.__progress.push([stage.textContent, bar.value])).observe(bar, { attributes: true });
      });
      await page.getByTestId('run').click();
      await page.waitForSelector('[data-testid="status"][data-state="done"]');
      const seen = await page.evaluate(() => window.__progress);
      assert(seen.length >= 5, `the bar moved during the run (${seen.length} values)`);
      for (let i = 1; i < seen.length; i++)
        assert(seen[i][1] >= seen[i - 1][1], `the bar fell from ${seen[i - 1][1]} (${seen[i - 1][0]}) to ${seen[i][1]} (${seen[i][0]})`);
      const stages = [...new Set(seen.map(([s]) => s))];
      assert(
        ['features', 'initial', 'ACA'].every((w) => stages.some((s) => s.toLowerCase().includes(w.toLowerCase()))),
        `each stage is named beside the bar: ${stages.join(' | ')}`,
      );
      console.log(`    ${seen.length} values, ${stages.join(' → ')}; last ${seen.at(-1)[1].toFixed(2)}`);
    },
  },
  {
    name: 'with no motion open: a drop hint, and nothing to edit, export or label',
    async run({ page, baseUrl, artefacts }) {
      await openSample(page, baseUrl);
      assert(await page.getByTestId('empty-hint').isHidden(), 'no hint while a motion is open');
      await page.locator('#close-motion').click();
      await page.getByTestId('empty-hint').waitFor({ state: 'visible', timeout: 10_000 });
      const hint = await page.getByTestId('empty-hint').textContent();
      assert(/Drop a BVH/.test(hint), `the hint says what to drop: "${hint}"`);
      for (const id of [
        'run',
        'split',
        'snap-cuts',
        'undo',
        'redo',
        'undo-edits',
        'export-json',
        'export-csv',
        'export-png',
        'export-clips',
      ]) {
        assert(await page.getByTestId(id).isDisabled(), `${id} is disabled with no motion`);
      }
      assert(await page.getByTestId('labels-input').isDisabled(), 'labels cannot be loaded without a motion');
      await page.screenshot({ path: join(artefacts, 'studio-empty-1280x720.png') });
      await page.getByRole('button', { name: 'Sample' }).click();
      await waitSegmented(page, 'sample.bvh');
      assert(await page.getByTestId('empty-hint').isHidden(), 'the hint goes with a motion');
      assert(await page.getByTestId('split').isEnabled(), 'editing is back');
    },
  },
  {
    name: 'run with new parameters; cancel keeps the previous result',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const before = await rowRanges(page);
      await page.locator('#param-clusters').fill('2');
      await page.getByTestId('run').click();
      await page.waitForSelector('[data-testid="status"][data-state="done"]');
      const k = Number(/(\d+) clusters?/.exec(await page.getByTestId('status').textContent())[1]);
      assert(k === 2, `forcing 2 clusters gives 2 clusters (got ${k})`);
      await page.locator('#param-clusters').fill('0');
      await page.getByTestId('run').click();
      await page.waitForSelector('[data-testid="status"][data-state="done"]');
      assert(
        JSON.stringify(await rowRanges(page)) === JSON.stringify(before),
        'running the defaults again gives the first result (deterministic)',
      );
      // Cancel, on a 90 s take whose run lasts seconds, so that the click lands while it runs: the
      // run must end cancelled, and the take keep the result it had.
      await openSynthTake(page, 'long', 10800);
      const kept = await rowRanges(page);
      await page.locator('#param-clusters').fill('3');
      await page.getByTestId('run').click();
      await page.getByTestId('cancel').click({ timeout: 5000 });
      await page.waitForSelector('[data-testid="status"]:is([data-state="done"], [data-state="cancelled"])');
      assert((await page.getByTestId('status').getAttribute('data-state')) === 'cancelled', 'the run ended cancelled');
      assert(/Cancelled/.test(await page.getByTestId('status').textContent()), 'status says cancelled');
      assert(JSON.stringify(await rowRanges(page)) === JSON.stringify(kept), 'the take keeps the result it had');
    },
  },
];

cases.push(
  {
    name: 'the paper as published: chosen under Method, it runs without the additions, and Defaults brings motionseg back',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      await page.locator('#param-method').selectOption('paper');
      assert(/paper alone/i.test(await page.locator('#param-method-explain').textContent()), 'the explanation follows the choice');
      await page.getByTestId('run').click();
      await page.waitForSelector('[data-testid="status"][data-state="done"]');
      const status = await page.getByTestId('status').textContent();
      assert(/the paper as published/.test(status), `the status names the method: ${status}`);
      const cutPlot = await page.getByTestId('plot-cut').textContent();
      assert(/Without the cut refinement/.test(cutPlot), `the cut-decision plot says there is no refinement: ${cutPlot}`);
      const spaceTitle = await page.locator('#plot-space .u-title').textContent();
      assert(/^Frame features: 50 rows × \d+ reduced frames$/.test(spaceTitle), `the paper clusters the frame features: ${spaceTitle}`);
      // Its cuts make no claim about a refinement.
      const cuts = (await rowRanges(page)).slice(1).map((r) => r[0]);
      const { last } = await frameCounter(page);
      const box = await page.locator('#timeline-canvas').boundingBox();
      await page.mouse.move(box.x + 78 + ((cuts[0] + 0.5) / (last + 1)) * (box.width - 78), box.y + 30);
      const tip = (await page.locator('#timeline-tooltip').textContent()).trim();
      assert(!tip.includes('refinement'), `the tooltip of a cut of the paper's result: ${tip}`);
      assert(
        /none \(the paper as published\)/.test(await page.getByTestId('additions').locator('summary').textContent()),
        'the additions say none are used',
      );
      await page.locator('#reset-params').click();
      assert((await page.locator('#param-method').inputValue()) === 'motionseg', 'Defaults selects motionseg again');
    },
  },
  {
    name: 'one addition left out: without the refinement the cuts are ACA’s, and the status says so',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const additions = page.getByTestId('additions');
      await additions.locator('summary').click();
      assert((await additions.locator('summary').textContent()) === 'Additions: all', 'all additions to begin with');
      await additions.locator('input[data-addition="refinement"]').uncheck();
      // As many as the core lists (parameters.h), one left out.
      const all = await additions.locator('input[data-addition]').count();
      const summary = await additions.locator('summary').textContent();
      assert(summary === `Additions: ${all - 1} of ${all}`, `the summary counts them: ${summary}`);
      await page.getByTestId('run').click();
      await page.waitForSelector('[data-testid="status"][data-state="done"]');
      const status = await page.getByTestId('status').textContent();
      assert(/without refinement/.test(status), `the status names what was left out: ${status}`);
      const cutPlot = await page.getByTestId('plot-cut').textContent();
      assert(/Without the cut refinement/.test(cutPlot), `the cut-decision plot: ${cutPlot}`);
      await page.waitForSelector('[data-testid="metrics"] tr[data-stage="final"]');
      assert(
        (await page.locator('[data-testid="metrics"] tr[data-stage="aca"]').count()) === 0,
        'no ACA row: ACA’s result is the final one',
      );
      await page.locator('#reset-params').click();
      assert(await additions.locator('input[data-addition="refinement"]').isChecked(), 'Defaults ticks it again');
    },
  },
  {
    name: 'comparing with the paper adds a Paper tier, scored, beside the result',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const before = await rowRanges(page);
      assert((await page.getByTestId('tier-paper').textContent()) === '', 'no Paper tier before asking for one');
      await page.getByTestId('compare-paper').check();
      await page.getByTestId('run').click();
      await page.waitForSelector('[data-testid="status"][data-state="done"]');
      await page.waitForSelector('#metrics tr[data-stage="paper"]');
      const legend = await page.getByTestId('tier-paper').textContent();
      assert(/^Paper as published: \d+ segments, \d+ clusters/.test(legend), `the tier legend: ${legend}`);
      const accuracy = await page.locator('#metrics tr[data-stage="paper"] [data-metric="accuracy"]').textContent();
      assert(/^\d+\.\d %$/.test(accuracy), `the Paper row has an accuracy: ${accuracy}`);
      assert(JSON.stringify(await rowRanges(page)) === JSON.stringify(before), 'the result itself is unchanged');
      console.log(`    ${legend}; accuracy ${accuracy}`);
      const status = await page.getByTestId('status').textContent();
      assert(
        new RegExp(`; the paper as published: \\d+ clusters?, ${accuracy.replace(' %', '')} % accurate$`).test(status),
        `the status line names the comparison: ${status}`,
      );
      // The method paper itself has nothing to compare with; unchecked, the tier goes.
      await page.locator('#param-method').selectOption('paper');
      assert(await page.getByTestId('compare-paper').isDisabled(), 'no comparison when the method is the paper');
      await page.locator('#param-method').selectOption('motionseg');
      await page.getByTestId('compare-paper').uncheck();
      await page.getByTestId('run').click();
      await page.waitForSelector('[data-testid="status"][data-state="done"]');
      assert((await page.getByTestId('tier-paper').textContent()) === '', 'the Paper tier goes when not asked for');
      assert((await page.locator('#metrics tr[data-stage="paper"]').count()) === 0, 'and so does its row');
    },
  },
  {
    name: 'hovering a cut says where ACA put it before the refinement moved it',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const cuts = (await rowRanges(page)).slice(1).map((r) => r[0]);
      const { last } = await frameCounter(page);
      const box = await page.locator('#timeline-canvas').boundingBox();
      const width = box.width - 78;
      const tip = page.locator('#timeline-tooltip');
      const notes = [];
      for (const cut of cuts) {
        await page.mouse.move(box.x + 78 + ((cut + 0.5) / (last + 1)) * width, box.y + 18 + 12);
        notes.push((await tip.textContent()).trim());
        // The cut-decision plot follows: the refinement's evidence for this very cut.
        const plotCut = Number(await page.getByTestId('plot-cut').getAttribute('data-cut'));
        assert(plotCut === cut, `the cut-decision plot shows the hovered cut ${cut}, not ${plotCut}`);
      }
      const plotTitle = await page.getByTestId('plot-cut').locator('.u-title').textContent();
      assert(/^Cut at \d+: ACA had it/.test(plotTitle), `the cut-decision plot's title: ${plotTitle}`);
      assert(
        notes.every((n, i) => n.startsWith(`cut at frame ${cuts[i]} `)),
        `every cut explains itself: ${notes.join(' | ')}`,
      );
      const moved = notes.filter((n) => /ACA put it at \d+; the refinement moved it\n[+-]\d+ fr/.test(n));
      assert(moved.length > 0, `some cut of the sample was moved by the refinement: ${notes.join(' | ')}`);
      console.log(`    ${moved.length} of ${cuts.length} cuts moved by the refinement; e.g. ${moved[0].replace(/\n/g, ' ')}`);
      // Once the user moves cuts, the result is theirs: no more claims about ACA.
      const x = box.x + 78 + ((cuts[0] + 0.5) / (last + 1)) * width;
      await page.mouse.move(x, box.y + 30);
      await page.mouse.down();
      await page.mouse.move(x + 30, box.y + 30, { steps: 4 });
      await page.mouse.up();
      await page.mouse.move(x + 200, box.y + 30);
      await page.mouse.move(box.x + 78 + ((cuts[1] + 0.5) / (last + 1)) * width, box.y + 30);
      const after = (await tip.textContent()).trim();
      assert(!after.includes('ACA'), `after an edit the tooltip describes the segment: ${after}`);
    },
  },
  {
    name: 'clicking rank 3 of the weights plot segments again with 3 clusters',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const plot = page.locator('#plot-weights');
      const ranks = Number(await plot.getAttribute('data-ranks'));
      await plot.scrollIntoViewIfNeeded();
      const over = await plot.locator('.u-over').boundingBox();
      assert(ranks > 3 && over, `the weights plot shows ${ranks} ranks`);
      await page.mouse.click(over.x + ((3 - 1) / (ranks - 1)) * over.width, over.y + over.height / 2);
      await page.waitForFunction(() => document.querySelector('[data-testid="status"]')?.textContent.includes(' 3 clusters'), null, {
        timeout: 60_000,
      });
      await waitSegmented(page, 'sample.bvh');
      assert((await page.locator('#param-clusters').inputValue()) === '3', 'the Clusters field says 3');
      const title = await plot.locator('.u-title').textContent();
      assert(/k = 3\b/.test(title), `the weights plot now reads k = 3: ${title}`);
    },
  },
  {
    name: 'a take of short actions: the change-and-rest plot shows the cut joined away from rest, as the CLI joined it',
    async run({ page, baseUrl, artefacts }) {
      await openSample(page, baseUrl);
      const rest = page.getByTestId('plot-rest');
      assert(
        /behaviours of seconds/.test(await rest.textContent()),
        `the 30 s sample is not one of short actions: ${await rest.textContent()}`,
      );
      // 15 s of the synthetic behaviours: short actions, and one cut of them lies away from rest.
      const native = await openSynthTake(page, 'busy', 1800, 60000, 3);
      assert(native.time_scale.seconds < 1 && native.rest.joined.length === 1, `the CLI joins one cut: ${JSON.stringify(native.rest)}`);
      await page.waitForSelector('[data-testid="plot-rest"] .u-title');
      const title = await rest.locator('.u-title').textContent();
      assert(/^Change and rest: 1 cut joined$/.test(title), `the plot's title: ${title}`);
      assert((await rest.getAttribute('data-joined')) === native.rest.joined.join(' '), 'the studio joined the cut the CLI joined');
      const starts = (await rowRanges(page)).map((r) => r[0]);
      assert(!starts.includes(native.rest.joined[0]), `a joined cut is no segment's start: ${starts}`);
      assert(/cut joined/.test(await rest.locator('.line-legend').textContent()), 'the legend names the joined cut');
      await rest.locator('xpath=..').screenshot({ path: join(artefacts, 'plot-rest-busy.png') });
    },
  },
  {
    name: 'a take over 80 s long is segmented in windows, as Clusters and the weights plot say',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const explain = page.locator('#param-clusters-explain');
      assert(!(await explain.getAttribute('class')).includes('long-take'), 'the 30 s sample gets no note');
      // A 90 s synthetic take.
      await openSynthTake(page, 'long', 10800);
      const text = await explain.textContent();
      assert(
        (await explain.getAttribute('class')).includes('long-take') && /90 s take was segmented in 2 windows/.test(text),
        `the long take's note: "${text}"`,
      );
      // Its initial segmentation was made in two windows of about 40 s, and the weights plot says so.
      const weights = page.locator('#plot-weights');
      assert((await weights.getAttribute('data-windows')) === '2', 'the weights plot knows of the two windows');
      const title = await weights.locator('.u-title').textContent();
      assert(/from 2 linked windows/.test(title), `the weights plot says where k came from: ${title}`);
      // The CFSFDP tier marks where the second window begins, and says so on hover.
      const canvas = page.locator('#timeline-canvas');
      const starts = (await canvas.getAttribute('data-window-starts')).split(',').map(Number);
      assert(
        starts.length === 2 && starts[0] === 0 && Math.abs(starts[1] - 5400) < 400,
        `two windows, the second from about frame 5400: ${starts}`,
      );
      const { last } = await frameCounter(page);
      const box = await canvas.boundingBox();
      const tiers = box.height - 18; // result and CFSFDP, no truth loaded
      await page.mouse.move(box.x + 78 + (starts[1] / (last + 1)) * (box.width - 78), box.y + 18 + tiers * 0.75);
      const tip = await page.locator('#timeline-tooltip').textContent();
      assert(/window 2 of 2 begins at frame/.test(tip), `hovering the window line explains it: ${tip}`);
      await page.getByTestId('motion-select').selectOption({ index: 0 });
      assert(!(await explain.getAttribute('class')).includes('long-take'), 'back on the sample, the note goes');
    },
  },
  {
    name: 'a take of short actions gets the short time scale, as Clusters says',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const explain = page.locator('#param-clusters-explain');
      assert(!(await explain.getAttribute('class')).includes('short-actions'), 'the sample is of behaviours of seconds');
      // The sample's eight behaviours in 10 s, about 1.2 s each; the studio says what the CLI's segment says.
      const native = await openSynthTake(page, 'short', 1200);
      const text = await explain.textContent();
      assert(
        (await explain.getAttribute('class')).includes('short-actions') &&
          text.includes(`(${native.time_scale.calm_change.toFixed(2)}, above 0.1)`) &&
          text.includes(`±${native.time_scale.seconds} s`),
        `the short take's note: "${text}"`,
      );
      await page.getByTestId('motion-select').selectOption({ index: 0 });
      assert(!(await explain.getAttribute('class')).includes('short-actions'), 'back on the sample, the note goes');
    },
  },
  {
    name: 'a 5-minute take is segmented in the browser at full resolution, its decision graph over every s-th frame',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      // 36,000 frames at 120 fps: about 8,000 reduced frames, past the 6,000 that ACA takes exactly.
      const native = await openSynthTake(page, 'five', 36000, 300_000);
      // The same segments as the native CLI (the table numbers frames from 1 or 0 alike for all).
      const ranges = await rowRanges(page);
      assert(ranges.length === native.segments.length, `${ranges.length} rows, native has ${native.segments.length} segments`);
      const offset = ranges[0][0] - native.segments[0].start;
      assert(
        ranges.every(([start], i) => start - native.segments[i].start === offset),
        `row starts ${ranges.map((r) => r[0])} against native ${native.segments.map((x) => x.start)}`,
      );
      const title = await page.locator('#plot-decision .u-title').textContent();
      const points = /(\d+) points \(one per (\d+) of (\d+) frames\)/.exec(title);
      assert(points && Number(points[3]) === native.reduced_frames && Number(points[3]) > 6000, `decision graph title: ${title}`);
      assert(Number(points[1]) <= 3000, `at most 3,000 points: ${title}`);
    },
  },
  {
    name: 'dragging a cut on the result tier moves it',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const before = await rowRanges(page);
      const { last } = await frameCounter(page);
      const box = await page.locator('#timeline-canvas').boundingBox();
      const width = box.width - 78;
      const cut = before[1][0];
      const x = box.x + 78 + (cut / (last + 1)) * width;
      const y = box.y + 18 + 12; // inside the first (result) tier
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + 20, y, { steps: 4 });
      await page.mouse.move(x + 40, y, { steps: 4 });
      await page.mouse.up();
      const after = await rowRanges(page);
      const moved = after[1][0];
      const expected = cut + Math.round((40 / width) * (last + 1));
      assert(Math.abs(moved - expected) <= 3, `the cut moved from ${cut} to about ${expected} (got ${moved})`);
      assert(after[0][1] === moved && after.length === before.length, 'the neighbouring segment follows the cut');
      assert(/\(edited\)/.test(await page.getByTestId('status').textContent()), 'the status says the result was edited');

      // The drag is one edit: Ctrl+Z brings the engine's cut back, Ctrl+Shift+Z the moved one.
      await page.keyboard.press('Control+z');
      const undone = await rowRanges(page);
      assert(JSON.stringify(undone) === JSON.stringify(before), `undo restores the segments: ${JSON.stringify(undone.slice(0, 2))}`);
      assert(!/\(edited\)/.test(await page.getByTestId('status').textContent()), "after undo the result is the engine's again");
      assert(await page.getByTestId('undo').isDisabled(), 'nothing left to undo');
      await page.keyboard.press('Control+Shift+z');
      assert((await rowRanges(page))[1][0] === moved, 'redo moves the cut again');
      await page.getByTestId('undo').click();
      assert((await rowRanges(page))[1][0] === cut, 'the Undo button undoes too');
      assert(await page.getByTestId('redo').isEnabled(), 'and Redo is offered');
    },
  },
  {
    name: 'a dragged cut leaves at least 0.25 s; Merge keeps the longer part’s cluster; a neighbour’s cluster joins the two',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const clusterOf = (row) => page.getByTestId('segment-row').nth(row).locator('select').inputValue();
      const before = await rowRanges(page);
      const box = await page.locator('#timeline-canvas').boundingBox();
      const { last } = await frameCounter(page);
      const width = box.width - 78;
      const x = box.x + 78 + (before[1][0] / (last + 1)) * width;
      const y = box.y + 18 + 12;
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(box.x + 60, y, { steps: 8 }); // far past the start of the take
      await page.mouse.up();
      const dragged = await rowRanges(page);
      // The sample runs at 120 fps: 0.25 s is 30 frames.
      assert(dragged[0][1] - dragged[0][0] === 30, `the first segment keeps 30 frames, got ${JSON.stringify(dragged[0])}`);
      const longCluster = await clusterOf(1);
      await page.getByTestId('merge').first().click();
      const merged = await rowRanges(page);
      assert(merged.length === before.length - 1, 'merge removes one row');
      assert((await clusterOf(0)) === longCluster, `the merged segment keeps the longer part's cluster (${longCluster})`);
      await page.keyboard.press('Control+z');
      await page.keyboard.press('Control+z');
      assert(JSON.stringify(await rowRanges(page)) === JSON.stringify(before), 'two undos bring the engine’s segments back');

      // Row 2 given row 1's cluster: one segment, no cut between them, one undoable edit.
      // (Row 3 joins too when it is of that cluster, as in the sample: walk, jog, walk.)
      const firstCluster = await clusterOf(0);
      const end = (await clusterOf(2)) === firstCluster ? before[2][1] : before[1][1];
      await page.getByTestId('segment-row').nth(1).locator('select').selectOption(firstCluster);
      const joined = await rowRanges(page);
      assert(joined[0][0] === 0 && joined[0][1] === end, `rows 1 and 2 are one segment now: ${JSON.stringify(joined[0])}`);
      const clusters = await page.$$eval('[data-testid="segment-row"] select', (all) => all.map((e) => e.value));
      assert(
        clusters.every((c, i) => i === 0 || c !== clusters[i - 1]),
        `no two neighbours share a cluster: ${clusters.join(',')}`,
      );
      await page.keyboard.press('Control+z');
      assert(JSON.stringify(await rowRanges(page)) === JSON.stringify(before), 'one undo splits them again');
    },
  },
  {
    name: 'hovering the timeline, the similarity matrix or the behaviour context links the frame everywhere; a click seeks',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const { last } = await frameCounter(page);
      const box = await page.locator('#timeline-canvas').boundingBox();
      await page.mouse.move(box.x + 78 + (box.width - 78) * 0.5, box.y + 40);
      const fromTimeline = Number(await page.locator('.plots').getAttribute('data-hover-frame'));
      assert(Math.abs(fromTimeline - last / 2) <= last * 0.02, `the plots highlight the hovered frame (${fromTimeline})`);
      await page.locator('#plot-similarity canvas').scrollIntoViewIfNeeded();
      const sim = await page.locator('#plot-similarity canvas').boundingBox();
      await page.mouse.move(sim.x + sim.width * 0.9, sim.y + sim.height * 0.5);
      const fromMatrix = Number(await page.locator('.plots').getAttribute('data-hover-frame'));
      assert(fromMatrix > last * 0.7, `hovering the right of the matrix points at a late frame (${fromMatrix})`);
      await page.mouse.click(sim.x + sim.width * 0.9, sim.y + sim.height * 0.5);
      assert((await frameCounter(page)).frame === fromMatrix, 'clicking the matrix seeks to its frame');
      await page.mouse.move(sim.x - 40, sim.y - 40);
      assert((await page.locator('.plots').getAttribute('data-hover-frame')) === '', 'leaving the matrix clears the highlight');
      // The energy plot's strip follows the iteration pointed at: ACA's start at 0, its end otherwise.
      const energy = page.locator('#plot-energy .u-over');
      await energy.scrollIntoViewIfNeeded();
      const energyBox = await energy.boundingBox();
      const iteration = page.getByTestId('aca-iteration');
      const iterations = Number(/ACA energy: (\d+) iteration/.exec(await page.locator('#plot-energy .u-title').textContent())?.[1]);
      assert(
        (await iteration.getAttribute('data-iteration')) === String(iterations) &&
          /^ACA ends on \d+ segments? \(J = /.test(await iteration.textContent()),
        `the strip shows ACA's result: ${await iteration.textContent()}`,
      );
      await page.mouse.move(energyBox.x + 2, energyBox.y + energyBox.height / 2);
      assert(
        (await iteration.getAttribute('data-iteration')) === '0' && /^ACA starts from/.test(await iteration.textContent()),
        `pointing at iteration 0: ${await iteration.textContent()}`,
      );
      await page.mouse.move(energyBox.x + energyBox.width / 2, energyBox.y - 60);
      assert((await iteration.getAttribute('data-iteration')) === String(iterations), 'leaving the plot shows the result again');
      // The behaviour context: columns are frames left to right, as on the timeline; rows are named.
      const space = page.locator('#plot-space canvas');
      await space.scrollIntoViewIfNeeded();
      const title = await page.locator('#plot-space .u-title').textContent();
      assert(/^Behaviour context: 27 rows × \d+ reduced frames$/.test(title), `the context plot's title: ${title}`);
      const spaceBox = await space.boundingBox();
      const gutter = 132;
      await page.mouse.move(spaceBox.x + gutter + (spaceBox.width - gutter) * 0.25, spaceBox.y + spaceBox.height - 2);
      const fromSpace = Number(await page.locator('.plots').getAttribute('data-hover-frame'));
      assert(Math.abs(fromSpace - (last + 1) * 0.25) <= 2, `a quarter across the context is a quarter through the take (${fromSpace})`);
      const readout = await page.getByTestId('space-readout').textContent();
      assert(
        new RegExp(`^frame ${fromSpace}: trunk uprightness [01]\\.\\d\\d `).test(readout),
        `the bottom row is the trunk's uprightness: ${readout}`,
      );
      // A click shows that frame in the viewer.
      await page.mouse.click(spaceBox.x + gutter + (spaceBox.width - gutter) * 0.25, spaceBox.y + spaceBox.height - 2);
      const shown = (await frameCounter(page)).frame;
      assert(shown === fromSpace, `clicking the context seeks to frame ${fromSpace}, the viewer shows ${shown}`);
    },
  },
  {
    name: 'one ASF with two AMC files gives two motions',
    needsData: true,
    async run({ page, baseUrl, data }) {
      await openSample(page, baseUrl);
      const dir = 'hdm05_cuts_jointlearning/';
      await page
        .getByTestId('file-input')
        .setInputFiles([
          data(`${dir}HDM_bd_hopBothLegs1hops_001_120.amc`),
          data(`${dir}HDM_bd.asf`),
          data(`${dir}HDM_bd_hopBothLegs1hops_002_120.amc`),
        ]);
      await waitSegmented(page, 'HDM_bd_hopBothLegs1hops_001_120.amc');
      const options = await page.getByTestId('motion-select').locator('option').allTextContents();
      assert(options.length === 3, `sample + two AMC motions listed: ${options.join(' | ')}`);
      assert(
        options.some((o) => o.startsWith('HDM_bd_hopBothLegs1hops_002_120.amc')),
        'the second AMC is a motion of its own',
      );
      await page.getByTestId('motion-select').selectOption({ index: 2 });
      await waitSegmented(page, 'HDM_bd_hopBothLegs1hops_002_120.amc');
      assert((await rows(page)) >= 1, 'the second motion was segmented too');
    },
  },
  {
    name: 'CMU 86_01 with its ground truth: metrics for initial and final',
    needsData: true,
    async run({ page, baseUrl, data, artefacts }) {
      await openSample(page, baseUrl);
      await page
        .getByTestId('file-input')
        .setInputFiles([data('cmu86_zhou_aca/86.asf'), data('cmu86_zhou_aca/86_01.amc'), data('cmu86_zhou_aca/86_01_zhou.csv')]);
      // While the worker runs: a progress bar with the stage name, and a page that still answers.
      // Checked in one go in the page (polled every animation frame, which itself shows the page
      // keeps rendering), since the run may end before a second round trip.
      await page.waitForFunction(
        () =>
          /features|CFSFDP|ACA/.test(document.querySelector('#progress-stage')?.textContent ?? '') &&
          !document.querySelector('#progress').hidden &&
          !document.querySelector('[data-testid="cancel"]').hidden &&
          document.querySelector('#progress-bar') instanceof HTMLProgressElement,
        null,
        { timeout: 60_000, polling: 'raf' },
      );
      await page.screenshot({ path: join(artefacts, 'studio-progress.png') });
      const status = await waitSegmented(page, '86_01.amc', 300_000);
      await page.waitForFunction(() => document.querySelector('[data-testid="metrics"] tr[data-stage="final"]'));
      const read = async (stage) =>
        page.$$eval(`[data-testid="metrics"] tr[data-stage="${stage}"] td`, (tds) => tds.map((td) => td.textContent));
      const final = await read('final');
      const initial = await read('initial');
      for (const cells of [final, initial]) {
        for (const c of cells.slice(0, 3)) assert(/^\d+(\.\d)? %$/.test(c) && Number.parseFloat(c) <= 100, `a percentage: ${c}`);
      }
      // The CLI's 0.964 (docs/benchmarks.md), less a small margin: the studio runs the same core.
      assert(Number.parseFloat(final[0]) >= 94, `accuracy on 86_01 as the benchmark has it (${final[0]})`);
      // At 1280x720 the final scores, Run and the status are in sight without scrolling the side column.
      const unhidden = await page.evaluate(() => {
        const side = document.querySelector('.side').getBoundingClientRect();
        const inside = (el) => {
          const r = el.getBoundingClientRect();
          return r.top >= side.top && r.bottom <= side.bottom && r.bottom <= window.innerHeight;
        };
        const final = document.querySelector('[data-testid="metrics"] tr[data-stage="final"]');
        return { final: inside(final), run: inside(document.querySelector('#run')), status: inside(document.querySelector('#status')) };
      });
      assert(unhidden.final && unhidden.run && unhidden.status, `in sight at 1280x720: ${JSON.stringify(unhidden)}`);
      const metricsNote = await page.locator('#metrics .note').textContent();
      assert(/true cuts missed by a median \d+\.\d\d s\.$/.test(metricsNote), `the note gives the cut error: ${metricsNote}`);
      const truthTier = await page.getByTestId('truth-tier').textContent();
      assert(/86_01_zhou\.csv, \d+ segments, \d+ labels/.test(truthTier), `the truth tier shows the CSV: ${truthTier}`);
      await page.screenshot({ path: join(artefacts, 'studio-86_01-truth.png') });
      console.log(`    86_01.amc: ${status}; initial acc/prec/rec ${initial.slice(0, 3).join(' ')}; final ${final.slice(0, 3).join(' ')}`);

      // Each result cut says whether it counted, each true cut where a cut counts (Zhou's ranges).
      const cuts = (await rowRanges(page)).slice(1).map((r) => r[0]);
      const { last } = await frameCounter(page);
      const box = await page.locator('#timeline-canvas').boundingBox();
      const width = box.width - 78;
      const tip = page.locator('#timeline-tooltip');
      const xOf = (frame) => box.x + 78 + ((frame + 0.5) / (last + 1)) * width;
      let correct = 0;
      for (const cut of cuts) {
        await page.mouse.move(xOf(cut), box.y + 18 + 12);
        const text = await tip.textContent();
        assert(/counts as (correct|wrong)/.test(text), `the cut at ${cut} says how it counted: ${text}`);
        if (text.includes('counts as correct')) correct++;
      }
      assert(
        correct === Number(/(\d+) of \d+ cuts correct/.exec(await page.getByTestId('metrics').textContent())?.[1] ?? -1),
        `the cuts marked correct (${correct}) are the metrics' correct cuts`,
      );
      // The third tier (tierLayout: an 18 px axis, then 3 tiers with 4 px gaps).
      const tierHeight = Math.floor((box.height - 2 - 18 - 3 * 4) / 3);
      const truthY = box.y + 18 + 4 + 2 * (tierHeight + 4) + tierHeight / 2;
      await page.mouse.move(xOf(1150), truthY); // 86_01's jump -> walk, range 1100-1200 in Zhou's labels
      const truthText = await tip.textContent();
      assert(/true cut at frame \d+[\s\S]*a cut inside \d+–\d+ counts/.test(truthText), `a true cut gives its window: ${truthText}`);
      assert(
        /the nearest cut is \d+ frames \(\d+\.\d\d s\) (later|earlier)/.test(truthText),
        `and how far the nearest cut is: ${truthText}`,
      );
    },
  },
  {
    name: 'at 1280x720 and 1920x1080: a one-row header, the viewer, every tier, the scores, Clusters and Run in sight; the table scrolls alone',
    needsData: true,
    async run({ page, baseUrl, data, artefacts }) {
      await openSample(page, baseUrl);
      const long = 'HDM_bd_03-03_01_a_very_long_take_name_as_exported_by_the_capture_software_120Hz.amc';
      await page.getByTestId('file-input').setInputFiles([
        { name: '86.asf', mimeType: 'text/plain', buffer: readFileSync(data('cmu86_zhou_aca/86.asf')) },
        { name: long, mimeType: 'text/plain', buffer: readFileSync(data('cmu86_zhou_aca/86_01.amc')) },
      ]);
      await waitSegmented(page, long, 300_000);
      const labels = readFileSync(data('cmu86_zhou_aca/86_01_zhou.csv'));
      await page.getByTestId('labels-input').setInputFiles({ name: '86_01_zhou.csv', mimeType: 'text/csv', buffer: labels });
      await page.getByTestId('compare-paper').check();
      await page.getByTestId('run').click();
      await waitSegmented(page, long, 300_000);
      await page.waitForFunction(() => document.querySelector('[data-testid="metrics"] tr[data-stage="paper"]'));
      for (const [width, height] of [
        [1280, 720],
        [1920, 1080],
      ]) {
        await page.setViewportSize({ width, height });
        await page.waitForTimeout(400);
        const layout = await page.evaluate(() => {
          const rect = (selector) => document.querySelector(selector).getBoundingClientRect();
          const side = rect('.side');
          const seen = (selector) => {
            const r = rect(selector);
            return r.height > 0 && r.top >= side.top - 1 && r.bottom <= side.bottom + 1 && r.bottom <= innerHeight;
          };
          const row = document.querySelector('[data-testid="segment-row"]').getBoundingClientRect();
          return {
            header: rect('.topbar').height,
            viewer: rect('#viewer').height,
            timelineBottom: rect('#timeline-canvas').bottom,
            legendBottom: rect('.tier-legend').bottom,
            tableRow: row.bottom <= innerHeight && row.top >= 0,
            scores: seen('[data-testid="metrics"] tr[data-stage="final"]'),
            clusters: seen('#param-clusters'),
            run: seen('#run'),
            status: seen('#status'),
            pageScroll: document.documentElement.scrollHeight > innerHeight,
          };
        });
        const sized = `${width}x${height}: ${JSON.stringify(layout)}`;
        assert(layout.header <= 50, `one header row at ${sized}`);
        // #27: at least 290 px at 1280x720 (it was 239), 40 % of the window's height at 1920x1080.
        const least = width === 1280 ? 290 : 0.4 * height;
        assert(layout.viewer >= least, `the viewer keeps at least ${least} px at ${sized}`);
        console.log(`    ${width}x${height}: viewer ${Math.round(layout.viewer)} px`);
        assert(layout.legendBottom <= height && layout.timelineBottom <= height, `every tier in sight at ${sized}`);
        assert(layout.scores && layout.clusters && layout.run && layout.status, `scores, Clusters and Run in sight at ${sized}`);
        assert(layout.tableRow, `the segments table in sight at ${sized}`);
        const tiers = await page.evaluate(() =>
          ['tier-final', 'tier-initial', 'tier-paper', 'tier-truth'].map((id) => document.getElementById(id).textContent !== ''),
        );
        assert(tiers.every(Boolean), `four tiers: ${tiers}`);
        // Working in the table scrolls the table, not the page.
        await page.locator('.table-wrap').evaluate((el) => (el.scrollTop = el.scrollHeight));
        await page.getByTestId('segment-row').last().getByTestId('segment-label').focus();
        assert((await page.evaluate(() => scrollY)) === 0, `the page did not scroll at ${width}x${height}`);
        // The teaching plots leave no empty slot in their grid: every point is in a plot or a gap between two.
        const holes = await page.evaluate(() => {
          const box = document.querySelector('.plots').getBoundingClientRect();
          const figures = [...document.querySelectorAll('.plots > figure')].map((f) => f.getBoundingClientRect());
          const near = (x, y) => figures.some((r) => x >= r.left - 12 && x <= r.right + 12 && y >= r.top - 12 && y <= r.bottom + 12);
          const missing = [];
          for (let y = box.top + 5; y < box.bottom; y += 25)
            for (let x = box.left + 5; x < box.right; x += 25) if (!near(x, y)) missing.push([x, y]);
          return missing.length;
        });
        assert(holes === 0, `no empty slot among the plots at ${width}x${height} (${holes} points in none)`);
        await page.screenshot({ path: join(artefacts, `studio-${width}x${height}.png`) });
        await page.screenshot({ path: join(artefacts, `studio-${width}x${height}-full.png`), fullPage: true });
      }
      // The weights plot: zoomed to its first ranks, the truth's k marked, a hover says what a click picks.
      const weights = page.locator('#plot-weights');
      const ranks = Number(await weights.getAttribute('data-ranks'));
      assert(ranks >= 12 && ranks <= 30, `the weights plot shows the first ranks only: ${ranks}`);
      assert((await weights.getAttribute('data-truth-k')) === '4', 'the truth has 4 labels, marked on the weights plot');
      const over = page.getByTestId('weights-over');
      await over.scrollIntoViewIfNeeded();
      const area = await over.boundingBox();
      await page.mouse.move(area.x + ((6 - 0.5) / ranks) * area.width, area.y + area.height / 2);
      assert(
        (await over.getAttribute('title')) === 'click: segment again with k = 6',
        `the hover names the k a click picks: ${await over.getAttribute('title')}`,
      );
      // The cut decision names its two curves and its two lines.
      const cutLegend = await page.locator('#plot-cut .line-legend').textContent();
      assert(/distance to \S+ \(before\).*to \S+ \(after\).*cut.*ACA’s/.test(cutLegend), `the cut decision's legend: ${cutLegend}`);
      const spaceLegend = await page.locator('#plot-space .line-legend').textContent();
      assert(/result’s cuts.*ground truth’s/.test(spaceLegend), `the behaviour context tells the two kinds of cut apart: ${spaceLegend}`);
      await page.locator('.plots').screenshot({ path: join(artefacts, 'plots-86_01.png') });
    },
  },
  {
    name: 'drag and drop a BVH file onto the page',
    needsData: true,
    async run({ page, baseUrl, data }) {
      await openSample(page, baseUrl);
      const text = readFileSync(data('bvh11_cmu131/131_03.bvh'), 'utf8');
      const transfer = await page.evaluateHandle((content) => {
        const dt = new DataTransfer();
        dt.items.add(new File([content], '131_03.bvh', { type: 'text/plain' }));
        return dt;
      }, text);
      await page.dispatchEvent('main', 'dragenter', { dataTransfer: transfer });
      assert(await page.locator('#drop-overlay').isVisible(), 'the drop overlay shows while dragging');
      await page.dispatchEvent('main', 'drop', { dataTransfer: transfer });
      await waitSegmented(page, '131_03.bvh');
      assert(!(await page.locator('#drop-overlay').isVisible()), 'the overlay hides after the drop');
      assert((await frameCounter(page)).last === 1101, '131_03.bvh has 1102 frames');
    },
  },
);

cases.push(
  {
    name: 'a skeleton dropped first is used for AMC files dropped later',
    needsData: true,
    async run({ page, baseUrl, data }) {
      await openSample(page, baseUrl);
      await page.getByTestId('file-input').setInputFiles(data('hdm05_ca_sheet04/HDM_bk.asf'));
      await page.waitForFunction(() => /Skeleton HDM_bk\.asf kept/.test(document.querySelector('[data-testid="status"]').textContent));
      await page.getByTestId('file-input').setInputFiles(data('hdm05_ca_sheet04/HDM_bk_walk.amc'));
      await waitSegmented(page, 'HDM_bk_walk.amc');
      assert(!(await page.getByTestId('error').isVisible()), 'no error: the remembered skeleton was used');
    },
  },
  {
    name: 'an AMC read with a skeleton of an earlier load says which, and warns when the names do not match',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const fixture = (name) => readFileSync(fileURLToPath(new URL(`../native/fixtures/${name}`, import.meta.url)));
      const file = (name, fixtureName) => ({ name, mimeType: 'text/plain', buffer: fixture(fixtureName) });
      await page.getByTestId('file-input').setInputFiles(file('person_a.asf', 'limbs.asf'));
      await page.waitForFunction(() => /Skeleton person_a\.asf kept/.test(document.querySelector('[data-testid="status"]').textContent));
      // Its own name: no warning, and the list says which skeleton it was read with.
      await page.getByTestId('file-input').setInputFiles(file('person_a_walk.amc', 'limbs.amc'));
      await waitSegmented(page, 'person_a_walk.amc');
      assert(!(await page.getByTestId('error').isVisible()), 'no warning when the AMC is named after the skeleton');
      let selected = await page.getByTestId('motion-select').evaluate((s) => s.selectedOptions[0].textContent);
      assert(selected.startsWith('person_a_walk.amc + person_a.asf'), `the motion list names the skeleton: ${selected}`);
      // Another person's name: read with the kept skeleton, and a warning that says so.
      await page.getByTestId('file-input').setInputFiles(file('person_b_walk.amc', 'limbs.amc'));
      await waitSegmented(page, 'person_b_walk.amc');
      const warning = (await page.getByTestId('error').textContent()).trim();
      assert(
        /person_b_walk\.amc: read with person_a\.asf from an earlier load/.test(warning),
        `a warning names the AMC and the skeleton: "${warning}"`,
      );
      selected = await page.getByTestId('motion-select').evaluate((s) => s.selectedOptions[0].textContent);
      assert(selected.startsWith('person_b_walk.amc + person_a.asf'), `the motion list names the skeleton: ${selected}`);
    },
  },
  {
    name: 'a Shift+drag range loops when played',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const box = await page.locator('#timeline-canvas').boundingBox();
      const { last } = await frameCounter(page);
      const width = box.width - 78;
      const xOf = (frame) => box.x + 78 + (frame / (last + 1)) * width;
      const y = box.y + 18 + 3 * 24; // below the cuts of the result tier
      await page.keyboard.down('Shift');
      await page.mouse.move(xOf(1200), y);
      await page.mouse.down();
      await page.mouse.move(xOf(1320), y, { steps: 5 });
      await page.mouse.up();
      await page.keyboard.up('Shift');
      assert(await page.locator('#loop').isChecked(), 'Loop is ticked for the range');
      await page.keyboard.press('Space');
      // 120 frames at 120 fps: 1 s; after 2.5 s of playing the playhead has wrapped and is still inside.
      const seen = [];
      for (let i = 0; i < 25; i++) {
        await page.waitForTimeout(100);
        seen.push((await frameCounter(page)).frame);
      }
      await page.keyboard.press('k');
      const lo = Math.min(...seen),
        hi = Math.max(...seen);
      assert(lo >= 1180 && hi <= 1340, `the playhead stays in the range: ${lo}..${hi}`);
      assert(
        seen.some((f, i) => i > 0 && f < seen[i - 1]),
        `it wraps back to the start: ${seen.join(',')}`,
      );
    },
  },
  {
    name: 'keyboard access: Tab reaches the controls with a visible focus ring',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      await page.keyboard.press('Tab');
      const first = await page.evaluate(() => document.activeElement?.id);
      assert(first === 'file-input', `Tab first reaches the file picker (got #${first})`);
      const ring = await page.evaluate(() => getComputedStyle(document.querySelector('label[for="file-input"]')).outlineStyle);
      assert(ring === 'solid', `the picker's visible label shows the focus (outline ${ring})`);
      for (let i = 0; i < 30; i++) {
        await page.keyboard.press('Tab');
        if ((await page.evaluate(() => document.activeElement?.id)) === 'run') break;
      }
      assert((await page.evaluate(() => document.activeElement?.id)) === 'run', 'Tab reaches Run');
      const outline = await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle);
      assert(outline === 'solid', `Run shows its focus (outline ${outline})`);
      const unlabelled = await page.evaluate(() =>
        [...document.querySelectorAll('input:not([type=hidden]), select')]
          .filter((el) => !el.labels?.length && !el.getAttribute('aria-label'))
          .map((el) => el.id || el.outerHTML.slice(0, 60)),
      );
      assert(unlabelled.length === 0, `every input has a label: ${unlabelled.join(', ')}`);
    },
  },
);

// Issue 27: what broke, and the rough edges.
const fixtureFile = (name, fixtureName) => ({
  name,
  mimeType: 'text/plain',
  buffer: readFileSync(fileURLToPath(new URL(`../native/fixtures/${fixtureName}`, import.meta.url))),
});

cases.push(
  {
    name: '#27: labels dropped with refused motions never go to the motion shown',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const { last } = await frameCounter(page);
      const truthBefore = await page.getByTestId('truth-tier').textContent();
      // Two skeletons, AMC files named after neither: both refused. Their CSVs would fit the
      // sample on screen (as many frames), which must not take them.
      const fits = (label) => ({ name: `${label}.csv`, mimeType: 'text/csv', buffer: Buffer.from(`1,${last + 1},${label}\n`) });
      await page
        .getByTestId('file-input')
        .setInputFiles([
          fixtureFile('a.asf', 'limbs.asf'),
          fixtureFile('b.asf', 'limbs.asf'),
          fixtureFile('take1.amc', 'limbs.amc'),
          fixtureFile('take2.amc', 'limbs.amc'),
          fits('take1'),
          fits('take2'),
        ]);
      const error = page.getByTestId('error');
      await error.waitFor({ state: 'visible', timeout: 30_000 });
      await page.waitForTimeout(500);
      const lines = await page.locator('#error-list li').allTextContents();
      assert(lines.length === 3, `one line per refused AMC and one for both CSVs: ${JSON.stringify(lines)}`);
      assert(
        /^2 labels files not applied, as their motions were not loaded: take1\.csv, take2\.csv$/.test(lines[2]),
        `the CSVs are said not applied: ${lines[2]}`,
      );
      assert((await page.getByTestId('truth-tier').textContent()) === truthBefore, 'the sample keeps its truth');
      assert((await page.getByTestId('motion-select').locator('option').count()) === 1, 'no motion was added');
      // A CSV named after no motion of its drop is not given to one of them either.
      await page
        .getByTestId('file-input')
        .setInputFiles([
          fixtureFile('walker.asf', 'limbs.asf'),
          fixtureFile('walker_01.amc', 'limbs.amc'),
          fixtureFile('walker_02.amc', 'limbs.amc'),
          { name: 'truth.csv', mimeType: 'text/csv', buffer: Buffer.from('1,10,a\n') },
        ]);
      await waitSegmented(page, 'walker_01.amc');
      const refused = await page.locator('#error-list li').allTextContents();
      assert(
        refused.length === 1 && /^truth\.csv: not applied: no motion dropped with it has a name it starts with/.test(refused[0]),
        `the unnamed CSV is refused: ${JSON.stringify(refused)}`,
      );
      assert((await page.getByTestId('truth-tier').textContent()) === '', 'walker_01.amc has no truth');
    },
  },
  {
    name: '#27: J then K, then play: forward at 1x from frame 0',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      await page.keyboard.press('End');
      await page.keyboard.press('j');
      await page.waitForTimeout(300);
      await page.keyboard.press('k');
      assert(
        (await page.locator('#speed-value').textContent()) === '1.0×',
        `K leaves the speed forward: ${await page.locator('#speed-value').textContent()}`,
      );
      await page.keyboard.press('Home');
      await page.getByTestId('play').click();
      await page.waitForTimeout(500);
      await page.getByTestId('play').click();
      const { frame, last } = await frameCounter(page);
      assert(frame > 0 && frame < last / 2, `play from frame 0 ran forward (frame ${frame} of ${last})`);
    },
  },
  {
    name: '#27: the tooltip of the previous motion goes when another one is shown',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const box = await page.locator('#timeline-canvas').boundingBox();
      await page.mouse.move(box.x + 78 + (box.width - 78) * 0.3, box.y + 40);
      const tip = page.locator('#timeline-tooltip');
      await tip.waitFor({ state: 'visible' });
      await page
        .getByTestId('file-input')
        .setInputFiles([fixtureFile('limbs.asf', 'limbs.asf'), fixtureFile('limbs_walk.amc', 'limbs.amc')]);
      await waitSegmented(page, 'limbs_walk.amc');
      assert(await tip.isHidden(), `no tooltip of sample.bvh over limbs_walk.amc: "${await tip.textContent()}"`);
      await page.mouse.move(box.x + 78 + (box.width - 78) * 0.5, box.y + 40);
      await tip.waitFor({ state: 'visible' });
    },
  },
  {
    name: '#27: each kind of clips zip has its own file name on a BVH take',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const names = [];
      for (const keep of [false, true])
        for (const inPlace of [false, true]) {
          await page.getByTestId('clips-keep-format').setChecked(keep);
          await page.getByTestId('clips-in-place').setChecked(inPlace);
          const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-clips').click()]);
          names.push(download.suggestedFilename());
        }
      assert(
        JSON.stringify(names) ===
          JSON.stringify([
            'sample-clips-bvh.zip',
            'sample-clips-bvh-in-place.zip',
            'sample-clips-bvh-own.zip',
            'sample-clips-bvh-own-in-place.zip',
          ]),
        `four names: ${names.join(', ')}`,
      );
    },
  },
  {
    name: '#27: a labels error cites its row’s line; one segment, one cluster in the singular',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const { last } = await frameCounter(page);
      const csv = `start_frame,end_frame,label\n1,900,walk\n\n901,${last + 50},run\n`;
      await page.getByTestId('labels-input').setInputFiles({ name: 'long.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
      const error = page.getByTestId('error');
      await error.waitFor({ state: 'visible', timeout: 30_000 });
      const message = (await error.textContent()).trim();
      assert(new RegExp(`long\\.csv:4: the labels cover frames 1\\.\\.${last + 50} but sample\\.bvh`).test(message), `line 4: ${message}`);
      await page.locator('#error-dismiss').click();
      await page.getByTestId('labels-input').setInputFiles({
        name: 'one.csv',
        mimeType: 'text/csv',
        buffer: Buffer.from(`1,${last + 1},walk\n`),
      });
      await page.waitForFunction(() => document.querySelector('#tier-truth')?.textContent?.includes('one.csv'));
      const truth = await page.getByTestId('truth-tier').textContent();
      assert(truth === 'Truth: one.csv, 1 segment, 1 label', `the truth tier in the singular: ${truth}`);
      while ((await rows(page)) > 1) await page.getByTestId('merge').first().click();
      const result = await page.getByTestId('tier-final').textContent();
      assert(result === 'Result (edited): 1 segment, 1 cluster', `the result tier in the singular: ${result}`);
      await page.waitForFunction(() => /of 0 cuts correct/.test(document.querySelector('#metrics .note')?.textContent ?? ''));
      const note = await page.locator('#metrics .note').textContent();
      assert(/one\.csv: 1 label, 0 true cuts; final result 0 of 0 cuts correct/.test(note), `the scores' note: ${note}`);
    },
  },
);

cases.push(
  {
    name: '#27: the error banner covers neither the frame counter nor the scores; the status stays one line when edited',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      const status = page.getByTestId('status');
      const oneLine = await status.evaluate((el) => el.getBoundingClientRect().height);
      await page.getByTestId('labels-input').setInputFiles({ name: 'bad.csv', mimeType: 'text/csv', buffer: Buffer.from('1,x,walk\n') });
      await page.getByTestId('error').waitFor({ state: 'visible', timeout: 30_000 });
      const overlaps = await page.evaluate(() => {
        const banner = document.getElementById('error').getBoundingClientRect();
        const hit = (id) => {
          const r = document.getElementById(id).getBoundingClientRect();
          return r.left < banner.right && r.right > banner.left && r.top < banner.bottom && r.bottom > banner.top;
        };
        return ['frame-counter', 'segment-badge', 'metrics-title', 'metrics', 'status', 'run'].filter(hit);
      });
      assert(overlaps.length === 0, `the banner covers ${overlaps.join(', ')}`);
      await page.locator('#error-dismiss').click();
      await page.getByTestId('merge').first().click();
      const text = await status.textContent();
      assert(/\(edited\)$/.test(text), `the status says edited: ${text}`);
      const after = await status.evaluate((el) => ({ height: el.getBoundingClientRect().height, cut: el.scrollWidth > el.clientWidth }));
      assert(after.height === oneLine && !after.cut, `"${text}" stays on one line, whole: ${JSON.stringify({ oneLine, ...after })}`);
    },
  },
  {
    name: '#27: the scores are those of motionseg eval on the same take, tolerant accuracy too',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      // The sample is `motionseg synth --seed 1`; the CLI of the same build, in Node.
      const cli = fileURLToPath(new URL('../../bin/motionseg.cjs', import.meta.url));
      const dir = mkdtempSync(join(tmpdir(), 'motionseg-eval-'));
      let evaluation;
      try {
        const [bvh, csv] = [join(dir, 'sample.bvh'), join(dir, 'sample.csv')];
        const made = spawnSync('node', [cli, 'synth', '--out', bvh, '--labels', csv, '--seed', '1'], { encoding: 'utf8' });
        assert(made.status === 0, `synth failed: ${made.stderr}`);
        const run = spawnSync('node', [cli, 'eval', bvh, '--labels', csv], { encoding: 'utf8', maxBuffer: 1 << 26 });
        assert(run.status === 0, `eval failed: ${run.stderr}`);
        evaluation = JSON.parse(run.stdout);
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }
      await page.waitForSelector('[data-testid="metrics"] tr[data-stage="final"]');
      const header = await page.$$eval('[data-testid="metrics"] thead th', (ths) => ths.map((th) => th.textContent));
      assert(header.includes('tolerant'), `a tolerant column: ${header}`);
      const pct = (v) => `${(v * 100).toFixed(1)} %`;
      for (const [stage, scores] of [
        ['final', evaluation],
        ['initial', evaluation.initial],
      ]) {
        const cells = await page.$$eval(`[data-testid="metrics"] tr[data-stage="${stage}"] td`, (tds) =>
          Object.fromEntries(tds.map((td) => [td.dataset.metric, td.textContent])),
        );
        const expected = {
          accuracy: pct(scores.accuracy),
          precision: pct(scores.precision),
          recall: pct(scores.recall),
          tolerant_accuracy: pct(scores.tolerant_accuracy),
          k: String(scores.k),
        };
        assert(
          JSON.stringify(cells) === JSON.stringify(expected),
          `${stage}: studio ${JSON.stringify(cells)}, eval ${JSON.stringify(expected)}`,
        );
      }
      const fits = await page.locator('#metrics table').evaluate((t) => t.scrollWidth <= t.parentElement.clientWidth);
      assert(fits, 'the scores table fits the side column');
    },
  },
);

/** Where the first screen's parts are (the viewer, every tier, the scores, Clusters, Run, a table row). */
async function firstScreen(page) {
  return page.evaluate(() => {
    const rect = (selector) => document.querySelector(selector).getBoundingClientRect();
    const side = rect('.side');
    const seen = (selector) => {
      const r = rect(selector);
      return r.height > 0 && r.top >= side.top - 1 && r.bottom <= side.bottom + 1 && r.bottom <= innerHeight;
    };
    const row = rect('[data-testid="segment-row"]');
    return {
      viewer: Math.round(rect('#viewer').height),
      timelineBottom: rect('#timeline-canvas').bottom,
      legendBottom: rect('.tier-legend').bottom,
      tableRow: row.bottom <= innerHeight && row.top >= 0,
      final: seen('[data-testid="metrics"] tr[data-stage="final"]'),
      paper: seen('[data-testid="metrics"] tr[data-stage="paper"]'),
      clusters: seen('#param-clusters'),
      run: seen('#run'),
      status: seen('#status'),
    };
  });
}

cases.push({
  name: '#27: at 1280x720 the viewer is at least 290 px tall, with every tier, the scores, Clusters and Run in sight',
  async run({ page, baseUrl, artefacts }) {
    await openSample(page, baseUrl);
    await page.getByTestId('compare-paper').check();
    await page.getByTestId('run').click();
    await waitSegmented(page, 'sample.bvh');
    await page.waitForSelector('[data-testid="metrics"] tr[data-stage="paper"]');
    for (const [width, height, least] of [
      [1280, 720, 290],
      [1920, 1080, 0.4 * 1080],
    ]) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(300);
      const at = await firstScreen(page);
      const sized = `${width}x${height}: ${JSON.stringify(at)}`;
      assert(at.viewer >= least, `the viewer is ${at.viewer} px tall, at least ${least} wanted, at ${sized}`);
      assert(at.legendBottom <= height && at.timelineBottom <= height, `every tier in sight at ${sized}`);
      assert(at.final && at.paper && at.clusters && at.run && at.status && at.tableRow, `in sight at ${sized}`);
      console.log(`    ${width}x${height}: viewer ${at.viewer} px`);
      await page.screenshot({ path: join(artefacts, `studio-first-screen-${width}x${height}.png`) });
    }
  },
});

cases.push({
  name: '#27: the plots beside the timeline, both in sight without scrolling; the choice kept through a reload',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    const inSight = () =>
      page.evaluate(() => {
        const seen = (el) => {
          const r = el.getBoundingClientRect();
          return r.width > 0 && r.top >= 0 && r.bottom <= window.innerHeight + 1;
        };
        return {
          timeline: seen(document.getElementById('timeline')),
          decision: seen(document.getElementById('plot-decision')),
          beside: Boolean(document.querySelector('.side .plots-section')),
          width: document.getElementById('plot-decision').clientWidth,
          canvas: document.querySelector('#plot-decision canvas')?.clientWidth ?? 0,
        };
      });
    const before = await inSight();
    assert(before.timeline && !before.decision && !before.beside, `below at first: ${JSON.stringify(before)}`);
    await page.getByTestId('plots-place').click();
    await page.waitForFunction(() => {
      const el = document.getElementById('plot-decision');
      return el.closest('.side') && Math.abs((el.querySelector('canvas')?.clientWidth ?? 0) - el.clientWidth) < 40;
    });
    const beside = await inSight();
    assert(
      beside.beside && beside.timeline && beside.decision,
      `beside, the timeline and the decision graph both in sight: ${JSON.stringify(beside)}`,
    );
    // The timeline's hover still shows in the plots.
    const box = await page.locator('#timeline').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.waitForFunction(() => document.querySelector('.plots')?.getAttribute('data-hover-frame'));
    await page.reload();
    await waitSegmented(page, 'sample.bvh');
    assert((await inSight()).beside, 'the choice is kept through a reload');
    await page.getByTestId('plots-place').click();
    assert(!(await inSight()).beside, 'and back below');
  },
});

cases.push({
  name: '#27: front, side and top camera presets; the root’s path drawn on the floor',
  async run({ page, baseUrl, artefacts }) {
    await openSample(page, baseUrl);
    const viewer = page.locator('#viewer');
    // The path: the picture with it and without it differ, on the floor.
    const pixels = () =>
      page.evaluate(() => {
        const gl = document.querySelector('#viewer canvas');
        const c = Object.assign(document.createElement('canvas'), { width: gl.width, height: gl.height });
        const ctx = c.getContext('2d');
        ctx.drawImage(gl, 0, 0);
        return Array.from(ctx.getImageData(0, 0, c.width, c.height).data);
      });
    await page.waitForTimeout(300);
    assert((await viewer.getAttribute('data-path')) === 'on', 'the path is shown by default');
    const withPath = await pixels();
    await page.locator('#show-path').uncheck();
    await page.waitForTimeout(300);
    assert((await viewer.getAttribute('data-path')) === 'off', 'unticked, the path goes');
    const without = await pixels();
    let changed = 0;
    for (let i = 0; i < withPath.length; i += 4)
      if (Math.abs(withPath[i] - without[i]) + Math.abs(withPath[i + 1] - without[i + 1]) + Math.abs(withPath[i + 2] - without[i + 2]) > 60)
        changed++;
    assert(changed > 100, `the path changes ${changed} pixels of the picture`);
    await page.locator('#show-path').check();
    // Presets, close up while following the root: a standing performer is tall from the front and
    // the side, and from the top no taller than wide.
    await page.locator('#follow-root').check();
    await page.waitForTimeout(1800);
    const shape = {};
    for (const preset of ['front', 'side', 'top']) {
      await page.locator(`#view-${preset}`).click();
      await page.waitForTimeout(1800);
      assert((await viewer.getAttribute('data-view')) === preset, `the viewer says ${preset}`);
      const box = await jointsBox(page);
      assert(box, `the skeleton is drawn from the ${preset}`);
      shape[preset] = (box.maxY - box.minY) / Math.max(1, box.maxX - box.minX);
      await page.screenshot({ path: join(artefacts, `viewer-preset-${preset}.png`) });
    }
    assert(shape.front > 1.5 && shape.side > 1.5 && shape.top < 1.2, `height / width of the joints: ${JSON.stringify(shape)}`);
    await page.locator('#reset-camera').click();
    assert((await viewer.getAttribute('data-view')) === null, 'Reset view leaves the preset');
  },
});

cases.push({
  name: '#27: a take reloaded the moment it is segmented comes back: its files are kept at once, whatever changes follow',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    const native = await openSynthTake(page, 'quick', 7200);
    await page.reload();
    const notice = page.getByTestId('session-notice');
    await notice.waitFor({ state: 'visible', timeout: 60_000 });
    await waitSegmented(page, 'quick.bvh');
    const text = await notice.textContent();
    assert(/2 motions \(sample\.bvh, quick\.bvh\)/.test(text), `the notice: ${text}`);
    assert(
      (await rows(page)) === native.segments.length,
      `its segments after the reload: ${await rows(page)} of ${native.segments.length}`,
    );
  },
});

cases.push({
  name: '#27: a reload restores the session (three motions, their labels, edits and undo) with one notice; Clear session forgets it',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    assert(await page.getByTestId('session-notice').isHidden(), 'no notice on a first visit');
    // The sample: a merge and a renamed cluster.
    await page.getByTestId('merge').first().click();
    const label = page.getByTestId('segment-label').first();
    await label.fill('warm-up');
    await label.press('Enter');
    // A second take with labels of its own.
    await page.getByTestId('file-input').setInputFiles([fixtureFile('limbs.asf', 'limbs.asf'), fixtureFile('limbs_walk.amc', 'limbs.amc')]);
    await waitSegmented(page, 'limbs_walk.amc');
    const { last } = await frameCounter(page);
    const half = Math.floor((last + 1) / 2);
    await page.getByTestId('labels-input').setInputFiles({
      name: 'limbs_walk_truth.csv',
      mimeType: 'text/csv',
      buffer: Buffer.from(`start_frame,end_frame,label\n1,${half},stand\n${half + 1},${last + 1},walk\n`),
    });
    await page.waitForFunction(() => document.querySelector('#tier-truth')?.textContent?.includes('limbs_walk_truth.csv'));
    // A third, split at its playhead.
    const cli = fileURLToPath(new URL('../../bin/motionseg.cjs', import.meta.url));
    const dir = mkdtempSync(join(tmpdir(), 'motionseg-session-'));
    try {
      const bvh = join(dir, 'other.bvh');
      const made = spawnSync('node', [cli, 'synth', '--out', bvh, '--labels', join(dir, 'other.csv'), '--seed', '2', '--frames', '1800'], {
        encoding: 'utf8',
      });
      assert(made.status === 0, `synth failed: ${made.stderr}`);
      await page.getByTestId('file-input').setInputFiles(bvh);
      await waitSegmented(page, 'other.bvh');
      await page.waitForTimeout(300); // a new motion's files are kept at once, read from the disk
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    await page.keyboard.press('Home');
    for (let i = 0; i < 5; i++) await page.keyboard.press('Shift+ArrowRight');
    await page.getByTestId('split').click();
    const motions = ['sample.bvh', 'limbs_walk.amc', 'other.bvh'];
    const exported = async () => {
      const out = {};
      for (const [index, motion] of motions.entries()) {
        await page.getByTestId('motion-select').selectOption({ index });
        await waitSegmented(page, motion);
        await page.waitForFunction(() => !/Scoring/.test(document.querySelector('#metrics')?.textContent ?? ''));
        const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-csv').click()]);
        out[motion] = {
          csv: readFileSync(await download.path(), 'utf8'),
          truth: await page.getByTestId('truth-tier').textContent(),
          // With how long the run took: the segmentation kept is shown, not made again.
          status: await page.getByTestId('status').textContent(),
          undo: await page.getByTestId('undo').isEnabled(),
        };
      }
      return out;
    };
    const before = await exported();
    await page.waitForTimeout(800); // the session is saved shortly after the last change
    await page.reload();
    const notice = page.getByTestId('session-notice');
    await notice.waitFor({ state: 'visible', timeout: 60_000 });
    await waitSegmented(page, 'other.bvh'); // the motion shown last
    const text = await notice.textContent();
    assert(/Restored the session saved .*: 3 motions \(sample\.bvh, limbs_walk\.amc, other\.bvh\)/.test(text), `the notice: ${text}`);
    const after = await exported();
    for (const motion of motions) {
      assert(after[motion].csv === before[motion].csv, `${motion}: the CSV export is byte-identical after the reload`);
      assert(
        JSON.stringify(after[motion]) === JSON.stringify(before[motion]),
        `${motion}: ${JSON.stringify({ before: before[motion], after: after[motion] })}`,
      );
    }
    assert(before['sample.bvh'].csv.includes(',warm-up,') && before['other.bvh'].undo, 'the edits were there to keep');
    // The undo history came back too: undoing the split on other.bvh gives the engine's segments.
    const rowsNow = await rows(page);
    await page.getByTestId('undo').click();
    assert((await rows(page)) === rowsNow - 1, 'undo after the reload removes the split');
    // Clear session: the sample alone, and nothing comes back on the next reload.
    await page.getByTestId('session-clear').click();
    await page.waitForFunction(() => document.querySelectorAll('#motion-select option').length === 1);
    await page.waitForFunction(() => /^\d+ segments?, /.test(document.querySelector('#status').textContent));
    await waitSegmented(page, 'sample.bvh');
    assert((await page.getByTestId('motion-select').locator('option').count()) === 1, 'only the sample after clearing');
    await page.waitForTimeout(800);
    await page.reload();
    await waitSegmented(page, 'sample.bvh');
    assert(await notice.isHidden(), 'nothing restored after clearing');
    assert((await page.getByTestId('motion-select').locator('option').count()) === 1, 'the sample alone');
    assert(!/\(edited\)/.test(await page.getByTestId('status').textContent()), 'and unedited');
  },
});

cases.push(
  {
    name: '#27: ELAN .eaf export: result and truth tiers in milliseconds, and it loads back as the same truth',
    async run({ page, baseUrl }) {
      await openSample(page, baseUrl);
      await page.waitForSelector('[data-testid="metrics"] tr[data-stage="final"]');
      const finalBefore = await page.locator('[data-testid="metrics"] tr[data-stage="final"]').textContent();
      const truthBefore = await page.getByTestId('truth-tier').textContent();
      const ranges = await rowRanges(page);
      const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-eaf').click()]);
      assert(download.suggestedFilename() === 'sample-segments.eaf', `file name ${download.suggestedFilename()}`);
      const eaf = readFileSync(await download.path(), 'utf8');
      assert(
        /^<\?xml version="1\.0" encoding="UTF-8"\?>\n<ANNOTATION_DOCUMENT [^>]*FORMAT="3\.0" VERSION="3\.0"/.test(eaf),
        'an EAF 3.0 document',
      );
      const order = [...eaf.matchAll(/^ {4}<([A-Z_]+)/gm)].map((m) => m[1]);
      assert(
        order.join(',') === 'HEADER,TIME_ORDER,TIER,TIER,LINGUISTIC_TYPE,CONSTRAINT,CONSTRAINT,CONSTRAINT,CONSTRAINT',
        `EAF 3.0's element order: ${order.join(',')}`,
      );
      const slots = new Map([...eaf.matchAll(/TIME_SLOT_ID="(ts\d+)" TIME_VALUE="(\d+)"/g)].map((m) => [m[1], Number(m[2])]));
      const result = eaf.slice(eaf.indexOf('TIER_ID="Result"'), eaf.indexOf('TIER_ID="Truth"'));
      const starts = [...result.matchAll(/TIME_SLOT_REF1="(ts\d+)"/g)].map((m) => slots.get(m[1]));
      assert(
        JSON.stringify(starts) === JSON.stringify(ranges.map(([s]) => Math.round((s * 1000) / 120))),
        `the result's annotations start at its segments' times in ms: ${starts}`,
      );
      // Loaded back as labels: its Truth tier is the truth, with the same scores.
      await page
        .getByTestId('labels-input')
        .setInputFiles({ name: 'sample-segments.eaf', mimeType: 'application/xml', buffer: Buffer.from(eaf) });
      await page.waitForFunction(() => document.querySelector('#tier-truth')?.textContent?.includes('sample-segments.eaf'));
      await page.waitForSelector('[data-testid="metrics"] tr[data-stage="final"]');
      const truthAfter = await page.getByTestId('truth-tier').textContent();
      assert(
        truthAfter === truthBefore.replace('sample-labels.csv', 'sample-segments.eaf'),
        `the same truth: ${truthAfter} / ${truthBefore}`,
      );
      const finalAfter = await page.locator('[data-testid="metrics"] tr[data-stage="final"]').textContent();
      assert(finalAfter === finalBefore, `the same scores: ${finalAfter} / ${finalBefore}`);
      const notice = await page.locator('#session-notice-text').textContent();
      assert(
        /^sample-segments\.eaf: tier “Truth” \(10 annotations\) is the truth; 1 other tier shown under it \(“Result”\)\.$/.test(notice),
        `the notice: ${notice}`,
      );
      const legend = await page.getByTestId('tier-annotations').textContent();
      assert(legend === `ELAN tiers: Result (${ranges.length} annotations), from sample-segments.eaf`, `the ELAN tier: ${legend}`);
    },
  },
  {
    name: '#27: the .eaf ELAN wrote imports: a time-aligned tier as the truth, what is not shown named',
    needsData: true,
    async run({ page, baseUrl, data }) {
      await openSample(page, baseUrl);
      // A 50 s take, for the 44 s of annotations.
      const cli = fileURLToPath(new URL('../../bin/motionseg.cjs', import.meta.url));
      const dir = mkdtempSync(join(tmpdir(), 'motionseg-eaf-'));
      try {
        const bvh = join(dir, 'fifty.bvh');
        const made = spawnSync('node', [cli, 'synth', '--out', bvh, '--labels', join(dir, 'x.csv'), '--frames', '6000'], {
          encoding: 'utf8',
        });
        assert(made.status === 0, `synth failed: ${made.stderr}`);
        await page.getByTestId('file-input').setInputFiles(bvh);
        await waitSegmented(page, 'fifty.bvh');
        await page.waitForTimeout(300);
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }
      await page.getByTestId('labels-input').setInputFiles(data('elan_eaf/example.eaf'));
      await page.waitForFunction(() => document.querySelector('#tier-truth')?.textContent?.includes('example.eaf'), null, {
        timeout: 30_000,
      });
      assert(await page.getByTestId('error').isHidden(), `no error: ${await page.getByTestId('error').textContent()}`);
      const notice = await page.locator('#session-notice-text').textContent();
      assert(
        /^example\.eaf: tier “\S[^”]*” \(\d+ annotations\) is the truth; \d+ other tiers shown under it \(“Event”, .*\); 13 time slots without a time placed between their neighbours\. Not shown: \d+ dependent tiers of symbolic annotations .*6 controlled vocabularies\.$/.test(
          notice,
        ),
        `the notice names what is shown and what is not: ${notice}`,
      );
      const legend = await page.getByTestId('tier-annotations').textContent();
      assert(/^ELAN tiers: Event \(1 annotation\), .*, from example\.eaf$/.test(legend), `the ELAN tiers: ${legend}`);
      // Exported again, every time-aligned tier of the file is in it, with its annotations.
      const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-eaf').click()]);
      const again = readFileSync(await download.path(), 'utf8');
      const original = readFileSync(data('elan_eaf/example.eaf'), 'utf8');
      const counts = (text) =>
        Object.fromEntries(
          [...text.matchAll(/<TIER [^>]*TIER_ID="([^"]+)"[^>]*?(\/>|>[\s\S]*?<\/TIER>)/g)].map((m) => [
            m[1],
            (m[2].match(/<ALIGNABLE_ANNOTATION /g) ?? []).length,
          ]),
        );
      const before = Object.entries(counts(original)).filter(([, n]) => n > 0);
      const after = counts(again);
      assert(
        before.every(([id, n]) => after[id] === n),
        `every time-aligned tier with its annotations: ${JSON.stringify(before)} -> ${JSON.stringify(after)}`,
      );
      await page.waitForSelector('[data-testid="metrics"] tr[data-stage="final"]');
      const truth = await page.getByTestId('truth-tier').textContent();
      assert(/example\.eaf, \d+ segments, \d+ labels, \d+ frames unlabelled/.test(truth), `the truth tier: ${truth}`);
    },
  },
);

cases.push({
  name: '#27: while a cut is dragged, the tooltip describes the dragged cut, not what is under the pointer',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    const before = await rowRanges(page);
    const box = await page.locator('#timeline-canvas').boundingBox();
    const { last } = await frameCounter(page);
    const width = box.width - 78;
    const xOf = (frame) => box.x + 78 + (frame / (last + 1)) * width;
    const y = box.y + 18 + 12;
    await page.mouse.move(xOf(before[1][0]), y);
    await page.mouse.down();
    await page.mouse.move(xOf(10), y, { steps: 8 }); // past where the cut stops: 0.25 s (30 frames) from the start
    const tip = (await page.locator('#timeline-tooltip').textContent()).trim();
    await page.mouse.up();
    assert(
      tip ===
        `moving the cut at frame 30 (0.25 s)\nbefore it: frames 0–29 (250 ms)\nafter it: frames 30–${before[1][1] - 1} (${((before[1][1] - 30) / 120).toFixed(2)} s)`,
      `the tooltip while dragging: ${JSON.stringify(tip)}`,
    );
  },
});

cases.push({
  name: '#27: the session saved as a project file opens again (edits, labels); a newer project is refused whole',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    await page.getByTestId('merge').first().click();
    const label = page.getByTestId('segment-label').nth(1);
    await label.fill('stretch');
    await label.press('Enter');
    await page.getByTestId('file-input').setInputFiles([fixtureFile('limbs.asf', 'limbs.asf'), fixtureFile('limbs_walk.amc', 'limbs.amc')]);
    await waitSegmented(page, 'limbs_walk.amc');
    const csvOf = async (index, motion) => {
      await page.getByTestId('motion-select').selectOption({ index });
      await waitSegmented(page, motion);
      await page.waitForFunction(() => !/Scoring/.test(document.querySelector('#metrics')?.textContent ?? ''));
      const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-csv').click()]);
      return readFileSync(await download.path(), 'utf8');
    };
    const before = [await csvOf(0, 'sample.bvh'), await csvOf(1, 'limbs_walk.amc')];
    const [saved] = await Promise.all([page.waitForEvent('download'), page.getByTestId('session-save').click()]);
    assert(/^motionseg-session-\d{4}-\d\d-\d\d\.motionseg$/.test(saved.suggestedFilename()), `file name ${saved.suggestedFilename()}`);
    const project = readFileSync(await saved.path());
    const entries = unzipSync(project);
    const doc = JSON.parse(strFromU8(entries['project.json']));
    assert(
      doc.format === 'motionseg-project' && doc.version === 1 && doc.motions.length === 2,
      `project.json: ${JSON.stringify(doc).slice(0, 200)}`,
    );
    // Elsewhere (a fresh studio): the project opens with the edits and names.
    await page.getByTestId('session-clear').click();
    await page.waitForFunction(() => document.querySelectorAll('#motion-select option').length === 1);
    await page.waitForFunction(() => /^\d+ segments?, /.test(document.querySelector('#status').textContent));
    await waitSegmented(page, 'sample.bvh');
    // A newer project is refused whole: nothing opens, nothing open changes.
    doc.version = 2;
    const newer = Object.fromEntries(Object.entries(entries));
    newer['project.json'] = Buffer.from(JSON.stringify(doc));
    const { zipSync } = await import('fflate');
    await page
      .getByTestId('file-input')
      .setInputFiles({ name: 'newer.motionseg', mimeType: 'application/zip', buffer: Buffer.from(zipSync(newer)) });
    await page.getByTestId('error').waitFor({ state: 'visible', timeout: 30_000 });
    const message = (await page.locator('#error-list').textContent()).trim();
    assert(
      /^newer\.motionseg:0: a project of a newer studio \(version 2; this one reads 1\); nothing was opened$/.test(message),
      `refused: ${message}`,
    );
    assert((await page.getByTestId('motion-select').locator('option').count()) === 1, 'nothing was opened');
    await page.locator('#error-dismiss').click();
    await page.getByTestId('file-input').setInputFiles({ name: saved.suggestedFilename(), mimeType: 'application/zip', buffer: project });
    await page.locator('#session-notice-text').filter({ hasText: 'Opened' }).waitFor({ timeout: 60_000 });
    const options = await page.getByTestId('motion-select').locator('option').allTextContents();
    assert(options.length === 3, `the sample and the project's two motions: ${options.join(' | ')}`);
    const after = [await csvOf(1, 'sample.bvh'), await csvOf(2, 'limbs_walk.amc')];
    assert(after[0] === before[0] && after[1] === before[1], `the CSV exports are the same:\n${before[0]}\n---\n${after[0]}`);
    assert(before[0].includes(',stretch,'), 'the renamed cluster came with it');
    await page.getByTestId('motion-select').selectOption({ index: 1 });
    await waitSegmented(page, 'sample.bvh');
    assert(await page.getByTestId('undo').isEnabled(), 'and its undo history');
  },
});

cases.push({
  name: '#27: closing asks only when work is not kept: a newer session left stored is refused, and then closing after an edit asks',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    const asked = async (p) => {
      const dialogs = [];
      p.on('dialog', (d) => {
        dialogs.push(d.type());
        void d.accept();
      });
      await p.close({ runBeforeUnload: true });
      await new Promise((r) => setTimeout(r, 500));
      return dialogs.includes('beforeunload');
    };
    // Kept: an edit, saved a moment later; closing loses nothing and asks nothing. The state line
    // is cleared first, so that only the save of the edit can write "saved" into it again.
    await page.evaluate(() => (document.getElementById('session-state').textContent = ''));
    await page.getByTestId('merge').first().click();
    await page.waitForFunction(() => {
      const state = document.getElementById('session-state');
      return /^saved /.test(state.textContent) && state.dataset.pending === 'false';
    });
    const context = page.context();
    assert(!(await asked(page)), 'no question when the session is kept');
    // A session of a newer studio in the storage: not restored, not overwritten, so not kept.
    const next = await context.newPage();
    await next.goto(baseUrl);
    await waitSegmented(next, 'sample.bvh');
    await next.evaluate(
      () =>
        new Promise((resolve, reject) => {
          const open = indexedDB.open('motionseg-studio');
          open.onsuccess = () => {
            const tx = open.result.transaction('session', 'readwrite');
            tx.objectStore('session').put({ version: 99, savedAt: 1, current: null, motions: [] }, 'current');
            tx.oncomplete = () => resolve();
            tx.onerror = () => reject(tx.error);
          };
        }),
    );
    await next.reload();
    await waitSegmented(next, 'sample.bvh');
    const error = (await next.locator('#error-list').textContent()).trim();
    assert(
      /^The saved session was not restored: a session of a newer studio \(format 99; this one reads 1\)/.test(error),
      `refused: ${error}`,
    );
    await next.locator('#error-dismiss').click();
    await next.getByTestId('merge').first().click();
    await next.waitForTimeout(600);
    assert(await asked(next), 'closing asks: the edit cannot be kept');
  },
});

// #26: the behaviour library in the studio.
cases.push({
  name: '#26: takes segmented together share one vocabulary: a rename shows in both, the library is saved and names a third take',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    const dir = mkdtempSync(join(tmpdir(), 'motionseg-library-'));
    try {
      await openSynthTake(page, 'second', 2400, undefined, 2);
      await page.getByTestId('library-together').click();
      await page.waitForFunction(() =>
        /Behaviour library from 2 takes segmented together: \d+ behaviours/.test(document.getElementById('status').textContent),
      );
      const legend = async () => (await page.getByTestId('tier-library').textContent()).trim();
      assert(/^Library: \d+ segments named /.test(await legend()), `the take shown has a library tier: ${await legend()}`);
      // A behaviour the two takes share, renamed: its new name in both takes' tiers.
      const shared = page
        .locator('[data-testid="library-rows"] tr')
        .filter({ has: page.locator('td:nth-child(4)', { hasText: /^2$/ }) })
        .first();
      assert((await shared.count()) === 1, 'the two takes share a behaviour');
      await shared.getByTestId('library-name').fill('stroll');
      await shared.getByTestId('library-name').press('Enter');
      await page.waitForFunction(() => document.getElementById('tier-library').textContent.includes('stroll'));
      await page.getByTestId('motion-select').selectOption({ index: 0 });
      await page.waitForFunction(() => document.getElementById('tier-library').textContent.includes('stroll'));
      // Its segments in both takes, listed.
      await shared.getByRole('button', { name: 'Segments' }).click();
      const listed = await page.getByTestId('library-segments').textContent();
      assert(listed.includes('sample.bvh') && listed.includes('second.bvh'), `the shared behaviour's segments in both takes: ${listed}`);
      // Undo brings the old name back; the library is saved as a file.
      await page.getByTestId('library-undo').click();
      await page.waitForFunction(() => !document.getElementById('tier-library').textContent.includes('stroll'));
      await shared.getByTestId('library-name').fill('stroll');
      await shared.getByTestId('library-name').press('Enter');
      await page.waitForFunction(() => document.getElementById('tier-library').textContent.includes('stroll'));
      const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('library-save').click()]);
      const saved = JSON.parse(readFileSync(await download.path(), 'utf8'));
      assert(saved.format === 'motionseg behaviour library' && saved.version === 3, 'a library file');
      assert(
        saved.behaviours.some((b) => b.name === 'stroll'),
        'with the new name',
      );
      // A third take, named by the library; the CLI names it the same from the saved file.
      const library = join(dir, 'saved.json');
      spawnSync('cp', [await download.path(), library]);
      const native = await openSynthTake(page, 'third', 2400, undefined, 3, ['--library', library]);
      await page.getByTestId('library-apply').click();
      await page.waitForFunction(() =>
        /third\.bvh named by the library: \d+ segments, \d+ unknown/.test(document.getElementById('status').textContent),
      );
      const nativeNamed = native.library.segments.filter((s) => s.behaviour !== null).map((s) => s.label);
      const shown = await legend();
      assert(
        nativeNamed.every((label) => shown.includes(label)),
        `the studio names the third take as the CLI does: "${shown}" against ${nativeNamed}`,
      );
      // The library is kept with the session: after a reload it names its takes again, the new name kept.
      await page.waitForFunction(() => {
        const state = document.getElementById('session-state');
        return /^saved /.test(state.textContent) && state.dataset.pending === 'false';
      });
      await page.reload();
      await page.waitForFunction(
        () => /behaviours over 3 takes|behaviours over 2 takes/.test(document.getElementById('library-summary').textContent),
        null,
        {
          timeout: 120_000,
        },
      );
      const restored = await page
        .getByTestId('library-rows')
        .locator('input')
        .evaluateAll((inputs) => inputs.map((i) => i.value));
      assert(restored.includes('stroll'), `the renamed behaviour after a reload: ${restored}`);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  },
});

cases.push({
  name: '#27: an AMC no skeleton name fits takes the one with its bones, and a notice says which and why',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    const fixture = (name) => readFileSync(fileURLToPath(new URL(`../native/fixtures/${name}`, import.meta.url)));
    // Two skeletons, neither a prefix of the take's name; only limbs.asf has the bones its frames name.
    await page.getByTestId('file-input').setInputFiles([
      { name: 'tiny.asf', mimeType: 'text/plain', buffer: fixture('tiny.asf') },
      { name: 'limbs.asf', mimeType: 'text/plain', buffer: fixture('limbs.asf') },
      { name: 'session_take.amc', mimeType: 'text/plain', buffer: fixture('limbs.amc') },
    ]);
    await page.waitForFunction(() => /session_take\.amc/.test(document.getElementById('motion-select').textContent));
    const option = await page.locator('#motion-select option:checked').textContent();
    assert(option.includes('session_take.amc + limbs.asf'), `read with limbs.asf: ${option}`);
    const notice = (await page.locator('#session-notice-text').textContent()).trim();
    assert(
      notice === 'session_take.amc: read with limbs.asf, as it is the only skeleton with all 14 bones its frames name',
      `the notice says which and why: ${notice}`,
    );
  },
});

cases.push({
  name: "#27: tiers of one's own: the truth corrected with the result's rules, a tier made from the result, edited, undone, written to ELAN and kept",
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    const truthCount = async () => Number(/, (\d+) segments?,/.exec(await page.getByTestId('truth-tier').textContent())[1]);
    const before = await truthCount();
    // The truth: split at 3 s, the new stretch named, then undone.
    await page.getByTestId('edit-tier').selectOption('truth');
    await page.keyboard.press('Home');
    for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('s');
    await page.waitForFunction((n) => new RegExp(`, ${n} segments,`).test(document.getElementById('tier-truth').textContent), before + 1);
    assert(
      (await rows(page)) > 0 && !/\(edited\)/.test(await page.getByTestId('status').textContent()),
      'the result is not what was edited',
    );
    const labels = async () => Number(/(\d+) labels?/.exec(await page.getByTestId('truth-tier').textContent())[1]);
    const labelsBefore = await labels();
    const label = page.getByTestId('tier-label');
    await label.fill('corrected');
    await label.press('Enter');
    await page.waitForFunction(
      (n) => new RegExp(`, ${n} labels`).test(document.getElementById('tier-truth').textContent),
      labelsBefore + 1,
    );
    await page.getByTestId('undo').click();
    await page.getByTestId('undo').click();
    await page.waitForFunction((n) => new RegExp(`, ${n} segments,`).test(document.getElementById('tier-truth').textContent), before);
    // A tier of one's own from the result: shown, chosen for edits, a split on it goes there.
    const results = await rows(page);
    await page.getByTestId('new-tier').click();
    await page.waitForFunction(() => /Tier 1 \(\d+ annotations?\)/.test(document.getElementById('tier-annotations').textContent));
    assert((await page.getByTestId('edit-tier').inputValue()) === 'annotation-0', 'edits go to the new tier');
    await page.keyboard.press('s');
    await page.waitForFunction(
      (n) => document.getElementById('tier-annotations').textContent.includes(`Tier 1 (${n} annotations)`),
      results + 1,
    );
    assert((await rows(page)) === results && (await truthCount()) === before, 'neither the result nor the truth changed');
    // Written to ELAN with the result and the truth; kept with the session.
    const [eaf] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-eaf').click()]);
    const xml = readFileSync(await eaf.path(), 'utf8');
    assert(xml.includes('TIER_ID="Tier 1"'), 'the ELAN file has the tier');
    await page.waitForFunction(() => {
      const state = document.getElementById('session-state');
      return /^saved /.test(state.textContent) && state.dataset.pending === 'false';
    });
    await page.reload();
    await page.waitForFunction(
      (n) => document.getElementById('tier-annotations').textContent.includes(`Tier 1 (${n} annotations)`),
      results + 1,
      {
        timeout: 120_000,
      },
    );
  },
});

cases.push({
  name: '#27: a note on a segment of the result or of the truth: on the Notes tier, in the JSON and ELAN exports, undone like any edit',
  async run({ page, baseUrl }) {
    await openSample(page, baseUrl);
    const note = page.getByTestId('segment-note').nth(1);
    await note.fill('feet slide here');
    await note.press('Enter');
    await page.waitForFunction(() => /Notes \(1 annotation\)/.test(document.getElementById('tier-annotations').textContent));
    const [json] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-json').click()]);
    const doc = JSON.parse(readFileSync(await json.path(), 'utf8'));
    assert(
      doc.segments[1].note === 'feet slide here' && !('note' in doc.segments[0]),
      `the note in the JSON: ${JSON.stringify(doc.segments.slice(0, 2))}`,
    );
    await page.getByTestId('undo').click();
    await page.waitForFunction(() => !/Notes/.test(document.getElementById('tier-annotations').textContent));
    assert((await page.getByTestId('segment-note').nth(1).inputValue()) === '', 'undone, the note is gone');
    // A note on the truth's stretch under the playhead: over exactly that stretch's frames.
    await page.getByTestId('edit-tier').selectOption('truth');
    const truthNote = page.getByTestId('tier-note');
    assert(await truthNote.isVisible(), 'the note field shows for the truth');
    await truthNote.fill('the walk starts late');
    await truthNote.press('Enter');
    await page.waitForFunction(() => /Notes \(1 annotation\)/.test(document.getElementById('tier-annotations').textContent));
    const [withTruthNote] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-eaf').click()]);
    const eaf = readFileSync(await withTruthNote.path(), 'utf8');
    assert(eaf.includes('the walk starts late'), "the truth stretch's note is written to ELAN");
    assert((await truthNote.inputValue()) === 'the walk starts late', "the field shows the stretch's note");
    await page.getByTestId('edit-tier').selectOption('final');
    assert(await truthNote.isHidden(), 'no note field for the result (its table has one a segment)');
  },
});
