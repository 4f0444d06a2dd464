// The behaviour library in the studio (docs/library.md): one vocabulary of behaviours over the
// open takes. The library itself is the core's (its file's text, built and edited by the
// engine); what is here only reads that text and lays it out. Pure: no DOM, tested in Node.

import type { LibrarySummary, NamedSegment, Segment } from '../core/types';

export interface LibraryState {
  /** The library file's text (the engine's, after the last build, load or edit). */
  text: string;
  /** Shown in messages and used as the download's name. */
  name: string;
  summary: LibrarySummary;
  /** Texts before each edit, the last one first undone. */
  undo: string[];
  /** The behaviour whose segments are listed (its id), if any. */
  selected: number | null;
}

/** The segments a library file holds: per take, its stretches and their behaviour. */
interface LibraryFileSegments {
  segments: { take: number; start: number; end: number; behaviour: number }[];
}

/** The take of the library that is `name` (as built: the motion's name), or -1. */
export function libraryTakeIndex(summary: LibrarySummary, name: string): number {
  return summary.takes.findIndex((t) => t.name === name);
}

/** A take of the library as named segments: its stretches in order, neighbours of one behaviour joined. */
export function namedFromLibrary(text: string, summary: LibrarySummary, take: number): NamedSegment[] {
  const file = JSON.parse(text) as LibraryFileSegments;
  const out: NamedSegment[] = [];
  for (const s of file.segments.filter((x) => x.take === take).sort((a, b) => a.start - b.start)) {
    const last = out[out.length - 1];
    if (last && last.behaviour === s.behaviour && last.end === s.start) {
      last.end = s.end;
      continue;
    }
    out.push({
      start: s.start,
      end: s.end,
      behaviour: s.behaviour,
      label: summary.behaviours[s.behaviour]?.label ?? '',
      nearest: s.behaviour,
      distance: null,
      ratio: null,
    });
  }
  return out;
}

/** The grey of what no behaviour is near enough to (colors.ts slotColour(-1)). */
export const UNKNOWN_COLOUR = '#b0b0b0';

/**
 * A named take as a timeline tier: cluster = behaviour (unknown: one cluster after them), each
 * in the library's own colour, so that a behaviour looks the same in every take.
 */
export function libraryTier(
  named: readonly NamedSegment[],
  summary: LibrarySummary,
): { segments: Segment[]; colours: string[]; names: string[] } {
  const unknown = summary.behaviours.length;
  return {
    segments: named.map((n) => ({ start: n.start, end: n.end, cluster: n.behaviour ?? unknown })),
    colours: [...summary.behaviours.map((b) => b.colour), UNKNOWN_COLOUR],
    names: [...summary.behaviours.map((b) => b.label), 'unknown'],
  };
}

/** Every stretch of behaviour `behaviour` in the named takes, take by take, for its list. */
export function segmentsOfBehaviour(
  takes: readonly { motionId: number; name: string; fps: number; named: readonly NamedSegment[] | null }[],
  behaviour: number,
): { motionId: number; name: string; start: number; end: number; seconds: number }[] {
  const rows = [];
  for (const take of takes)
    for (const s of take.named ?? [])
      if (s.behaviour === behaviour)
        rows.push({ motionId: take.motionId, name: take.name, start: s.start, end: s.end, seconds: (s.end - s.start) / take.fps });
  return rows;
}
