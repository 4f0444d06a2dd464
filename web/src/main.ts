// The studio's entry point: creates the client (the WASM module in a Web Worker), the store and
// the views, and wires user actions to them. Views never call the client; this file does.

import './styles.css';
import { createWorkerClient } from './core/client';
import type { LoadedMotion, MotionsegClient, Segment, SegmentationResult, SegmentParams } from './core/types';
import { slotColour } from './app/colors';
import {
  clipRanges,
  exportFileName,
  parseSegmentsJson,
  segmentsToCsv,
  segmentCommand,
  segmentsToJson,
  truthToCsv,
  type SegmentExport,
} from './app/export-format';
import { planLoad } from './app/file-plan';
import {
  advance,
  clampSpeed,
  formatTime,
  playRange,
  seek,
  step,
  togglePlay,
  transportKey,
  type PlaybackState,
} from './app/playback';
import { emptyHistory, historyAfterEdit, redoEdit, undoEdit, type EditSnapshot } from './app/edit-history';
import { compactClusters, coversExactly, mergeWithNext, moveCut, setCluster, snapCutsToStillness, splitAt } from './app/segment-edit';
import {
  clusterNames,
  currentEntry,
  entryColours,
  initialNames,
  paperNames,
  refined,
  snapshotOf,
  statusText,
  Store,
  truthCuts,
  truthTier,
  withSnapshot,
  type AppState,
  type MotionEntry,
} from './app/store';
import { followPlayhead, fullView, nextCut, previousCut, segmentIndexAt, zoomAt } from './app/timeline-model';
import { downloadBlob, downloadText } from './views/downloads';
import { enableDrop, onFilesPicked, readBytes, readText } from './views/file-loading';
import { renderMetrics } from './views/metrics';
import { defaultParams, ParamsPanel } from './views/params-panel';
import { TeachingPlots } from './views/plots';
import { SegmentTable } from './views/segment-table';
import { Timeline, type Tier } from './views/timeline';
import { SkeletonViewer } from './views/viewer';

const $ = <T extends HTMLElement = HTMLElement>(id: string): T => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html lacks #${id}`);
  return el as T;
};

const errorMessage = (e: unknown): string => (e instanceof Error ? e.message : String(e));
const isCancel = (e: unknown): boolean => e instanceof Error && e.name === 'CancelledError';
/** How far Snap cuts to stillness may move a cut: little enough to keep the behaviour's cut. */
const SNAP_REACH_SECONDS = 0.25;

async function start(): Promise<void> {
  const client: MotionsegClient = await Promise.resolve(createWorkerClient());
  const store = new Store();
  const statusEl = $('status');
  let rememberedSkeleton: File | null = null;

  // ---------------------------------------------------------------- views
  const viewer = new SkeletonViewer($('viewer'));
  $('viewer-fallback').hidden = viewer.available;

  const timeline = new Timeline($<HTMLCanvasElement>('timeline-canvas'), $('timeline-tooltip'), {
    seek: seekTo,
    hover: (frame) => store.set({ hoverFrame: frame }),
    viewChange: (view) => store.set({ view }),
    moveCut: (index, frame, done) => dragCut(index, frame, done),
    selectRange: (start, end) => setPlayback({ ...store.state.playback, range: { start, end } }),
    playSegment: (start, end) => setPlayback(playRange(store.state.playback, start, end, false)),
  });

  const table = new SegmentTable($<HTMLTableSectionElement>('segment-rows'), {
    seek: seekTo,
    play: (i) => withSegment(i, (s) => setPlayback(playRange(store.state.playback, s.start, s.end, false))),
    loop: (i) => withSegment(i, (s) => setPlayback(playRange(store.state.playback, s.start, s.end, true))),
    merge: (i) => edit((segments) => mergeWithNext(segments, i)),
    rename: (cluster, name) => rename(cluster, name),
    reassign: (i, cluster) => edit((segments) => setCluster(segments, i, cluster)),
    exportClip: (i) => serial(() => exportClips(i)),
  });

  const params = new ParamsPanel(
    $<HTMLFormElement>('params'),
    $('param-fields'),
    { box: $('progress'), stage: $('progress-stage'), bar: $<HTMLProgressElement>('progress-bar'), cancel: $<HTMLButtonElement>('cancel') },
    {
      run: (p) => {
        const id = store.state.currentId;
        if (id !== null) serial(() => runSegmentation(id, p));
      },
      cancel: () => client.cancel(),
    },
  );

  const plots = new TeachingPlots(
    {
      decision: $('plot-decision'),
      weights: $('plot-weights'),
      similarity: $('plot-similarity'),
      energy: $('plot-energy'),
      cut: $('plot-cut'),
      space: $('plot-space'),
    },
    (frame) => store.set({ hoverFrame: frame }),
    (k) => {
      // As if the user had typed k into Clusters and pressed Run.
      const id = store.state.currentId;
      if (id === null || store.state.busy) return;
      const p = { ...params.read(), clusters: k };
      params.show(p);
      serial(() => runSegmentation(id, p));
    },
    seekTo,
  );

  // User actions that talk to the engine run one after another, so a drop during a run waits for
  // it instead of interleaving progress and status messages. (Cancel is not queued.)
  let queue: Promise<unknown> = Promise.resolve();
  const serial = (task: () => Promise<unknown>): void => {
    queue = queue.then(task).catch((e) => addError(errorMessage(e)));
  };

  // ---------------------------------------------------------------- helpers
  const frames = () => currentEntry(store.state)?.motion.info.frames ?? 0;
  const fps = () => currentEntry(store.state)?.motion.info.fps ?? 30;

  function setPlayback(playback: PlaybackState): void {
    const n = frames();
    store.set({ playback, view: n ? followPlayhead(store.state.view, n, playback.frame) : store.state.view });
  }

  function seekTo(frame: number): void {
    setPlayback(seek(store.state.playback, frame, frames()));
  }

  function withSegment(i: number, fn: (s: { start: number; end: number }) => void): void {
    const s = currentEntry(store.state)?.segments[i];
    if (s) fn(s);
  }

  function showErrors(errors: string[]): void {
    store.set({ errors });
  }

  function addError(message: string): void {
    store.set({ errors: [...store.state.errors, message] });
  }

  function addMotion(motion: LoadedMotion, files: string[]): void {
    const entry: MotionEntry = {
      motion,
      files,
      params: params.read(),
      result: null,
      segments: [], // until the first segmentation finishes
      names: [],
      truth: null,
      paper: null,
      scores: null,
      edited: false,
      history: emptyHistory(),
    };
    store.set({ motions: [...store.state.motions, entry] });
  }

  function selectMotion(id: number | null): void {
    const entry = store.state.motions.find((m) => m.motion.id === id) ?? null;
    store.set({
      currentId: entry ? id : null,
      playback: { ...store.state.playback, frame: 0, playing: false, range: null },
      view: fullView(entry?.motion.info.frames ?? 1),
      hoverFrame: null,
    });
    if (entry) params.show(entry.params);
  }

  // ---------------------------------------------------------------- engine calls
  async function runSegmentation(id: number, p: SegmentParams = params.read()): Promise<void> {
    const entry = store.state.motions.find((m) => m.motion.id === id);
    if (!entry) return;
    const name = entry.motion.name;
    store.set({ busy: { task: `Segmenting ${name}`, stage: 'features', fraction: 0, cancellable: true }, status: `Segmenting ${name}…` });
    statusEl.dataset.state = 'running';
    try {
      const result = await client.segment(id, p, (progress) => {
        store.set({ busy: { task: `Segmenting ${name}`, stage: progress.stage, fraction: progress.fraction, cancellable: true } });
      });
      store.updateMotion(id, (m) => ({ ...m, params: p, result, segments: result.segments.map((s) => ({ ...s })), names: [], paper: null, scores: null, edited: false, history: emptyHistory() }));
      let comparison = '';
      if (params.comparesWithPaper() && p.method !== 'paper') {
        const task = `Segmenting ${name} as the paper published it`;
        store.set({ busy: { task, stage: 'features', fraction: 0, cancellable: true } });
        try {
          const paper = await client.segment(id, { ...p, method: 'paper' }, (progress) => {
            store.set({ busy: { task, stage: progress.stage, fraction: progress.fraction, cancellable: true } });
          });
          store.updateMotion(id, (m) => (m.result === result ? { ...m, paper: paper.segments } : m));
        } catch (e) {
          if (!isCancel(e)) throw e;
          comparison = ' (the paper’s run was cancelled)';
        }
      }
      store.set({ busy: null });
      await evaluateEntry(id);
      finishStatus();
      if (comparison) store.set({ status: store.state.status + comparison });
    } catch (e) {
      store.set({ busy: null });
      if (isCancel(e)) store.set({ status: `Cancelled; ${name} keeps its previous result` });
      else {
        addError(errorMessage(e));
        store.set({ status: `Segmentation of ${name} failed` });
      }
      statusEl.dataset.state = isCancel(e) ? 'cancelled' : 'failed';
    }
  }

  const evaluations = new Map<number, number>(); // motion id -> latest scoring request
  async function evaluateEntry(id: number): Promise<void> {
    const entry = store.state.motions.find((m) => m.motion.id === id);
    if (!entry?.truth || !entry.result) return;
    const ticket = (evaluations.get(id) ?? 0) + 1;
    evaluations.set(id, ticket);
    const { truth, motion } = entry;
    const score = (segments: Segment[]) => client.evaluate(segments, truth.csv, truth.name, motion.info.frames, motion.info.fps);
    try {
      const [final, initial, aca, paper] = await Promise.all([
        score(entry.segments),
        score(entry.result.initial.segments),
        refined(entry.result.params) ? score(entry.result.aca.segments) : undefined,
        entry.paper ? score(entry.paper) : undefined,
      ]);
      if (ticket !== evaluations.get(id)) return; // a newer edit is being scored
      store.updateMotion(id, (m) =>
        m.segments === entry.segments && m.truth === truth && m.paper === entry.paper ? { ...m, scores: { final, initial, aca, paper } } : m,
      );
    } catch (e) {
      if (!isCancel(e)) addError(errorMessage(e));
    }
  }

  let evaluateTimer = 0;
  function scheduleEvaluate(id: number): void {
    clearTimeout(evaluateTimer);
    evaluateTimer = window.setTimeout(() => void evaluateEntry(id), 120);
  }

  async function loadLabels(file: File, id: number): Promise<void> {
    const text = await readText(file);
    let csv: string;
    let segments;
    if (/\.json$/i.test(file.name)) {
      segments = parseSegmentsJson(text, file.name);
      csv = truthToCsv(segments);
    } else {
      csv = text;
      segments = await client.parseLabels(csv, file.name);
    }
    const entry = store.state.motions.find((m) => m.motion.id === id);
    if (!entry) return;
    const n = entry.motion.info.frames;
    const past = segments.find((s) => s.end > n);
    if (past) {
      throw new Error(`${file.name}: a segment ends at frame ${past.end} (1-based), past the last frame of ${entry.motion.name} (${n}); is it the labels of another take?`);
    }
    store.updateMotion(id, (m) => ({ ...m, truth: { name: file.name, csv, segments }, scores: null }));
    await evaluateEntry(id);
  }

  async function handleFiles(files: File[]): Promise<void> {
    const plan = planLoad(files, rememberedSkeleton);
    showErrors(plan.errors);
    rememberedSkeleton = plan.skeleton;
    const loaded: (number | null)[] = [];
    for (const m of plan.motions) {
      try {
        store.set({ busy: { task: `Loading ${m.name}`, stage: '', fraction: 0, cancellable: false }, status: `Loading ${m.name}…` });
        statusEl.dataset.state = 'loading';
        // Bytes, not text: clips in the take's own format are cut from them as they are.
        const data = await Promise.all(m.files.map(readBytes));
        const motion = await client.loadMotion(m.files.map((f, i) => ({ name: f.name, data: data[i] })));
        addMotion(motion, m.files.map((f) => f.name));
        loaded.push(motion.id);
      } catch (e) {
        loaded.push(null);
        if (!isCancel(e)) addError(errorMessage(e));
      }
    }
    store.set({ busy: null });
    const first = loaded.find((id): id is number => id !== null);
    if (first !== undefined) selectMotion(first);
    for (const l of plan.labels) {
      const target = l.motion === null ? store.state.currentId : (loaded[l.motion] ?? null);
      if (target === null) {
        addError(`${l.file.name}: no motion to apply these labels to; open a motion first`);
        continue;
      }
      try {
        await loadLabels(l.file, target);
      } catch (e) {
        if (!isCancel(e)) addError(errorMessage(e));
      }
    }
    for (const id of loaded) if (id !== null) await runSegmentation(id);
    if (first === undefined) {
      finishStatus();
      // A skeleton on its own is kept for the AMC files that follow; say so instead of doing nothing.
      if (plan.motions.length === 0 && plan.labels.length === 0 && plan.errors.length === 0 && plan.skeleton) {
        store.set({ status: `Skeleton ${plan.skeleton.name} kept: now open its .amc motions` });
      }
    }
  }

  async function loadSample(): Promise<void> {
    store.set({ busy: { task: 'Loading the sample', stage: '', fraction: 0, cancellable: false }, status: 'Loading the sample…' });
    try {
      const sample = await client.synth(1);
      const motion = await client.loadMotion([{ name: 'sample.bvh', data: sample.bvh }]);
      addMotion(motion, ['sample.bvh']);
      selectMotion(motion.id);
      const segments = await client.parseLabels(sample.labels, 'sample-labels.csv');
      store.updateMotion(motion.id, (m) => ({ ...m, truth: { name: 'sample-labels.csv', csv: sample.labels, segments } }));
      store.set({ busy: null });
      await runSegmentation(motion.id);
    } catch (e) {
      store.set({ busy: null, status: 'The sample could not be loaded' });
      if (!isCancel(e)) addError(errorMessage(e));
    }
  }

  function finishStatus(): void {
    const entry = currentEntry(store.state);
    store.set({ status: entry ? statusText(entry) : 'Open a BVH file, or an ASF with its AMC files, to start' });
    statusEl.dataset.state = entry?.result ? 'done' : 'idle';
  }

  // ---------------------------------------------------------------- edits
  // Every hand edit goes through here, so that it can be undone: `change` makes the new entry,
  // and `before` (default: the entry as it is) is what undo brings back.
  function recordEdit(id: number, change: (entry: MotionEntry) => MotionEntry, before?: EditSnapshot): void {
    store.updateMotion(id, (m) => {
      const next = change(m);
      return { ...next, history: historyAfterEdit(m.history, before ?? snapshotOf(m), snapshotOf(next)) };
    });
    finishStatus();
    scheduleEvaluate(id);
  }

  function edit(change: (segments: MotionEntry['segments']) => MotionEntry['segments']): void {
    const entry = currentEntry(store.state);
    if (!entry?.result) return;
    const segments = change(entry.segments);
    if (!coversExactly(segments, entry.motion.info.frames)) return; // never accept a broken tiling
    recordEdit(entry.motion.id, (m) => ({ ...m, segments, edited: true }));
  }

  // While a cut is dragged the segments follow the pointer; the drag is one edit when it ends.
  let dragStart: { segments: MotionEntry['segments']; snapshot: EditSnapshot } | null = null;
  function dragCut(index: number, frame: number, done: boolean): void {
    const entry = currentEntry(store.state);
    if (!entry?.result) return;
    dragStart ??= { segments: entry.segments, snapshot: snapshotOf(entry) };
    const segments = moveCut(dragStart.segments, index, frame);
    if (!done) {
      store.updateMotion(entry.motion.id, (m) => ({ ...m, segments }));
      return;
    }
    const before = dragStart.snapshot;
    const moved = segments.some((s, i) => s.start !== dragStart!.segments[i].start);
    dragStart = null;
    // A cut dropped where it was picked up is no edit (and no undo step).
    recordEdit(entry.motion.id, (m) => ({ ...m, segments, edited: before.edited || moved }), before);
  }

  function rename(cluster: number, name: string): void {
    const entry = currentEntry(store.state);
    if (!entry) return;
    const names = [...entry.names];
    names[cluster] = name;
    recordEdit(entry.motion.id, (m) => ({ ...m, names }));
  }

  function stepHistory(direction: 'undo' | 'redo'): void {
    const entry = currentEntry(store.state);
    if (!entry?.result) return;
    const step = (direction === 'undo' ? undoEdit : redoEdit)(entry.history, snapshotOf(entry));
    if (!step) return;
    store.updateMotion(entry.motion.id, (m) => ({ ...withSnapshot(m, step.snapshot), history: step.history }));
    finishStatus();
    scheduleEvaluate(entry.motion.id);
  }

  // ---------------------------------------------------------------- export
  function exportDoc() {
    const entry = currentEntry(store.state);
    if (!entry?.result) return null;
    // Cluster ids are renumbered 0..k-1 so the file has no gaps left by merges.
    const compact = compactClusters(entry.segments, clusterNames(entry));
    const doc: SegmentExport = {
      motion: entry.motion.name,
      frames: entry.motion.info.frames,
      fps: entry.motion.info.fps,
      segments: compact.segments,
      names: compact.names,
      madeBy: { command: segmentCommand(entry.files, entry.params, defaultParams()), params: entry.result.params, edited: entry.edited },
      // In pipeline order; a stage not run (aca without the refinement, paper without the comparison) is left out.
      ...(entry.truth && entry.scores
        ? { scores: { truth: entry.truth.name, stages: { initial: entry.scores.initial, aca: entry.scores.aca, final: entry.scores.final, paper: entry.scores.paper } } }
        : {}),
    };
    return { entry, doc };
  }
  $('export-json').addEventListener('click', () => {
    const x = exportDoc();
    if (x) downloadText(segmentsToJson(x.doc), exportFileName(x.entry.motion.name, '-segments.json'), 'application/json');
  });
  $('export-csv').addEventListener('click', () => {
    const x = exportDoc();
    if (x) downloadText(segmentsToCsv(x.doc), exportFileName(x.entry.motion.name, '-segments.csv'), 'text/csv');
  });
  const clipsInPlace = $<HTMLInputElement>('clips-in-place');
  const clipsKeepFormat = $<HTMLInputElement>('clips-keep-format');
  // Clips: the engine cuts the take it holds and names the files as `motionseg clips` does, and
  // zips them with the segments CSV (the index of what came from where) for the page to save.
  async function exportClips(only?: number): Promise<void> {
    const x = exportDoc();
    if (!x) return;
    const name = x.entry.motion.name;
    const options = { inPlace: clipsInPlace.checked, keepFormat: clipsKeepFormat.checked };
    store.set({ status: only === undefined ? `Writing the clips of ${name}…` : `Writing clip ${only + 1} of ${name}…` });
    const ranges = clipRanges(x.doc);
    try {
      if (only !== undefined) {
        const [file] = await client.clips(x.entry.motion.id, ranges, options, only);
        downloadBlob(new Blob([file.data as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }), file.name);
      } else {
        const index = { name: exportFileName(name, '-segments.csv'), text: segmentsToCsv(x.doc) };
        const zip = await client.clipsZip(x.entry.motion.id, ranges, options, [index]);
        downloadBlob(new Blob([zip], { type: 'application/zip' }), exportFileName(name, '-clips.zip'));
      }
    } catch (e) {
      store.set({ status: `The clips of ${name} could not be written` });
      throw e;
    }
    const count = only === undefined ? ranges.length : 1;
    const how = [options.inPlace && 'in place', options.keepFormat && 'in its own format'].filter(Boolean).join(', ');
    store.set({ status: `${count} clip${count === 1 ? '' : 's'} of ${name} saved${how ? ` (${how})` : ''}` });
  }
  $('export-clips').addEventListener('click', () => serial(() => exportClips()));
  $('export-png').addEventListener('click', async () => {
    const entry = currentEntry(store.state);
    const blob = await timeline.toPng();
    if (entry && blob) downloadBlob(blob, exportFileName(entry.motion.name, '-timeline.png'));
  });

  // ---------------------------------------------------------------- controls
  onFilesPicked($<HTMLInputElement>('file-input'), (files) => serial(() => handleFiles(files)));
  onFilesPicked($<HTMLInputElement>('labels-input'), (files) => serial(async () => {
    const id = store.state.currentId;
    showErrors([]);
    if (id === null) return addError(`${files[0].name}: open a motion before its labels`);
    try {
      await loadLabels(files[0], id);
    } catch (e) {
      if (!isCancel(e)) addError(errorMessage(e));
    }
  }));
  enableDrop($('drop-overlay'), (files) => serial(() => handleFiles(files)));
  $('error-dismiss').addEventListener('click', () => showErrors([]));
  $('load-sample').addEventListener('click', () => serial(() => loadSample()));
  $<HTMLSelectElement>('motion-select').addEventListener('change', (e) => {
    selectMotion(Number((e.target as HTMLSelectElement).value));
    finishStatus();
  });
  $('close-motion').addEventListener('click', async () => {
    const id = store.state.currentId;
    if (id === null) return;
    const rest = store.state.motions.filter((m) => m.motion.id !== id);
    store.set({ motions: rest });
    selectMotion(rest.length ? rest[rest.length - 1].motion.id : null);
    finishStatus();
    try {
      await client.releaseMotion(id);
    } catch (e) {
      if (!isCancel(e)) addError(errorMessage(e));
    }
  });
  $('reset-params').addEventListener('click', () => params.reset());

  $('play').addEventListener('click', () => setPlayback(togglePlay(store.state.playback, frames())));
  $('step-back').addEventListener('click', () => setPlayback(step(store.state.playback, -1, frames())));
  $('step-forward').addEventListener('click', () => setPlayback(step(store.state.playback, 1, frames())));
  $('prev-cut').addEventListener('click', () => jumpCut(-1));
  $('next-cut').addEventListener('click', () => jumpCut(1));
  const speed = $<HTMLInputElement>('speed');
  speed.addEventListener('input', () => {
    const pb = store.state.playback;
    setPlayback({ ...pb, rate: Math.sign(pb.rate || 1) * clampSpeed(Number(speed.value)) });
  });
  const loop = $<HTMLInputElement>('loop');
  loop.addEventListener('change', () => setPlayback({ ...store.state.playback, loop: loop.checked }));
  $('clear-range').addEventListener('click', () => setPlayback({ ...store.state.playback, range: null }));
  const follow = $<HTMLInputElement>('follow-root');
  follow.addEventListener('change', () => {
    viewer.setFollowRoot(follow.checked);
    store.set({ followRoot: follow.checked });
  });
  $('reset-camera').addEventListener('click', () => viewer.resetCamera());
  $('zoom-in').addEventListener('click', () => timeline.zoomBy(0.5));
  $('zoom-out').addEventListener('click', () => timeline.zoomBy(2));
  $('zoom-fit').addEventListener('click', () => store.set({ view: fullView(frames()) }));
  $('split').addEventListener('click', () => edit((s) => splitAt(s, Math.floor(store.state.playback.frame))));
  $('snap-cuts').addEventListener('click', () => {
    const motion = currentEntry(store.state)?.result?.teaching.motionAmount;
    if (motion) edit((s) => snapCutsToStillness(s, motion, Math.round(SNAP_REACH_SECONDS * fps())));
  });
  $('undo').addEventListener('click', () => stepHistory('undo'));
  $('redo').addEventListener('click', () => stepHistory('redo'));
  $('undo-edits').addEventListener('click', () => {
    const entry = currentEntry(store.state);
    if (!entry?.result) return;
    recordEdit(entry.motion.id, (m) => ({ ...m, segments: m.result!.segments.map((s) => ({ ...s })), edited: false }));
  });

  function jumpCut(direction: -1 | 1): void {
    const entry = currentEntry(store.state);
    if (!entry) return;
    const f = Math.floor(store.state.playback.frame);
    const target = direction > 0 ? (nextCut(entry.segments, f) ?? frames() - 1) : previousCut(entry.segments, f);
    seekTo(target);
  }

  document.addEventListener('keydown', (e) => {
    const target = e.target as HTMLElement;
    // Typing in a field, or Space/Enter on a focused control, keeps its usual meaning (a text
    // field's Ctrl+Z undoes its own typing).
    if (target.closest('input:not([type=range]):not([type=checkbox]), select, textarea, [contenteditable]')) return;
    if ((e.ctrlKey || e.metaKey) && !e.altKey && /^[zy]$/i.test(e.key)) {
      stepHistory(e.key.toLowerCase() === 'y' || e.shiftKey ? 'redo' : 'undo');
      e.preventDefault();
      return;
    }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if ((e.key === ' ' || e.key === 'Enter') && target.closest('button, .button, summary, input')) return;
    const pb = store.state.playback;
    const n = frames();
    const second = Math.max(1, Math.round(fps()));
    switch (e.key) {
      case ' ': setPlayback(togglePlay(pb, n)); break;
      case 'ArrowLeft': setPlayback(step(pb, e.shiftKey ? -second : -1, n)); break;
      case 'ArrowRight': setPlayback(step(pb, e.shiftKey ? second : 1, n)); break;
      case 'j': case 'J': setPlayback(transportKey(pb, 'j')); break;
      case 'k': case 'K': setPlayback(transportKey(pb, 'k')); break;
      case 'l': case 'L': setPlayback(transportKey(pb, 'l')); break;
      case '[': jumpCut(-1); break;
      case ']': jumpCut(1); break;
      case 'Home': setPlayback(seek(pb, 0, n)); break;
      case 'End': setPlayback(seek(pb, n - 1, n)); break;
      case '+': case '=': store.set({ view: zoomAt(store.state.view, n, pb.frame, 0.5) }); break;
      case '-': case '_': store.set({ view: zoomAt(store.state.view, n, pb.frame, 2) }); break;
      case '0': store.set({ view: fullView(n) }); break;
      case 's': case 'S': edit((s) => splitAt(s, Math.floor(pb.frame))); break;
      case 'm': case 'M': {
        const entry = currentEntry(store.state);
        if (entry) {
          const i = segmentIndexAt(entry.segments, Math.floor(pb.frame));
          edit((s) => mergeWithNext(s, i));
        }
        break;
      }
      default: return;
    }
    e.preventDefault();
  });

  // ---------------------------------------------------------------- playback clock
  let raf = 0;
  let lastTime = 0;
  const tick = (time: number) => {
    const state = store.state;
    if (!state.playback.playing || !currentEntry(state)) {
      raf = 0;
      return;
    }
    const dt = lastTime ? (time - lastTime) / 1000 : 0;
    lastTime = time;
    setPlayback(advance(state.playback, dt, fps(), frames()));
    raf = requestAnimationFrame(tick);
  };

  // ---------------------------------------------------------------- rendering
  const motionSelect = $<HTMLSelectElement>('motion-select');
  const counter = $('frame-counter');
  const badge = $('segment-badge');
  const playButton = $('play');
  const speedValue = $('speed-value');
  const loopRange = $('loop-range');
  const clearRange = $('clear-range');
  const errorBox = $('error');
  const errorList = $('error-list');
  let shownEntry: MotionEntry | null = null;
  let shownMotion: LoadedMotion | null = null;

  function render(state: AppState, previous: AppState): void {
    const entry = currentEntry(state);
    const frameCount = entry?.motion.info.frames ?? 0;

    if (state.motions !== previous.motions || state.currentId !== previous.currentId) {
      motionSelect.replaceChildren(
        ...state.motions.map((m) => {
          const option = document.createElement('option');
          option.value = String(m.motion.id);
          option.textContent = `${m.motion.name} (${m.motion.info.frames} fr, ${m.motion.info.format})`;
          option.selected = m.motion.id === state.currentId;
          return option;
        }),
      );
      motionSelect.disabled = state.motions.length === 0;
      $<HTMLButtonElement>('close-motion').disabled = !entry;
    }

    if (entry !== shownEntry) {
      if (entry?.motion !== shownMotion) {
        viewer.setMotion(entry?.motion ?? null);
        shownMotion = entry?.motion ?? null;
      }
      const colours = entry ? entryColours(entry) : null;
      if (entry && colours) {
        const names = clusterNames(entry);
        table.render({ segments: entry.segments, names, slots: colours.final, fps: entry.motion.info.fps });
        if (entry.result) plots.setModel({ result: entry.result, segments: entry.segments, slots: colours.final, truthCuts: truthCuts(entry) });
        else plots.setModel(null);
      } else {
        table.render(null);
        plots.setModel(null);
      }
      renderTierLegend(entry);
      renderMetrics($('metrics'), entry?.scores ?? null, entry?.truth?.name ?? null, Boolean(entry?.truth && entry.result));
      for (const id of ['export-json', 'export-csv', 'export-png', 'export-clips']) $<HTMLButtonElement>(id).disabled = !entry?.result;
      params.showWindows(entry?.result ? { windows: entry.result.initial.windows.length, seconds: entry.result.frames / entry.result.fps } : null);
      $<HTMLButtonElement>('undo-edits').disabled = !entry?.edited;
      $<HTMLButtonElement>('undo').disabled = !entry?.result || entry.history.past.length === 0;
      $<HTMLButtonElement>('redo').disabled = !entry?.result || entry.history.future.length === 0;
      statusEl.dataset.motion = entry?.motion.name ?? '';
      shownEntry = entry;
    }

    // Frame-dependent parts.
    const pb = state.playback;
    const frame = Math.floor(pb.frame);
    if (entry) {
      viewer.setFrame(frame);
      const i = segmentIndexAt(entry.segments, frame);
      table.setCurrent(i);
      const colours = entryColours(entry);
      const seg = entry.segments[i];
      if (seg) {
        viewer.setBoneColour(slotColour(colours.final[seg.cluster] ?? -1));
        badge.textContent = `#${i + 1} ${clusterNames(entry)[seg.cluster] ?? ''}`;
      } else badge.textContent = '';
      counter.textContent = `frame ${frame} / ${frameCount - 1} · ${formatTime(frame, entry.motion.info.fps)} / ${formatTime(frameCount, entry.motion.info.fps)}`;
    } else {
      counter.textContent = 'frame – / –';
      badge.textContent = '';
    }
    if (pb.playing !== previous.playback.playing || pb.rate !== previous.playback.rate) {
      playButton.textContent = pb.playing ? '❚❚' : '▶';
      playButton.setAttribute('aria-label', pb.playing ? 'Pause' : 'Play');
      speed.value = String(Math.abs(pb.rate));
      speedValue.textContent = `${pb.rate < 0 ? '−' : ''}${Math.abs(pb.rate).toFixed(1)}×`;
      if (pb.playing && !raf) {
        lastTime = 0;
        raf = requestAnimationFrame(tick);
      }
    }
    if (pb.range !== previous.playback.range || pb.loop !== previous.playback.loop) {
      loop.checked = pb.loop;
      loopRange.textContent = pb.range ? `range ${pb.range.start}–${pb.range.end - 1}` : 'whole motion';
      clearRange.hidden = !pb.range;
    }

    if (entry) {
      const colours = entryColours(entry);
      const tiers: Tier[] = [
        {
          id: 'final',
          title: entry.edited ? 'Result*' : 'Result',
          segments: entry.segments,
          slots: colours.final,
          names: clusterNames(entry),
          editable: Boolean(entry.result),
          // Where each cut came from, until the user moves cuts themselves (without the
          // refinement nothing moved).
          acaSegments: entry.edited || !entry.result || !refined(entry.result.params) ? undefined : entry.result.aca.segments,
          scores: entry.scores?.final ?? null,
        },
      ];
      if (entry.result) {
        tiers.push({
          id: 'initial',
          title: 'CFSFDP',
          segments: entry.result.initial.segments,
          slots: colours.initial,
          names: initialNames(entry),
          windowStarts: entry.result.initial.windows,
        });
      }
      if (entry.paper) {
        tiers.push({
          id: 'paper',
          title: 'Paper',
          segments: entry.paper,
          slots: colours.paper,
          names: paperNames(entry),
          scores: entry.scores?.paper ?? null,
        });
      }
      if (entry.truth) {
        tiers.push({
          id: 'truth',
          title: 'Truth',
          segments: truthTier(entry),
          slots: colours.truth,
          names: entry.scores?.final.labels ?? [...new Set(entry.truth.segments.map((t) => t.label))],
          scores: entry.scores?.final ?? null,
        });
      }
      timeline.update({ frames: frameCount, fps: entry.motion.info.fps, view: state.view, tiers, playhead: pb.frame, hoverFrame: state.hoverFrame, range: pb.range });
    } else {
      timeline.update({ frames: 0, fps: 30, view: state.view, tiers: [], playhead: 0, hoverFrame: null, range: null });
    }

    if (state.hoverFrame !== previous.hoverFrame) plots.highlight(state.hoverFrame);
    if (state.busy !== previous.busy) params.setBusy(state.busy);
    if (state.status !== previous.status) statusEl.textContent = state.status;
    if (state.errors !== previous.errors) {
      errorList.replaceChildren(...state.errors.map((m) => Object.assign(document.createElement('li'), { textContent: m })));
      errorBox.hidden = state.errors.length === 0;
    }
  }

  /** Why the initial tier can have fewer clusters than the decision graph has centres. */
  function fewerThanCentres(result: SegmentationResult): string {
    const centres = result.teaching.centers.length;
    const clusters = new Set(result.initial.segments.map((s) => s.cluster)).size;
    if (clusters >= centres) return '';
    return ` (from ${centres} centres: clusters that take turns or mirror each other are merged, segments under 0.5 s absorbed)`;
  }

  /** The tiers in words: the canvas is not readable by screen readers (or tests). */
  function renderTierLegend(entry: MotionEntry | null): void {
    const line = (id: string, title: string, text: string | null) => {
      const li = $(id);
      li.replaceChildren();
      if (text === null) return;
      const b = document.createElement('b');
      b.textContent = `${title}: `;
      li.append(b, text);
    };
    const count = (segments: readonly { cluster: number }[], noun: string) =>
      `${segments.length} segments, ${new Set(segments.map((s) => s.cluster)).size} ${noun}`;
    line('tier-final', entry?.edited ? 'Result (edited)' : 'Result', entry?.result ? count(entry.segments, 'clusters') : entry ? 'not segmented yet' : null);
    line('tier-initial', 'CFSFDP initial', entry?.result ? count(entry.result.initial.segments, 'clusters') + fewerThanCentres(entry.result) : null);
    line('tier-paper', 'Paper as published', entry?.paper ? count(entry.paper, 'clusters') : null);
    line('tier-truth', 'Truth', entry?.truth ? `${entry.truth.name}, ${entry.truth.segments.length} segments, ${new Set(entry.truth.segments.map((t) => t.label)).size} labels` : null);
  }

  store.subscribe(render);
  params.show(defaultParams());
  render(store.state, { ...store.state, errors: [''], status: '', busy: { task: '', stage: '', fraction: 0, cancellable: false } });
  serial(() => loadSample());
}

start().catch((e) => {
  const box = document.getElementById('error');
  const list = document.getElementById('error-list');
  if (box && list) {
    list.textContent = `The studio could not start: ${errorMessage(e)}`;
    box.hidden = false;
  }
  throw e;
});
