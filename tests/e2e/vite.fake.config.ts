// Builds the studio against tests/js/fake-client.ts instead of the WASM worker client, to work on
// the page without the module (npx vite build --config tests/e2e/vite.fake.config.ts). Never used
// for the shipped build or the real end-to-end run.
import { fileURLToPath } from 'node:url';
import { mergeConfig } from 'vite';
import base from '../../web/vite.config.ts';

const fake = fileURLToPath(new URL('../js/fake-client.ts', import.meta.url));
const outDir = fileURLToPath(new URL('../../build/web-fake-dist', import.meta.url));

export default mergeConfig(base, {
  resolve: { alias: [{ find: /^\.\/core\/client$/, replacement: fake }] },
  build: { outDir },
});
