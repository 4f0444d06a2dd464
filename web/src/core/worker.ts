// The module Web Worker: holds the WASM module and the loaded motions, answers protocol.ts
// requests. The protocol is the plain function handleMessage, so it runs (and is tested)
// without a Worker too; the last lines attach it to the worker's global scope.

import { strToU8, zipSync } from 'fflate';

import { loadModule, type Motion, type MotionsegModule } from './module';
import type { Post, Request } from './protocol';
import type { RawText } from './motionseg_core';
import type { LoadedMotion, SegmentationResult } from './types';

const toBytes = (data: RawText): Uint8Array => (typeof data === 'string' ? strToU8(data) : data);

export interface WorkerState {
  module: Promise<MotionsegModule> | null;
  motions: Map<number, Motion>;
}

export function createWorkerState(module?: MotionsegModule): WorkerState {
  return { module: module ? Promise.resolve(module) : null, motions: new Map() };
}

/** Frees every held motion (the worker is about to go, or the state is being reset). */
export function disposeWorkerState(state: WorkerState): void {
  for (const motion of state.motions.values()) motion.dispose();
  state.motions.clear();
}

// Progress arrives far more often than a page can draw; forward a step only when the stage
// changes, the fraction has moved by a percent, or the stage is done.
const PROGRESS_STEP = 0.01;

function heldMotion(state: WorkerState, motionId: number): Motion {
  const motion = state.motions.get(motionId);
  if (!motion) throw new Error(`motionseg: no motion with id ${motionId} is loaded`);
  return motion;
}

function teachingBuffers(result: SegmentationResult): Transferable[] {
  const t = result.teaching;
  return [
    t.reducedStart,
    t.reducedWeight,
    t.decisionStart,
    t.rho,
    t.delta,
    t.weight,
    t.centers,
    t.sortedWeights,
    t.inflectionRatio,
    t.splitRanks,
    t.energy,
    t.similarity,
    t.similarityFrames,
    t.space,
    t.motionAmount,
    t.cutChange,
    t.restRecurrence,
  ].map((array) => array.buffer);
}

/** The clips of a held motion, as files or zipped (off the page's thread), handed over without a copy. */
function postClips(motion: Motion, request: Extract<Request, { type: 'clips' }>, id: number, post: Post): void {
  const files = motion.clips(request.ranges, request.options, request.only);
  if (!request.zipWith) {
    post(
      { id, type: 'result', value: files },
      files.map((f) => f.data.buffer as ArrayBuffer),
    );
    return;
  }
  // A 10-minute take's clips are ~80 MB of text.
  const entries: Record<string, Uint8Array> = {};
  for (const file of files) entries[file.name] = file.data;
  // AMC clips read with the take's skeleton: it goes in the zip beside them.
  if (request.options.keepFormat && motion.skeleton) entries[motion.skeleton.name] = toBytes(motion.skeleton.data);
  for (const file of request.zipWith) entries[file.name] = strToU8(file.text);
  const zip = zipSync(entries, { level: 6 });
  post({ id, type: 'result', value: zip }, [zip.buffer]);
}

/**
 * Handles one request and posts its replies. Never throws: failures become 'error' replies
 * with the module's message ("file:line: message").
 */
export async function handleMessage(state: WorkerState, request: Request, post: Post): Promise<void> {
  const { id } = request;
  try {
    if (request.type === 'init') {
      if (!state.module) {
        state.module = loadModule({ wasmModule: request.wasmModule, wasmUrl: request.wasmUrl });
        state.module.catch(() => {}); // reported through the awaits below, not as unhandled
      }
      await state.module;
      post({ id, type: 'result', value: null });
      return;
    }
    if (!state.module) throw new Error('motionseg: the worker was not initialised');
    const module = await state.module;
    switch (request.type) {
      case 'loadMotion': {
        const motion = module.loadMotion(request.files);
        state.motions.get(request.motionId)?.dispose();
        state.motions.set(request.motionId, motion);
        const loaded: LoadedMotion = {
          id: request.motionId,
          name: motion.name,
          info: motion.info(),
          frames: motion.frames(),
        };
        post({ id, type: 'result', value: loaded }, [loaded.frames.origins.buffer, loaded.frames.tips.buffer]);
        return;
      }
      case 'synth':
        post({ id, type: 'result', value: module.synth(request.seed ?? 1, request.frames ?? 0) });
        return;
      case 'segment': {
        let lastStage = '';
        let lastFraction = -1;
        const result = module.segment(heldMotion(state, request.motionId), request.params, {
          onProgress: (stage, fraction) => {
            if (stage === lastStage && fraction < 1 && fraction - lastFraction < PROGRESS_STEP) return;
            lastStage = stage;
            lastFraction = fraction;
            post({ id, type: 'progress', stage, fraction });
          },
        });
        post({ id, type: 'result', value: result }, teachingBuffers(result));
        return;
      }
      case 'evaluate': {
        const { initial: _initial, ...scores } = module.evaluate(
          request.segments,
          request.truthCsv,
          request.truthName,
          request.frames,
          request.fps,
        );
        post({ id, type: 'result', value: scores });
        return;
      }
      case 'parseLabels':
        post({ id, type: 'result', value: module.parseLabels(request.csv, request.name, request.cover) });
        return;
      case 'clips':
        postClips(heldMotion(state, request.motionId), request, id, post);
        return;
      case 'fileKinds':
        post({ id, type: 'result', value: module.fileKinds() });
        return;
      case 'describeParameters':
        post({ id, type: 'result', value: module.describeParameters() });
        return;
      case 'buildLibrary':
        post({
          id,
          type: 'result',
          value: module.buildLibrary(
            request.takes.map((t) => ({
              motion: heldMotion(state, t.motionId),
              name: t.name,
              ...('segments' in t ? { segments: t.segments } : { labels: { csv: t.labelsCsv, name: t.labelsName } }),
            })),
          ),
        });
        return;
      case 'applyLibrary':
        post({
          id,
          type: 'result',
          value: module.applyLibrary(
            { text: request.library, name: request.libraryName },
            heldMotion(state, request.motionId),
            request.segments,
            request.finer,
          ),
        });
        return;
      case 'librarySummary':
        post({ id, type: 'result', value: module.librarySummary(request.library, request.libraryName) });
        return;
      case 'editLibrary': {
        const { library, libraryName, edit } = request;
        const text =
          'rename' in edit
            ? module.renameBehaviour(library, libraryName, edit.rename.behaviour, edit.rename.name)
            : module.joinBehaviours(library, libraryName, edit.join.keep, edit.join.other);
        post({ id, type: 'result', value: text });
        return;
      }
      case 'releaseMotion':
        state.motions.get(request.motionId)?.dispose();
        state.motions.delete(request.motionId);
        post({ id, type: 'result', value: null });
        return;
      default: {
        const unknown: never = request;
        throw new Error(`motionseg: unknown request ${JSON.stringify(unknown)}`);
      }
    }
  } catch (error) {
    const e = error instanceof Error ? error : new Error(String(error));
    post({ id, type: 'error', name: e.name, message: e.message });
  }
}

export interface SerialHandler {
  run(request: Request): Promise<void>;
  /** Settles once every request queued so far has been handled. */
  idle(): Promise<void>;
}

/** Runs requests strictly one after another, as they arrive. */
export function createSerialHandler(state: WorkerState, post: Post): SerialHandler {
  let queue: Promise<void> = Promise.resolve();
  return {
    run: (request) => (queue = queue.then(() => handleMessage(state, request, post))),
    idle: () => queue,
  };
}

interface WorkerScope {
  onmessage: ((event: MessageEvent<Request>) => void) | null;
  postMessage(message: unknown, transfer?: Transferable[]): void;
}

// Only inside a worker: importing this file elsewhere (tests, the direct client) has no effect.
const workerGlobal = (globalThis as { WorkerGlobalScope?: unknown }).WorkerGlobalScope;
if (typeof workerGlobal === 'function' && globalThis instanceof (workerGlobal as new () => object)) {
  const scope = globalThis as unknown as WorkerScope;
  const state = createWorkerState();
  const handle = createSerialHandler(state, (reply, transfer) => scope.postMessage(reply, transfer ?? []));
  scope.onmessage = (event) => void handle.run(event.data);
}
