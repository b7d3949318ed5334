// The tree of nodes and the selected node's parameters, and what the tree's actions do to
// the session's scene.

import type { Scene } from '../model/types';
import type { EditResult } from '../scene/edit';
import {
  addNode,
  deleteNode,
  duplicateNode,
  moveNode,
  nodeAt,
  pathText,
  relabelNode,
  reparentNode,
  wrapNode,
} from '../scene/edit';
import { renderNodePanel } from '../ui/node-panel';
import { type TreeAction, TreePanel } from '../ui/tree-panel';
import type { Session } from './session';

const LABEL_ID = 'node-label';

export class EditorPanels {
  readonly tree: TreePanel;

  constructor(
    private readonly session: Session,
    treeContainer: HTMLElement,
    private readonly nodeContainer: HTMLElement,
    /** After the panels are drawn again (the code view follows the tree). */
    private readonly rebuilt: () => void,
  ) {
    this.tree = new TreePanel((action) => this.act(action));
    treeContainer.replaceChildren(this.tree.element);
  }

  build(): void {
    const session = this.session;
    // Renaming redraws the panel: the label field keeps the focus it had.
    const labelFocused = document.activeElement?.id === LABEL_ID;
    if (!nodeAt(session.scene.root, session.selection)) session.selection = [];
    this.tree.render(session.scene.root, session.selection);
    const path = pathText(session.selection);
    renderNodePanel(this.nodeContainer, nodeAt(session.scene.root, session.selection)!, path, {
      edit: (node, param, value) =>
        session.edit(() => {
          node.params[param] = value;
        }, `${path}.${param}`),
      rename: (label) => this.applyEdit((s) => relabelNode(s, session.selection, label)),
    });
    if (labelFocused) this.focusLabel();
    this.rebuilt();
  }

  private focusLabel(): void {
    this.nodeContainer.querySelector<HTMLInputElement>(`#${LABEL_ID}`)?.focus();
  }

  private applyEdit(operation: (scene: Scene) => EditResult): void {
    const hint = this.session.applyTreeEdit(operation);
    this.tree.showHint(hint ?? '');
    if (hint === undefined) this.build();
  }

  private act(action: TreeAction): void {
    const at = this.session.selection;
    switch (action.kind) {
      case 'select':
        this.session.selection = action.path;
        this.build();
        return;
      case 'add':
        this.applyEdit((s) => addNode(s, at, action.type));
        return;
      case 'wrap':
        this.applyEdit((s) => wrapNode(s, at, action.type));
        return;
      case 'delete':
        this.applyEdit((s) => deleteNode(s, at));
        return;
      case 'duplicate':
        this.applyEdit((s) => duplicateNode(s, at));
        return;
      case 'move':
        this.applyEdit((s) => moveNode(s, at, action.offset));
        return;
      case 'reparent':
        this.applyEdit((s) => reparentNode(s, action.from, action.to));
        return;
      case 'rename':
        this.focusLabel();
        return;
    }
  }
}
