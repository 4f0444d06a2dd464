// The timeline's geometry, free of the DOM: which frames are visible, where a frame is drawn,
// what lies under the pointer, and where the tick marks go.
//
// Frames are 0-based original frames. The view is a half-open range [start, end) of fractional
// frames; a segment [s, e) is drawn from x(s) to x(e). x is in CSS pixels from the left edge of
// the tier area (the label gutter is not part of it).

import type { Scores, Segment } from '../core/types';

export interface TimelineView {
  start: number;
  end: number;
}

/** Fewest frames the view may show, so zooming in stops at a readable scale. */
export const MIN_SPAN = 8;

export function fullView(frames: number): TimelineView {
  return { start: 0, end: Math.max(1, frames) };
}

/** Keeps the view inside [0, frames] with a span of at least MIN_SPAN (or the whole motion). */
export function clampView(view: TimelineView, frames: number): TimelineView {
  const total = Math.max(1, frames);
  let span = Math.min(total, Math.max(Math.min(MIN_SPAN, total), view.end - view.start));
  if (!Number.isFinite(span)) span = total;
  let start = Number.isFinite(view.start) ? view.start : 0;
  start = Math.min(Math.max(0, start), total - span);
  return { start, end: start + span };
}

/** Zooms by `factor` (< 1 zooms in) keeping `anchor` (a frame) under the same pixel. */
export function zoomAt(view: TimelineView, frames: number, anchor: number, factor: number): TimelineView {
  const span = view.end - view.start;
  const newSpan = span * factor;
  const t = span > 0 ? (anchor - view.start) / span : 0.5;
  return clampView({ start: anchor - t * newSpan, end: anchor - t * newSpan + newSpan }, frames);
}

export function panBy(view: TimelineView, frames: number, deltaFrames: number): TimelineView {
  return clampView({ start: view.start + deltaFrames, end: view.end + deltaFrames }, frames);
}

export function frameToX(view: TimelineView, width: number, frame: number): number {
  return ((frame - view.start) / (view.end - view.start)) * width;
}

export function xToFrame(view: TimelineView, width: number, x: number): number {
  return view.start + (x / Math.max(1, width)) * (view.end - view.start);
}

/** The integer frame a click at x means, clamped to the motion. */
export function frameAtX(view: TimelineView, width: number, x: number, frames: number): number {
  return Math.min(Math.max(0, Math.floor(xToFrame(view, width, x))), Math.max(0, frames - 1));
}

/**
 * Keeps the playhead in view while playing or stepping: once it leaves the inner part of the view
 * (margin = fraction of the span kept free at each side), the view pages so that the playhead sits
 * at the margin again, like a video editor's "follow" mode. A fully zoomed-out view never moves.
 */
export function followPlayhead(view: TimelineView, frames: number, frame: number, margin = 0.05): TimelineView {
  const span = view.end - view.start;
  const lo = view.start + span * margin;
  const hi = view.end - span * margin;
  if (frame >= lo && frame <= hi) return view;
  const start = frame > hi ? frame - span * margin : frame - span * (1 - margin);
  return clampView({ start, end: start + span }, frames);
}

/** The cut frames: the start of every segment but the first. */
export function cutFrames(segments: readonly Segment[]): number[] {
  return segments.slice(1).map((s) => s.start);
}

/**
 * The cut that starts segment `index` of the result, and where ACA had put it before the cut
 * refinement. Null when `aca` no longer describes the result (the user edited the segments, so
 * the clusters in order differ) or `index` is not a cut.
 */
export function refinementOf(result: readonly Segment[], aca: readonly Segment[], index: number): { aca: number; refined: number } | null {
  if (index < 1 || index >= result.length || aca.length !== result.length) return null;
  if (result.some((s, i) => s.cluster !== aca[i].cluster)) return null;
  return { aca: aca[index].start, refined: result[index].start };
}

export interface ScoredCut {
  frame: number;
  /** The true cut it found, or null: it counts as wrong. */
  found: { frame: number; lo: number; hi: number } | null;
}

/** What the timeline shows of the scores: which cut found which, and how far off each true cut is. */
export type CutScores = Pick<Scores, 'reported_cuts' | 'true_cut_windows' | 'true_cut_offsets'>;

/**
 * How the scores judged the cut at `frame`: null when the scores do not list it (no truth, or
 * scores of other segments than those shown, e.g. while an edit is being re-scored).
 */
export function scoredCut(scores: CutScores | null, frame: number): ScoredCut | null {
  const cut = scores?.reported_cuts.find((c) => c.frame === frame);
  if (!scores || !cut) return null;
  return { frame, found: cut.match >= 0 ? (scores.true_cut_windows[cut.match] ?? null) : null };
}

/**
 * The true cut at `frame` with its window, the reported cut that found it, if any, and the
 * nearest reported cut's offset from it in frames (null without reported cuts).
 */
export function trueCutAt(
  scores: CutScores | null,
  frame: number,
): { lo: number; hi: number; foundBy: number | null; nearest: number | null } | null {
  const index = scores?.true_cut_windows.findIndex((w) => w.frame === frame) ?? -1;
  if (!scores || index < 0) return null;
  const { lo, hi } = scores.true_cut_windows[index];
  const by = scores.reported_cuts.find((c) => c.match === index);
  return { lo, hi, foundBy: by ? by.frame : null, nearest: scores.true_cut_offsets[index] ?? null };
}

/** The frames no segment covers, in order (a truth with gaps: annotations leave frames unlabelled). */
export function gapsOf(segments: readonly { start: number; end: number }[], frames: number): { start: number; end: number }[] {
  const gaps: { start: number; end: number }[] = [];
  let at = 0;
  for (const s of segments) {
    if (s.start > at) gaps.push({ start: at, end: s.start });
    at = Math.max(at, s.end);
  }
  if (frames > at) gaps.push({ start: at, end: frames });
  return gaps;
}

/** Index of the segment containing `frame`, or -1 (binary search; segments are sorted). */
export function segmentIndexAt(segments: readonly { start: number; end: number }[], frame: number): number {
  let lo = 0;
  let hi = segments.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (frame < segments[mid].start) hi = mid - 1;
    else if (frame >= segments[mid].end) lo = mid + 1;
    else return mid;
  }
  return -1;
}

/**
 * The cut nearest to pixel x within `tolerancePx`, as the index of the segment it starts (1..n-1),
 * or -1. Used to pick a cut for dragging.
 */
export function hitCut(segments: readonly Segment[], view: TimelineView, width: number, x: number, tolerancePx = 5): number {
  let best = -1;
  let bestDist = tolerancePx;
  for (let i = 1; i < segments.length; i++) {
    const d = Math.abs(frameToX(view, width, segments[i].start) - x);
    if (d <= bestDist) {
      best = i;
      bestDist = d;
    }
  }
  return best;
}

/** The next cut after `frame` (strictly), or null. */
export function nextCut(segments: readonly Segment[], frame: number): number | null {
  for (let i = 1; i < segments.length; i++) if (segments[i].start > frame) return segments[i].start;
  return null;
}

/** The last cut before `frame` (strictly), or 0 when none. */
export function previousCut(segments: readonly Segment[], frame: number): number {
  let best = 0;
  for (let i = 1; i < segments.length; i++) if (segments[i].start < frame) best = segments[i].start;
  return best;
}

export interface TierBox {
  name: string;
  y: number;
  height: number;
}

/** Stacks tiers of equal height below an axis band; returns the boxes in CSS pixels. */
export function tierLayout(names: readonly string[], height: number, axisHeight = 18, gap = 4): TierBox[] {
  const available = Math.max(0, height - axisHeight - gap * names.length);
  const h = names.length ? Math.floor(available / names.length) : 0;
  return names.map((name, i) => ({ name, y: axisHeight + gap + i * (h + gap), height: h }));
}

export function tierAt(boxes: readonly TierBox[], y: number): TierBox | null {
  return boxes.find((b) => y >= b.y && y < b.y + b.height) ?? null;
}

/**
 * Tick spacing for the axis, in frames: the smallest "nice" number of seconds (or frames when
 * zoomed far in) that keeps labels at least `minPx` apart.
 */
export function tickStep(view: TimelineView, width: number, fps: number, minPx = 70): { frames: number; unit: 's' | 'f' } {
  const framesPerPx = (view.end - view.start) / Math.max(1, width);
  const needFrames = framesPerPx * minPx;
  const seconds = [0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1800, 3600];
  for (const s of seconds) {
    if (s * fps >= needFrames && s * fps >= 1) return { frames: s * fps, unit: 's' };
  }
  return { frames: Math.ceil(needFrames), unit: 'f' };
}

/** Tick positions (frames) inside the view for a given step. */
export function ticks(view: TimelineView, step: number): number[] {
  const out: number[] = [];
  if (step <= 0) return out;
  const first = Math.ceil(view.start / step) * step;
  for (let f = first; f <= view.end && out.length < 1000; f += step) out.push(Math.round(f * 1000) / 1000);
  return out;
}
