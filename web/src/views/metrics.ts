// Accuracy, precision and recall against the loaded ground truth of each stage: the initial (CFSFDP)
// segmentation, ACA's before the cut refinement (when it ran), the final result, and the paper as
// published when it was run for comparison (paper Section 8.2: Hungarian-matched frame accuracy; a
// cut is correct when it falls in a true transition's tolerance window).

import { count } from '../app/format';
import type { EntryScores } from '../app/store';

const pct = (v: number) => `${(v * 100).toFixed(1)} %`;

export function renderMetrics(container: HTMLElement, scores: EntryScores | null, truthName: string | null, pending: boolean): void {
  container.replaceChildren();
  if (!truthName) {
    const p = document.createElement('p');
    p.className = 'hint';
    p.textContent = 'Load a labels CSV (start_frame,end_frame,label) to score the result.';
    container.append(p);
    return;
  }
  if (!scores) {
    const p = document.createElement('p');
    p.className = 'hint';
    p.textContent = pending ? `Scoring against ${truthName}…` : `Truth: ${truthName} (run the segmentation to score it)`;
    container.append(p);
    return;
  }
  const table = document.createElement('table');
  const head = table.createTHead().insertRow();
  for (const [h, title] of [
    ['', ''],
    ['accuracy', 'Frames whose cluster is matched to their true label (Hungarian matching, paper Section 8.2)'],
    ['precision', 'Cuts that fall in a true cut’s window'],
    ['recall', 'True cuts found by a cut in their window'],
    [
      'tolerant',
      'Tolerant accuracy (the CLI’s tolerant_accuracy): frames outside the transition windows, each cluster counted as its majority label',
    ],
    ['k', 'Clusters found'],
  ]) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = h;
    if (title) th.title = title;
    head.append(th);
  }
  const body = table.createTBody();
  const rows = [
    { stage: 'initial', s: scores.initial, title: 'Initial', explain: 'CFSFDP initial segmentation' },
    ...(scores.aca
      ? [{ stage: 'aca', s: scores.aca, title: 'ACA', explain: 'Aligned Cluster Analysis, before the cut refinement (not in the paper)' }]
      : []),
    {
      stage: 'final',
      s: scores.final,
      title: 'Final',
      explain: 'The result: after Aligned Cluster Analysis (and the cut refinement, when it ran), with your edits',
    },
    ...(scores.paper
      ? [{ stage: 'paper', s: scores.paper, title: 'Paper', explain: 'The paper as published, without motionseg’s additions' }]
      : []),
  ];
  for (const { stage, s, title, explain } of rows) {
    const row = body.insertRow();
    row.dataset.stage = stage;
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = title;
    th.title = explain;
    row.append(th);
    for (const [key, text] of [
      ['accuracy', pct(s.accuracy)],
      ['precision', pct(s.precision)],
      ['recall', pct(s.recall)],
      ['tolerant_accuracy', pct(s.tolerant_accuracy)],
      ['k', String(s.k)],
    ] as const) {
      const td = row.insertCell();
      td.dataset.metric = key;
      td.textContent = text;
    }
  }
  const note = document.createElement('p');
  note.className = 'note';
  const f = scores.final;
  const error = f.median_cut_error_s === null ? '' : `; true cuts missed by a median ${f.median_cut_error_s.toFixed(2)} s`;
  note.textContent = `${truthName}: ${count(f.k_true, 'label')}, ${count(f.true_cuts, 'true cut')}; final result ${f.correct_cuts} of ${count(f.cuts, 'cut')} correct${error}.`;
  container.append(table, note);
}
