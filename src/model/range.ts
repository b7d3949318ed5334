// The one check of a number against its range, for the parser and every number field.

export interface NumberRange {
  readonly min: number;
  readonly max: number;
  /** Whole numbers only (counts). */
  readonly integer?: boolean;
}

export function inRange(value: unknown, range: NumberRange): value is number {
  return (
    typeof value === 'number' &&
    Number.isFinite(value) &&
    value >= range.min &&
    value <= range.max &&
    (!range.integer || Number.isInteger(value))
  );
}

/** A number typed into a field: empty or not a number is refused like an out-of-range one. */
export function parseInRange(text: string, range: NumberRange): number | undefined {
  const trimmed = text.trim();
  const value = Number(trimmed);
  return trimmed !== '' && inRange(value, range) ? value : undefined;
}
