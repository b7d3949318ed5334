// The `<iframe>` that embeds a scene in another page: the scene's link opened with `?embed`
// (and `&transparent` for a see-through background), every attribute escaped.

/** The characters that end or open something in an HTML attribute's value or text. */
export function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

export interface SnippetOptions {
  title: string;
  transparent: boolean;
  width?: number;
  height?: number;
}

/** The address of the embed: `link` (a scene's share link) with `?embed` in place of its query. */
export function embedAddress(link: string, transparent: boolean): string {
  const url = new URL(link);
  url.search = transparent ? '?embed&transparent' : '?embed';
  return url.href;
}

/** The address of the full editor for the same scene: the embed's query parameters taken out. */
export function editorAddress(address: string): string {
  const url = new URL(address);
  url.searchParams.delete('embed');
  url.searchParams.delete('transparent');
  return url.href;
}

export function embedSnippet(link: string, { title, transparent, width = 400, height = 300 }: SnippetOptions): string {
  const src = escapeHtml(embedAddress(link, transparent));
  // A browser paints a frame opaque where its colour scheme differs from the frame's document's:
  // the embed's is `normal`, so the iframe says so too, whatever the page's scheme (a dark page).
  const style = transparent ? 'border:0;color-scheme:normal' : 'border:0';
  return `<iframe src="${src}" width="${width}" height="${height}" style="${style}" title="${escapeHtml(title)}" loading="lazy" allow="fullscreen"></iframe>`;
}
