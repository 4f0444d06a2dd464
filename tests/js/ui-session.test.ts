import { describe, expect, it } from 'vitest';
import {
  editsToRestore,
  isPristineSample,
  savedMotionOf,
  sessionProblem,
  SESSION_VERSION,
  type SavedSession,
} from '../../web/src/app/session';
import { emptyHistory, historyAfterEdit } from '../../web/src/app/edit-history';
import type { MotionEntry } from '../../web/src/app/store';

const segments = [
  { start: 0, end: 60, cluster: 0 },
  { start: 60, end: 100, cluster: 1 },
];
const merged = [{ start: 0, end: 100, cluster: 0 }];
const params = { method: 'motionseg' as const, without: '', k: 5 };
const entry = {
  motion: { id: 3, name: 'take.bvh', info: { frames: 100 } },
  files: ['take.bvh'],
  sources: [],
  params,
  result: { segments },
  segments: merged,
  names: ['warm-up'],
  shownNames: ['walk', 'jog'],
  truth: { name: 'take.csv', csv: '1,100,walk\n', segments: [] },
  paper: null,
  scores: null,
  edited: true,
  history: historyAfterEdit(emptyHistory(), { segments, names: [], edited: false }, { segments: merged, names: [], edited: true }),
} as unknown as MotionEntry;

describe('the session kept in the browser', () => {
  it('keeps what a motion needs to come back: files, parameters, labels, edits and their history', () => {
    const saved = savedMotionOf(entry, 'k1');
    expect(saved).toEqual({
      key: 'k1',
      files: ['take.bvh'],
      params,
      comparePaper: false,
      truth: { name: 'take.csv', csv: '1,100,walk\n' },
      edits: {
        segments: merged,
        names: ['warm-up'],
        shownNames: ['walk', 'jog'],
        edited: true,
        history: { past: [{ segments, names: [], edited: false }], future: [] },
      },
    });
    // It survives structured cloning (IndexedDB) and JSON alike, and puts the edits back.
    const back = JSON.parse(JSON.stringify(saved));
    expect(editsToRestore(back.edits, 100)).toEqual({
      segments: merged,
      names: ['warm-up'],
      shownNames: ['walk', 'jog'],
      edited: true,
      history: { past: [{ segments, names: [], edited: false }], future: [] },
    });
    // Edits that do not tile the take segmented again are not put back.
    expect(editsToRestore(back.edits, 120)).toBeNull();
    expect(savedMotionOf({ ...entry, result: null } as MotionEntry, 'k1').edits).toBeNull();
  });

  it('refuses a stored value of a newer studio, or not a session', () => {
    const session: SavedSession = { version: SESSION_VERSION, savedAt: 1, current: null, motions: [] };
    expect(sessionProblem(session)).toBeNull();
    expect(sessionProblem(undefined)).toBe('no session');
    expect(sessionProblem({ version: SESSION_VERSION + 1, savedAt: 1, motions: [] })).toMatch(
      /^a session of a newer studio \(format 2; this one reads 1\)$/,
    );
    expect(sessionProblem({ savedAt: 1, motions: [] })).toBe('not a motionseg session');
    expect(sessionProblem({ version: 1, motions: 'x', savedAt: 1 })).toBe('not a motionseg session');
  });

  it('does not keep the built-in sample as the studio opens on it', () => {
    const sample = {
      ...savedMotionOf(
        {
          ...entry,
          edited: false,
          names: [],
          history: emptyHistory(),
          truth: { name: 'sample-labels.csv', csv: '' },
        } as unknown as MotionEntry,
        's',
      ),
      builtIn: true,
    };
    const session = (m = sample): SavedSession => ({ version: 1, savedAt: 1, current: 's', motions: [m] });
    expect(isPristineSample(session(), params)).toBe(true);
    expect(isPristineSample(session(), { ...params, k: 6 })).toBe(false);
    expect(isPristineSample(session({ ...sample, builtIn: false }), params)).toBe(false);
    expect(isPristineSample(session({ ...sample, edits: { ...sample.edits!, edited: true } }), params)).toBe(false);
    expect(isPristineSample(session({ ...sample, edits: { ...sample.edits!, names: ['x'] } }), params)).toBe(false);
    expect(isPristineSample({ ...session(), motions: [sample, sample] }, params)).toBe(false);
  });
});
