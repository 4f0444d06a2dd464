#!/usr/bin/env node
// motionseg in Node: the native CLI's own sources (wasm/cli) compiled to WebAssembly
// (web/generated/cli/, see wasm/bindings/wasm.cmake), so the commands, flags, messages, JSON
// and exit codes are those of build/native/motionseg by construction. Exit 0 on success, 2 on
// bad input with one "file:line: message" line on stderr, 1 on an internal error.
import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const glue = fileURLToPath(new URL('../web/generated/cli/motionseg.js', import.meta.url));
const wasm = fileURLToPath(new URL('../web/generated/cli/motionseg.wasm', import.meta.url));
if (!existsSync(glue) || !existsSync(wasm)) {
  process.stderr.write(`motionseg: ${glue} not found: build first (npm run build)\n`);
  process.exit(1);
}
// Emscripten 3.1.6 fetches the .wasm whenever a global fetch exists, which fails on a file path
// in Node; without one it reads the file. The glue takes the arguments from process.argv and
// exits with main's status.
delete globalThis.fetch;
createRequire(import.meta.url)(glue);
