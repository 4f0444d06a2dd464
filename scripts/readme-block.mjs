// Replaces what README.md holds between <!-- name:begin --> and <!-- name:end --> with `text`:
// the generated parts of the README, never edited by hand.
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const readme = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../README.md');

export function readmeBlock(name, text) {
  const begin = `<!-- ${name}:begin -->`;
  const end = `<!-- ${name}:end -->`;
  const current = readFileSync(readme, 'utf8');
  const a = current.indexOf(begin);
  const b = current.indexOf(end);
  if (a < 0 || b < a) throw new Error(`README.md has no ${begin} ... ${end} block`);
  writeFileSync(readme, current.slice(0, a + begin.length) + '\n' + text.trim() + '\n' + current.slice(b));
}
