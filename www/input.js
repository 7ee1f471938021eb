// Pointer input on the map: paint or erase walls, drag the goal or the robot.
// Works with mouse, pen and touch (pointer events).

/** `strokeStart()` / `strokeEnd()` bracket each painting or erasing stroke (for undo). */
export function attachInput(canvas, { cellAt, hit, paint, moveGoal, moveRobot, brush, tool, strokeStart, strokeEnd }) {
  let mode = null;
  let last = null; // the cell of the pointer's last event in this stroke or drag
  const onDown = (e) => {
    const c = cellAt(e);
    if (!c) return;
    canvas.setPointerCapture(e.pointerId);
    const target = hit(c);
    if (target === 'goal') mode = 'goal';
    else if (target === 'robot') mode = 'robot';
    else {
      mode = e.button === 2 || tool() === 'erase' ? 'erase' : 'wall';
      strokeStart?.();
    }
    last = null;
    act(c);
    e.preventDefault();
  };
  // A pointer that stays in its cell does nothing more; one that jumps cells (a fast stroke)
  // paints every cell between, so that a wall drawn quickly has no gaps.
  const act = (c) => {
    if (last && last.x === c.x && last.y === c.y) return;
    if (mode === 'goal') moveGoal(c);
    else if (mode === 'robot') moveRobot(c);
    else if (mode) for (const p of last ? cellsAfter(last, c) : [c]) paint(p, brush(), mode === 'wall');
    last = c;
  };
  canvas.addEventListener('pointerdown', onDown);
  canvas.addEventListener('pointermove', (e) => {
    if (!mode) return;
    for (const ev of e.getCoalescedEvents ? e.getCoalescedEvents() : [e]) {
      const c = cellAt(ev);
      if (c) act(c);
    }
  });
  const up = () => {
    if (mode === 'wall' || mode === 'erase') strokeEnd?.();
    mode = null;
    last = null;
  };
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
}

/** The cells of the straight line from `a` (left out) to `b`, one per step along the longer
 * axis, so that consecutive cells touch. */
export function cellsAfter(a, b) {
  const n = Math.max(Math.abs(b.x - a.x), Math.abs(b.y - a.y));
  const cells = [];
  for (let i = 1; i <= n; i++) {
    cells.push({ x: Math.round(a.x + ((b.x - a.x) * i) / n), y: Math.round(a.y + ((b.y - a.y) * i) / n) });
  }
  return cells;
}
