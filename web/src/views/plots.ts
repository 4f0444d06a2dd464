// Teaching plots, linked to the timeline through one "hovered frame" (an original frame):
//  - decision graph: rho against delta per reduced frame, cluster centres highlighted;
//  - centre weights sorted high to low, with the inflection point that sets k;
//  - the frame-similarity matrix with the result's cuts and cluster strips;
//  - ACA energy per iteration;
//  - the refinement's decision for the cut nearest the hovered frame;
//  - the space CFSFDP clustered (the behaviour context), row by row over the whole take.
// The reduced frame of original frame f is the last r with reducedStart[r] <= f.
// Hovering a point reports the original frame it stands for (its reducedStart).

import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import type { Segment, SegmentationResult } from '../core/types';
import { slotColour } from '../app/colors';
import { refined } from '../app/store';
import { segmentIndexAt } from '../app/timeline-model';
import { ascendingOrder, lastAtOrBefore, reducedFrameOf, spaceGroups, weightRank } from '../app/teaching-map';

const AXIS_STROKE = '#93a4b3';
const GRID = { stroke: '#24323f', width: 1 };
const CENTRE = '#ffd166';
const HOVER = '#ff5c5c';
const TRUTH = '#56b4e9'; // sky blue: the ground truth's cuts
const CUT_LEGEND_ROOM = 18; // px under the cut decision plot: its legend
const TRACE_ROOM = 36; // px under the energy plot: the strip of the iteration it points at, and its label

export interface PlotsModel {
  result: SegmentationResult;
  segments: readonly Segment[];
  slots: readonly number[];
  /** The ground truth's cuts (original frames), when one is loaded. */
  truthCuts?: readonly number[];
  /** How many labels the ground truth has, when one is loaded: marked on the weights plot. */
  truthK?: number;
  /** Display name per final cluster (the cut decision's legend). */
  names?: readonly string[];
}

export class TeachingPlots {
  private model: PlotsModel | null = null;
  private hoverFrame: number | null = null; // highlighted, from wherever it was hovered
  private pointed: number | null = null; // under the pointer in one of these plots
  private decision: uPlot | null = null;
  private weights: uPlot | null = null;
  private energy: uPlot | null = null;
  private cut: uPlot | null = null;
  private rest: uPlot | null = null;
  private shownCut = -1; // index into result.cut_decisions
  private decisionOrder: number[] = []; // plot index -> reduced frame (sorted by rho)
  private decisionPos: number[] = []; // decision point -> plot index
  private weightOrder: number[] = []; // rank -> decision point
  private shownRanks = 0;
  private pointedRank = 0; // rank under the pointer in the weights plot; 0: none
  private simCanvas = document.createElement('canvas');
  private simImage: HTMLCanvasElement | null = null;
  private traceCanvas = document.createElement('canvas');
  private traceLabel = document.createElement('p');
  private shownIteration = -1; // index into result.aca.trace; -1: the last
  private spaceCanvas = document.createElement('canvas');
  private spaceImage: HTMLCanvasElement | null = null;
  private spaceGroups: ReturnType<typeof spaceGroups> = []; // the row labels, per result
  private spaceTitle = document.createElement('div');
  private spaceReadout = document.createElement('p');
  private spaceLegend = document.createElement('ul');

  /** The plots in the page's #plot-decision, #plot-weights, ... elements. */
  static onPage(hover: (frame: number | null) => void, pickClusters: (k: number) => void, seek: (frame: number) => void): TeachingPlots {
    const el = (name: string) => document.getElementById(`plot-${name}`) as HTMLElement;
    const names = ['decision', 'weights', 'similarity', 'energy', 'cut', 'rest', 'space'] as const;
    const els = Object.fromEntries(names.map((name) => [name, el(name)])) as Record<(typeof names)[number], HTMLElement>;
    return new TeachingPlots(els, hover, pickClusters, seek);
  }

  constructor(
    private els: {
      decision: HTMLElement;
      weights: HTMLElement;
      similarity: HTMLElement;
      energy: HTMLElement;
      cut: HTMLElement;
      rest: HTMLElement;
      space: HTMLElement;
    },
    private hoverCallback: (frame: number | null) => void,
    /** A click on rank r of the weights plot: the user wants r clusters. */
    private onPickClusters: (k: number) => void = () => {},
    /** A click on a frame in the decision graph, the similarity matrix, the cut decision or the context: show it. */
    private onSeek: (frame: number) => void = () => {},
  ) {
    els.similarity.append(this.simCanvas);
    this.simCanvas.setAttribute('role', 'img');
    this.simCanvas.setAttribute('aria-label', 'Frame similarity matrix');
    this.simCanvas.addEventListener('mousemove', (e) => this.onSimilarityMove(e));
    this.simCanvas.addEventListener('mouseleave', () => this.onHover(null));
    this.simCanvas.addEventListener('click', () => this.seekHovered());
    this.traceCanvas.setAttribute('role', 'img');
    this.traceCanvas.setAttribute('aria-label', 'The segmentation at the ACA iteration hovered in the energy plot');
    this.traceCanvas.className = 'trace-strip';
    this.traceLabel.className = 'trace-label';
    this.traceLabel.dataset.testid = 'aca-iteration';
    this.spaceCanvas.setAttribute('role', 'img');
    this.spaceCanvas.setAttribute('aria-label', 'The behaviour context of every frame, row by row');
    this.spaceReadout.className = 'space-readout';
    this.spaceReadout.dataset.testid = 'space-readout';
    this.spaceTitle.className = 'u-title';
    this.spaceLegend.className = 'line-legend centred';
    els.space.append(this.spaceTitle, this.spaceLegend, this.spaceCanvas, this.spaceReadout);
    this.spaceCanvas.addEventListener('mousemove', (e) => this.onSpaceMove(e));
    this.spaceCanvas.addEventListener('click', () => this.seekHovered());
    this.spaceCanvas.addEventListener('mouseleave', () => {
      this.spaceReadout.textContent = '';
      this.onHover(null);
    });
    new ResizeObserver(() => this.resize()).observe(els.decision);
  }

  setModel(model: PlotsModel | null): void {
    const resultChanged = model?.result !== this.model?.result;
    const coloursChanged = model?.slots !== this.model?.slots || model?.names?.join('\n') !== this.model?.names?.join('\n');
    const truthKChanged = model?.truthK !== this.model?.truthK;
    this.model = model;
    if (resultChanged) return this.build();
    if (truthKChanged && model && this.weights) {
      this.weights.destroy();
      this.els.weights.replaceChildren();
      this.buildWeights(model.result.teaching, model.result.initial);
    }
    this.decision?.redraw(false, false); // the centres' colours follow edits and the truth
    if (coloursChanged && this.shownCut >= 0) {
      // The clusters' colours follow the truth once it is scored: redraw the cut's curves in them.
      const shown = this.shownCut;
      this.shownCut = -1;
      this.showCut(shown);
    }
    this.drawSimilarity();
    this.drawSpace();
    this.drawTrace();
  }

  highlight(frame: number | null): void {
    if (frame === this.hoverFrame) return;
    this.hoverFrame = frame;
    // Exposed for end-to-end tests, which cannot read the plots' pixels meaningfully.
    this.els.decision.closest('.plots')?.setAttribute('data-hover-frame', frame === null ? '' : String(frame));
    this.decision?.redraw(false, false);
    this.weights?.redraw(false, false);
    if (frame !== null) this.showCut(this.nearestCut(frame));
    this.rest?.redraw(false, false);
    this.drawSimilarity();
    this.drawSpace();
  }

  private size(el: HTMLElement): { width: number; height: number } {
    // uPlot's height excludes its title line, which sits above the canvas.
    return { width: Math.max(200, el.clientWidth), height: Math.max(130, el.clientHeight - 26) };
  }

  private resize(): void {
    for (const [plot, el] of [
      [this.decision, this.els.decision],
      [this.weights, this.els.weights],
      [this.cut, this.els.cut],
      [this.rest, this.els.rest],
    ] as const) {
      if (plot) plot.setSize(this.size(el));
    }
    this.energy?.setSize(this.energySize());
    this.drawTrace();
    this.drawSimilarity();
    this.drawSpace();
  }

  /** The elements of the plots drawn with uPlot (the similarity and the space are canvases of their own). */
  private uplotEls(): HTMLElement[] {
    return [this.els.decision, this.els.weights, this.els.energy, this.els.cut, this.els.rest];
  }

  private destroy(): void {
    for (const p of [this.decision, this.weights, this.energy, this.cut, this.rest]) p?.destroy();
    this.decision = this.weights = this.energy = this.cut = this.rest = null;
    this.shownCut = -1;
    for (const el of this.uplotEls()) el.replaceChildren();
    this.simImage = null;
  }

  private empty(el: HTMLElement, text: string): void {
    const p = document.createElement('p');
    p.className = 'empty';
    p.textContent = text;
    el.replaceChildren(p);
  }

  private build(): void {
    this.destroy();
    const model = this.model;
    if (!model) {
      for (const el of this.uplotEls()) this.empty(el, 'Run a segmentation to see this plot.');
      this.drawSimilarity();
      this.buildSpaceImage(null);
      this.drawSpace();
      return;
    }
    const t = model.result.teaching;
    this.buildDecision(t);
    this.buildWeights(t, model.result.initial);
    this.buildEnergy(t);
    this.showCut(0);
    this.buildRest(model.result);
    this.buildSimilarityImage(t);
    this.drawSimilarity();
    this.buildSpaceImage(model.result);
    this.drawSpace();
  }

  private axes(xLabel: string, yLabel: string): uPlot.Axis[] {
    const base = {
      stroke: AXIS_STROKE,
      grid: GRID,
      ticks: { stroke: GRID.stroke },
      font: '11px system-ui',
      labelFont: '11px system-ui',
      labelSize: 16,
    };
    return [
      { ...base, label: xLabel },
      { ...base, label: yLabel, size: 44 },
    ];
  }

  private buildDecision(t: SegmentationResult['teaching']): void {
    const n = t.rho.length;
    if (n === 0) return this.empty(this.els.decision, 'No decision graph for this result.');
    this.decisionOrder = ascendingOrder(t.rho);
    this.decisionPos = new Array(n);
    this.decisionOrder.forEach((r, i) => (this.decisionPos[r] = i));
    const isCentre = new Set(Array.from(t.centers));
    const xs = this.decisionOrder.map((r) => t.rho[r]);
    const others = this.decisionOrder.map((r) => (isCentre.has(r) ? null : t.delta[r]));
    const centres = this.decisionOrder.map((r) => (isCentre.has(r) ? t.delta[r] : null));
    const opts: uPlot.Options = {
      ...this.size(this.els.decision),
      // A long take's graph is drawn over every s-th reduced frame (pipeline.cpp kDecisionPoints).
      title:
        n < t.reducedStart.length
          ? `Decision graph: ${isCentre.size} centres, ${n} points (one per ${Math.round(t.reducedStart.length / n)} of ${t.reducedStart.length} frames)`
          : `Decision graph: ${isCentre.size} centres, ${n} frames`,
      legend: { show: false },
      cursor: { x: false, y: false, points: { show: false }, drag: { x: false, y: false } },
      scales: { x: { time: false, range: [0, 1.02] }, y: { range: [0, 1.05] } },
      axes: this.axes('ρ (local density)', 'δ (distance)'),
      series: [
        {},
        { stroke: '#6f8799', paths: () => null, points: { show: true, space: 0, size: 4, fill: '#6f8799', stroke: '#6f8799' } },
        { stroke: CENTRE, paths: () => null, points: { show: false } },
      ],
      hooks: {
        draw: [
          (u) => {
            // Each centre in the colour of the result's cluster at its frame (merged centres share one).
            for (const r of isCentre) dot(u, t.rho[r], t.delta[r], this.clusterColourAt(t.decisionStart[r]), 5);
            const r = this.hoverDecisionPoint();
            if (r === null || r >= n) return;
            ring(u, t.rho[r], t.delta[r]);
          },
        ],
      },
    };
    this.decision = new uPlot(opts, [xs, others, centres] as uPlot.AlignedData, this.els.decision);
    this.hookNearest(this.decision, true, (x, y) => {
      let best = -1;
      let bestD = 144; // 12 px squared
      for (let i = 0; i < n; i++) {
        const dx = this.decision!.valToPos(xs[i], 'x') - x;
        const dy = this.decision!.valToPos(t.delta[this.decisionOrder[i]], 'y') - y;
        const d = dx * dx + dy * dy;
        if (d < bestD) {
          bestD = d;
          best = i;
        }
      }
      return best < 0 ? null : t.decisionStart[this.decisionOrder[best]];
    });
  }

  private buildWeights(t: SegmentationResult['teaching'], initial: SegmentationResult['initial']): void {
    const n = t.sortedWeights.length;
    if (n === 0) return this.empty(this.els.weights, 'No weights for this result.');
    // Only the head of the curve is informative: the ranks up to three times the larger of k
    // and the truth's k (at least 12), so each rank is wide enough to aim a click at.
    const truthK = this.model?.truthK ?? 0;
    this.pointedRank = 0;
    this.shownRanks = Math.min(n, Math.max(12, 3 * Math.max(t.inflection + t.splitRanks.length, truthK)));
    this.weightOrder = ascendingOrder(Array.from(t.weight, (w) => -w));
    const xs = Array.from({ length: this.shownRanks }, (_, i) => i + 1);
    const ys = xs.map((_, i) => t.sortedWeights[i]);
    // The candidates before the inflection, plus the ranks after it that a deep valley makes
    // centres (split test): every step that sets k.
    const split = new Set(t.splitRanks);
    const centres = xs.map((_, i) => (i < t.inflection || split.has(i) ? t.sortedWeights[i] : null));
    const k = t.inflection + split.size;
    const dropped = split.size === 0 ? '' : ` (${t.inflection} at the inflection, ${split.size} split off by a valley)`;
    // A long take's k comes from its windows (pipeline.cpp kLongTakeSeconds); the curve is still
    // the whole take's, which shows why: it has no clear knee.
    const windows = initial.windows.length;
    this.els.weights.dataset.windows = String(windows);
    const title =
      windows > 1
        ? `k = ${initial.k} from ${windows} linked windows (the whole take alone: ${k})`
        : `Sorted weights ρ·δ: k = ${k}${dropped}`;
    const opts: uPlot.Options = {
      ...this.size(this.els.weights),
      title,
      legend: { show: false },
      cursor: { x: false, y: false, points: { show: false }, drag: { x: false, y: false } },
      scales: { x: { time: false, range: [0.5, this.shownRanks + 0.5] } },
      axes: ((a) => [{ ...a[0], incrs: [1, 2, 5, 10, 20, 50, 100, 200, 500] }, a[1]])(this.axes('rank', 'weight')),
      series: [
        {},
        { stroke: '#4aa3ff', width: 1.5, points: { show: true, space: 0, size: 3, fill: '#4aa3ff' } },
        { stroke: CENTRE, paths: () => null, points: { show: true, space: 0, size: 8, fill: CENTRE, stroke: '#0f161d' } },
      ],
      hooks: { draw: [(u) => this.drawWeightMarks(u, t, truthK)] },
    };
    this.weights = new uPlot(opts, [xs, ys, centres] as uPlot.AlignedData, this.els.weights);
    this.els.weights.dataset.ranks = String(this.shownRanks);
    this.els.weights.dataset.truthK = String(truthK);
    this.hookNearest(this.weights, false, (x) => {
      const rank = Math.round(this.weights!.posToVal(x, 'x')) - 1;
      if (rank < 0 || rank >= this.shownRanks || rank >= this.weightOrder.length) return null;
      return t.decisionStart[this.weightOrder[rank]];
    });
    this.hookWeightClicks(this.weights);
  }

  /** The inflection point, the truth's k, the rank pointed at and the hovered frame's rank. */
  private drawWeightMarks(u: uPlot, t: SegmentationResult['teaching'], truthK: number): void {
    // The inflection point: between the last centre and the first non-centre.
    const ctx = u.ctx;
    const x = verticalLine(u, t.inflection + 0.5, HOVER, 1, true);
    ctx.save();
    ctx.textAlign = 'left'; // uPlot leaves the axes' alignment set
    ctx.textBaseline = 'alphabetic';
    ctx.fillStyle = HOVER;
    ctx.font = `${11 * devicePixelRatio}px system-ui`;
    ctx.fillText('inflection', x + 4 * devicePixelRatio, u.bbox.top + 12 * devicePixelRatio);
    if (truthK > 0 && truthK <= this.shownRanks) {
      const tx = verticalLine(u, truthK + 0.5, TRUTH, 1.5, true);
      ctx.fillStyle = TRUTH;
      ctx.fillText(`truth: k = ${truthK}`, tx + 4 * devicePixelRatio, u.bbox.top + 26 * devicePixelRatio);
    }
    if (this.pointedRank > 0) {
      // What a click here does: the band of the rank and "click: k = n".
      const left = u.valToPos(this.pointedRank - 0.5, 'x', true);
      const right = u.valToPos(this.pointedRank + 0.5, 'x', true);
      ctx.fillStyle = 'rgba(255, 255, 255, 0.08)';
      ctx.fillRect(left, u.bbox.top, right - left, u.bbox.height);
      ctx.fillStyle = '#ffffff';
      const text = `click: k = ${this.pointedRank}`;
      const w = ctx.measureText(text).width;
      ctx.fillText(text, Math.min(right + 4 * devicePixelRatio, u.bbox.left + u.bbox.width - w), u.bbox.top + u.bbox.height / 2);
    }
    ctx.restore();
    const r = this.hoverDecisionPoint();
    if (r === null || r >= t.weight.length) return;
    const rank = weightRank(t.sortedWeights, t.weight[r]);
    if (rank < this.shownRanks) ring(u, rank + 1, t.sortedWeights[rank]);
  }

  /** What if k were different: a hover names the rank, a click on rank r runs again with r clusters. */
  private hookWeightClicks(plot: uPlot): void {
    const over = plot.over;
    over.style.cursor = 'pointer';
    over.title = 'Click a rank to segment again with that many clusters';
    over.dataset.testid = 'weights-over';
    const rankAt = (x: number) => {
      const rank = Math.round(plot.posToVal(x, 'x'));
      return rank >= 1 && rank <= this.shownRanks ? rank : 0;
    };
    const point = (rank: number) => {
      if (rank === this.pointedRank) return;
      this.pointedRank = rank;
      over.title = rank > 0 ? `click: segment again with k = ${rank}` : '';
      plot.redraw(false, false);
    };
    over.addEventListener('mousemove', (e) => point(rankAt(e.offsetX)));
    over.addEventListener('mouseleave', () => point(0));
    over.addEventListener('click', (e) => {
      const rank = rankAt(e.offsetX);
      if (rank > 0) this.onPickClusters(rank);
    });
  }

  /** The energy plot leaves room below it for the strip of the iteration it points at. */
  private energySize(): { width: number; height: number } {
    const size = this.size(this.els.energy);
    return { width: size.width, height: Math.max(100, size.height - TRACE_ROOM) };
  }

  private buildEnergy(t: SegmentationResult['teaching']): void {
    const n = t.energy.length;
    if (n === 0) return this.empty(this.els.energy, 'ACA reported no iterations.');
    const xs = Array.from({ length: n }, (_, i) => i);
    this.shownIteration = -1;
    const opts: uPlot.Options = {
      ...this.energySize(),
      title: `ACA energy: ${n - 1} iteration${n === 2 ? '' : 's'}`,
      legend: { show: false },
      cursor: { points: { show: true }, drag: { x: false, y: false } },
      scales: { x: { time: false } },
      axes: ((a) => [{ ...a[0], incrs: [1, 2, 5, 10, 20, 50, 100] }, a[1]])(this.axes('iteration (0 = initial segmentation)', 'J')),
      series: [{}, { stroke: '#009e73', width: 2, points: { show: true, space: 0, size: 6, fill: '#009e73' } }],
      hooks: {
        // The iteration under the cursor, else the last, is drawn in the strip below.
        setCursor: [
          (u) => {
            const idx = u.cursor.idx ?? -1;
            if (idx === this.shownIteration) return;
            this.shownIteration = idx;
            this.drawTrace();
          },
        ],
      },
    };
    this.energy = new uPlot(opts, [xs, Array.from(t.energy)] as uPlot.AlignedData, this.els.energy);
    this.els.energy.append(this.traceCanvas, this.traceLabel);
    this.drawTrace();
  }

  /** ACA's segmentation at the iteration shown (result.aca.trace), coloured as the result's clusters. */
  private drawTrace(): void {
    const model = this.model;
    const trace = model?.result.aca.trace ?? [];
    const canvas = this.traceCanvas;
    if (!model || trace.length === 0 || !canvas.isConnected) return;
    const i = this.shownIteration >= 0 && this.shownIteration < trace.length ? this.shownIteration : trace.length - 1;
    const segments = trace[i];
    const width = Math.max(200, this.els.energy.clientWidth);
    const height = 14;
    const ctx = sizedContext(canvas, width, height);
    const frames = model.result.frames;
    for (const s of segments) {
      ctx.fillStyle = slotColour(model.slots[s.cluster] ?? -1);
      ctx.fillRect((s.start / frames) * width, 0, Math.max(1, ((s.end - s.start) / frames) * width), height);
    }
    ctx.fillStyle = '#0c1218';
    for (let k = 1; k < segments.length; k++) ctx.fillRect(Math.round((segments[k].start / frames) * width) - 1, 0, 2, height);
    const energy = model.result.teaching.energy[i];
    const what = i === 0 ? 'ACA starts from' : i === trace.length - 1 ? 'ACA ends on' : `after iteration ${i},`;
    this.traceLabel.dataset.iteration = String(i);
    this.traceLabel.textContent = `${what} ${segments.length} segment${segments.length === 1 ? '' : 's'} (J = ${energy.toFixed(3)})`;
  }

  private nearestCut(frame: number): number {
    const decisions = this.model?.result.cut_decisions ?? [];
    // Inside the frames the shown decision weighed (as when hovering this very plot), stay.
    const shown = decisions[this.shownCut];
    if (shown && shown.frames.length && frame >= shown.frames[0] && frame <= shown.frames[shown.frames.length - 1]) return this.shownCut;
    let best = -1;
    decisions.forEach((d, i) => {
      if (best < 0 || Math.abs(d.cut - frame) < Math.abs(decisions[best].cut - frame)) best = i;
    });
    return best;
  }

  /** The refinement's decision for cut `index`: a new plot only when the cut changes. */
  private showCut(index: number): void {
    const model = this.model;
    const decisions = model?.result.cut_decisions ?? [];
    if (!model || index < 0 || index >= decisions.length) {
      if (model && decisions.length === 0)
        this.empty(
          this.els.cut,
          !refined(model.result.params)
            ? 'Without the cut refinement (the paper as published has none), the cuts are ACA’s.'
            : 'No cut between two behaviours.',
        );
      return;
    }
    if (index === this.shownCut && this.cut) return;
    this.cut?.destroy();
    this.shownCut = index;
    const d = decisions[index];
    // The clusters on either side of the cut, as the result had them.
    const segments = model.result.segments;
    const after = segments.findIndex((s) => s.start === d.cut);
    const before = after > 0 ? segments[after - 1].cluster : -1;
    const next = after >= 0 ? segments[after].cluster : -1;
    const colourOf = (cluster: number) => slotColour(cluster >= 0 ? (model.slots[cluster] ?? -1) : -1);
    const shift = d.cut - d.aca;
    const opts: uPlot.Options = {
      ...this.size(this.els.cut),
      title: `Cut at ${d.cut}` + (shift === 0 ? ': ACA had it here' : `: ACA had it at ${d.aca} (${shift > 0 ? '+' : ''}${shift} fr)`),
      legend: { show: false },
      cursor: { points: { show: false }, drag: { x: false, y: false } },
      scales: { x: { time: false } },
      axes: this.axes('frame', 'distance²'),
      series: [{}, { stroke: colourOf(before), width: 2 }, { stroke: colourOf(next), width: 2 }],
      hooks: {
        draw: [
          (u) => {
            verticalLine(u, d.cut, '#ffffff', 1.5, false);
            verticalLine(u, d.aca, '#ffffff', 1.5, true);
          },
        ],
      },
    };
    this.els.cut.replaceChildren();
    this.els.cut.dataset.cut = String(d.cut);
    opts.height -= CUT_LEGEND_ROOM;
    this.cut = new uPlot(opts, [d.frames, d.to_before, d.to_after] as uPlot.AlignedData, this.els.cut);
    this.els.cut.append(
      lineLegend([
        { colour: colourOf(before), text: `distance to ${this.clusterName(before)} (before)` },
        { colour: colourOf(next), text: `to ${this.clusterName(next)} (after)` },
        { colour: '#ffffff', text: 'cut', dashed: false },
        { colour: '#ffffff', text: 'ACA’s', dashed: true },
      ]),
    );
    this.hookNearest(this.cut, true, (x) => Math.round(this.cut!.posToVal(x, 'x')));
  }

  /**
   * A take of short actions: over the take, the pose's change at each frame (scaled to its largest) and how
   * often the pose recurs, with the least recurrence a cut needs near it; the result's cuts, the cuts joined
   * for lying away from rest, and the ground truth's.
   */
  private buildRest(result: SegmentationResult): void {
    const t = result.teaching;
    const recurrence = t.restRecurrence ?? new Float32Array(0);
    const change = t.cutChange ?? new Float32Array(0);
    const n = t.reducedStart.length;
    if (recurrence.length !== n || change.length !== n || n < 2) {
      const why =
        result.time_scale.seconds >= 1
          ? 'A take of behaviours of seconds: its cuts are not placed by the pose’s change, and no phases are joined at rest.'
          : 'The phases of one action are not joined in this run (the addition “rest” is left out, or k is forced).';
      return this.empty(this.els.rest, why);
    }
    let most = 0;
    for (const c of change) most = Math.max(most, c);
    const xs = Array.from(t.reducedStart);
    const scaled = Array.from(change, (c) => (most > 0 ? c / most : 0));
    const joined = result.rest?.joined ?? [];
    const threshold = result.rest?.min_recurrence ?? 0;
    const opts: uPlot.Options = {
      ...this.size(this.els.rest),
      title: `Change and rest: ${joined.length} cut${joined.length === 1 ? '' : 's'} joined`,
      legend: { show: false },
      cursor: { points: { show: false }, drag: { x: false, y: false } },
      scales: { x: { time: false }, y: { range: [0, 1.05] } },
      axes: this.axes('frame', 'recurrence · change'),
      series: [{}, { stroke: '#e69f00', width: 1 }, { stroke: '#009e73', width: 2 }],
      hooks: {
        draw: [
          (u) => {
            horizontalLine(u, threshold, '#009e73', 1, true);
            for (const cut of this.model?.truthCuts ?? []) verticalLine(u, cut, TRUTH, 1, true);
            for (const s of (this.model?.segments ?? []).slice(1)) verticalLine(u, s.start, '#ffffff', 1, false);
            for (const cut of joined) verticalLine(u, cut, '#ff8c69', 1.5, true);
            if (this.hoverFrame !== null) verticalLine(u, this.hoverFrame, HOVER, 1.5, false);
          },
        ],
      },
    };
    opts.height -= 2 * CUT_LEGEND_ROOM; // its legend takes two lines in a narrow column
    this.els.rest.replaceChildren();
    this.els.rest.dataset.joined = joined.join(' ');
    this.rest = new uPlot(opts, [xs, scaled, Array.from(recurrence)] as uPlot.AlignedData, this.els.rest);
    this.els.rest.append(
      lineLegend([
        { colour: '#009e73', text: 'recurrence' },
        { colour: '#009e73', text: 'least at a cut', dashed: true },
        { colour: '#e69f00', text: 'change' },
        { colour: '#ff8c69', text: 'cut joined', dashed: true },
        ...(this.model?.truthCuts?.length ? [{ colour: TRUTH, text: 'the ground truth’s', dashed: true }] : []),
      ]),
    );
    this.hookNearest(this.rest, true, (x) => Math.round(this.rest!.posToVal(x, 'x')));
  }

  /** The colour of the (possibly edited) result's cluster at an original frame. */
  private clusterColourAt(frame: number): string {
    const model = this.model!;
    const i = segmentIndexAt(model.segments, frame);
    return slotColour(i >= 0 ? (model.slots[model.segments[i].cluster] ?? -1) : -1);
  }

  private clusterName(cluster: number): string {
    return this.model?.names?.[cluster] ?? `cluster ${cluster + 1}`;
  }

  /** Reports the frame nearest the mouse in a plot (css px inside the plotting area); a click
   * seeks to it when `seeks` (the weights plot's click picks k instead). */
  private hookNearest(u: uPlot, seeks: boolean, nearest: (x: number, y: number) => number | null): void {
    u.over.addEventListener('mousemove', (e) => {
      const frame = nearest(e.offsetX, e.offsetY);
      this.onHover(frame);
    });
    u.over.addEventListener('mouseleave', () => this.onHover(null));
    if (seeks) u.over.addEventListener('click', () => this.seekHovered());
  }

  /** What the plots point at, told to the page (which highlights it everywhere) and kept for a click. */
  private onHover(frame: number | null): void {
    this.pointed = frame;
    this.hoverCallback(frame);
  }

  private seekHovered(): void {
    if (this.model && this.pointed !== null) this.onSeek(this.pointed);
  }

  /** The decision graph's point for the hovered frame (a reduced frame, or on a long take every s-th). */
  private hoverDecisionPoint(): number | null {
    const model = this.model;
    if (!model || this.hoverFrame === null) return null;
    const r = reducedFrameOf(model.result.teaching.decisionStart, this.hoverFrame);
    return r < 0 ? null : r;
  }

  // ---- similarity matrix ----

  private buildSimilarityImage(t: SegmentationResult['teaching']): void {
    const n = t.similaritySize;
    if (n <= 0 || t.similarity.length < n * n) {
      this.simImage = null;
      return;
    }
    let lo = Infinity;
    let hi = -Infinity;
    for (const v of t.similarity) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    const span = hi > lo ? hi - lo : 1;
    this.simImage = heatImage(n, n, (x, y) => (t.similarity[y * n + x] - lo) / span);
  }

  private drawSimilarity(): void {
    const canvas = this.simCanvas;
    const el = this.els.similarity;
    const side = Math.max(160, Math.min(el.clientWidth, el.clientHeight || 220));
    const ctx = sizedContext(canvas, side, side);
    ctx.fillStyle = '#16212b';
    ctx.fillRect(0, 0, side, side);
    const model = this.model;
    if (!model || !this.simImage) {
      ctx.fillStyle = AXIS_STROKE;
      ctx.font = '12px system-ui';
      ctx.fillText(model ? 'No similarity matrix for this result.' : 'Run a segmentation to see this plot.', 8, 20);
      return;
    }
    const t = model.result.teaching;
    const n = t.similaritySize;
    const { strip, axis, size } = similarityLayout(side);
    const origin = strip + 1;
    const cell = size / n;
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.simImage, origin, origin, size, size);
    const rowOf = (frame: number) => lastAtOrBefore(t.similarityFrames, frame);
    // Cluster strips and cut lines from the (possibly edited) result.
    for (const s of model.segments) {
      const a = rowOf(s.start);
      const b = s.end >= model.result.frames ? n : rowOf(s.end);
      ctx.fillStyle = slotColour(model.slots[s.cluster] ?? -1);
      ctx.fillRect(origin + a * cell, 0, Math.max(1, (b - a) * cell), strip);
      ctx.fillRect(0, origin + a * cell, strip, Math.max(1, (b - a) * cell));
    }
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.75)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let k = 1; k < model.segments.length; k++) {
      const p = origin + rowOf(model.segments[k].start) * cell;
      ctx.moveTo(p, origin);
      ctx.lineTo(p, origin + size);
      ctx.moveTo(origin, p);
      ctx.lineTo(origin + size, p);
    }
    ctx.stroke();
    // Time axes under and right of the matrix: seconds at the rows' first frames.
    const fps = model.result.fps;
    const seconds = model.result.frames / fps;
    const step = [1, 2, 5, 10, 15, 30, 60, 120, 300, 600].find((s) => (seconds / s) * 40 <= size) ?? 1200;
    ctx.fillStyle = AXIS_STROKE;
    ctx.strokeStyle = AXIS_STROKE;
    ctx.font = '10px system-ui';
    ctx.textBaseline = 'top';
    ctx.beginPath();
    for (let sec = 0; sec <= seconds; sec += step) {
      const p = origin + (rowOf(Math.round(sec * fps)) + (sec === 0 ? 0 : 0.5)) * cell;
      ctx.moveTo(p, origin + size);
      ctx.lineTo(p, origin + size + 4);
      ctx.moveTo(origin + size, p);
      ctx.lineTo(origin + size + 4, p);
      ctx.textAlign = 'center';
      ctx.fillText(`${sec}`, Math.min(p, origin + size - 6), origin + size + 5);
      ctx.textAlign = 'left';
      ctx.textBaseline = 'middle';
      ctx.fillText(`${sec}`, origin + size + 6, Math.max(p, origin + 6));
      ctx.textBaseline = 'top';
    }
    ctx.stroke();
    ctx.textAlign = 'right';
    ctx.fillText('s', origin + size + axis - 2, origin + size + 5);
    ctx.textAlign = 'left';
    if (this.hoverFrame !== null) {
      const p = origin + (rowOf(this.hoverFrame) + 0.5) * cell;
      ctx.strokeStyle = HOVER;
      ctx.beginPath();
      ctx.moveTo(p, 0);
      ctx.lineTo(p, origin + size);
      ctx.moveTo(0, p);
      ctx.lineTo(origin + size, p);
      ctx.stroke();
    }
  }

  private buildSpaceImage(result: SegmentationResult | null): void {
    this.spaceImage = null;
    this.spaceGroups = result ? spaceGroups(result.teaching.spaceRows) : [];
    // With the context left out (the paper), CFSFDP clusters the frame features instead.
    const space = this.spaceGroups.some((g) => g.label === 'joint speeds') || !result ? 'Behaviour context' : 'Frame features';
    this.spaceTitle.textContent = space;
    if (!result) return;
    const t = result.teaching;
    const rows = t.spaceRows.length;
    const n = t.reducedStart.length;
    if (rows === 0 || n === 0 || t.space.length < rows * n || result.frames <= 0) return;
    this.spaceTitle.textContent = `${space}: ${rows} rows × ${n} reduced frames`;
    const columns = Math.min(result.frames, SPACE_COLUMNS);
    const reducedOfColumn = Int32Array.from({ length: columns }, (_, c) =>
      reducedFrameOf(t.reducedStart, Math.floor((c * result.frames) / columns)),
    );
    this.spaceImage = heatImage(columns, rows, (c, row) => t.space[row * n + reducedOfColumn[c]]);
  }

  private drawSpace(): void {
    const canvas = this.spaceCanvas;
    const model = this.model;
    const rows = model?.result.teaching.spaceRows.length ?? 0;
    const rowHeight = spaceRowHeight(rows);
    const width = Math.max(300, this.els.space.clientWidth);
    const height = this.spaceImage ? rows * rowHeight : 40;
    const ctx = sizedContext(canvas, width, height);
    ctx.fillStyle = '#16212b';
    ctx.fillRect(0, 0, width, height);
    ctx.font = '11px system-ui';
    if (!model || !this.spaceImage) {
      ctx.fillStyle = AXIS_STROKE;
      ctx.fillText(model ? 'No clustered space for this result.' : 'Run a segmentation to see this plot.', 8, 20);
      return;
    }
    const frames = model.result.frames;
    const span = width - SPACE_GUTTER;
    const xOf = (frame: number) => SPACE_GUTTER + (frame / frames) * span;
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.spaceImage, SPACE_GUTTER, 0, span, height);
    ctx.textBaseline = 'middle';
    ctx.strokeStyle = '#0c1218';
    ctx.lineWidth = 2;
    const rowNames = model.result.teaching.spaceRows;
    for (const group of this.spaceGroups) {
      ctx.fillStyle = AXIS_STROKE;
      if (rowHeight < SPACE_NAMED_ROW) {
        ctx.fillText(`${group.label} (${group.count})`, 4, (group.first + group.count / 2) * rowHeight);
      } else {
        // Each row by name; a group of joints also by its kind, written upwards beside them.
        ctx.font = '9.5px system-ui';
        for (let row = group.first; row < group.first + group.count; row++)
          ctx.fillText(spaceRowName(rowNames[row], group.label), 18, (row + 0.5) * rowHeight);
        ctx.font = '11px system-ui';
        if (group.count > 1 && ctx.measureText(group.label).width < group.count * rowHeight - 4) {
          ctx.save();
          ctx.translate(8, (group.first + group.count / 2) * rowHeight);
          ctx.rotate(-Math.PI / 2);
          ctx.textAlign = 'center';
          ctx.fillText(group.label, 0, 0);
          ctx.restore();
        }
      }
      if (group.first > 0) {
        ctx.beginPath();
        ctx.moveTo(SPACE_GUTTER, group.first * rowHeight);
        ctx.lineTo(width, group.first * rowHeight);
        ctx.stroke();
      }
    }
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.75)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let k = 1; k < model.segments.length; k++) {
      const x = Math.round(xOf(model.segments[k].start)) + 0.5;
      ctx.moveTo(x, 0);
      ctx.lineTo(x, height);
    }
    ctx.stroke();
    this.spaceLegend.replaceChildren(
      ...lineLegend([
        { colour: '#ffffff', text: 'the result’s cuts', dashed: false },
        ...(model.truthCuts?.length ? [{ colour: TRUTH, text: 'the ground truth’s', dashed: true }] : []),
      ]).childNodes,
    );
    if (model.truthCuts?.length) {
      ctx.save();
      ctx.strokeStyle = TRUTH;
      ctx.lineWidth = 2;
      ctx.setLineDash([5, 3]);
      ctx.beginPath();
      for (const cut of model.truthCuts) {
        const x = Math.round(xOf(cut)) + 0.5;
        ctx.moveTo(x, 0);
        ctx.lineTo(x, height);
      }
      ctx.stroke();
      ctx.restore();
    }
    if (this.hoverFrame !== null) {
      ctx.strokeStyle = HOVER;
      ctx.beginPath();
      ctx.moveTo(xOf(this.hoverFrame + 0.5), 0);
      ctx.lineTo(xOf(this.hoverFrame + 0.5), height);
      ctx.stroke();
    }
  }

  private onSpaceMove(e: MouseEvent): void {
    const model = this.model;
    if (!model || !this.spaceImage) return;
    const cell = spaceCell(model.result, this.spaceCanvas.clientWidth, e.offsetX, e.offsetY);
    if (!cell) {
      this.spaceReadout.textContent = '';
      return this.onHover(null);
    }
    const t = model.result.teaching;
    const r = reducedFrameOf(t.reducedStart, cell.frame);
    const value = t.space[cell.row * t.reducedStart.length + r];
    this.spaceReadout.textContent = `frame ${cell.frame}: ${t.spaceRows[cell.row]} ${value.toFixed(2)} (0 = its least over the take, 1 = its most)`;
    this.onHover(cell.frame);
  }

  private onSimilarityMove(e: MouseEvent): void {
    const model = this.model;
    if (!model || !this.simImage) return;
    const t = model.result.teaching;
    const n = t.similaritySize;
    const { strip, size } = similarityLayout(this.simCanvas.clientWidth);
    const cell = size / n;
    // The column under the pointer picks the frame (rows and columns index the same frames).
    const col = Math.floor((e.offsetX - strip - 1) / cell);
    if (col < 0 || col >= n) return this.onHover(null);
    this.onHover(t.similarityFrames[col]);
  }
}

/** The similarity matrix's canvas: cluster strips on top and left, time axes under and right. */
function similarityLayout(side: number): { strip: number; axis: number; size: number } {
  const strip = 7;
  const axis = 26;
  return { strip, axis, size: side - strip - 1 - axis };
}

// ---- the clustered space ----
// One row per feature of the space CFSFDP clustered, one column per original frame (each shows
// its reduced frame's value), so it lines up with the timeline; the result's cuts across it.

const SPACE_GUTTER = 132; // px for the group labels on the left
const SPACE_ROW = { context: 11, features: 4 }; // px per row: 27 rows of context, 50 of features
const SPACE_NAMED_ROW = 9; // rows at least this tall are named one by one
const SPACE_COLUMNS = 2048; // at most this many image columns; the canvas stretches them

function spaceRowHeight(rows: number): number {
  return rows > 30 ? SPACE_ROW.features : SPACE_ROW.context;
}

/** A row's name beside it: the joint for a group of joints ("lradius"), else the whole name. */
function spaceRowName(name: string, group: string): string {
  return group === 'centre distances' || group === 'joint speeds' ? name.split(' ')[0] : name;
}

/** Which frame and row lie under (x, y) of the plot, CSS px; null outside the image. */
function spaceCell(result: SegmentationResult, width: number, x: number, y: number): { frame: number; row: number } | null {
  const rows = result.teaching.spaceRows.length;
  const row = Math.floor(y / spaceRowHeight(rows));
  const span = width - SPACE_GUTTER;
  if (x < SPACE_GUTTER || span <= 0 || row < 0 || row >= rows) return null;
  return { frame: Math.min(result.frames - 1, Math.floor(((x - SPACE_GUTTER) / span) * result.frames)), row };
}

/** A filled dot at data (x, y), radius in CSS px, ringed dark so it stands out on the grey ones. */
function dot(u: uPlot, x: number, y: number, colour: string, radius: number): void {
  const ctx = u.ctx;
  ctx.save();
  ctx.beginPath();
  ctx.arc(u.valToPos(x, 'x', true), u.valToPos(y, 'y', true), radius * devicePixelRatio, 0, 2 * Math.PI);
  ctx.fillStyle = colour;
  ctx.fill();
  ctx.lineWidth = 1.5 * devicePixelRatio;
  ctx.strokeStyle = '#0f161d';
  ctx.stroke();
  ctx.restore();
}

/** A one-line legend: a short solid or dashed line in each entry's colour, then its text. */
function lineLegend(entries: { colour: string; text: string; dashed?: boolean }[]): HTMLElement {
  const list = document.createElement('ul');
  list.className = 'line-legend';
  for (const entry of entries) {
    const item = document.createElement('li');
    const line = document.createElement('span');
    line.className = 'line';
    line.style.borderTop = `${entry.dashed === undefined ? 2 : 1.5}px ${entry.dashed ? 'dashed' : 'solid'} ${entry.colour}`;
    item.append(line, entry.text);
    list.append(item);
  }
  return list;
}

/** A straight line from (x0, y0) to (x1, y1) in canvas px (width in CSS px). */
function strokeLine(u: uPlot, x0: number, y0: number, x1: number, y1: number, colour: string, width: number, dashed: boolean): void {
  const ctx = u.ctx;
  ctx.save();
  ctx.strokeStyle = colour;
  ctx.lineWidth = width * devicePixelRatio;
  ctx.setLineDash(dashed ? [5, 4] : []);
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  ctx.restore();
}

/** A line across the plotting area at x value `x` (width in CSS px); returns its canvas x. */
function verticalLine(u: uPlot, x: number, colour: string, width: number, dashed: boolean): number {
  const px = u.valToPos(x, 'x', true);
  strokeLine(u, px, u.bbox.top, px, u.bbox.top + u.bbox.height, colour, width, dashed);
  return px;
}

/** A line across the plotting area at y value `y` (width in CSS px). */
function horizontalLine(u: uPlot, y: number, colour: string, width: number, dashed: boolean): void {
  const py = u.valToPos(y, 'y', true);
  strokeLine(u, u.bbox.left, py, u.bbox.left + u.bbox.width, py, colour, width, dashed);
}

/** Draws a ring around a data point (the hovered frame). */
function ring(u: uPlot, x: number, y: number): void {
  const ctx = u.ctx;
  const px = u.valToPos(x, 'x', true);
  const py = u.valToPos(y, 'y', true);
  ctx.save();
  ctx.strokeStyle = HOVER;
  ctx.lineWidth = 2 * devicePixelRatio;
  ctx.beginPath();
  ctx.arc(px, py, 7 * devicePixelRatio, 0, Math.PI * 2);
  ctx.stroke();
  ctx.restore();
}

/** The canvas sized to width x height CSS px at the screen's pixel ratio, drawn on in CSS px. */
function sizedContext(canvas: HTMLCanvasElement, width: number, height: number): CanvasRenderingContext2D {
  const dpr = window.devicePixelRatio || 1;
  canvas.style.width = `${width}px`;
  canvas.style.height = `${height}px`;
  canvas.width = Math.round(width * dpr);
  canvas.height = Math.round(height * dpr);
  const ctx = canvas.getContext('2d')!;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}

/** An image of width x height pixels coloured by heat(value(x, y)), value in [0, 1]. */
function heatImage(width: number, height: number, value: (x: number, y: number) => number): HTMLCanvasElement {
  const image = document.createElement('canvas');
  image.width = width;
  image.height = height;
  const ctx = image.getContext('2d')!;
  const data = ctx.createImageData(width, height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const [r, g, b] = heat(value(x, y));
      const i = (y * width + x) * 4;
      data.data[i] = r;
      data.data[i + 1] = g;
      data.data[i + 2] = b;
      data.data[i + 3] = 255;
    }
  }
  ctx.putImageData(data, 0, 0);
  return image;
}

/** A dark-to-bright ramp (black, purple, orange, pale yellow), readable on the dark theme. */
function heat(v: number): [number, number, number] {
  const stops: [number, number, number][] = [
    [8, 8, 24],
    [84, 22, 110],
    [190, 55, 82],
    [250, 150, 40],
    [252, 240, 170],
  ];
  const x = Math.min(1, Math.max(0, v)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const f = x - i;
  const a = stops[i];
  const b = stops[i + 1];
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
}
