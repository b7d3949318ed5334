import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  GENERATED_SPHERE_BENCHES,
  REFERENCE_BENCHES,
  readReference,
  readScene,
  referencePath,
  scenePath,
} from '../../bench/references';
import { sphereLayout, sphereScene, sphereSceneText } from '../../bench/spheres';
import { sphereReferenceGlsl } from '../../bench/spheres-reference';
import type { Scene } from '../../src/model/types';
import { cameraBasis } from '../../src/scene/camera';
import { parseScene } from '../../src/scene/parse';
import { glslang } from './glslang';

function parsed(document: unknown): Scene {
  const result = parseScene(document);
  if (!result.ok) throw new Error(JSON.stringify(result.errors));
  return result.scene;
}

/** The numbers of `const TYPE NAME = ...;` in a reference shader. */
function constant(source: string, name: string): number[] | undefined {
  const match = new RegExp(`^const (?:float|int|vec3) ${name} = (.*);$`, 'm').exec(source);
  return match ? [...match[1]!.matchAll(/(?<![\w.])-?\d+(?:\.\d*)?(?:e-?\d+)?/g)].map((m) => Number(m[0])) : undefined;
}

describe('bench scenes and hand-written references', () => {
  it.each(REFERENCE_BENCHES)('$id: the scene parses and the reference compiles with glslangValidator', ({ id }) => {
    parsed(readScene(id));
    expect(glslang(`bench-${id}`, readReference(id))).toBeUndefined();
  });

  it.each(REFERENCE_BENCHES)(
    '$id: the reference has the scene’s numbers and only uResolution as a uniform',
    ({ id }) => {
      const scene = parsed(readScene(id));
      const source = readReference(id);
      const basis = cameraBasis(scene.camera);
      expect(source.match(/^uniform .*$/gm)).toEqual(['uniform vec2 uResolution;']);
      const close = (name: string, expected: readonly number[]) => {
        const values = constant(source, name);
        expect(values, name).toHaveLength(expected.length);
        // The GPU holds float32: a literal must be the float32 of the scene's number.
        for (const [i, v] of values!.entries()) {
          expect(Math.fround(v), `${name}[${i}]`).toBeCloseTo(Math.fround(expected[i]!), 12);
        }
      };
      close('RO', scene.camera.position);
      close('FORWARD', basis.forward);
      close('RIGHT', basis.right);
      close('UP', basis.up);
      close('FOCAL', [scene.camera.focal]);
      close('ITERATIONS', [scene.march.iterations]);
      close('THRESHOLD', [scene.march.threshold]);
      close('ZFAR', [scene.march.zfar]);
      close('BACKGROUND', scene.render.background);
      expect(scene.march.relaxation).toBe(1);
      expect(scene.render.mode).toBe(id.endsWith('-flat') ? 'flat' : 'phong');
      if (scene.render.mode === 'phong') {
        expect(scene.render.shadows || scene.render.occlusion).toBe(false);
        close('LIGHT', scene.render.light);
        expect(source).toMatch(/^const vec3 LIGHT = normalize\(vec3\(/m);
        if (scene.render.fog > 0) close('FOG', [scene.render.fog]);
        else expect(source).not.toMatch(/FOG/);
      }
    },
  );

  it.each(GENERATED_SPHERE_BENCHES)(
    '$id: the checked-in files are what bench/spheres*.ts write (UPDATE_BENCH=1 rewrites them)',
    (bench) => {
      const files = {
        scene: sphereSceneText(bench.count, bench.mode),
        reference: sphereReferenceGlsl(bench.count, bench.mode),
      };
      if (process.env.UPDATE_BENCH) {
        writeFileSync(scenePath(bench.id), files.scene);
        writeFileSync(referencePath(bench.id), files.reference);
      }
      expect(existsSync(scenePath(bench.id))).toBe(true);
      expect(readFileSync(scenePath(bench.id), 'utf8')).toBe(files.scene);
      expect(readReference(bench.id)).toBe(files.reference);
    },
  );

  it.each([1, 8, 32, 64, 120])(
    '%i spheres: inside the square, apart, each its own colour, a scene that opens',
    (count) => {
      const spheres = sphereLayout(count);
      expect(spheres).toHaveLength(count);
      for (const { offset, radius } of spheres) {
        expect(Math.abs(offset[0]) + radius).toBeLessThanOrEqual(2);
        expect(Math.abs(offset[1]) + radius).toBeLessThanOrEqual(2);
        expect(offset[2]).toBe(0);
      }
      for (let i = 0; i < count; i++) {
        for (let j = i + 1; j < count; j++) {
          const [a, b] = [spheres[i]!.offset, spheres[j]!.offset];
          expect(Math.hypot(a[0] - b[0], a[1] - b[1])).toBeGreaterThan(2 * spheres[i]!.radius);
        }
      }
      const bytes = new Set(spheres.map((s) => s.color.map((c) => Math.round(255 * c)).join(',')));
      expect(bytes.size).toBe(count);
      const scene = parsed(sphereScene(count, 'flat'));
      expect(scene.root.children).toHaveLength(count);
      expect(scene.camera.position).toEqual([0, 0, -5]);
    },
  );
});
