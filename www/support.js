// What the page needs of the browser beyond ES modules and workers: WebAssembly with 128-bit
// SIMD, which the wasm build uses (.cargo/config.toml).

/** A module of one function that returns `i32x4.splat(0)`: valid only where wasm SIMD is. */
const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0,
  10, 8, 1, 6, 0, 65, 0, 253, 17, 11]);

/** Why this browser cannot run the demo, or null when it can. */
export function unsupported() {
  if (typeof WebAssembly !== 'object') return 'This browser does not run WebAssembly.';
  if (!WebAssembly.validate(SIMD_PROBE)) {
    return 'This browser does not run WebAssembly SIMD, which the navigator is built with: '
      + 'Chrome or Edge 91, Firefox 89, Safari 16.4 or newer do.';
  }
  return null;
}
