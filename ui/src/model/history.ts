// Undo/redo as a stack of whole snapshots: simple, and cheap for the sizes a project has.

/** An undo/redo history of snapshots of type S. */
export class History<S> {
  private readonly past: S[] = [];
  private readonly future: S[] = [];

  constructor(private readonly limit = 200) {}

  /** Records `before`, the state an action is about to change; clears the redo stack. */
  push(before: S): void {
    this.past.push(before);
    if (this.past.length > this.limit) this.past.shift();
    this.future.length = 0;
  }

  /** Returns the state to go back to, storing `current` for redo; null when there is nothing to undo. */
  undo(current: S): S | null {
    const s = this.past.pop();
    if (s === undefined) return null;
    this.future.push(current);
    return s;
  }

  /** Returns the state to go forward to, storing `current` for undo; null when there is nothing to redo. */
  redo(current: S): S | null {
    const s = this.future.pop();
    if (s === undefined) return null;
    this.past.push(current);
    return s;
  }

  /** True when undo would do something. */
  get canUndo(): boolean {
    return this.past.length > 0;
  }

  /** True when redo would do something. */
  get canRedo(): boolean {
    return this.future.length > 0;
  }
}
