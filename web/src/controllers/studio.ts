// What every controller of the studio shares: the engine, the store, the status line, and the
// queue that runs engine work one task after another.

import type { MotionsegClient } from '../core/types';
import { currentEntry, statusText, type Store } from '../app/store';

export const errorMessage = (e: unknown): string => (e instanceof Error ? e.message : String(e));
export const isCancel = (e: unknown): boolean => e instanceof Error && e.name === 'CancelledError';

export const element = <T extends HTMLElement = HTMLElement>(id: string): T => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html lacks #${id}`);
  return el as T;
};

export interface Studio {
  readonly client: MotionsegClient;
  readonly store: Store;
  /** #status: its text is the status line, its data-state what the engine is doing. */
  readonly statusEl: HTMLElement;
  /**
   * User actions that talk to the engine run one after another, so a drop during a run waits for
   * it instead of interleaving progress and status messages (Cancel is not queued); a task's
   * error is shown.
   */
  serial(task: () => Promise<unknown>): void;
  addError(message: string): void;
  showErrors(errors: string[]): void;
  /** The status line for the motion shown, once nothing is running. */
  finishStatus(): void;
  /**
   * The one notice over the viewer (not an error: what a restore brought back, what an import
   * left out); null hides it. session: it offers to clear the session.
   */
  notify(text: string | null, session?: boolean): void;
  /** The frame count and rate of the motion shown (0 and 30 without one). */
  frames(): number;
  fps(): number;
}

export function createStudio(client: MotionsegClient, store: Store, statusEl: HTMLElement): Studio {
  let queue: Promise<unknown> = Promise.resolve();
  const studio: Studio = {
    client,
    store,
    statusEl,
    serial(task) {
      queue = queue.then(task).catch((e) => studio.addError(errorMessage(e)));
    },
    addError(message) {
      store.set({ errors: [...store.state.errors, message] });
    },
    showErrors(errors) {
      store.set({ errors });
    },
    finishStatus() {
      const entry = currentEntry(store.state);
      store.set({ status: entry ? statusText(entry) : 'Open a BVH file, or an ASF with its AMC files, to start' });
      statusEl.dataset.state = entry?.result ? 'done' : 'idle';
    },
    notify(text, session = false) {
      element('session-notice-text').textContent = text ?? '';
      element('session-notice-clear').hidden = !session;
      element('session-notice').hidden = text === null;
    },
    frames: () => currentEntry(store.state)?.motion.info.frames ?? 0,
    fps: () => currentEntry(store.state)?.motion.info.fps ?? 30,
  };
  return studio;
}
