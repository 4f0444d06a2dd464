// The segment files the studio writes and reads back (product.md, "Conventions"):
//  - JSON: 0-based frames, `end` exclusive, original frame numbering, plus seconds.
//  - CSV:  start_frame,end_frame,label (1-based inclusive, as AMC numbers frames) + start_s,end_s.
// Seconds are start / fps and end / fps for the 0-based, end-exclusive range, so a segment's
// end_s equals the next one's start_s. Both files re-import as a ground truth: the CSV through the
// engine's own parser (client.parseLabels), the JSON through parseSegmentsJson below.

import type { ClipRange, Scores, Segment, SegmentParams, TruthSegment } from '../core/types';

export interface SegmentExport {
  motion: string;
  frames: number;
  fps: number;
  segments: readonly Segment[];
  /** Display name per cluster; becomes the label column. */
  names: readonly string[];
  /** Per segment its note ('' or absent: none); the JSON writes it as `note`. */
  notes?: readonly string[];
  /** How the segments were made, for the JSON: enough to make them again. */
  madeBy?: {
    /**
     * The CLI command that segments the same files with the same parameters, and scores them
     * against the same labels file when there is one (segmentCommand).
     */
    command: string;
    /** The same for the paper as published, when it was run for comparison. */
    paperCommand?: string;
    /** The engine's parameters with its automatic values resolved (SegmentationResult.params). */
    params: Readonly<SegmentParams>;
    /** Hand edits since the engine's result: the segments are then the user's. */
    edited: boolean;
  };
  /** Scores against a ground truth, per stage (initial, aca, final, paper), when one is loaded. */
  scores?: { truth: string; stages: Readonly<Record<string, Scores | undefined>> };
}

const shellWord = (word: string) => (/^[\w.,/:=+-]+$/.test(word) ? word : `'${word.replace(/'/g, `'\\''`)}'`);

/**
 * `motionseg segment` on the take's files (an ASF/AMC pair: [asf, amc]) with the parameters that
 * differ from `defaults`, so the command stays short and still makes the same segmentation; with
 * a labels file, `motionseg eval` with `--labels`, which makes it and scores it.
 */
export function segmentCommand(
  files: readonly string[],
  params: Readonly<SegmentParams>,
  defaults: Readonly<SegmentParams>,
  labels?: string,
): string {
  const file = (name: string) => shellWord(name.startsWith('-') ? `./${name}` : name); // not a flag
  const words = ['motionseg', labels ? 'eval' : 'segment', file(files[files.length - 1])];
  if (files.length > 1) words.push('--asf', file(files[0]));
  if (labels) words.push('--labels', file(labels));
  for (const [key, value] of Object.entries(params) as [keyof SegmentParams, SegmentParams[keyof SegmentParams]][]) {
    if (value === undefined || value === defaults[key]) continue;
    words.push(`--${key}`, shellWord(String(value)));
  }
  return words.join(' ');
}

/** Label text safe for a plain CSV cell: separators and quotes would split or break the row. */
export function csvSafeLabel(name: string): string {
  const cleaned = name
    .replace(/[,"\r\n\t]+/g, ' ')
    .replace(/\s+/g, ' ')
    .trim();
  return cleaned || 'unnamed';
}

function seconds(frame: number, fps: number): number {
  return fps > 0 ? Math.round((frame / fps) * 1e6) / 1e6 : 0;
}

function labelOf(doc: SegmentExport, cluster: number): string {
  return csvSafeLabel(doc.names[cluster] ?? `cluster ${cluster + 1}`);
}

export function segmentsToCsv(doc: SegmentExport): string {
  const lines = ['start_frame,end_frame,label,start_s,end_s'];
  for (const s of doc.segments) {
    lines.push(`${s.start + 1},${s.end},${labelOf(doc, s.cluster)},${seconds(s.start, doc.fps)},${seconds(s.end, doc.fps)}`);
  }
  return lines.join('\n') + '\n';
}

/** The parts of Scores worth keeping with the segments (the cut lists are in the segments). */
function scoreSummary(s: Scores) {
  return {
    accuracy: s.accuracy,
    tolerant_accuracy: s.tolerant_accuracy,
    precision: s.precision,
    recall: s.recall,
    k: s.k,
    k_true: s.k_true,
    cuts: s.cuts,
    true_cuts: s.true_cuts,
    correct_cuts: s.correct_cuts,
    median_cut_error_s: s.median_cut_error_s,
  };
}

export function segmentsToJson(doc: SegmentExport): string {
  const stages = Object.entries(doc.scores?.stages ?? {}).filter((e): e is [string, Scores] => e[1] !== undefined);
  const body = {
    motion: doc.motion,
    frames: doc.frames,
    fps: doc.fps,
    frame_convention: '0-based, end exclusive, original frame numbering',
    ...(doc.madeBy
      ? {
          made_by: {
            command: doc.madeBy.command,
            ...(doc.madeBy.paperCommand ? { paper_command: doc.madeBy.paperCommand } : {}),
            params: doc.madeBy.params,
            edited_by_hand: doc.madeBy.edited,
          },
        }
      : {}),
    ...(doc.scores
      ? { scores: { truth: doc.scores.truth, ...Object.fromEntries(stages.map(([stage, s]) => [stage, scoreSummary(s)])) } }
      : {}),
    segments: doc.segments.map((s, i) => ({
      start: s.start,
      end: s.end,
      cluster: s.cluster,
      label: doc.names[s.cluster] ?? `cluster ${s.cluster + 1}`,
      start_s: seconds(s.start, doc.fps),
      end_s: seconds(s.end, doc.fps),
      ...(doc.notes?.[i] ? { note: doc.notes[i] } : {}),
    })),
  };
  return JSON.stringify(body, null, 2) + '\n';
}

/** A ground truth as the engine's CSV (1-based inclusive), for evaluate(), which takes CSV text. */
export function truthToCsv(truth: readonly TruthSegment[]): string {
  const lines = ['start_frame,end_frame,label'];
  for (const t of truth) lines.push(`${t.start + 1},${t.end},${csvSafeLabel(t.label)}`);
  return lines.join('\n') + '\n';
}

/** Line (1-based) of a character offset, for error messages. */
function lineOf(text: string, offset: number): number {
  let line = 1;
  for (let i = 0; i < offset && i < text.length; i++) if (text.charCodeAt(i) === 10) line++;
  return line;
}

/**
 * Reads a segments JSON written by segmentsToJson (or any {segments:[{start,end,label|cluster}]})
 * as a ground truth. Errors are "file:line: message" like the engine's.
 */
export function parseSegmentsJson(text: string, fileName: string): TruthSegment[] {
  let doc: unknown;
  try {
    doc = JSON.parse(text);
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    const pos = /position (\d+)/.exec(message);
    const line = pos ? lineOf(text, Number(pos[1])) : (/line (\d+)/.exec(message)?.[1] ?? 1);
    throw new Error(`${fileName}:${line}: not valid JSON (${message})`);
  }
  const segments = (doc as { segments?: unknown })?.segments;
  if (!Array.isArray(segments)) throw new Error(`${fileName}:1: expected an object with a "segments" array`);
  // Locate each entry's line by its "start" key so errors point into the file.
  const starts: number[] = [];
  const re = /"start"\s*:/g;
  for (let m = re.exec(text); m; m = re.exec(text)) starts.push(lineOf(text, m.index));
  const out: TruthSegment[] = [];
  segments.forEach((raw, i) => {
    const line = starts[i] ?? 1;
    const s = raw as { start?: unknown; end?: unknown; label?: unknown; cluster?: unknown };
    if (!Number.isInteger(s?.start) || !Number.isInteger(s?.end)) {
      throw new Error(`${fileName}:${line}: segment ${i + 1}: expected integer "start" and "end" frames`);
    }
    const start = s.start as number;
    const end = s.end as number;
    if (start < 0 || end <= start) {
      throw new Error(`${fileName}:${line}: segment ${i + 1}: expected 0 <= start < end, got [${start}, ${end})`);
    }
    if (out.length && start < out[out.length - 1].end) {
      throw new Error(
        `${fileName}:${line}: segment ${i + 1} starts at ${start}, before the previous one ends (${out[out.length - 1].end})`,
      );
    }
    let label: string;
    if (typeof s.label === 'string' && s.label.trim()) label = s.label;
    else if (Number.isInteger(s.cluster)) label = `cluster ${(s.cluster as number) + 1}`;
    else throw new Error(`${fileName}:${line}: segment ${i + 1}: expected a "label" string or a "cluster" number`);
    out.push({ start, end, label });
  });
  if (out.length === 0) throw new Error(`${fileName}:1: the "segments" array is empty`);
  return out;
}

/** Distinct labels in order of first appearance (the order evaluate() reports them in). */
export function distinctLabels(truth: readonly TruthSegment[]): string[] {
  return [...new Set(truth.map((t) => t.label))];
}

/** Truth segments as tier segments: cluster = index of the label in distinctLabels(). */
export function truthAsSegments(truth: readonly TruthSegment[]): Segment[] {
  const labels = distinctLabels(truth);
  const index = new Map(labels.map((l, i) => [l, i]));
  return truth.map((t) => ({ start: t.start, end: t.end, cluster: index.get(t.label)! }));
}

/** One clip per segment, labelled with its cluster's display name (the engine makes the file names). */
export function clipRanges(doc: SegmentExport): ClipRange[] {
  return doc.segments.map((s) => ({ start: s.start, end: s.end, label: labelOf(doc, s.cluster) }));
}

/** A file name for downloads: the motion's stem plus a suffix. */
export function exportFileName(motionName: string, suffix: string): string {
  const stem = motionName.replace(/\.[^./\\]+$/, '').replace(/[^\w.-]+/g, '_') || 'motion';
  return `${stem}${suffix}`;
}

/**
 * What a clips zip holds, for its name (`<take>-clips-<kind>.zip`), so that no two kinds share
 * one: "bvh" (converted to BVH), "amc" (an AMC take cut in its own format), "bvh-own" (a BVH take
 * cut from its own file, its lines as written), each with "-in-place" when moved to the origin.
 */
export function clipsKind(takeFormat: string, options: { inPlace: boolean; keepFormat: boolean }): string {
  const own = options.keepFormat ? (takeFormat === 'asf/amc' ? 'amc' : 'bvh-own') : 'bvh';
  return options.inPlace ? `${own}-in-place` : own;
}
