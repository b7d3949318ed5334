// The Khronos reference compiler, for tests that check GLSL compiles.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const directory = mkdtempSync(join(tmpdir(), 'marchlab-glsl-'));

/** Compiles a fragment shader with glslangValidator; returns its output on failure. */
export function glslang(name: string, source: string): string | undefined {
  const file = join(directory, `${name}.frag`);
  writeFileSync(file, source);
  try {
    execFileSync('glslangValidator', ['-S', 'frag', file], { encoding: 'utf8' });
    return undefined;
  } catch (error) {
    return String((error as { stdout?: string }).stdout ?? error);
  }
}
