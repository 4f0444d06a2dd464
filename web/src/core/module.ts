// The WASM module, wrapped for TypeScript: loading in browsers, workers and Node, classes that
// free their native memory, and parsed results in the shapes of types.ts.
//
// Frames are 0-based with `end` exclusive, in original frame numbers; positions are in the
// motion file's own length units.

import createMotionsegCore from '../../generated/motionseg_core.mjs';
import type { RawModule, RawModuleOptions, RawMotion, RawText } from './motionseg_core';
import type {
  FileKind,
  FileKinds,
  ParameterTable,
  ClipFile,
  ClipOptions,
  ClipRange,
  LabelsCover,
  LibrarySummary,
  MotionFile,
  MotionFrames,
  MotionInfo,
  NamedTake,
  Scores,
  Segment,
  SegmentationResult,
  SegmentParams,
  TruthSegment,
} from './types';

export interface LoadModuleOptions {
  /** The .wasm bytes; in Node they are read from web/generated/ when not given. */
  wasmBinary?: ArrayBuffer | Uint8Array;
  /** An already compiled module (e.g. handed to a worker): skips fetching and compiling. */
  wasmModule?: WebAssembly.Module;
  /** Where the browser fetches the .wasm from (default: the file Vite emits for the build). */
  wasmUrl?: string | URL;
}

const isNode = typeof process !== 'undefined' && typeof process.versions === 'object' && !!process.versions.node;

/** URL of the .wasm next to the glue; Vite rewrites this pattern to the emitted asset. */
export function defaultWasmUrl(): URL {
  return new URL('../../generated/motionseg_core.wasm', import.meta.url);
}

/** Reads the .wasm in Node (the glue's own loader would try fetch() and fail there). */
export async function readWasmBinary(url: URL = defaultWasmUrl()): Promise<Uint8Array<ArrayBuffer>> {
  // A computed specifier keeps bundlers from trying to pull node:fs into the browser build.
  const fsModule = 'node:fs/promises';
  const fs = (await import(/* @vite-ignore */ fsModule)) as typeof import('node:fs/promises');
  const data = await fs.readFile(url);
  const bytes = new Uint8Array(data.byteLength); // a plain ArrayBuffer, as WebAssembly wants
  bytes.set(data);
  return bytes;
}

/** Compiles the .wasm once, e.g. on the main thread to hand to (and re-create) workers. */
export async function compileWasm(options: { wasmUrl?: string | URL } = {}): Promise<WebAssembly.Module> {
  const url = new URL(options.wasmUrl ?? defaultWasmUrl(), isNode ? undefined : globalThis.location?.href);
  if (isNode && url.protocol === 'file:') return WebAssembly.compile(await readWasmBinary(url));
  const response = fetch(url);
  try {
    return await WebAssembly.compileStreaming(response);
  } catch {
    // Servers that send the .wasm without application/wasm defeat compileStreaming.
    return WebAssembly.compile(await (await fetch(url)).arrayBuffer());
  }
}

export async function loadModule(options: LoadModuleOptions = {}): Promise<MotionsegModule> {
  const rawOptions: RawModuleOptions = {};
  // The glue cannot report a failed custom instantiation; this promise carries it instead.
  let failInstantiation: (error: unknown) => void = () => {};
  const instantiationFailed = new Promise<never>((_, reject) => (failInstantiation = reject));
  if (options.wasmModule) {
    const compiled = options.wasmModule;
    rawOptions.instantiateWasm = (imports, receiveInstance) => {
      WebAssembly.instantiate(compiled, imports).then((instance) => receiveInstance(instance, compiled), failInstantiation);
      return {}; // asynchronous: the exports arrive through receiveInstance
    };
  } else if (options.wasmBinary) {
    rawOptions.wasmBinary = options.wasmBinary;
  } else if (isNode && !options.wasmUrl) {
    rawOptions.wasmBinary = await readWasmBinary();
  } else {
    const url = String(options.wasmUrl ?? defaultWasmUrl());
    rawOptions.locateFile = (path) => (path.endsWith('.wasm') ? url : path);
  }
  const raw = await Promise.race([createMotionsegCore(rawOptions), instantiationFailed]);
  return new MotionsegModule(raw);
}

/** SegmentParams keys are the CLI flag names, which are also the core's JSON keys. */
export function paramsJson(params: SegmentParams = {}): string {
  const clean: Record<string, number | string> = {};
  for (const [key, value] of Object.entries(params)) {
    if (value === undefined) continue;
    clean[key] = value;
  }
  return JSON.stringify(clean);
}

function segmentsJson(segments: readonly Segment[]): string {
  return JSON.stringify(segments.map((s) => ({ start: s.start, end: s.end, cluster: s.cluster })));
}

function now(): number {
  return globalThis.performance ? globalThis.performance.now() : Date.now();
}

/** The first few kilobytes of a file as text (Latin-1 keeps every byte), for sniffing. */
function head(file: MotionFile, chars = 4096): string {
  if (typeof file.data === 'string') return file.data.slice(0, chars);
  return new TextDecoder('latin1').decode(file.data.subarray(0, chars));
}

/**
 * Which of the files is the skeleton (ASF) and which the motion (BVH or AMC); kindOf is the
 * core's fileKind (by name, else by the first bytes).
 */
export function pickFiles(
  files: readonly MotionFile[],
  kindOf: (name: string, head: string) => FileKind,
): { motion: MotionFile; asf?: MotionFile } {
  const isAsf = (file: MotionFile) => kindOf(file.name, head(file)) === 'asf';
  if (files.length === 1 && !isAsf(files[0])) return { motion: files[0] };
  if (files.length === 2) {
    const asfIndex = isAsf(files[0]) ? 0 : isAsf(files[1]) ? 1 : -1;
    if (asfIndex >= 0 && !isAsf(files[1 - asfIndex])) return { motion: files[1 - asfIndex], asf: files[asfIndex] };
  }
  const names = files.map((f) => f.name).join(', ') || 'none';
  throw new Error(`motionseg: expected one BVH, or one ASF and one AMC (got ${names})`);
}

export interface SegmentOptions {
  onProgress?: (stage: string, fraction: number) => void;
  /** Reported as timings_ms.parse (the motion's load time by default). */
  parseMs?: number;
}

/**
 * A take to build a library from: its segmentation (segment()'s segments; the library links
 * the takes' clusters) or its labels (one behaviour per label). All takes of one library are
 * of one kind.
 */
export interface LibraryTake {
  motion: Motion;
  /** Shown in the library (a file name). */
  name: string;
  segments?: readonly Segment[];
  labels?: { csv: RawText; name: string };
}

export class MotionsegModule {
  constructor(readonly raw: RawModule) {}

  /** One BVH, or an ASF with one AMC (told apart by extension, then by content). */
  loadMotion(files: readonly MotionFile[]): Motion {
    const { motion, asf } = pickFiles(files, (name, head) => this.raw.fileKind(name, head));
    return this.load(motion.data, motion.name, asf?.data ?? '', asf?.name ?? '');
  }

  load(text: RawText, name: string, asfText: RawText = '', asfName = ''): Motion {
    const start = now();
    const raw = this.raw.loadMotion(text, name, asfText, asfName);
    return new Motion(raw, now() - start, { name, data: text }, asfName ? { name: asfName, data: asfText } : undefined);
  }

  segment(motion: Motion, params: SegmentParams = {}, options: SegmentOptions = {}): SegmentationResult {
    const { json, teaching } = this.raw.segment(motion.raw, paramsJson(params), options.parseMs ?? motion.loadMs, options.onProgress);
    return { ...(JSON.parse(json) as Omit<SegmentationResult, 'teaching'>), teaching };
  }

  /** Scores of `segments` (and of `initial`, default the same segments) against a labels CSV. */
  evaluate(
    segments: readonly Segment[],
    truthCsv: RawText,
    truthName: string,
    frames: number,
    fps: number,
    initial: readonly Segment[] = segments,
  ): Scores & { initial: Scores } {
    return JSON.parse(this.raw.evaluate(segmentsJson(segments), segmentsJson(initial), truthCsv, truthName, frames, fps)) as Scores & {
      initial: Scores;
    };
  }

  /** The labels CSV read; with `cover`, refused unless they end on that motion's last frame. */
  parseLabels(csv: RawText, name: string, cover?: LabelsCover): TruthSegment[] {
    return JSON.parse(this.raw.parseLabels(csv, name, cover?.frames ?? 0, cover?.motion ?? '')) as TruthSegment[];
  }

  /** The built-in labelled sample (seed: a non-negative integer). frames 0 = the default length. */
  synth(seed: number | bigint = 1, frames = 0): { bvh: string; labels: string } {
    if (typeof seed === 'number' && !Number.isSafeInteger(seed))
      throw new Error(`synth:0: the seed must be an integer from 0 to 18446744073709551615, got '${seed}'`);
    const { bvh, labels } = this.raw.synth(String(seed), frames);
    return { bvh, labels };
  }

  defaultParams(): Required<SegmentParams> {
    return JSON.parse(this.raw.defaultParams()) as Required<SegmentParams>;
  }

  /** The core's file kinds and their extensions. */
  fileKinds(): FileKinds {
    return JSON.parse(this.raw.fileKinds()) as FileKinds;
  }

  /** The core's parameters, additions and methods: what the CLI's flags, the JSON and the studio's form are made from. */
  describeParameters(): ParameterTable {
    return JSON.parse(this.raw.describeParameters()) as ParameterTable;
  }

  heapBytesInUse(): number {
    return this.raw.heapBytesInUse();
  }

  /** A behaviour library of the takes (`motionseg library build`): the library file's text. */
  buildLibrary(takes: readonly LibraryTake[]): string {
    const builder = new this.raw.LibraryBuilder();
    try {
      for (const take of takes) {
        if (take.labels) builder.addLabelled(take.motion.raw, take.name, take.labels.csv, take.labels.name);
        else builder.addSegmented(take.motion.raw, take.name, segmentsJson(take.segments ?? []));
      }
      return builder.build();
    } finally {
      builder.delete();
    }
  }

  /**
   * Names `segments` of a take with the library's behaviours; scored when a truth is given.
   * `finer`: a finer partition of the take (the segmentation's `finer` segments, or none), where
   * an unknown segment is cut and each part named alone.
   */
  applyLibrary(
    library: { text: RawText; name: string },
    motion: Motion,
    segments: readonly Segment[],
    finer: readonly Segment[],
    truth?: { csv: RawText; name: string },
  ): NamedTake {
    return JSON.parse(
      this.raw.applyLibrary(
        library.text,
        library.name,
        motion.raw,
        segmentsJson(segments),
        segmentsJson(finer),
        truth?.csv ?? '',
        truth?.name ?? '',
      ),
    ) as NamedTake;
  }

  librarySummary(text: RawText, name: string): LibrarySummary {
    return JSON.parse(this.raw.librarySummary(text, name)) as LibrarySummary;
  }

  mergeLibraries(a: { text: RawText; name: string }, b: { text: RawText; name: string }): string {
    return this.raw.mergeLibraries(a.text, a.name, b.text, b.name);
  }

  /** The library's text with a behaviour renamed ("" unnames it), for every take at once. */
  renameBehaviour(text: RawText, name: string, behaviour: number, newName: string): string {
    return this.raw.renameBehaviour(text, name, behaviour, newName);
  }

  /** The library's text with `other` joined into `keep` (ids after `other` move down by one). */
  joinBehaviours(text: RawText, name: string, keep: number, other: number): string {
    return this.raw.joinBehaviours(text, name, keep, other);
  }
}

/** A loaded motion. Owns native memory: call dispose() when done (using it after throws). */
export class Motion {
  private cachedInfo?: MotionInfo;

  /**
   * file: the motion's file as it was loaded (kept for clips in its own format); skeleton: the
   * ASF of an AMC motion.
   */
  constructor(
    readonly raw: RawMotion,
    readonly loadMs = 0,
    readonly file?: MotionFile,
    readonly skeleton?: MotionFile,
  ) {}

  get frameCount(): number {
    return this.raw.frameCount();
  }
  get fps(): number {
    return this.raw.fps();
  }
  get name(): string {
    return this.raw.sourceName();
  }

  info(): MotionInfo {
    this.cachedInfo ??= JSON.parse(this.raw.info()) as MotionInfo;
    return this.cachedInfo;
  }

  /** World joint origins and bone tips of every frame (fresh arrays, owned by the caller). */
  frames(): MotionFrames {
    return this.raw.worldPositions();
  }

  positions(frame: number): { frame: number; joints: { name: string; position: [number, number, number] }[] } {
    return JSON.parse(this.raw.positionsJson(frame));
  }

  restHeight(): number {
    return this.raw.restHeight();
  }

  /**
   * The take cut at `ranges` (its whole list, which numbers the files) into clip files named as
   * `motionseg clips` names them, written as `options` says; `only`: the index of the one clip
   * wanted, or every clip.
   */
  clips(ranges: readonly ClipRange[], options: ClipOptions, only?: number): ClipFile[] {
    const json = JSON.stringify(ranges.map(({ start, end, label }) => ({ start, end, label })));
    if (!options.keepFormat) return this.raw.clips(json, options.inPlace, only ?? -1);
    if (!this.file) throw new Error(`${this.name}:0: this motion was not loaded from a file, so it has no text to cut clips from`);
    return this.raw.clipsInFormat(json, options.inPlace, only ?? -1, this.file.data);
  }

  get disposed(): boolean {
    return this.raw.isDeleted();
  }

  dispose(): void {
    if (!this.raw.isDeleted()) this.raw.delete();
  }
}
