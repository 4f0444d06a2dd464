// The behaviour library's panel: one row per behaviour (its colour, its name, editable, how much
// of it there is in how many takes, and a join into another), the stretches of the selected
// behaviour in every open take (each playable), and what the buttons may do now.

import { segmentsOfBehaviour, type LibraryState } from '../app/library';
import { formatDuration } from '../app/format';
import type { MotionEntry } from '../app/store';

export interface LibraryPanelCallbacks {
  rename(behaviour: number, name: string): void;
  join(keep: number, other: number): void;
  select(behaviour: number | null): void;
  /** Show that take and play the stretch. */
  play(motionId: number, start: number, end: number): void;
}

const $ = <T extends HTMLElement = HTMLElement>(id: string): T => document.getElementById(id) as T;

export class LibraryPanel {
  private shown: { library: LibraryState | null; motions: readonly MotionEntry[] } | null = null;

  constructor(private readonly callbacks: LibraryPanelCallbacks) {}

  render(library: LibraryState | null, motions: readonly MotionEntry[], currentId: number | null): void {
    const enabled = (id: string, on: boolean) => ($<HTMLButtonElement>(id).disabled = !on);
    enabled('library-together', motions.length > 0);
    enabled(
      'library-labels',
      motions.some((m) => m.truth),
    );
    enabled('library-apply', Boolean(library && currentId !== null));
    enabled('library-save', Boolean(library));
    enabled('library-undo', Boolean(library?.undo.length));
    if (this.shown && this.shown.library === library && this.shown.motions === motions) return;
    // Typing a name: the rows are rebuilt when the field is left (its change), not under it.
    const active = document.activeElement;
    if (active instanceof HTMLInputElement && $('library-rows').contains(active)) return;
    this.shown = { library, motions };
    $('library-summary').textContent = library
      ? `${library.summary.behaviours.length} behaviours over ${library.summary.takes.length} takes` +
        (library.summary.threshold === null ? '' : ` · unknown beyond ${library.summary.threshold.toFixed(2)}`) +
        (library.summary.nearest_ratio > 0 ? `, unless nearer than ${library.summary.nearest_ratio.toFixed(2)} × the next behaviour` : '') +
        (library.summary.loose_ratio > 0
          ? ` (or ${library.summary.loose_ratio.toFixed(2)} × within ${library.summary.loose_distance.toFixed(2)})`
          : '')
      : 'No library yet: segment the open takes together, or learn one from their labels.';
    $('library-rows').replaceChildren(...(library?.summary.behaviours ?? []).map((b) => this.row(library!, b.id)));
    this.renderSegments(library, motions);
  }

  private row(library: LibraryState, id: number): HTMLTableRowElement {
    const b = library.summary.behaviours[id];
    const tr = document.createElement('tr');
    tr.dataset.behaviour = String(id);
    tr.classList.toggle('selected', library.selected === id);
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = b.colour;
    const name = Object.assign(document.createElement('input'), {
      type: 'text',
      value: b.name ?? '',
      placeholder: b.label,
      title: 'The name in every take (empty: unnamed)',
    });
    name.setAttribute('aria-label', `Name of ${b.label}`);
    name.dataset.testid = 'library-name';
    name.addEventListener('change', () => this.callbacks.rename(id, name.value));
    const join = document.createElement('select');
    join.setAttribute('aria-label', `Join ${b.label} into another behaviour`);
    join.append(Object.assign(document.createElement('option'), { value: '', textContent: 'join into…' }));
    for (const other of library.summary.behaviours)
      if (other.id !== id)
        join.append(Object.assign(document.createElement('option'), { value: String(other.id), textContent: other.label }));
    join.addEventListener('change', () => {
      if (join.value !== '') this.callbacks.join(Number(join.value), id);
    });
    const show = Object.assign(document.createElement('button'), {
      type: 'button',
      className: 'small',
      textContent: library.selected === id ? 'Hide' : 'Segments',
      title: 'List its segments in every open take',
    });
    show.addEventListener('click', () => this.callbacks.select(library.selected === id ? null : id));
    const cell = (...children: (Node | string)[]) => {
      const td = document.createElement('td');
      td.append(...children);
      return td;
    };
    tr.append(
      cell(swatch),
      cell(name),
      cell(String(b.segments)),
      cell(String(b.takes)),
      cell(formatDuration(b.seconds, 1)),
      cell(join, ' ', show),
    );
    return tr;
  }

  private renderSegments(library: LibraryState | null, motions: readonly MotionEntry[]): void {
    const list = $('library-segments');
    const behaviour = library?.selected ?? null;
    list.hidden = !library || behaviour === null;
    if (!library || behaviour === null) return list.replaceChildren();
    const rows = segmentsOfBehaviour(
      motions.map((m) => ({ motionId: m.motion.id, name: m.motion.name, fps: m.motion.info.fps, named: m.named ?? null })),
      behaviour,
    );
    const title = document.createElement('p');
    title.textContent = `${library.summary.behaviours[behaviour]?.label}: ${rows.length} segments in the open takes`;
    list.replaceChildren(
      title,
      ...rows.map((r) => {
        const li = document.createElement('li');
        const play = Object.assign(document.createElement('button'), { type: 'button', className: 'small', textContent: '▶' });
        play.setAttribute('aria-label', `Play ${r.name} frames ${r.start}–${r.end}`);
        play.addEventListener('click', () => this.callbacks.play(r.motionId, r.start, r.end));
        li.append(play, ` ${r.name} · frames ${r.start}–${r.end} (${formatDuration(r.seconds, 1)})`);
        return li;
      }),
    );
  }
}
