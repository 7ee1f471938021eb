// Undo and redo of painted strokes: each stroke is kept as the cells it changed.

/** How many strokes can be undone. */
export const UNDO_LIMIT = 200;

export class EditHistory {
  constructor(limit = UNDO_LIMIT) {
    this.limit = limit;
    this.clear();
  }

  /** Forgets every stroke (a new map). */
  clear() {
    this.done = [];
    this.undone = [];
  }

  /**
   * Records a stroke from the map's cells before and after it (row-major, 1 blocked, both of
   * a map `width` cells wide) as the cells that changed, `[x, y, blocked]` each. Nothing is
   * recorded when no cell changed. A new stroke drops what was undone. Returns whether it
   * recorded one.
   */
  record(width, before, after) {
    const changes = [];
    for (let i = 0; i < after.length; i++) {
      if (before[i] !== after[i]) changes.push([i % width, Math.floor(i / width), after[i] === 1]);
    }
    if (!changes.length) return false;
    this.done.push(changes);
    if (this.done.length > this.limit) this.done.shift();
    this.undone = [];
    return true;
  }

  get canUndo() { return this.done.length > 0; }
  get canRedo() { return this.undone.length > 0; }

  /** The cells `[x, y, blocked]` that take back the last stroke, or null when none is left. */
  undo() {
    const stroke = this.done.pop();
    if (!stroke) return null;
    this.undone.push(stroke);
    return stroke.map(([x, y, blocked]) => [x, y, !blocked]);
  }

  /** The cells that make the last undone stroke again, or null. */
  redo() {
    const stroke = this.undone.pop();
    if (!stroke) return null;
    this.done.push(stroke);
    return stroke;
  }
}
