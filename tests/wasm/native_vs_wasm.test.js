// Native and WebAssembly builds of the model: bit-identical trajectories, and the wasm/native
// speed ratio measured in one run on one machine.
//
// Needs (built by scripts/check.sh before it runs this file):
//   target/release/native-bench                       (cargo build --release -p downhole-wasm-bench)
//   target/wasm-bench/downhole_wasm_bench.js          (wasm32 release build + wasm-bindgen --target nodejs)
// Run alone: node --test tests/wasm/
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const path = require('node:path');
const { execFileSync } = require('node:child_process');

const root = path.resolve(__dirname, '..', '..');
const nativeBin = path.join(root, 'target', 'release', 'native-bench');
const wasm = require(path.join(root, 'target', 'wasm-bench', 'downhole_wasm_bench.js'));
const STEPS = 300000;

function native() {
  return JSON.parse(execFileSync(nativeBin, [String(STEPS)], { encoding: 'utf8' }));
}

test('a 2 s default run gives the same bits natively and in wasm', () => {
  const n = native();
  const w = wasm.trajectory_hash(90, 60, 100, 2);
  assert.match(w, /^[0-9]+$/);
  assert.notStrictEqual(w, '0', 'parameters were rejected');
  assert.strictEqual(w, n.hash, 'trajectory hashes differ between native and wasm');
  // A different operating point must give a different hash (the hash can fail).
  assert.notStrictEqual(wasm.trajectory_hash(90, 61, 100, 2), w);
});

test('wasm speed relative to native (reported, not asserted: shared machines are noisy)', (t) => {
  // Interleave native and wasm runs so both see the same machine load.
  const ratios = [];
  let nativeBest = 0;
  let wasmBest = 0;
  for (let round = 0; round < 3; round++) {
    const n = native();
    let best = Infinity;
    for (let i = 0; i < 5; i++) {
      const t0 = performance.now();
      const phiDot = wasm.run_default_steps(STEPS);
      best = Math.min(best, (performance.now() - t0) / 1000);
      assert.ok(Number.isFinite(phiDot));
      assert.strictEqual(phiDot, n.phi_dot, 'final bit speed differs between native and wasm');
    }
    const w = STEPS / best;
    nativeBest = Math.max(nativeBest, n.steps_per_second);
    wasmBest = Math.max(wasmBest, w);
    ratios.push(w / n.steps_per_second);
  }
  ratios.sort((a, b) => a - b);
  t.diagnostic(
    `native ${(nativeBest / 1e6).toFixed(2)} M steps/s, wasm (Node ${process.version}) ` +
      `${(wasmBest / 1e6).toFixed(2)} M steps/s, median ratio wasm/native ${ratios[1].toFixed(2)}`,
  );
});
