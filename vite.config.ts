/// <reference types="vitest/config" />
import { defineConfig } from 'vite';

// One config for the app (vite) and the unit tests (vitest).
export default defineConfig({
  // Relative asset paths: the built app works from any folder (a slide deck's subfolder, a USB stick).
  base: './',
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 900,
  },
  server: { port: 5173, strictPort: false },
  preview: { port: 4173, strictPort: true },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    setupFiles: ['tests/unit/setup.ts'],
    environment: 'node',
    // A focused test must never hide the others, locally or in CI.
    allowOnly: false,
  },
});
