import { describe, expect, it } from 'vitest';
import { CATALOGUE } from '../../src/catalogue/entries';
import { CHUNKS, chunkUses, withUses } from '../../src/codegen/chunks';

describe('shader chunks and their use: lines', () => {
  it('name only chunks that exist', () => {
    for (const name of CHUNKS.keys())
      for (const used of chunkUses(name)) expect(CHUNKS.has(used), `${name} uses ${used}`).toBe(true);
    for (const entry of CATALOGUE)
      for (const name of entry.chunks) expect(CHUNKS.has(name), `${entry.type}: ${name}`).toBe(true);
  });

  it('come out after what they use, each once', () => {
    const emitted = new Set<string>();
    expect(withUses(['sdf/menger', 'sdf/box', 'sdf/triangle', 'sdf/rhombus'], emitted)).toEqual([
      'sdf/box',
      'sdf/menger',
      'math/dot2',
      'sdf/triangle',
      'sdf/rhombus',
    ]);
    // What is already in the shader is not emitted again.
    expect(withUses(['sdf/terrain', 'sdf/box'], emitted)).toEqual(['noise/perlin', 'sdf/terrain']);
    expect(withUses(['core/image'], new Set())).toEqual(['core/camera', 'core/march', 'core/shade', 'core/image']);
  });

  it('have no circle of uses', () => {
    for (const name of CHUNKS.keys()) expect(() => withUses([name], new Set()), name).not.toThrow();
  });

  it('leave what an entry lists to the chunk: an entry names no chunk that another of its chunks uses', () => {
    for (const entry of CATALOGUE) {
      const used = new Set(entry.chunks.flatMap(chunkUses));
      expect(
        entry.chunks.filter((name) => used.has(name)),
        entry.type,
      ).toEqual([]);
    }
  });
});
