import { describe, expect, it } from 'vitest';
import { formatDuration } from '../../web/src/app/format';

describe('durations', () => {
  // #17: a fast run read "0.0 s".
  it('under a second in milliseconds, else in seconds', () => {
    expect(formatDuration(0.0423, 1)).toBe('42 ms');
    expect(formatDuration(0.25)).toBe('250 ms');
    expect(formatDuration(0.9996)).toBe('1.00 s');
    expect(formatDuration(1)).toBe('1.00 s');
    expect(formatDuration(3.4, 1)).toBe('3.4 s');
  });
});
