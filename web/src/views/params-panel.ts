// The parameters form: every knob of the pipeline with its default and a one-line explanation,
// the Run button, and the progress bar with the stage name and Cancel while the worker runs.

import type { Progress, SegmentMethod, SegmentParams } from '../core/types';

type NumericKey = Exclude<keyof SegmentParams, 'method' | 'without'>;

interface Field {
  key: NumericKey;
  label: string;
  explain: string; // one line
  more: string; // the longer explanation, as a tooltip
  min: number;
  max: number;
  step: number;
  value: number; // default
}

/** Defaults are the paper's (K = 5, n_max = 60) or "automatic" where the engine chooses. */
export const PARAM_FIELDS: readonly Field[] = [
  { key: 'k', label: 'K neighbours', explain: 'Neighbours for the CFSFDP density (paper: 5).', more: 'CFSFDP density uses the K nearest frames; a larger K smooths the decision graph.', min: 1, max: 50, step: 1, value: 5 },
  { key: 'nmax', label: 'n_max', explain: 'Longest ACA segment, in reduced frames (paper: 60).', more: 'Behaviours longer than this are cut into several segments of the same cluster.', min: 2, max: 1000, step: 1, value: 60 },
  { key: 'downsample', label: 'Downsample', explain: 'Keep every n-th frame; 0 = chosen from the fps and length.', more: 'Timing reduction, step 1: keep every n-th frame before merging near-identical ones.', min: 0, max: 60, step: 1, value: 0 },
  { key: 'merge', label: 'Merge threshold', explain: 'Merge near-identical frames: −1 auto, 0 off.', more: 'Timing reduction, step 2: consecutive frames closer than this (feature units) become one reduced frame.', min: -1, max: 100, step: 0.01, value: -1 },
  { key: 'bandwidth', label: 'Kernel bandwidth', explain: 'Scales the kernel width; smaller = sharper.', more: 'Multiplies the data-driven Gaussian kernel sigma (Eq. 9); smaller values separate behaviours more sharply.', min: 0.05, max: 20, step: 0.05, value: 1 },
  { key: 'clusters', label: 'Clusters', explain: '0 = found by CFSFDP; a number forces k.', more: '0 lets CFSFDP choose k at the inflection point of the sorted weights; a number forces k clusters.', min: 0, max: 40, step: 1, value: 0 },
];

/** The pipelines to choose from: every addition of pipeline.h Additions, or none; the first is the default. */
export const METHODS: readonly { value: SegmentMethod; label: string; explain: string }[] = [
  { value: 'motionseg', label: 'motionseg', explain: 'The paper with motionseg’s additions (docs/pipeline.md).' },
  { value: 'paper', label: 'paper', explain: 'The paper alone, as published: CFSFDP on frame features, linear Eq. 7, ACA.' },
];

/**
 * motionseg's additions to the paper (pipeline.h Additions), by the names `without` takes, in
 * pipeline order. Each can be left out alone, to see on a take what it does.
 */
export const ADDITIONS: readonly { name: string; label: string }[] = [
  { name: 'context', label: 'CFSFDP on the ±1 s behaviour context' },
  { name: 'k-checks', label: 'Checks on k (largest weight gap, splits)' },
  { name: 'merges', label: 'Clusters that take turns merged' },
  { name: 'windows', label: 'Takes over a minute in linked windows' },
  { name: 'min-behaviour', label: 'Behaviours under 1.5 s absorbed' },
  { name: 'refinement', label: 'Cuts refined after ACA' },
  { name: 'splices', label: 'Splices (where the recording jumps) are cuts' },
];

export function defaultParams(): SegmentParams {
  return {
    method: METHODS[0].value,
    without: '',
    ...(Object.fromEntries(PARAM_FIELDS.map((f) => [f.key, f.value])) as SegmentParams),
  };
}

export interface ParamsCallbacks {
  run(params: SegmentParams): void;
  cancel(): void;
}

export class ParamsPanel {
  private inputs = new Map<NumericKey, HTMLInputElement>();
  private method: HTMLSelectElement;
  private compare: HTMLInputElement;
  private additions = new Map<string, HTMLInputElement>();

  constructor(
    private form: HTMLFormElement,
    container: HTMLElement,
    private progress: { box: HTMLElement; stage: HTMLElement; bar: HTMLProgressElement; cancel: HTMLButtonElement },
    private callbacks: ParamsCallbacks,
  ) {
    const methodLabel = document.createElement('label');
    methodLabel.htmlFor = 'param-method';
    methodLabel.textContent = 'Method';
    this.method = document.createElement('select');
    this.method.id = 'param-method';
    this.method.name = 'method';
    for (const m of METHODS) this.method.add(new Option(m.label, m.value));
    const methodExplain = document.createElement('p');
    methodExplain.className = 'explain';
    methodExplain.id = 'param-method-explain';
    const explainMethod = () => {
      methodExplain.textContent = methodExplain.title = METHODS.find((m) => m.value === this.method.value)!.explain;
    };
    explainMethod();
    this.method.addEventListener('change', explainMethod);
    this.method.setAttribute('aria-describedby', methodExplain.id);
    // Not a parameter: whether Run also segments the take as the paper published it, for a tier
    // that shows what motionseg's additions change.
    const compareLabel = document.createElement('label');
    compareLabel.className = 'compare';
    this.compare = document.createElement('input');
    this.compare.type = 'checkbox';
    this.compare.id = 'compare-paper';
    this.compare.dataset.testid = 'compare-paper';
    compareLabel.append(this.compare, ' Also run the paper as published (a Paper tier)');
    compareLabel.title = 'Run segments the take a second time with method paper and shows it under CFSFDP, scored too.';
    // The additions, each of which can be left out (the paper as published leaves out all).
    const additions = document.createElement('details');
    additions.className = 'additions';
    additions.dataset.testid = 'additions';
    const summary = document.createElement('summary');
    additions.append(summary);
    for (const a of ADDITIONS) {
      const label = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.checked = true;
      box.name = `addition-${a.name}`;
      box.dataset.addition = a.name;
      label.append(box, ` ${a.label}`);
      label.title = `Untick to run without it (--without ${a.name}).`;
      additions.append(label);
      this.additions.set(a.name, box);
    }
    const summarise = () => {
      const kept = [...this.additions.values()].filter((b) => b.checked).length;
      summary.textContent = this.method.value === 'paper'
        ? 'Additions: none (the paper as published)'
        : `Additions: ${kept === ADDITIONS.length ? 'all' : `${kept} of ${ADDITIONS.length}`}`;
    };
    additions.addEventListener('change', summarise);
    const toggleMethod = () => {
      const paper = this.method.value === 'paper';
      this.compare.disabled = paper;
      for (const box of this.additions.values()) box.disabled = paper;
      summarise();
    };
    toggleMethod();
    this.method.addEventListener('change', toggleMethod);
    container.append(methodLabel, this.method, methodExplain, additions, compareLabel);
    for (const field of PARAM_FIELDS) {
      const id = `param-${field.key}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = field.label;
      const input = document.createElement('input');
      input.type = 'number';
      input.id = id;
      input.name = field.key;
      input.min = String(field.min);
      input.max = String(field.max);
      input.step = String(field.step);
      input.value = String(field.value);
      input.required = true;
      const explain = document.createElement('p');
      explain.className = 'explain';
      explain.id = `${id}-explain`;
      explain.textContent = field.explain;
      explain.title = label.title = field.more;
      input.setAttribute('aria-describedby', explain.id);
      container.append(label, input, explain);
      this.inputs.set(field.key, input);
    }
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      if (!form.reportValidity()) return;
      this.callbacks.run(this.read());
    });
    progress.cancel.addEventListener('click', () => this.callbacks.cancel());
  }

  /** Whether Run should also segment with the paper as published (see the constructor). */
  comparesWithPaper(): boolean {
    return this.compare.checked && !this.compare.disabled;
  }

  read(): SegmentParams {
    const method = this.method.value as SegmentMethod;
    const without = method === 'paper' ? [] : ADDITIONS.filter((a) => !this.additions.get(a.name)!.checked).map((a) => a.name);
    const params: SegmentParams = { method, without: without.join(',') };
    for (const field of PARAM_FIELDS) {
      const value = Number(this.inputs.get(field.key)!.value);
      (params as Record<string, number>)[field.key] = Number.isFinite(value) ? value : field.value;
    }
    return params;
  }

  /** Shows the parameters a motion was (or will be) segmented with. */
  show(params: SegmentParams): void {
    this.method.value = METHODS.some((m) => m.value === params.method) ? params.method! : METHODS[0].value;
    const without = new Set((params.without ?? '').split(','));
    for (const [name, box] of this.additions) box.checked = !without.has(name);
    this.method.dispatchEvent(new Event('change'));
    for (const field of PARAM_FIELDS) {
      const value = params[field.key];
      this.inputs.get(field.key)!.value = String(typeof value === 'number' ? value : field.value);
    }
  }

  reset(): void {
    this.show(defaultParams());
  }

  /** Says under Clusters when the shown result was segmented in windows (a long take, pipeline.cpp kLongTakeSeconds). */
  showWindows(shown: { windows: number; seconds: number } | null): void {
    const explain = this.form.querySelector<HTMLElement>('#param-clusters-explain')!;
    const field = PARAM_FIELDS.find((f) => f.key === 'clusters')!;
    const windowed = shown !== null && shown.windows > 1;
    explain.textContent = windowed
      ? `${field.explain} This ${Math.round(shown.seconds)} s take was segmented in ${shown.windows} windows, their clusters then linked; a number here says into how many.`
      : field.explain;
    explain.classList.toggle('long-take', windowed);
  }

  /** Busy state: the stage and fraction of the running job, or null when idle. */
  setBusy(busy: { task: string; stage: string; fraction: number; cancellable: boolean } | null): void {
    const run = this.form.querySelector<HTMLButtonElement>('#run')!;
    run.disabled = busy !== null;
    this.progress.box.hidden = busy === null;
    if (!busy) return;
    this.progress.stage.textContent = busy.stage ? `${busy.task}: ${stageName(busy.stage)}` : busy.task;
    this.progress.bar.value = Math.min(1, Math.max(0, busy.fraction));
    this.progress.cancel.hidden = !busy.cancellable;
  }
}

/** Progress stage names as the pipeline reports them, spelled out for the user. */
export function stageName(stage: Progress['stage'] | string): string {
  switch (stage) {
    case 'features': return 'features (joint distances and velocities)';
    case 'cfsfdp': return 'initial segmentation (CFSFDP)';
    case 'aca': return 'refinement (ACA)';
    default: return stage;
  }
}
