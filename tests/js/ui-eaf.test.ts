import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { eafLeftOut, parseXml, readEaf, tierToFrames, truthTierOf, writeEaf } from '../../web/src/app/eaf';
import { dataPath } from './wasm-support';

const example = dataPath('elan_eaf/example.eaf');

describe('ELAN .eaf', () => {
  const result = [
    { start: 0, end: 868, label: 'walk' },
    { start: 868, end: 1276, label: 'jog & "run"' },
    { start: 1276, end: 3600, label: 'walk' },
  ];
  const truth = [
    { start: 0, end: 353, label: 'idle' },
    { start: 400, end: 3600, label: 'walk' },
  ];
  const text = writeEaf({
    motion: 'sample.bvh',
    fps: 120,
    frames: 3600,
    tiers: [
      { id: 'Result', segments: result },
      { id: 'Truth', segments: truth },
    ],
    date: new Date('2026-12-24T12:00:00Z'),
  });

  it('writes EAF 3.0 as ELAN does: element order, time slots in milliseconds, one linguistic type, the constraints', () => {
    const root = parseXml(text);
    expect(root.name).toBe('ANNOTATION_DOCUMENT');
    expect(root.attributes).toMatchObject({
      FORMAT: '3.0',
      VERSION: '3.0',
      'xsi:noNamespaceSchemaLocation': 'http://www.mpi.nl/tools/elan/EAFv3.0.xsd',
    });
    expect(root.children.map((c) => c.name)).toEqual([
      'HEADER',
      'TIME_ORDER',
      'TIER',
      'TIER',
      'LINGUISTIC_TYPE',
      'CONSTRAINT',
      'CONSTRAINT',
      'CONSTRAINT',
      'CONSTRAINT',
    ]);
    expect(root.children[0].attributes).toEqual({ MEDIA_FILE: '', TIME_UNITS: 'milliseconds' });
    const slots = root.children[1].children.map((s) => Number(s.attributes.TIME_VALUE));
    expect(slots).toEqual([0, 2942, 3333, 7233, 10633, 30000]); // frame / 120 fps in ms, each time once, in order
    const ids = root.children[1].children.map((s) => s.attributes.TIME_SLOT_ID);
    const annotation = root.children[2].children[1].children[0];
    expect(annotation.name).toBe('ALIGNABLE_ANNOTATION');
    expect(ids.indexOf(annotation.attributes.TIME_SLOT_REF1)).toBe(3); // 7233 ms
    expect(annotation.children[0].text).toBe('jog & "run"');
    expect(root.children[4].attributes).toEqual({
      GRAPHIC_REFERENCES: 'false',
      LINGUISTIC_TYPE_ID: 'motionseg-segments',
      TIME_ALIGNABLE: 'true',
    });
    expect(root.children.slice(5).map((c) => c.attributes.STEREOTYPE)).toEqual([
      'Time_Subdivision',
      'Symbolic_Subdivision',
      'Symbolic_Association',
      'Included_In',
    ]);
  });

  it('reads back into the same tiers and frames', () => {
    const doc = readEaf(text, 'sample.eaf');
    expect(doc.tiers.map((t) => t.id)).toEqual(['Result', 'Truth']);
    expect(tierToFrames(doc.tiers[0], 120)).toEqual(result);
    expect(tierToFrames(doc.tiers[1], 120)).toEqual(truth);
    expect(truthTierOf(doc)?.id).toBe('Truth');
    expect(doc.properties['motionseg:fps']).toBe('120');
    expect(eafLeftOut(doc, doc.tiers[1])).toBe('1 other time-aligned tier (“Result”)');
  });

  it('refuses what is not an annotation document, with the file and line', () => {
    expect(() => readEaf('<?xml version="1.0"?>\n<HTML></HTML>', 'x.eaf')).toThrow(
      /^x\.eaf:1: expected an ELAN ANNOTATION_DOCUMENT, got <HTML>$/,
    );
    expect(() => readEaf('<ANNOTATION_DOCUMENT>\n<TIER>\n</TIME_ORDER>', 'x.eaf')).toThrow(/^x\.eaf:3: <\/TIME_ORDER> closes <TIER>$/);
    expect(() => readEaf('<ANNOTATION_DOCUMENT><HEADER TIME_UNITS="NTSC-frames"/></ANNOTATION_DOCUMENT>', 'x.eaf')).toThrow(
      /TIME_UNITS NTSC-frames is not supported/,
    );
  });

  it.skipIf(!existsSync(example))('reads the file ELAN wrote (shared data, SOURCES.md section 9)', () => {
    const doc = readEaf(readFileSync(example, 'utf8'), 'example.eaf');
    expect(doc.timeSlots).toBe(103);
    expect(doc.unalignedSlots).toBe(13);
    expect(doc.controlledVocabularies).toHaveLength(6);
    expect(doc.tiers.map((t) => t.id)).toEqual([
      'Event',
      'Clause Transcript',
      'Motion',
      'Gesture #',
      'Gs Hand',
      'Gs Type',
      'Gs Comm',
      'sentence',
      'token',
      'POStags',
      'lemma',
      'token-ts',
    ]);
    const clauses = doc.tiers[1];
    expect(clauses.annotations[0]).toEqual({ startMs: 0, endMs: 3190, value: 'so it starts out with a rooster crows' });
    expect(doc.tiers[2]).toMatchObject({ parent: 'Clause Transcript', annotations: [] });
    expect(doc.tiers[2].references).toBeGreaterThan(0);
    // Every annotation's times are in order and within the take, the unaligned slots placed too.
    for (const t of doc.tiers) for (const a of t.annotations) expect(a.endMs >= a.startMs && a.endMs <= 43843).toBe(true);
    const chosen = truthTierOf(doc)!;
    expect(chosen.parent).toBeNull();
    expect(eafLeftOut(doc, chosen)).toMatch(/dependent tiers? of symbolic annotations .*“Motion”.*6 controlled vocabularies$/);
    // Written again, the chosen tier reads back with the same frames.
    const frames = tierToFrames(chosen, 120);
    const again = readEaf(writeEaf({ motion: 'x', fps: 120, frames: 6000, tiers: [{ id: chosen.id, segments: frames }] }), 'again.eaf');
    expect(tierToFrames(again.tiers[0], 120)).toEqual(frames);
  });
});
