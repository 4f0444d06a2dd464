// ELAN's annotation files (.eaf, EAF 3.0), so that segmentations move to and from the tool
// annotators use: written with one time-aligned tier per segmentation (the result, the truth, the
// paper's), times in milliseconds; read back as tiers of labelled stretches.
//
// The element order is EAF 3.0's (EAFv3.0.xsd): HEADER, TIME_ORDER, TIER*, LINGUISTIC_TYPE*,
// LOCALE*, LANGUAGE*, CONSTRAINT*, CONTROLLED_VOCABULARY*, LEXICON_REF*, EXTERNAL_REF*, as ELAN
// itself writes it. Reading keeps what the studio can show: the time-aligned annotations of each
// tier (a time slot without a value, as ELAN leaves inside a subdivision, takes its place between
// the aligned slots around it in TIME_ORDER, as ELAN shows it); it says what it leaves out
// (dependent tiers of symbolic annotations, controlled vocabularies).
//
// Pure (its own small XML reader, no DOM), so it can be tested in Node.

export interface EafAnnotation {
  startMs: number;
  endMs: number;
  value: string;
}

export interface EafTier {
  id: string;
  /** LINGUISTIC_TYPE_REF. */
  type: string;
  /** PARENT_REF: the tier this one depends on, or null. */
  parent: string | null;
  /** Its time-aligned annotations in time order (REF_ANNOTATIONs are not: see `references`). */
  annotations: EafAnnotation[];
  /** REF_ANNOTATIONs: symbolic annotations that point at another tier's, with no time of their own. */
  references: number;
}

export interface EafDocument {
  tiers: EafTier[];
  timeSlots: number;
  /** Time slots without a value (placed between their aligned neighbours). */
  unalignedSlots: number;
  controlledVocabularies: string[];
  /** PROPERTY elements of the HEADER, by name. */
  properties: Record<string, string>;
}

// ---- a small XML reader: elements, attributes, text; comments, declarations and CDATA ----

export interface XmlElement {
  name: string;
  attributes: Record<string, string>;
  children: XmlElement[];
  text: string;
}

const ENTITIES: Record<string, string> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };

function decode(text: string): string {
  return text.replace(/&(#x[0-9a-f]+|#\d+|\w+);/gi, (whole, name: string) => {
    if (name[0] === '#') {
      const code = name[1] === 'x' || name[1] === 'X' ? parseInt(name.slice(2), 16) : parseInt(name.slice(1), 10);
      return Number.isFinite(code) ? String.fromCodePoint(code) : whole;
    }
    return ENTITIES[name] ?? whole;
  });
}

/** The document element of an XML text; throws "line N: message" on what it cannot read. */
export function parseXml(text: string): XmlElement {
  const lineAt = (i: number) => text.slice(0, i).split('\n').length;
  const stack: XmlElement[] = [];
  let root: XmlElement | null = null;
  let i = 0;
  while (i < text.length) {
    const lt = text.indexOf('<', i);
    const chunk = text.slice(i, lt < 0 ? text.length : lt);
    if (stack.length) stack[stack.length - 1].text += decode(chunk);
    else if (chunk.trim()) throw new Error(`line ${lineAt(i)}: text outside the document element`);
    if (lt < 0) break;
    if (text.startsWith('<!--', lt)) {
      const end = text.indexOf('-->', lt);
      if (end < 0) throw new Error(`line ${lineAt(lt)}: unterminated comment`);
      i = end + 3;
    } else if (text.startsWith('<![CDATA[', lt)) {
      const end = text.indexOf(']]>', lt);
      if (end < 0) throw new Error(`line ${lineAt(lt)}: unterminated CDATA section`);
      if (stack.length) stack[stack.length - 1].text += text.slice(lt + 9, end);
      i = end + 3;
    } else if (text.startsWith('<?', lt) || text.startsWith('<!', lt)) {
      const end = text.indexOf('>', lt);
      if (end < 0) throw new Error(`line ${lineAt(lt)}: unterminated declaration`);
      i = end + 1;
    } else if (text.startsWith('</', lt)) {
      const end = text.indexOf('>', lt);
      const name = text.slice(lt + 2, end).trim();
      const open = stack.pop();
      if (end < 0 || !open || open.name !== name)
        throw new Error(`line ${lineAt(lt)}: </${name}> closes ${open ? `<${open.name}>` : 'nothing'}`);
      i = end + 1;
    } else {
      const tag = /^<([\w:.-]+)((?:\s+[\w:.-]+\s*=\s*(?:"[^"]*"|'[^']*'))*)\s*(\/?)>/.exec(text.slice(lt, lt + 100_000));
      if (!tag) throw new Error(`line ${lineAt(lt)}: a malformed tag`);
      const attributes: Record<string, string> = {};
      for (const a of tag[2].matchAll(/([\w:.-]+)\s*=\s*(?:"([^"]*)"|'([^']*)')/g)) attributes[a[1]] = decode(a[2] ?? a[3]);
      const element: XmlElement = { name: tag[1], attributes, children: [], text: '' };
      if (stack.length) stack[stack.length - 1].children.push(element);
      else if (root) throw new Error(`line ${lineAt(lt)}: a second document element`);
      else root = element;
      if (!tag[3]) stack.push(element);
      i = lt + tag[0].length;
    }
  }
  if (stack.length) throw new Error(`line ${lineAt(text.length)}: <${stack[stack.length - 1].name}> is not closed`);
  if (!root) throw new Error('line 1: no XML document element');
  return root;
}

const childrenNamed = (e: XmlElement, name: string) => e.children.filter((c) => c.name === name);

/** Reads an .eaf text; throws "file:line: message" (line 0 for what concerns the whole file). */
export function readEaf(text: string, fileName: string): EafDocument {
  let root: XmlElement;
  try {
    root = parseXml(text);
  } catch (e) {
    const m = /^line (\d+): (.*)$/.exec((e as Error).message);
    throw new Error(m ? `${fileName}:${m[1]}: ${m[2]}` : `${fileName}:0: ${(e as Error).message}`);
  }
  if (root.name !== 'ANNOTATION_DOCUMENT') throw new Error(`${fileName}:1: expected an ELAN ANNOTATION_DOCUMENT, got <${root.name}>`);
  const header = childrenNamed(root, 'HEADER')[0];
  const units = header?.attributes.TIME_UNITS ?? 'milliseconds';
  if (units !== 'milliseconds') throw new Error(`${fileName}:0: TIME_UNITS ${units} is not supported (ELAN writes milliseconds)`);
  const properties: Record<string, string> = {};
  for (const p of header ? childrenNamed(header, 'PROPERTY') : []) properties[p.attributes.NAME ?? ''] = p.text.trim();

  // Time slots in TIME_ORDER's order; an unaligned one lies between the aligned ones around it.
  const slots = childrenNamed(childrenNamed(root, 'TIME_ORDER')[0] ?? ({ children: [] as XmlElement[] } as XmlElement), 'TIME_SLOT');
  const values: (number | null)[] = slots.map((s) => (s.attributes.TIME_VALUE === undefined ? null : Number(s.attributes.TIME_VALUE)));
  const times = new Map<string, number>();
  let unaligned = 0;
  for (let k = 0; k < slots.length; k++) {
    let value = values[k];
    if (value === null || !Number.isFinite(value)) {
      unaligned++;
      let before = k - 1,
        after = k + 1;
      while (before >= 0 && values[before] === null) before--;
      while (after < slots.length && values[after] === null) after++;
      const lo = before >= 0 ? values[before]! : 0;
      const hi = after < slots.length ? values[after]! : lo;
      // Evenly between the neighbours, as the unaligned slots of a run share the span.
      value = lo + ((hi - lo) * (k - before)) / (after - before);
    }
    times.set(slots[k].attributes.TIME_SLOT_ID ?? '', value);
  }

  const tiers: EafTier[] = childrenNamed(root, 'TIER').map((t) => {
    const annotations: EafAnnotation[] = [];
    let references = 0;
    for (const a of childrenNamed(t, 'ANNOTATION')) {
      for (const inner of a.children) {
        const value = childrenNamed(inner, 'ANNOTATION_VALUE')
          .map((v) => v.text.trim())
          .join(' ');
        if (inner.name === 'REF_ANNOTATION') references++;
        if (inner.name !== 'ALIGNABLE_ANNOTATION') continue;
        const start = times.get(inner.attributes.TIME_SLOT_REF1 ?? '');
        const end = times.get(inner.attributes.TIME_SLOT_REF2 ?? '');
        if (start === undefined || end === undefined)
          throw new Error(
            `${fileName}:0: annotation ${inner.attributes.ANNOTATION_ID ?? '?'} of tier ${t.attributes.TIER_ID} refers to a missing time slot`,
          );
        annotations.push({ startMs: start, endMs: end, value });
      }
    }
    annotations.sort((x, y) => x.startMs - y.startMs || x.endMs - y.endMs);
    return {
      id: t.attributes.TIER_ID ?? '',
      type: t.attributes.LINGUISTIC_TYPE_REF ?? '',
      parent: t.attributes.PARENT_REF ?? null,
      annotations,
      references,
    };
  });
  return {
    tiers,
    timeSlots: slots.length,
    unalignedSlots: unaligned,
    controlledVocabularies: childrenNamed(root, 'CONTROLLED_VOCABULARY').map((c) => c.attributes.CV_ID ?? ''),
    properties,
  };
}

/** A tier's annotations as labelled frames (0-based, end exclusive) at fps; empty stretches dropped. */
export function tierToFrames(tier: EafTier, fps: number): { start: number; end: number; label: string }[] {
  return tier.annotations
    .map((a) => ({ start: Math.round((a.startMs * fps) / 1000), end: Math.round((a.endMs * fps) / 1000), label: a.value || tier.id }))
    .filter((s) => s.end > s.start);
}

/**
 * The tier to take as a ground truth: one named Truth, else the independent time-aligned tier
 * with the most annotations (ties: the first); null when no tier has a time-aligned annotation.
 */
export function truthTierOf(doc: EafDocument): EafTier | null {
  const aligned = doc.tiers.filter((t) => t.annotations.length > 0);
  const named = aligned.find((t) => t.id.toLowerCase() === 'truth');
  if (named) return named;
  const independent = aligned.filter((t) => t.parent === null);
  const pool = independent.length ? independent : aligned;
  return pool.reduce<EafTier | null>((best, t) => (!best || t.annotations.length > best.annotations.length ? t : best), null);
}

/**
 * What reading `doc` for `chosen` leaves out, in words, for a notice ('' when nothing); with
 * `alignedShown`, the other time-aligned tiers are shown (as tiers of their own), not left out.
 */
export function eafLeftOut(doc: EafDocument, chosen: EafTier, alignedShown = false): string {
  const others = doc.tiers.filter((t) => t !== chosen);
  const aligned = alignedShown ? [] : others.filter((t) => t.annotations.length > 0).map((t) => `“${t.id}”`);
  const symbolic = others.filter((t) => t.annotations.length === 0 && t.references > 0).map((t) => `“${t.id}”`);
  const empty = others.filter((t) => t.annotations.length === 0 && t.references === 0).length;
  const parts = [
    aligned.length ? `${aligned.length} other time-aligned tier${aligned.length === 1 ? '' : 's'} (${aligned.join(', ')})` : '',
    symbolic.length
      ? `${symbolic.length} dependent tier${symbolic.length === 1 ? '' : 's'} of symbolic annotations (${symbolic.join(', ')})`
      : '',
    empty ? `${empty} empty tier${empty === 1 ? '' : 's'}` : '',
    doc.controlledVocabularies.length
      ? `${doc.controlledVocabularies.length} controlled vocabular${doc.controlledVocabularies.length === 1 ? 'y' : 'ies'}`
      : '',
  ].filter(Boolean);
  return parts.join(', ');
}

// ---- writing ----

export interface EafTierOut {
  id: string;
  /** Labelled frames, 0-based, end exclusive. */
  segments: readonly { start: number; end: number; label: string }[];
}

const escape = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** ELAN's four constraints, as it writes them into every file. */
const CONSTRAINTS: [string, string][] = [
  ['Time_Subdivision', "Time subdivision of parent annotation's time interval, no time gaps allowed within this interval"],
  ['Symbolic_Subdivision', 'Symbolic subdivision of a parent annotation. Annotations refering to the same parent are ordered'],
  ['Symbolic_Association', '1-1 association with a parent annotation'],
  ['Included_In', "Time alignable annotations within the parent annotation's time interval, gaps are allowed"],
];

/** An EAF 3.0 document with one time-aligned tier per entry of `tiers`, times in milliseconds at fps. */
export function writeEaf(doc: { motion: string; fps: number; frames: number; tiers: readonly EafTierOut[]; date?: Date }): string {
  const ms = (frame: number) => Math.round((frame * 1000) / doc.fps);
  const slotTimes = [...new Set(doc.tiers.flatMap((t) => t.segments.flatMap((s) => [ms(s.start), ms(s.end)])))].sort((a, b) => a - b);
  const slotOf = new Map(slotTimes.map((t, i) => [t, `ts${i + 1}`]));
  let id = 0;
  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<ANNOTATION_DOCUMENT AUTHOR="" DATE="${(doc.date ?? new Date()).toISOString().replace(/\.\d{3}Z$/, 'Z')}" FORMAT="3.0" VERSION="3.0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.mpi.nl/tools/elan/EAFv3.0.xsd">`,
    '    <HEADER MEDIA_FILE="" TIME_UNITS="milliseconds">',
    `        <PROPERTY NAME="motionseg:motion">${escape(doc.motion)}</PROPERTY>`,
    `        <PROPERTY NAME="motionseg:fps">${doc.fps}</PROPERTY>`,
    `        <PROPERTY NAME="motionseg:frames">${doc.frames}</PROPERTY>`,
    `        <PROPERTY NAME="lastUsedAnnotationId">${doc.tiers.reduce((n, t) => n + t.segments.length, 0)}</PROPERTY>`,
    '    </HEADER>',
    '    <TIME_ORDER>',
    ...slotTimes.map((t) => `        <TIME_SLOT TIME_SLOT_ID="${slotOf.get(t)}" TIME_VALUE="${t}"/>`),
    '    </TIME_ORDER>',
  ];
  for (const tier of doc.tiers) {
    if (!tier.segments.length) {
      lines.push(`    <TIER LINGUISTIC_TYPE_REF="motionseg-segments" TIER_ID="${escape(tier.id)}"/>`);
      continue;
    }
    lines.push(`    <TIER LINGUISTIC_TYPE_REF="motionseg-segments" TIER_ID="${escape(tier.id)}">`);
    for (const s of tier.segments) {
      lines.push(
        '        <ANNOTATION>',
        `            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a${++id}" TIME_SLOT_REF1="${slotOf.get(ms(s.start))}" TIME_SLOT_REF2="${slotOf.get(ms(s.end))}">`,
        `                <ANNOTATION_VALUE>${escape(s.label)}</ANNOTATION_VALUE>`,
        '            </ALIGNABLE_ANNOTATION>',
        '        </ANNOTATION>',
      );
    }
    lines.push('    </TIER>');
  }
  lines.push('    <LINGUISTIC_TYPE GRAPHIC_REFERENCES="false" LINGUISTIC_TYPE_ID="motionseg-segments" TIME_ALIGNABLE="true"/>');
  for (const [stereotype, description] of CONSTRAINTS)
    lines.push(`    <CONSTRAINT DESCRIPTION="${escape(description)}" STEREOTYPE="${stereotype}"/>`);
  lines.push('</ANNOTATION_DOCUMENT>', '');
  return lines.join('\n');
}
