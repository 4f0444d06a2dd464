// Where the teaching plots are: below the workspace (the default, every plot at full width) or
// beside the timeline, in the side column under the scores, so that the timeline-to-plot link
// can be watched without scrolling the timeline away. The user's choice is remembered.

const STORAGE_KEY = 'motionseg.plotsPlace';

export type PlotsPlace = 'below' | 'beside';

function storedPlace(): PlotsPlace {
  try {
    return localStorage.getItem(STORAGE_KEY) === 'beside' ? 'beside' : 'below';
  } catch {
    return 'below'; // storage refused (a private window): the default
  }
}

/** Puts the plots where `place` says, and the toggle's label the other way. */
function applyPlace(place: PlotsPlace, section: HTMLElement, below: Element, side: HTMLElement, toggle: HTMLButtonElement): void {
  if (place === 'beside') side.insertBefore(section, side.children[1] ?? null);
  else below.after(section);
  section.classList.toggle('beside', place === 'beside');
  toggle.textContent = place === 'beside' ? 'Below' : 'Beside the timeline';
  toggle.setAttribute('aria-pressed', String(place === 'beside'));
  toggle.dataset.place = place;
}

/** Binds the toggle of the plots' section; the plots follow their new width (their own ResizeObserver). */
export function bindPlotsPlace(): void {
  const section = document.querySelector<HTMLElement>('.plots-section');
  const below = document.querySelector('.library-section');
  const side = document.querySelector<HTMLElement>('.side');
  const toggle = document.getElementById('plots-place') as HTMLButtonElement | null;
  if (!section || !below || !side || !toggle) return;
  applyPlace(storedPlace(), section, below, side, toggle);
  toggle.addEventListener('click', () => {
    const place: PlotsPlace = toggle.dataset.place === 'beside' ? 'below' : 'beside';
    try {
      localStorage.setItem(STORAGE_KEY, place);
    } catch {
      // not remembered, still moved
    }
    applyPlace(place, section, below, side, toggle);
  });
}
