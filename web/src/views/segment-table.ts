// The segment list: one row per final segment with start, end, duration, cluster (colour and a
// select to reassign it), the cluster's label (editing it renames every segment of that cluster)
// and actions (play this segment, loop it, merge it with the next one, save it as a clip).
// Frames are shown as the JSON export writes them: 0-based, end exclusive.

import type { Segment } from '../core/types';
import { slotColour } from '../app/colors';
import { formatDuration } from '../app/format';

export interface SegmentTableModel {
  segments: readonly Segment[];
  /** Per segment its note ('' when none). */
  notes?: readonly string[];
  names: readonly string[]; // display name per cluster id
  slots: readonly number[]; // palette slot per cluster id
  fps: number;
}

export interface SegmentTableCallbacks {
  seek(frame: number): void;
  play(index: number): void;
  loop(index: number): void;
  merge(index: number): void;
  rename(cluster: number, name: string): void;
  /** The note of segment `index` set ('' removes it). */
  note(index: number, text: string): void;
  reassign(index: number, cluster: number): void;
  exportClip(index: number): void;
}

export class SegmentTable {
  private model: SegmentTableModel | null = null;
  private current = -1;
  private deferred: { model: SegmentTableModel | null } | null = null;

  constructor(
    private body: HTMLTableSectionElement,
    private callbacks: SegmentTableCallbacks,
  ) {}

  render(model: SegmentTableModel | null): void {
    // Rebuilding under the user's fingers would drop what they are typing (a re-score after an
    // edit can land mid-word): wait until the field loses focus, then show the latest model.
    const active = document.activeElement;
    if (active instanceof HTMLElement && this.body.contains(active) && active.matches('input, select')) {
      const first = !this.deferred;
      this.deferred = { model };
      if (first) {
        active.addEventListener(
          'focusout',
          () =>
            queueMicrotask(() => {
              if (!this.deferred) return; // rendered meanwhile (e.g. by the field's own change)
              const latest = this.deferred.model;
              this.deferred = null;
              this.render(latest);
            }),
          { once: true },
        );
      }
      return;
    }
    this.deferred = null; // this model is newer than any deferred one
    this.model = model;
    this.current = -1;
    this.body.replaceChildren();
    if (!model) return;
    const clusters = [...new Set(model.segments.map((s) => s.cluster))].sort((a, b) => a - b);
    const fragment = document.createDocumentFragment();
    model.segments.forEach((s, i) => fragment.append(this.row(model, s, i, clusters)));
    this.body.append(fragment);
  }

  /** Segment i's row: number, start, end, duration, cluster, label, actions. */
  private row(model: SegmentTableModel, s: Segment, i: number, clusters: readonly number[]): HTMLTableRowElement {
    const tr = document.createElement('tr');
    tr.dataset.testid = 'segment-row';
    tr.dataset.index = String(i);
    const cell = (text: string, cls = 'num') => {
      const td = document.createElement('td');
      td.textContent = text;
      td.className = cls;
      tr.append(td);
      return td;
    };
    cell(String(i + 1));
    cell(String(s.start)).dataset.field = 'start';
    cell(String(s.end)).dataset.field = 'end';
    cell(formatDuration((s.end - s.start) / model.fps));
    tr.append(this.clusterCell(model, s, i, clusters), this.labelCell(model, s, i), this.noteCell(model, i), this.actionsCell(model, i));
    // Clicking a row's numbers seeks to its start (the controls handle their own clicks).
    tr.addEventListener('click', (e) => {
      if ((e.target as HTMLElement).closest('button, input, select')) return;
      this.callbacks.seek(s.start);
    });
    return tr;
  }

  /** The cluster's swatch and a choice of the others, or a new one. */
  private clusterCell(model: SegmentTableModel, s: Segment, i: number, clusters: readonly number[]): HTMLTableCellElement {
    const nextCluster = clusters.length ? clusters[clusters.length - 1] + 1 : 0;
    const td = document.createElement('td');
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = slotColour(model.slots[s.cluster] ?? -1);
    const select = document.createElement('select');
    select.setAttribute('aria-label', `Cluster of segment ${i + 1}`);
    for (const c of [...clusters, nextCluster]) {
      const option = document.createElement('option');
      option.value = String(c);
      option.textContent = c === nextCluster ? `${c + 1} (new)` : String(c + 1);
      option.selected = c === s.cluster;
      select.append(option);
    }
    select.addEventListener('change', () => this.callbacks.reassign(i, Number(select.value)));
    td.append(swatch, select);
    return td;
  }

  /** The cluster's label, renamed for all its segments on Enter or when the field is left. */
  private labelCell(model: SegmentTableModel, s: Segment, i: number): HTMLTableCellElement {
    const name = model.names[s.cluster] ?? `cluster ${s.cluster + 1}`;
    const td = document.createElement('td');
    const input = document.createElement('input');
    input.type = 'text';
    input.value = name;
    input.dataset.testid = 'segment-label';
    input.setAttribute('aria-label', `Label of cluster ${s.cluster + 1} (segment ${i + 1})`);
    input.addEventListener('change', () => {
      const value = input.value.trim();
      if (value && value !== name) this.callbacks.rename(s.cluster, value);
      else input.value = name;
    });
    leaveOnEnter(input, name);
    td.append(input);
    return td;
  }

  /** The segment's own note (kept on the Notes tier), set on Enter or when the field is left. */
  private noteCell(model: SegmentTableModel, i: number): HTMLTableCellElement {
    const note = model.notes?.[i] ?? '';
    const td = document.createElement('td');
    const input = Object.assign(document.createElement('input'), { type: 'text', value: note, placeholder: 'note' });
    input.dataset.testid = 'segment-note';
    input.setAttribute('aria-label', `Note on segment ${i + 1}`);
    input.addEventListener('change', () => {
      if (input.value.trim() !== note) this.callbacks.note(i, input.value);
    });
    leaveOnEnter(input, note);
    td.append(input);
    return td;
  }

  private actionsCell(model: SegmentTableModel, i: number): HTMLTableCellElement {
    const td = document.createElement('td');
    const group = document.createElement('div');
    group.className = 'actions';
    group.append(
      button('▶', `Play segment ${i + 1}`, () => this.callbacks.play(i)),
      button('⟳', `Loop segment ${i + 1}`, () => this.callbacks.loop(i)),
    );
    const merge = button('Merge ↓', `Merge segment ${i + 1} with the next one`, () => this.callbacks.merge(i));
    merge.dataset.testid = 'merge';
    merge.disabled = i === model.segments.length - 1;
    const clip = button('Clip', `Save segment ${i + 1} as a clip (BVH, or the take's own format with own format ticked)`, () =>
      this.callbacks.exportClip(i),
    );
    clip.dataset.testid = 'export-clip';
    group.append(merge, clip);
    td.append(group);
    return td;
  }

  /** Highlights the row of the segment under the playhead and keeps it in view. */
  setCurrent(index: number): void {
    if (index === this.current || !this.model) return;
    const rows = this.body.rows;
    rows[this.current]?.classList.remove('current');
    this.current = index;
    const row = rows[index];
    if (row) {
      row.classList.add('current');
      const wrap = this.body.closest('.table-wrap') as HTMLElement | null;
      if (wrap) {
        const top = row.offsetTop - wrap.scrollTop;
        if (top < 24 || top > wrap.clientHeight - row.offsetHeight) wrap.scrollTop = row.offsetTop - wrap.clientHeight / 2;
      }
    }
  }
}

/** Enter leaves the field (its change then applies); Escape leaves it as it was. */
function leaveOnEnter(input: HTMLInputElement, original: string): void {
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') input.blur();
    if (e.key === 'Escape') {
      input.value = original;
      input.blur();
    }
  });
}

function button(text: string, label: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'small';
  b.textContent = text;
  b.title = label;
  b.setAttribute('aria-label', label);
  b.addEventListener('click', onClick);
  return b;
}
