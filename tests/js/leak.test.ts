// Native memory must not grow with use: 200 rounds of load + segment + clips (+ a rejected file
// and a rejected clip, whose error paths must free what was built) leave the bytes allocated by malloc where
// they were after the first rounds, and the wasm memory (which can only grow) does not grow.
import { describe, expect, test } from 'vitest';

import { createDirectClient } from '../../web/src/core/client';
import { loadModule } from '../../web/src/core/module';

const ROUNDS = 200;
const WARM_UP = 5;

describe('native memory', () => {
  test(`stable over ${ROUNDS} load + segment + clips runs of a small motion`, async () => {
    // A module of its own, so that other tests' motions do not count.
    const m = await loadModule();
    // The shortest synthetic sample (1200 frames, 10 s at 120 fps).
    const { bvh } = m.synth(3, 1200);
    const bytes = new TextEncoder().encode(bvh);
    const broken = bytes.slice(0, Math.floor(bytes.length * 0.6)); // cut mid-MOTION
    const round = (i: number) => {
      const motion = m.load(i % 2 ? bvh : bytes, 'small.bvh');
      try {
        const result = m.segment(motion, { nmax: 30 });
        expect(result.frames).toBe(1200);
        motion.frames(); // copies out of the heap; nothing stays behind
        if (i % 4 === 0) {
          // Every 4th round: writing BVH text costs more than segmenting this short motion.
          const ranges = result.segments.map((s) => ({ start: s.start, end: s.end, label: `c${s.cluster}` }));
          expect(motion.clips(ranges, i % 8 === 0)).toHaveLength(ranges.length);
          expect(() => motion.clips([...ranges, { start: 0, end: 5000, label: 'x' }], false)).toThrow(/non-empty range/);
        }
      } finally {
        motion.dispose();
      }
      expect(() => m.load(broken, 'broken.bvh')).toThrow(/^broken\.bvh:\d+: /);
    };

    for (let i = 0; i < WARM_UP; ++i) round(i);
    const heapAfterWarmUp = m.heapBytesInUse();
    const memoryAfterWarmUp = m.raw.HEAP8.length;
    for (let i = WARM_UP; i < ROUNDS; ++i) round(i);
    const heapAtEnd = m.heapBytesInUse();

    // malloc's bytes in use: exactly back where they were (nothing is cached across calls).
    expect(heapAtEnd, `heap ${heapAfterWarmUp} -> ${heapAtEnd} bytes`).toBe(heapAfterWarmUp);
    expect(m.raw.HEAP8.length).toBe(memoryAfterWarmUp);
  });

  test('the worker protocol frees released motions', async () => {
    const m = await loadModule();
    const client = createDirectClient(m);
    try {
      const { bvh } = await client.synth(4);
      const before = m.heapBytesInUse();
      for (let i = 0; i < 20; ++i) {
        const loaded = await client.loadMotion([{ name: 'synth.bvh', data: bvh }]);
        await client.releaseMotion(loaded.id);
      }
      expect(m.heapBytesInUse()).toBe(before);
    } finally {
      client.dispose();
    }
  });
});
