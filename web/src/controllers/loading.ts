// Opening motions (files, drops, the built-in sample), their labels, and which motion is shown.

import { kindByName, type FileKinds, type LoadedMotion } from '../core/types';
import { eafLeftOut, readEaf, tierToFrames, truthTierOf } from '../app/eaf';
import { parseSegmentsJson, truthToCsv } from '../app/export-format';
import { count } from '../app/format';
import { emptyHistory } from '../app/edit-history';
import { pairByContent, planLoad } from '../app/file-plan';
import { fullView } from '../app/timeline-model';
import type { AnnotationTier, MotionEntry } from '../app/store';
import { readBytes, readText } from '../views/file-loading';
import type { ParamsPanel } from '../views/params-panel';
import type { SegmentationController } from './segmentation';
import { errorMessage, isCancel, type Studio } from './studio';

export class LoadingController {
  private rememberedSkeleton: File | null = null;
  /** Opens a project file (the session controller's, set once it exists). */
  openProject: ((file: File) => Promise<void>) | null = null;

  constructor(
    private readonly studio: Studio,
    private readonly params: ParamsPanel,
    private readonly segmentation: SegmentationController,
    private readonly kinds: FileKinds,
  ) {}

  /** A loaded motion joins the list (not shown yet); sources: its files, in the order of `files`. */
  add(motion: LoadedMotion, files: string[], sources: readonly Blob[]): void {
    const entry: MotionEntry = {
      motion,
      files,
      sources,
      params: this.params.read(),
      result: null,
      segments: [], // until the first segmentation finishes
      names: [],
      shownNames: [],
      truth: null,
      annotations: [],
      paper: null,
      scores: null,
      edited: false,
      history: emptyHistory(),
    };
    this.studio.store.set({ motions: [...this.studio.store.state.motions, entry] });
  }

  select(id: number | null): void {
    const { store } = this.studio;
    const entry = store.state.motions.find((m) => m.motion.id === id) ?? null;
    store.set({
      currentId: entry ? id : null,
      playback: { ...store.state.playback, frame: 0, playing: false, range: null },
      view: fullView(entry?.motion.info.frames ?? 1),
      hoverFrame: null,
    });
    if (entry) this.params.show(entry.params);
  }

  async close(): Promise<void> {
    const { store, client } = this.studio;
    const id = store.state.currentId;
    if (id === null) return;
    const rest = store.state.motions.filter((m) => m.motion.id !== id);
    store.set({ motions: rest });
    this.select(rest.length ? rest[rest.length - 1].motion.id : null);
    this.studio.finishStatus();
    try {
      await client.releaseMotion(id);
    } catch (e) {
      if (!isCancel(e)) this.studio.addError(errorMessage(e));
    }
  }

  async loadLabels(file: File, id: number): Promise<void> {
    const { store, client } = this.studio;
    const text = await readText(file);
    const entry = store.state.motions.find((m) => m.motion.id === id);
    if (!entry) return;
    // All or nothing: the engine checks the rows and that they end where the motion does before
    // anything changes, so a refused file leaves the previous truth and its scores as they were.
    let csv = text;
    let left = '';
    let annotations: AnnotationTier[] | null = null; // null: the motion's are kept
    let tierName: string | undefined;
    if (/\.json$/i.test(file.name)) csv = truthToCsv(parseSegmentsJson(text, file.name));
    else if (/\.eaf$/i.test(file.name)) {
      // ELAN: a time-aligned tier becomes the truth (Truth, else the fullest); the rest is named.
      const doc = readEaf(text, file.name);
      const tier = truthTierOf(doc);
      if (!tier) throw new Error(`${file.name}:0: no tier has a time-aligned annotation to take as labels`);
      const frames = entry.motion.info.frames;
      tierName = tier.id;
      csv = truthToCsv(tierToFrames(tier, entry.motion.info.fps));
      // Its other time-aligned tiers become tiers of their own (what lies past the take cut off).
      annotations = doc.tiers
        .filter((t) => t !== tier && t.annotations.length > 0)
        .map((t) => ({
          name: t.id,
          source: file.name,
          segments: tierToFrames(t, entry.motion.info.fps)
            .map((s) => ({ ...s, end: Math.min(s.end, frames) }))
            .filter((s) => s.end > s.start),
        }))
        .filter((a) => a.segments.length > 0);
      const out = eafLeftOut(doc, tier, true);
      const unaligned = doc.unalignedSlots
        ? `; ${count(doc.unalignedSlots, 'time slot')} without a time placed between their neighbours`
        : '';
      const shown = annotations.length
        ? `; ${count(annotations.length, 'other tier')} shown under it (${annotations.map((a) => `“${a.name}”`).join(', ')})`
        : '';
      left = `${file.name}: tier “${tier.id}” (${count(tier.annotations.length, 'annotation')}) is the truth${shown}${unaligned}.${out ? ` Not shown: ${out}.` : ''}`;
    }
    const segments = await client.parseLabels(csv, file.name, { frames: entry.motion.info.frames, motion: entry.motion.name });
    store.updateMotion(id, (m) => ({
      ...m,
      truth: { name: file.name, csv, segments, ...(tierName !== undefined ? { tier: tierName } : {}) },
      scores: null,
      shownNames: [],
      annotations: annotations ?? m.annotations,
    }));
    if (left) this.studio.notify(left);
    await this.segmentation.evaluate(id);
  }

  /** Labels picked for the motion shown. */
  async openLabels(files: File[]): Promise<void> {
    const id = this.studio.store.state.currentId;
    this.studio.showErrors([]);
    if (id === null) return this.studio.addError(`${files[0].name}: open a motion before its labels`);
    try {
      await this.loadLabels(files[0], id);
    } catch (e) {
      if (!isCancel(e)) this.studio.addError(errorMessage(e));
    }
  }

  /** Files picked or dropped: motions (an ASF with its AMC files, BVH), then labels, then segmenting. */
  /**
   * When several skeletons are dropped, what each AMC's own text says of its skeleton (file-plan.ts
   * pairByContent): the ASFs read whole (a few kilobytes), each AMC's first 64 KB.
   */
  private async contentPairing(files: File[]): Promise<(amc: File) => { asf: File; why: string } | null> {
    const kindOf = (f: File) => kindByName(this.kinds, f.name);
    const asfs = files.filter((f) => kindOf(f) === 'asf');
    if (asfs.length < 2) return () => null;
    const skeletons = await Promise.all(asfs.map(async (file) => ({ file, text: await file.text() })));
    const heads = new Map<File, string>();
    for (const f of files) if (kindOf(f) === 'amc') heads.set(f, await f.slice(0, 65536).text());
    return (amc) => pairByContent(heads.get(amc) ?? '', skeletons);
  }

  async openFiles(files: File[]): Promise<void> {
    const { store, client, statusEl } = this.studio;
    const plan = planLoad(files, this.kinds, this.rememberedSkeleton, await this.contentPairing(files));
    this.studio.showErrors(plan.errors);
    this.rememberedSkeleton = plan.skeleton;
    for (const project of plan.projects) {
      try {
        if (this.openProject) await this.openProject(project);
      } catch (e) {
        store.set({ busy: null });
        if (!isCancel(e)) this.studio.addError(errorMessage(e));
      }
    }
    if (plan.projects.length && !plan.motions.length && !plan.labels.length) return;
    const loaded: (number | null)[] = [];
    for (const m of plan.motions) {
      try {
        store.set({ busy: { task: `Loading ${m.name}`, stage: '', fraction: 0, cancellable: false }, status: `Loading ${m.name}…` });
        statusEl.dataset.state = 'loading';
        // Bytes, not text: clips in the take's own format are cut from them as they are.
        if (m.warning) this.studio.addError(m.warning);
        const data = await Promise.all(m.files.map(readBytes));
        // The session keeps the bytes as read (a File may stand for a path, whose file can go),
        // copied before the engine is handed them.
        const sources = data.map((d) => new Blob([d as Uint8Array<ArrayBuffer>]));
        const motion = await client.loadMotion(m.files.map((f, i) => ({ name: f.name, data: data[i] })));
        this.add(
          motion,
          m.files.map((f) => f.name),
          sources,
        );
        loaded.push(motion.id);
      } catch (e) {
        loaded.push(null);
        if (!isCancel(e)) this.studio.addError(errorMessage(e));
      }
    }
    store.set({ busy: null });
    const first = loaded.find((id): id is number => id !== null);
    if (first !== undefined) this.select(first);
    // Skeletons paired by content, not by name: said, so that a wrong guess is seen.
    const pairings = plan.motions.filter((m, i) => m.pairing && loaded[i] !== null).map((m) => m.pairing);
    if (pairings.length) this.studio.notify(pairings.join('; '));
    // Labels dropped with motions go to the motion of their own name or to none (file-plan.ts);
    // those whose motions were not loaded are said in one line, not one per file.
    const unloaded: typeof plan.labels = [];
    for (const l of plan.labels) {
      if (l.refused) {
        if (l.refused.unloaded) unloaded.push(l);
        else this.studio.addError(l.refused.message);
        continue;
      }
      const target = l.motion === null ? store.state.currentId : (loaded[l.motion] ?? null);
      if (target === null) {
        this.studio.addError(
          l.motion === null
            ? `${l.file.name}: no motion to apply these labels to; open a motion first`
            : `${l.file.name}: not applied: its motion ${plan.motions[l.motion].name} could not be loaded`,
        );
        continue;
      }
      try {
        await this.loadLabels(l.file, target);
      } catch (e) {
        if (!isCancel(e)) this.studio.addError(errorMessage(e));
      }
    }
    if (unloaded.length === 1) this.studio.addError(unloaded[0].refused!.message);
    else if (unloaded.length > 1)
      this.studio.addError(
        `${unloaded.length} labels files not applied, as their motions were not loaded: ${unloaded.map((l) => l.file.name).join(', ')}`,
      );
    for (const id of loaded) if (id !== null) await this.segmentation.run(id);
    if (first === undefined) {
      this.studio.finishStatus();
      // A skeleton on its own is kept for the AMC files that follow; say so instead of doing nothing.
      if (plan.motions.length === 0 && plan.labels.length === 0 && plan.errors.length === 0 && plan.skeleton) {
        store.set({ status: `Skeleton ${plan.skeleton.name} kept: now open its .amc motions` });
      }
    }
  }

  async loadSample(): Promise<void> {
    const { store, client } = this.studio;
    store.set({ busy: { task: 'Loading the sample', stage: '', fraction: 0, cancellable: false }, status: 'Loading the sample…' });
    try {
      const sample = await client.synth(1);
      const motion = await client.loadMotion([{ name: 'sample.bvh', data: sample.bvh }]);
      this.add(motion, ['sample.bvh'], [new Blob([sample.bvh], { type: 'text/plain' })]);
      store.updateMotion(motion.id, (m) => ({ ...m, builtIn: true }));
      this.select(motion.id);
      const segments = await client.parseLabels(sample.labels, 'sample-labels.csv');
      store.updateMotion(motion.id, (m) => ({ ...m, truth: { name: 'sample-labels.csv', csv: sample.labels, segments } }));
      store.set({ busy: null });
      await this.segmentation.run(motion.id);
    } catch (e) {
      store.set({ busy: null, status: 'The sample could not be loaded' });
      if (!isCancel(e)) this.studio.addError(errorMessage(e));
    }
  }
}
