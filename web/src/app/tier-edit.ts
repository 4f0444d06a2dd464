// Hand edits of a labelled tier (the truth, or an annotation tier of one's own) with the result's
// rules: drag a cut, split at a frame, merge with the next, name what is there. A labelled tier
// is stretches in frame order that may leave gaps (labels.h), so a cut is a stretch's start: it
// moves the end of the stretch before it too when the two touch. Pure (no DOM), tested in Node.

import type { Segment, TruthSegment } from '../core/types';

/** The stretch holding `frame`, or -1 (a gap). */
export function stretchIndexAt(stretches: readonly TruthSegment[], frame: number): number {
  return stretches.findIndex((s) => s.start <= frame && frame < s.end);
}

/**
 * Stretch `index`'s start moved to `frame`, and the end of the one before when they touch, each
 * kept at least minLength long and clear of its other neighbour.
 */
export function moveStretchStart(stretches: readonly TruthSegment[], index: number, frame: number, minLength = 1): TruthSegment[] {
  const s = stretches[index];
  if (!s || index < 1) return [...stretches];
  const before = stretches[index - 1];
  const touching = before.end === s.start;
  const lo = touching ? before.start + minLength : before.end;
  const hi = s.end - minLength;
  if (hi < lo) return [...stretches];
  const start = Math.min(hi, Math.max(lo, Math.round(frame)));
  return stretches.map((x, i) => (i === index ? { ...x, start } : i === index - 1 && touching ? { ...x, end: start } : x));
}

/** The stretch holding `frame` split there into two of its label (unchanged at its own start or in a gap). */
export function splitStretch(stretches: readonly TruthSegment[], frame: number): TruthSegment[] {
  const i = stretchIndexAt(stretches, frame);
  if (i < 0 || stretches[i].start === frame) return [...stretches];
  const s = stretches[i];
  return [...stretches.slice(0, i), { ...s, end: frame }, { ...s, start: frame }, ...stretches.slice(i + 1)];
}

/** Stretch `index` and the next made one, over any gap between them, with the first's label. */
export function mergeStretchWithNext(stretches: readonly TruthSegment[], index: number): TruthSegment[] {
  if (index < 0 || index + 1 >= stretches.length) return [...stretches];
  return [...stretches.slice(0, index), { ...stretches[index], end: stretches[index + 1].end }, ...stretches.slice(index + 2)];
}

/** Stretch `index` given `label` (a label with separators is cleaned when written, export-format.ts). */
export function relabelStretch(stretches: readonly TruthSegment[], index: number, label: string): TruthSegment[] {
  const name = label.trim();
  if (!stretches[index] || !name) return [...stretches];
  return stretches.map((s, i) => (i === index ? { ...s, label: name } : s));
}

/** The result's segments as a tier of one's own to start from: each segment its cluster's name. */
export function stretchesFromResult(segments: readonly Segment[], names: readonly string[]): TruthSegment[] {
  return segments.map((s) => ({ start: s.start, end: s.end, label: names[s.cluster] || `cluster ${s.cluster + 1}` }));
}

/** The tier notes are kept on: an annotation tier of its own, so that they show, undo, save and go to ELAN as one. */
export const NOTES_TIER = 'Notes';

/** The index of a take's Notes tier among its annotation tiers, or -1. */
export function notesTierIndex(annotations: readonly { name: string; source: string }[]): number {
  return annotations.findIndex((a) => a.name === NOTES_TIER && a.source === 'studio');
}

/** The stretches of a take's Notes tier (undefined when it has none). */
export function notesOf(
  annotations: readonly { name: string; source: string; segments: readonly TruthSegment[] }[],
): readonly TruthSegment[] | undefined {
  return annotations[notesTierIndex(annotations)]?.segments;
}

/** The note of a segment: the text of the notes stretch over exactly its frames ('' when none). */
export function noteOf(notes: readonly TruthSegment[] | undefined, segment: { start: number; end: number }): string {
  return notes?.find((n) => n.start === segment.start && n.end === segment.end)?.label ?? '';
}

/**
 * The notes with `text` over the segment's frames: what overlapped them replaced, '' (or spaces)
 * removing it; in frame order.
 */
export function withNote(notes: readonly TruthSegment[], segment: { start: number; end: number }, text: string): TruthSegment[] {
  const kept = notes.filter((n) => n.end <= segment.start || n.start >= segment.end);
  const note = text.trim();
  if (note) kept.push({ start: segment.start, end: segment.end, label: note });
  return kept.sort((a, b) => a.start - b.start);
}
