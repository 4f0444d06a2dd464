import { strFromU8, strToU8, unzipSync, zipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { PROJECT_FORMAT, readProject, writeProject } from '../../web/src/app/project';
import type { SavedSession } from '../../web/src/app/session';

const session: SavedSession = {
  version: 1,
  savedAt: 1798155406606,
  current: 'b',
  motions: [
    { key: 'a', files: ['take.bvh'], params: { method: 'motionseg', k: 5 }, comparePaper: false, truth: null, edits: null },
    {
      key: 'b',
      files: ['86.asf', '86_01.amc'],
      params: { method: 'paper' },
      comparePaper: false,
      truth: { name: '86_01_zhou.csv', csv: '1,10,walk\n' },
      edits: {
        segments: [{ start: 0, end: 10, cluster: 0 }],
        names: ['walk'],
        shownNames: [],
        edited: true,
        history: { past: [{ segments: [{ start: 0, end: 10, cluster: 1 }], names: [], edited: false }], future: [] },
      },
    },
  ],
};
const bytes: Record<string, Uint8Array[]> = {
  a: [strToU8('HIERARCHY\n')],
  b: [strToU8(':version 1.10\n'), new Uint8Array([0, 1, 254, 255])],
};

describe('project files', () => {
  const zip = writeProject(session, (key) => bytes[key]);

  it('hold project.json and every motion file byte for byte', () => {
    const entries = unzipSync(zip);
    expect(Object.keys(entries).sort()).toEqual(['files/a/take.bvh', 'files/b/86.asf', 'files/b/86_01.amc', 'project.json']);
    const doc = JSON.parse(strFromU8(entries['project.json']));
    expect(doc).toMatchObject({ format: PROJECT_FORMAT, version: 1, current: 'b' });
    expect(Array.from(entries['files/b/86_01.amc'])).toEqual([0, 1, 254, 255]);
  });

  it('read back as the same session and files', () => {
    const back = readProject(zip, 'p.motionseg');
    expect(back.session).toEqual(session);
    expect(back.files.get('b')?.map((b) => Array.from(b))).toEqual(bytes.b.map((b) => Array.from(b)));
  });

  it('refuse a newer version, something else, or missing files whole, with a message', () => {
    const withDoc = (doc: object, files: Record<string, Uint8Array> = {}) =>
      zipSync({ 'project.json': strToU8(JSON.stringify(doc)), ...files });
    expect(() => readProject(withDoc({ format: PROJECT_FORMAT, version: 2, savedAt: 1, motions: [] }), 'new.motionseg')).toThrow(
      /^new\.motionseg:0: a project of a newer studio \(version 2; this one reads 1\); nothing was opened$/,
    );
    expect(() => readProject(strToU8('hello'), 'x.motionseg')).toThrow(/^x\.motionseg:0: not a motionseg project file \(not a zip\)/);
    expect(() => readProject(zipSync({ 'a.txt': strToU8('a') }), 'x.motionseg')).toThrow(/no project\.json/);
    expect(() => readProject(withDoc({ format: 'other', version: 1 }), 'x.motionseg')).toThrow(/its format is not motionseg-project/);
    expect(() => readProject(withDoc({ format: PROJECT_FORMAT, version: 1, savedAt: 1, motions: session.motions }), 'x.motionseg')).toThrow(
      /^x\.motionseg:0: it lacks take\.bvh of take\.bvh; nothing was opened$/,
    );
  });
});
