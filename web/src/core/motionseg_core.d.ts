// Hand-written declarations of the raw Emscripten/embind module web/generated/motionseg_core.mjs
// (Emscripten 3.1.6 cannot emit them). The build copies this file beside the glue as
// motionseg_core.d.mts; tests/js/module.test.ts checks that every member declared here exists
// at run time. C++ side: wasm/bindings/bindings.cpp (each function is documented there) and the
// core headers in wasm/include/motionseg.
//
// Conventions: frames 0-based, segment `end` exclusive, original frame numbers; positions in
// the file's own length units. JSON strings are the exact documents the native CLI prints.
// Every function throws an Error whose message is the CLI's stderr line ("file:line: message").
// Objects of class RawMotion own wasm memory: call delete() exactly once.

/** File bytes (Latin-1 and other non-UTF-8 text is passed through untouched) or a JS string. */
export type RawText = string | Uint8Array;
export type FileKind = 'bvh' | 'asf' | 'amc' | 'labels' | 'unknown';

export interface RawMotion {
  frameCount(): number;
  jointCount(): number;
  fps(): number;
  format(): string; // "bvh" | "asf/amc"
  sourceName(): string;
  /** `motionseg info` JSON. */
  info(): string;
  /** `motionseg positions --frame N` JSON (world joint origins). */
  positionsJson(frame: number): string;
  /** Height of the rest skeleton along its longest axis, file units. */
  restHeight(): number;
  /** World joint origins and bone tips for every frame: [frame][joint][xyz] flattened. */
  worldPositions(): { origins: Float32Array; tips: Float32Array };
  /**
   * The take's clips written anew as BVH, named as `motionseg clips` names them: rangesJson is
   * the whole list [{start, end, label}] (0-based, end exclusive); inPlace starts each at the
   * ground origin facing +Z; only: -1 for all, else the index of the one clip wanted.
   */
  clips(rangesJson: string, inPlace: boolean, only: number): { name: string; data: Uint8Array }[];
  /**
   * The same clips cut from `text`, the take's file as it was loaded, in its own format (inPlace:
   * the root's values rewritten).
   */
  clipsInFormat(rangesJson: string, inPlace: boolean, only: number, text: RawText): { name: string; data: Uint8Array }[];
  delete(): void;
  isDeleted(): boolean;
}

export interface RawTeaching {
  reducedStart: Int32Array;
  decisionStart: Int32Array;
  reducedWeight: Float64Array;
  rho: Float64Array;
  delta: Float64Array;
  weight: Float64Array;
  centers: Int32Array;
  sortedWeights: Float64Array;
  inflectionRatio: Float64Array;
  inflection: number;
  splitRanks: Int32Array;
  energy: Float64Array;
  similaritySize: number;
  similarity: Float32Array;
  similarityFrames: Int32Array;
  spaceRows: string[];
  space: Float32Array;
  motionAmount: Float32Array;
  cutChange: Float32Array;
  restRecurrence: Float32Array;
}

export interface RawLibraryBuilder {
  /** Returns the number of takes added. */
  addSegmented(motion: RawMotion, name: string, segmentsJson: string): number;
  addLabelled(motion: RawMotion, name: string, labelsCsv: RawText, labelsName: string): number;
  takes(): number;
  build(): string;
  delete(): void;
}

export interface RawModule {
  Motion: { prototype: RawMotion };
  /**
   * Loads a BVH (asfText empty) or an AMC with its ASF. fileName/asfName appear in errors.
   */
  loadMotion(text: RawText, fileName: string, asfText: RawText, asfName: string): RawMotion;
  /** Default parameters as `segment` reports them in "params". */
  defaultParams(): string;
  describeParameters(): string;
  /** 'bvh', 'asf', 'amc', 'labels' or 'unknown' (motion_io.h fileKindOf): by name, else by the first bytes. */
  fileKind(name: string, head: string): FileKind;
  /** JSON {kind: [extensions without the dot]}. */
  fileKinds(): string;
  /** Checks a parameter JSON object (as for segment) and returns it with defaults filled in. */
  checkParams(paramsJson: string): string;
  /**
   * Runs the whole pipeline. paramsJson: object with the CLI flag names as keys ("" = defaults).
   * parseMs goes into timings_ms.parse. onProgress(stage, fraction): stages "features",
   * "cfsfdp", "aca", fraction reaching 1 at the end of each; if it throws, segmentation stops
   * and segment() rethrows that error.
   */
  segment(
    motion: RawMotion,
    paramsJson: string,
    parseMs: number,
    onProgress?: (stage: string, fraction: number) => void,
  ): { json: string; teaching: RawTeaching };
  /**
   * `motionseg eval` JSON: scores of segmentsJson (final) and initialSegmentsJson (the
   * "initial" member), both JSON arrays of {start, end, cluster} tiling [0, frames).
   */
  evaluate(segmentsJson: string, initialSegmentsJson: string, truthCsv: RawText, truthName: string, frames: number, fps: number): string;
  /** JSON array of {start, end, label} (0-based, end exclusive). */
  parseLabels(csv: RawText, name: string, frames: number, motionName: string): string;
  /**
   * The built-in sample, the two files `motionseg synth --seed S --frames N` writes.
   * seed: decimal digits (0..2^64-1); frames 0 = default length.
   */
  synth(seed: string, frames: number): { bvh: string; labels: string };
  /** Bytes currently allocated by malloc (leak checks). */
  heapBytesInUse(): number;
  /**
   * A behaviour library built from takes added one by one (`motionseg library build`): every
   * take segmented (addSegmented, segment()'s segments) or every take labelled (addLabelled, a
   * labels CSV). build() returns the library file's text (docs/library.md). delete() it.
   */
  LibraryBuilder: new () => RawLibraryBuilder;
  /**
   * One take named by a library (`segment --library`): JSON {threshold, nearest_ratio, loose_ratio, loose_distance, behaviours:[{id, name,
   * label, colour}], segments:[{start, end, behaviour (null: unknown), label, nearest,
   * distance, ratio}], names?: scores against truthCsv when it is not empty (`eval --library`)}.
   * finerJson: the segmentation's finer segments ("[]": none).
   */
  applyLibrary(
    libraryText: RawText,
    libraryName: string,
    motion: RawMotion,
    segmentsJson: string,
    finerJson: string,
    truthCsv: RawText,
    truthName: string,
  ): string;
  /** `motionseg library show`: JSON {threshold, nearest_ratio, loose_ratio, loose_distance, takes, behaviours:[{id, name, label, colour, segments, takes, seconds}]}. */
  librarySummary(libraryText: RawText, libraryName: string): string;
  /** `motionseg library merge`: the merged library's text. */
  mergeLibraries(aText: RawText, aName: string, bText: RawText, bName: string): string;
  /** The library's text with behaviour `behaviour` (0-based) renamed ("" unnames it). */
  renameBehaviour(libraryText: RawText, libraryName: string, behaviour: number, name: string): string;
  /** The library's text with `other` joined into `keep`; ids after `other` move down by one. */
  joinBehaviours(libraryText: RawText, libraryName: string, keep: number, other: number): string;
  /** The wasm memory; its length grows (never shrinks) with ALLOW_MEMORY_GROWTH. */
  HEAP8: Int8Array;
}

export interface RawModuleOptions {
  /** The .wasm bytes (Node: read with fs; the glue's own fetch cannot load files there). */
  wasmBinary?: ArrayBuffer | Uint8Array;
  /** Resolves the .wasm URL in browsers and workers. */
  locateFile?: (path: string, prefix: string) => string;
  /** Custom instantiation, e.g. from an already compiled WebAssembly.Module. */
  instantiateWasm?: (
    imports: WebAssembly.Imports,
    receiveInstance: (instance: WebAssembly.Instance, module?: WebAssembly.Module) => void,
  ) => object | false;
  print?: (text: string) => void;
  printErr?: (text: string) => void;
}

declare const createMotionsegCore: (options?: RawModuleOptions) => Promise<RawModule>;
export default createMotionsegCore;
