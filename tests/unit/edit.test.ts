import { describe, expect, it } from 'vitest';
import { createNode, nodeToDocument } from '../../src/scene/document';
import {
  addNode,
  deleteNode,
  duplicateNode,
  moveNode,
  relabelNode,
  reparentNode,
  type Tree,
  wrapNode,
} from '../../src/scene/edit';
import { parseScene } from '../../src/scene/parse';

const shape = (tree: Tree): unknown => {
  const strip = (node: Tree['root']): unknown =>
    node.children.length ? { [node.type]: node.children.map(strip) } : node.type;
  return strip(tree.root);
};
const valid = (tree: Tree) => parseScene({ version: 1, root: nodeToDocument(tree.root) }).ok;

describe('tree edits', () => {
  it('build a box minus a sphere, smooth-unioned with a torus', () => {
    const tree: Tree = { root: createNode('sphere') };
    expect(wrapNode(tree, [], 'subtraction')).toEqual({ ok: true, select: [] });
    expect(shape(tree)).toEqual({ subtraction: ['sphere', 'box'] });
    expect(moveNode(tree, [1], -1)).toEqual({ ok: true, select: [0] });
    expect(wrapNode(tree, [], 'smoothUnion')).toEqual({ ok: true, select: [] });
    expect(addNode(tree, [], 'torus')).toEqual({ ok: true, select: [1] });
    expect(shape(tree)).toEqual({ smoothUnion: [{ subtraction: ['box', 'sphere'] }, 'torus'] });
    expect(valid(tree)).toBe(true);
  });

  it('add beside a primitive, or under a new union at the root', () => {
    const tree: Tree = { root: createNode('sphere') };
    expect(addNode(tree, [], 'box')).toEqual({ ok: true, select: [1] });
    expect(shape(tree)).toEqual({ union: ['sphere', 'box'] });
    expect(addNode(tree, [0], 'torus')).toEqual({ ok: true, select: [1] });
    expect(shape(tree)).toEqual({ union: ['sphere', 'torus', 'box'] });
  });

  it('refuse, with a hint, what the rules forbid', () => {
    const tree: Tree = { root: createNode('translate', [createNode('sphere')]) };
    expect(addNode(tree, [0], 'box')).toMatchObject({
      ok: false,
      hint: expect.stringContaining('takes exactly one child'),
    });
    expect(deleteNode(tree, [0])).toMatchObject({
      ok: false,
      hint: expect.stringContaining('needs at least one child'),
    });
    expect(deleteNode(tree, [])).toMatchObject({ ok: false, hint: expect.stringContaining('root cannot be deleted') });
    expect(duplicateNode(tree, [0])).toMatchObject({ ok: false });
    expect(wrapNode(tree, [0], 'sphere')).toMatchObject({ ok: false });
    expect(valid(tree)).toBe(true);
  });

  it('duplicate, delete and relabel', () => {
    const tree: Tree = { root: createNode('union', [createNode('sphere'), createNode('box')]) };
    expect(duplicateNode(tree, [1])).toEqual({ ok: true, select: [2] });
    expect(deleteNode(tree, [0])).toEqual({ ok: true, select: [0] });
    expect(shape(tree)).toEqual({ union: ['box', 'box'] });
    relabelNode(tree, [1], '  second box  ');
    expect(tree.root.children[1]!.label).toBe('second box');
    relabelNode(tree, [1], '');
    expect(tree.root.children[1]!.label).toBeUndefined();
  });

  it('never make a tree deeper than 32 levels', () => {
    let chain = createNode('sphere');
    for (let i = 1; i < 32; i++) chain = createNode('translate', [chain]);
    const tree: Tree = { root: chain };
    expect(valid(tree)).toBe(true);
    expect(addNode(tree, [], 'box')).toMatchObject({ ok: false, hint: expect.stringContaining('32 levels') });
    const wide: Tree = { root: createNode('union', [createNode('sphere'), createNode('union', [createNode('box')])]) };
    let deepest = createNode('sphere');
    for (let i = 1; i < 31; i++) deepest = createNode('translate', [deepest]);
    wide.root.children.push(deepest);
    expect(valid(wide)).toBe(true);
    expect(reparentNode(wide, [2], [1])).toMatchObject({ ok: false, hint: expect.stringContaining('32 levels') });
    expect(valid(wide)).toBe(true);
    // A shallow leaf can still be wrapped while another branch is at the limit.
    expect(wrapNode(wide, [0], 'round')).toEqual({ ok: true, select: [0] });
    expect(valid(wide)).toBe(true);
  });

  it('re-parent by drag and drop, never into itself', () => {
    const tree: Tree = {
      root: createNode('union', [createNode('sphere'), createNode('union', [createNode('box')]), createNode('torus')]),
    };
    expect(reparentNode(tree, [0], [1])).toEqual({ ok: true, select: [0, 1] });
    expect(shape(tree)).toEqual({ union: [{ union: ['box', 'sphere'] }, 'torus'] });
    expect(reparentNode(tree, [1], [0, 0])).toMatchObject({
      ok: false,
      hint: expect.stringContaining('takes no children'),
    });
    expect(reparentNode(tree, [0], [0, 0])).toMatchObject({
      ok: false,
      hint: expect.stringContaining('inside itself'),
    });
    expect(reparentNode(tree, [0], [0])).toMatchObject({ ok: false, hint: expect.stringContaining('inside itself') });
    expect(valid(tree)).toBe(true);
  });
});
