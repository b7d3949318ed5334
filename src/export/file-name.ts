// A downloaded file's name from the scene's title: characters that no file system takes become
// dashes, and a scene without a title gets the export's own name.

export function fileNameOf(title: string | undefined, fallback: string, extension: string): string {
  const base = (title ?? '')
    .replace(/[\p{Cc}/\\:*?"<>|]+/gu, '-')
    .replace(/^[\s.-]+|[\s.-]+$/g, '')
    .slice(0, 100);
  return `${base || fallback}.${extension}`;
}
