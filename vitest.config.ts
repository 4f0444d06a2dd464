// Vitest: the module and UI logic in Node against the built WASM module (web/generated/, made
// by scripts/build.sh). Motion-capture data is read in place from ../shared/data (or
// $MOTIONSEG_DATA); tests that need it skip with a message when it is absent.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    environment: 'node',
    include: ['tests/js/**/*.test.ts'],
    // Segmenting full CMU trials in WASM takes seconds each; the leak test runs hundreds.
    testTimeout: 600_000,
    hookTimeout: 600_000,
    // Files run in separate workers: at most two, as the machines have two cores.
    maxWorkers: 2,
    fileParallelism: true,
  },
});
