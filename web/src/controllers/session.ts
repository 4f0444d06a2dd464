// The session kept in the browser: saved to IndexedDB as it changes, restored on reload with one
// notice, cleared on request. What is kept, and how it comes back: app/session.ts.
//
// Database "motionseg-studio": store "session" holds the one SavedSession (key "current"), store
// "files" each motion's files as Blobs (key: the motion's key), written once when the motion
// joins (Chromium keeps a Blob's bytes outside the page), store "results" each motion's last
// segmentation (and the paper's beside it), written when it changes, so that a reload shows it
// at once instead of segmenting again; without it (or unreadable) the take is segmented again.

import {
  editsToRestore,
  isPristineSample,
  savedMotionOf,
  sessionProblem,
  SESSION_VERSION,
  type SavedMotion,
  type SavedSession,
} from '../app/session';
import type { AppState } from '../app/store';
import { PROJECT_EXTENSION, readProject, writeProject } from '../app/project';
import { coversExactly } from '../app/segment-edit';
import { downloadBlob } from '../views/downloads';
import type { Segment, SegmentationResult, SegmentParams } from '../core/types';
import { count } from '../app/format';
import type { LoadingController } from './loading';
import type { SegmentationController } from './segmentation';
import { element, errorMessage, isCancel, type Studio } from './studio';

const DB_NAME = 'motionseg-studio';
const SAVE_DELAY_MS = 400;

const done = <T>(request: IDBRequest<T>): Promise<T> =>
  new Promise((resolve, reject) => {
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
const committed = (tx: IDBTransaction): Promise<void> =>
  new Promise((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = tx.onabort = () => reject(tx.error ?? new Error('the session could not be saved'));
  });

function openDatabase(): Promise<IDBDatabase | null> {
  if (typeof indexedDB === 'undefined') return Promise.resolve(null);
  return new Promise((resolve) => {
    const request = indexedDB.open(DB_NAME, 2);
    request.onupgradeneeded = () => {
      for (const store of ['session', 'files', 'results'])
        if (!request.result.objectStoreNames.contains(store)) request.result.createObjectStore(store);
    };
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => resolve(null); // no storage (a private window may refuse it): no session
    request.onblocked = () => resolve(null);
  });
}

export class SessionController {
  private readonly db = openDatabase();
  private readonly keys = new Map<number, string>(); // motion id -> key of its files
  private readonly results = new Map<string, unknown>(); // key -> the result last written for it
  private timer = 0;
  /** When the scheduled save is due (performance.now()). */
  private due = 0;
  /** Nothing is saved before the stored session was read (or while it is restored or cleared). */
  private paused = true;
  /** A session of a newer studio is stored: it is not overwritten (until cleared). */
  private blocked = false;
  private saving: Promise<void> = Promise.resolve();
  /** A change not yet written (a save is scheduled or running). */
  private pending = false;
  /** Counts the changes scheduled, so that a save clears `pending` only when no later change came. */
  private changes = 0;
  /** The last change could be written (false: no storage, a failed save, or a newer session kept). */
  private stored = true;

  constructor(
    private readonly studio: Studio,
    private readonly loading: LoadingController,
    private readonly segmentation: SegmentationController,
    /** The parameters' defaults (a session of the untouched sample is not kept). */
    private readonly defaults: () => SegmentParams,
  ) {
    studio.store.subscribe((state, previous) => {
      // A new motion's files are kept at once (a dropped file may be moved or deleted later).
      if (state.motions.length > previous.motions.length) this.schedule(0);
      else if (state.motions !== previous.motions || state.currentId !== previous.currentId || state.library !== previous.library)
        this.schedule();
    });
    element('session-dismiss').addEventListener('click', () => this.showNotice(null));
    // Work that is not kept is not lost without a question: closing asks while a change is not
    // yet written, or when the session cannot be kept at all.
    window.addEventListener('beforeunload', (e) => {
      if (!this.unsaved()) return;
      e.preventDefault();
      e.returnValue = '';
    });
  }

  /** Opens a kept behaviour library (the library controller's load), set by the page. */
  openLibrary?: (text: string, name: string) => Promise<void>;

  /** Whether closing the page now would lose work: a change not written, and more than the untouched sample. */
  unsaved(): boolean {
    if (!this.pending && this.stored) return false;
    const state = this.studio.store.state;
    if (!state.motions.length) return false;
    const session: SavedSession = {
      version: SESSION_VERSION,
      savedAt: 0,
      current: null,
      motions: state.motions.map((entry) => savedMotionOf(entry, '')),
    };
    return !isPristineSample(session, this.defaults());
  }

  /**
   * A save within `delay` ms. A later change never puts off a save already due sooner: a new
   * motion's files are kept at once even while its segmentation's progress keeps changing the
   * state, and a stream of changes is saved every SAVE_DELAY_MS, not only once it stops.
   */
  private schedule(delay = SAVE_DELAY_MS): void {
    if (this.blocked) this.stored = false;
    if (this.paused || this.blocked) return;
    this.setPending(true);
    this.changes++;
    const due = performance.now() + delay;
    if (this.timer && this.due <= due) return;
    clearTimeout(this.timer);
    this.due = due;
    this.timer = window.setTimeout(() => {
      this.timer = 0;
      this.saving = this.saving.then(() => this.save()).catch((e) => this.failed(e));
    }, delay);
  }

  /** pending, and on the state line for whoever watches it (the e2e cases). */
  private setPending(pending: boolean): void {
    this.pending = pending;
    element('session-state').dataset.pending = String(pending);
  }

  private failed(e: unknown): void {
    this.setPending(false);
    this.stored = false;
    element('session-state').textContent = `not saved: ${errorMessage(e)}`;
  }

  private keyOf(id: number): string {
    let key = this.keys.get(id);
    if (!key) {
      key = `${Date.now().toString(36)}-${id}-${Math.random().toString(36).slice(2, 8)}`;
      this.keys.set(id, key);
    }
    return key;
  }

  /** The session as it is now, each motion with its storage key; saved now. */
  private sessionNow(): { motions: { entry: AppState['motions'][number]; key: string }[]; session: SavedSession } {
    const state: AppState = this.studio.store.state;
    const motions = state.motions.map((entry) => ({ entry, key: this.keyOf(entry.motion.id) }));
    const session: SavedSession = {
      version: SESSION_VERSION,
      savedAt: Date.now(),
      current: motions.find((m) => m.entry.motion.id === state.currentId)?.key ?? null,
      motions: motions.map(({ entry, key }) => savedMotionOf(entry, key)),
      ...(state.library ? { library: { text: state.library.text, name: state.library.name } } : {}),
    };
    return { motions, session };
  }

  /** Writes the session as it is now: new motions' files once, the rest every time; drops files no motion uses. */
  private async save(): Promise<void> {
    const db = await this.db;
    if (!db) this.stored = false;
    if (!db || this.paused || this.blocked) return;
    const changesSaved = this.changes;
    const { motions, session } = this.sessionNow();
    // The sample as the studio opens on it is no work to keep: nothing is stored for it.
    const pristine = isPristineSample(session, this.defaults());
    const tx = db.transaction(['session', 'files', 'results'], 'readwrite');
    const files = tx.objectStore('files');
    const results = tx.objectStore('results');
    const stored = new Set((await done(files.getAllKeys())).map(String));
    const wanted = new Set(pristine ? [] : motions.map((m) => m.key));
    for (const key of (await done(results.getAllKeys())).map(String))
      if (!wanted.has(key)) {
        results.delete(key);
        this.results.delete(key);
      }
    if (pristine) {
      for (const key of stored) files.delete(key);
      tx.objectStore('session').delete('current');
      await committed(tx);
      this.setPending(this.changes !== changesSaved);
      this.stored = true;
      element('session-state').textContent = 'nothing to keep yet';
      return;
    }
    for (const key of stored) if (!wanted.has(key)) files.delete(key);
    for (const { entry, key } of motions) {
      if (!stored.has(key)) files.put([...entry.sources], key);
      if (entry.result && this.results.get(key) !== entry.result) {
        results.put({ version: SESSION_VERSION, result: entry.result, paper: entry.paper }, key);
        this.results.set(key, entry.result);
      }
    }
    tx.objectStore('session').put(session, 'current');
    await committed(tx);
    this.setPending(this.changes !== changesSaved);
    this.stored = true;
    element('session-state').textContent = `saved ${new Date(session.savedAt).toLocaleTimeString()}`;
  }

  /**
   * Brings back the stored session: its motions loaded from their files, labelled, segmented
   * again with their parameters and given their edits; one notice says what came back. False
   * when there was none to restore (the caller opens the sample).
   */
  async restore(): Promise<boolean> {
    const db = await this.db;
    if (!db) {
      this.stored = false;
      this.paused = false;
      element('session-state').textContent = 'not kept: this browser gives the page no storage';
      return false;
    }
    let value: unknown;
    try {
      value = await done(db.transaction('session').objectStore('session').get('current'));
    } catch {
      value = null;
    }
    const problem = sessionProblem(value);
    if (problem) {
      if (value) {
        this.blocked = true; // kept as it is: a newer studio may read it
        this.stored = false;
        element('session-state').textContent = 'not kept: a newer studio’s session is stored (Clear session to start one)';
        this.studio.addError(`The saved session was not restored: ${problem}. Clear session starts a new one.`);
      } else this.paused = false;
      return false;
    }
    const saved = value as SavedSession;
    if (saved.motions.length === 0) {
      this.paused = false;
      return false;
    }
    const { restored } = await this.bringBack(
      saved,
      'Restoring the session',
      async (m) => (await done(db.transaction('files').objectStore('files').get(m.key))) as Blob[] | undefined,
      (m, frames) => this.keptResult(db, m.key, frames),
      (when, what) => `Restored the session saved ${when}: ${what}`,
      true,
    );
    this.paused = false;
    this.schedule();
    return restored > 0;
  }

  /**
   * Adds the motions of `saved` to the studio: each loaded from its files (blobsOf), labelled,
   * given its segmentation (kept, else made again with its parameters) and its edits; then one
   * notice, `notice(when saved, what came back)`. Shared by a reload and a project file.
   */
  private async bringBack(
    saved: SavedSession,
    task: string,
    blobsOf: (m: SavedMotion) => Promise<Blob[] | undefined>,
    keptOf: (m: SavedMotion, frames: number) => Promise<{ result: SegmentationResult; paper: Segment[] | null } | null>,
    notice: (when: string, what: string) => string,
    keepKeys: boolean,
  ): Promise<{ restored: number }> {
    const { store, client } = this.studio;
    store.set({ busy: { task, stage: '', fraction: 0, cancellable: false }, status: `${task}…` });
    const restored: { id: number; motion: SavedMotion }[] = [];
    const lost: string[] = [];
    for (const m of saved.motions) {
      const name = m.files[m.files.length - 1];
      try {
        const blobs = await blobsOf(m);
        if (!Array.isArray(blobs) || blobs.length !== m.files.length) throw new Error('its files were not kept');
        const data = await Promise.all(blobs.map(async (b) => new Uint8Array(await b.arrayBuffer())));
        const motion = await client.loadMotion(m.files.map((file, i) => ({ name: file, data: data[i] })));
        if (keepKeys) this.keys.set(motion.id, m.key); // its files are stored under it already
        this.loading.add(motion, m.files, blobs);
        if (m.builtIn) store.updateMotion(motion.id, (e) => ({ ...e, builtIn: true }));
        if (m.truth) {
          const segments = await client.parseLabels(m.truth.csv, m.truth.name);
          const { name, csv, tier } = m.truth;
          store.updateMotion(motion.id, (e) => ({ ...e, truth: { name, csv, segments, ...(tier !== undefined ? { tier } : {}) } }));
        }
        if (m.annotations?.length) store.updateMotion(motion.id, (e) => ({ ...e, annotations: m.annotations! }));
        restored.push({ id: motion.id, motion: m });
      } catch (e) {
        lost.push(`${name} (${errorMessage(e)})`);
      }
    }
    store.set({ busy: null });
    const current = restored.find((r) => r.motion.key === saved.current) ?? restored[0];
    if (current) this.loading.select(current.id);
    for (const { id, motion: m } of restored) {
      try {
        const frames = store.state.motions.find((e) => e.motion.id === id)?.motion.info.frames ?? 0;
        const edits = m.edits ? editsToRestore(m.edits, frames) : null;
        // The segmentation as it was, when it was kept and fits; else the engine makes it again.
        const kept = edits ? await keptOf(m, frames) : null;
        if (kept && edits) {
          store.updateMotion(id, (e) => ({ ...e, params: m.params, result: kept.result, paper: kept.paper, scores: null, ...edits }));
          if (this.keys.get(id) === m.key) this.results.set(m.key, kept.result);
          await this.segmentation.evaluate(id);
          continue;
        }
        await this.segmentation.run(id, m.params, m.comparePaper);
        if (edits) {
          store.updateMotion(id, (e) => (e.result ? { ...e, ...edits } : e));
          await this.segmentation.evaluate(id);
        } else if (m.edits) lost.push(`${m.files[m.files.length - 1]}'s edits (they no longer fit its segmentation)`);
      } catch (e) {
        if (!isCancel(e)) lost.push(`${m.files[m.files.length - 1]} (${errorMessage(e)})`);
      }
    }
    if (current) this.loading.select(current.id);
    // The library last, so that it names the takes it was built from as they are again.
    if (saved.library && this.openLibrary) {
      try {
        await this.openLibrary(saved.library.text, saved.library.name);
      } catch (e) {
        lost.push(`the behaviour library (${errorMessage(e)})`);
      }
    }
    this.studio.finishStatus();
    const names = restored.map((r) => r.motion.files[r.motion.files.length - 1]);
    const what =
      `${count(restored.length, 'motion')} (${names.join(', ')}) with their labels, edits and undo history` +
      (saved.library && !lost.some((l) => l.startsWith('the behaviour library')) ? ', and the behaviour library.' : '.') +
      (lost.length ? ` Not restored: ${lost.join('; ')}.` : '');
    this.showNotice(notice(new Date(saved.savedAt).toLocaleString(), what));
    return { restored: restored.length };
  }

  /** The session as a project file (app/project.ts), downloaded. */
  async saveProject(): Promise<void> {
    if (!this.studio.store.state.motions.length) return;
    const { motions, session } = this.sessionNow();
    const bytes = new Map<string, Uint8Array[]>();
    for (const { entry, key } of motions)
      bytes.set(key, await Promise.all(entry.sources.map(async (b) => new Uint8Array(await b.arrayBuffer()))));
    const zip = writeProject(session, (key) => bytes.get(key)!);
    const day = new Date(session.savedAt).toISOString().slice(0, 10);
    downloadBlob(new Blob([zip as Uint8Array<ArrayBuffer>], { type: 'application/zip' }), `motionseg-session-${day}${PROJECT_EXTENSION}`);
    this.studio.store.set({ status: `Saved the session as a project file: ${count(motions.length, 'motion')}` });
  }

  /** Opens a project file: its motions join the ones open (a bad or newer file is refused whole). */
  async openProject(file: File): Promise<void> {
    const { session, files } = readProject(new Uint8Array(await file.arrayBuffer()), file.name);
    await this.bringBack(
      session,
      `Opening ${file.name}`,
      async (m) => files.get(m.key)?.map((b) => new Blob([b as Uint8Array<ArrayBuffer>])),
      async () => null,
      (when, what) => `Opened ${file.name}, saved ${when}: ${what}`,
      false,
    );
  }

  /** The segmentation kept for `key`, when there is one of this format that tiles `frames`. */
  private async keptResult(
    db: IDBDatabase,
    key: string,
    frames: number,
  ): Promise<{ result: SegmentationResult; paper: Segment[] | null } | null> {
    try {
      const value = (await done(db.transaction('results').objectStore('results').get(key))) as
        { version?: number; result?: SegmentationResult; paper?: Segment[] | null } | undefined;
      if (!value?.result || value.version !== SESSION_VERSION) return null;
      if (!coversExactly(value.result.segments, frames) || (value.paper && !coversExactly(value.paper, frames))) return null;
      return { result: value.result, paper: value.paper ?? null };
    } catch {
      return null;
    }
  }

  /** Forgets the stored session and everything open, and starts again on the sample. */
  async clear(): Promise<void> {
    const { store, client } = this.studio;
    this.paused = true;
    clearTimeout(this.timer);
    this.timer = 0;
    await this.saving.catch(() => {});
    const db = await this.db;
    if (db) {
      const tx = db.transaction(['session', 'files', 'results'], 'readwrite');
      for (const store of ['session', 'files', 'results']) tx.objectStore(store).clear();
      await committed(tx).catch((e) => this.failed(e));
    }
    const ids = store.state.motions.map((m) => m.motion.id);
    store.set({ motions: [] });
    this.loading.select(null);
    this.keys.clear();
    this.results.clear();
    for (const id of ids) await client.releaseMotion(id).catch(() => {});
    this.showNotice(null);
    this.studio.showErrors([]);
    this.blocked = false;
    this.stored = true;
    this.paused = false;
    element('session-state').textContent = 'cleared';
    await this.loading.loadSample();
  }

  private showNotice(text: string | null): void {
    this.studio.notify(text, true);
  }
}
