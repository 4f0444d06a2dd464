#!/usr/bin/env node
// End-to-end runner: builds the studio (vite build), serves dist/ from a tiny static server on a
// free port, drives Debian's Chromium through playwright-core, and runs the cases in cases.mjs.
// Prints one line per case and a final "N passed, N failed"; exits 1 when any case failed.
//
//   node tests/e2e/run.mjs [--no-build] [--only <substring>] [--headed] [--fake]
//
// --fake builds against tests/js/fake-client.ts instead of the WASM module (for working on the
// page alone; the cases that check the engine's numbers may then fail).
//
// Environment: MOTIONSEG_DATA (default ../shared/data beside the checkout) for the cases that
// need real motion capture (they are skipped, with a message, when it is absent);
// CHROMIUM (default /usr/bin/chromium).

import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, serve } from './browser.mjs';
import { cases } from './cases.mjs';

const repo = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const fake = process.argv.includes('--fake');
const dist = fake ? join(repo, 'build', 'web-fake-dist') : join(repo, 'dist');
const artefacts = join(repo, 'test-results');
const dataDir = process.env.MOTIONSEG_DATA ?? resolve(repo, '../shared/data');
const args = process.argv.slice(2);
const flag = (name) => args.includes(name);
const only = args.includes('--only') ? args[args.indexOf('--only') + 1] : null;
// Every case runs at 1280x720 (the context's viewport); the studio-as-a-workplace cases (#27)
// again at 1920x1080, unless a case sizes its own window (its name says "1280x720").
const SECOND_SIZE = { width: 1920, height: 1080 };
const runsAtBothSizes = (testCase) => testCase.name.startsWith('#27') && !testCase.name.includes('1280x720');

function build() {
  console.log('e2e: building the studio (vite build)');
  const config = fake ? 'tests/e2e/vite.fake.config.ts' : 'web/vite.config.ts';
  const result = spawnSync('npx', ['vite', 'build', '--config', config, '--logLevel', 'warn'], {
    cwd: repo,
    stdio: 'inherit',
  });
  if (result.status !== 0) {
    console.error('e2e: vite build failed');
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
}

async function main() {
  if (!flag('--no-build')) build();
  if (!existsSync(join(dist, 'index.html'))) {
    console.error(`e2e: ${dist}/index.html is missing; run without --no-build`);
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
  mkdirSync(artefacts, { recursive: true });
  // Screenshots of failures from an earlier run would be mistaken for this run's.
  for (const name of readdirSync(artefacts)) if (/^failed-.*\.png$/.test(name)) rmSync(join(artefacts, name));
  const server = await serve(dist);
  const baseUrl = `http://127.0.0.1:${server.address().port}/`;
  const profile = mkdtempSync(join(tmpdir(), 'motionseg-e2e-'));
  const haveData = existsSync(join(dataDir, 'SOURCES.md'));
  if (!haveData) console.log(`e2e: no motion-capture data at ${dataDir}; cases that need it are skipped (set MOTIONSEG_DATA)`);

  const context = await launchChromium(profile, { headed: flag('--headed') });

  let passed = 0;
  let failed = 0;
  let skipped = 0;
  const selected = cases
    .filter((c) => !only || c.name.includes(only))
    .flatMap((c) => (runsAtBothSizes(c) ? [c, { ...c, name: `${c.name} [1920x1080]`, size: SECOND_SIZE }] : [c]));
  for (const testCase of selected) {
    if (testCase.needsData && !haveData) {
      skipped++;
      console.log(`- ${testCase.name} (skipped: needs ${dataDir}, set MOTIONSEG_DATA)`);
      continue;
    }
    const page = await context.newPage();
    if (testCase.size) await page.setViewportSize(testCase.size);
    // Every case starts from the sample and the defaults: the session and the choices an earlier
    // case left in the browser's storage (one profile for the run) would be restored instead.
    const cdp = await context.newCDPSession(page);
    await cdp.send('Storage.clearDataForOrigin', { origin: new URL(baseUrl).origin, storageTypes: 'indexeddb,local_storage' });
    await cdp.detach();
    const consoleErrors = [];
    page.on('console', (message) => {
      if (message.type() === 'error') consoleErrors.push(message.text());
    });
    page.on('pageerror', (error) => consoleErrors.push(`uncaught: ${error.message}`));
    // The Web Worker's own errors fail a case as the page's do.
    page.on('worker', (worker) =>
      worker.on('console', (message) => {
        if (message.type() === 'error') consoleErrors.push(`worker: ${message.text()}`);
      }),
    );
    const started = Date.now();
    try {
      await testCase.run({ page, baseUrl, dataDir, artefacts, data: (rel) => join(dataDir, rel) });
      if (consoleErrors.length) throw new Error(`console errors:\n    ${consoleErrors.join('\n    ')}`);
      passed++;
      console.log(`✓ ${testCase.name} (${Date.now() - started} ms)`);
    } catch (error) {
      failed++;
      console.log(
        `✗ ${testCase.name} (${Date.now() - started} ms)\n    ${String(error?.stack ?? error)
          .split('\n')
          .slice(0, 6)
          .join('\n    ')}`,
      );
      const shot = join(artefacts, `failed-${testCase.name.replace(/[^\w]+/g, '_')}.png`);
      await page.screenshot({ path: shot, fullPage: true }).catch(() => {});
      console.log(`    screenshot: ${shot}`);
    } finally {
      await page.close().catch(() => {});
    }
  }
  await context.close();
  server.close();
  rmSync(profile, { recursive: true, force: true });
  if (skipped) console.log(`${skipped} skipped`);
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((error) => {
  console.error(error);
  console.log('0 passed, 1 failed');
  process.exit(1);
});
