// The parameters form: every knob of the pipeline the core marks for the studio, with its
// default and a one-line explanation (the core's parameter table, parameters.h), the Run
// button, and the progress bar with the stage name and Cancel while the worker runs.

import type { ParameterInfo, ParameterTable, Progress, SegmentMethod, SegmentParams } from '../core/types';

/** The parameters as the core sets them by default: the method first, no addition left out. */
export function defaultParams(table: ParameterTable): SegmentParams {
  return {
    method: table.methods[0].name,
    without: '',
    ...Object.fromEntries(table.parameters.map((p) => [p.name, p.default])),
  };
}

export interface ParamsCallbacks {
  run(params: SegmentParams): void;
  cancel(): void;
}

export class ParamsPanel {
  private inputs = new Map<string, HTMLInputElement>();
  private readonly fields: readonly ParameterInfo[];
  private method: HTMLSelectElement;
  private compare: HTMLInputElement;
  private additions = new Map<string, HTMLInputElement>();

  constructor(
    private form: HTMLFormElement,
    container: HTMLElement,
    private progress: { box: HTMLElement; stage: HTMLElement; bar: HTMLProgressElement; cancel: HTMLButtonElement },
    private callbacks: ParamsCallbacks,
    private readonly table: ParameterTable,
  ) {
    this.fields = table.parameters.filter((p) => p.studio);
    const methodLabel = document.createElement('label');
    methodLabel.htmlFor = 'param-method';
    methodLabel.textContent = 'Method';
    this.method = document.createElement('select');
    this.method.id = 'param-method';
    this.method.name = 'method';
    for (const m of table.methods) this.method.add(new Option(m.label, m.name));
    const methodExplain = document.createElement('p');
    methodExplain.className = 'explain';
    methodExplain.id = 'param-method-explain';
    const explainMethod = () => {
      methodExplain.textContent = methodExplain.title = table.methods.find((m) => m.name === this.method.value)!.help;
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
    for (const a of table.additions) {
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
      summary.textContent =
        this.method.value === 'paper'
          ? 'Additions: none (the paper as published)'
          : `Additions: ${kept === table.additions.length ? 'all' : `${kept} of ${table.additions.length}`}`;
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
    // Clusters first, beside the scores it changes; the other knobs fold away under "More".
    const more = document.createElement('details');
    more.className = 'more-params';
    more.dataset.testid = 'more-params';
    const moreFields = document.createElement('div');
    moreFields.className = 'param-fields';
    const rest = this.fields.filter((f) => f.name !== 'clusters');
    more.append(Object.assign(document.createElement('summary'), { textContent: `More parameters (${rest.length})` }), moreFields);
    for (const field of this.fields.filter((f) => f.name === 'clusters')) this.addField(field, container);
    container.append(methodLabel, this.method, methodExplain, additions, compareLabel, more);
    for (const field of rest) this.addField(field, moreFields);
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      if (!form.reportValidity()) return;
      this.callbacks.run(this.read());
    });
    progress.cancel.addEventListener('click', () => this.callbacks.cancel());
  }

  /** A number field with its label and one-line explanation (the core's help; its detail on hover). */
  private addField(field: ParameterInfo, into: HTMLElement): void {
    const id = `param-${field.name}`;
    const label = document.createElement('label');
    label.htmlFor = id;
    label.textContent = field.label;
    const input = document.createElement('input');
    input.type = 'number';
    input.id = id;
    input.name = field.name;
    if (field.min !== null) input.min = String(field.min_exclusive ? field.min + field.step : field.min);
    if (field.max !== null) input.max = String(field.max);
    input.step = String(field.step);
    input.value = String(field.default);
    input.required = true;
    const explain = document.createElement('p');
    explain.className = 'explain';
    explain.id = `${id}-explain`;
    explain.textContent = field.help;
    explain.title = label.title = field.detail;
    input.setAttribute('aria-describedby', explain.id);
    // A folded field the browser must point at opens its fold (else it cannot be focused).
    input.addEventListener('invalid', () => input.closest('details')?.setAttribute('open', ''));
    into.append(label, input, explain);
    this.inputs.set(field.name, input);
  }

  /** Whether Run should also segment with the paper as published (see the constructor). */
  comparesWithPaper(): boolean {
    return this.compare.checked && !this.compare.disabled;
  }

  read(): SegmentParams {
    const method = this.method.value as SegmentMethod;
    const without = method === 'paper' ? [] : this.table.additions.filter((a) => !this.additions.get(a.name)!.checked).map((a) => a.name);
    const params: SegmentParams = { method, without: without.join(',') };
    for (const field of this.fields) {
      const value = Number(this.inputs.get(field.name)!.value);
      params[field.name] = Number.isFinite(value) ? value : field.default;
    }
    return params;
  }

  /** Shows the parameters a motion was (or will be) segmented with. */
  show(params: SegmentParams): void {
    this.method.value = this.table.methods.some((m) => m.name === params.method) ? params.method! : this.table.methods[0].name;
    const without = new Set((params.without ?? '').split(','));
    for (const [name, box] of this.additions) box.checked = !without.has(name);
    this.method.dispatchEvent(new Event('change'));
    for (const field of this.fields) {
      const value = params[field.name];
      this.inputs.get(field.name)!.value = String(typeof value === 'number' ? value : field.default);
    }
  }

  reset(): void {
    this.show(defaultParams(this.table));
  }

  /** The core's defaults (defaultParams). */
  defaults(): SegmentParams {
    return defaultParams(this.table);
  }

  /**
   * Says under Clusters how the shown result was made: in windows (a long take, pipeline.cpp
   * kLongTakeSeconds), and at the time scale of short actions (pipeline.cpp kShortScale).
   */
  showTake(shown: { windows: number; seconds: number; timeScale: number; calmChange: number } | null): void {
    const explain = this.form.querySelector<HTMLElement>('#param-clusters-explain')!;
    const field = this.fields.find((f) => f.name === 'clusters')!;
    const windowed = shown !== null && shown.windows > 1;
    const short = shown !== null && shown.timeScale < 1;
    const notes = [field.help];
    if (windowed)
      notes.push(
        `This ${Math.round(shown.seconds)} s take was segmented in ${shown.windows} windows, their clusters then linked; a number here says into how many.`,
      );
    if (short)
      notes.push(
        `Short actions: even its calmest frames change within a second (${shown.calmChange.toFixed(2)}, above 0.1), so the behaviour context is ±${shown.timeScale} s and short behaviours are kept.`,
      );
    explain.textContent = notes.join(' ');
    explain.classList.toggle('long-take', windowed);
    explain.classList.toggle('short-actions', short);
  }

  /** Busy state: the stage and fraction of the running job, or null when idle; Run needs a motion and no job. */
  setBusy(busy: { task: string; stage: string; fraction: number; cancellable: boolean } | null, motionOpen: boolean): void {
    const run = this.form.querySelector<HTMLButtonElement>('#run')!;
    run.disabled = busy !== null || !motionOpen;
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
    case 'features':
      return 'features (joint distances and velocities)';
    case 'cfsfdp':
      return 'initial segmentation (CFSFDP)';
    case 'aca':
      return 'refinement (ACA)';
    default:
      return stage;
  }
}
