// The builders that turn typed definitions into catalogue entries: the types are checked
// at the definition and erased here, where codegen will look a node's arguments up by name.

import { COLOR_PARAM } from './params';
import type {
  CatalogueEntry,
  CombineDef,
  CombineEntry,
  GlslArgs,
  ModifierDef,
  ModifierEntry,
  ParamSpec,
  PrimitiveDef,
  PrimitiveEntry,
  UniformSpec,
} from './types';

/** The parts every kind shares, with a word parameter refused unless the entry derives its uniforms. */
function common<T extends string, P extends readonly ParamSpec[], D extends readonly UniformSpec[]>(
  def: CombineDef<T, P, D> | ModifierDef<T, P, D> | PrimitiveDef<T, P, D>,
): Pick<CatalogueEntry, 'summary' | 'params' | 'chunks' | 'derived' | 'check'> {
  const word = def.params.find((p) => p.kind === 'enum');
  if (word && !def.derived)
    throw new Error(`${def.type}: the GPU takes no words, so "${word.name}" needs derived uniforms`);
  return {
    summary: def.summary,
    params: def.params,
    chunks: def.chunks,
    derived: def.derived as CatalogueEntry['derived'],
    check: def.check as CatalogueEntry['check'],
  };
}

/** The call `name(p, u1, u2, …)` of a GLSL function, with the node's uniforms in their order. */
function functionCall(name: string, uniforms: readonly string[]): PrimitiveEntry['distance'] {
  return (p: string, u: GlslArgs) => `${name}(${[p, ...uniforms.map((n) => u[n])].join(', ')})`;
}

/** A primitive: every primitive takes a colour after its own parameters. */
export function primitive<
  const T extends string,
  const P extends readonly ParamSpec[],
  const D extends readonly UniformSpec[] = never,
>(def: PrimitiveDef<T, P, D>): PrimitiveEntry & { type: T } {
  const uniforms = (def.derived?.uniforms ?? def.params).map((spec) => spec.name);
  return {
    kind: 'primitive',
    ...common(def),
    type: def.type,
    group: def.group ?? 'primitive',
    exact: def.exact,
    params: [...def.params, COLOR_PARAM],
    distance:
      'glslFunction' in def ? functionCall(def.glslFunction, uniforms) : (def.distance as PrimitiveEntry['distance']),
  };
}

export function modifier<
  const T extends string,
  const P extends readonly ParamSpec[],
  const D extends readonly UniformSpec[] = never,
>(def: ModifierDef<T, P, D>): ModifierEntry & { type: T } {
  return {
    kind: 'modifier',
    ...common(def),
    type: def.type,
    group: def.group,
    exact: def.exact,
    point: def.point as ModifierEntry['point'],
    distance: def.distance as ModifierEntry['distance'],
    placeChild: def.placeChild as ModifierEntry['placeChild'],
  };
}

export function combiner<
  const T extends string,
  const P extends readonly ParamSpec[],
  const D extends readonly UniformSpec[] = never,
>(def: CombineDef<T, P, D>): CombineEntry & { type: T } {
  return {
    kind: 'combine',
    ...common(def),
    type: def.type,
    group: 'combine',
    minChildren: def.minChildren,
    combine: def.combine as CombineEntry['combine'],
  };
}
