import { createServer } from 'node:http';
import { readFileSync, existsSync, statSync } from 'node:fs';
import { join, extname } from 'node:path';
import { chromium } from 'playwright-core';
const root = '/work/main/dist';
const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.svg': 'image/svg+xml' };
const server = createServer((req, res) => { let f = join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname)); if (existsSync(f) && statSync(f).isDirectory()) f = join(f, 'index.html'); if (!existsSync(f)) { res.writeHead(404).end(); return; } res.writeHead(200, { 'content-type': MIME[extname(f)] ?? 'application/octet-stream' }); res.end(readFileSync(f)); });
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const url = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu'] });
const page = await browser.newPage({ viewport: { width: Number(process.env.W ?? 1280), height: Number(process.env.H ?? 800) } });
page.on('console', (m) => { if (m.type() === 'error') console.log('console error', m.text()); });
await page.goto(url);
await page.waitForSelector('[data-testid="status"][data-state="done"]', { timeout: 60000 });
const D = '/work/shared/data/cmu86_zhou_aca/';
if (process.env.LOAD !== '0') {
  await page.getByTestId('file-input').setInputFiles([D + '86.asf', D + '86_09.amc', D + '86_09_zhou.csv']);
  await page.waitForSelector('[data-testid="status"][data-state="done"][data-motion="86_09.amc"]', { timeout: 120000 });
}
await page.waitForTimeout(1000);
await page.screenshot({ path: process.env.OUT ?? '/tmp/shot.png', fullPage: !process.env.CLIP, clip: process.env.CLIP ? JSON.parse(process.env.CLIP) : undefined });
console.log(await page.getByTestId('status').textContent());
await browser.close(); server.close();
