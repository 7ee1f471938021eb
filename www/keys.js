// The page's keyboard shortcuts: Space play/pause, S step, R reset, C compare, N next
// scenario, G random goal, E erase, W wall, Ctrl+Z / Ctrl+Y (or Ctrl+Shift+Z) undo / redo.

const $ = (id) => document.getElementById(id);

/** The buttons the plain letters press. */
const BUTTONS = { s: 'step', r: 'reset', c: 'compare', g: 'random-goal' };
/** The tools the plain letters choose. */
const TOOLS = { e: 'erase', w: 'wall' };

/**
 * Listens for the shortcuts on the window. `undoRedo(redo)` undoes (false) or redoes (true);
 * `hasScenarios()` says whether N has a next scenario to go to.
 */
export function attachKeys({ undoRedo, hasScenarios }) {
  window.addEventListener('keydown', (e) => {
    // Keys typed into a field are the field's; a focused checkbox or slider leaves the letters
    // to the page (and the space bar to itself).
    const t = e.target;
    const field = t.tagName === 'INPUT' && !['checkbox', 'radio', 'range'].includes(t.type);
    if (field || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA') return;
    const key = e.key.toLowerCase();
    if ((e.ctrlKey || e.metaKey) && (key === 'z' || key === 'y')) {
      undoRedo(key === 'y' || e.shiftKey);
      e.preventDefault();
    } else if (e.ctrlKey || e.metaKey || e.altKey) {
      // The browser's own shortcuts (Ctrl+R is not Reset).
    } else if (e.key === ' ') {
      if (t.tagName !== 'INPUT') { $('play').click(); e.preventDefault(); }
    } else if (BUTTONS[e.key]) $(BUTTONS[e.key]).click();
    else if (e.key === 'n' && hasScenarios()) $('scen-next').click();
    else if (TOOLS[e.key]) document.querySelector(`input[value=${TOOLS[e.key]}]`).click();
  });
}
