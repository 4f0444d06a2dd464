#!/usr/bin/env node
// Draws the bench's HDM05 joins from seeds and writes them into bench/manifest.json, so the
// joins are fixed, reproducible and written out in full (the manifest says which clips, in
// which order, each join plays).
//
//   node scripts/draw-joins.mjs [--data DIR] [--check]
//
// The 127 single-action cuts of actors bd and bk (hdm05_cuts_jointlearning and
// hdm05_cuts_extra) are split in two by kSplitSeed, class by class and actor by actor, so both
// halves hold every class of every actor: a tuning half, on which constants may be chosen, and
// a test half that is only ever reported. Each join plays 6-10 clips of one actor from one half,
// drawn uniformly from that half's clips without reuse and never the same label twice in a
// row. The bench plays them as a continuous capture: each clip cross-faded into the end of the
// one before over 0.3-0.6 s, drawn per seam from the join's seed (cmd_bench.cpp), so that no
// frame jumps. The test half's joins are also played with hard seams (group hdm05_spliced: root
// re-aligned, the pose jumping from one clip to the next), so that the splice rule stays
// measured. A few
// longer joins of 24-30 clips, drawn the same way (groups hdm05_many_tuning, hdm05_many_test),
// ask what a short one does not: many behaviours, each met several times, in one take, as in a
// whole capture session. And 120 more short joins of the tuning half alone (group
// hdm05_wide_tuning), drawn the same way from seeds of their own: twenty joins a half are too
// few to choose constants on (a join's accuracy varies by 0.12; the pipeline tuned on
// hdm05_tuning's 20 scored 0.826 there and 0.761 on these 120), so constants are chosen on these.
// --check: exit 1 if the manifest's joins are not the ones these seeds draw.
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const kSplitSeed = 20261218;
const kJoinsPerActorAndHalf = 10;
const kClips = [6, 10];
const kManyJoinsPerActorAndHalf = 2;
const kManyClips = [24, 30];
const kWideJoinsPerActor = 60; // under 100: an actor's seeds are 100 apart
const kFolders = ['hdm05_cuts_jointlearning', 'hdm05_cuts_extra'];
const kActors = ['bd', 'bk'];
const kHalves = ['tuning', 'test'];

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const manifestPath = path.join(repo, 'bench/manifest.json');
const args = process.argv.slice(2);
const dataArg = args.indexOf('--data');
const data = dataArg >= 0 ? args[dataArg + 1] : (process.env.MOTIONSEG_DATA ?? path.join(repo, '../shared/data'));

// mulberry32: a small, well-mixed 32-bit generator; the same numbers on every platform.
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const pick = (next, n) => Math.floor(next() * n);
function shuffle(next, list) {
  for (let i = list.length - 1; i > 0; --i) {
    const j = pick(next, i + 1);
    [list[i], list[j]] = [list[j], list[i]];
  }
  return list;
}

function readCuts() {
  const cuts = [];
  for (const folder of kFolders) {
    const lines = readFileSync(path.join(data, folder, 'cuts_labels.csv'), 'utf8')
      .trim()
      .split(/\r?\n/)
      .slice(1);
    for (const line of lines) {
      const [file, actor, label] = line.split(',');
      cuts.push({ path: `${folder}/${file}`, actor, label });
    }
  }
  return cuts.sort((a, b) => (a.path < b.path ? -1 : 1));
}

// Half 0 or 1 of every cut: each (actor, label) group shuffled, then dealt alternately, the
// odd one out going to the half that has fewer clips so far.
function splitHalves(cuts) {
  const next = random(kSplitSeed);
  const groups = new Map();
  for (const cut of cuts) {
    const key = `${cut.actor}/${cut.label}`;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(cut);
  }
  const sizes = [0, 0];
  const halves = [[], []];
  for (const key of [...groups.keys()].sort()) {
    const group = shuffle(next, groups.get(key));
    const first = sizes[0] <= sizes[1] ? 0 : 1;
    group.forEach((cut, i) => halves[(first + i) % 2].push(cut));
    sizes[0] = halves[0].length;
    sizes[1] = halves[1].length;
  }
  return halves;
}

function drawJoin(pool, seed, [fewest, most]) {
  const next = random(seed);
  const count = fewest + pick(next, most - fewest + 1);
  const clips = [];
  const used = new Set();
  while (clips.length < count) {
    const previous = clips.length ? clips[clips.length - 1].label : null;
    const allowed = pool.filter((cut) => !used.has(cut.path) && cut.label !== previous);
    if (!allowed.length) break;
    const cut = allowed[pick(next, allowed.length)];
    used.add(cut.path);
    clips.push(cut);
  }
  return clips;
}

function drawAll() {
  const halves = splitHalves(readCuts());
  const entries = [];
  // kind: the short joins (''), the long ones ('many_') or the tuning half's wider draw
  // ('wide_'), each its own run of seeds.
  const draw = (kind, joins, clips, firstSeed, which = kHalves) => {
    if (joins >= 100) throw new Error(`draw-joins: ${joins} joins an actor would reuse the next actor's seeds`);
    which.forEach((half) => {
      const h = kHalves.indexOf(half);
      kActors.forEach((actor, a) => {
        const pool = halves[h].filter((cut) => cut.actor === actor);
        for (let j = 0; j < joins; ++j) {
          const seed = firstSeed + 1000 * (h + 1) + 100 * a + j + 1;
          entries.push({
            name: `hdm05_${kind}${half}_${actor}_${String(j + 1).padStart(2, '0')}`,
            group: `hdm05_${kind}${half}`,
            seed,
            join: {
              asf: `hdm05_cuts_jointlearning/HDM_${actor}.asf`,
              cuts_csv: kFolders.map((folder) => `${folder}/cuts_labels.csv`),
              cuts: drawJoin(pool, seed, clips).map((cut) => cut.path),
            },
          });
        }
      });
    });
  };
  draw('', kJoinsPerActorAndHalf, kClips, 0);
  draw('many_', kManyJoinsPerActorAndHalf, kManyClips, 10000);
  draw('wide_', kWideJoinsPerActor, kClips, 20000, ['tuning']);
  const spliced = entries
    .filter((entry) => entry.group === 'hdm05_test')
    .map((entry) => ({
      ...entry,
      name: entry.name.replace('hdm05_test_', 'hdm05_spliced_'),
      group: 'hdm05_spliced',
      join: { ...entry.join, seams: 'hard' },
    }));
  return [...entries, ...spliced];
}

const kJoinGroup = /^hdm05_((many_)?(tuning|test)|wide_tuning|spliced)$/;
const manifest = JSON.parse(readFileSync(manifestPath, 'utf8'));
// --halves: which cuts are in which half, {tuning: [{path, actor, label}], test: [...]}.
if (args.includes('--halves')) {
  const halves = splitHalves(readCuts());
  console.log(JSON.stringify(Object.fromEntries(kHalves.map((half, h) => [half, halves[h]]))));
  process.exit(0);
}
const drawn = drawAll();
// The behaviour library's benchmark of names carried to another actor (bench/README.md): a library
// from actor bd's cuts of the tuning half, applied to actor bk's joins of one half: the tuning
// half's to choose constants on (and the 60 wide joins of bk, a larger draw of that half), the test
// half's to report.
function carryEntry(half) {
  const [tuning] = splitHalves(readCuts());
  return {
    name: `hdm05_bd_tuning_to_bk_${half}`,
    kind: 'carry',
    build: {
      asf: 'hdm05_cuts_jointlearning/HDM_bd.asf',
      cuts_csv: kFolders.map((folder) => `${folder}/cuts_labels.csv`),
      cuts: tuning.filter((cut) => cut.actor === 'bd').map((cut) => cut.path),
    },
    apply: drawn.filter((entry) => entry.group === `hdm05_${half}` && entry.name.includes('_bk_')).map((entry) => entry.name),
  };
}
const carries = ['tuning', 'wide_tuning', 'test'].map(carryEntry);
const isCarry = (entry) => carries.some((carry) => carry.name === entry.name);
const kept = manifest.sequences.filter((entry) => !kJoinGroup.test(entry.group ?? ''));
if (args.includes('--check')) {
  const current = manifest.sequences.filter((entry) => kJoinGroup.test(entry.group ?? ''));
  const currentCarries = (manifest.library ?? []).filter(isCarry);
  if (JSON.stringify(current) !== JSON.stringify(drawn) || JSON.stringify(currentCarries) !== JSON.stringify(carries)) {
    console.error('draw-joins: bench/manifest.json does not hold the joins its seeds draw; run scripts/draw-joins.mjs');
    process.exit(1);
  }
  console.log(`draw-joins: the manifest's ${drawn.length} joins are the ones their seeds draw`);
  process.exit(0);
}
// The joins go after the whole takes, before the sequences not in any mean.
const firstOther = kept.findIndex((entry) => entry.group === 'long' || entry.group === 'synth');
const at = firstOther < 0 ? kept.length : firstOther;
manifest.sequences = [...kept.slice(0, at), ...drawn, ...kept.slice(at)];
const library = (manifest.library ?? []).filter((entry) => !isCarry(entry));
manifest.library = [...library, ...carries];
manifest.join_split = {
  seed: kSplitSeed,
  joins_per_actor_and_half: kJoinsPerActorAndHalf,
  clips: kClips,
  many_joins_per_actor_and_half: kManyJoinsPerActorAndHalf,
  many_clips: kManyClips,
  wide_joins_per_actor: kWideJoinsPerActor,
};
// One entry a line keeps the manifest readable and its diffs small.
const lines = manifest.sequences.map((entry) => '    ' + JSON.stringify(entry));
const head = { ...manifest };
delete head.sequences;
// Short lists of numbers or names stay on one line.
const headText = JSON.stringify(head, null, 2)
  .replace(/\[\s+([^[\]{}]*?)\s+\]/g, (_, items) => `[${items.split(/,\s+/).join(', ')}]`)
  .replace(/\n}$/, '');
writeFileSync(manifestPath, `${headText},\n  "sequences": [\n${lines.join(',\n')}\n  ]\n}\n`);
console.log(`draw-joins: ${drawn.length} joins written to bench/manifest.json`);
