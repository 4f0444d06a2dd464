// Playback clock and transport keys, free of the DOM.
//
// `frame` is a fractional original frame (0-based); the viewer shows floor(frame). `rate` is the
// signed speed in multiples of real time (negative plays backwards). A range, when set, bounds
// playback: with `loop` it wraps, otherwise playback stops at its end (used by "play segment").

export const MIN_SPEED = 0.1;
export const MAX_SPEED = 4;

export interface PlaybackState {
  frame: number;
  playing: boolean;
  rate: number;
  range: { start: number; end: number } | null; // frames, end exclusive
  loop: boolean;
}

export function initialPlayback(): PlaybackState {
  return { frame: 0, playing: false, rate: 1, range: null, loop: false };
}

export function clampSpeed(speed: number): number {
  if (!Number.isFinite(speed)) return 1;
  return Math.min(MAX_SPEED, Math.max(MIN_SPEED, Math.abs(speed)));
}

function bounds(state: PlaybackState, frames: number): { lo: number; hi: number } {
  const lo = state.range ? Math.max(0, state.range.start) : 0;
  const hi = state.range ? Math.min(frames, state.range.end) : frames;
  return hi > lo ? { lo, hi } : { lo: 0, hi: frames };
}

/** Advances the clock by dt seconds of wall time. */
export function advance(state: PlaybackState, dtSeconds: number, fps: number, frames: number): PlaybackState {
  if (!state.playing || frames <= 0 || fps <= 0) return state;
  const dt = Math.min(Math.max(0, dtSeconds), 0.25); // a background tab must not jump minutes ahead
  const { lo, hi } = bounds(state, frames);
  const last = hi - 1;
  let frame = state.frame + dt * fps * state.rate;
  let playing: boolean = state.playing;
  if (frame > last + 0.999 || frame < lo) {
    if (state.loop) {
      const span = hi - lo;
      frame = lo + ((((frame - lo) % span) + span) % span);
    } else {
      frame = state.rate > 0 ? last : lo;
      playing = false;
    }
  }
  return { ...state, frame, playing };
}

/**
 * J/K/L as in video editors: L plays forward, and again doubles the speed (up to MAX_SPEED);
 * J the same backwards; K pauses, and a reverse speed goes back to 1x forward (so that play, or
 * Space, after J then K plays forward, as after a pause in a video editor). Pressing the opposite
 * direction starts again at 1x.
 */
export function transportKey(state: PlaybackState, key: 'j' | 'k' | 'l'): PlaybackState {
  if (key === 'k') return { ...state, playing: false, rate: state.rate < 0 ? 1 : state.rate };
  const dir = key === 'l' ? 1 : -1;
  if (state.playing && Math.sign(state.rate) === dir) {
    return { ...state, rate: dir * Math.min(MAX_SPEED, Math.abs(state.rate) * 2) };
  }
  return { ...state, playing: true, rate: dir };
}

export function togglePlay(state: PlaybackState, frames: number): PlaybackState {
  if (state.playing) return { ...state, playing: false };
  // At the end of a non-looping run, play restarts from its beginning.
  const { lo, hi } = bounds(state, frames);
  let frame = state.frame;
  if (!state.loop && state.rate > 0 && frame >= hi - 1) frame = lo;
  if (!state.loop && state.rate < 0 && frame <= lo) frame = hi - 1;
  return { ...state, frame, playing: true, rate: state.rate === 0 ? 1 : state.rate };
}

/** Moves to a frame (clamped) and pauses, as a step or a seek does. */
export function seek(state: PlaybackState, frame: number, frames: number, keepPlaying = false): PlaybackState {
  const f = Math.min(Math.max(0, Math.round(frame)), Math.max(0, frames - 1));
  return { ...state, frame: f, playing: keepPlaying && state.playing };
}

export function step(state: PlaybackState, delta: number, frames: number): PlaybackState {
  return seek(state, Math.floor(state.frame) + delta, frames);
}

/** "Play segment": plays [start, end) once from its start and stops at its end. */
export function playRange(state: PlaybackState, start: number, end: number, loop = false): PlaybackState {
  return { ...state, range: { start, end }, loop, frame: start, playing: true, rate: Math.abs(state.rate) || 1 };
}

/** "m:ss.mmm" for a 0-based frame at fps. */
export function formatTime(frame: number, fps: number): string {
  const t = fps > 0 ? Math.max(0, frame) / fps : 0;
  const minutes = Math.floor(t / 60);
  const rest = t - minutes * 60;
  return `${minutes}:${rest.toFixed(3).padStart(6, '0')}`;
}
