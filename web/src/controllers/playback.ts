// Playing the take: the transport, the clock, the cut jumps and the keyboard.

import { advance, clampSpeed, playRange, seek, step, togglePlay, transportKey, type PlaybackState } from '../app/playback';
import { currentEntry } from '../app/store';
import { followPlayhead, fullView, nextCut, previousCut, zoomAt } from '../app/timeline-model';
import type { Timeline } from '../views/timeline';
import type { SkeletonViewer } from '../views/viewer';
import type { EditingController } from './editing';
import { element as $, type Studio } from './studio';

export class PlaybackController {
  private raf = 0;
  private lastTime = 0;

  constructor(private readonly studio: Studio) {}

  private get state(): PlaybackState {
    return this.studio.store.state.playback;
  }

  set(playback: PlaybackState): void {
    const { store } = this.studio;
    const n = this.studio.frames();
    store.set({ playback, view: n ? followPlayhead(store.state.view, n, playback.frame) : store.state.view });
  }

  seekTo(frame: number): void {
    this.set(seek(this.state, frame, this.studio.frames()));
  }

  toggle(): void {
    this.set(togglePlay(this.state, this.studio.frames()));
  }

  stepBy(frames: number): void {
    this.set(step(this.state, frames, this.studio.frames()));
  }

  /** A range picked on the timeline (Shift+drag): it loops when played, from its start. */
  selectRange(start: number, end: number): void {
    this.set({ ...this.state, range: { start, end }, loop: true, frame: start });
  }

  /** Plays [start, end) once, or over and over. */
  playRange(start: number, end: number, loop: boolean): void {
    this.set(playRange(this.state, start, end, loop));
  }

  jumpCut(direction: -1 | 1): void {
    const entry = currentEntry(this.studio.store.state);
    if (!entry) return;
    const f = Math.floor(this.state.frame);
    this.seekTo(direction > 0 ? (nextCut(entry.segments, f) ?? this.studio.frames() - 1) : previousCut(entry.segments, f));
  }

  /** Keeps the clock running while the take plays (the renderer calls it when playing starts). */
  startClock(): void {
    if (this.raf) return;
    this.lastTime = 0;
    this.raf = requestAnimationFrame(this.tick);
  }

  private readonly tick = (time: number): void => {
    const state = this.studio.store.state;
    if (!state.playback.playing || !currentEntry(state)) {
      this.raf = 0;
      return;
    }
    const dt = this.lastTime ? (time - this.lastTime) / 1000 : 0;
    this.lastTime = time;
    this.set(advance(state.playback, dt, this.studio.fps(), this.studio.frames()));
    this.raf = requestAnimationFrame(this.tick);
  };

  /** The studio's keys; true when the key was one of them. */
  key(e: KeyboardEvent, editing: EditingController): boolean {
    const { store } = this.studio;
    const pb = this.state;
    const n = this.studio.frames();
    const second = Math.max(1, Math.round(this.studio.fps()));
    switch (e.key) {
      case ' ':
        this.toggle();
        break;
      case 'ArrowLeft':
        this.stepBy(e.shiftKey ? -second : -1);
        break;
      case 'ArrowRight':
        this.stepBy(e.shiftKey ? second : 1);
        break;
      case 'j':
      case 'J':
        this.set(transportKey(pb, 'j'));
        break;
      case 'k':
      case 'K':
        this.set(transportKey(pb, 'k'));
        break;
      case 'l':
      case 'L':
        this.set(transportKey(pb, 'l'));
        break;
      case '[':
        this.jumpCut(-1);
        break;
      case ']':
        this.jumpCut(1);
        break;
      case 'Home':
        this.set(seek(pb, 0, n));
        break;
      case 'End':
        this.set(seek(pb, n - 1, n));
        break;
      case '+':
      case '=':
        store.set({ view: zoomAt(store.state.view, n, pb.frame, 0.5) });
        break;
      case '-':
      case '_':
        store.set({ view: zoomAt(store.state.view, n, pb.frame, 2) });
        break;
      case '0':
        store.set({ view: fullView(n) });
        break;
      case 's':
      case 'S':
        editing.split(pb.frame);
        break;
      case 'm':
      case 'M':
        editing.mergeAt(pb.frame);
        break;
      default:
        return false;
    }
    return true;
  }
}

/** The transport bar, the viewer's camera and the timeline's zoom, wired to the playback. */
export function bindTransport(playback: PlaybackController, viewer: SkeletonViewer, timeline: Timeline, studio: Studio): void {
  const { store } = studio;
  const click = (id: string, action: () => void) => $(id).addEventListener('click', action);
  click('play', () => playback.toggle());
  click('step-back', () => playback.stepBy(-1));
  click('step-forward', () => playback.stepBy(1));
  click('prev-cut', () => playback.jumpCut(-1));
  click('next-cut', () => playback.jumpCut(1));
  const speed = $<HTMLInputElement>('speed');
  speed.addEventListener('input', () => {
    const pb = store.state.playback;
    playback.set({ ...pb, rate: Math.sign(pb.rate || 1) * clampSpeed(Number(speed.value)) });
  });
  const loop = $<HTMLInputElement>('loop');
  loop.addEventListener('change', () => playback.set({ ...store.state.playback, loop: loop.checked }));
  click('clear-range', () => playback.set({ ...store.state.playback, range: null }));
  const follow = $<HTMLInputElement>('follow-root');
  follow.addEventListener('change', () => {
    viewer.setFollowRoot(follow.checked);
    store.set({ followRoot: follow.checked });
  });
  click('reset-camera', () => viewer.resetCamera());
  for (const preset of ['front', 'side', 'top'] as const) click(`view-${preset}`, () => viewer.setView(preset));
  const path = $<HTMLInputElement>('show-path');
  path.addEventListener('change', () => viewer.setShowPath(path.checked));
  viewer.setShowPath(path.checked);
  click('zoom-in', () => timeline.zoomBy(0.5));
  click('zoom-out', () => timeline.zoomBy(2));
  click('zoom-fit', () => store.set({ view: fullView(studio.frames()) }));
}
