// The same pseudo-random numbers on every run (a linear congruential generator), for tests
// that sample many points.

/** Numbers in [0, 1), the sequence fixed by `seed`. */
export function seededRandom(seed: number): () => number {
  let state = seed;
  return () => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return state / 2147483648;
  };
}
