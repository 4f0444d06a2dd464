// The segment timeline, drawn on a canvas: an axis, one tier per segmentation (result, initial
// CFSFDP stage, ground truth), cut ticks, the playhead, the hovered frame and the loop range.
// Pointer: click/drag seeks; dragging a cut on the result tier moves it; Shift+drag selects a loop
// range; wheel zooms around the pointer, Shift+wheel (or a horizontal wheel) pans. The geometry
// lives in app/timeline-model.ts; this file only draws and translates events.

import type { Segment } from '../core/types';
import { slotColour } from '../app/colors';
import { formatDuration } from '../app/format';
import {
  frameAtX,
  frameToX,
  hitCut,
  panBy,
  refinementOf,
  scoredCut,
  gapsOf,
  segmentIndexAt,
  trueCutAt,
  tickStep,
  ticks,
  tierAt,
  tierLayout,
  xToFrame,
  zoomAt,
  type CutScores,
  type TierBox,
  type TimelineView,
} from '../app/timeline-model';

export interface Tier {
  /** annotation-N: the N-th annotation tier read with an ELAN file (labelled stretches, like the truth). */
  id: 'final' | 'initial' | 'paper' | 'truth' | 'library' | `annotation-${number}`;
  title: string;
  segments: readonly Segment[];
  /** Palette slot per cluster id. */
  slots: readonly number[];
  /** Or a colour per cluster id (the behaviour library's own), which the slots then give way to. */
  colours?: readonly string[];
  /** Display name per cluster id (labels for the truth). */
  names: readonly string[];
  /** Cuts can be dragged on this tier. */
  editable?: boolean;
  /** ACA's segments before the cut refinement: each moved cut shows where it came from. */
  acaSegments?: readonly Segment[];
  /**
   * The scores of these segments against the truth: on the result tier, which cuts counted as
   * correct; on the truth tier, the window around each true cut where a cut counts.
   */
  scores?: CutScores | null;
  /** First frame of each window this tier was segmented in (a long take's initial tier); dashed lines. */
  windowStarts?: readonly number[];
}

export interface TimelineModel {
  frames: number;
  fps: number;
  view: TimelineView;
  tiers: Tier[];
  playhead: number;
  hoverFrame: number | null;
  range: { start: number; end: number } | null;
}

export interface TimelineCallbacks {
  seek(frame: number): void;
  hover(frame: number | null): void;
  viewChange(view: TimelineView): void;
  /** A cut is being dragged (done = false) or was dropped (done = true). */
  moveCut(segmentIndex: number, frame: number, done: boolean): void;
  selectRange(start: number, end: number): void;
  /** Double-click on a segment of a tier: play it once. */
  playSegment(start: number, end: number): void;
}

const GUTTER = 78; // px for tier titles at the left
const AXIS = 18;

/** Where draw() puts things: x of a frame, the tiers' width and the canvas height (CSS px). */
interface DrawArea {
  x: (frame: number) => number;
  w: number;
  height: number;
}

type Drag = { kind: 'seek' } | { kind: 'cut'; index: number } | { kind: 'range'; anchor: number };

export class Timeline {
  private ctx: CanvasRenderingContext2D;
  private model: TimelineModel | null = null;
  private drag: Drag | null = null;
  private queued = false;
  private boxes: TierBox[] = [];
  private lastCutFrame: number | null = null;

  constructor(
    private canvas: HTMLCanvasElement,
    private tooltip: HTMLElement,
    private callbacks: TimelineCallbacks,
  ) {
    this.ctx = canvas.getContext('2d')!;
    new ResizeObserver(() => this.requestDraw()).observe(canvas);
    canvas.addEventListener('pointerdown', (e) => this.onPointerDown(e));
    canvas.addEventListener('pointermove', (e) => this.onPointerMove(e));
    canvas.addEventListener('pointerup', (e) => this.onPointerUp(e));
    canvas.addEventListener('pointercancel', () => {
      // A cut drag interrupted by the system still ends, where it was last shown.
      if (this.drag?.kind === 'cut' && this.lastCutFrame !== null) this.callbacks.moveCut(this.drag.index, this.lastCutFrame, true);
      this.drag = null;
    });
    canvas.addEventListener('pointerleave', () => {
      this.tooltip.hidden = true;
      if (!this.drag) this.callbacks.hover(null);
    });
    canvas.addEventListener('wheel', (e) => this.onWheel(e), { passive: false });
    canvas.addEventListener('dblclick', (e) => {
      const model = this.model;
      if (!model) return;
      const { x, y } = this.local(e);
      const tier = model.tiers.find((t) => t.id === tierAt(this.boxes, y)?.name);
      if (!tier || x < 0) return;
      const s = tier.segments[segmentIndexAt(tier.segments, frameAtX(model.view, this.width, x, model.frames))];
      if (s) this.callbacks.playSegment(s.start, s.end);
    });
  }

  update(model: TimelineModel): void {
    this.model = model;
    // The window starts drawn on a long take's initial tier, for scripts and tests.
    const starts = (model.tiers.find((t) => t.windowStarts)?.windowStarts ?? []).join(',');
    if (this.canvas.dataset.windowStarts !== starts) this.canvas.dataset.windowStarts = starts;
    this.requestDraw();
  }

  /**
   * Another motion is shown: what the tooltip says is of the previous one, so it goes (until the
   * pointer moves again).
   */
  motionChanged(): void {
    this.tooltip.hidden = true;
  }

  /** Width of the tier area in CSS pixels. */
  private get width(): number {
    return Math.max(1, this.canvas.clientWidth - GUTTER);
  }

  private requestDraw(): void {
    if (this.queued) return;
    this.queued = true;
    requestAnimationFrame(() => {
      this.queued = false;
      this.draw(true);
    });
  }

  /** The timeline as a PNG, drawn without the hover marker. */
  toPng(): Promise<Blob | null> {
    this.draw(false);
    return new Promise((resolve) =>
      this.canvas.toBlob((blob) => {
        this.draw(true);
        resolve(blob);
      }, 'image/png'),
    );
  }

  private draw(withHover: boolean): void {
    const { canvas, ctx } = this;
    const dpr = window.devicePixelRatio || 1;
    const cssW = canvas.clientWidth;
    const cssH = canvas.clientHeight;
    if (canvas.width !== Math.round(cssW * dpr) || canvas.height !== Math.round(cssH * dpr)) {
      canvas.width = Math.round(cssW * dpr);
      canvas.height = Math.round(cssH * dpr);
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#16212b';
    ctx.fillRect(0, 0, cssW, cssH);
    const model = this.model;
    if (!model || model.frames <= 0) return;
    const w = this.width;
    const area: DrawArea = { x: (f: number) => GUTTER + frameToX(model.view, w, f), w, height: cssH };
    this.boxes = tierLayout(
      model.tiers.map((t) => t.id),
      cssH - 2,
      AXIS,
      4,
    );
    this.drawAxis(model, area);
    // Loop range under the tiers.
    if (model.range) {
      ctx.fillStyle = 'rgba(255, 209, 102, 0.13)';
      const x0 = Math.max(GUTTER, area.x(model.range.start));
      const x1 = Math.min(GUTTER + w, area.x(model.range.end));
      if (x1 > x0) ctx.fillRect(x0, AXIS, x1 - x0, cssH - AXIS);
    }
    ctx.save();
    ctx.beginPath();
    ctx.rect(GUTTER, 0, w, cssH);
    ctx.clip();
    model.tiers.forEach((tier, i) => this.drawTier(tier, this.boxes[i], area));
    this.drawPlayhead(model, area, withHover);
    ctx.restore();
    // Tier titles in the gutter.
    ctx.fillStyle = '#16212b';
    ctx.fillRect(0, 0, GUTTER, cssH);
    ctx.font = '600 11px system-ui, sans-serif';
    model.tiers.forEach((tier, i) => {
      ctx.fillStyle = '#e3e9ee';
      ctx.fillText(fit(ctx, tier.title, GUTTER - 12), 8, this.boxes[i].y + this.boxes[i].height / 2);
    });
    ctx.fillStyle = '#93a4b3';
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillText(`${model.frames} fr`, 8, AXIS / 2);
  }

  /** The axis with ticks in seconds (frames when zoomed far in). */
  private drawAxis(model: TimelineModel, area: DrawArea): void {
    const ctx = this.ctx;
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    const step = tickStep(model.view, area.w, model.fps);
    ctx.strokeStyle = '#2b3b4a';
    ctx.fillStyle = '#93a4b3';
    for (const f of ticks(model.view, step.frames)) {
      const px = Math.round(area.x(f)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(px, AXIS - 5);
      ctx.lineTo(px, area.height);
      ctx.stroke();
      const label = step.unit === 's' ? `${+(f / model.fps).toFixed(2)} s` : `${Math.round(f)}`;
      ctx.fillText(label, px + 3, AXIS / 2);
    }
  }

  /** One tier: its segments, then what is drawn over them. */
  private drawTier(tier: Tier, box: { y: number; height: number }, area: DrawArea): void {
    const ctx = this.ctx;
    const { x, w } = area;
    if (tier.segments.length === 0) {
      ctx.fillStyle = '#1d2a36';
      ctx.fillRect(GUTTER, box.y, w, box.height);
      ctx.fillStyle = '#93a4b3';
      ctx.font = '11px system-ui, sans-serif';
      ctx.fillText('not segmented yet', GUTTER + 8, box.y + box.height / 2);
    }
    // The truth's unlabelled frames (annotations leave gaps): grey, named where they fit.
    if (tier.id === 'truth' && tier.segments.length) {
      for (const gap of gapsOf(tier.segments, this.model!.frames)) {
        const x0 = Math.max(GUTTER, x(gap.start)),
          x1 = Math.min(GUTTER + w, x(gap.end));
        if (x1 <= x0) continue;
        ctx.fillStyle = '#2a3540';
        ctx.fillRect(x0, box.y, x1 - x0, box.height);
        if (x1 - x0 > 70 && box.height >= 14) {
          ctx.fillStyle = '#93a4b3';
          ctx.font = 'italic 11px system-ui, sans-serif';
          ctx.fillText('unlabelled', x0 + 4, box.y + box.height / 2);
        }
      }
    }
    for (const s of tier.segments) {
      const x0 = x(s.start);
      const x1 = x(s.end);
      if (x1 < GUTTER || x0 > GUTTER + w) continue;
      ctx.fillStyle = tier.colours?.[s.cluster] ?? slotColour(tier.slots[s.cluster] ?? -1);
      ctx.fillRect(x0, box.y, Math.max(1, x1 - x0), box.height);
      // Name inside the block when it fits.
      const name = tier.names[s.cluster] ?? '';
      const room = x1 - x0 - 8;
      if (room > 30 && box.height >= 14) {
        ctx.fillStyle = 'rgba(0, 0, 0, 0.78)';
        ctx.font = '11px system-ui, sans-serif';
        ctx.fillText(fit(ctx, name, room), Math.max(x0, GUTTER) + 4, box.y + box.height / 2);
      }
    }
    if (tier.acaSegments) this.drawRefinementTicks(tier, tier.acaSegments, box, area);
    // Truth tier: the window around each true cut inside which a reported cut counts.
    if (tier.id === 'truth' && tier.scores) {
      ctx.fillStyle = 'rgba(255, 255, 255, 0.28)';
      for (const win of tier.scores.true_cut_windows) {
        const from = Math.max(GUTTER, x(win.lo)),
          to = Math.min(GUTTER + w, x(win.hi + 1));
        if (to > from) ctx.fillRect(from, box.y, to - from, box.height);
      }
    }
    // Cut ticks: dark separators, taller on the editable tier.
    ctx.fillStyle = tier.editable ? '#ffffff' : '#0f161d';
    for (let k = 1; k < tier.segments.length; k++) {
      const px = x(tier.segments[k].start);
      if (px < GUTTER - 2 || px > GUTTER + w + 2) continue;
      ctx.fillRect(Math.round(px) - 1, box.y - (tier.editable ? 2 : 0), 2, box.height + (tier.editable ? 4 : 0));
    }
    if (tier.windowStarts && tier.windowStarts.length > 1) this.drawWindowStarts(tier.windowStarts, box, area);
    if (tier.id === 'final' && tier.scores) this.drawVerdicts(tier, tier.scores, box, area);
  }

  /** Where the refinement moved a cut from: a short hollow tick at the top, joined to the cut. */
  private drawRefinementTicks(tier: Tier, aca: readonly Segment[], box: { y: number }, area: DrawArea): void {
    const ctx = this.ctx;
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.85)';
    ctx.lineWidth = 1;
    for (let k = 1; k < tier.segments.length; k++) {
      const moved = refinementOf(tier.segments, aca, k);
      if (!moved || moved.aca === moved.refined) continue;
      const from = Math.round(area.x(moved.aca)) + 0.5,
        to = Math.round(area.x(moved.refined)) + 0.5;
      ctx.strokeRect(from - 1.5, box.y + 1.5, 3, 5);
      ctx.beginPath();
      ctx.moveTo(from, box.y + 4);
      ctx.lineTo(to, box.y + 4);
      ctx.stroke();
    }
  }

  /** A long take's initial tier: where each window of its segmentation begins (over the cut tick that its first segment starts with). */
  private drawWindowStarts(starts: readonly number[], box: { y: number; height: number }, area: DrawArea): void {
    const ctx = this.ctx;
    ctx.save();
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.9)';
    ctx.lineWidth = 1;
    ctx.setLineDash([3, 3]);
    for (const start of starts.slice(1)) {
      const px = Math.round(area.x(start)) + 0.5;
      if (px < GUTTER || px > GUTTER + area.w) continue;
      ctx.beginPath();
      ctx.moveTo(px, box.y - 3);
      ctx.lineTo(px, box.y + box.height + 3);
      ctx.stroke();
    }
    ctx.restore();
  }

  /**
   * Result tier: a dot at the foot of each scored cut, bluish green if it found a true cut,
   * vermilion if it counts as wrong (Okabe-Ito, told apart without red-green vision).
   */
  private drawVerdicts(tier: Tier, scores: CutScores, box: { y: number; height: number }, area: DrawArea): void {
    const ctx = this.ctx;
    for (let k = 1; k < tier.segments.length; k++) {
      const verdict = scoredCut(scores, tier.segments[k].start);
      if (!verdict) continue;
      const px = Math.round(area.x(tier.segments[k].start));
      if (px < GUTTER - 2 || px > GUTTER + area.w + 2) continue;
      ctx.beginPath();
      ctx.arc(px, box.y + box.height - 5, 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = verdict.found ? '#009e73' : '#d55e00';
      ctx.fill();
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = '#ffffff';
      ctx.stroke();
    }
  }

  /** The hovered frame and the playhead, on top. */
  private drawPlayhead(model: TimelineModel, area: DrawArea, withHover: boolean): void {
    const ctx = this.ctx;
    if (withHover && model.hoverFrame !== null) {
      ctx.fillStyle = 'rgba(255, 255, 255, 0.55)';
      ctx.fillRect(Math.round(area.x(model.hoverFrame)), AXIS, 1, area.height - AXIS);
    }
    const ph = Math.round(area.x(model.playhead));
    ctx.fillStyle = '#ff5c5c';
    ctx.fillRect(ph - 1, AXIS - 4, 2, area.height - AXIS + 4);
    ctx.beginPath();
    ctx.moveTo(ph - 5, AXIS - 8);
    ctx.lineTo(ph + 5, AXIS - 8);
    ctx.lineTo(ph, AXIS - 2);
    ctx.fill();
  }

  private local(e: MouseEvent): { x: number; y: number } {
    const r = this.canvas.getBoundingClientRect();
    return { x: e.clientX - r.left - GUTTER, y: e.clientY - r.top };
  }

  private onPointerDown(e: PointerEvent): void {
    const model = this.model;
    if (!model || e.button !== 0) return;
    const { x, y } = this.local(e);
    if (x < 0) return;
    this.canvas.setPointerCapture(e.pointerId);
    const frame = frameAtX(model.view, this.width, x, model.frames);
    const tier = tierAt(this.boxes, y);
    const tierModel = model.tiers.find((t) => t.id === tier?.name);
    if (e.shiftKey) {
      this.drag = { kind: 'range', anchor: frame };
      return;
    }
    if (tierModel?.editable) {
      const cut = hitCut(tierModel.segments as Segment[], model.view, this.width, x, 5);
      if (cut > 0) {
        this.drag = { kind: 'cut', index: cut };
        this.lastCutFrame = null;
        return;
      }
    }
    this.drag = { kind: 'seek' };
    this.callbacks.seek(frame);
  }

  private onPointerMove(e: PointerEvent): void {
    const model = this.model;
    if (!model) return;
    const { x, y } = this.local(e);
    const exact = xToFrame(model.view, this.width, x);
    const frame = frameAtX(model.view, this.width, x, model.frames);
    if (this.drag?.kind === 'seek') this.callbacks.seek(frame);
    else if (this.drag?.kind === 'cut') {
      this.lastCutFrame = Math.round(exact);
      this.callbacks.moveCut(this.drag.index, this.lastCutFrame, false);
    } else if (this.drag?.kind === 'range')
      this.callbacks.selectRange(Math.min(this.drag.anchor, frame), Math.max(this.drag.anchor, frame) + 1);

    if (x < 0) {
      this.tooltip.hidden = true;
      this.callbacks.hover(null);
      this.canvas.style.cursor = 'default';
      return;
    }
    this.callbacks.hover(frame);
    const tier = tierAt(this.boxes, y);
    const tierModel = model.tiers.find((t) => t.id === tier?.name);
    const overCut = tierModel?.editable && hitCut(tierModel.segments as Segment[], model.view, this.width, x, 5) > 0;
    this.canvas.style.cursor = this.drag?.kind === 'cut' || overCut ? 'ew-resize' : 'crosshair';
    if (this.drag?.kind === 'cut') this.showDragTooltip(this.drag.index, x, y);
    else this.showTooltip(tierModel ?? null, frame, x, y);
  }

  /** While a cut is dragged: that cut, where it is now and the two segments it divides (not what lies under the pointer). */
  private showDragTooltip(index: number, x: number, y: number): void {
    const model = this.model!;
    const segments = model.tiers.find((t) => t.editable)?.segments ?? [];
    const [before, after] = [segments[index - 1], segments[index]];
    if (!before || !after) {
      this.tooltip.hidden = true;
      return;
    }
    const span = (s: Segment) => `${s.start}–${s.end - 1} (${formatDuration((s.end - s.start) / model.fps)})`;
    this.tooltip.textContent = `moving the cut at frame ${after.start} (${(after.start / model.fps).toFixed(2)} s)
before it: frames ${span(before)}
after it: frames ${span(after)}`;
    this.placeTooltip(x, y);
  }

  private onPointerUp(e: PointerEvent): void {
    const model = this.model;
    const drag = this.drag;
    this.drag = null;
    if (!model || !drag) return;
    if (this.canvas.hasPointerCapture(e.pointerId)) this.canvas.releasePointerCapture(e.pointerId);
    const { x } = this.local(e);
    if (drag.kind === 'cut') this.callbacks.moveCut(drag.index, Math.round(xToFrame(model.view, this.width, x)), true);
    if (drag.kind === 'range') {
      const frame = frameAtX(model.view, this.width, x, model.frames);
      this.callbacks.selectRange(Math.min(drag.anchor, frame), Math.max(drag.anchor, frame) + 1);
    }
  }

  private onWheel(e: WheelEvent): void {
    const model = this.model;
    if (!model) return;
    e.preventDefault();
    const { x } = this.local(e);
    const w = this.width;
    const horizontal = Math.abs(e.deltaX) > Math.abs(e.deltaY);
    const delta = horizontal ? e.deltaX : e.deltaY;
    let view: TimelineView;
    if (e.shiftKey || horizontal) {
      const framesPerPx = (model.view.end - model.view.start) / w;
      view = panBy(model.view, model.frames, delta * framesPerPx);
    } else {
      const anchor = xToFrame(model.view, w, Math.max(0, x));
      view = zoomAt(model.view, model.frames, anchor, Math.exp(delta * 0.0015));
    }
    this.callbacks.viewChange(view);
  }

  private showTooltip(tier: Tier | null, frame: number, x: number, y: number): void {
    const model = this.model!;
    if (!tier) {
      this.tooltip.hidden = true;
      return;
    }
    const i = segmentIndexAt(tier.segments, frame);
    if (i < 0) {
      const gap = tier.id === 'truth' ? gapsOf(tier.segments, model.frames).find((g) => frame >= g.start && frame < g.end) : undefined;
      this.tooltip.hidden = true;
      if (gap) {
        this.tooltip.textContent = `unlabelled: frames ${gap.start}–${gap.end - 1} (${formatDuration((gap.end - gap.start) / model.fps)}), left out of the scores`;
        this.placeTooltip(x, y);
      }
      return;
    }
    const s = tier.segments[i];
    const sec = (f: number) => (f / model.fps).toFixed(2);
    // Over a cut: what is known about it (where ACA had it, how the scores judged it).
    const cut = hitCut(tier.segments as Segment[], model.view, this.width, x, 5);
    const notes: string[] = [];
    if (cut > 0) {
      const at = tier.segments[cut].start;
      const moved = tier.acaSegments ? refinementOf(tier.segments, tier.acaSegments, cut) : null;
      if (moved) {
        const shift = moved.refined - moved.aca;
        notes.push(
          shift === 0
            ? 'ACA put it here; the refinement kept it'
            : `ACA put it at ${moved.aca}; the refinement moved it\n${shift > 0 ? '+' : ''}${shift} fr ` +
                `(${shift > 0 ? '+' : ''}${sec(shift)} s) to where the ±0.5 s context\nturns nearer the next cluster`,
        );
      }
      const verdict = tier.id === 'final' ? scoredCut(tier.scores ?? null, at) : null;
      if (verdict?.found) {
        notes.push(
          `counts as correct: inside ${verdict.found.lo}–${verdict.found.hi},\nthe window of the true cut at ${verdict.found.frame}`,
        );
      } else if (verdict) {
        const held = tier.scores!.true_cut_windows.some((win) => win.lo <= at && at <= win.hi);
        notes.push(
          held
            ? 'counts as wrong: the true cut whose window\nholds it was found by another cut'
            : "counts as wrong: no true cut's window holds it",
        );
      }
      const truthCut = tier.id === 'truth' ? trueCutAt(tier.scores ?? null, at) : null;
      if (truthCut) {
        notes.push(
          `a cut inside ${truthCut.lo}–${truthCut.hi} counts as finding it\n` +
            (truthCut.foundBy === null ? 'missed: no reported cut found it' : `found by the cut at ${truthCut.foundBy}`) +
            (truthCut.nearest === null || truthCut.nearest === 0
              ? ''
              : `\nthe nearest cut is ${Math.abs(truthCut.nearest)} frames (${sec(Math.abs(truthCut.nearest))} s) ${truthCut.nearest > 0 ? 'later' : 'earlier'}`),
        );
      }
      if (notes.length) notes.unshift(`${tier.id === 'truth' ? 'true cut' : 'cut'} at frame ${at} (${sec(at)} s)`);
    }
    const starts = tier.windowStarts ?? [];
    const windowAt = starts.findIndex((f, k) => k > 0 && Math.abs(frameToX(model.view, this.width, f) - x) <= 5);
    if (windowAt > 0 && notes.length === 0) {
      notes.push(
        `window ${windowAt + 1} of ${starts.length} begins at frame ${starts[windowAt]} (${sec(starts[windowAt])} s):\n` +
          'a long take gets its initial segmentation window by window,\nthe clusters of different windows linked where alike',
      );
    }
    if (notes.length) {
      this.tooltip.textContent = notes.join('\n');
    } else {
      const name = tier.names[s.cluster] ?? `cluster ${s.cluster + 1}`;
      const id = tier.id === 'truth' || tier.id.startsWith('annotation-') ? '' : ` (cluster ${s.cluster + 1})`;
      this.tooltip.textContent =
        `${tier.title} #${i + 1}: ${name}${id}\n` +
        `frames ${s.start}–${s.end - 1} (${s.end - s.start} fr)\n` +
        `${sec(s.start)} s – ${sec(s.end)} s, ${formatDuration((s.end - s.start) / model.fps)}`;
    }
    this.placeTooltip(x, y);
  }

  /** Shows the tooltip beside the pointer, inside the canvas. */
  private placeTooltip(x: number, y: number): void {
    this.tooltip.style.whiteSpace = 'pre';
    this.tooltip.hidden = false;
    const parentWidth = this.canvas.clientWidth;
    const tipWidth = this.tooltip.offsetWidth;
    const left = Math.min(GUTTER + x + 12, parentWidth - tipWidth - 4);
    this.tooltip.style.left = `${Math.max(4, left)}px`;
    this.tooltip.style.top = `${Math.max(2, y - 56)}px`;
  }

  /** For keyboard zoom: zooms around the playhead. */
  zoomBy(factor: number): void {
    const model = this.model;
    if (!model) return;
    this.callbacks.viewChange(zoomAt(model.view, model.frames, model.playhead, factor));
  }
}

/** Truncates text with an ellipsis to fit `width` pixels. */
function fit(ctx: CanvasRenderingContext2D, text: string, width: number): string {
  if (ctx.measureText(text).width <= width) return text;
  let lo = 0;
  let hi = text.length;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (ctx.measureText(text.slice(0, mid) + '…').width <= width) lo = mid;
    else hi = mid - 1;
  }
  return lo > 0 ? text.slice(0, lo) + '…' : '';
}
