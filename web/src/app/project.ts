// A project file: the studio's session in one file, to open again elsewhere (Session panel: Save
// as a file; open it like any file). A zip (`.motionseg`) holding
//   project.json   {"format": "motionseg-project", "version": 1, "savedAt", "current", "motions"}
//                  motions as app/session.ts's SavedMotion (files' names, parameters, labels,
//                  edits and undo history; key: the folder of its files)
//   files/<key>/<name>   each motion's files, byte for byte as they were read
// Segmentations are not in it: opened, each take is segmented again with its parameters (the
// same result) and its edits are put back. A file of a newer version, or that is not a project,
// is refused whole with a message, and nothing open changes.
//
// Pure (fflate, no DOM), so it can be tested in Node.

import { strFromU8, strToU8, unzipSync, zipSync } from 'fflate';
import { sessionProblem, SESSION_VERSION, type SavedSession } from './session';

export const PROJECT_FORMAT = 'motionseg-project';
export const PROJECT_VERSION = 1;
export const PROJECT_EXTENSION = '.motionseg';

/** The project file of `session`, whose motions' files are `files(key)` (bytes, in the order of its `files`). */
export function writeProject(session: SavedSession, files: (key: string) => Uint8Array[]): Uint8Array {
  const entries: Record<string, Uint8Array> = {
    'project.json': strToU8(
      JSON.stringify(
        {
          format: PROJECT_FORMAT,
          version: PROJECT_VERSION,
          savedAt: session.savedAt,
          current: session.current,
          motions: session.motions,
          ...(session.library ? { library: session.library } : {}),
        },
        null,
        1,
      ),
    ),
  };
  for (const m of session.motions) {
    const bytes = files(m.key);
    m.files.forEach((name, i) => (entries[`files/${m.key}/${name}`] = bytes[i]));
  }
  return zipSync(entries, { level: 6 });
}

/** Reads a project file: its session and each motion's files; throws "name:0: message" when it cannot. */
export function readProject(bytes: Uint8Array, fileName: string): { session: SavedSession; files: Map<string, Uint8Array[]> } {
  const refuse = (why: string) => new Error(`${fileName}:0: ${why}; nothing was opened`);
  let entries: Record<string, Uint8Array>;
  try {
    entries = unzipSync(bytes);
  } catch {
    throw refuse('not a motionseg project file (not a zip)');
  }
  if (!entries['project.json']) throw refuse('not a motionseg project file (no project.json)');
  let doc: { format?: unknown; version?: unknown; savedAt?: unknown; current?: unknown; motions?: unknown; library?: unknown };
  try {
    doc = JSON.parse(strFromU8(entries['project.json']));
  } catch {
    throw refuse('its project.json is not JSON');
  }
  if (doc.format !== PROJECT_FORMAT) throw refuse('not a motionseg project file (its format is not motionseg-project)');
  if (typeof doc.version !== 'number' || doc.version > PROJECT_VERSION)
    throw refuse(`a project of a newer studio (version ${String(doc.version)}; this one reads ${PROJECT_VERSION})`);
  const session = {
    version: SESSION_VERSION,
    savedAt: doc.savedAt,
    current: doc.current ?? null,
    motions: doc.motions,
    // The library's text is checked by the engine when it is opened.
    ...(isLibrary(doc.library) ? { library: doc.library } : {}),
  } as SavedSession;
  const problem = sessionProblem(session);
  if (problem) throw refuse(problem);
  const files = new Map<string, Uint8Array[]>();
  for (const m of session.motions) {
    const bytes = m.files.map((name) => entries[`files/${m.key}/${name}`]);
    const missing = m.files.filter((_, i) => !bytes[i]);
    if (missing.length) throw refuse(`it lacks ${missing.join(', ')} of ${m.files[m.files.length - 1]}`);
    files.set(m.key, bytes);
  }
  return { session, files };
}

function isLibrary(value: unknown): value is { text: string; name: string } {
  const v = value as { text?: unknown; name?: unknown } | null;
  return typeof v === 'object' && v !== null && typeof v.text === 'string' && typeof v.name === 'string';
}
