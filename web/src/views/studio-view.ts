// The studio on screen: from the state to every view (the viewer, the timeline's tiers, the
// table, the plots, the scores, the status and the errors), redrawing only what changed.

import { slotColour } from '../app/colors';
import { count } from '../app/format';
import { formatTime } from '../app/playback';
import {
  clusterNames,
  currentEntry,
  entryColours,
  initialNames,
  paperNames,
  refined,
  tierStretches,
  truthCuts,
  truthTier,
  type AppState,
  type MotionEntry,
} from '../app/store';
import { libraryTier, type LibraryState } from '../app/library';
import { noteOf, notesOf, notesTierIndex, stretchIndexAt } from '../app/tier-edit';
import { gapsOf, segmentIndexAt } from '../app/timeline-model';
import type { LoadedMotion, SegmentationResult, TruthSegment } from '../core/types';
import { renderMetrics } from './metrics';
import type { LibraryPanel } from './library-panel';
import type { ParamsPanel } from './params-panel';
import type { TeachingPlots } from './plots';
import type { SegmentTable } from './segment-table';
import type { Tier, Timeline } from './timeline';
import type { SkeletonViewer } from './viewer';

export interface StudioViews {
  viewer: SkeletonViewer;
  timeline: Timeline;
  table: SegmentTable;
  params: ParamsPanel;
  plots: TeachingPlots;
  library: LibraryPanel;
}

const $ = <T extends HTMLElement = HTMLElement>(id: string): T => document.getElementById(id) as T;

export class StudioView {
  private shownEntry: MotionEntry | null = null;
  private shownTierChoice: { entry: MotionEntry | null; tier: AppState['editTier'] | null } = { entry: null, tier: null };
  private shownMotion: LoadedMotion | null = null;

  /** startClock: called when playing starts, to keep the playback clock running. */
  constructor(
    private readonly views: StudioViews,
    private readonly startClock: () => void,
  ) {}

  render(state: AppState, previous: AppState): void {
    const entry = currentEntry(state);
    if (state.motions !== previous.motions || state.currentId !== previous.currentId) this.renderMotionList(state);
    if (entry !== this.shownEntry) this.renderEntry(entry);
    this.renderFrame(state, previous);
    this.views.timeline.update(
      entry
        ? {
            frames: entry.motion.info.frames,
            fps: entry.motion.info.fps,
            view: state.view,
            tiers: tiers(entry, state.library, state.editTier),
            playhead: state.playback.frame,
            hoverFrame: state.hoverFrame,
            range: state.playback.range,
          }
        : { frames: 0, fps: 30, view: state.view, tiers: [], playhead: 0, hoverFrame: null, range: null },
    );
    if (entry !== this.shownTierChoice.entry || state.editTier !== this.shownTierChoice.tier) this.renderTierChoice(entry, state.editTier);
    if (
      state.editTier !== 'final' &&
      (state.playback.frame !== previous.playback.frame ||
        state.editTier !== previous.editTier ||
        entry !== previous.motions.find((m) => m.motion.id === state.currentId))
    )
      this.renderTierLabel(entry, state.editTier, state.playback.frame);
    if (state.library !== previous.library || state.motions !== previous.motions || state.currentId !== previous.currentId) {
      this.views.library.render(state.library, state.motions, state.currentId);
      renderLibraryLegend(entry, state.library);
    }
    if (state.hoverFrame !== previous.hoverFrame) this.views.plots.highlight(state.hoverFrame);
    if (state.busy !== previous.busy || state.currentId !== previous.currentId)
      this.views.params.setBusy(state.busy, state.currentId !== null);
    if (state.status !== previous.status) {
      $('status').textContent = state.status;
      $('status').title = state.status; // the whole line, when it is cut short
    }
    if (state.errors !== previous.errors) {
      $('error-list').replaceChildren(...state.errors.map((m) => Object.assign(document.createElement('li'), { textContent: m })));
      $('error').hidden = state.errors.length === 0;
    }
  }

  /** The Edit choice: the result, the truth and the take's own tiers; the label field for a labelled one. */
  private renderTierChoice(entry: MotionEntry | null, tier: AppState['editTier']): void {
    this.shownTierChoice = { entry, tier };
    const select = $<HTMLSelectElement>('edit-tier');
    const option = (value: string, text: string) =>
      Object.assign(document.createElement('option'), { value, textContent: text, selected: value === tier });
    select.replaceChildren(
      option('final', 'Result'),
      ...(entry?.truth ? [option('truth', 'Truth')] : []),
      ...(entry?.annotations ?? []).map((a, i) => option(`annotation-${i}`, a.name)),
    );
    if (select.value !== tier) select.value = 'final';
    $<HTMLButtonElement>('new-tier').disabled = !entry?.result;
    $('tier-label').hidden = select.value === 'final';
    // The Notes tier's own stretches are notes: they are not noted again.
    const notesTier = entry ? `annotation-${notesTierIndex(entry.annotations)}` : '';
    $('tier-note').hidden = select.value === 'final' || select.value === notesTier;
  }

  /** The label and the note of the stretch under the playhead on the tier being edited. */
  private renderTierLabel(entry: MotionEntry | null, tier: AppState['editTier'], frame: number): void {
    if (!entry) return;
    const stretches = tierStretches(entry, tier);
    const stretch = stretches?.[stretchIndexAt(stretches, frame)];
    const label = $<HTMLInputElement>('tier-label'),
      note = $<HTMLInputElement>('tier-note');
    if (document.activeElement !== label) label.value = stretch?.label ?? '';
    if (document.activeElement !== note) note.value = stretch ? noteOf(notesOf(entry.annotations), stretch) : '';
  }

  private renderMotionList(state: AppState): void {
    const select = $<HTMLSelectElement>('motion-select');
    select.replaceChildren(
      ...state.motions.map((m) => {
        const option = document.createElement('option');
        option.value = String(m.motion.id);
        // An AMC says which skeleton it was read with (it may be one kept from an earlier load).
        const skeleton = m.files.length === 2 ? ` + ${m.files[0]}` : '';
        option.textContent = `${m.motion.name}${skeleton} (${m.motion.info.frames} fr, ${m.motion.info.format})`;
        option.selected = m.motion.id === state.currentId;
        return option;
      }),
    );
    select.disabled = state.motions.length === 0;
    $('empty-hint').hidden = state.motions.length > 0;
    // Labels belong to a motion: without one, the picker is off (its label is the button).
    const labelsInput = $<HTMLInputElement>('labels-input');
    labelsInput.disabled = state.motions.length === 0;
    document.querySelector(`label[for="labels-input"]`)?.classList.toggle('disabled', labelsInput.disabled);
    $<HTMLButtonElement>('close-motion').disabled = !currentEntry(state);
  }

  /** What changes with the motion shown or its result: everything but the frame. */
  private renderEntry(entry: MotionEntry | null): void {
    const { viewer, table, plots, params } = this.views;
    if (entry?.motion !== this.shownMotion) {
      viewer.setMotion(entry?.motion ?? null);
      this.views.timeline.motionChanged();
      this.shownMotion = entry?.motion ?? null;
    }
    if (entry) {
      const colours = entryColours(entry);
      const notes = notesOf(entry.annotations);
      table.render({
        segments: entry.segments,
        names: clusterNames(entry),
        slots: colours.final,
        fps: entry.motion.info.fps,
        notes: entry.segments.map((s) => noteOf(notes, s)),
      });
      plots.setModel(
        entry.result
          ? {
              result: entry.result,
              segments: entry.segments,
              slots: colours.final,
              truthCuts: truthCuts(entry),
              truthK: entry.truth ? new Set(entry.truth.segments.map((t) => t.label)).size : undefined,
              names: clusterNames(entry),
            }
          : null,
      );
    } else {
      table.render(null);
      plots.setModel(null);
    }
    renderTierLegend(entry);
    renderMetrics($('metrics'), entry?.scores ?? null, entry?.truth?.name ?? null, Boolean(entry?.truth && entry.result));
    for (const id of ['export-json', 'export-csv', 'export-eaf', 'export-png', 'export-clips'])
      $<HTMLButtonElement>(id).disabled = !entry?.result;
    params.showTake(
      entry?.result
        ? {
            windows: entry.result.initial.windows.length,
            seconds: entry.result.frames / entry.result.fps,
            timeScale: entry.result.time_scale.seconds,
            calmChange: entry.result.time_scale.calm_change,
          }
        : null,
    );
    $<HTMLButtonElement>('undo-edits').disabled = !entry?.edited;
    for (const id of ['split', 'snap-cuts']) $<HTMLButtonElement>(id).disabled = !entry?.result;
    $<HTMLButtonElement>('undo').disabled = !entry?.result || entry.history.past.length === 0;
    $<HTMLButtonElement>('redo').disabled = !entry?.result || entry.history.future.length === 0;
    $('status').dataset.motion = entry?.motion.name ?? '';
    this.shownEntry = entry;
  }

  /** What changes with the frame and the transport. */
  private renderFrame(state: AppState, previous: AppState): void {
    const entry = currentEntry(state);
    const pb = state.playback;
    const frame = Math.floor(pb.frame);
    const counter = $('frame-counter'),
      badge = $('segment-badge');
    if (entry) {
      const frameCount = entry.motion.info.frames;
      this.views.viewer.setFrame(frame);
      const i = segmentIndexAt(entry.segments, frame);
      this.views.table.setCurrent(i);
      const seg = entry.segments[i];
      if (seg) {
        this.views.viewer.setBoneColour(slotColour(entryColours(entry).final[seg.cluster] ?? -1));
        badge.textContent = `#${i + 1} ${clusterNames(entry)[seg.cluster] ?? ''}`;
      } else badge.textContent = '';
      counter.textContent = `frame ${frame} / ${frameCount - 1} · ${formatTime(frame, entry.motion.info.fps)} / ${formatTime(frameCount, entry.motion.info.fps)}`;
    } else {
      counter.textContent = 'frame – / –';
      badge.textContent = '';
    }
    if (pb.playing !== previous.playback.playing || pb.rate !== previous.playback.rate) {
      const play = $('play');
      play.textContent = pb.playing ? '❚❚' : '▶';
      play.setAttribute('aria-label', pb.playing ? 'Pause' : 'Play');
      $<HTMLInputElement>('speed').value = String(Math.abs(pb.rate));
      $('speed-value').textContent = `${pb.rate < 0 ? '−' : ''}${Math.abs(pb.rate).toFixed(1)}×`;
      if (pb.playing) this.startClock();
    }
    if (pb.range !== previous.playback.range || pb.loop !== previous.playback.loop) {
      $<HTMLInputElement>('loop').checked = pb.loop;
      $('loop-range').textContent = pb.range ? `range ${pb.range.start}–${pb.range.end - 1}` : 'whole motion';
      $('clear-range').hidden = !pb.range;
    }
  }
}

/** The timeline's tiers: the result, CFSFDP's, the paper's, the truth and the library's names, as far as there are. */
function tiers(entry: MotionEntry, library: LibraryState | null, editTier: AppState['editTier']): Tier[] {
  const colours = entryColours(entry);
  // The tier edits go to: the one chosen, when the take has it; else the result.
  const edited = tierStretches(entry, editTier) ? editTier : 'final';
  const out: Tier[] = [
    {
      id: 'final',
      title: entry.edited ? 'Result*' : 'Result',
      segments: entry.segments,
      slots: colours.final,
      names: clusterNames(entry),
      editable: edited === 'final' && Boolean(entry.result),
      // Where each cut came from, until the user moves cuts themselves (without the
      // refinement nothing moved).
      acaSegments: entry.edited || !entry.result || !refined(entry.result.params) ? undefined : entry.result.aca.segments,
      scores: entry.scores?.final ?? null,
    },
  ];
  if (entry.result) {
    out.push({
      id: 'initial',
      title: 'CFSFDP',
      segments: entry.result.initial.segments,
      slots: colours.initial,
      names: initialNames(entry),
      windowStarts: entry.result.initial.windows,
    });
  }
  if (entry.paper) {
    out.push({
      id: 'paper',
      title: 'Paper',
      segments: entry.paper,
      slots: colours.paper,
      names: paperNames(entry),
      scores: entry.scores?.paper ?? null,
    });
  }
  if (entry.truth) {
    out.push({
      id: 'truth',
      title: 'Truth',
      segments: truthTier(entry),
      slots: colours.truth,
      names: entry.scores?.final.labels ?? [...new Set(entry.truth.segments.map((t) => t.label))],
      scores: entry.scores?.final ?? null,
      editable: edited === 'truth',
    });
  }
  // The behaviour library's names for this take: the same colour and name in every take.
  if (library && entry.named) out.push({ id: 'library', title: 'Library', slots: [], ...libraryTier(entry.named, library.summary) });
  // The annotation tiers an ELAN file brought, under the truth: one colour per label.
  entry.annotations.forEach((a, i) => {
    const labels = [...new Set(a.segments.map((s) => s.label))];
    const index = new Map(labels.map((l, k) => [l, k]));
    out.push({
      id: `annotation-${i}`,
      title: a.name,
      segments: a.segments.map((s) => ({ start: s.start, end: s.end, cluster: index.get(s.label)! })),
      slots: labels.map((_, k) => k),
      names: labels,
      editable: edited === `annotation-${i}`,
    });
  });
  return out;
}

/** Why the initial tier can have fewer clusters than the decision graph has centres. */
function fewerThanCentres(result: SegmentationResult): string {
  const centres = result.teaching.centers.length;
  const clusters = new Set(result.initial.segments.map((s) => s.cluster)).size;
  if (clusters >= centres) return '';
  return ` (from ${centres} centres: clusters that take turns or mirror each other are merged)`;
}

/** "name, N segments, L labels", and the unlabelled frames when the annotation leaves gaps. */
function truthSummary(truth: readonly TruthSegment[], frames: number, name: string): string {
  const unlabelled = gapsOf(truth, frames).reduce((n, g) => n + g.end - g.start, 0);
  const gaps = unlabelled ? `, ${count(unlabelled, 'frame')} unlabelled (left out of the scores)` : '';
  return `${name}, ${count(truth.length, 'segment')}, ${count(new Set(truth.map((t) => t.label)).size, 'label')}${gaps}`;
}

/** The tiers in words: the canvas is not readable by screen readers (or tests). */
function renderTierLegend(entry: MotionEntry | null): void {
  const line = (id: string, title: string, text: string | null) => {
    const li = $(id);
    li.replaceChildren();
    if (text === null) return;
    const b = document.createElement('b');
    b.textContent = `${title}: `;
    li.append(b, text);
  };
  const tally = (segments: readonly { cluster: number }[]) =>
    `${count(segments.length, 'segment')}, ${count(new Set(segments.map((s) => s.cluster)).size, 'cluster')}`;
  line(
    'tier-final',
    entry?.edited ? 'Result (edited)' : 'Result',
    entry?.result ? tally(entry.segments) : entry ? 'not segmented yet' : null,
  );
  line('tier-initial', 'CFSFDP initial', entry?.result ? tally(entry.result.initial.segments) + fewerThanCentres(entry.result) : null);
  line('tier-paper', 'Paper as published', entry?.paper ? tally(entry.paper) : null);
  line('tier-truth', 'Truth', entry?.truth ? truthSummary(entry.truth.segments, entry.motion.info.frames, entry.truth.name) : null);
  const annotations = entry?.annotations ?? [];
  line(
    'tier-annotations',
    'ELAN tiers',
    annotations.length
      ? `${annotations.map((a) => `${a.name} (${count(a.segments.length, 'annotation')})`).join(', ')}, from ${annotations[0].source}`
      : null,
  );
}

/** The library tier in words: what the take's segments are named. */
function renderLibraryLegend(entry: MotionEntry | null, library: LibraryState | null): void {
  const li = $('tier-library');
  li.replaceChildren();
  if (!entry?.named || !library) return;
  const b = document.createElement('b');
  b.textContent = 'Library: ';
  const unknown = entry.named.filter((s) => s.behaviour === null).length;
  const names = [...new Set(entry.named.filter((s) => s.behaviour !== null).map((s) => s.label))];
  li.append(b, `${count(entry.named.length, 'segment')} named ${names.join(', ') || 'nothing'}${unknown ? `; ${unknown} unknown` : ''}`);
}
