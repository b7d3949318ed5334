import { defineConfig } from 'vitest/config';

// Several tests run glslangValidator on many shaders: a loaded 2-core machine needs more than 5 s.
export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    testTimeout: 30_000,
    setupFiles: ['tests/unit/setup.ts'],
  },
});
