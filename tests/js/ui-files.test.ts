import { beforeAll, describe, expect, it } from 'vitest';
import { pairByContent, planLoad as plan } from '../../web/src/app/file-plan';
import { kindByName, type FileKinds } from '../../web/src/core/types';
import { module } from './wasm-support';

// What a name is comes from the core (motion_io.h fileKindExtensions), as in the studio.
let kinds: FileKinds = {};
beforeAll(async () => {
  kinds = (await module()).fileKinds();
});
const fileKind = (name: string) => kindByName(kinds, name);
const planLoad = <T extends { name: string }>(files: T[], remembered: T | null = null) => plan(files, kinds, remembered);

const f = (name: string) => ({ name });
const names = (files: { name: string }[]) => files.map((x) => x.name);

describe('planLoad', () => {
  it('recognises kinds case-insensitively', () => {
    expect(fileKind('A.BVH')).toBe('bvh');
    expect(fileKind('x.Asf')).toBe('asf');
    expect(fileKind('x.amc')).toBe('amc');
    expect(fileKind('x.csv')).toBe('labels');
    expect(fileKind('x.json')).toBe('labels');
    expect(fileKind('x.c3d')).toBe('unknown');
    expect(fileKind('noext')).toBe('unknown');
  });

  it('makes one motion per BVH', () => {
    const plan = planLoad([f('a.bvh'), f('b.bvh')]);
    expect(plan.motions.map((m) => names(m.files))).toEqual([['a.bvh'], ['b.bvh']]);
    expect(plan.errors).toEqual([]);
  });

  it('pairs one ASF with N AMC files into N motions, skeleton first', () => {
    const plan = planLoad([f('HDM_bk_walk.amc'), f('HDM_bk.asf'), f('HDM_bk_kick.amc')]);
    expect(plan.motions.map((m) => names(m.files))).toEqual([
      ['HDM_bk.asf', 'HDM_bk_walk.amc'],
      ['HDM_bk.asf', 'HDM_bk_kick.amc'],
    ]);
    expect(plan.skeleton?.name).toBe('HDM_bk.asf');
  });

  it('pairs by the longest name prefix when several skeletons are dropped', () => {
    const plan = planLoad([f('86.asf'), f('HDM_bk.asf'), f('86_01.amc'), f('HDM_bk_walk.amc'), f('13_29.amc')]);
    expect(plan.motions.map((m) => names(m.files))).toEqual([
      ['86.asf', '86_01.amc'],
      ['HDM_bk.asf', 'HDM_bk_walk.amc'],
    ]);
    expect(plan.errors).toHaveLength(1);
    expect(plan.errors[0]).toMatch(/^13_29\.amc: several \.asf/);
  });

  it('uses a skeleton remembered from an earlier drop, and says when there is none', () => {
    const remembered = f('86.asf');
    expect(names(planLoad([f('86_09.amc')], remembered).motions[0].files)).toEqual(['86.asf', '86_09.amc']);
    expect(planLoad([f('86_09.amc')], remembered).motions[0].warning).toBeUndefined();
    // #17: an AMC of another person silently took the earlier skeleton.
    expect(planLoad([f('HDM_bd_walk.amc')], remembered).motions[0].warning).toMatch(
      /^HDM_bd_walk\.amc: read with 86\.asf from an earlier load, whose name it does not start with/,
    );
    expect(planLoad([f('HDM_bd_walk.amc'), f('86.asf')], remembered).motions[0].warning).toBeUndefined(); // dropped together
    const plan = planLoad([f('86_09.amc')]);
    expect(plan.motions).toEqual([]);
    expect(plan.errors[0]).toMatch(/^86_09\.amc: an \.amc file needs its \.asf skeleton/);
  });

  it('assigns labels to the motion whose name they start with, never to another; alone, to the current one', () => {
    const plan = planLoad([f('86.asf'), f('86_01.amc'), f('86_09.amc'), f('86_09_zhou.csv'), f('truth.csv')]);
    expect(plan.labels.map((l) => [l.file.name, l.motion])).toEqual([
      ['86_09_zhou.csv', 1],
      ['truth.csv', null],
    ]);
    expect(plan.labels[1].refused).toEqual({
      message: expect.stringMatching(/^truth\.csv: not applied: no motion dropped with it/),
      unloaded: false,
    });
    expect(plan.labels[0].refused).toBeUndefined();
    // Without motions, labels are for the motion shown; a lone labels file with a lone motion is its.
    expect(planLoad([f('labels.csv')]).labels[0]).toEqual({ file: f('labels.csv'), motion: null });
    expect(planLoad([f('take.bvh'), f('truth.csv')]).labels[0]).toEqual({ file: f('truth.csv'), motion: 0 });
  });

  it('#27: labels of refused motions go to no motion, not to the one shown', () => {
    // Three skeletons, AMC files named after none of them: every AMC is refused.
    const files = [f('a.asf'), f('b.asf'), f('c.asf'), f('take1.amc'), f('take2.amc'), f('take1.csv'), f('take2_truth.csv')];
    const plan = planLoad(files);
    expect(plan.motions).toEqual([]);
    expect(plan.errors).toHaveLength(2);
    expect(plan.labels.map((l) => [l.file.name, l.motion, l.refused?.unloaded])).toEqual([
      ['take1.csv', null, true],
      ['take2_truth.csv', null, true],
    ]);
    expect(plan.labels[0].refused?.message).toBe('take1.csv: not applied: its motion take1.amc was not loaded');
    // A labels file named after a refused AMC is not given to another motion of the drop either.
    const mixed = planLoad([f('a.asf'), f('b.asf'), f('walk.amc'), f('run.bvh'), f('walk.csv')]);
    expect(mixed.motions.map((m) => m.name)).toEqual(['run.bvh']);
    expect(mixed.labels[0]).toMatchObject({ motion: null, refused: { unloaded: true } });
  });

  it('rejects unknown files by name', () => {
    expect(planLoad([f('take.c3d')]).errors[0]).toMatch(/^take\.c3d: unsupported file type/);
  });
});

describe('an AMC paired with its skeleton by content when no name fits (#27)', () => {
  const asf = (bones: string[]) =>
    `:version 1.10\n:name x\n:root\n   order TX TY TZ RX RY RZ\n:bonedata\n${bones
      .map((b, i) => `  begin\n     id ${i + 1}\n     name ${b}\n     length 1\n  end\n`)
      .join('')}:hierarchy\n  begin\n  end\n`;
  const amc = (header: string, bones: string[]) =>
    `${header}\n:FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\n${bones.map((b) => `${b} 1 2 3`).join('\n')}\n2\nroot 0 0 0 0 0 0\n`;
  const people = { file: { name: 'people.asf' }, text: asf(['lfemur', 'rfemur']) };
  const dog = { file: { name: 'dog.asf' }, text: asf(['lfemur', 'rfemur', 'tail']) };

  it('the one its header names, else the only one with every bone of its first frame', () => {
    expect(pairByContent(amc('#!OML:ASF F:\\VICON\\USERDATA\\people.ASF', ['lfemur']), [people, dog])).toEqual({
      asf: people.file,
      why: 'its header names people.ASF',
    });
    expect(pairByContent(amc('# Corresponding ASF file: S:\\data\\dog.asf', ['lfemur']), [people, dog])?.asf).toBe(dog.file);
    expect(pairByContent(amc('# a comment', ['lfemur', 'tail']), [people, dog])).toEqual({
      asf: dog.file,
      why: 'it is the only skeleton with all 3 bones its frames name', // root too
    });
    // Both have its bones, or none does: no guess.
    expect(pairByContent(amc('# a comment', ['lfemur']), [people, dog])).toBeNull();
    expect(pairByContent(amc('# a comment', ['wing']), [people, dog])).toBeNull();
  });

  it('the plan uses it, says how, and refuses when content does not decide', () => {
    const files = [{ name: 'people.asf' }, { name: 'dog.asf' }, { name: 'rex_01.amc' }, { name: 'ann_01.amc' }];
    const planned = plan(files, kinds, null, (x) =>
      x.name === 'rex_01.amc' ? { asf: files[1], why: 'it is the only skeleton with all 3 bones its frames name' } : null,
    );
    expect(planned.motions).toHaveLength(1);
    expect(planned.motions[0].files.map((x) => x.name)).toEqual(['dog.asf', 'rex_01.amc']);
    expect(planned.motions[0].pairing).toBe('rex_01.amc: read with dog.asf, as it is the only skeleton with all 3 bones its frames name');
    expect(planned.errors).toEqual([
      'ann_01.amc: several .asf skeletons were dropped and none has a name this file starts with, its header names none of them, and more than one has its bones; drop it with its own .asf',
    ]);
  });
});
