import { describe, expect, it } from 'vitest';
import { colourSlots, matchByOverlap, maxWeightAssignment, overlapMatrix, PALETTE, slotColour } from '../../web/src/app/colors';

const seg = (start: number, end: number, cluster: number) => ({ start, end, cluster });

describe('maxWeightAssignment', () => {
  it('finds the optimum where greedy picking fails', () => {
    // Greedy takes (0,0)=10 and then (1,1)=1: total 11. The optimum is 9 + 8 = 17.
    expect(
      maxWeightAssignment([
        [10, 9],
        [8, 1],
      ]),
    ).toEqual([1, 0]);
  });

  it('handles rectangular matrices and leaves zero-weight rows unmatched', () => {
    expect(maxWeightAssignment([[0, 5, 0]])).toEqual([1]);
    expect(maxWeightAssignment([[3], [7], [0]])).toEqual([-1, 0, -1]);
    expect(
      maxWeightAssignment([
        [0, 0],
        [0, 0],
      ]),
    ).toEqual([-1, -1]);
    expect(maxWeightAssignment([])).toEqual([]);
  });

  it('matches brute force on random 5x5 matrices', () => {
    let seed = 7;
    const rand = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const perms = (n: number): number[][] =>
      n === 0 ? [[]] : perms(n - 1).flatMap((p) => Array.from({ length: n }, (_, i) => [...p.slice(0, i), n - 1, ...p.slice(i)]));
    for (let trial = 0; trial < 30; trial++) {
      const w = Array.from({ length: 5 }, () => Array.from({ length: 5 }, () => Math.floor(rand() * 50) + 1));
      const best = Math.max(...perms(5).map((p) => p.reduce((s, c, r) => s + w[r][c], 0)));
      const got = maxWeightAssignment(w);
      expect(new Set(got).size).toBe(5);
      expect(got.reduce((s, c, r) => s + w[r][c], 0)).toBe(best);
    }
  });
});

describe('overlap matching', () => {
  it('counts shared frames per cluster pair', () => {
    const a = [seg(0, 10, 0), seg(10, 20, 1)];
    const b = [seg(0, 5, 1), seg(5, 20, 0)];
    expect(overlapMatrix(a, b, 2, 2)).toEqual([
      [5, 5],
      [10, 0],
    ]);
  });

  it('maps initial clusters to the final cluster they overlap most, one to one', () => {
    const final = [seg(0, 100, 0), seg(100, 200, 1), seg(200, 300, 2)];
    // Initial ids are permuted and one extra cluster appears.
    const initial = [seg(0, 90, 2), seg(90, 110, 3), seg(110, 200, 0), seg(200, 300, 1)];
    expect(matchByOverlap(initial, final)).toEqual([1, 2, 0, -1]);
  });
});

describe('colourSlots', () => {
  it('without truth: final cluster c owns slot c, initial clusters follow by overlap, extras get fresh slots', () => {
    const final = [seg(0, 100, 0), seg(100, 200, 1)];
    const initial = [seg(0, 95, 1), seg(95, 105, 2), seg(105, 200, 0)];
    const slots = colourSlots({ final, initial, truthLabels: [] });
    expect(slots.final).toEqual([0, 1]);
    expect(slots.initial).toEqual([1, 0, 2]);
    expect(slots.truth).toEqual([]);
  });

  it('with truth: clusters take their matched label slot; unmatched ones never collide', () => {
    const final = [seg(0, 50, 0), seg(50, 100, 1), seg(100, 150, 2)];
    const initial = [seg(0, 100, 0), seg(100, 150, 1)];
    const slots = colourSlots({
      final,
      initial,
      truthLabels: ['walk', 'jump'],
      finalToLabel: [1, -1, 0],
      initialToLabel: [1, 0],
    });
    expect(slots.truth).toEqual([0, 1]);
    expect(slots.final).toEqual([1, 2, 0]);
    expect(slots.initial).toEqual([1, 0]);
    const all = new Set([...slots.final]);
    expect(all.size).toBe(slots.final.length);
  });

  it('with truth: an unmatched initial cluster borrows its overlapping unmatched final slot', () => {
    const final = [seg(0, 50, 0), seg(50, 100, 1)];
    const initial = [seg(0, 50, 0), seg(50, 100, 1)];
    const slots = colourSlots({ final, initial, truthLabels: ['a'], finalToLabel: [0, -1], initialToLabel: [0, -1] });
    expect(slots.final).toEqual([0, 1]);
    expect(slots.initial).toEqual([0, 1]);
  });

  it('the paper-as-published tier is coloured as the initial one: by label, else by overlap, else fresh', () => {
    const final = [seg(0, 100, 0), seg(100, 200, 1)];
    const initial = [seg(0, 200, 0)];
    const paper = [seg(0, 60, 2), seg(60, 140, 1), seg(140, 200, 0)];
    const without = colourSlots({ final, initial, truthLabels: [], paper });
    // Paper cluster 2 overlaps final 0 most, cluster 0 final 1; cluster 1 gets what is left: fresh.
    expect(without.paper).toEqual([1, 2, 0]);
    expect(without.initial).toEqual([0]);
    const withTruth = colourSlots({
      final,
      initial,
      truthLabels: ['a', 'b'],
      finalToLabel: [0, 1],
      initialToLabel: [0],
      paper,
      paperToLabel: [1, -1, 0],
    });
    expect(withTruth.paper).toEqual([1, 2, 0]);
    expect(colourSlots({ final, initial, truthLabels: [] }).paper).toEqual([]);
  });

  it('gives every slot a colour, beyond the fixed palette too', () => {
    expect(slotColour(0)).toBe(PALETTE[0]);
    expect(slotColour(PALETTE.length + 3)).toMatch(/^hsl\(/);
    expect(slotColour(PALETTE.length)).not.toBe(slotColour(PALETTE.length + 1));
  });
});
