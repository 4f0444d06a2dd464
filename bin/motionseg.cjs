#!/usr/bin/env node
// motionseg in Node: the native CLI's own sources (wasm/cli) compiled to WebAssembly
// (web/generated/cli/, see wasm/bindings/wasm.cmake), so the commands, flags, messages, JSON
// and exit codes are those of build/native/motionseg by construction. Exit 0 on success, 2 on
// bad input with one "file:line: message" line on stderr, 1 on an internal error.
// CommonJS, not an ES module: Node starts a CommonJS script without its ES module loader,
// about 8 ms sooner (docs/cli.md, "Start-up in Node").
'use strict';
const { existsSync } = require('node:fs');
const path = require('node:path');
const v8 = require('node:v8');

const glue = path.join(__dirname, '../web/generated/cli/motionseg.js');
const wasm = path.join(__dirname, '../web/generated/cli/motionseg.wasm');
if (!existsSync(glue) || !existsSync(wasm)) {
  process.stderr.write(`motionseg: ${glue} not found: build first (npm run build)\n`);
  process.exit(1);
}
// The glue (compiled synchronously, it reads the .wasm from disk) takes the arguments from
// process.argv and exits with main's status.
// info and positions read one file and print a little JSON: V8's optimising tier would compile
// the parser's hot loops in the background, and the process waits for that job at exit, for
// more than it saves (info on a small BVH: 160 ms with it, 97 ms without; docs/cli.md). The
// commands that segment keep it.
if (['info', 'positions'].includes(process.argv[2])) v8.setFlagsFromString('--liftoff-only');
require(glue);
