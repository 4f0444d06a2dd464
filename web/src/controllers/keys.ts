// The keyboard: Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y for the edit history, and the studio's keys
// (PlaybackController.key) everywhere but in fields, where keys keep their usual meaning.

import type { EditingController } from './editing';
import type { PlaybackController } from './playback';

export function bindKeyboard(playback: PlaybackController, editing: EditingController): void {
  document.addEventListener('keydown', (e) => {
    const target = e.target as HTMLElement;
    // Typing in a field, or Space/Enter on a focused control, keeps its usual meaning (a text
    // field's Ctrl+Z undoes its own typing).
    if (target.closest('input:not([type=range]):not([type=checkbox]), select, textarea, [contenteditable]')) return;
    if ((e.ctrlKey || e.metaKey) && !e.altKey && /^[zy]$/i.test(e.key)) {
      editing.step(e.key.toLowerCase() === 'y' || e.shiftKey ? 'redo' : 'undo');
      e.preventDefault();
      return;
    }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if ((e.key === ' ' || e.key === 'Enter') && target.closest('button, .button, summary, input')) return;
    if (playback.key(e, editing)) e.preventDefault();
  });
}
