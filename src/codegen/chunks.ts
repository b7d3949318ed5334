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
