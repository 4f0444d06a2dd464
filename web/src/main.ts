// The studio's composition root: creates the client (the WASM module in a Web Worker), the store,
// the views and the controllers, and wires the page's controls to them. Views never call the
// client; controllers do (web/src/controllers/).

import './styles.css';
import { createWorkerClient } from './core/client';
import { currentEntry, Store } from './app/store';
import { EditingController } from './controllers/editing';
import { ExportController } from './controllers/export';
import { bindKeyboard } from './controllers/keys';
import { LibraryController } from './controllers/library';
import { LoadingController } from './controllers/loading';
import { bindTransport, PlaybackController } from './controllers/playback';
import { SegmentationController } from './controllers/segmentation';
import { SessionController } from './controllers/session';
import { createStudio, element as $, errorMessage } from './controllers/studio';
import { enableDrop, onFilesPicked } from './views/file-loading';
import { LibraryPanel } from './views/library-panel';
import { ParamsPanel } from './views/params-panel';
import { bindPlotsPlace } from './views/plots-place';
import { TeachingPlots } from './views/plots';
import { SegmentTable } from './views/segment-table';
import { StudioView } from './views/studio-view';
import { Timeline } from './views/timeline';
import { SkeletonViewer } from './views/viewer';

async function start(): Promise<void> {
  const store = new Store();
  const studio = createStudio(await Promise.resolve(createWorkerClient()), store, $('status'));
  const { serial } = studio;
  // The controllers are made after the views they drive; the views' callbacks reach them late.
  let playback!: PlaybackController, editing!: EditingController, loading!: LoadingController;
  let segmentation!: SegmentationController, exporting!: ExportController;
  const withSegment = (i: number, loop: boolean) => {
    const s = currentEntry(store.state)?.segments[i];
    if (s) playback.playRange(s.start, s.end, loop);
  };

  const viewer = new SkeletonViewer($('viewer'));
  $('viewer-fallback').hidden = viewer.available;
  const timeline = new Timeline($<HTMLCanvasElement>('timeline-canvas'), $('timeline-tooltip'), {
    seek: (frame) => playback.seekTo(frame),
    hover: (frame) => store.set({ hoverFrame: frame }),
    viewChange: (view) => store.set({ view }),
    moveCut: (index, frame, done) => editing.dragCut(index, frame, done),
    selectRange: (start, end) => playback.selectRange(start, end),
    playSegment: (start, end) => playback.playRange(start, end, false),
  });
  const table = new SegmentTable($<HTMLTableSectionElement>('segment-rows'), {
    seek: (frame) => playback.seekTo(frame),
    play: (i) => withSegment(i, false),
    loop: (i) => withSegment(i, true),
    merge: (i) => editing.merge(i),
    rename: (cluster, name) => editing.rename(cluster, name),
    note: (i, text) => editing.note(i, text),
    reassign: (i, cluster) => editing.reassign(i, cluster),
    exportClip: (i) => serial(() => exporting.clips(i)),
  });
  const params = new ParamsPanel(
    $<HTMLFormElement>('params'),
    $('param-fields'),
    { box: $('progress'), stage: $('progress-stage'), bar: $<HTMLProgressElement>('progress-bar'), cancel: $<HTMLButtonElement>('cancel') },
    {
      run: (p) => {
        const id = store.state.currentId;
        if (id !== null) serial(() => segmentation.run(id, p));
      },
      cancel: () => studio.client.cancel(),
    },
    await studio.client.describeParameters(),
  );
  const plots = TeachingPlots.onPage(
    (frame) => store.set({ hoverFrame: frame }),
    (k) => {
      // As if the user had typed k into Clusters and pressed Run.
      const id = store.state.currentId;
      if (id === null || store.state.busy) return;
      const p = { ...params.read(), clusters: k };
      params.show(p);
      serial(() => segmentation.run(id, p));
    },
    (frame) => playback.seekTo(frame),
  );
  bindPlotsPlace();

  playback = new PlaybackController(studio);
  segmentation = new SegmentationController(studio, params);
  editing = new EditingController(studio, segmentation);
  loading = new LoadingController(studio, params, segmentation, await studio.client.fileKinds());
  exporting = new ExportController(studio, timeline, params);
  const session = new SessionController(studio, loading, segmentation, () => params.defaults());
  loading.openProject = (file) => session.openProject(file);

  const click = (id: string, action: () => void) => $(id).addEventListener('click', action);
  onFilesPicked($<HTMLInputElement>('file-input'), (files) => serial(() => loading.openFiles(files)));
  onFilesPicked($<HTMLInputElement>('labels-input'), (files) => serial(() => loading.openLabels(files)));
  enableDrop($('drop-overlay'), (files) => serial(() => loading.openFiles(files)));
  click('error-dismiss', () => studio.showErrors([]));
  click('load-sample', () => serial(() => loading.loadSample()));
  $<HTMLSelectElement>('motion-select').addEventListener('change', (e) => {
    loading.select(Number((e.target as HTMLSelectElement).value));
    studio.finishStatus();
  });
  click('close-motion', () => void loading.close());
  click('reset-params', () => params.reset());
  click('export-json', () => exporting.json());
  click('export-csv', () => exporting.csv());
  click('export-png', () => void exporting.png());
  click('export-eaf', () => exporting.eaf());
  click('export-clips', () => serial(() => exporting.clips()));

  bindTransport(playback, viewer, timeline, studio);
  click('split', () => editing.split(store.state.playback.frame));
  click('snap-cuts', () => editing.snapToStillness());
  click('undo', () => editing.step('undo'));
  click('redo', () => editing.step('redo'));
  click('undo-edits', () => editing.revert());
  click('new-tier', () => editing.newTierFromResult());
  $<HTMLSelectElement>('edit-tier').addEventListener('change', (e) =>
    store.set({ editTier: (e.target as HTMLSelectElement).value as typeof store.state.editTier }),
  );
  $<HTMLInputElement>('tier-label').addEventListener('change', (e) =>
    editing.labelAt(store.state.playback.frame, (e.target as HTMLInputElement).value),
  );
  $<HTMLInputElement>('tier-note').addEventListener('change', (e) =>
    editing.noteAt(store.state.playback.frame, (e.target as HTMLInputElement).value),
  );
  bindKeyboard(playback, editing);

  const library = new LibraryController(studio, segmentation);
  const libraryPanel = new LibraryPanel({
    rename: (behaviour, name) => serial(() => library.rename(behaviour, name)),
    join: (keep, other) => serial(() => library.join(keep, other)),
    select: (behaviour) => library.select(behaviour),
    play: (motionId, start, end) => {
      if (store.state.currentId !== motionId) loading.select(motionId);
      playback.playRange(start, end, false);
    },
  });
  session.openLibrary = (text, name) => library.load(text, name);
  click('library-together', () => serial(() => library.segmentTogether()));
  click('library-labels', () => serial(() => library.fromLabels()));
  click('library-apply', () => serial(() => library.applyToCurrent()));
  click('library-save', () => library.save());
  click('library-undo', () => serial(() => library.undo()));
  onFilesPicked($<HTMLInputElement>('library-input'), (files) =>
    serial(async () => {
      for (const file of files) await library.load(await file.text(), file.name);
    }),
  );

  const view = new StudioView({ viewer, timeline, table, params, plots, library: libraryPanel }, () => playback.startClock());
  store.subscribe((state, previous) => view.render(state, previous));
  params.reset();
  view.render(store.state, { ...store.state, errors: [''], status: '', busy: { task: '', stage: '', fraction: 0, cancellable: false } });
  for (const id of ['session-clear', 'session-notice-clear']) click(id, () => serial(() => session.clear()));
  click('session-save', () => serial(() => session.saveProject()));
  // The session kept from the last visit, else the built-in sample.
  serial(async () => {
    if (!(await session.restore())) await loading.loadSample();
  });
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
