// Decides what a set of dropped or picked files means, before anything is read:
//  - each .bvh is one motion;
//  - each .amc is one motion, paired with an .asf skeleton: the one dropped with it whose name is
//    the longest prefix of the AMC's name (HDM_bk.asf for HDM_bk_walk.amc, 86.asf for 86_01.amc),
//    else the only .asf dropped, else, of several, the one its content points to (pairByContent:
//    the skeleton its header names, or the only one with every bone its frames name), else the
//    skeleton remembered from an earlier drop;
//  - .csv / .json are ground-truth labels. Dropped with motions, a labels file belongs to the motion
//    whose name it starts with (the longest such name), never to another: to none when that
//    motion was refused, or when no motion has its name (a lone labels file dropped with a lone
//    motion is that motion's). Dropped without motions, it is for the motion already shown.
// Pure (works on anything with a `name`) so it can be tested in Node; what a name is, is the
// core's (FileKinds).

import { kindByName, type FileKinds } from '../core/types';

export function stem(name: string): string {
  return name
    .replace(/^.*[\\/]/, '')
    .replace(/\.[^.]+$/, '')
    .toLowerCase();
}

export interface PlannedMotion<T> {
  /** [bvh] or [asf, amc], the order loadMotion() expects. */
  files: T[];
  name: string;
  /** Set when an AMC takes the skeleton of an earlier load whose name it does not start with: a warning. */
  warning?: string;
  /** How an AMC was paired with its skeleton when not by name (pairByContent), to say so. */
  pairing?: string;
}

export interface PlannedLabels<T> {
  file: T;
  /** Index into `motions` of this plan, or null for the motion already shown (or none: see `refused`). */
  motion: number | null;
  /**
   * Why these labels go to no motion at all (message: "file: ..."); then `motion` is null.
   * unloaded: their motion was dropped with them but refused.
   */
  refused?: { message: string; unloaded: boolean };
}

export interface LoadPlan<T> {
  /** Project files (.motionseg, app/project.ts): whole sessions to open. */
  projects: T[];
  motions: PlannedMotion<T>[];
  labels: PlannedLabels<T>[];
  /** Problems found from names alone, one message per file ("file: message"). */
  errors: string[];
  /** The skeleton to remember for AMC files dropped later. */
  skeleton: T | null;
}

/** The bone names of an ASF's :bonedata section (and its root), lower case. */
export function asfBones(asfText: string): Set<string> {
  const bones = new Set<string>(['root']);
  const data = asfText.split(/:bonedata/i)[1] ?? '';
  for (const m of data.split(/:hierarchy/i)[0].matchAll(/^\s*name\s+(\S+)/gim)) bones.add(m[1].toLowerCase());
  return bones;
}

/**
 * The skeleton an AMC's own text points to, of several dropped with it (amcHead: its first
 * kilobytes): the one whose name its header gives (`#!OML:ASF ...\rory3.ASF`, Tido's
 * `# Corresponding ASF file: ...`), else the only one that has every bone its first frame names;
 * null when none or several do. why: how, for the notice.
 */
export function pairByContent<T extends { name: string }>(
  amcHead: string,
  skeletons: readonly { file: T; text: string }[],
): { asf: T; why: string } | null {
  const header = /^#!OML:ASF\s+(.+)$/im.exec(amcHead) ?? /^#\s*Corresponding ASF file:\s*(.+)$/im.exec(amcHead);
  if (header) {
    const named = stem(header[1].trim());
    const match = skeletons.filter((s) => stem(s.file.name) === named);
    if (match.length === 1) return { asf: match[0].file, why: `its header names ${header[1].trim().replace(/^.*[\\/]/, '')}` };
  }
  // The first frame: the lines after the first frame number, up to the next.
  const lines = amcHead.split(/\r?\n/);
  const first = lines.findIndex((l) => /^\s*\d+\s*$/.test(l));
  if (first < 0) return null;
  const bones: string[] = [];
  for (const line of lines.slice(first + 1)) {
    if (/^\s*\d+\s*$/.test(line)) break;
    const word = /^\s*(\S+)/.exec(line)?.[1];
    if (word) bones.push(word.toLowerCase());
  }
  if (!bones.length) return null;
  const fitting = skeletons.filter((s) => {
    const has = asfBones(s.text);
    return bones.every((b) => has.has(b));
  });
  return fitting.length === 1
    ? { asf: fitting[0].file, why: `it is the only skeleton with all ${bones.length} bones its frames name` }
    : null;
}

export function planLoad<T extends { name: string }>(
  files: readonly T[],
  kinds: FileKinds,
  rememberedSkeleton: T | null = null,
  /** For an AMC no skeleton's name fits, among several: the one its content points to (pairByContent). */
  byContent: (amc: T) => { asf: T; why: string } | null = () => null,
): LoadPlan<T> {
  // ELAN's .eaf files are labels too (read in the studio, app/eaf.ts; the core knows CSV and JSON).
  const fileKind = (name: string) => (/\.eaf$/i.test(name) ? 'labels' : /\.motionseg$/i.test(name) ? 'project' : kindByName(kinds, name));
  const projects: T[] = [];
  const motions: PlannedMotion<T>[] = [];
  const labels: T[] = [];
  const errors: string[] = [];
  const asfs = files.filter((f) => fileKind(f.name) === 'asf');

  const skeletonFor = (amc: T): { asf: T | null; pairing?: string } => {
    const s = stem(amc.name);
    let best: T | null = null;
    for (const asf of asfs) {
      const a = stem(asf.name);
      if (s.startsWith(a) && (!best || a.length > stem(best.name).length)) best = asf;
    }
    if (best) return { asf: best };
    if (asfs.length === 1) return { asf: asfs[0] };
    if (asfs.length === 0) return { asf: rememberedSkeleton };
    // Several skeletons and none matches by name: the one its content points to, else refuse to guess.
    const content = byContent(amc);
    return content ? { asf: content.asf, pairing: `${amc.name}: read with ${content.asf.name}, as ${content.why}` } : { asf: null };
  };

  for (const f of files) {
    switch (fileKind(f.name)) {
      case 'bvh':
        motions.push({ files: [f], name: f.name });
        break;
      case 'amc': {
        const { asf, pairing } = skeletonFor(f);
        const borrowed = asf !== null && asf === rememberedSkeleton && !asfs.includes(asf);
        if (asf && borrowed && !stem(f.name).startsWith(stem(asf.name))) {
          motions.push({
            files: [asf, f],
            name: f.name,
            warning: `${f.name}: read with ${asf.name} from an earlier load, whose name it does not start with; if that is another person's skeleton, drop the .amc with its own .asf`,
          });
        } else if (asf) motions.push({ files: [asf, f], name: f.name, ...(pairing ? { pairing } : {}) });
        else if (asfs.length > 1) {
          errors.push(
            `${f.name}: several .asf skeletons were dropped and none has a name this file starts with, its header names none of them, and more than one has its bones; drop it with its own .asf`,
          );
        } else {
          errors.push(`${f.name}: an .amc file needs its .asf skeleton; drop or pick both together`);
        }
        break;
      }
      case 'asf':
        break;
      case 'labels':
        labels.push(f);
        break;
      case 'project':
        projects.push(f);
        break;
      default:
        errors.push(`${f.name}: unsupported file type (expected .bvh, .asf + .amc, labels .csv/.json/.eaf, or a .motionseg project)`);
    }
  }

  // Every motion file of the drop, refused ones too: labels named after a refused motion are its.
  const motionFiles = files.filter((f) => fileKind(f.name) === 'bvh' || fileKind(f.name) === 'amc');
  const longestPrefix = <M extends { name: string }>(s: string, candidates: readonly M[]): number => {
    let best = -1;
    candidates.forEach((m, i) => {
      const ms = stem(m.name);
      if (s.startsWith(ms) && (best < 0 || ms.length > stem(candidates[best].name).length)) best = i;
    });
    return best;
  };
  const plannedLabels: PlannedLabels<T>[] = labels.map((file) => {
    if (motionFiles.length === 0) return { file, motion: null };
    const s = stem(file.name);
    const own = longestPrefix(s, motionFiles);
    if (own >= 0) {
      const motion = motions.findIndex((m) => m.files[m.files.length - 1] === motionFiles[own]);
      if (motion >= 0) return { file, motion };
      return {
        file,
        motion: null,
        refused: { message: `${file.name}: not applied: its motion ${motionFiles[own].name} was not loaded`, unloaded: true },
      };
    }
    if (motionFiles.length === 1 && motions.length === 1 && labels.length === 1) return { file, motion: 0 };
    return {
      file,
      motion: null,
      refused: {
        message: `${file.name}: not applied: no motion dropped with it has a name it starts with (labels go to the motion of their own name, as 86_01_zhou.csv to 86_01.amc)`,
        unloaded: false,
      },
    };
  });

  const skeleton = asfs.length ? asfs[asfs.length - 1] : rememberedSkeleton;
  return { projects, motions, labels: plannedLabels, errors, skeleton };
}
