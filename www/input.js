// Pointer input on the map: paint or erase walls, drag the goal or the robot.
// Works with mouse, pen and touch (pointer events).

/** `strokeStart()` / `strokeEnd()` bracket each painting or erasing stroke (for undo);
 * `paint(cells, radius, wall)`, `moveGoal(cells)` and `moveRobot(cells)` get the cells a
 * pointer event passed, in order. */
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
    act([c]);
    e.preventDefault();
  };
  // The cells of one pointer event (with its coalesced ones). A pointer that stays in its
  // cell does nothing more; one that jumps cells (a fast stroke) passes every cell between,
  // so that a wall drawn quickly has no gaps (all in one call), and a goal dragged onto a
  // wall can stop at the last free cell on its way.
  const act = (cs) => {
    const passed = [];
    for (const c of cs) {
      if (last && last.x === c.x && last.y === c.y) continue;
      passed.push(...(last ? cellsAfter(last, c) : [c]));
      last = c;
    }
    if (passed.length === 0) return;
    if (mode === 'goal') moveGoal(passed);
    else if (mode === 'robot') moveRobot(passed);
    else if (mode) paint(passed, brush(), mode === 'wall');
  };
  canvas.addEventListener('pointerdown', onDown);
  canvas.addEventListener('pointermove', (e) => {
    if (!mode) return;
    act((e.getCoalescedEvents ? e.getCoalescedEvents() : [e]).map(cellAt).filter(Boolean));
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
