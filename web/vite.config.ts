// Vite configuration for the motionseg studio. The page lives in web/, static assets in the
// top-level public/, and the Emscripten glue is generated into web/generated/ by the WASM build.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const webDir = fileURLToPath(new URL('.', import.meta.url));
const repoDir = fileURLToPath(new URL('..', import.meta.url));

export default defineConfig({
  root: webDir,
  publicDir: `${repoDir}public`,
  base: './', // the build works from any folder or static host, no rewrite rules needed
  worker: { format: 'es' },
  // The glue loads its .wasm itself; pre-bundling would break its URL resolution.
  optimizeDeps: { exclude: ['./generated/motionseg_core.mjs', '/generated/motionseg_core.mjs'] },
  build: {
    outDir: `${repoDir}dist`,
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 1500, // three.js alone is ~600 kB; one chunk keeps the page simple
  },
  server: {
    host: '127.0.0.1',
    port: Number(process.env.PORT) || 5173,
    strictPort: true,
    fs: { allow: [webDir, `${webDir}generated`, `${repoDir}node_modules`] },
  },
  preview: {
    host: '127.0.0.1',
    port: Number(process.env.PORT) || 4173,
  },
});
