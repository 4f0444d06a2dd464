// The behaviour library (docs/library.md): the open takes segmented together into one vocabulary
// of behaviours, or learnt from their labels; renamed and joined for every take at once, with
// undo; saved as a file and loaded again, and applied to a take that was not in it.

import { libraryTakeIndex, namedFromLibrary, type LibraryState } from '../app/library';
import { currentEntry, type MotionEntry } from '../app/store';
import type { LibraryEdit, LibraryTakeRequest, Segment } from '../core/types';
import { downloadText } from '../views/downloads';
import type { SegmentationController } from './segmentation';
import { errorMessage, type Studio } from './studio';

const DEFAULT_NAME = 'behaviours.library.json';

/**
 * The finer cuts the library may cut a take's unknown segment at (library.h applyLibrary): the
 * segmentation's finer segments, unless the result was edited by hand, when the user's segments stand.
 */
function finerCuts(entry: MotionEntry): Segment[] {
  return entry.edited || !entry.result ? [] : entry.result.finer;
}

export class LibraryController {
  constructor(
    private readonly studio: Studio,
    private readonly segmentation: SegmentationController,
  ) {}

  /** Every open take segmented (those not yet, first), their clusters linked into one library. */
  async segmentTogether(): Promise<void> {
    const { store } = this.studio;
    if (store.state.motions.length < 1) return;
    for (const entry of store.state.motions) if (!entry.result) await this.segmentation.run(entry.motion.id);
    const entries = store.state.motions;
    if (entries.some((e) => !e.result)) return; // a run failed or was cancelled: its message says why
    await this.build(
      entries.map((e) => ({ motionId: e.motion.id, name: e.motion.name, segments: e.segments })),
      `${entries.length} takes segmented together`,
    );
  }

  /** A library of the open takes' labels: one behaviour per label name. */
  async fromLabels(): Promise<void> {
    const { store } = this.studio;
    const entries = store.state.motions.filter((e) => e.truth);
    if (entries.length === 0) {
      this.studio.addError('library: no open take has labels to learn behaviours from (load a labels CSV first)');
      return;
    }
    await this.build(
      entries.map((e) => ({ motionId: e.motion.id, name: e.motion.name, labelsCsv: e.truth!.csv, labelsName: e.truth!.name })),
      `the labels of ${entries.length} take${entries.length === 1 ? '' : 's'}`,
    );
  }

  /** Names the take shown with the library (a take it was not built from, or one edited since). */
  async applyToCurrent(): Promise<void> {
    const { store, client } = this.studio;
    const library = store.state.library;
    const entry = currentEntry(store.state);
    if (!library || !entry) return;
    if (!entry.result) await this.segmentation.run(entry.motion.id);
    const segmented = store.state.motions.find((m) => m.motion.id === entry.motion.id);
    if (!segmented?.result) return;
    const named = await client.applyLibrary(library.text, library.name, segmented.motion.id, segmented.segments, finerCuts(segmented));
    store.updateMotion(segmented.motion.id, (m) => ({ ...m, named: named.segments }));
    const unknown = named.segments.filter((s) => s.behaviour === null).length;
    store.set({
      status: `${segmented.motion.name} named by the library: ${named.segments.length} segments, ${unknown} unknown`,
    });
  }

  /** A library file dropped or picked: it replaces the one open (the open takes named again). */
  async load(text: string, name: string): Promise<void> {
    const summary = await this.studio.client.librarySummary(text, name);
    await this.show({ text, name, summary, undo: [], selected: null });
    this.studio.store.set({ status: `Library ${name}: ${summary.behaviours.length} behaviours from ${summary.takes.length} takes` });
  }

  save(): void {
    const library = this.studio.store.state.library;
    if (library) downloadText(library.text.endsWith('\n') ? library.text : library.text + '\n', library.name, 'application/json');
  }

  rename(behaviour: number, name: string): Promise<void> {
    return this.edit({ rename: { behaviour, name: name.trim() } });
  }

  join(keep: number, other: number): Promise<void> {
    return this.edit({ join: { keep, other } });
  }

  async undo(): Promise<void> {
    const library = this.studio.store.state.library;
    if (!library || library.undo.length === 0) return;
    const [text, ...rest] = library.undo;
    const summary = await this.studio.client.librarySummary(text, library.name);
    await this.show({ ...library, text, summary, undo: rest, selected: null });
  }

  select(behaviour: number | null): void {
    const library = this.studio.store.state.library;
    if (library) this.studio.store.set({ library: { ...library, selected: behaviour } });
  }

  private async build(takes: LibraryTakeRequest[], what: string): Promise<void> {
    const { store, client } = this.studio;
    store.set({ status: `Building the behaviour library from ${what}…` });
    try {
      const text = await client.buildLibrary(takes);
      const summary = await client.librarySummary(text, DEFAULT_NAME);
      await this.show({ text, name: store.state.library?.name ?? DEFAULT_NAME, summary, undo: [], selected: null });
      store.set({ status: `Behaviour library from ${what}: ${summary.behaviours.length} behaviours` });
    } catch (e) {
      this.studio.addError(errorMessage(e));
    }
  }

  private async edit(edit: LibraryEdit): Promise<void> {
    const { store, client } = this.studio;
    const library = store.state.library;
    if (!library) return;
    try {
      const text = await client.editLibrary(library.text, library.name, edit);
      const summary = await client.librarySummary(text, library.name);
      await this.show({ ...library, text, summary, undo: [library.text, ...library.undo], selected: library.selected });
    } catch (e) {
      this.studio.addError(errorMessage(e));
    }
  }

  /** The library shown, and every open take named by it: a take it holds as it holds it; a take named before, again. */
  private async show(library: LibraryState): Promise<void> {
    const { store, client } = this.studio;
    const named = new Map<number, MotionEntry['named']>();
    for (const entry of store.state.motions) {
      const take = libraryTakeIndex(library.summary, entry.motion.name);
      if (take >= 0) named.set(entry.motion.id, namedFromLibrary(library.text, library.summary, take));
      else if (entry.named && entry.result)
        named.set(
          entry.motion.id,
          (await client.applyLibrary(library.text, library.name, entry.motion.id, entry.segments, finerCuts(entry))).segments,
        );
      else named.set(entry.motion.id, null);
    }
    store.set({ library, motions: store.state.motions.map((m) => ({ ...m, named: named.get(m.motion.id) ?? null })) });
  }
}
