// Every GLSL chunk under shaders/, by its path without the extension ("sdf/sphere").
const files = import.meta.glob('../../shaders/**/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<
  string,
  string
>;

export const CHUNKS: ReadonlyMap<string, string> = new Map(
  Object.entries(files).map(([file, source]) => [file.replace('../../shaders/', '').replace(/\.glsl$/, ''), source]),
);

export function chunk(name: string): string {
  const source = CHUNKS.get(name);
  if (source === undefined) throw new Error(`missing shader chunk shaders/${name}.glsl`);
  return source;
}

/** The chunks a chunk names on its `// use: path` lines (as lygia's chunks do). */
export function chunkUses(name: string): string[] {
  return [...chunk(name).matchAll(/^\/\/ use: (\S+)\s*$/gm)].map((match) => match[1]!);
}

/**
 * The chunks with all they use, in an order GLSL compiles: each after the chunks it uses,
 * each once. `emitted` holds the chunks already in the shader, and gains these.
 */
export function withUses(names: readonly string[], emitted: Set<string>): string[] {
  const order: string[] = [];
  const visiting: string[] = [];
  const visit = (name: string): void => {
    if (emitted.has(name)) return;
    if (visiting.includes(name))
      throw new Error(`shader chunks use each other in a circle: ${[...visiting, name].join(' → ')}`);
    visiting.push(name);
    for (const used of chunkUses(name)) visit(used);
    visiting.pop();
    emitted.add(name);
    order.push(name);
  };
  for (const name of names) visit(name);
  return order;
}
