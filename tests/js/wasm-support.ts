// Shared by the module tests: where the data, the native CLI and the Node CLI are, and the
// list of every motion file in the shared data with the skeleton it needs.
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { loadModule, type MotionsegModule } from '../../web/src/core/module';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/** $MOTIONSEG_DATA, else the shared/data folder beside the checkout (never copied in). */
export const dataDir = process.env.MOTIONSEG_DATA ?? path.resolve(repoRoot, '../shared/data');
export const haveData = existsSync(path.join(dataDir, 'SOURCES.md'));
// CI (MOTIONSEG_DATA_REQUIRED=1) runs every test that needs the data: a missing folder fails.
if (!haveData && process.env.MOTIONSEG_DATA_REQUIRED === '1')
  throw new Error(`MOTIONSEG_DATA_REQUIRED=1 but there is no motion-capture data at ${dataDir}`);
export const noDataMessage = `needs the shared motion-capture data (not found at ${dataDir}); set MOTIONSEG_DATA`;

export const dataPath = (relative: string) => path.join(dataDir, relative);

/**
 * $MOTIONSEG_NATIVE_CLI, else the newer of build/native/motionseg (scripts/build.sh) and
 * build/wasm-native/motionseg: comparing against a stale binary would report differences
 * that are only the sources moving on.
 */
export const nativeCli: string | undefined =
  process.env.MOTIONSEG_NATIVE_CLI ??
  ['build/native/motionseg', 'build/wasm-native/motionseg']
    .map((relative) => path.join(repoRoot, relative))
    .filter((candidate) => existsSync(candidate))
    .sort((a, b) => statSync(b).mtimeMs - statSync(a).mtimeMs)[0];
export const noNativeMessage = 'needs the native CLI (build/native/motionseg; run scripts/build.sh)';

export const nodeCli = path.join(repoRoot, 'bin/motionseg.cjs');

export interface Run {
  status: number | null;
  stdout: string;
  stderr: string;
}

/** Runs command; `input`, when given, is its standard input (a pipe). */
export function run(command: string, args: string[], cwd = repoRoot, input?: string): Run {
  const result = spawnSync(command, args, { cwd, encoding: 'utf8', maxBuffer: 1 << 30, input });
  if (result.error) throw result.error;
  return { status: result.status, stdout: result.stdout, stderr: result.stderr };
}

export const runNative = (args: string[], input?: string) => run(nativeCli!, args, repoRoot, input);
export const runNode = (args: string[], input?: string) => run(process.execPath, [nodeCli, ...args], repoRoot, input);

export interface MotionCase {
  /** Path relative to dataDir; also the name the loader reports in messages. */
  motion: string;
  asf?: string;
}

/**
 * Every BVH and AMC in the shared data. An AMC takes the ASF beside it (the actor's, e.g.
 * HDM_bd.asf for HDM_bd_*.amc); CMU subject 13 has none, and 86.asf stands in as SOURCES.md says.
 */
export function motionCases(): MotionCase[] {
  if (!haveData) return [];
  const cases: MotionCase[] = [];
  const walk = (relative: string) => {
    const entries = readdirSync(path.join(dataDir, relative), { withFileTypes: true }).sort((a, b) =>
      a.name < b.name ? -1 : a.name > b.name ? 1 : 0,
    );
    const asfs = entries.filter((e) => e.isFile() && /\.asf$/i.test(e.name)).map((e) => e.name);
    for (const entry of entries) {
      const rel = relative ? `${relative}/${entry.name}` : entry.name;
      if (entry.isDirectory()) {
        walk(rel);
      } else if (/\.bvh$/i.test(entry.name)) {
        cases.push({ motion: rel });
      } else if (/\.amc$/i.test(entry.name)) {
        const own =
          asfs.find((asf) => entry.name.startsWith(asf.replace(/\.asf$/i, '') + '_')) ?? (asfs.length === 1 ? asfs[0] : undefined);
        cases.push({
          motion: rel,
          asf: own ? (relative ? `${relative}/${own}` : own) : 'cmu86_zhou_aca/86.asf',
        });
      }
    }
  };
  walk('');
  return cases;
}

/** CLI arguments for a case: absolute paths, so messages name the same file in every runner. */
export function caseArgs(c: MotionCase): string[] {
  return c.asf ? [dataPath(c.motion), '--asf', dataPath(c.asf)] : [dataPath(c.motion)];
}

let shared: Promise<MotionsegModule> | undefined;
/** One module instance per test file. */
export function module(): Promise<MotionsegModule> {
  shared ??= loadModule();
  return shared;
}

/** Loads a case from its bytes, named by absolute path as the CLIs name it. */
export async function loadCase(m: MotionsegModule, c: MotionCase) {
  const { readFile } = await import('node:fs/promises');
  const text = new Uint8Array(await readFile(dataPath(c.motion)));
  const asf = c.asf ? new Uint8Array(await readFile(dataPath(c.asf))) : '';
  return m.load(text, dataPath(c.motion), asf, c.asf ? dataPath(c.asf) : '');
}
