import { expect, it } from 'vitest';
import { History } from '../../src/app/history';

it('undoes and redoes, merging one slider’s drag into one step', () => {
  const history = new History();
  history.record(() => 'a', undefined, 0);
  history.record(() => 'b', 'radius', 100);
  history.record(() => 'b1', 'radius', 150); // the same drag
  history.record(() => 'c', 'color', 200);
  expect(history.undo('d')).toBe('c');
  expect(history.undo('c')).toBe('b');
  expect(history.undo('b')).toBe('a');
  expect(history.undo('a')).toBeUndefined();
  expect(history.redo('a')).toBe('b');
  expect(history.redo('b')).toBe('c');
  expect(history.redo('c')).toBe('d');
  expect(history.canRedo).toBe(false);
});

it('does not even build the state of an edit that merges', () => {
  const history = new History();
  let built = 0;
  const state = () => {
    built++;
    return 'a';
  };
  history.record(state, 'radius', 0);
  history.record(state, 'radius', 10);
  history.record(state, 'radius', 20);
  expect(built).toBe(1);
});

it('does not merge the same slider moved again later', () => {
  const history = new History();
  history.record(() => 'a', 'radius', 0);
  history.record(() => 'b', 'radius', 5000);
  expect(history.undo('c')).toBe('b');
  expect(history.undo('b')).toBe('a');
});
