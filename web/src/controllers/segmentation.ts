// Segmentation runs (the paper's too, when asked for) and their scores against the truth.

import type { Segment, SegmentParams } from '../core/types';
import { emptyHistory } from '../app/edit-history';
import { pinMatchedNames } from '../app/segment-edit';
import { refined } from '../app/store';
import type { ParamsPanel } from '../views/params-panel';
import { errorMessage, isCancel, type Studio } from './studio';

export class SegmentationController {
  private readonly evaluations = new Map<number, number>(); // motion id -> latest scoring request
  private evaluateTimer = 0;

  constructor(
    private readonly studio: Studio,
    private readonly params: ParamsPanel,
  ) {}

  /** comparePaper: also run the paper as published (default: as ticked in the parameters). */
  async run(id: number, p: SegmentParams = this.params.read(), comparePaper = this.params.comparesWithPaper()): Promise<void> {
    const { store, client, statusEl } = this.studio;
    const entry = store.state.motions.find((m) => m.motion.id === id);
    if (!entry) return;
    const name = entry.motion.name;
    store.set({ busy: { task: `Segmenting ${name}`, stage: 'features', fraction: 0, cancellable: true }, status: `Segmenting ${name}…` });
    statusEl.dataset.state = 'running';
    try {
      const result = await client.segment(id, p, (progress) => {
        store.set({ busy: { task: `Segmenting ${name}`, stage: progress.stage, fraction: progress.fraction, cancellable: true } });
      });
      store.updateMotion(id, (m) => ({
        ...m,
        params: p,
        result,
        segments: result.segments.map((s) => ({ ...s })),
        names: [],
        shownNames: [],
        paper: null,
        scores: null,
        edited: false,
        history: emptyHistory(),
        // Named for the segments it had: a library names the new ones when built or applied again.
        named: null,
      }));
      const comparison = comparePaper && p.method !== 'paper' ? await this.runPaper(id, name, p, result) : '';
      store.set({ busy: null });
      await this.evaluate(id);
      this.studio.finishStatus();
      if (comparison) store.set({ status: store.state.status + comparison });
    } catch (e) {
      store.set({ busy: null });
      if (isCancel(e)) store.set({ status: `Cancelled; ${name} keeps its previous result` });
      else {
        this.studio.addError(errorMessage(e));
        store.set({ status: `Segmentation of ${name} failed` });
      }
      statusEl.dataset.state = isCancel(e) ? 'cancelled' : 'failed';
    }
  }

  /** The paper as published on the same take, for its tier; what to add to the status line. */
  private async runPaper(id: number, name: string, p: SegmentParams, result: object): Promise<string> {
    const { store, client } = this.studio;
    const task = `Segmenting ${name} as the paper published it`;
    store.set({ busy: { task, stage: 'features', fraction: 0, cancellable: true } });
    try {
      const paper = await client.segment(id, { ...p, method: 'paper' }, (progress) => {
        store.set({ busy: { task, stage: progress.stage, fraction: progress.fraction, cancellable: true } });
      });
      store.updateMotion(id, (m) => (m.result === result ? { ...m, paper: paper.segments } : m));
      return '';
    } catch (e) {
      if (!isCancel(e)) throw e;
      return ' (the paper’s run was cancelled)';
    }
  }

  /** Scores every stage against the truth; a newer request makes an older one's answer moot. */
  async evaluate(id: number): Promise<void> {
    const { store, client } = this.studio;
    const entry = store.state.motions.find((m) => m.motion.id === id);
    if (!entry?.truth || !entry.result) return;
    const ticket = (this.evaluations.get(id) ?? 0) + 1;
    this.evaluations.set(id, ticket);
    const { truth, motion } = entry;
    const score = (segments: Segment[]) => client.evaluate(segments, truth.csv, truth.name, motion.info.frames, motion.info.fps);
    try {
      const [final, initial, aca, paper] = await Promise.all([
        score(entry.segments),
        score(entry.result.initial.segments),
        refined(entry.result.params) ? score(entry.result.aca.segments) : undefined,
        entry.paper ? score(entry.paper) : undefined,
      ]);
      if (ticket !== this.evaluations.get(id)) return; // a newer edit is being scored
      store.updateMotion(id, (m) =>
        m.segments === entry.segments && m.truth === truth && m.paper === entry.paper
          ? {
              ...m,
              scores: { final, initial, aca, paper },
              shownNames: pinMatchedNames(
                m.shownNames,
                Math.max(0, ...m.segments.map((s) => s.cluster + 1)),
                final.cluster_to_label,
                final.labels,
              ),
            }
          : m,
      );
    } catch (e) {
      if (!isCancel(e)) this.studio.addError(errorMessage(e));
    }
  }

  /** Scores again shortly, once edits in a row have settled. */
  scheduleEvaluate(id: number): void {
    clearTimeout(this.evaluateTimer);
    this.evaluateTimer = window.setTimeout(() => void this.evaluate(id), 120);
  }
}
