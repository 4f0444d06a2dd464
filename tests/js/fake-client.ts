// A stand-in for the WASM client, for UI tests and for developing the page before the real module
// exists (tests/e2e/vite.fake.config.ts aliases web/src/core/client.ts to this file). It does not
// segment anything: it animates a procedural stick figure and cuts it into fixed thirds. It is
// never part of the shipped app.

import { strToU8, zipSync } from 'fflate';
import type {
  ClipFile,
  ClipOptions,
  ClipRange,
  LabelsCover,
  LibrarySummary,
  LoadedMotion,
  MotionFile,
  FileKinds,
  MotionsegClient,
  NamedTake,
  ParameterTable,
  Progress,
  Scores,
  Segment,
  SegmentationResult,
  SegmentParams,
  TruthSegment,
} from '../../web/src/core/types';

const JOINTS = [
  { name: 'Hips', parent: -1 },
  { name: 'Spine', parent: 0 },
  { name: 'Head', parent: 1 },
  { name: 'LeftArm', parent: 1 },
  { name: 'LeftHand', parent: 3 },
  { name: 'RightArm', parent: 1 },
  { name: 'RightHand', parent: 5 },
  { name: 'LeftLeg', parent: 0 },
  { name: 'LeftFoot', parent: 7 },
  { name: 'RightLeg', parent: 0 },
  { name: 'RightFoot', parent: 9 },
];

function text(file: MotionFile): string {
  return typeof file.data === 'string' ? file.data : new TextDecoder().decode(file.data);
}

/** Frame count from the file, with "file:line: message" errors like the engine's. */
function frameCount(file: MotionFile): number {
  const body = text(file);
  const lines = body.split(/\r?\n/);
  if (/\.bvh$/i.test(file.name)) {
    const i = lines.findIndex((l) => /^\s*Frames:/.test(l));
    if (!lines[0]?.startsWith('HIERARCHY')) throw new Error(`${file.name}:1: expected HIERARCHY`);
    if (i < 0) throw new Error(`${file.name}:${lines.length}: expected "MOTION" and "Frames:", found the end of the file`);
    const n = Number(/Frames:\s*(\d+)/.exec(lines[i])?.[1]);
    const data = lines.slice(i + 2).filter((l) => l.trim()).length;
    if (data < n) throw new Error(`${file.name}:${lines.length}: expected ${n} frames, found ${data}`);
    return n;
  }
  const frames = lines.filter((l) => /^\d+\s*$/.test(l)).length;
  if (frames === 0) throw new Error(`${file.name}:${lines.length}: expected frame numbers`);
  return frames;
}

export class FakeClient implements MotionsegClient {
  private nextId = 1;
  private motions = new Map<number, LoadedMotion>();
  private pending: Array<(e: Error) => void> = [];

  async loadMotion(files: MotionFile[]): Promise<LoadedMotion> {
    const file = files[files.length - 1];
    const frames = frameCount(file);
    const fps = 120;
    const n = JOINTS.length;
    const origins = new Float32Array(frames * n * 3);
    const tips = new Float32Array(frames * n * 3);
    const rest = [
      [0, 9, 0],
      [0, 13, 0],
      [0, 16, 0],
      [-2, 14, 0],
      [-4, 10, 0],
      [2, 14, 0],
      [4, 10, 0],
      [-1, 9, 0],
      [-1, 0.5, 0],
      [1, 9, 0],
      [1, 0.5, 0],
    ];
    for (let f = 0; f < frames; f++) {
      const phase = (f / fps) * Math.PI * 2;
      for (let j = 0; j < n; j++) {
        const swing = j >= 7 ? Math.sin(phase + (j % 2) * Math.PI) * 2 : j >= 3 ? Math.cos(phase) : 0;
        const o = (f * n + j) * 3;
        origins[o] = rest[j][0] + f * 0.02;
        origins[o + 1] = rest[j][1];
        origins[o + 2] = rest[j][2] + swing;
      }
      for (let j = 0; j < n; j++) {
        const o = (f * n + j) * 3;
        const child = JOINTS.findIndex((c) => c.parent === j);
        const c = child >= 0 ? (f * n + child) * 3 : o;
        tips[o] = origins[c];
        tips[o + 1] = origins[c + 1];
        tips[o + 2] = origins[c + 2];
      }
    }
    const motion: LoadedMotion = {
      id: this.nextId++,
      name: file.name,
      info: { format: files.length === 2 ? 'asf/amc' : 'bvh', frames, fps, joints: JOINTS, keyJoints: {} },
      frames: { origins, tips },
    };
    this.motions.set(motion.id, motion);
    return motion;
  }

  // The behaviour library is the core's (library.h): the fake, which has no core, refuses it.
  async buildLibrary(): Promise<string> {
    throw new Error('motionseg: the fake client has no behaviour library');
  }
  async applyLibrary(): Promise<NamedTake> {
    throw new Error('motionseg: the fake client has no behaviour library');
  }
  async librarySummary(): Promise<LibrarySummary> {
    throw new Error('motionseg: the fake client has no behaviour library');
  }
  async editLibrary(): Promise<string> {
    throw new Error('motionseg: the fake client has no behaviour library');
  }

  /** The core's kinds (motion_io.h fileKindExtensions), as the fake's stand-in. */
  async fileKinds(): Promise<FileKinds> {
    return { bvh: ['bvh'], asf: ['asf'], amc: ['amc'], labels: ['csv', 'json', 'txt'] };
  }

  /** A stand-in for the core's table (parameters.h): two of its parameters, two additions. */
  async describeParameters(): Promise<ParameterTable> {
    const field = (name: string, label: string, value: number, max: number) => ({
      name,
      label,
      help: `${label} (the fake client's stand-in).`,
      detail: '',
      min: 0,
      max,
      min_exclusive: false,
      integer: true,
      step: 1,
      studio: true,
      default: value,
      paper: null,
    });
    return {
      parameters: [field('k', 'K neighbours', 5, 100), field('clusters', 'Clusters', 0, 100)],
      additions: [
        { name: 'context', label: 'Context' },
        { name: 'refinement', label: 'Refinement' },
      ],
      methods: [
        { name: 'motionseg', label: 'motionseg', help: 'The paper with additions.' },
        { name: 'paper', label: 'paper', help: 'The paper as published.' },
      ],
    };
  }

  async synth(): Promise<{ bvh: string; labels: string }> {
    const frames = 360;
    const rows = Array.from({ length: frames }, () => '0 0 0 0 0 0');
    const bvh = `HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: ${frames}\nFrame Time: 0.0083333\n${rows.join('\n')}\n`;
    return { bvh, labels: 'start_frame,end_frame,label\n1,120,walk\n121,240,jump\n241,360,walk\n' };
  }

  segment(motionId: number, params: SegmentParams, onProgress?: (p: Progress) => void): Promise<SegmentationResult> {
    const motion = this.motions.get(motionId);
    if (!motion) return Promise.reject(new Error(`motion ${motionId}: not loaded`));
    return new Promise((resolve, reject) => {
      this.pending.push(reject);
      let step = 0;
      const stages = ['features', 'cfsfdp', 'aca'];
      const tick = () => {
        if (!this.pending.includes(reject)) return;
        if (step < stages.length) {
          onProgress?.({ stage: stages[step], fraction: 1 });
          step++;
          setTimeout(tick, 30);
          return;
        }
        this.pending = this.pending.filter((r) => r !== reject);
        resolve(fakeResult(motion.info.frames, motion.info.fps, params));
      };
      setTimeout(tick, 0);
    });
  }

  async evaluate(segments: Segment[], truthCsv: string, truthName: string, frames: number): Promise<Scores> {
    const truth = await this.parseLabels(truthCsv, truthName);
    const labels = [...new Set(truth.map((t) => t.label))];
    const k = Math.max(0, ...segments.map((s) => s.cluster + 1));
    // Majority label per cluster (not Hungarian: good enough for a stand-in).
    const clusterToLabel = Array.from({ length: k }, (_, c) => {
      const votes = labels.map((l) => {
        let n = 0;
        for (const s of segments.filter((x) => x.cluster === c))
          for (const t of truth.filter((x) => x.label === l)) n += Math.max(0, Math.min(s.end, t.end) - Math.max(s.start, t.start));
        return n;
      });
      const best = votes.indexOf(Math.max(...votes));
      return votes[best] > 0 ? best : -1;
    });
    let correct = 0;
    for (const s of segments)
      for (const t of truth)
        if (labels[clusterToLabel[s.cluster]] === t.label) correct += Math.max(0, Math.min(s.end, t.end) - Math.max(s.start, t.start));
    const cuts = segments.slice(1).map((s) => s.start);
    const trueCuts = truth.slice(1).map((t) => t.start);
    const match = cuts.map((c) => trueCuts.findIndex((t) => Math.abs(t - c) <= 60));
    const correctCuts = match.filter((m) => m >= 0).length;
    return {
      accuracy: frames ? correct / frames : 0,
      tolerant_accuracy: frames ? correct / frames : 0,
      precision: cuts.length ? correctCuts / cuts.length : 0,
      recall: trueCuts.length ? correctCuts / trueCuts.length : 0,
      k,
      k_true: labels.length,
      cuts: cuts.length,
      true_cuts: trueCuts.length,
      correct_cuts: correctCuts,
      cluster_to_label: clusterToLabel,
      labels,
      reported_cuts: cuts.map((frame, i) => ({ frame, match: match[i] })),
      true_cut_windows: trueCuts.map((frame) => ({ frame, lo: frame - 60, hi: frame + 60 })),
      true_cut_offsets: cuts.length
        ? trueCuts.map((t) => cuts.reduce((best, c) => (Math.abs(c - t) < Math.abs(best) ? c - t : best), Infinity))
        : [],
      median_cut_error_s: null,
    };
  }

  async parseLabels(csv: string, name: string, cover?: LabelsCover): Promise<TruthSegment[]> {
    const out: TruthSegment[] = [];
    let lastLine = 0;
    csv.split(/\r?\n/).forEach((line, i) => {
      if (!line.trim()) return;
      const cells = line.split(',');
      if (i === 0 && !/^\d+$/.test(cells[0].trim())) return; // header
      const start = Number(cells[0]);
      const end = Number(cells[1]);
      if (!Number.isInteger(start) || !Number.isInteger(end) || cells.length < 3) {
        throw new Error(`${name}:${i + 1}: expected start_frame,end_frame,label`);
      }
      out.push({ start: start - 1, end, label: cells[2].trim() });
      lastLine = i + 1;
    });
    if (!out.length) throw new Error(`${name}:1: no segments`);
    if (cover && out[out.length - 1].end !== cover.frames) {
      throw new Error(
        `${name}:${lastLine}: the labels cover frames 1..${out[out.length - 1].end} but ${cover.motion} has ${cover.frames} frames`,
      );
    }
    return out;
  }

  /** Not BVH: a header naming the range, so tests can check what was asked for. */
  async clips(motionId: number, ranges: ClipRange[], options: ClipOptions, only?: number): Promise<ClipFile[]> {
    const motion = this.motions.get(motionId);
    if (!motion) throw new Error(`motionseg: no motion ${motionId}`);
    const stem = motion.name.replace(/\.[^.]+$/, '');
    const files = ranges.map((r, i) => ({
      name: `${stem}_${String(i + 1).padStart(2, '0')}_${r.label.replace(/[^\w.-]+/g, '_')}.bvh`,
      data: strToU8(`FAKE CLIP ${r.start} ${r.end}${options.inPlace ? ' in place' : ''}${options.keepFormat ? ' as loaded' : ''}\n`),
    }));
    return only === undefined || only < 0 ? files : [files[only]];
  }

  async clipsZip(
    motionId: number,
    ranges: ClipRange[],
    options: ClipOptions,
    extra: { name: string; text: string }[],
  ): Promise<Uint8Array<ArrayBuffer>> {
    const entries: Record<string, Uint8Array> = {};
    for (const f of await this.clips(motionId, ranges, options)) entries[f.name] = f.data;
    for (const f of extra) entries[f.name] = strToU8(f.text);
    return zipSync(entries);
  }

  async releaseMotion(motionId: number): Promise<void> {
    this.motions.delete(motionId);
  }

  cancel(): void {
    const pending = this.pending;
    this.pending = [];
    for (const reject of pending) {
      const e = new Error('cancelled');
      e.name = 'CancelledError';
      reject(e);
    }
  }

  dispose(): void {
    this.cancel();
  }
}

function fakeResult(frames: number, fps: number, params: SegmentParams): SegmentationResult {
  const third = Math.max(1, Math.floor(frames / 3));
  const segments: Segment[] = [
    { start: 0, end: third, cluster: 0 },
    { start: third, end: 2 * third, cluster: 1 },
    { start: 2 * third, end: frames, cluster: 0 },
  ].filter((s) => s.end > s.start);
  const initial: Segment[] = [
    { start: 0, end: third + 10, cluster: 1 },
    { start: third + 10, end: frames, cluster: 0 },
  ];
  const n = Math.max(2, Math.floor(frames / 4));
  const reducedStart = Int32Array.from({ length: n }, (_, r) => Math.floor((r * frames) / n));
  const rho = Float64Array.from({ length: n }, (_, r) => (Math.sin(r * 0.37) + 1) / 2);
  const delta = Float64Array.from({ length: n }, (_, r) => (r % 17 === 0 ? 0.9 : ((r * 7) % 13) / 40));
  const weight = rho.map((v, r) => v * delta[r]);
  const sortedWeights = Float64Array.from([...weight].sort((a, b) => b - a));
  const size = Math.min(64, n);
  const similarity = new Float32Array(size * size);
  for (let i = 0; i < size; i++) for (let j = 0; j < size; j++) similarity[i * size + j] = Math.exp(-Math.abs(i - j) / 8);
  return {
    frames,
    fps,
    k: 2,
    segments,
    time_scale: { seconds: 1, calm_change: 0.05 },
    rest: { joined: [], min_recurrence: 0 },
    splices: [],
    initial: { k: 2, windows: [0], segments: initial },
    finer: initial,
    aca: {
      segments: segments.map((s, i) => (i === 1 ? { ...s, start: s.start - 12 } : i === 0 ? { ...s, end: s.end - 12 } : s)),
      trace: [0, 1, 2, 3].map((shift) =>
        segments.map((s, i) => (i === 1 ? { ...s, start: s.start - 3 * shift } : i === 0 ? { ...s, end: s.end - 3 * shift } : s)),
      ),
    },
    cut_decisions: segments.slice(1).map((s) => {
      const frames = Array.from({ length: 30 }, (_, i) => s.start - 60 + 4 * i);
      return {
        cut: s.start,
        aca: s.start - 12,
        frames,
        to_before: frames.map((f) => 0.2 + Math.max(0, f - s.start) / 100),
        to_after: frames.map((f) => 0.2 + Math.max(0, s.start - f) / 100),
      };
    }),
    params: {
      method: params.method ?? 'motionseg',
      without: params.without ?? '',
      k: params.k ?? 5,
      nmax: params.nmax ?? 60,
      clusters: params.clusters ?? 0,
      downsample: params.downsample ?? 4,
      merge: params.merge ?? -1,
      'max-run': params['max-run'] ?? 5,
      bandwidth: params.bandwidth ?? 1,
      iterations: params.iterations ?? 20,
      'velocity-weight': params['velocity-weight'] ?? -1,
    },
    timings_ms: { parse: 1, features: 2, cfsfdp: 3, aca: 4, total: 10 },
    teaching: {
      reducedStart,
      reducedWeight: new Float64Array(n).fill(4),
      decisionStart: reducedStart.slice(),
      rho,
      delta,
      weight,
      centers: Int32Array.from([0, 17]),
      sortedWeights,
      inflectionRatio: sortedWeights.map((w, i) => (i + 1 < n ? w / Math.max(1e-9, sortedWeights[i + 1]) : 1)),
      inflection: 3,
      splitRanks: new Int32Array(0),
      energy: Float64Array.from([10, 7, 6.5, 6.4]),
      similaritySize: size,
      similarity,
      similarityFrames: Int32Array.from({ length: size }, (_, i) => reducedStart[Math.floor((i * n) / size)]),
      motionAmount: Float32Array.from({ length: frames }, (_, f) => 1 + Math.cos(f / 15)),
      spaceRows: ['root speed', 'root vertical speed'],
      space: Float32Array.from({ length: 2 * n }, (_, i) => (i % n) / n),
      cutChange: new Float32Array(0),
      restRecurrence: new Float32Array(0),
    },
  };
}

export function createWorkerClient(): MotionsegClient {
  return new FakeClient();
}
