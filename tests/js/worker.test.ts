// The Web Worker protocol as plain functions (handleMessage), and the clients built on it:
// createDirectClient in-process, and createWorkerClient driven through a stand-in Worker
// (InProcessWorker), including cancel(): pending calls reject with CancelledError, held motions
// come back under their ids.
import { describe, expect, test } from 'vitest';

import { createDirectClient, createWorkerClient, InProcessWorker } from '../../web/src/core/client';
import type { Reply, Request, WorkerLike } from '../../web/src/core/protocol';
import type { LoadedMotion, SegmentationResult } from '../../web/src/core/types';
import { createWorkerState, disposeWorkerState, handleMessage } from '../../web/src/core/worker';
import { module } from './wasm-support';

async function exchange(state: ReturnType<typeof createWorkerState>, request: Request) {
  const replies: Reply[] = [];
  const transfers: Transferable[][] = [];
  await handleMessage(state, request, (reply, transfer) => {
    replies.push(reply);
    transfers.push(transfer ?? []);
  });
  return { replies, transfers, last: replies[replies.length - 1] };
}

describe('handleMessage', () => {
  test('load, segment with progress, evaluate, labels, release', async () => {
    const m = await module();
    const state = createWorkerState(m);
    const { bvh, labels } = m.synth(11);

    const load = await exchange(state, { id: 1, type: 'loadMotion', motionId: 7, files: [{ name: 'synth.bvh', data: bvh }] });
    expect(load.replies).toHaveLength(1);
    expect(load.last.type).toBe('result');
    const loaded = (load.last as { value: LoadedMotion }).value;
    expect(loaded.id).toBe(7);
    expect(loaded.name).toBe('synth.bvh');
    expect(loaded.info.frames).toBe(3600);
    expect(loaded.frames.origins.length).toBe(3600 * loaded.info.joints.length * 3);
    // The position arrays are transferred, not copied.
    expect(load.transfers[0]).toContain(loaded.frames.origins.buffer);
    expect(load.transfers[0]).toContain(loaded.frames.tips.buffer);

    const seg = await exchange(state, { id: 2, type: 'segment', motionId: 7, params: { clusters: 4 } });
    const progress = seg.replies.filter((r) => r.type === 'progress');
    expect(progress.length).toBeGreaterThan(3);
    expect(progress.length).toBeLessThan(400); // thinned to about one per percent and stage
    expect(progress.every((r) => r.id === 2)).toBe(true);
    expect(progress[progress.length - 1]).toMatchObject({ stage: 'aca', fraction: 1 });
    expect(seg.last.type).toBe('result');
    const result = (seg.last as { value: SegmentationResult }).value;
    expect(result.k).toBeLessThanOrEqual(4);
    expect(result.params.clusters).toBe(4);
    expect(result.teaching.similarity).toBeInstanceOf(Float32Array);
    expect(seg.transfers[seg.transfers.length - 1]).toContain(result.teaching.similarity.buffer);

    const evaluation = await exchange(state, {
      id: 3,
      type: 'evaluate',
      segments: result.segments,
      truthCsv: labels,
      truthName: 'synth.csv',
      frames: result.frames,
      fps: result.fps,
    });
    expect(evaluation.last).toMatchObject({ id: 3, type: 'result' });
    const scores = (evaluation.last as { value: Record<string, unknown> }).value;
    expect(scores.accuracy).toBeGreaterThan(0);
    expect(scores).not.toHaveProperty('initial');

    const parsed = await exchange(state, { id: 4, type: 'parseLabels', csv: labels, name: 'synth.csv' });
    expect((parsed.last as { value: unknown[] }).value.length).toBeGreaterThan(3);

    const release = await exchange(state, { id: 5, type: 'releaseMotion', motionId: 7 });
    expect(release.last).toEqual({ id: 5, type: 'result', value: null });
    expect(state.motions.size).toBe(0);
    const gone = await exchange(state, { id: 6, type: 'segment', motionId: 7, params: {} });
    expect(gone.last).toMatchObject({ id: 6, type: 'error', message: 'motionseg: no motion with id 7 is loaded' });
  });

  test('bad input becomes an error reply with the module message', async () => {
    const state = createWorkerState(await module());
    const bad = await exchange(state, {
      id: 9,
      type: 'loadMotion',
      motionId: 1,
      files: [{ name: 'x.bvh', data: 'HIERARCHY\nROOT\n' }],
    });
    expect(bad.replies).toHaveLength(1);
    expect(bad.last).toMatchObject({ id: 9, type: 'error', name: 'InputError' });
    expect((bad.last as { message: string }).message).toMatch(/^x\.bvh:\d+: /);
    const labels = await exchange(state, { id: 10, type: 'parseLabels', csv: 'a,b\n', name: 'l.csv' });
    expect(labels.last).toMatchObject({ id: 10, type: 'error' });
    expect((labels.last as { message: string }).message).toMatch(/^l\.csv:\d+: /);
    disposeWorkerState(state);
  });

  test('init loads the module once; requests before it fail clearly', async () => {
    const state = createWorkerState();
    const early = await exchange(state, { id: 1, type: 'synth' });
    expect(early.last).toMatchObject({ type: 'error', message: 'motionseg: the worker was not initialised' });
    const init = await exchange(state, { id: 2, type: 'init' });
    expect(init.last).toEqual({ id: 2, type: 'result', value: null });
    const synth = await exchange(state, { id: 3, type: 'synth', seed: 5 });
    expect((synth.last as { value: { bvh: string } }).value.bvh.startsWith('HIERARCHY')).toBe(true);
  });
});

describe('createDirectClient', () => {
  test('implements MotionsegClient in-process', async () => {
    const m = await module();
    const client = createDirectClient(m);
    try {
      const { bvh, labels } = await client.synth(21);
      const loaded = await client.loadMotion([{ name: 'synth.bvh', data: bvh }]);
      const progress: Array<[string, number]> = [];
      const result = await client.segment(loaded.id, {}, (p) => progress.push([p.stage, p.fraction]));
      expect(progress[progress.length - 1]).toEqual(['aca', 1]);
      const direct = m.load(bvh, 'synth.bvh');
      try {
        expect(result.segments).toEqual(m.segment(direct).segments);
      } finally {
        direct.dispose();
      }
      const scores = await client.evaluate(result.segments, labels, 'synth.csv', result.frames, result.fps);
      expect(scores.k).toBe(result.k);
      expect(await client.parseLabels(labels, 'synth.csv')).toEqual(m.parseLabels(labels, 'synth.csv'));
      await client.releaseMotion(loaded.id);
      await expect(client.segment(loaded.id, {})).rejects.toThrow(`no motion with id ${loaded.id}`);
      await expect(client.loadMotion([{ name: 'bad.bvh', data: 'nonsense' }])).rejects.toThrow(/^bad\.bvh:/);
    } finally {
      client.dispose();
    }
  });
});

describe('createWorkerClient', () => {
  test('cancel() rejects pending calls with CancelledError and reloads held motions', async () => {
    const m = await module();
    const workers: InProcessWorker[] = [];
    const client = createWorkerClient({
      wasmModule: null,
      createWorker: () => {
        const worker = new InProcessWorker(m);
        workers.push(worker);
        return worker;
      },
    });
    try {
      const { bvh } = await client.synth(31);
      const loaded = await client.loadMotion([{ name: 'synth.bvh', data: bvh }]);
      const pending = client.segment(loaded.id, {});
      const alsoPending = client.synth(2);
      client.cancel();
      await expect(pending).rejects.toMatchObject({ name: 'CancelledError' });
      await expect(alsoPending).rejects.toMatchObject({ name: 'CancelledError' });
      expect(workers).toHaveLength(2);
      // The held motion is back in the new worker under the same id.
      const result = await client.segment(loaded.id, { clusters: 3 });
      expect(result.frames).toBe(3600);
      expect(result.k).toBeLessThanOrEqual(3);
    } finally {
      client.dispose();
    }
    await expect(client.synth(1)).rejects.toThrow(/disposed/);
  });

  test('a worker that fails rejects the pending calls', async () => {
    let worker: WorkerLike | undefined;
    const client = createWorkerClient({
      wasmModule: null,
      createWorker: () => {
        worker = {
          onmessage: null,
          onerror: null,
          postMessage: () => {},
          terminate: () => {},
        };
        return worker;
      },
    });
    const pending = client.synth(1);
    await new Promise((resolve) => setTimeout(resolve, 0));
    worker!.onerror!({ message: 'boom' });
    await expect(pending).rejects.toThrow('motionseg: worker failed: boom');
    client.dispose();
  });
});
