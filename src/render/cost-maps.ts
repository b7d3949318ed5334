// Which costs a new frame starts from: the cost maps of the scenes drawn lately, and for a
// scene not seen yet, what the last one's say of it.

import { type CostKey, CostMap, costChange, keyText, SIMILAR_RATIO } from './frame-budget';

// A scene whose numbers moved a little is predicted from the last one's costs, raised by this.
const SIMILAR_SAFETY = 1.5;
const MAPS_KEPT = 16;

/**
 * A new scene's costs, from the last scene's: its own, raised, where only numbers moved a
 * little; borrowed, raised by as many more numbers as it has, where the shape changed by an
 * edit of the tree (about as many numbers); unknown otherwise.
 */
function predictedMap(previous: { key: CostKey; map: CostMap }, key: CostKey): CostMap {
  const change = costChange(previous.key, key);
  if (change === 'similar') return previous.map.copy(SIMILAR_SAFETY);
  const grown = key.numbers.length / Math.max(1, previous.key.numbers.length);
  if (!previous.map.measured || grown > SIMILAR_RATIO || grown < 1 / SIMILAR_RATIO) return new CostMap();
  return previous.map.copy(SIMILAR_SAFETY * Math.max(1, grown), true);
}

/** The cost maps of the scenes drawn lately, the most recently used last. */
export class CostMaps {
  private readonly maps = new Map<string, { key: CostKey; map: CostMap }>();
  private lastKey: CostKey | undefined;

  known(key: CostKey): CostMap | undefined {
    return this.maps.get(keyText(key))?.map;
  }

  /** The map for a scene's cost key: its own, or one predicted from the last scene's (predictedMap). */
  for(key: CostKey): CostMap {
    const text = keyText(key);
    let entry = this.maps.get(text);
    if (!entry) {
      const previous = this.lastKey && this.maps.get(keyText(this.lastKey));
      entry = { key, map: previous ? predictedMap(previous, key) : new CostMap() };
    }
    // Most recently used last, so the oldest is dropped first.
    this.maps.delete(text);
    this.maps.set(text, entry);
    if (this.maps.size > MAPS_KEPT) this.maps.delete(this.maps.keys().next().value!);
    this.lastKey = key;
    return entry.map;
  }
}
