// Pointer input on the map: paint or erase walls, drag the goal or the robot.
// Works with mouse, pen and touch (pointer events).

/** `strokeStart()` / `strokeEnd()` bracket each painting or erasing stroke (for undo). */
export function attachInput(canvas, { cellAt, hit, paint, moveGoal, moveRobot, brush, tool, strokeStart, strokeEnd }) {
  let mode = null;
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
    act(c);
    e.preventDefault();
  };
  const act = (c) => {
    if (mode === 'goal') moveGoal(c);
    else if (mode === 'robot') moveRobot(c);
    else if (mode) paint(c, brush(), mode === 'wall');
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
  };
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
}
