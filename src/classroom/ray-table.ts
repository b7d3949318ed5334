// The ray inspector's text: the table of a ray's steps (t_i, h_i, P_i) and the sentences
// that say how its march ended, where it hit and which object it hit.

import { catalogueEntry } from '../catalogue/entries';
import { preorder } from '../codegen/slots';
import { t } from '../i18n/i18n';
import { nodeName } from '../i18n/nodes';
import type { Scene, SceneNode, Vec3 } from '../model/types';
import type { ProbePoint, RayTrace } from '../render/readback';
import type { SceneRenderer } from '../render/renderer';
import { h } from '../ui/dom';
import { formatNumber } from '../ui/slider';

const OUTCOME_KEYS = { hit: 'outcome.hit', missed: 'outcome.missed', exhausted: 'outcome.exhausted' } as const;

const numberCell = (value: number): HTMLTableCellElement =>
  h('td', { 'data-value': String(value) }, formatNumber(value));
const vectorText = (v: Vec3): string => v.map((c) => formatNumber(c)).join(', ');

/**
 * Fills the table with the ray's steps, the first `shown` of them current; `pixel` is the
 * picked pixel, column and row from the top-left, as screenshots and tests count them.
 */
export function renderTable(table: HTMLTableElement, trace: RayTrace, shown: number, pixel: [number, number]): void {
  const columns = [t('inspector.colStep'), t('inspector.colT'), t('inspector.colH'), t('inspector.colP')];
  const head = h('tr', {}, ...columns.map((text) => h('th', { scope: 'col' }, text)));
  const rows = trace.steps.map((step, i) => {
    const row = h(
      'tr',
      { 'data-step': String(i) },
      h('td', {}, String(i)),
      numberCell(step.t),
      numberCell(step.h),
      h('td', { 'data-value': step.point.join(',') }, vectorText(step.point)),
    );
    if (i >= shown) row.classList.add('future');
    if (i === shown - 1) row.classList.add('current');
    return row;
  });
  table.replaceChildren(h('thead', {}, head), h('tbody', {}, ...rows));
  Object.assign(table.dataset, { steps: String(trace.totalSteps), pixel: pixel.join(','), outcome: trace.outcome });
}

/** The primitives with their pre-order indices, as the shader numbers them. */
function primitivesInOrder(root: SceneNode): { index: number; node: SceneNode; path: string }[] {
  return preorder(root)
    .map(({ node, path }, index) => ({ index, node, path }))
    .filter(({ node }) => catalogueEntry(node.type)?.kind === 'primitive');
}

/** The primitive nearest to the point, by each primitive's own distance from the probe pass. */
function objectAt(renderer: SceneRenderer, scene: Scene, point: Vec3): string {
  const primitives = primitivesInOrder(scene.root);
  const result = renderer.probe(
    scene,
    primitives.map((p) => [...point, p.index] as ProbePoint),
  );
  if (!result.ok) return result.message;
  let best = 0;
  result.samples.forEach((s, i) => {
    if (Math.abs(s.distance) < Math.abs(result.samples[best]!.distance)) best = i;
  });
  const { node, path } = primitives[best]!;
  return node.label
    ? t('inspector.objectLabelled', { name: nodeName(node.type), label: node.label, path })
    : t('inspector.objectAt', { name: nodeName(node.type), path });
}

/** How the march ended, where the cone pre-pass left the ray, and the hit point, normal and object. */
export function renderSummary(summary: HTMLElement, renderer: SceneRenderer, scene: Scene, trace: RayTrace): void {
  const outcome = t(OUTCOME_KEYS[trace.outcome]);
  const lines = [
    h('p', { class: `outcome ${trace.outcome}` }, t('inspector.ended', { count: trace.totalSteps, outcome })),
  ];
  if (trace.totalSteps > trace.steps.length)
    lines.push(h('p', {}, t('inspector.firstSteps', { count: trace.steps.length })));
  if (trace.startT > 0) {
    const start = formatNumber(trace.startT);
    lines.push(h('p', {}, t('inspector.cone', { start, shared: formatNumber(trace.sharedSteps) })));
  }
  if (trace.outcome !== 'missed') {
    const point = scene.camera.position.map((c, i) => c + trace.t * trace.direction[i]!) as Vec3;
    lines.push(
      h('p', {}, t('inspector.hitPoint', { point: vectorText(point), normal: vectorText(trace.normal) })),
      h('p', {}, t('inspector.object', { object: objectAt(renderer, scene, point) })),
    );
  }
  summary.replaceChildren(...lines);
}
