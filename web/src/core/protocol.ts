// Messages between the page (client.ts) and the module Web Worker (worker.ts). Every request
// carries an id; the worker answers it with exactly one 'result' or 'error', preceded by any
// number of 'progress' messages for that id. Requests are handled one at a time, in order.

import type { ClipOptions, ClipRange, LabelsCover, LibraryEdit, LibraryTakeRequest, MotionFile, SegmentParams, Segment } from './types';

export type Request =
  | { id: number; type: 'init'; wasmModule?: WebAssembly.Module; wasmUrl?: string }
  | { id: number; type: 'loadMotion'; motionId: number; files: MotionFile[] }
  | { id: number; type: 'synth'; seed?: number; frames?: number }
  | { id: number; type: 'segment'; motionId: number; params: SegmentParams }
  | {
      id: number;
      type: 'evaluate';
      segments: Segment[];
      truthCsv: string;
      truthName: string;
      frames: number;
      fps: number;
    }
  | { id: number; type: 'parseLabels'; csv: string; name: string; cover?: LabelsCover }
  | {
      id: number;
      type: 'clips';
      motionId: number;
      ranges: ClipRange[];
      options: ClipOptions;
      only?: number;
      /** When given: one zip of the clips and these files is the answer, not the texts. */
      zipWith?: { name: string; text: string }[];
    }
  | { id: number; type: 'releaseMotion'; motionId: number }
  | { id: number; type: 'describeParameters' }
  | { id: number; type: 'fileKinds' }
  | { id: number; type: 'buildLibrary'; takes: LibraryTakeRequest[] }
  | {
      id: number;
      type: 'applyLibrary';
      library: string;
      libraryName: string;
      motionId: number;
      segments: Segment[];
      finer: Segment[];
    }
  | { id: number; type: 'librarySummary'; library: string; libraryName: string }
  | { id: number; type: 'editLibrary'; library: string; libraryName: string; edit: LibraryEdit };

export type Reply =
  | { id: number; type: 'result'; value: unknown }
  | { id: number; type: 'error'; name: string; message: string }
  | { id: number; type: 'progress'; stage: string; fraction: number };

/** What handleMessage answers with; transfer lists buffers to move rather than copy. */
export type Post = (reply: Reply, transfer?: Transferable[]) => void;

/** The part of the Web Worker API the client uses (so tests can stand in for a Worker). */
export interface WorkerLike {
  postMessage(message: Request, transfer?: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: { data: Reply }) => void) | null;
  onerror: ((event: { message?: string; error?: unknown }) => void) | null;
}

export function cancelledError(message = 'motionseg: cancelled'): Error {
  const error = new Error(message);
  error.name = 'CancelledError';
  return error;
}
