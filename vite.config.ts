import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

const wasmPkg = fileURLToPath(new URL('./core-rs/pkg', import.meta.url));
const page = (name: string) => fileURLToPath(new URL(`./web/${name}`, import.meta.url));

export default defineConfig({
  root: 'web',
  // Relative asset URLs: the built folder works when served from any sub-path.
  base: './',
  resolve: {
    alias: { '@asub/wasm': `${wasmPkg}/asub.js` },
  },
  server: {
    host: '127.0.0.1',
    port: 5173,
    fs: { allow: ['..'] },
  },
  preview: { host: '127.0.0.1', port: 4173 },
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    // One stylesheet per page, in its head: a view's CSS arriving with the view's chunk restyled
    // and laid out the whole page again after its first layout.
    cssCodeSplit: false,
    rollupOptions: {
      // The app, the standalone 3D view (embeddable on its own) and the gallery of the paper's figures.
      input: { main: page('index.html'), space: page('space.html'), gallery: page('gallery.html') },
    },
  },
  test: {
    root: '.',
    include: ['web/test/**/*.test.ts', 'tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
