// Durations as people read them: under a second in milliseconds ("0.0 s" says nothing).

/** "250 ms" under a second, else seconds with `decimals` digits ("3.40 s"). */
export function formatDuration(seconds: number, decimals = 2): string {
  const ms = Math.round(seconds * 1000);
  return Math.abs(ms) < 1000 ? `${ms} ms` : `${seconds.toFixed(decimals)} s`;
}

/** "1 segment", "2 segments": a count with its noun in the right number. */
export function count(n: number, singular: string, plural = `${singular}s`): string {
  return `${n} ${n === 1 ? singular : plural}`;
}
