// MotionsegClient implementations (types.ts): createWorkerClient() runs the WASM module in a
// module Web Worker so long segmentations never block the page; createDirectClient() runs it
// in-process through the same protocol (Node, tests).
//
// cancel(): the worker is terminated (the only way to stop a running WASM call), a new one is
// started from the already compiled WebAssembly.Module, the motions the client holds are
// reloaded from their files under the same ids, and every pending call rejects with an Error
// named 'CancelledError'.

import { compileWasm, type MotionsegModule } from './module';
import { cancelledError, type Reply, type Request, type WorkerLike } from './protocol';
import type {
  FileKinds,
  ParameterTable,
  ClipFile,
  ClipOptions,
  ClipRange,
  LabelsCover,
  LibraryEdit,
  LibrarySummary,
  LibraryTakeRequest,
  LoadedMotion,
  MotionFile,
  MotionsegClient,
  NamedTake,
  Progress,
  Scores,
  Segment,
  SegmentationResult,
  SegmentParams,
  TruthSegment,
} from './types';
import { createSerialHandler, createWorkerState, disposeWorkerState } from './worker';

export interface WorkerClientOptions {
  /** Starts a worker; default: web/src/core/worker.ts as a module worker. */
  createWorker?: () => WorkerLike;
  /**
   * The compiled module to hand to each worker; default: compiled once from the .wasm URL.
   * null: hand none over, each worker loads the module itself.
   */
  wasmModule?: WebAssembly.Module | Promise<WebAssembly.Module> | null;
}

// Distributes Omit over the union, so each request keeps its own fields.
type RequestBody = Request extends infer R ? (R extends Request ? Omit<R, 'id'> : never) : never;

interface Pending {
  resolve: (value: unknown) => void;
  reject: (error: Error) => void;
  onProgress?: (progress: Progress) => void;
}

function defaultWorker(): WorkerLike {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' }) as unknown as WorkerLike;
}

class ProtocolClient implements MotionsegClient {
  private worker: WorkerLike | null = null;
  private nextRequestId = 1;
  private nextMotionId = 1;
  private readonly pending = new Map<number, Pending>();
  private readonly held = new Map<number, MotionFile[]>(); // motions to reload after cancel()
  private wasmModule: Promise<WebAssembly.Module | undefined>;
  private ready: Promise<void> = Promise.resolve(); // the current worker's init was posted
  private disposed = false;

  constructor(
    private readonly createWorker: () => WorkerLike,
    wasmModule: Promise<WebAssembly.Module | undefined>,
  ) {
    this.wasmModule = wasmModule;
    this.wasmModule.catch(() => {}); // surfaces through init's rejection
    this.start();
  }

  private start(): void {
    const worker = this.createWorker();
    this.worker = worker;
    worker.onmessage = (event) => this.receive(event.data);
    worker.onerror = (event) => {
      const error = new Error(`motionseg: worker failed: ${event.message ?? String(event.error ?? 'unknown error')}`);
      // An uncaught exception in the worker is a bug, not bad input: it goes to the console too.
      console.error(error.message);
      this.rejectAll(error);
    };
    // init goes first; later posts queue behind it in the worker (handled in order).
    const init = this.wasmModule.then((wasmModule) => {
      if (this.worker === worker) worker.postMessage({ id: 0, type: 'init', wasmModule });
    });
    init.catch((error: unknown) => this.rejectAll(error instanceof Error ? error : new Error(String(error))));
    this.ready = init;
    for (const [motionId, files] of this.held) {
      // Reloading files that loaded before; a failure only drops the motion.
      this.call({ type: 'loadMotion', motionId, files }).catch((error: unknown) => {
        if ((error as Error)?.name !== 'CancelledError') this.held.delete(motionId);
      });
    }
  }

  private receive(reply: Reply): void {
    const pending = this.pending.get(reply.id);
    if (!pending) return; // init, or a call rejected by cancel()
    if (reply.type === 'progress') {
      pending.onProgress?.({ stage: reply.stage, fraction: reply.fraction });
      return;
    }
    this.pending.delete(reply.id);
    if (reply.type === 'result') {
      pending.resolve(reply.value);
    } else {
      const error = new Error(reply.message);
      error.name = reply.name;
      pending.reject(error);
    }
  }

  private rejectAll(error: Error): void {
    const pending = [...this.pending.values()];
    this.pending.clear();
    for (const p of pending) p.reject(error);
  }

  private call<T>(body: RequestBody, onProgress?: (progress: Progress) => void): Promise<T> {
    if (this.disposed) return Promise.reject(new Error('motionseg: the client was disposed'));
    const id = this.nextRequestId++;
    const worker = this.worker!;
    return new Promise<T>((resolve, reject) => {
      this.pending.set(id, { resolve: resolve as (value: unknown) => void, reject, onProgress });
      this.ready.then(
        () => {
          if (this.worker === worker && this.pending.has(id)) worker.postMessage({ ...body, id } as Request);
        },
        (error: unknown) => {
          if (this.pending.delete(id)) reject(error instanceof Error ? error : new Error(String(error)));
        },
      );
    });
  }

  async loadMotion(files: MotionFile[]): Promise<LoadedMotion> {
    const motionId = this.nextMotionId++;
    const loaded = await this.call<LoadedMotion>({ type: 'loadMotion', motionId, files });
    this.held.set(motionId, files);
    return loaded;
  }

  synth(seed?: number): Promise<{ bvh: string; labels: string }> {
    return this.call({ type: 'synth', seed });
  }

  segment(motionId: number, params: SegmentParams, onProgress?: (progress: Progress) => void): Promise<SegmentationResult> {
    return this.call({ type: 'segment', motionId, params }, onProgress);
  }

  evaluate(segments: Segment[], truthCsv: string, truthName: string, frames: number, fps: number): Promise<Scores> {
    return this.call({ type: 'evaluate', segments, truthCsv, truthName, frames, fps });
  }

  fileKinds(): Promise<FileKinds> {
    return this.call({ type: 'fileKinds' });
  }

  describeParameters(): Promise<ParameterTable> {
    return this.call({ type: 'describeParameters' });
  }

  parseLabels(csv: string, name: string, cover?: LabelsCover): Promise<TruthSegment[]> {
    return this.call({ type: 'parseLabels', csv, name, cover });
  }

  buildLibrary(takes: LibraryTakeRequest[]): Promise<string> {
    return this.call({ type: 'buildLibrary', takes });
  }

  applyLibrary(library: string, libraryName: string, motionId: number, segments: Segment[], finer: Segment[]): Promise<NamedTake> {
    return this.call({ type: 'applyLibrary', library, libraryName, motionId, segments, finer });
  }

  librarySummary(library: string, libraryName: string): Promise<LibrarySummary> {
    return this.call({ type: 'librarySummary', library, libraryName });
  }

  editLibrary(library: string, libraryName: string, edit: LibraryEdit): Promise<string> {
    return this.call({ type: 'editLibrary', library, libraryName, edit });
  }

  clips(motionId: number, ranges: ClipRange[], options: ClipOptions, only?: number): Promise<ClipFile[]> {
    return this.call({ type: 'clips', motionId, ranges, options, only });
  }

  clipsZip(
    motionId: number,
    ranges: ClipRange[],
    options: ClipOptions,
    extra: { name: string; text: string }[],
  ): Promise<Uint8Array<ArrayBuffer>> {
    return this.call({ type: 'clips', motionId, ranges, options, zipWith: extra });
  }

  async releaseMotion(motionId: number): Promise<void> {
    this.held.delete(motionId);
    await this.call({ type: 'releaseMotion', motionId });
  }

  cancel(): void {
    if (this.disposed) return;
    this.worker?.terminate();
    this.worker = null;
    this.rejectAll(cancelledError());
    this.start();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.worker?.terminate();
    this.worker = null;
    this.held.clear();
    this.rejectAll(cancelledError('motionseg: the client was disposed'));
  }
}

/** The browser client: the module in a module Web Worker. */
export function createWorkerClient(options: WorkerClientOptions = {}): MotionsegClient {
  const wasmModule = Promise.resolve(options.wasmModule === null ? undefined : (options.wasmModule ?? compileWasm()));
  return new ProtocolClient(options.createWorker ?? defaultWorker, wasmModule);
}

/**
 * Runs the worker protocol in this thread, one request per macrotask, against an already
 * loaded module. cancel() cannot stop a call that is already running here (nothing can
 * interrupt synchronous WASM); it rejects the pending ones and resets the held motions.
 */
export class InProcessWorker implements WorkerLike {
  onmessage: ((event: { data: Reply }) => void) | null = null;
  onerror: ((event: { message?: string; error?: unknown }) => void) | null = null;
  private readonly state;
  private readonly handle;
  private terminated = false;

  constructor(module: MotionsegModule) {
    this.state = createWorkerState(module);
    this.handle = createSerialHandler(this.state, (reply) => {
      // Delivered later, as a worker's messages are, so callers never see re-entrant replies.
      setTimeout(() => {
        if (!this.terminated) this.onmessage?.({ data: reply });
      }, 0);
    });
  }

  postMessage(message: Request): void {
    if (message.type === 'init') message = { ...message, wasmModule: undefined };
    setTimeout(() => {
      if (!this.terminated) void this.handle.run(message);
    }, 0);
  }

  terminate(): void {
    this.terminated = true;
    // After a request that is running now (it may still add a motion), free everything.
    void this.handle.idle().then(() => disposeWorkerState(this.state));
  }
}

export function createDirectClient(module: MotionsegModule): MotionsegClient {
  return new ProtocolClient(() => new InProcessWorker(module), Promise.resolve(undefined));
}
