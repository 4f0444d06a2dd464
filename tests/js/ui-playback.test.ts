import { describe, expect, it } from 'vitest';
import {
  advance,
  clampSpeed,
  formatTime,
  initialPlayback,
  playRange,
  seek,
  step,
  togglePlay,
  transportKey,
} from '../../web/src/app/playback';

describe('playback clock', () => {
  it('advances by fps x rate x dt and stops at the end', () => {
    let s = { ...initialPlayback(), playing: true };
    s = advance(s, 0.1, 120, 1000);
    expect(s.frame).toBeCloseTo(12);
    s = advance({ ...s, frame: 995 }, 0.2, 120, 1000);
    expect(s.frame).toBe(999);
    expect(s.playing).toBe(false);
  });

  it('plays backwards and stops at frame 0', () => {
    const s = advance({ ...initialPlayback(), playing: true, rate: -2, frame: 10 }, 0.1, 120, 1000);
    expect(s.frame).toBe(0);
    expect(s.playing).toBe(false);
  });

  it('loops over a range', () => {
    const s = advance({ ...initialPlayback(), playing: true, frame: 195, range: { start: 100, end: 200 }, loop: true }, 0.1, 120, 1000);
    expect(s.playing).toBe(true);
    expect(s.frame).toBeGreaterThanOrEqual(100);
    expect(s.frame).toBeLessThan(120);
  });

  it('plays one segment and stops at its end', () => {
    let s = playRange(initialPlayback(), 100, 200);
    expect(s.frame).toBe(100);
    for (let i = 0; i < 10; i++) s = advance(s, 0.1, 120, 1000);
    expect(s.frame).toBe(199);
    expect(s.playing).toBe(false);
    expect(togglePlay(s, 1000).frame).toBe(100); // play again restarts the segment
  });

  it('caps a long pause between animation frames', () => {
    const s = advance({ ...initialPlayback(), playing: true }, 30, 120, 100000);
    expect(s.frame).toBeCloseTo(30);
  });
});

describe('transport keys', () => {
  it('L, L, L speeds up forward up to 4x; J reverses; K pauses', () => {
    let s = initialPlayback();
    s = transportKey(s, 'l');
    expect([s.playing, s.rate]).toEqual([true, 1]);
    s = transportKey(s, 'l');
    expect(s.rate).toBe(2);
    s = transportKey(transportKey(s, 'l'), 'l');
    expect(s.rate).toBe(4);
    s = transportKey(s, 'j');
    expect(s.rate).toBe(-1);
    s = transportKey(s, 'j');
    expect(s.rate).toBe(-2);
    s = transportKey(s, 'k');
    expect(s.playing).toBe(false);
  });

  it('K after J leaves the speed forward, so play from frame 0 plays forward (#27)', () => {
    let s = transportKey(transportKey({ ...initialPlayback(), frame: 100 }, 'j'), 'k');
    expect([s.playing, s.rate]).toEqual([false, 1]);
    s = togglePlay(seek(s, 0, 1000), 1000);
    expect([s.frame, s.rate, s.playing]).toEqual([0, 1, true]);
    expect(advance(s, 0.1, 120, 1000).frame).toBeCloseTo(12);
    // A forward speed chosen with L (or the slider) is kept over a pause.
    const fast = transportKey(transportKey(transportKey(initialPlayback(), 'l'), 'l'), 'k');
    expect([fast.playing, fast.rate]).toEqual([false, 2]);
  });

  it('steps and seeks within the motion', () => {
    const s = { ...initialPlayback(), frame: 10.7 };
    expect(step(s, 1, 100).frame).toBe(11);
    expect(step(s, -20, 100).frame).toBe(0);
    expect(seek(s, 500, 100).frame).toBe(99);
  });

  it('clamps speeds to 0.1x..4x', () => {
    expect(clampSpeed(0.01)).toBe(0.1);
    expect(clampSpeed(9)).toBe(4);
    expect(clampSpeed(NaN)).toBe(1);
  });

  it('formats time', () => {
    expect(formatTime(0, 120)).toBe('0:00.000');
    expect(formatTime(7260, 120)).toBe('1:00.500');
  });
});
