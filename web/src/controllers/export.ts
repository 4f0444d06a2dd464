// Saving what the studio made: the segments as JSON or CSV, the timeline as PNG, the clips.

import {
  clipRanges,
  clipsKind,
  exportFileName,
  segmentCommand,
  segmentsToCsv,
  segmentsToJson,
  type SegmentExport,
} from '../app/export-format';
import { compactClusters } from '../app/segment-edit';
import { noteOf, notesOf } from '../app/tier-edit';
import { writeEaf } from '../app/eaf';
import { clusterNames, currentEntry, paperNames, type MotionEntry } from '../app/store';
import { downloadBlob, downloadText } from '../views/downloads';
import type { ParamsPanel } from '../views/params-panel';
import type { Timeline } from '../views/timeline';
import { element, type Studio } from './studio';

export class ExportController {
  constructor(
    private readonly studio: Studio,
    private readonly timeline: Timeline,
    private readonly params: ParamsPanel,
  ) {}

  /** The clip options ticked in the export bar. */
  private clipOptions(): { inPlace: boolean; keepFormat: boolean } {
    return {
      inPlace: element<HTMLInputElement>('clips-in-place').checked,
      keepFormat: element<HTMLInputElement>('clips-keep-format').checked,
    };
  }

  /** The shown result as the exports write it; null without one. */
  private document(): { entry: MotionEntry; doc: SegmentExport } | null {
    const entry = currentEntry(this.studio.store.state);
    if (!entry?.result) return null;
    // Cluster ids are renumbered 0..k-1 so the file has no gaps left by merges.
    const compact = compactClusters(entry.segments, clusterNames(entry));
    const notes = notesOf(entry.annotations);
    const doc: SegmentExport = {
      motion: entry.motion.name,
      frames: entry.motion.info.frames,
      fps: entry.motion.info.fps,
      segments: compact.segments,
      names: compact.names,
      notes: entry.segments.map((s) => noteOf(notes, s)),
      madeBy: {
        command: segmentCommand(entry.files, entry.params, this.params.defaults(), entry.truth?.name),
        ...(entry.paper
          ? { paperCommand: segmentCommand(entry.files, { ...entry.params, method: 'paper' }, this.params.defaults(), entry.truth?.name) }
          : {}),
        params: entry.result.params,
        edited: entry.edited,
      },
      // In pipeline order; a stage not run (aca without the refinement, paper without the comparison) is left out.
      ...(entry.truth && entry.scores
        ? {
            scores: {
              truth: entry.truth.name,
              stages: { initial: entry.scores.initial, aca: entry.scores.aca, final: entry.scores.final, paper: entry.scores.paper },
            },
          }
        : {}),
    };
    return { entry, doc };
  }

  json(): void {
    const x = this.document();
    if (x) downloadText(segmentsToJson(x.doc), exportFileName(x.entry.motion.name, '-segments.json'), 'application/json');
  }

  csv(): void {
    const x = this.document();
    if (x) downloadText(segmentsToCsv(x.doc), exportFileName(x.entry.motion.name, '-segments.csv'), 'text/csv');
  }

  /** ELAN's .eaf: the result, the paper's when it ran, and the truth, each a time-aligned tier. */
  eaf(): void {
    const x = this.document();
    if (!x) return;
    const { entry, doc } = x;
    const labelled = (segments: readonly { start: number; end: number; cluster: number }[], names: readonly string[], prefix: string) =>
      segments.map((s) => ({ start: s.start, end: s.end, label: names[s.cluster] || `${prefix} ${s.cluster + 1}` }));
    const tiers = [{ id: 'Result', segments: labelled(doc.segments, doc.names, 'cluster') }];
    if (entry.paper) tiers.push({ id: 'Paper', segments: labelled(entry.paper, paperNames(entry), 'paper') });
    if (entry.truth) tiers.push({ id: entry.truth.tier ?? 'Truth', segments: entry.truth.segments.map((t) => ({ ...t })) });
    // The ELAN tiers read with the truth go back out as they came (their names, their labels).
    for (const a of entry.annotations) tiers.push({ id: a.name, segments: a.segments.map((s) => ({ ...s })) });
    const text = writeEaf({ motion: entry.motion.name, fps: entry.motion.info.fps, frames: entry.motion.info.frames, tiers });
    downloadText(text, exportFileName(entry.motion.name, '-segments.eaf'), 'application/xml');
  }

  async png(): Promise<void> {
    const entry = currentEntry(this.studio.store.state);
    const blob = await this.timeline.toPng();
    if (entry && blob) downloadBlob(blob, exportFileName(entry.motion.name, '-timeline.png'));
  }

  /**
   * Clips: the engine cuts the take it holds and names the files as `motionseg clips` does, and
   * zips them with the segments CSV (the index of what came from where); `only`: that segment's
   * clip alone.
   */
  async clips(only?: number): Promise<void> {
    const { store, client } = this.studio;
    const x = this.document();
    if (!x) return;
    const name = x.entry.motion.name;
    const options = this.clipOptions();
    store.set({ status: only === undefined ? `Writing the clips of ${name}…` : `Writing clip ${only + 1} of ${name}…` });
    const ranges = clipRanges(x.doc);
    try {
      if (only !== undefined) {
        const [file] = await client.clips(x.entry.motion.id, ranges, options, only);
        downloadBlob(new Blob([file.data as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }), file.name);
      } else {
        const index = { name: exportFileName(name, '-segments.csv'), text: segmentsToCsv(x.doc) };
        const zip = await client.clipsZip(x.entry.motion.id, ranges, options, [index]);
        const kind = clipsKind(x.entry.motion.info.format, options);
        downloadBlob(new Blob([zip], { type: 'application/zip' }), exportFileName(name, `-clips-${kind}.zip`));
      }
    } catch (e) {
      store.set({ status: `The clips of ${name} could not be written` });
      throw e;
    }
    const count = only === undefined ? ranges.length : 1;
    const how = [options.inPlace && 'in place', options.keepFormat && 'in its own format'].filter(Boolean).join(', ');
    store.set({ status: `${count} clip${count === 1 ? '' : 's'} of ${name} saved${how ? ` (${how})` : ''}` });
  }
}
