// Types shared by the WASM wrapper, the Web Worker protocol and the UI.
// Frames are 0-based with `end` exclusive, in original (unreduced) frame numbers.

export interface JointInfo {
  name: string;
  parent: number; // -1 for the root
}

export interface MotionInfo {
  format: 'bvh' | 'asf/amc';
  frames: number;
  fps: number;
  joints: JointInfo[];
  keyJoints: Record<string, string>; // paper name (lhumerus, ...) -> joint name
}

/** A file handed to the loader: BVH alone, or an ASF with one AMC. */
export interface MotionFile {
  name: string;
  data: string | Uint8Array;
}

/** World positions for every frame, file units: [frame][joint][xyz] flattened. */
export interface MotionFrames {
  origins: Float32Array; // joint origins
  tips: Float32Array; // bone distal ends (equal to origins for joints without a bone)
}

export interface Segment {
  start: number;
  end: number;
  cluster: number;
}

/** Keys are the CLI flag names (motionseg segment --k 5 --nmax 60 ...). */
/** 'motionseg': the paper with motionseg's additions; 'paper': the paper as published, none of them (pipeline.h Additions). */
export type SegmentMethod = 'motionseg' | 'paper';

/**
 * Keys are the CLI flag names (motionseg segment --k 5 --nmax 60 ...): the core's parameters
 * (ParameterTable), each a number, and two words.
 */
export interface SegmentParams {
  method?: SegmentMethod;
  /** Additions to leave out, comma-separated names of ParameterTable.additions. */
  without?: string;
  [parameter: string]: number | string | undefined;
}

/** What the teaching plots show; arrays index reduced frames unless stated. */
export interface Teaching {
  reducedStart: Int32Array; // original first frame of each reduced frame
  reducedWeight: Float64Array;
  /**
   * The decision graph's points (rho, delta, weight, centers index them): original first frame
   * of each; the reduced frames, or on a long take every s-th of them.
   */
  decisionStart: Int32Array;
  rho: Float64Array;
  delta: Float64Array;
  weight: Float64Array;
  centers: Int32Array; // decision-graph point indices
  sortedWeights: Float64Array;
  inflectionRatio: Float64Array;
  inflection: number; // Eq. 7: centre candidates are ranks [0, inflection)
  splitRanks: Int32Array; // ranks after the inflection added as centres (a deep density valley)
  energy: Float64Array; // per ACA iteration (index 0: after initialisation)
  similaritySize: number;
  similarity: Float32Array; // similaritySize^2, row-major
  similarityFrames: Int32Array; // original frame of each grid row
  /** What each row of `space` stands for: the behaviour context's 27 rows, or the frame features' 50. */
  spaceRows: string[];
  /** The space CFSFDP clustered, per reduced frame, rows normalised to [0, 1]: space[row * n + r]. */
  space: Float32Array;
  /** How much the body moves at each original frame (the length of its velocity features); 0 at rest. */
  motionAmount: Float32Array;
  /**
   * A take of short actions only (else empty), per reduced frame: the change at the cut before it (squared
   * MMD over ±0.1 s of the pose: where the decoding cuts cheaply and each cut is placed), and how often its
   * pose recurs in the take, in [0, 1] (1: the rest pose). pipeline.h SegmentationResult.
   */
  cutChange: Float32Array;
  restRecurrence: Float32Array;
}

export interface SegmentationResult {
  frames: number;
  fps: number;
  k: number;
  segments: Segment[];
  /** Frames where the recording jumps from one pose to another (clips joined one after another): each is a cut. */
  splices: number[];
  /**
   * The take's time scale: the behaviour context's half-width in seconds (1, or 0.45 on a take of short
   * actions), and what decided it: the change between the second before and the second after at the
   * calmest quarter of the frames (squared MMD; above 0.1: short actions). pipeline.h SegmentationResult.
   */
  time_scale: { seconds: number; calm_change: number };
  /**
   * Returns to rest (short actions): the cuts (original frames) joined because no frame within 0.15 s of
   * them has a pose the take returns to min_recurrence as often as its rest pose (0: the rule did not run).
   */
  rest: { joined: number[]; min_recurrence: number };
  /** windows: the first frame of each window the initial segmentation was made in; more than one on a long take, their clusters linked. */
  initial: { k: number; windows: number[]; segments: Segment[] };
  /** The initial segments cut again at each local maximum of the pose change (short actions; else the same): where a library cuts an unknown segment. */
  finer: Segment[];
  /** ACA's result, behaviours under 1.5 s absorbed, before the cut refinement (neither in the paper): the same segments, cuts unmoved. */
  aca: {
    segments: Segment[];
    /** The segmentation behind each energy entry (ACA's start, then each kept iteration), in the result's cluster ids. */
    trace: Segment[][];
  };
  /**
   * What placed each cut between two behaviours (the refinement): over the frames weighed, the
   * squared distance of the ±0.5 s behaviour context to the mean of the cluster before the cut and
   * of the one after. One per cut, in order; frames are original frames.
   */
  cut_decisions: { cut: number; aca: number; frames: number[]; to_before: number[]; to_after: number[] }[];
  params: Required<SegmentParams>;
  timings_ms: { parse: number; features: number; cfsfdp: number; aca: number; total: number };
  teaching: Teaching;
}

export interface Scores {
  accuracy: number;
  /**
   * Frames outside the truth's transition windows, each cluster counted as its majority label
   * (as third parties compare TMM, ACA and HACA): the CLI's tolerant_accuracy.
   */
  tolerant_accuracy: number;
  precision: number;
  recall: number;
  k: number;
  k_true: number;
  cuts: number;
  true_cuts: number;
  correct_cuts: number;
  cluster_to_label: number[]; // per reported cluster: index into labels, -1 unmatched
  labels: string[];
  /** Each reported cut and the true cut it found (index into true_cut_windows), -1 if none. */
  reported_cuts: { frame: number; match: number }[];
  /** Each true cut and where a reported cut counts as finding it: [lo, hi], frames. */
  true_cut_windows: { frame: number; lo: number; hi: number }[];
  /** Per true cut, windows aside: the nearest reported cut minus it, in frames; empty without cuts. */
  true_cut_offsets: number[];
  /** Median |true_cut_offsets| in seconds (the boundary error); null without reported cuts. */
  median_cut_error_s: number | null;
}

export interface TruthSegment {
  start: number;
  end: number;
  label: string;
}

/** The motion labels are for: they must end on its last frame (labels of another take are refused whole). */
export interface LabelsCover {
  frames: number;
  motion: string;
}

/** A stretch of a take to cut out as a clip: 0-based, end exclusive; label names the file. */
export interface ClipRange {
  start: number;
  end: number;
  label: string;
}

/** A clip file: named as `motionseg clips` names it ("<stem>_<NN>_<label>.bvh" or ".amc"). */
export interface ClipFile {
  name: string;
  data: Uint8Array;
}

/**
 * How clips are written. inPlace: each starts at the ground origin facing +Z. keepFormat: cut
 * from the take's own file, its frames' lines as written (in place: the root's values
 * rewritten), AMC clips with the take's ASF in a zip; else written anew as BVH.
 */
export interface ClipOptions {
  inPlace: boolean;
  keepFormat: boolean;
}

export interface Progress {
  stage: string; // "features" | "cfsfdp" | "aca"
  fraction: number; // 0..1
}

/** A motion loaded in the worker, with everything the viewer needs to draw it. */
export interface LoadedMotion {
  id: number;
  name: string; // the motion file's name (the AMC's for ASF/AMC)
  info: MotionInfo;
  frames: MotionFrames;
}

/**
 * The UI's door to the WASM module. The browser implementation runs the module in a Web Worker
 * (web/src/core/client.ts: createWorkerClient()); cancel() terminates the worker and starts a new
 * one from the cached compiled module, reloading the motions the client holds from their files,
 * and rejects the pending calls with an Error whose name is 'CancelledError'.
 * Errors from bad files reject with Error(message) where message is "file:line: message".
 */
/** What a file is, as the core decides it (motion_io.h fileKindOf). */
export type FileKind = 'bvh' | 'asf' | 'amc' | 'labels' | 'unknown';
/** Each kind with its extensions (no dot), for telling files apart by name before reading them. */
export type FileKinds = Partial<Record<FileKind, string[]>>;

/** By name alone, with the core's extensions (FileKinds). */
export function kindByName(kinds: FileKinds, name: string): FileKind {
  const extension = /\.([^.]+)$/.exec(name)?.[1]?.toLowerCase();
  for (const [kind, extensions] of Object.entries(kinds) as [FileKind, string[]][])
    if (extension !== undefined && extensions.includes(extension)) return kind;
  return 'unknown';
}

/** One parameter of the segmentation, as the core describes it (parameters.h describeParameters). */
export interface ParameterInfo {
  name: string; // the CLI flag and the key of SegmentParams
  label: string;
  help: string; // one line
  detail: string;
  min: number | null; // null: unbounded
  max: number | null;
  min_exclusive: boolean;
  integer: boolean;
  step: number;
  studio: boolean; // a field of the studio's form
  default: number;
  paper: number | null; // the paper's value, where it names one
}

/** The core's parameters, the additions `without` takes (in pipeline order) and the methods. */
export interface ParameterTable {
  parameters: ParameterInfo[];
  additions: { name: string; label: string }[];
  methods: { name: SegmentMethod; label: string; help: string }[];
}

export interface MotionsegClient {
  /** The core's table of parameters (ParameterTable), for forms and defaults. */
  describeParameters(): Promise<ParameterTable>;
  /** The core's file kinds and their extensions. */
  fileKinds(): Promise<FileKinds>;
  loadMotion(files: MotionFile[]): Promise<LoadedMotion>; // one BVH, or one ASF + one AMC
  synth(seed?: number): Promise<{ bvh: string; labels: string }>; // the built-in sample
  segment(motionId: number, params: SegmentParams, onProgress?: (progress: Progress) => void): Promise<SegmentationResult>;
  evaluate(segments: Segment[], truthCsv: string, truthName: string, frames: number, fps: number): Promise<Scores>;
  parseLabels(csv: string, name: string, cover?: LabelsCover): Promise<TruthSegment[]>;
  /**
   * The loaded motion cut at `ranges` (the whole list, which numbers the files) into clips
   * (ClipOptions); only: the one clip wanted, else all.
   */
  clips(motionId: number, ranges: ClipRange[], options: ClipOptions, only?: number): Promise<ClipFile[]>;
  /** Every clip and the `extra` text files in one zip, made off the page's thread. */
  clipsZip(
    motionId: number,
    ranges: ClipRange[],
    options: ClipOptions,
    extra: { name: string; text: string }[],
  ): Promise<Uint8Array<ArrayBuffer>>;
  releaseMotion(motionId: number): Promise<void>;
  /** A behaviour library of loaded takes (docs/library.md): the library file's text. */
  buildLibrary(takes: LibraryTakeRequest[]): Promise<string>;
  /** A loaded take's segments named by a library; finer: its segmentation's finer segments. */
  applyLibrary(library: string, libraryName: string, motionId: number, segments: Segment[], finer: Segment[]): Promise<NamedTake>;
  librarySummary(library: string, libraryName: string): Promise<LibrarySummary>;
  /** The library's text after a rename or a join (for every take at once). */
  editLibrary(library: string, libraryName: string, edit: LibraryEdit): Promise<string>;
  cancel(): void;
  dispose(): void;
}

/** A behaviour of a library (docs/library.md), as its summary and a named take give it. */
export interface LibraryBehaviour {
  id: number;
  /** null: not named yet (label is then "behaviour N"). */
  name: string | null;
  label: string;
  colour: string;
}

/** What names a segment (library.h Library). */
export interface NamingRule {
  /** null: no threshold (every segment is near enough). */
  threshold: number | null;
  /** A segment also named when its nearest behaviour is nearer than this times the next (0: by the threshold alone). */
  nearest_ratio: number;
  /** Also named when nearer than loose_ratio times the next and within loose_distance of it (0: not used). */
  loose_ratio: number;
  loose_distance: number;
}

/** `motionseg library show`. */
export interface LibrarySummary extends NamingRule {
  takes: { name: string; frames: number; fps: number }[];
  behaviours: (LibraryBehaviour & { segments: number; takes: number; seconds: number })[];
}

/** A take's segment named by a library: its behaviour (null: unknown), the nearest and how near. */
export interface NamedSegment {
  start: number;
  end: number;
  behaviour: number | null;
  label: string;
  nearest: number | null;
  distance: number | null;
  /** distance over the next nearest behaviour's (1 with one behaviour); null: not measured (the library's own takes). */
  ratio: number | null;
}

/** Names against the truth's labels (metrics.h evaluateNames). */
export interface NameScores {
  accuracy: number;
  known_accuracy: number;
  unknown_accuracy: number;
  known_frames: number;
  unknown_frames: number;
}

/** One take named by a library (`segment --library`; with a truth, `eval --library`'s names). */
export interface NamedTake extends NamingRule {
  behaviours: LibraryBehaviour[];
  segments: NamedSegment[];
  names?: NameScores;
}

/** A loaded take to build a library from: its segmentation, or its labels CSV. */
export type LibraryTakeRequest =
  { motionId: number; name: string; segments: Segment[] } | { motionId: number; name: string; labelsCsv: string; labelsName: string };

/** A user's edit of a library: a behaviour renamed ("" unnames it), or one joined into another. */
export type LibraryEdit = { rename: { behaviour: number; name: string } } | { join: { keep: number; other: number } };
