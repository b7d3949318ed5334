// The page's one hook for the mesh export: the panel and everything behind it load only when
// the export panel is first opened, so the page's first load carries none of it.

import type { MeshSource } from './mesh-panel';

export function attachMeshExport(container: HTMLElement, source: MeshSource): void {
  const fold = container.closest('details');
  const load = (): void => {
    void import('./mesh-panel').then(({ showMeshPanel }) => showMeshPanel(container, source));
  };
  if (!fold || fold.open) load();
  else fold.addEventListener('toggle', load, { once: true });
}
