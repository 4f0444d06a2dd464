#!/usr/bin/env node
// Copies the generated benchmark tables into README.md between the bench markers, so the
// README shows exactly what `motionseg bench` and `npm run bench:wasm` printed last.
//
//   node scripts/readme-results.mjs     (after build/native/motionseg bench and
//                                         node scripts/bench-wasm.mjs > bench/results/wasm.txt)
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const results = path.join(repo, 'bench/results');
const readme = path.join(repo, 'README.md');

function block(name, text) {
  const begin = `<!-- ${name}:begin -->`;
  const end = `<!-- ${name}:end -->`;
  const current = readFileSync(readme, 'utf8');
  const a = current.indexOf(begin);
  const b = current.indexOf(end);
  if (a < 0 || b < a) throw new Error(`README.md has no ${begin} ... ${end} block`);
  writeFileSync(readme, current.slice(0, a + begin.length) + '\n' + text.trim() + '\n' + current.slice(b));
}

const segmentation = path.join(results, 'results.md');
const wasm = path.join(results, 'wasm.txt');
for (const file of [segmentation, wasm])
  if (!existsSync(file)) {
    console.error(`readme-results: ${path.relative(repo, file)} not found: run the benchmarks first`);
    process.exit(2);
  }
// The generated file's own title is replaced by the README's heading.
block('bench', readFileSync(segmentation, 'utf8').replace(/^# .*\n/, ''));
block('bench-wasm', '```\n' + readFileSync(wasm, 'utf8').trim() + '\n```');
console.log('README.md: benchmark tables updated');
